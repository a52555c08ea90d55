# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Joint commands for the servo bus, their validation, and their encoding as Goal values.

A :class:`Command` holds joint torques `tau` [N·m], shape (n,), and, for joints in current-based
position mode, goal angles `q` [rad] and rates `v` [rad/s] with the loop's stiffness `kp`
[N·m/rad] and damping `kd` [N·m·s/rad], each shape (n,) (see
:mod:`rotation_control.control.servo_targets`: such targets make the servo's own loop produce
`tau`). The servo's loop is tau = kp (q_goal - q) - kd dq/dt, with no velocity input, so the angle
written is :func:`servo_goal_angles`, q_goal = q + kd v / kp: the loop then makes
kp (q - q_now) + kd (v - dq/dt), the law the targets were made for.
A command with a non-finite value, the wrong shape, a torque beyond the servo's stall torque, an
angle outside the joint's position limits or a gain its register cannot hold is refused:
:func:`check_command` names the reason and nothing reaches the bus.
"""
from dataclasses import dataclass

import numpy as np

from rotation_control.errors import ServoError
from rotation_control.servo import units
from rotation_control.servo.control_table import OperatingMode
from rotation_control.servo.protocol import le

REASONS = ('wrong_size', 'not_finite', 'beyond_limits')


class CommandError(ServoError):
    """A command was refused; `reason` is one of :data:`REASONS`."""

    def __init__(self, reason, message):
        super().__init__(message)
        self.reason = reason


@dataclass(frozen=True)
class Command:
    """Joint torques `tau` [N·m].

    Goal angles `q` [rad], rates `v` [rad/s], stiffness `kp` [N·m/rad] and damping `kd`
    [N·m·s/rad], each shape (n,) or None.
    """

    tau: np.ndarray
    q: np.ndarray = None
    v: np.ndarray = None
    kp: np.ndarray = None
    kd: np.ndarray = None

    @property
    def has_gains(self):
        """True when the command carries the position loop's gains."""
        return self.kp is not None


def check_command(command, joints):
    """Raise :class:`CommandError` unless `command` is safe to send to `joints`."""
    n = len(joints)
    tau = np.asarray(command.tau, dtype=float)
    if tau.shape != (n,):
        raise CommandError('wrong_size', f'torque command has shape {tau.shape}, expected ({n},)')
    if not np.all(np.isfinite(tau)):
        bad = [j.name for j, x in zip(joints, tau) if not np.isfinite(x)]
        raise CommandError('not_finite', f'non-finite torque for {", ".join(bad)}')
    limits = np.array([j.max_torque for j in joints])
    if np.any(np.abs(tau) > limits):
        bad = [f'{j.name} ({x:.3g} N·m > {j.max_torque:.3g})'
               for j, x in zip(joints, tau) if abs(x) > j.max_torque]
        raise CommandError('beyond_limits', f'torque beyond the limit for {", ".join(bad)}')
    if any(j.mode == OperatingMode.CURRENT_BASED_POSITION for j in joints):
        for name in ('v', 'kp', 'kd'):
            _check_vector(getattr(command, name), name, n, required=False)
        if (command.kp is None) != (command.kd is None):
            raise CommandError('wrong_size', 'a command carries both gains (kp, kd) or neither')
        if command.has_gains:
            _check_gains(command.kp, command.kd, joints)
        _check_positions(servo_goal_angles(command, n), joints)


def _check_vector(values, name, n, required=True):
    if values is None and not required:
        return
    shape = None if values is None else np.asarray(values).shape
    if shape != (n,):
        raise CommandError('wrong_size', f'command {name} has shape {shape}, expected ({n},)')
    if not np.all(np.isfinite(np.asarray(values, dtype=float))):
        raise CommandError('not_finite', f'non-finite command {name}')


def _check_gains(kp, kd, joints):
    bad = []
    for j, p, d in zip(joints, kp, kd):
        top_p = units.p_gain_to_stiffness(units.GAIN_MAX, j.model)
        top_d = units.d_gain_to_damping(units.GAIN_MAX, j.model)
        if not (0.0 <= p <= top_p and 0.0 <= d <= top_d):
            bad.append(f'{j.name} (kp {p:.4g} of [0, {top_p:.4g}] N·m/rad, kd {d:.4g} of '
                       f'[0, {top_d:.4g}] N·m·s/rad)')
    if bad:
        raise CommandError('beyond_limits', f'gains the servo cannot hold: {", ".join(bad)}')


def servo_goal_angles(command, n=None):
    """The Goal Position angles [rad] of `command`.

    Q + kd v / kp where a joint has a stiffness and a rate target (the servo's loop has no velocity
    input), else q.
    """
    n = len(command.tau) if n is None else n
    _check_vector(command.q, 'q', n)
    q = np.asarray(command.q, dtype=float)
    if command.v is None or not command.has_gains:
        return q
    kp, kd = np.asarray(command.kp, float), np.asarray(command.kd, float)
    lead = np.divide(kd * np.asarray(command.v, float), kp, out=np.zeros(n), where=kp > 0)
    return q + lead


def _check_positions(q, joints):
    bad = [f'{j.name} ({x:.3g} rad outside [{j.position_limits[0]:.3g}, '
           f'{j.position_limits[1]:.3g}])'
           for j, x in zip(joints, q) if not j.position_limits[0] <= x <= j.position_limits[1]]
    if bad:
        raise CommandError('beyond_limits',
                           f'goal position beyond the limits for {", ".join(bad)}')


def encode_currents(tau, joints):
    """{id: 2 bytes of Goal Current} for torques `tau` [N·m] (current-control mode)."""
    return {j.id: le(_current(x, j), 2) for j, x in zip(joints, tau)}


def encode_positions(tau, q, present_ticks, joints):
    """{id: 18 bytes of Goal Current..Goal Position} (addresses 102..119).

    Current-based position joints get goal angle `q` [rad] and, as the loop's current limit, the
    current of their stall torque (the loop's own output is the torque; see the module doc);
    current-mode joints get their torque `tau` and their present position (ignored by the servo
    in that mode). Goal Velocity and the profile are 0 (no profile).
    """
    out = {}
    for k, j in enumerate(joints):
        if j.mode == OperatingMode.CURRENT_BASED_POSITION:
            current = abs(_current(j.max_torque, j))
            ticks = units.rad_to_ticks(q[k], j.direction, j.offset)
        else:
            current, ticks = _current(tau[k], j), present_ticks[j.id]
        out[j.id] = le(current, 2) + bytes(12) + le(ticks, 4)
    return out


def encode_gains(kp, kd, joints):
    """{id: 6 bytes of Position D, I and P Gain} for stiffness `kp` and damping `kd`.

    `kp` in [N·m/rad], `kd` in [N·m·s/rad]; the gains are at addresses 80..85, with I = 0.
    """
    return {j.id: le(units.damping_to_d_gain(d, j.model), 2) + le(0, 2)
            + le(units.stiffness_to_p_gain(p, j.model), 2) for j, p, d in zip(joints, kp, kd)}


def _current(tau, joint):
    counts = units.torque_to_current(tau, joint.model, joint.direction)
    limit = joint.model.current_limit
    return max(-limit, min(limit, counts))
