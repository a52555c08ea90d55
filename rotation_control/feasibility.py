# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Feasibility report: how close a run came to what its actuators can give (issue 16).

Per joint, from the joint speeds and torques of a recording (a run log, or any tick series such
as the graph's recordings):

* ``peak_speed_rad_s`` and its ratio to the speed limit (a Dynamixel's no-load speed);
* ``peak_torque_Nm`` and its ratio to the stall torque (the effort of an ideal actuator);
* ``edge_share``: the share of ticks at the envelope's edge — the torque asked for (the command
  when recorded, else the applied torque) within ``tolerance`` of, or beyond, the torque the
  actuator can give at the tick's present speed (model/actuator.py), or the speed at the limit;
* ``outside_share``: the share of ticks where the applied torque lies outside the envelope at the
  present speed by more than the tolerance, or the speed beyond the speed limit by more than
  ``speed_tolerance``: what a plant without the envelope lets a joint do (0 in our simulators
  except where an impact drives a joint past its no-load speed).

:func:`feasibility_report` is a plain function of arrays; :func:`report_from_log` reads a run log.
"""
import numpy as np

from rotation_control.errors import ConfigError

EDGE_TOLERANCE = 0.01   # of the stall torque (ideal: effort) [-]
SPEED_TOLERANCE = 0.02  # of the speed limit [-]


def feasibility_report(actuators, joint_names, joint_speed, tau, tau_command=None,
                       tolerance=EDGE_TOLERANCE, speed_tolerance=SPEED_TOLERANCE):
    """The per-joint report (see the module doc) as plain data.

    Args:
        actuators: the robot's :class:`rotation_control.model.actuator.ActuatorSet`.
        joint_names: joint names, length na.
        joint_speed: joint speeds at the start of each tick [rad/s], shape (N, na).
        tau: torques applied during each tick [N m], shape (N, na).
        tau_command: torques asked for in each tick [N m], shape (N, na), or None.
        tolerance: closeness to the envelope's edge, as a fraction of the stall torque.
        speed_tolerance: closeness to the speed limit, as a fraction of it.

    Returns:
        {'ticks': N, 'joints': {name: {...}}, 'worst': {...}}.
    """
    w = np.asarray(joint_speed, dtype=float)
    tau = np.asarray(tau, dtype=float)
    asked = tau if tau_command is None else np.asarray(tau_command, dtype=float)
    n, na = tau.shape
    if w.shape != (n, na) or asked.shape != (n, na) or len(joint_names) != na != len(actuators):
        raise ConfigError(f'feasibility report: speeds {w.shape}, torques {tau.shape} and '
                          f'commands {asked.shape} must all be (ticks, {len(actuators)} joints)')
    lower, upper = actuators.bounds(w)
    tol = tolerance * actuators.stall_torque
    limit = actuators.speed_limit
    at_speed = np.abs(w) >= (1.0 - speed_tolerance) * limit
    at_edge = (asked >= upper - tol) | (asked <= lower + tol) | at_speed
    outside = (tau > upper + tol) | (tau < lower - tol) | \
        (np.abs(w) > (1.0 + speed_tolerance) * limit)
    joints = {}
    peak_w = np.abs(w).max(axis=0, initial=0.0)
    peak_tau = np.abs(tau).max(axis=0, initial=0.0)
    for i, name in enumerate(joint_names):
        joints[name] = {
            'actuator': actuators.kinds[i],
            'peak_speed_rad_s': round(float(peak_w[i]), 4),
            'speed_limit_rad_s': round(float(limit[i]), 4),
            'peak_speed_ratio': round(float(peak_w[i] / limit[i]), 4),
            'peak_torque_Nm': round(float(peak_tau[i]), 4),
            'stall_torque_Nm': round(float(actuators.stall_torque[i]), 4),
            'peak_torque_ratio': round(float(peak_tau[i] / actuators.stall_torque[i]), 4),
            'edge_share': round(float(at_edge[:, i].mean()) if n else 0.0, 4),
            'outside_share': round(float(outside[:, i].mean()) if n else 0.0, 4),
        }
    worst = {key: max(joints, key=lambda j: joints[j][key]) if joints else None
             for key in ('peak_speed_ratio', 'peak_torque_ratio', 'edge_share', 'outside_share')}
    return {'ticks': int(n), 'tolerance': tolerance, 'speed_tolerance': speed_tolerance,
            'any_tick_at_edge_share': round(float(at_edge.any(axis=1).mean()) if n else 0.0, 4),
            'any_tick_outside_share': round(float(outside.any(axis=1).mean()) if n else 0.0, 4),
            'worst': {k: (j, joints[j][k]) if j else None for k, j in worst.items()},
            'joints': joints}


def report_from_log(log, robot):
    """The feasibility report of a run log for `robot`, whose joints must be the log's.

    The log is a dict from :func:`rotation_control.runlog.load_run` or ``Recorder.arrays()``.
    """
    names = tuple(str(n) for n in np.asarray(log['joint_names']).tolist())
    if names != tuple(robot.joint_names):
        raise ConfigError(f'the run log\'s joints ({", ".join(names)}) are not those of the robot '
                          f'config {robot.config_file} ({", ".join(robot.joint_names)}); pass the '
                          'robot config the run used (--robot)')
    v = np.asarray(log['v'], dtype=float)
    command = log.get('tau_command') if hasattr(log, 'get') else None
    return feasibility_report(robot.actuators, names, v[:, 6:], log['tau'], command)


def format_report(report):
    """A text table of the report, one line per joint."""
    lines = [f"feasibility over {report['ticks']} ticks: a joint at the envelope's edge in "
             f"{100 * report['any_tick_at_edge_share']:.1f} % of ticks, outside it in "
             f"{100 * report['any_tick_outside_share']:.1f} %",
             f"{'joint':<20} {'actuator':<9} {'peak w':>7} {'/limit':>7} {'peak tau':>9} "
             f"{'/stall':>7} {'at edge':>8} {'outside':>8}"]
    for name, j in report['joints'].items():
        lines.append(f"{name:<20} {j['actuator']:<9} {j['peak_speed_rad_s']:7.2f} "
                     f"{j['peak_speed_ratio']:7.2f} {j['peak_torque_Nm']:9.2f} "
                     f"{j['peak_torque_ratio']:7.2f} {100 * j['edge_share']:7.1f}% "
                     f"{100 * j['outside_share']:7.1f}%")
    return '\n'.join(lines)
