# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Push recovery: the largest horizontal impulse to the torso the standing controller survives.

A trial: stand for `settle` s, apply a horizontal impulse [N s] at the torso's CM (the robot
config's `push_link`, else its heaviest link) in one control period, run `recover` s more. It is
survived when, after the push, nothing but the feet touches the ground and the robot ends with
its base at rest and its CM within 30% of its standing height. For each direction the largest
survived impulse is found by bisection.
"""
import numpy as np
import pinocchio as pin

from rotation_control.behaviors import make_behavior
from rotation_control.behavior_runner import Runner
from rotation_control.sim import make_backend

DIRECTIONS_DEG = (0, 45, 90, 135, 180, 225, 270, 315)  # 0 = forward (+x), 90 = left (+y)


def push_link(robot):
    """The link pushed: the robot config's ``push_link``, else the heaviest link (the torso)."""
    if robot.push_link:
        return robot.push_link
    model = robot.model
    masses = {model.names[j]: model.inertias[j].mass for j in range(1, model.njoints)}
    joint = max(masses, key=masses.get)
    return next(f.name for f in robot.model.frames
                if f.type == pin.FrameType.BODY and robot.model.names[f.parentJoint] == joint)


def push_trial(robot, sim, impulse, link=None, settle=1.0, recover=2.5):
    """Run one trial; returns (survived, run log)."""
    link = push_link(robot) if link is None else link
    behavior = make_behavior('stand', robot)
    backend = make_backend(sim, robot)
    runner = Runner(robot, backend, behavior, meta={'sim': sim, 'push_Ns': list(impulse)})
    runner.reset()
    n_settle = int(round(settle / backend.control_dt))
    n_total = n_settle + int(round(recover / backend.control_dt))
    for k in range(n_total):
        if k == n_settle:
            backend.apply_impulse(link, impulse)
        runner.tick()
    log = runner.recorder.arrays()
    return survived(robot, log, n_settle), log


def survived(robot, log, push_tick):
    """True if only the feet touched after the push and the robot ends upright, its base at rest."""
    feet = robot.foot_contacts
    others = np.ones(len(robot.contacts), dtype=bool)
    others[feet] = False
    forces = np.linalg.norm(log['contact_forces'][push_tick:], axis=2)
    touched_other = bool((forces[:, others] > 1e-6).any())
    height0 = log['com'][push_tick - 1, 2]
    upright = log['com'][-1, 2] > 0.7 * height0
    # at rest: the base still (0.2 rad/s; 0.35 body heights/s, 0.2 m/s on RC-1); a hand still
    # swinging at the end does not make a fall
    at_rest = (np.abs(log['v'][-1, 3:6]).max() < 0.2
               and np.abs(log['v'][-1, :3]).max() < 0.35 * robot.height)
    return (not touched_other) and upright and at_rest


def largest_impulse(robot, sim, direction_deg, high=None, iterations=6):
    """Bisection for the largest survived impulse [N s] in a horizontal direction.

    Up to `high` (default: the impulse that would give the whole body 1 m/s).
    """
    high = 1.0 * robot.mass if high is None else high
    unit = np.array([np.cos(np.radians(direction_deg)), np.sin(np.radians(direction_deg)), 0.0])
    lo, hi = 0.0, high
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        ok, _ = push_trial(robot, sim, mid * unit)
        lo, hi = (mid, hi) if ok else (lo, mid)
    return lo


def push_recovery(robot, sim='mujoco', directions=DIRECTIONS_DEG, iterations=6):
    """Largest survived impulse [N s] per direction [deg]."""
    return {int(d): round(largest_impulse(robot, sim, d, iterations=iterations), 3)
            for d in directions}
