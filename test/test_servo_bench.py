# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Bus timing.

Packet sizes against the e-Manual, computed wire time, the paced emulator, the `bench bus` and
`servo-emulator` commands.
"""
import argparse

import pytest

from rotation_control.benchmarks import bus
from rotation_control.cli import build_parser, main
from rotation_control.cli.servo_emulator import parse_fault
from rotation_control.errors import ConfigError
from rotation_control.servo import protocol as p
from rotation_control.servo import wire_time
from rotation_control.servo.emulator import ServoBus
from rotation_control.servo.config import load_bus_config


def test_packet_sizes_match_real_packets():
    """The size formulas equal the lengths of packets protocol.py builds (e-Manual layouts)."""
    ids = bytes(range(1, 21))
    assert wire_time.sync_read_request(20) == len(
        p.instruction_packet(0xFE, p.Instruction.FAST_SYNC_READ, bytes([126, 0, 10, 0]) + ids))
    assert wire_time.status_reply(10) == len(p.status_packet(1, 0, bytes(10)))
    assert wire_time.sync_write(20, 2) == len(p.instruction_packet(
        0xFE, p.Instruction.SYNC_WRITE, bytes([102, 0, 2, 0]) + bytes(20 * 3)))
    assert wire_time.fast_sync_read_reply(3, 4) == 7 + 0x19      # e-Manual example: LEN 0x19


def test_fast_sync_read_reply_size_from_the_emulator():
    """The emulator's combined reply for 20 servos has the size the formula gives."""
    bus_ = ServoBus.from_config(load_bus_config())
    packet = p.decode(p.instruction_packet(0xFE, p.Instruction.FAST_SYNC_READ,
                                           bytes([126, 0, 10, 0]) + bytes(range(1, 21))))
    (reply,) = bus_.handle(packet)
    assert len(reply.data) == wire_time.fast_sync_read_reply(20, 10)
    assert p.crc16(reply.data[:-2]) == p.from_le(reply.data[-2:])


def test_twenty_servos_fit_the_target_at_4_mbps():
    """Fast Sync Read + Sync Write of 20 servos: 396 bytes, 0.99 ms at 4 Mbps (target 1.5 ms)."""
    figures = bus.computed(20, 4_000_000)['fast_sync_read+current']
    assert figures['bytes'] == 396
    assert figures['tick_ms'] == pytest.approx(0.99)
    assert figures['tick_ms'] <= bus.TARGET_MS
    assert bus.computed(20, 1_000_000)['fast_sync_read+current']['tick_ms'] == pytest.approx(3.96)


def test_return_delay_adds_per_reply():
    """Each of the 20 replies waits the return delay."""
    ticks = wire_time.tick_bytes(20)
    assert ticks.seconds(4e6, 500e-6) - ticks.seconds(4e6) == pytest.approx(20 * 500e-6)


def test_bench_bus_measures_through_the_paced_emulator():
    """Measured ticks through the paced emulator take at least the computed wire time."""
    args = argparse.Namespace(servos=20, repeat=20, bauds=[1_000_000], config='servos.yaml',
                              no_measure=False)
    figures = bus.run(args)['1000 kbps']
    wire = figures['computed']['fast_sync_read+current']['tick_ms']
    measured = figures['measured_emulator']
    assert measured['n'] >= 18 and measured['failed_ticks'] <= 2
    assert measured['median_ms'] >= 0.9 * wire


def test_bench_bus_command(capsys):
    """`rotation-control bench bus --no-measure --json` prints the computed figures."""
    assert main(['bench', 'bus', '--no-measure', '--json', '--bauds', '4000000']) == 0
    assert '"meets_target_on_wire": true' in capsys.readouterr().out


def test_servo_emulator_command_parses():
    """The subcommand is registered, and fault specs parse or fail with the valid forms."""
    args = build_parser().parse_args(['servo-emulator', '--link', '/tmp/x', '--fault', 'drop:3',
                                      '--physics', 'mujoco'])
    assert args.physics == 'mujoco' and args.fault == ['drop:3']
    for spec in ('drop:3', 'corrupt:2@5', 'overload@4', 'encoder@2:persistent', 'vanish:0.5'):
        assert callable(parse_fault(spec))
    with pytest.raises(ConfigError, match='vanish:SECONDS'):
        parse_fault('overload')


def test_servo_emulator_command_runs(tmp_path, capsys):
    """The command serves for --duration and reports what it served; bad input exits 2."""
    link = tmp_path / 'ttyDXL'
    assert main(['servo-emulator', '--link', str(link), '--duration', '0.2']) == 0
    assert 'servo-emulator: 21 servos' in capsys.readouterr().out
    assert not link.exists()
    assert main(['servo-emulator', '--link', str(link), '--config', 'nope.yaml',
                 '--duration', '0.1']) == 2
    assert "config file 'nope.yaml' not found" in capsys.readouterr().err


def test_bench_bus_latency_times_every_read_of_the_tick_pattern(capsys):
    """`bench bus_latency`: every read of a few seconds timed, none lost at its 1 s timeout.

    With the servos' Return Delay Time 0 a 21-servo reply takes well under the factory
    10.5 ms (21 x 500 us) even at its median on a loaded machine.
    """
    import json
    assert main(['bench', 'bus_latency', '--seconds', '2', '--hog', '0', '--rate', '40',
                 '--json']) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures['reads'] >= 40 and figures['failed_reads_at_timeout'] == 0
    latency = figures['latency_ms']
    assert 0 < latency['median'] <= latency['p99'] <= latency['max'] < 1000
    assert latency['median'] < 21 * 0.5
    assert figures['suggested_timeout_ms'] >= 2 * latency['max']


def test_bench_bus_soak_stands_the_humanoid_on_the_emulated_bus(capsys):
    """`bench bus_soak` for a few seconds: the graph stands the robot, every process exits 0.

    The driver's counters are read back (the 10-minute figures are in docs/measurements).
    """
    import json
    assert main(['bench', 'bus_soak', '--seconds', '4', '--hog', '1', '--rate', '40',
                 '--timeout', '0.05', '--json']) == 0
    figures = json.loads(capsys.readouterr().out)
    print(json.dumps(figures, indent=1))
    assert set(figures['exit_codes'].values()) == {0}
    assert figures['driver']['ticks'] >= 4 * 40 * 0.8 and figures['driver']['failed_ticks'] == 0
    assert figures['bus_errors_without_fault'] == sum(
        figures['driver'][k] for k in ('crc_error', 'missing_reply', 'tx_error', 'port_lost'))
    # still up (test_servo_bringup judges how well it stands: its 4 s here are mostly start-up)
    assert figures['stand']['simulated_s'] >= 3 and figures['stand']['base_tilt_max_deg'] < 20
    assert figures['stand']['com_height_drift_max'] < 0.1
    assert figures['loop']['ticks_controller'] > 0
