# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench bus_soak`: the servo bring-up for minutes under a CPU hog, no fault.

What a reply timeout must hold: ``rotation-control servo-emulator --physics mujoco`` serves the
21 servos on a pty (the humanoid standing on the ground), ``servo_bringup`` runs the whole graph
on it with ``stand`` (the real dynamixel-sdk, real DDS on loopback in a domain of its own), and
``--hog N`` busy-looping processes share the cores for the whole ``--seconds``. Nothing is
injected: every CRC error, missing reply, retry, failed tick or safe-state entry the driver
counts is a fault of the timing, and the figures say how many there were, with the loop's
deadline misses and command ages and whether the robot stayed standing.
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

NAME = 'bus_soak'
HELP = ('servo bring-up on the emulated bus for a while under a CPU hog: bus errors without any '
        'injected fault')
BUS_ERRORS = ('crc_error', 'missing_reply', 'tx_error', 'port_lost')


def add_arguments(parser):
    """Options of the soak."""
    parser.add_argument('--seconds', type=float, default=600.0,
                        help='time the graph is controlling, under the hog [s]')
    parser.add_argument('--hog', type=int, default=2, help='busy-looping processes (default 2)')
    parser.add_argument('--rate', type=float, default=40.0, help='control rate [Hz]')
    parser.add_argument('--timeout', type=float, default=None,
                        help="the driver's reply timeout [s] (default: the servo config's)")
    parser.add_argument('--config', default='servos.yaml', help='servo config')
    parser.add_argument('--operating-mode', choices=['current', 'current_based_position'],
                        default='current', help="every servo's operating mode")
    parser.add_argument('--realtime-priority', type=int, default=50, metavar='N',
                        help="the bus loop's SCHED_FIFO priority (the graph's default, 50), the "
                             "emulator's N+10, as servos no host load slows; 0: both normal")
    parser.add_argument('--domain', type=int, default=None,
                        help='ROS_DOMAIN_ID of the graph (default: from the process id)')


def _wait(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise RuntimeError(f'bus_soak: timed out after {timeout:g} s waiting for {what}')
        time.sleep(0.2)


def run(args):
    """Soak; return the driver's bus errors, the loop's figures and the stand's."""
    from rotation_control.benchmarks.graph import LineSink
    from rotation_control.servo.emulator_stats import read_records
    from rotation_control.config_files import load_yaml
    from rotation_control.graph_launcher import Launcher
    from rotation_control.launch_graph import Graph
    from rotation_control.validation import number
    seconds = number(args.seconds, '--seconds', above=0.0, unit='s')
    hogs = number(args.hog, '--hog', integer=True, minimum=0, maximum=64)
    rate = number(args.rate, '--rate', above=0.0, maximum=1000.0, unit='Hz')
    if args.timeout is not None:
        number(args.timeout, '--timeout', above=0.0, maximum=1.0, unit='s')
    priority = number(args.realtime_priority, '--realtime-priority', integer=True, minimum=0,
                      maximum=89)
    domain = args.domain if args.domain is not None else 100 + os.getpid() % 100
    number(domain, '--domain', integer=True, minimum=0, maximum=232)
    config, _ = load_yaml(args.config)
    if args.timeout is not None:
        config['driver']['timeout'] = float(args.timeout)
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               MUJOCO_GL=os.environ.get('MUJOCO_GL', 'egl'))
    with tempfile.TemporaryDirectory(prefix='rotation_control_soak_') as tmp:
        tmp = Path(tmp)
        servos, link = tmp / 'servos.yaml', tmp / 'ttySOAK'
        sim_stats, hw_stats = tmp / 'emulator.jsonl', tmp / 'hardware.json'
        servos.write_text(yaml.safe_dump(config))
        emulator = subprocess.Popen(
            [sys.executable, '-m', 'rotation_control.cli', 'servo-emulator', '--link', str(link),
             '--physics', 'mujoco', '--control-dt', repr(1.0 / rate), '--pose', 'stand',
             '--stats', str(sim_stats), '--config', str(servos),
             '--realtime-priority', str(priority + 10 if priority else 0)],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
            start_new_session=True)
        lines, hog_procs, launcher, ready = [], [], None, ''
        try:
            for line in emulator.stdout:
                if 'Ctrl-C to stop' in line:
                    ready = line
                    break
            specs = Graph.load('servo_bringup').resolve({
                'port': str(link), 'baud': config.get('baudrate', 0), 'servo_config': str(servos),
                'behavior': 'stand', 'operating_mode': args.operating_mode,
                'control_rate': rate, 'realtime_priority': priority, 'composed': True,
                'stats_path': str(hw_stats)})
            launcher = Launcher(specs, env=env, log=lines.append, output=LineSink(lines))
            launcher.start()
            _wait(lambda: any(any(s['tau']) for s in read_records(sim_stats)) or not launcher.poll(),
                  180.0, 'the first controller command')
            if not launcher.poll():
                raise RuntimeError('bus_soak: the graph stopped:\n' + '\n'.join(lines[-20:]))
            hog_procs = [subprocess.Popen([sys.executable, '-c', 'while True: pass'])
                         for _ in range(hogs)]
            load_before = os.getloadavg()[0]
            end = time.monotonic() + seconds
            while time.monotonic() < end and launcher.poll():
                time.sleep(0.5)
            load_end = os.getloadavg()[0]
        finally:
            for proc in hog_procs:
                proc.terminate()
            codes = launcher.stop() if launcher is not None else {}
            emulator.send_signal(signal.SIGINT)
            try:
                emulator.wait(timeout=15)
            except subprocess.TimeoutExpired:
                emulator.kill()
            for proc in hog_procs:
                proc.wait()
        hardware = json.loads(hw_stats.read_text()) if hw_stats.exists() else {}
        sim = read_records(sim_stats)
    granted = any(line.startswith('[hardware_interface]')
                  and f'every thread at SCHED_FIFO priority {priority}' in line for line in lines)
    fifo = {'bus_loop': priority if granted else 0,
            'emulator': priority + 10 if 'SCHED_FIFO' in ready else 0}
    return _figures(hardware, sim, codes, seconds, hogs, rate, config, args, load_before,
                    load_end, fifo)


def _figures(hardware, sim, codes, seconds, hogs, rate, config, args, load_before, load_end,
             fifo):
    counters = hardware.get('driver_counters', {})
    controlled = [s for s in sim if any(s['tau'])]
    z0 = sim[0]['com'][2] if sim else float('nan')
    z = np.array([s['com'][2] for s in controlled]) if controlled else np.array([np.nan])
    tilt = max((2 * np.arcsin(min(1.0, float(np.linalg.norm(s['base'][3:6]))))
                for s in controlled), default=float('nan'))
    ages = {k: v for k, v in hardware.items() if k.startswith('command_age_')}
    return {
        'seconds': seconds, 'hogs': hogs, 'rate_hz': rate,
        'operating_mode': args.operating_mode,
        'reply_timeout_ms': 1e3 * float(config['driver']['timeout']),
        'realtime_priority': fifo,
        'load_average_1min': {'at_start': load_before, 'at_end': load_end},
        'bus_errors_without_fault': sum(int(counters.get(k, 0)) for k in BUS_ERRORS),
        'retried_transfers': hardware.get('driver_transfer_errors', []),
        'driver': {k: int(counters.get(k, 0))
                   for k in (*BUS_ERRORS, 'retries', 'failed_ticks', 'safe_state_entries',
                             'ticks')},
        'loop': {'ticks': hardware.get('loop_ticks', 0),
                 'deadline_miss_rate': hardware.get('deadline_miss_rate', float('nan')),
                 'ticks_controller': hardware.get('ticks_controller', 0),
                 'ticks_safe': hardware.get('ticks_safe', 0),
                 'fallbacks': hardware.get('fallbacks', 0),
                 'command_age_0_share': ages.get('command_age_0', 0) / max(1, sum(ages.values()))},
        'stand': {'simulated_s': (controlled[-1]['t'] - controlled[0]['t']) if controlled else 0.0,
                  'com_height_drift_max': float(np.nanmax(np.abs(z - z0)) / z0),
                  'base_tilt_max_deg': float(np.degrees(tilt)),
                  'touching_at_end': sorted(controlled[-1]['touching']) if controlled else []},
        'exit_codes': codes,
    }
