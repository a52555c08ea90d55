# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""LcpBackend: the paper's semi-implicit LCP simulator (Section IV, Appendix A, Eq. 8).

One call to :meth:`LcpBackend.step` is one control period h (1/60 s by default), no substeps:

1. pinocchio: M(q) by CRBA (armature on the diagonal), b(q, v) by RNEA, world-frame joint
   Jacobians; joint placements by :mod:`.kinematics`;
2. v_free = (M + h D)^-1 (M v + h (S^T tau - b)): semi-implicit Euler with implicit viscous
   joint damping D (:mod:`.dynamics`); the actuators' back-EMF, where it cuts a command, is a
   velocity-dependent torque tau0 - K v treated the same way (D + K);
3. contacts of the robot's spheres and boxes with the terrain (:mod:`.contacts`) and joint limits
   become rows of Eq. 8 (:mod:`.rows`); the LCP on J (M + h D)^-1 J^T is solved by projected
   Gauss-Seidel (:mod:`.pgs`), warm-started with the previous step's impulses;
4. v+ = v_free + (M + h D)^-1 J^T lambda, then q+ = q (+) h (v+ + v_corr) (pinocchio's integrate
   on the free-flyer's SE(3)).

Penetration correction: split impulse. The velocity LCP has no Baumgarte term (the speculative
bias only lets a gap close, never pushes apart), so v+ gets no energy from penetration. Rows
deeper than ``slop`` get a second, normal-only PGS for a pseudo-velocity v_corr that removes
``erp`` of the excess depth in this step's position update and is then thrown away: it moves
the robot out of the ground without adding kinetic energy.
Friction: four-sided pyramid (|f_t1|, |f_t2| <= mu f_n), see :mod:`.rows`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from rotation_control.errors import SimulationError
from rotation_control.model.robot_model import BASE_DOFS
from rotation_control.sim.backend_interface import (DEFAULT_CONTROL_DT, ContactForces,
                                                    SimBackend, SimState, actuator_torque)
from rotation_control.sim.lcp import kernel
from rotation_control.sim.lcp.contacts import (RobotBoxes, RobotPoints, TerrainArrays,
                                               detect_edges)
from rotation_control.model.joint_tree import JointTree
from rotation_control.sim.terrain import flat

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from rotation_control.model import RobotModel
    from rotation_control.sim.terrain import Terrain

MAX_SPEED = 1e3  # [m/s] or [rad/s]; a generalized velocity beyond this is a blow-up


@dataclass(frozen=True)
class StepReport:
    """What the last step's solver did.

    Attributes:
        contacts: contact points with rows in the LCP.
        limits: joint-limit rows.
        iterations: PGS sweeps of the velocity LCP.
        residual: its complementarity residual [m/s] (:mod:`.pgs`).
        correction_iterations: PGS sweeps of the split-impulse position correction (0 if none).
        max_penetration: deepest penetration at the start of the step [m] (>= 0).
    """

    contacts: int
    limits: int
    iterations: int
    residual: float
    correction_iterations: int
    max_penetration: float


class LcpBackend(SimBackend):
    """The robot on a terrain, simulated by our semi-implicit LCP method.

    Args:
        robot: :class:`rotation_control.model.RobotModel`.
        control_dt: control period = simulation step h [s].
        terrain: :class:`rotation_control.sim.terrain.Terrain`; the ground plane by default.
        max_iterations: PGS sweeps per step at most.
        tolerance: PGS stops when a sweep changes no constraint velocity by more than this [m/s].
        slop: penetration left uncorrected, and gap counted as touching [m].
        erp: fraction of the penetration beyond `slop` removed per step by the split impulse.
        margin: collision search distance [m]; must exceed h times the fastest approach speed.
        friction: Coulomb coefficient mu; the robot config's by default.
        conserve_momentum: in steps without contact impulses, correct the base velocity
            so the centroidal momentum is exactly L + m g h and H (about the CM) after the step,
            plus the impulse and moment of the step's pushes
            (see :meth:`_conserve_momentum`); False leaves plain semi-implicit Euler.
    """

    def __init__(self, robot: RobotModel, control_dt: float = DEFAULT_CONTROL_DT,
                 terrain: Terrain | None = None, max_iterations: int = 60,
                 tolerance: float = 1e-6, slop: float = 0.001, erp: float = 0.5,
                 margin: float = 0.15, friction: float | None = None,
                 conserve_momentum: bool = True) -> None:
        super().__init__(robot, control_dt)
        self.model = robot.model
        self.data = self.model.createData()
        self.terrain = terrain if terrain is not None else flat()
        self._terrain = TerrainArrays.from_terrain(self.terrain)
        self._tree = JointTree.from_model(self.model)
        self._points = RobotPoints.from_contacts(robot.contacts)
        self.max_iterations, self.tolerance = int(max_iterations), float(tolerance)
        self.slop, self.erp, self.margin = float(slop), float(erp), float(margin)
        self.friction = robot.friction if friction is None else float(friction)
        self.conserve_momentum = bool(conserve_momentum)
        self._damping = np.concatenate([np.zeros(BASE_DOFS), robot.damping])
        self._step_damping = self._damping.copy()   # plus the back-EMF slopes of one step
        self._lower, self._upper = robot.lower.copy(), robot.upper.copy()
        self._boxes = RobotBoxes.from_contacts(robot.contacts)
        n_keys = kernel.contact_keys(len(self.terrain.items), len(self._points.geom),
                                     len(self._boxes.geom))
        self._warm_contacts = np.zeros((n_keys, 3))
        self._warm_limits = np.zeros((robot.na, 2))
        self._pending = np.zeros(robot.nv)
        self._forces = np.zeros((len(robot.contacts), 3))
        self._tau = np.zeros(robot.na)
        self.last_report: StepReport | None = None
        self._params = (self._damping, np.array([self.friction, self.slop, self.erp, self.margin,
                                                 self.max_iterations, self.tolerance]))
        tree, points = self._tree, self._points
        self._tree_arrays = (tree.parent, tree.kind, tree.axis, tree.placement_rotation,
                             tree.placement_translation, tree.idx_q, tree.support)
        self._point_arrays = (points.local, points.joint, points.radius, points.geom)
        boxes = self._boxes
        self._box_arrays = (boxes.geom, boxes.joint, boxes.rotation, boxes.translation, boxes.half)
        t = self._terrain
        self._terrain_arrays = (t.planes, t.plane_item, t.box_center, t.box_rotation, t.box_half,
                                t.box_item, t.hf_params, t.hf_offset, t.hf_heights, t.hf_item)
        self._limits = (self._lower, self._upper)
        self.reset(robot.standing_configuration())

    # -- SimBackend ----------------------------------------------------------------------------
    def reset(self, q: ArrayLike, v: ArrayLike | None = None, t: float = 0.0) -> None:
        """Set the state to (q, v) at time t; v defaults to zero. Clears warm starts and pushes."""
        q = np.array(q, dtype=float)
        v = np.zeros(self.robot.nv) if v is None else np.array(v, dtype=float)
        if q.shape != (self.robot.nq,) or v.shape != (self.robot.nv,):
            raise SimulationError(f'reset expects q of shape ({self.robot.nq},) and v of shape '
                                  f'({self.robot.nv},), got {q.shape} and {v.shape}')
        _check_finite('reset q', q)
        _check_finite('reset v', v)
        self._q, self._v, self._t = pin.normalize(self.model, q), v, float(t)
        self._warm_contacts[:] = 0.0
        self._warm_limits[:] = 0.0
        self._pending[:] = 0.0
        self._pending_momentum = np.zeros(6)
        self._pushed = False
        self._forces[:] = 0.0

    def state(self) -> SimState:
        """Current state in pinocchio conventions."""
        return SimState(t=self._t, q=self._q.copy(), v=self._v.copy())

    def contact_forces(self) -> ContactForces:
        """World-frame force [N] on each candidate geometry: last step's impulses over h."""
        return ContactForces(names=self.robot.contact_names, forces=self._forces.copy())

    def applied_torque(self) -> np.ndarray:
        """Joint torques [N m] the actuators gave in the last step.

        (through the envelope, at the step's end speed where a back-EMF line cut the command),
        shape (na,).
        """
        return self._tau.copy()

    def apply_impulse(self, link: str, impulse: ArrayLike) -> None:
        """Add a world-frame impulse [N s] at the CM of `link` to the next step."""
        model, data = self.model, self.data
        fid = model.getFrameId(link)
        if fid >= model.nframes:
            raise SimulationError(f"unknown link '{link}'")
        pin.computeJointJacobians(model, data, self._q)
        pin.updateFramePlacements(model, data)
        frame = model.frames[fid]
        jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        lever = data.oMf[fid].rotation @ np.array(frame.inertia.lever)
        jac_cm = jac[:3] - pin.skew(lever) @ jac[3:]
        impulse = np.asarray(impulse, dtype=float)
        self._pending += jac_cm.T @ impulse
        # the push's change of the centroidal momentum (L; H about the CM), for a step in flight
        point = data.oMf[fid].translation + lever - pin.centerOfMass(model, data, self._q)
        self._pending_momentum += np.concatenate([impulse, np.cross(point, impulse)])
        self._pushed = True

    def step(self, tau: ArrayLike) -> None:
        """Hold the torque command `tau` [N m] for one step h, through the actuators' envelope.

        The command (whole counts within the command range) is cut by the torque-speed envelope
        of :mod:`rotation_control.model.actuator` at the joint speed: within it the torque is the
        command; on a back-EMF line it is tau0 - k w with w the speed at the step's end (treated
        like the implicit joint damping: (M + h (D + K)) v+ = M v + h (S^T tau0 - b) + J^T lambda),
        and on the current limit the limit.
        """
        tau = np.asarray(tau, dtype=float)
        if tau.shape != (self.robot.na,):
            raise SimulationError(f'torque vector has shape {tau.shape}, '
                                  f'expected ({self.robot.na},)')
        if not math.isfinite(tau @ tau):
            _check_finite('torque command', tau)
        h, model, data, q, v = self.control_dt, self.model, self.data, self._q, self._v
        # The actuators' torque-speed envelope, semi-implicitly: where a back-EMF line cuts the
        # command the torque is tau0 - k w+, and k joins the implicit joint damping of this step.
        command = actuator_torque(self.robot, tau)
        pin.computeJointJacobians(model, data, q)
        pin.crba(model, data, q)
        force = -pin.nonLinearEffects(model, data, q, v)
        pushed = self._pending_momentum.copy()
        if self._pushed:
            force += self._pending / h
            self._pending[:] = 0.0
            self._pending_momentum[:] = 0.0
            self._pushed = False
        joint_v = v[BASE_DOFS:]
        tau0, slope = self.robot.actuators.linearized(command, joint_v)
        v_new, v_corr = self._solve(q, v, force, tau0, slope, h)
        # A driving command inside the envelope at the start speed that the step carried past a
        # back-EMF line (a light joint, one long step): once more with those joints on the line.
        redo_tau0, redo_slope = self.robot.actuators.linearized(command, joint_v,
                                                                v_new[BASE_DOFS:])
        if np.any(redo_slope != slope):
            tau0, slope = redo_tau0, redo_slope
            v_new, v_corr = self._solve(q, v, force, tau0, slope, h)
        q_new = pin.integrate(model, q, h * (v_new + v_corr))
        assert self.last_report is not None  # _solve's report of this step
        if self.conserve_momentum and self.last_report.contacts == 0:
            v_new = self._conserve_momentum(q, v, q_new, v_new, h, pushed)
        self._q = q_new
        self._v, self._t = v_new, self._t + h
        self._tau = tau0 - slope * v_new[BASE_DOFS:]
        speed2 = v_new @ v_new
        if not (math.isfinite(speed2) and speed2 < MAX_SPEED ** 2):
            raise SimulationError(f'the LCP simulation diverged at t = {self._t:.4f} s (|v| = '
                                  f'{np.abs(self._v).max():.3g}); lower the step or the gains')

    def _solve(self, q: np.ndarray, v: np.ndarray, force: np.ndarray, tau0: np.ndarray,
               slope: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
        """(v+, v_corr) with the joint torques tau0 - slope w+ (slope as implicit damping)."""
        self._step_damping[BASE_DOFS:] = self._damping[BASE_DOFS:] + slope
        self._params = (self._step_damping, self._params[1])
        total = force.copy()
        total[BASE_DOFS:] += tau0
        return self._resolve_constraints(q, v, total, h)

    def _conserve_momentum(self, q: np.ndarray, v: np.ndarray, q_new: np.ndarray,
                           v_new: np.ndarray, h: float, pushed: np.ndarray | None = None
                           ) -> np.ndarray:
        """Base velocity making the momentum at (q+, v+) what flight dictates.

        L + m g h, H (plus the change `pushed`, shape (6,), of this step's pushes: impulse, moment
        about the CM).

        Semi-implicit Euler changes the centroidal momentum at fixed q exactly as the continuous
        dynamics would, but the position update then moves the centroidal map Ag(q): the error is
        O(h^2) per step, with fast joints tens of percent of H over half a second at 60 Hz.
        Joint torques and joint-limit impulses are internal, so in flight the exact momentum
        after the step is known; a 6x6 solve on the base columns of Ag(q+) restores it.
        """
        model, data = self.model, self.data
        momentum = np.array(pin.computeCentroidalMomentum(model, data, q, v).vector)
        momentum[:3] += self.robot.mass * self.robot.gravity * h
        if pushed is not None:
            momentum += pushed
        ag = pin.computeCentroidalMap(model, data, q_new)
        v_new = v_new.copy()
        v_new[:BASE_DOFS] += np.linalg.solve(ag[:, :BASE_DOFS], momentum - ag @ v_new)
        return v_new

    # -- constraints ---------------------------------------------------------------------------
    def _resolve_constraints(self, q: np.ndarray, v: np.ndarray, force: np.ndarray, h: float
                             ) -> tuple[np.ndarray, np.ndarray]:
        scalars = self._params[1]
        scalars[:] = (self.friction, self.slop, self.erp, self.margin, self.max_iterations,
                      self.tolerance)
        v_new, v_corr, stats = kernel.constrained_step(
            q, v, self.data.M, force, self.data.J, h, self._params, self._tree_arrays,
            self._point_arrays, self._box_arrays, self._terrain_arrays, self._limits,
            self._warm_contacts, self._warm_limits, self._forces)
        self.last_report = StepReport(
            int(stats[kernel.N_CONTACTS]), int(stats[kernel.N_LIMITS]),
            int(stats[kernel.ITERATIONS]),
            float(stats[kernel.RESIDUAL]), int(stats[kernel.CORRECTION_ITERATIONS]),
            float(stats[kernel.MAX_PENETRATION]))
        return v_new, v_corr

    # -- readouts ------------------------------------------------------------------------------
    def mechanical_energy(self) -> float:
        """Kinetic plus potential energy T + V [J] of the current state (armature in T)."""
        model, data = self.model, self.data
        mass = pin.crba(model, data, self._q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        return 0.5 * self._v @ mass @ self._v + pin.computePotentialEnergy(model, data, self._q)

    def penetration(self) -> float:
        """Deepest penetration [m] of any robot primitive into the terrain at the current state."""
        rot, pos = self._tree.placements(self._q)
        phi = self._terrain.detect(self._points.world(rot, pos), self._points.radius, 0.0)[4]
        t, b = self._terrain, self._boxes
        edge_phi = detect_edges(rot, pos, b.joint, b.rotation, b.translation, b.half,
                                t.box_center, t.box_rotation, t.box_half, 0.0)[5]
        deepest = min(phi.min(initial=0.0), edge_phi.min(initial=0.0))
        return max(0.0, -float(deepest))


def _check_finite(what: str, array: ArrayLike) -> None:
    if not np.all(np.isfinite(array)):
        raise SimulationError(f'{what} contains NaN or inf: {np.asarray(array)}')
