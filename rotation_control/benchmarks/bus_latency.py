# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench bus_latency`: reply latency of the emulated bus, under a CPU hog.

What the driver's reply timeout (``driver.timeout`` of the servo config) must cover: the time
from sending a tick's (Fast) Sync Read of present current, velocity and position to the last byte
of its reply, through ``rotation-control servo-emulator --physics mujoco`` on a pty, at the
driver's tick pattern (read, then a Sync Write of the goal currents, which steps MuJoCo one
control period, at ``--rate``), with the servos' Return Delay Time 0 as the bring-up sets it.
``--hog N`` starts N busy-looping processes for the duration, as other work on a shared machine
would. The reply timeout used here is long (``--timeout``, 1 s)
so that every reply is timed, not cut off; the figures are the latency distribution and the
replies that a given timeout would have missed.
"""
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from rotation_control.sim.backend_interface import DEFAULT_CONTROL_RATE

NAME = 'bus_latency'
HELP = 'reply latency of the emulated servo bus (MuJoCo physics) under a CPU hog'
THRESHOLDS_MS = (4, 10, 20, 30, 50, 100)


def add_arguments(parser):
    """Options of the latency benchmark."""
    parser.add_argument('--seconds', type=float, default=60.0, help='measured time [s]')
    parser.add_argument('--hog', type=int, default=2, help='busy-looping processes (default 2)')
    parser.add_argument('--rate', type=float, default=DEFAULT_CONTROL_RATE, help='tick rate [Hz]')
    parser.add_argument('--timeout', type=float, default=1.0, help='reply timeout used [s]')
    parser.add_argument('--config', default='servos.yaml', help='servo config')
    parser.add_argument('--physics', choices=['static', 'mujoco'], default='mujoco',
                        help="the emulator's physics (static: the pty path alone)")
    parser.add_argument('--realtime-priority', type=int, default=0, metavar='N',
                        help='SCHED_FIFO priority of the reader, and N + 10 of the emulator '
                             '(as the servo_bringup graph and the servos); 0: normal')


def run(args):
    """Measure; return the distribution [ms] and the misses at each threshold."""
    from rotation_control.servo.bus_io import BusIO, TransferError
    from rotation_control.servo.config import load_bus_config
    from rotation_control.servo.control_table import CURRENT_WRITE_BLOCK, READ_BLOCK, block
    from rotation_control.servo.protocol import le
    from rotation_control.realtime_priority import set_fifo
    from rotation_control.validation import number
    seconds = number(args.seconds, '--seconds', above=0.0, unit='s')
    hogs = number(args.hog, '--hog', integer=True, minimum=0, maximum=64)
    rate = number(args.rate, '--rate', above=0.0, maximum=1000.0, unit='Hz')
    priority = number(args.realtime_priority, '--realtime-priority', integer=True, minimum=0,
                      maximum=89)
    config = load_bus_config(args.config)
    ids = [j.id for j in config.joints]
    procs = []
    with tempfile.TemporaryDirectory() as tmp:
        link = Path(tmp) / 'ttyLAT'
        emulator = subprocess.Popen(
            [sys.executable, '-m', 'rotation_control.cli', 'servo-emulator', '--link', str(link),
             '--physics', args.physics, '--control-dt', repr(1.0 / rate), '--config', args.config,
             '--realtime-priority', str(priority + 10 if priority else 0)],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        procs.append(emulator)
        try:
            for line in emulator.stdout:
                if 'Ctrl-C to stop' in line:
                    break
            procs += [subprocess.Popen([sys.executable, '-c', 'while True: pass'])
                      for _ in range(hogs)]
            problem = set_fifo(priority)
            if problem:
                raise RuntimeError(f'bus_latency: the reader {problem}')
            bus = BusIO(str(link), config.baudrate, timeout_ms=args.timeout * 1e3)
            # as the bring-up configures the servos: no Return Delay Time (its factory 500 us
            # per servo would be 10.5 ms of every 21-servo reply)
            bus.sync_write(*block('return_delay_time'), {i: le(0, 1) for i in ids})
            address, length = READ_BLOCK
            goal = {i: le(0, 2) for i in ids}
            latencies, failures = [], 0
            start = slot = time.perf_counter()
            while time.perf_counter() - start < seconds:
                t0 = time.perf_counter()
                try:
                    bus.sync_read(ids, address, length, True)
                    latencies.append(time.perf_counter() - t0)
                except TransferError:
                    failures += 1
                    bus.clear()
                bus.sync_write(*CURRENT_WRITE_BLOCK, goal)
                slot += 1.0 / rate
                time.sleep(max(0.0, slot - time.perf_counter()))
            bus.close()
        finally:
            for proc in procs:
                proc.terminate()
            for proc in procs:
                proc.wait()
    ms = np.asarray(latencies) * 1e3
    figures = {'reads': len(ms), 'failed_reads_at_timeout': failures, 'hogs': hogs,
               'realtime_priority': priority,
               'physics': args.physics, 'load_average_1min': os.getloadavg()[0],
               'rate_hz': rate, 'timeout_used_ms': args.timeout * 1e3,
               'latency_ms': {'median': float(np.median(ms)), 'p99': float(np.percentile(ms, 99)),
                              'p99.9': float(np.percentile(ms, 99.9)), 'max': float(ms.max())},
               'replies_later_than_ms': {str(t): int((ms > t).sum()) for t in THRESHOLDS_MS}}
    # the default: twice the largest latency seen, rounded up to 10 ms
    figures['suggested_timeout_ms'] = float(10 * math.ceil(2 * ms.max() / 10))
    return figures
