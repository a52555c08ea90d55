# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""MuJoCo backend: the reference simulator, stepped at the control rate with a zero-order hold.

State conversion to pinocchio conventions (tested against pinocchio in test_mujoco_backend.py):
    qpos = (p, quat (w, x, y, z), joints in MuJoCo's order)
        -> q = (p, quat (x, y, z, w), joints in pinocchio's order);
    qvel = (linear velocity of the base origin in the WORLD frame, angular velocity in the BASE
        frame, joint rates) -> v = (R^T v_world, w_base, joint rates).
MuJoCo's own warnings (bad qacc, which make it reset the state silently) raise SimulationError.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np
import pinocchio as pin

from rotation_control.errors import SimulationError
from rotation_control.sim.backend_interface import (DEFAULT_CONTROL_DT, ContactForces,
                                                    SimBackend, SimState, actuator_torque)
from rotation_control.sim.mujoco_scene import FREE_JOINT, build_spec, compile_spec

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from rotation_control.model import RobotModel

WATCHED_WARNINGS = ('mjWARN_BADQACC', 'mjWARN_BADQPOS', 'mjWARN_BADQVEL', 'mjWARN_BADCTRL',
                    'mjWARN_CONTACTFULL', 'mjWARN_CNSTRFULL')
_WATCHED_INDICES = tuple(int(getattr(mujoco.mjtWarning, w)) for w in WATCHED_WARNINGS)


class MujocoBackend(SimBackend):
    """The robot in MuJoCo on a ground plane.

    Args:
        robot: :class:`rotation_control.model.RobotModel`.
        control_dt: control period [s]; torques are held for this long.
        max_physics_dt: largest MuJoCo timestep [s]; the actual one divides control_dt evenly.
        spec: an ``MjSpec`` to use instead of :func:`build_spec` (custom scenes).
    """

    def __init__(self, robot: RobotModel, control_dt: float = DEFAULT_CONTROL_DT,
                 max_physics_dt: float = 0.002, spec: Any = None) -> None:
        super().__init__(robot, control_dt)
        self.substeps = max(1, math.ceil(control_dt / max_physics_dt - 1e-9))
        self.physics_dt = control_dt / self.substeps
        self.spec = spec if spec is not None else build_spec(robot, self.physics_dt)
        self.spec.option.timestep = self.physics_dt
        self.model = compile_spec(self.spec, robot)
        self.data = mujoco.MjData(self.model)
        free = self.model.joint(FREE_JOINT)
        self._qpos0, self._qvel0 = int(free.qposadr[0]), int(free.dofadr[0])
        joints = [self.model.joint(name) for name in robot.joint_names]
        self._qpos_idx = np.array([int(j.qposadr[0]) for j in joints], dtype=int)
        self._qvel_idx = np.array([int(j.dofadr[0]) for j in joints], dtype=int)
        self._act_idx = np.array([self.model.actuator(name).id for name in robot.joint_names],
                                 dtype=int)
        self._geom_ids = np.array([self.model.geom(name).id for name in robot.contact_names],
                                  dtype=int)
        self._geom_to_contact = {int(g): k for k, g in enumerate(self._geom_ids)}
        self._body_of_link: dict[str, int] = {}
        self._warnings = np.zeros(len(WATCHED_WARNINGS), dtype=int)
        self.reset(robot.configuration(np.zeros(robot.na)))

    # -- conversions ---------------------------------------------------------------------------
    def qpos_from_q(self, q: np.ndarray) -> np.ndarray:
        """MuJoCo qpos from a pinocchio configuration q."""
        qpos = self.model.qpos0.copy()
        a = self._qpos0
        qpos[a:a + 3] = q[:3]
        qpos[a + 3] = q[6]
        qpos[a + 4:a + 7] = q[3:6]
        qpos[self._qpos_idx] = q[7:]
        return qpos

    def qvel_from_v(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """MuJoCo qvel from pinocchio (q, v)."""
        qvel = np.zeros(self.model.nv)
        rot = _rotation_xyzw(q[3:7])
        a = self._qvel0
        qvel[a:a + 3] = rot @ v[:3]
        qvel[a + 3:a + 6] = v[3:6]
        qvel[self._qvel_idx] = v[6:]
        return qvel

    def q_from_qpos(self, qpos: np.ndarray) -> np.ndarray:
        """Pinocchio configuration q from MuJoCo qpos (quaternion normalised)."""
        a = self._qpos0
        quat_wxyz = qpos[a + 3:a + 7] / np.linalg.norm(qpos[a + 3:a + 7])
        return np.concatenate([qpos[a:a + 3], quat_wxyz[1:], quat_wxyz[:1], qpos[self._qpos_idx]])

    def v_from_qvel(self, q: np.ndarray, qvel: np.ndarray) -> np.ndarray:
        """Pinocchio velocity v from MuJoCo qvel at configuration q."""
        rot = _rotation_xyzw(q[3:7])
        a = self._qvel0
        return np.concatenate([rot.T @ qvel[a:a + 3], qvel[a + 3:a + 6], qvel[self._qvel_idx]])

    # -- SimBackend ----------------------------------------------------------------------------
    def reset(self, q: np.ndarray, v: np.ndarray | None = None, t: float = 0.0) -> None:
        """Set the state to (q, v) at time t and run forward kinematics."""
        q = np.asarray(q, dtype=float)
        v = np.zeros(self.robot.nv) if v is None else np.asarray(v, dtype=float)
        _check_finite('reset q', q)
        _check_finite('reset v', v)
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = self.qpos_from_q(q)
        self.data.qvel[:] = self.qvel_from_v(q, v)
        self.data.time = t
        mujoco.mj_forward(self.model, self.data)
        self._warnings[:] = self._warning_counts()
        self._applied = np.zeros(self.robot.na)

    def step(self, tau: np.ndarray,
             feedback: Callable[[np.ndarray, np.ndarray], ArrayLike] | None = None) -> None:
        """Hold the torque command `tau` [N m] for one control period.

        The command (whole counts within the command range, :func:`actuator_torque`) goes through
        the actuators' torque-speed envelope (:mod:`rotation_control.model.actuator`) at the joint
        speed of every physics substep: a servo's back-EMF acts within the control period.
        With `feedback`, a function of the joint angles and rates (q [rad], v [rad/s], shape
        (na,)) returning joint torques [N m], the command is instead ``feedback(q, v)`` taken
        anew at the start of each physics substep: a servo closing its own position loop faster
        than the control rate (:meth:`rotation_control.servo.physics.SimulatorPhysics.apply_law`).
        """
        tau = np.asarray(tau, dtype=float)
        if tau.shape != (self.robot.na,):
            raise SimulationError(f'torque vector has shape {tau.shape}, expected ({self.robot.na},)')
        _check_finite('torque command', tau)
        command = actuator_torque(self.robot, tau)
        clip = self.robot.actuators.clip
        ctrl, act_idx = self.data.ctrl, self._act_idx
        qpos_idx, qvel_idx = self._qpos_idx, self._qvel_idx
        applied = np.zeros(self.robot.na)
        for _ in range(self.substeps):
            if feedback is not None:
                law = np.asarray(feedback(self.data.qpos[qpos_idx], self.data.qvel[qvel_idx]),
                                 dtype=float)
                _check_finite('servo feedback torque', law)
                command = actuator_torque(self.robot, law)
            torque = clip(command, self.data.qvel[qvel_idx])
            ctrl[act_idx] = torque
            applied += torque
            mujoco.mj_step(self.model, self.data)
        self._applied = applied / self.substeps
        # Once per control period: MuJoCo counts every warning (and the reset it makes), so none
        # within the period is missed, and checking after each substep cost ~0.45 ms a tick.
        self._raise_on_warning()
        self.data.xfrc_applied[:] = 0.0

    def state(self) -> SimState:
        """Current state in pinocchio conventions."""
        q = self.q_from_qpos(self.data.qpos)
        return SimState(t=float(self.data.time), q=q, v=self.v_from_qvel(q, self.data.qvel))

    def applied_torque(self) -> np.ndarray:
        """Joint torques [N m] the actuators gave in the last step (through the envelope).

        Mean over its physics substeps, shape (na,).
        """
        return self._applied.copy()

    def contact_forces(self) -> ContactForces:
        """World-frame force on each candidate contact geometry from the environment."""
        forces = np.zeros((len(self._geom_ids), 3))
        wrench = np.zeros(6)
        for i in range(self.data.ncon):
            con = self.data.contact[i]
            k1, k2 = self._geom_to_contact.get(con.geom1), self._geom_to_contact.get(con.geom2)
            if k1 is None and k2 is None:
                continue
            mujoco.mj_contactForce(self.model, self.data, i, wrench)
            # wrench is in the contact frame (rows of con.frame), acting from geom1 on geom2.
            f_world = con.frame.reshape(3, 3).T @ wrench[:3]
            if k2 is not None:
                forces[k2] += f_world
            if k1 is not None:
                forces[k1] -= f_world
        return ContactForces(names=self.robot.contact_names, forces=forces)

    def apply_impulse(self, link: str, impulse: np.ndarray) -> None:
        """Apply a world-frame impulse [N s] at the CM of `link`, spread over the next control period."""
        body = self.model.body(link).id
        self.data.xfrc_applied[body, :3] = np.asarray(impulse, dtype=float) / self.control_dt

    # -- checks --------------------------------------------------------------------------------
    def _warning_counts(self) -> np.ndarray:
        warning = self.data.warning
        return np.array([warning[i].number for i in _WATCHED_INDICES])

    def _raise_on_warning(self) -> None:
        counts = self._warning_counts()
        new = np.flatnonzero(counts > self._warnings)
        if new.size:
            self._warnings[:] = counts
            names = ', '.join(WATCHED_WARNINGS[i] for i in new)
            raise SimulationError(f'MuJoCo warned {names} at t = {self.data.time:.4f} s (it would '
                                  'have reset the state); the simulation is unstable: lower the '
                                  'timestep or the gains, or check the commands')
        if not np.all(np.isfinite(self.data.qacc)):
            raise SimulationError(f'MuJoCo produced a non-finite acceleration at t = {self.data.time:.4f} s')


def _rotation_xyzw(quat_xyzw: ArrayLike) -> np.ndarray:
    return pin.Quaternion(np.asarray(quat_xyzw, dtype=float)).normalized().matrix()


def _check_finite(what: str, array: ArrayLike) -> None:
    if not np.all(np.isfinite(array)):
        raise SimulationError(f'{what} contains NaN or inf: {np.asarray(array)}')
