# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The parameters of the `hardware_interface` node: defaults, units and their checks."""
from rotation_control.errors import RotationControlError
from rotation_control.sim.backend_interface import DEFAULT_CONTROL_RATE

BACKENDS = ('mujoco', 'lcp', 'dynamixel')
PARAMETERS = {  # name: (default, description with units)
    'backend': ('mujoco', 'mujoco | lcp (simulators) | dynamixel (the servo bus)'),
    'robot': ('humanoid', 'robot: a name (humanoid, hc1) or the path of a robot config YAML'),
    'behavior': ('hold', 'behavior whose initial state the simulator starts in'),
    'control_rate': (DEFAULT_CONTROL_RATE, 'control rate [Hz]'),
    'lockstep': (True, 'simulation only: step when the command for the tick has arrived'),
    'command_timeout': (0.25, 'lockstep: wall time to wait for a command [s]'),
    'stale_ticks': (3, 'free-running: a command is used for at most this many ticks'),
    'arm_ticks': (1, 'servo bus: ticks in a row with a command in time (from their reading or '
                     'the one before) before the first is written'),
    'write_at': (0.8, 'servo bus: a tick waits for the command computed from its reading until '
                      'this fraction of its period, then writes the newest valid one'),
    'safe_damping': (-1.0, 'safe command tau = -d q_dot, d [N m s/rad]; -1: the robot\'s '
                     'fallback_damping (config/wbc.yaml, scaled to its body: 0.5 on RC-1)'),
    'publish_ground_truth': (True, 'simulation: publish /ground_truth/odom and contacts'),
    'publish_robot_description': (True, "latch the URDF on /robot_description (off where a "
                                  "robot_state_publisher of one's own does)"),
    'odom_frame': ('odom', 'world frame id (REP-105)'),
    'base_frame': ('base_link', 'floating-base frame id'),
    'imu_frame': ('base_link', 'frame id of /imu/data'),
    'servo_config': ('servos.yaml', 'dynamixel: bus config'),
    'port': ('', 'dynamixel: serial port, overrides the bus config when set'),
    'configure_attempts': (2, 'dynamixel: bring-ups tried (port opened anew each time)'),
    'baudrate': (0, 'dynamixel: baud rate [bit/s], overrides the bus config when non-zero'),
    'operating_mode': ('', "dynamixel: every servo's operating mode, current | "
                           "current_based_position, overriding the bus config when set"),
    'diagnostics_period': (1.0, 'period of /diagnostics [s]'),
    'realtime_priority': (0, 'free-running: SCHED_FIFO priority of the loop thread (0: normal)'),
    'stats_path': ('', 'write tick statistics (JSON) here at shutdown when set'),
    'autostart': (True, 'configure and activate on start (as a lifecycle manager would)'),
    'perturb': ('', 'simulation: perturbation spec of the plant, YAML file or inline YAML '
                    "(docs/perturbations.md); '' = none"),
    'start_after': ('', 'comma-separated node names whose /joint_states subscriptions the first '
                        "tick waits for (a recorder loses no tick); '' = none"),
    'start_timeout': (10.0, 'start_after: wall time to wait for them before starting anyway [s]'),
}


def check_parameter(name, value):
    """Problem with a parameter value, or ''."""
    if name == 'backend' and value not in BACKENDS:
        return f"backend '{value}' is not one of {', '.join(BACKENDS)}"
    if name in ('control_rate', 'command_timeout', 'diagnostics_period') and not value > 0:
        return f'{name} must be > 0, got {value}'
    if name == 'realtime_priority' and not 0 <= value <= 99:
        return f'realtime_priority must be within 0..99, got {value}'
    if name in ('arm_ticks', 'configure_attempts') and value < 1:
        return f'{name} must be >= 1, got {value}'
    if name == 'write_at' and not 0.0 <= value <= 1.0:
        return f'write_at must be within 0..1 (a fraction of the period), got {value}'
    if name == 'stale_ticks' and value < 1:
        return f'stale_ticks must be >= 1, got {value}'
    if name == 'operating_mode' and value not in ('', 'current', 'current_based_position'):
        return (f"operating_mode '{value}' is not one of current, current_based_position "
                "('' keeps the bus config's)")
    if name == 'perturb' and value:
        from rotation_control.sim.perturbation_spec import PerturbationSpec
        try:
            PerturbationSpec.parse(value)
        except RotationControlError as exc:
            return str(exc)
    if name == 'safe_damping' and value < 0 and value != -1:
        return (f"safe_damping must be >= 0 N m s/rad, or -1 for the robot's fallback_damping, "
                f'got {value}')
    if name == 'start_timeout' and not value > 0:
        return f'start_timeout must be > 0 s, got {value}'
    return ''
