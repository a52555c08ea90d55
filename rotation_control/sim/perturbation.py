# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A perturbation of the simulated plant.

Drawn from a spec and applied the same way in every simulator (MuJoCo and our LCP simulator);
docs/perturbations.md for users.

:meth:`Perturbation.realize` draws the random values of a
:class:`rotation_control.sim.perturbation_spec.PerturbationSpec` for one robot; then
:meth:`Perturbation.make_backend` builds the perturbed plant:

* initial state -- joint offsets (clipped to the joint limits) and joint-rate noise are added to
  whatever state the backend is reset to; then the base is moved vertically so the robot's lowest
  contact point keeps the clearance it had above the flat ground z = 0, now above the terrain;
* pushes -- each a world-frame impulse [N s] at the CM of a link, through the backend's
  ``apply_impulse``, in the control period that contains its time (a push at t is applied over
  the period [k h, (k + 1) h) with k h <= t < (k + 1) h, h the control period);
* terrain -- :mod:`rotation_control.sim.terrain` items in both simulators;
* friction -- the plant's Coulomb coefficient is the robot config's times the scale;
* mass_scale -- the plant's link masses and inertia tensors (each link's by the same factor, so
  its radii of gyration stay) from a URDF scaled link by link; the controller keeps the nominal
  robot model: a model error, as in domain randomisation.
"""
from __future__ import annotations

import copy
import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from rotation_control.sim.backend_interface import (DEFAULT_CONTROL_DT, ContactForces, SimBackend,
                                                    SimState)
from rotation_control.sim.perturbation_spec import STREAMS, PerturbationSpec
from rotation_control.sim.terrain import Box, Plane, Terrain, random_heightfield

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from rotation_control.model import RobotModel
    from rotation_control.sim.perturbation_spec import SpecSource
    from rotation_control.sim.terrain import TerrainItem

INERTIA_ATTRIBUTES = ('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz')


def _rng(entry: Mapping[str, Any], name: str) -> np.random.Generator:
    """The random generator of one spec entry: its own stream of its seed."""
    return np.random.default_rng([int(entry['seed']), STREAMS[name]])


def _draw(rng: np.random.Generator, value: float | list[float]) -> float:
    """A float as is; a [lo, hi] range drawn uniformly."""
    return float(rng.uniform(value[0], value[1])) if isinstance(value, list) else float(value)


@dataclass(frozen=True)
class Push:
    """A world-frame impulse [N s], shape (3,), at the CM of `link` at simulated time [s]."""

    time: float
    link: str
    impulse: np.ndarray


@dataclass
class Perturbation:
    """The drawn values of a spec for one robot.

    Attributes:
        spec: the spec, with every random entry's seed filled in.
        joint_offsets: added to the initial joint angles [rad], shape (na,).
        velocity_noise: added to the initial joint rates [rad/s], shape (na,).
        pushes: :class:`Push` es in time order.
        terrain: a :class:`rotation_control.sim.terrain.Terrain`, or None (the flat ground).
        friction_scale: the plant's friction over the robot config's.
        link_mass_scale: {link: factor} of the plant's masses and inertias ({} = nominal).
    """

    spec: PerturbationSpec
    joint_offsets: np.ndarray
    velocity_noise: np.ndarray
    pushes: tuple[Push, ...] = ()
    terrain: Terrain | None = None
    friction_scale: float = 1.0
    link_mass_scale: dict[str, float] = field(default_factory=dict)

    @classmethod
    def realize(cls, spec: SpecSource, robot: RobotModel, seed: int = 0) -> Perturbation:
        """Draw `spec` (anything :meth:`PerturbationSpec.parse` takes) for `robot`.

        Random entries without a seed take `seed`. Raises PerturbationError for unknown joints or
        links.
        """
        spec = PerturbationSpec.parse(spec).with_default_seeds(seed).check(robot)
        d = spec.data
        offsets = np.zeros(robot.na)
        if 'joint_offsets' in d:
            entry = d['joint_offsets']
            if 'amplitude' in entry:
                a = entry['amplitude']
                offsets = _rng(entry, 'joint_offsets').uniform(-a, a, robot.na)
            else:
                offsets = robot.joint_vector(entry)
        noise = np.zeros(robot.na)
        if 'velocity_noise' in d:
            entry = d['velocity_noise']
            a = entry['amplitude']
            noise = _rng(entry, 'velocity_noise').uniform(-a, a, robot.na)
        pushes = _pushes(d.get('pushes'), robot)
        friction = 1.0
        if 'friction' in d:
            entry = d['friction']
            friction = (_draw(_rng(entry, 'friction'), entry['range']) if isinstance(entry, dict)
                        else float(entry))
        masses: dict[str, float] = {}
        if 'mass_scale' in d:
            entry = d['mass_scale']
            links = _inertial_links(robot.urdf_text)
            a = entry['amplitude']
            factors = _rng(entry, 'mass_scale').uniform(1 - a, 1 + a, len(links))
            masses = {link: float(f) for link, f in zip(links, factors)}
        return cls(spec=spec, joint_offsets=offsets, velocity_noise=noise, pushes=pushes,
                   terrain=_terrain(d.get('terrain')), friction_scale=friction,
                   link_mass_scale=masses)

    # -- what is applied -----------------------------------------------------------------------
    @property
    def empty(self) -> bool:
        """True when nothing is perturbed (the plain backend is used)."""
        return not self.spec

    def plant_robot(self, robot: RobotModel) -> RobotModel:
        """The robot model the simulator is built from.

        `robot` with the scaled friction and link masses (a copy; `robot` itself, the controller's
        model, is left nominal).
        """
        if self.friction_scale == 1.0 and not self.link_mass_scale:
            return robot
        plant = copy.copy(robot)
        plant.friction = robot.friction * self.friction_scale
        if self.link_mass_scale:
            _scale_masses(plant, robot, self.link_mass_scale)
        return plant

    def initial_state(self, robot: RobotModel, q: ArrayLike, v: ArrayLike | None = None
                      ) -> tuple[np.ndarray, np.ndarray]:
        """(q, v) perturbed.

        Joint offsets (within the limits), joint-rate noise, and the base moved vertically to keep
        the lowest contact point's clearance above the terrain.
        """
        q = np.array(q, dtype=float)
        v = np.zeros(robot.nv) if v is None else np.array(v, dtype=float)
        if not (np.any(self.joint_offsets) or self.terrain is not None):
            v[6:] += self.velocity_noise
            return q, v
        nominal = q.copy()
        q[7:] = np.clip(q[7:] + self.joint_offsets, robot.lower, robot.upper)
        v[6:] += self.velocity_noise
        clearance = _contact_points(robot, nominal)[:, 2].min()
        points = _contact_points(robot, q)
        ground = (np.array([self.terrain.surface_height(x, y) for x, y in points[:, :2]])
                  if self.terrain is not None else np.zeros(len(points)))
        above = np.isfinite(ground)
        if np.any(above):
            q[2] += clearance - (points[above, 2] - ground[above]).min()
        return q, v

    def make_backend(self, sim: str, robot: RobotModel, control_dt: float = DEFAULT_CONTROL_DT
                     ) -> SimBackend:
        """The perturbed plant.

        Simulator `sim` (mujoco | lcp) of :meth:`plant_robot`, with the terrain, behind a
        :class:`PerturbedBackend` that perturbs its resets and pushes it.
        """
        from rotation_control.sim import make_backend
        plant = self.plant_robot(robot)
        if self.terrain is None:
            inner = make_backend(sim, plant, control_dt=control_dt)
        elif sim == 'mujoco':
            from rotation_control.sim.mujoco_scene import build_spec
            inner = make_backend(sim, plant, control_dt=control_dt,
                                 spec=build_spec(plant, terrain=self.terrain))
        else:
            inner = make_backend(sim, plant, control_dt=control_dt, terrain=self.terrain)
        return inner if self.empty else PerturbedBackend(inner, robot, self)

    # -- records -------------------------------------------------------------------------------
    def meta(self, robot: RobotModel) -> dict[str, Any]:
        """JSON-able record for a run log's ``meta['perturbation']``.

        The spec with its seeds (``spec``, valid as `--perturb` text to repeat the run) and what
        was drawn.
        """
        drawn: dict[str, Any] = {}
        if 'joint_offsets' in self.spec.data:
            drawn['joint_offsets_rad'] = dict(zip(robot.joint_names,
                                                  _rounded(self.joint_offsets)))
        if 'velocity_noise' in self.spec.data:
            drawn['velocity_noise_rad_s'] = dict(zip(robot.joint_names,
                                                     _rounded(self.velocity_noise)))
        if self.pushes:
            drawn['pushes'] = [{'time': round(p.time, 6), 'link': p.link,
                                'impulse': _rounded(p.impulse)} for p in self.pushes]
        if self.terrain is not None:
            drawn['terrain'] = self.terrain.name
        if 'friction' in self.spec.data:
            drawn['friction_scale'] = round(self.friction_scale, 9)
            drawn['friction'] = round(robot.friction * self.friction_scale, 9)
        if self.link_mass_scale:
            drawn['link_mass_scale'] = {k: round(f, 9) for k, f in self.link_mass_scale.items()}
            drawn['plant_mass_kg'] = round(self.plant_robot(robot).mass, 9)
        return {'spec': self.spec.data, 'drawn': drawn}

    def largest_push(self) -> float:
        """The largest push magnitude [N s] (0 without pushes)."""
        return max((float(np.linalg.norm(p.impulse)) for p in self.pushes), default=0.0)


class PerturbedBackend(SimBackend):
    """A backend whose resets start from the perturbed state and which applies the pushes.

    Everything else (state, contacts, applied torques, the simulator's own attributes such as
    ``model`` or ``last_report``) is the wrapped backend's.

    Args:
        inner: the simulator of the plant (:meth:`Perturbation.make_backend`).
        robot: the nominal robot model (the controller's).
        perturbation: the :class:`Perturbation`.
    """

    def __init__(self, inner: SimBackend, robot: RobotModel, perturbation: Perturbation) -> None:
        super().__init__(robot, inner.control_dt)
        self.inner, self.perturbation = inner, perturbation
        self._tick = 0
        self._due: list[tuple[int, int, Push]] = []

    def __getattr__(self, name: str) -> Any:   # only for what this class does not define
        if name == 'inner':
            raise AttributeError(name)
        return getattr(self.inner, name)

    def reset(self, q: ArrayLike, v: ArrayLike | None = None, t: float = 0.0) -> None:
        """Reset the plant to the perturbed (q, v) at t; schedule the pushes after t."""
        q, v = self.perturbation.initial_state(self.robot, q, v)
        self.inner.reset(q, v, t)
        h = self.control_dt
        self._tick = 0
        self._due = sorted((int(math.floor((p.time - t) / h + 1e-9)), i, p)
                           for i, p in enumerate(self.perturbation.pushes) if p.time >= t)

    def step(self, tau: np.ndarray, **kwargs: Any) -> None:
        """Apply the pushes due in this control period, then step the plant."""
        while self._due and self._due[0][0] <= self._tick:
            push = self._due.pop(0)[2]
            self.inner.apply_impulse(push.link, push.impulse)
        self.inner.step(tau, **kwargs)
        self._tick += 1

    def state(self) -> SimState:
        """The plant's state."""
        return self.inner.state()

    def contact_forces(self) -> ContactForces:
        """The plant's contact forces."""
        return self.inner.contact_forces()

    def applied_torque(self) -> np.ndarray:
        """Joint torques [N m] the plant applied in the last step."""
        # not part of the SimBackend interface (callers fall back without it); both simulators
        # have it
        return self.inner.applied_torque()  # type: ignore[attr-defined]

    def apply_impulse(self, link: str, impulse: np.ndarray) -> None:
        """An extra push, as the plant's."""
        self.inner.apply_impulse(link, impulse)

    def close(self) -> None:
        """Release the plant."""
        self.inner.close()


# -- helpers ------------------------------------------------------------------------------------
def _rounded(array: np.ndarray) -> list[float]:
    return [round(float(x), 9) for x in array]


def _pushes(entry: Any, robot: RobotModel) -> tuple[Push, ...]:
    if entry is None:
        return ()
    if isinstance(entry, list):
        return tuple(sorted((Push(time=p['time'], link=p.get('link', robot.root_link),
                                  impulse=np.array(p['impulse'], dtype=float)) for p in entry),
                            key=lambda p: p.time))
    rng = _rng(entry, 'pushes')
    link = entry.get('link', robot.root_link)
    pushes: list[Push] = []
    for _ in range(entry['count']):
        time = _draw(rng, entry['time'])
        magnitude = _draw(rng, entry['impulse'])
        angle = rng.uniform(0.0, 2 * np.pi)   # horizontal direction, 0 = +x, pi/2 = +y
        pushes.append(Push(time=time, link=link,
                           impulse=magnitude * np.array([np.cos(angle), np.sin(angle), 0.0])))
    return tuple(sorted(pushes, key=lambda p: p.time))


def _terrain(entry: Mapping[str, Any] | None) -> Terrain | None:
    if not entry:
        return None
    items: list[TerrainItem] = []
    names: list[str] = []
    if 'heightfield' in entry:
        hf = entry['heightfield']
        field_ = random_heightfield(hf['amplitude'], hf['wavelength'],
                                    [int(hf['seed']), STREAMS['terrain.heightfield']],
                                    half_size=hf.get('half_size'))
        items += list(field_.items)
        names.append(f"heightfield(a={hf['amplitude']:g}, wavelength={hf['wavelength']:g}, "
                     f"seed={hf['seed']})")
    elif 'slope' in entry:
        angle = entry['slope']['angle']
        items.append(Plane(normal=np.array([-np.sin(angle), 0.0, np.cos(angle)])))
        names.append(f'slope({angle:g} rad)')
    else:
        items.append(Plane())
    for box in entry.get('boxes', []):
        yaw = box.get('yaw', 0.0)
        rot = np.array([[np.cos(yaw), -np.sin(yaw), 0.0], [np.sin(yaw), np.cos(yaw), 0.0],
                        [0.0, 0.0, 1.0]])
        items.append(Box(center=box['center'], half_extents=box['half_extents'], rotation=rot))
    if entry.get('boxes'):
        names.append(f"{len(entry['boxes'])} boxes")
    return Terrain(tuple(items), name=' + '.join(names) or 'flat')


def _contact_points(robot: RobotModel, q: np.ndarray) -> np.ndarray:
    """World points of the contact geometry at q, shape (P, 3): box corners, spheres' bottoms."""
    import pinocchio as pin
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, q)
    points = []
    for c in robot.contacts:
        frame = data.oMi[c.joint_id] * c.placement
        pts = (frame.rotation @ c.corners_local().T).T + frame.translation
        pts = pts - np.array([0.0, 0.0, c.radius])
        points.append(pts)
    return np.vstack(points)


def _inertial_links(urdf_text: str) -> list[str]:
    """Names of the URDF's links with an <inertial>, in file order."""
    root = ET.fromstring(urdf_text)
    # a URDF link has a name (the URDF schema requires it)
    return [cast(str, link.get('name')) for link in root.findall('link')
            if link.find('inertial') is not None]


def scaled_urdf(urdf_text: str, factors: Mapping[str, float]) -> str:
    """URDF text with each named link's mass and inertia tensor times its factor."""
    root = ET.fromstring(urdf_text)
    for link in root.findall('link'):
        factor = factors.get(cast(str, link.get('name')))
        inertial = link.find('inertial')
        if factor is None or inertial is None:
            continue
        mass = inertial.find('mass')
        if mass is not None:
            mass.set('value', repr(float(cast(str, mass.get('value'))) * factor))
        inertia = inertial.find('inertia')
        if inertia is not None:
            for key in INERTIA_ATTRIBUTES:
                value = inertia.get(key)
                if value is not None:
                    inertia.set(key, repr(float(value) * factor))
    return ET.tostring(root, encoding='unicode')


def _scale_masses(plant: RobotModel, robot: RobotModel, factors: Mapping[str, float]) -> None:
    """Give `plant` (a copy of `robot`) the inertias of the scaled URDF, all else kept."""
    import pinocchio as pin
    text = scaled_urdf(robot.urdf_text, factors)
    scaled = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
    model = pin.Model(robot.model)   # keeps what the robot model set (armature, limits, ...)
    for j in range(model.njoints):
        model.inertias[j] = scaled.inertias[j]
    for i in range(model.nframes):
        frame = model.frames[i]
        frame.inertia = scaled.frames[i].inertia
        model.frames[i] = frame
    plant.model, plant.data, plant.urdf_text = model, model.createData(), text
    plant.mass = float(sum(inertia.mass for inertia in model.inertias))
