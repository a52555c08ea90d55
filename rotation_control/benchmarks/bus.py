# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench bus`: time per tick to read and write all servos at 1-4 Mbps.

Two figures per baud rate: computed from the bytes on the wire (packet sizes and return delay,
:mod:`rotation_control.servo.wire_time`) and measured through the emulator with the wire time
paced at that baud rate (one Fast Sync Read of present current, velocity and position, one Sync
Write of Goal Current, as the driver does each tick). The highest loop rate is 1 / tick time.
A USB adapter adds up to its latency timer (1 ms when set as the driver asks) to each read.
"""
import tempfile
import time
from pathlib import Path

from rotation_control.benchmarks.timing import summarize
from rotation_control.servo import wire_time
from rotation_control.servo.bus_io import BusIO
from rotation_control.servo.control_table import BAUD_INDEX, CURRENT_WRITE_BLOCK, READ_BLOCK
from rotation_control.servo.emulator_process import EmulatorProcess
from rotation_control.servo.protocol import le

NAME = 'bus'
HELP = 'servo bus time per tick (read + write all servos) at 1, 2, 3, 4 Mbps'
TARGET_MS = 1.5          # all servos read and written at 4 Mbps within this
USB_LATENCY = 1e-3       # [s] FTDI latency timer at 1 ms: worst-case wait for a reply's tail


def add_arguments(parser):
    """Options of the bus benchmark."""
    parser.add_argument('--servos', type=int, default=20, help='servos on the bus (default 20)')
    parser.add_argument('--repeat', type=int, default=300, help='measured ticks per baud rate')
    parser.add_argument('--bauds', type=int, nargs='+', default=[1_000_000, 2_000_000,
                                                                 3_000_000, 4_000_000],
                        help='baud rates [bit/s]')
    parser.add_argument('--config', default='servos.yaml', help='servo config (IDs, models)')
    parser.add_argument('--no-measure', action='store_true', help='computed figures only')


def computed(n, baudrate, return_delay=0.0):
    """Wire-time figures [ms] for `n` servos at `baudrate`."""
    out = {}
    for name, fast, position in (('fast_sync_read+current', True, False),
                                 ('sync_read+current', False, False),
                                 ('fast_sync_read+position', True, True)):
        b = wire_time.tick_bytes(n, fast, position)
        seconds = b.seconds(baudrate, return_delay)
        out[name] = {'bytes': b.sent + b.received, 'tick_ms': seconds * 1e3,
                     'max_rate_hz': 1.0 / seconds,
                     'tick_ms_with_1ms_usb_latency': (seconds + USB_LATENCY) * 1e3}
    return out


def measure(config, n, baudrate, repeat):
    """Median etc. [ms] of read+write ticks through the paced emulator."""
    with tempfile.TemporaryDirectory() as tmp:
        link = Path(tmp) / 'ttyBENCH'
        with EmulatorProcess(config, link, pace=True, return_delay=0) as emu:
            ids = sorted(emu.call('bus', 'servos'))[:n]
            for servo_id in ids:
                emu.call('servo', 'set', 'baud_rate', BAUD_INDEX[baudrate], servo_id=servo_id)
            bus = BusIO(str(link), baudrate, timeout_ms=20.0)
            goal = {i: le(0, 2) for i in ids}
            address, length = READ_BLOCK
            times, failures = [], 0

            def tick():
                bus.sync_read(ids, address, length, fast=True)
                bus.sync_write(*CURRENT_WRITE_BLOCK, goal)

            for k in range(repeat + 10):
                t0 = time.perf_counter()
                try:
                    tick()
                except Exception:        # noqa: BLE001  a failed tick is counted, not timed
                    failures += 1
                    bus.clear()
                    continue
                if k >= 10:               # warm-up ticks are not timed
                    times.append(time.perf_counter() - t0)
            bus.close()
    figures = summarize(times)
    figures['failed_ticks'] = failures
    if times:
        figures['max_rate_hz'] = 1e3 / figures['median_ms']
    return figures


def run(args):
    """Figures per baud rate: computed wire time and, unless --no-measure, measured ticks."""
    figures = {'servos': args.servos, 'target_ms_at_4mbps': TARGET_MS}
    for baud in args.bauds:
        entry = {'computed': computed(args.servos, baud)}
        if not args.no_measure:
            entry['measured_emulator'] = measure(args.config, args.servos, baud, args.repeat)
        figures[f'{baud // 1000} kbps'] = entry
    if 4_000_000 in args.bauds:
        wire = figures['4000 kbps']['computed']['fast_sync_read+current']['tick_ms']
        figures['meets_target_on_wire'] = wire <= TARGET_MS
    return figures
