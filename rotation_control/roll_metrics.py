# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Success figures of a rolling run log (the forward roll's acceptance criteria).

Revolutions are counted from the integrated excursion about the roll axis (one per 2 pi). A roll
*cycle* is delimited independently of the excursion, by the feet: it runs from one push-off (the
end of a stance in which the feet carried at least half the body weight for a while) to the next.
Each cycle should advance the excursion by 2 pi; `cycle_advance_rad` lists the advances.
"""
import numpy as np


def cycle_times(t, roll):
    """Times [s] at which the roll excursion [rad] first reaches 2 pi k, k = 1, 2, ..."""
    times = []
    k = 1
    for i in range(1, len(t)):
        while roll[i] >= 2 * np.pi * k > roll[i - 1]:
            frac = (2 * np.pi * k - roll[i - 1]) / (roll[i] - roll[i - 1])
            times.append(float(t[i - 1] + frac * (t[i] - t[i - 1])))
            k += 1
    return times


def push_off_times(log, robot, stance_load=0.5, min_stance=0.15, off_load=0.05, min_off=0.3):
    """Times [s] at which the feet leave the ground after a stance, to roll.

    A stance is an interval in which the feet's normal force is at least `stance_load` body
    weights for at least `min_stance` s; its push-off is the first time after it that the load
    falls below `off_load`, provided it then stays below `stance_load` for `min_off` s (a hop or a
    rock on the feet is not a push-off into a roll).
    """
    feet = robot.foot_contacts
    load = log['contact_forces'][:, feet, 2].sum(1) / (robot.mass * np.linalg.norm(robot.gravity))
    t = log['t']
    times, stance_since, in_stance = [], None, False
    for i in range(len(t)):
        if load[i] >= stance_load:
            stance_since = t[i] if stance_since is None else stance_since
            in_stance = in_stance or t[i] - stance_since >= min_stance
        elif load[i] < off_load:
            later = (t >= t[i]) & (t < t[i] + min_off)
            if in_stance and t[i] + min_off <= t[-1] and np.all(load[later] < stance_load):
                times.append(float(t[i]))
                stance_since, in_stance = None, False
            elif not in_stance:
                stance_since = None
    return times


def roll_report(log, robot, axis=1, joint_tolerance=0.01):
    """Figures of a roll: cycles, out-of-plane excursion, limits, head load.

    Args:
        log: a run log (dict of arrays).
        robot: the robot model.
        axis: world axis of the roll (1 = y, a forward roll).
        joint_tolerance: [rad] allowed beyond a position limit before it counts as exceeded
            (MuJoCo's joint limits are soft constraints that an impact presses in by millimetres).
    """
    t, phi = log['t'], log['phi']
    roll = phi[:, axis]
    out_of_plane = np.delete(phi, axis, axis=1)
    times = cycle_times(t, roll)
    q = log['q'][:, 7:]
    below = np.maximum(robot.lower - q, 0).max()
    above = np.maximum(q - robot.upper, 0).max()
    tau = log['tau']
    heads = [k for k, c in enumerate(robot.contacts) if c.is_head]
    weight = robot.mass * 9.81
    head_load = (np.linalg.norm(log['contact_forces'][:, heads], axis=2).max() / weight
                 if heads else 0.0)
    pushes = push_off_times(log, robot)
    at_push = np.interp(pushes, t, roll) if pushes else np.array([])
    advance = np.diff(at_push)
    return {
        'revolutions': len(times),
        'revolution_times_s': [round(x, 3) for x in times],
        'push_off_times_s': [round(x, 3) for x in pushes],
        'cycle_advance_rad': [round(float(a), 3) for a in advance],
        'cycles': int(advance.size),
        'max_cycle_advance_error': (float(np.abs(advance / (2 * np.pi) - 1).max())
                                    if advance.size else None),
        'cycle_durations_s': [round(b - a, 3) for a, b in zip(pushes[:-1], pushes[1:])],
        'roll_excursion_rad': float(roll[-1]),
        'max_out_of_plane_deg': float(np.degrees(np.abs(out_of_plane).max())),
        'max_joint_limit_violation_rad': float(max(below, above)),
        'joint_limits_ok': bool(max(below, above) <= joint_tolerance),
        'max_effort_ratio': float((np.abs(tau) / robot.effort_limit).max()),
        'max_head_load_body_weights': float(head_load),
        # a recording may lack a tick's QP status (NaN: the last tick, cut by a stop): not counted
        'qp_failures': int(np.nansum(1 - log['qp_ok'])) if 'qp_ok' in log else 0,
    }


def _longest_run(mask, t):
    """Longest duration [s] of consecutive True ticks of `mask` (ticks of length dt)."""
    if not mask.any():
        return 0.0
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    padded = np.concatenate([[False], mask, [False]]).astype(int)
    edges = np.flatnonzero(np.diff(padded))
    return float((edges[1::2] - edges[::2]).max() * dt)


def roll_checks(log, robot, n_cycles=5, axis=1, advance_tolerance=0.10, max_out_of_plane_deg=10.0,
                max_head_load=0.10, back_contacts=None, back_load=0.02600428550625143, stall_ratio=0.25,
                max_stall_s=0.3, tumble_ratio=2.5, joint_tolerance=0.01, omega_target=None):
    """The forward roll's acceptance checks (issue 17, nominal), each named, with its figure.

    Args:
        log: a run log (dict of arrays).
        robot: the robot model.
        n_cycles: cycles (push-off to push-off, :func:`push_off_times`) needed.
        axis: world axis of the roll (1 = y).
        advance_tolerance: each cycle advances the roll excursion by 2 pi within this fraction.
        max_out_of_plane_deg: out-of-plane excursion bound [deg] (strict).
        max_head_load: largest head contact force [body weights].
        back_contacts: contact names on the back, shoulders or pelvis; each cycle needs one of
            them carrying more than `back_load` [body weights] (0.026: RC-1's 1 N); None leaves this
            check out.
        stall_ratio, max_stall_s: after the first push-off, omega about the axis may be below
            ``stall_ratio`` x target only in stretches of at most `max_stall_s` [s].
        tumble_ratio: omega about the axis stays <= ``tumble_ratio`` x target.
        joint_tolerance: [rad] past a position limit still counted within it (MuJoCo's soft limits).
        omega_target: target omega about the axis [rad/s]; the log's ``omega_target`` by default.

    Returns:
        {name: {'passed': bool, 'value': float, 'limit': float}}: ``cycles``, ``cycle_advance``
        (largest relative error), ``out_of_plane_deg``, ``head_load``, ``back_contact`` (cycles
        without one), ``stall_s`` (longest stall), ``tumble`` (largest omega over target),
        ``qp_failures``, ``effort`` (largest |tau| over the limit), ``joint_limits`` [rad].
    """
    report = roll_report(log, robot, axis=axis, joint_tolerance=joint_tolerance)
    t = np.asarray(log['t'])
    if omega_target is None:
        target = np.asarray(log['omega_target'])[:, axis] if 'omega_target' in log else None
    else:
        target = np.full(len(t), float(omega_target))
    omega = np.asarray(log['omega'])[:, axis]
    checks = {}

    def check(name, value, limit, passed):
        checks[name] = {'passed': bool(passed), 'value': float(value), 'limit': float(limit)}

    check('cycles', report['cycles'], n_cycles, report['cycles'] >= n_cycles)
    error = report['max_cycle_advance_error']
    check('cycle_advance', np.inf if error is None else error, advance_tolerance,
          error is not None and report['cycles'] >= 1 and error <= advance_tolerance)
    check('out_of_plane_deg', report['max_out_of_plane_deg'], max_out_of_plane_deg,
          report['max_out_of_plane_deg'] < max_out_of_plane_deg)
    check('head_load', report['max_head_load_body_weights'], max_head_load,
          report['max_head_load_body_weights'] <= max_head_load)
    pushes = push_off_times(log, robot)
    if back_contacts is not None:
        index = [robot.contact_index(name) for name in back_contacts]
        weight = robot.mass * float(np.linalg.norm(robot.gravity))
        force = np.linalg.norm(np.asarray(log['contact_forces'])[:, index], axis=2).max(axis=1)
        missing = sum(1 for a, b in zip(pushes[:-1], pushes[1:])
                      if not np.any(force[(t >= a) & (t < b)] > back_load * weight))
        check('back_contact', missing, 0, missing == 0 and len(pushes) >= 2)
    if target is not None and len(pushes):
        after = t >= pushes[0]
        stall = _longest_run(after & (omega < stall_ratio * target), t)
        check('stall_s', stall, max_stall_s, stall <= max_stall_s)
    else:
        check('stall_s', np.inf, max_stall_s, False)   # no push-off: the roll never began
    if target is not None:
        ratio = float(np.max(omega / np.where(np.abs(target) > 0, target, np.inf)))
        check('tumble', ratio, tumble_ratio, ratio <= tumble_ratio)
    check('qp_failures', report['qp_failures'], 0, report['qp_failures'] == 0)
    check('effort', report['max_effort_ratio'], 1.0, report['max_effort_ratio'] <= 1.0 + 1e-9)
    check('joint_limits', report['max_joint_limit_violation_rad'], joint_tolerance,
          report['joint_limits_ok'])
    return checks
