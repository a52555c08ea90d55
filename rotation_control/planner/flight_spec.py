# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A behavior's flight-planner settings (config/flight_planner.yaml) and the body they apply to."""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from rotation_control.config_files import load_yaml, require
from rotation_control.errors import ConfigError, unknown_choice
from rotation_control.planner.solvers import SOLVERS
from rotation_control.planner.trajectory_problem import EFFORT_WEIGHTS, INTEGRATORS, SPLINE_POINTS


@dataclass
class PoseEllipsoid:
    """A pose's ellipsoid (radii [m], rotation vector [rad]) and its CM from the support [m]."""

    radii: np.ndarray
    rotation: np.ndarray
    com: np.ndarray


@dataclass
class Body:
    """What the planner knows of the robot: mass [kg], pose ellipsoids, contact points [m].

    `contacts` are relative to the support centre, shape (n, 3); a stage's contacts are these plus
    its support centre.
    """

    mass: float
    poses: dict
    contacts: np.ndarray

    def pose(self, name: str) -> PoseEllipsoid:
        """The :class:`PoseEllipsoid` of pose `name`; ConfigError listing the poses if unknown."""
        if name not in self.poses:
            raise unknown_choice('pose', name, self.poses, 'the planner body')
        return self.poses[name]


def _vector(entry: Mapping[str, Any], key: str, where: str, size: int = 3) -> np.ndarray:
    value = np.asarray(require(entry, key, where), dtype=float)
    if value.shape != (size,):
        raise ConfigError(f'{where}: {key} must be {size} numbers, got {value.tolist()}')
    return value


STATE_WEIGHTS = ('boundary', 'estimate', 'path')   # Wy keys a planner config must give


def _with_defaults(given: Mapping[str, Any], defaults: Mapping[str, Any],
                   required: tuple[str, ...], where: str) -> dict[str, Any]:
    """`given` over the code's `defaults`; ConfigError on a missing `required` or unknown key."""
    for key in required:
        require(given, key, where)
    valid = (*required, *defaults)
    for key in given:
        if key not in valid:
            raise unknown_choice('key', key, valid, where)
    return dict(defaults, **given)


@dataclass
class FlightSpec:
    """Parsed entry of config/flight_planner.yaml; see that file for the meaning of each key."""

    name: str
    solver: str
    integrator: str
    friction: float
    com_distance: tuple | None
    durations: dict
    steps: dict
    splines: dict
    weights: dict
    start_pose: str
    end_pose: str
    reference: dict
    fallback: dict
    source: str = '<config>'

    @classmethod
    def load(cls, name: str, config: str = 'flight_planner.yaml') -> FlightSpec:
        """The entry `name` of a planner config file (a path or a file name under config/)."""
        data, path = load_yaml(config)
        if name not in data:
            raise unknown_choice('behavior', name, data, str(path))
        return cls.from_mapping(name, data[name], str(path))

    @classmethod
    def from_mapping(cls, name: str, entry: dict, source: str = '<config>') -> FlightSpec:
        """Build from a parsed mapping; ConfigError naming the key on any problem."""
        where = f'{source}: {name}'
        stages = require(entry, 'stages', where)
        for stage in ('takeoff', 'flight', 'landing'):
            require(stages, stage, f'{where}.stages')
        solver = entry.get('solver', 'ipopt')
        if solver not in SOLVERS:
            raise unknown_choice('solver', solver, SOLVERS, where)
        integrator = entry.get('integrator', 'rk4')
        if integrator not in INTEGRATORS:
            raise unknown_choice('integrator', integrator, INTEGRATORS, where)
        durations = {s: float(require(stages[s], 'duration', f'{where}.stages.{s}'))
                     for s in ('takeoff', 'flight', 'landing')}
        if min(durations.values()) <= 0:
            raise ConfigError(f'{where}: stage durations must be positive, got {durations}')
        steps = {s: int(require(stages[s], 'steps', f'{where}.stages.{s}'))
                 for s in ('takeoff', 'landing')}
        bounds = entry.get('com_distance')
        splines = _with_defaults(entry.get('splines') or {}, SPLINE_POINTS, (), f'{where}.splines')
        weights = _with_defaults(require(entry, 'weights', where), EFFORT_WEIGHTS, STATE_WEIGHTS,
                                 f'{where}.weights')
        return cls(name=name, solver=solver, integrator=integrator,
                   friction=float(require(entry, 'friction', where)),
                   com_distance=None if bounds is None else tuple(float(b) for b in bounds),
                   durations=durations, steps=steps,
                   splines=splines, weights=weights,
                   start_pose=require(entry, 'start_pose', where),
                   end_pose=require(entry, 'end_pose', where),
                   reference=dict(require(entry, 'reference', where)),
                   fallback=dict(entry.get('fallback', {})), source=source)

    def fallback_body(self) -> Body:
        """The :class:`Body` of the config's fallback numbers (no robot model needed)."""
        where = f'{self.source}: {self.name}.fallback'
        if not self.fallback:
            raise ConfigError(f'{where}: missing; give a robot model or mass, poses and contacts')
        poses = {name: PoseEllipsoid(_vector(p, 'radii', f'{where}.poses.{name}'),
                                     _vector(p, 'rotation', f'{where}.poses.{name}'),
                                     _vector(p, 'com', f'{where}.poses.{name}'))
                 for name, p in require(self.fallback, 'poses', where).items()}
        contacts = np.asarray(require(self.fallback, 'contacts', where), dtype=float)
        contacts = contacts.reshape(-1, 3)
        return Body(mass=float(require(self.fallback, 'mass', where)), poses=poses,
                    contacts=contacts)
