# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Position targets with gains for servos that close their own loop: torque-consistent targets.

Not in the paper, whose actuators are torque sources. A servo in current-based position mode
runs its own loop, tau_s = kp (q* - q) + kd (v* - v), many times per control period. Over one
step of length h the QP plans the joint motion q(s) = q + v s + a s^2 / 2, v(s) = v + a s
(0 <= s <= h) with torques tau. The targets

    v* = v + a h / 2,        q* = q + v h / 2 + a h^2 / 6 + tau / kp

are the planned motion's mean rate and mean angle, offset by tau / kp. Along the planned motion
the loop's torque then averages to the QP's over the step,

    (1/h) int_0^h kp (q* - q(s)) + kd (v* - v(s)) ds = kp (q* - q_mean) + kd (v* - v_mean) = tau,

and any departure from that motion meets the loop's stiffness and damping. A joint with kp = 0
gets the planned angle after the step (no offset: its servo makes no torque from it). Angles
are clipped to the joint limits; a clipped joint's loop makes less than tau (counted).
"""
from dataclasses import dataclass

import numpy as np

from rotation_control._jit import njit
from rotation_control.errors import ConfigError, unknown_choice


@dataclass(frozen=True)
class ServoGains:
    """Stiffness `kp` [N·m/rad] and damping `kd` [N·m·s/rad] of each joint's position loop.

    Shape (na,), in the robot's joint order.
    """

    kp: np.ndarray
    kd: np.ndarray

    @classmethod
    def from_config(cls, robot, config=None):
        """Gains of ``servo_gains`` in config/wbc.yaml.

        `kp`, `kd` for every joint, and `joints: {name: {kp:, kd:}}` for the ones that differ.
        """
        config = dict(config or {})
        kp = np.full(robot.na, float(config.get('kp', 0.0)))
        kd = np.full(robot.na, float(config.get('kd', 0.0)))
        for name, entry in (config.get('joints') or {}).items():
            if name not in robot.joint_names:
                raise unknown_choice('servo_gains joint', name, robot.joint_names)
            k = robot.joint_names.index(name)
            kp[k] = float(entry.get('kp', kp[k]))
            kd[k] = float(entry.get('kd', kd[k]))
        if not (np.all(np.isfinite(kp)) and np.all(np.isfinite(kd))
                and np.all(kp >= 0) and np.all(kd >= 0)):
            raise ConfigError('servo_gains: kp [N·m/rad] and kd [N·m·s/rad] must be finite and '
                              f'non-negative; got kp {kp.tolist()}, kd {kd.tolist()}')
        kp.setflags(write=False)
        kd.setflags(write=False)
        return cls(kp, kd)


def torque_consistent_targets(q, v, a, tau, h, gains, lower, upper):
    """(q* [rad], v* [rad/s], clipped) for joints at angles `q`, rates `v`.

    Planned accelerations `a` [rad/s^2] and torques `tau` [N·m] over a step `h` [s] (module doc);
    each (na,), and `clipped` the number of targets the joint limits `lower`, `upper` cut back.
    """
    position, velocity = np.empty(len(q)), np.empty(len(q))
    clipped = _targets(q, v, a, tau, float(h), gains.kp, lower, upper, position, velocity)
    return position, velocity, int(clipped)


@njit
def _targets(q, v, a, tau, h, kp, lower, upper, position, velocity):
    """The module doc's targets into `position` and `velocity`.

    Returns how many were clipped (compiled: a control tick's output stage, one loop instead of a
    dozen numpy calls).
    """
    clipped = 0
    for i in range(q.shape[0]):
        velocity[i] = v[i] + 0.5 * h * a[i]
        if kp[i] > 0.0:
            wanted = q[i] + 0.5 * h * v[i] + h * h / 6.0 * a[i] + tau[i] / kp[i]
        else:
            wanted = q[i] + h * v[i] + 0.5 * h * h * a[i]
        position[i] = min(max(wanted, lower[i]), upper[i])
        if position[i] != wanted:
            clipped += 1
    return clipped
