# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Joint commands on ``/joint_commands`` (sensor_msgs/JointState): validation and the safe command.

A command names every joint once (any order) and gives ``effort``: joint torques [N m], one per
name. ``position`` [rad] and ``velocity`` [rad/s] targets are optional (empty, or one per name),
for servos that close their own loop. Its ``header.stamp`` is the stamp of the state it was
computed from: the hardware applies it only to that tick. Anything else is rejected with one of
:data:`REASONS` and counted; a rejected command is never applied.

The gains of those targets come on ``/joint_command_gains`` (also a JointState, every joint
named once): ``position`` = stiffness kp [N m/rad], ``velocity`` = damping kd [N m s/rad], both
required, finite and non-negative (:func:`parse_gains`).
"""
from dataclasses import dataclass

import numpy as np

from rotation_control.errors import ControlError

REASONS = ('wrong_count', 'unknown_names', 'duplicate_names', 'field_length', 'not_finite',
           'negative', 'late', 'future')


class CommandRejected(ControlError):
    """A joint command that must not be applied; `reason` is one of :data:`REASONS`."""

    def __init__(self, reason, message):
        super().__init__(message)
        self.reason = reason


@dataclass(frozen=True)
class JointCommand:
    """A validated command in the robot's joint order.

    Attributes:
        stamp_ns: stamp of the state it answers [ns].
        tau: joint torques [N m], shape (na,).
        position: target angles [rad], shape (na,), or None.
        velocity: target rates [rad/s], shape (na,), or None.
    """

    stamp_ns: int
    tau: np.ndarray
    position: np.ndarray = None
    velocity: np.ndarray = None


def _order(names, joint_names):
    """Index array putting a message's `names` in the robot's order (None if already so)."""
    n = len(joint_names)
    if len(names) != n:
        raise CommandRejected('wrong_count',
                              f'message names {len(names)} joints, the robot has {n}')
    unknown = sorted(set(names) - set(joint_names))
    if unknown:
        raise CommandRejected('unknown_names',
                              f"message names unknown joints: {', '.join(unknown)}")
    if len(set(names)) != n:
        raise CommandRejected('duplicate_names', 'message names a joint more than once')
    return None if tuple(names) == tuple(joint_names) else np.array(
        [names.index(j) for j in joint_names])


def parse_gains(msg, joint_names):
    """Gains in the robot's order from a ``/joint_command_gains`` JointState.

    Returns (kp [N m/rad], kd [N m s/rad]); raises CommandRejected on a wrong or repeated name, a
    missing, non-finite or negative gain.
    """
    order = _order(list(msg.name), joint_names)
    out = []
    for field, what in (('position', 'kp'), ('velocity', 'kd')):
        values = np.asarray(getattr(msg, field), dtype=float)
        if values.size != len(joint_names):
            raise CommandRejected('field_length', f'gains {field} ({what}) has {values.size} '
                                  f'values for {len(joint_names)} names')
        if not np.all(np.isfinite(values)):
            raise CommandRejected('not_finite', f'gains {field} ({what}) contains NaN or inf')
        if np.any(values < 0):
            raise CommandRejected('negative', f'gains {field} ({what}) has a negative value')
        out.append(values if order is None else values[order])
    return tuple(out)


def parse_command(msg, joint_names, stamp_ns):
    """Validate a JointState command against the robot's `joint_names`; return a JointCommand.

    Raises:
        CommandRejected: wrong joint count, unknown or repeated names, a field whose length is
            not that of ``name``, a NaN or inf anywhere.
    """
    names = list(msg.name)
    n = len(joint_names)
    order = _order(names, joint_names)
    fields = {}
    for field in ('effort', 'position', 'velocity'):
        values = np.asarray(getattr(msg, field), dtype=float)
        if field == 'effort' and values.size != n or values.size not in (0, n):
            required = ' (effort is required)' if field == 'effort' else ''
            raise CommandRejected('field_length', f'command {field} has {values.size} values '
                                  f'for {n} names{required}')
        if not np.all(np.isfinite(values)):
            raise CommandRejected('not_finite', f'command {field} contains NaN or inf')
        fields[field] = values if values.size else None

    def ordered(a):
        return a if a is None or order is None else a[order]

    return JointCommand(stamp_ns=int(stamp_ns), tau=ordered(fields['effort']),
                        position=ordered(fields['position']), velocity=ordered(fields['velocity']))


def check_tick(command, tick_ns):
    """Raise CommandRejected unless `command` answers the state of stamp `tick_ns`."""
    if command.stamp_ns < tick_ns:
        raise CommandRejected('late', f'command for t = {command.stamp_ns * 1e-9:.4f} s arrived '
                              f'at tick t = {tick_ns * 1e-9:.4f} s')
    if command.stamp_ns > tick_ns:
        raise CommandRejected('future', f'command stamped t = {command.stamp_ns * 1e-9:.4f} s is '
                              f'ahead of tick t = {tick_ns * 1e-9:.4f} s')


def safe_torque(joint_velocity, damping, effort_limit):
    """The safe command: joint damping tau = -d q_dot [N m], within the effort limits."""
    tau = -float(damping) * np.asarray(joint_velocity, dtype=float)
    tau[~np.isfinite(tau)] = 0.0
    return np.clip(tau, -effort_limit, effort_limit)
