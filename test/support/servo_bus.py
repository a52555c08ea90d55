# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The servo bus of the bring-up and fault tests.

The emulator on a pty, its bus config and statistics.
"""
import sys

from support.graph import log_text, wait_for

# Hz: the emulated bus (MuJoCo in Python, every substep) and the graph share 2 cores; at 60 Hz,
# on a VM with 30 % steal time, current-based position mode missed 36 % of the loop's deadlines
# and mostly wrote commands one tick old; at 40 Hz 0.5 % (RC-1 on a real bus runs the default 60)
RATE = 40.0
EMULATOR_PRIORITY = 60   # the graph's realtime_priority (50) + 10, as bench bus_soak runs it


def read_lines(path):
    """The emulator's statistics records in `path` so far (emulator_stats.read_records)."""
    from rotation_control.servo.emulator_stats import read_records
    return read_records(path)


def servo_config(tmp):
    """A copy of config/servos.yaml in `tmp`, as shipped (its reply timeout included)."""
    import yaml

    from rotation_control.config_files import load_yaml
    config, _ = load_yaml('servos.yaml')
    path = tmp / 'servos.yaml'
    path.write_text(yaml.safe_dump(config))
    return path


def start_emulator(procs, link, sim_stats, servos, timeout, *extra):
    """Start the servo emulator with MuJoCo physics on pty `link` at RATE; wait until it serves.

    Standing pose, statistics to `sim_stats`, bus config `servos`, `extra` arguments; at
    SCHED_FIFO EMULATOR_PRIORITY where permitted, above the graph's tick path (as the servos' own
    microcontrollers, which no load on the host slows).
    """
    emulator = procs.start('emulator', [
        sys.executable, '-m', 'rotation_control.cli', 'servo-emulator', '--link', str(link),
        '--physics', 'mujoco', '--control-dt', repr(1.0 / RATE), '--pose', 'stand',
        '--stats', str(sim_stats), '--config', str(servos),
        '--realtime-priority', str(EMULATOR_PRIORITY), *extra])
    wait_for(lambda: 'Ctrl-C to stop' in log_text(emulator), timeout,
             what='the emulator to serve its pty')
    return emulator
