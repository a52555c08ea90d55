# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The real dynamixel-sdk talking Protocol 2.0 to the emulator over a pseudo-terminal."""
import time

import dynamixel_sdk as sdk
import pytest
import serial

from rotation_control.servo import protocol as p
from rotation_control.servo.bus_io import Port
from rotation_control.servo.config import load_bus_config
from rotation_control.servo.control_table import HardwareError
from rotation_control.servo.emulator_process import EmulatorProcess
from rotation_control.servo.protocol import Instruction as I

CONFIG = load_bus_config()
IDS = [j.id for j in CONFIG.joints]


def connect(path, baud=4_000_000):
    port = sdk.PortHandler(path)
    assert port.openPort() and port.setBaudRate(baud)
    return port, sdk.PacketHandler(2.0)


@pytest.fixture(scope='module')
def shared(tmp_path_factory):
    """One emulator for tests that only read."""
    link = tmp_path_factory.mktemp('bus') / 'ttyDXL'
    with EmulatorProcess('servos.yaml', link) as emu:
        port, ph = connect(str(link))
        yield emu, port, ph
        port.closePort()


@pytest.fixture
def fresh(tmp_path):
    """An emulator of its own, for tests that write or inject faults."""
    with EmulatorProcess('servos.yaml', tmp_path / 'ttyDXL') as emu:
        port, ph = connect(emu.path)
        yield emu, port, ph
        try:
            port.closePort()
        except OSError:
            pass


def test_ping_reports_configured_models(shared):
    """Every configured ID answers ping with its model number; absent IDs time out."""
    _, port, ph = shared
    for joint in CONFIG.joints:
        model, result, error = ph.ping(port, joint.id)
        assert (model, result, error) == (joint.model.model_number, sdk.COMM_SUCCESS, 0)
    assert ph.ping(port, 99)[1] == sdk.COMM_RX_TIMEOUT


def test_read_present_position(shared):
    """A Read of Present Position returns the joint's angle in ticks (2048 at offset 0)."""
    _, port, ph = shared
    assert ph.read4ByteTxRx(port, 1, 132) == (2048, sdk.COMM_SUCCESS, 0)
    assert ph.read2ByteTxRx(port, 3, 0) == (1120, sdk.COMM_SUCCESS, 0)


def test_sync_read_and_fast_sync_read_agree(shared):
    """Sync Read and Fast Sync Read of present current..position give the same bytes."""
    emu, port, ph = shared
    emu.call('physics', 'set_position', 'l_knee', 0.5, 1.0)
    results = []
    for fast in (False, True):
        group = sdk.GroupSyncRead(port, ph, 126, 10)
        for servo_id in IDS:
            group.addParam(servo_id)
        assert (group.fastSyncRead() if fast else group.txRxPacket()) == sdk.COMM_SUCCESS
        results.append({i: bytes(group.data_dict[i]) for i in IDS})
    assert results[0] == results[1]
    group_ticks = int.from_bytes(results[1][13][6:10], 'little', signed=True)
    assert group_ticks == 2048 + round(0.5 / (2 * 3.141592653589793 / 4096))
    emu.call('physics', 'set_position', 'l_knee', 0.0)


def test_bulk_read_and_fast_bulk_read(shared):
    """Bulk Read (and Fast Bulk Read) of different items from different servos."""
    _, port, ph = shared
    for fast in (False, True):
        group = sdk.GroupBulkRead(port, ph)
        group.addParam(1, 0, 2)        # model number
        group.addParam(3, 132, 4)      # present position
        group.addParam(7, 11, 1)       # operating mode
        assert (group.fastBulkRead() if fast else group.txRxPacket()) == sdk.COMM_SUCCESS
        assert group.getData(1, 0, 2) == 1020
        assert group.getData(3, 132, 4) == 2048
        assert group.getData(7, 11, 1) == 3


def test_sdk_packets_are_ours(shared):
    """The bytes the SDK sent for a ping and a sync read are what protocol.py builds."""
    emu, port, ph = shared
    ph.ping(port, 2)
    group = sdk.GroupSyncRead(port, ph, 132, 4)
    for servo_id in (1, 2):
        group.addParam(servo_id)
    group.txRxPacket()
    log = emu.call('bus', 'received')
    assert log[-2].raw == p.instruction_packet(2, I.PING)
    assert log[-1].raw == p.instruction_packet(0xFE, I.SYNC_READ, bytes([132, 0, 4, 0, 1, 2]))


def test_broadcast_ping_finds_every_servo(shared):
    """Broadcast ping: all 21 servos answer with model number and firmware."""
    _, port, ph = shared
    found, result = ph.broadcastPing(port)
    assert result == sdk.COMM_SUCCESS
    assert sorted(found) == sorted(IDS)
    assert found[3][0] == 1120


def test_write_rules(fresh):
    """Read-only items, EEPROM with torque on and currents beyond the limit are refused."""
    _, port, ph = fresh
    assert ph.write4ByteTxRx(port, 1, 132, 5) == (sdk.COMM_SUCCESS, p.StatusError.ACCESS)
    assert ph.write1ByteTxRx(port, 1, 64, 1) == (sdk.COMM_SUCCESS, 0)
    assert ph.write1ByteTxRx(port, 1, 11, 0) == (sdk.COMM_SUCCESS, p.StatusError.ACCESS)
    assert ph.write2ByteTxRx(port, 1, 102, 2000) == (sdk.COMM_SUCCESS, p.StatusError.DATA_LIMIT)
    assert ph.write2ByteTxRx(port, 1, 102, 500) == (sdk.COMM_SUCCESS, 0)
    assert ph.read2ByteTxRx(port, 1, 102) == (500, sdk.COMM_SUCCESS, 0)
    assert ph.write2ByteTxRx(port, 1, 103, 1)[1] == p.StatusError.DATA_LENGTH


def test_sync_write_sets_goal_currents(fresh):
    """One Sync Write sets every servo's Goal Current; the physics sees the torques."""
    emu, port, ph = fresh
    group = sdk.GroupSyncWrite(port, ph, 102, 2)
    for servo_id in IDS:
        group.addParam(servo_id, list(p.le(-100 + servo_id, 2)))
    assert group.txPacket() == sdk.COMM_SUCCESS
    assert ph.read2ByteTxRx(port, 5, 102)[0] == (-95) & 0xFFFF
    raw = p.instruction_packet(0xFE, I.SYNC_WRITE, bytes([102, 0, 2, 0]) + b''.join(
        bytes([i]) + p.le(-100 + i, 2) for i in IDS))
    assert emu.call('bus', 'received', I.SYNC_WRITE)[-1].raw == raw


def test_hardware_error_sets_alert_and_reboot_clears_it(fresh):
    """Overload: alert bit in every status, torque off; reboot clears it unless persistent."""
    emu, port, ph = fresh
    assert ph.write1ByteTxRx(port, 4, 64, 1) == (sdk.COMM_SUCCESS, 0)
    emu.call('bus', 'hardware_error', 4, 'overload')
    value, result, error = ph.read1ByteTxRx(port, 4, 70)
    assert (value, result, error) == (HardwareError.OVERLOAD, sdk.COMM_SUCCESS, p.ALERT)
    assert ph.read1ByteTxRx(port, 4, 64)[0] == 0
    assert ph.write1ByteTxRx(port, 4, 64, 1)[1] == p.ALERT | p.StatusError.RESULT_FAIL
    assert ph.reboot(port, 4) == (sdk.COMM_SUCCESS, p.ALERT)
    assert ph.read1ByteTxRx(port, 4, 70) == (0, sdk.COMM_SUCCESS, 0)
    emu.call('bus', 'hardware_error', 4, 'overheating', persistent=True)
    ph.reboot(port, 4)
    assert ph.read1ByteTxRx(port, 4, 70)[0] == HardwareError.OVERHEATING


def test_voltage_error_alerts_without_shutdown(fresh):
    """Input voltage is not in the default Shutdown(63)=52: alert, but torque stays on."""
    emu, port, ph = fresh
    ph.write1ByteTxRx(port, 2, 64, 1)
    emu.call('bus', 'hardware_error', 2, 'voltage')
    assert ph.read1ByteTxRx(port, 2, 64) == (1, sdk.COMM_SUCCESS, p.ALERT)


def test_corrupt_and_dropped_replies(fresh):
    """A corrupted reply is COMM_RX_CORRUPT, a dropped one COMM_RX_TIMEOUT; then all is well."""
    emu, port, ph = fresh
    emu.call('bus', 'corrupt_replies', 1, servo_id=6)
    assert ph.read4ByteTxRx(port, 6, 132)[1] == sdk.COMM_RX_CORRUPT
    emu.call('bus', 'drop_replies', 1)
    assert ph.ping(port, 6)[1] == sdk.COMM_RX_TIMEOUT
    assert ph.ping(port, 6)[1] == sdk.COMM_SUCCESS
    group = sdk.GroupSyncRead(port, ph, 132, 4)
    for servo_id in IDS:
        group.addParam(servo_id)
    emu.call('bus', 'corrupt_replies', 1, servo_id=10)       # mid-chain of a Fast Sync Read
    assert group.fastSyncRead() == sdk.COMM_RX_CORRUPT
    assert group.fastSyncRead() == sdk.COMM_SUCCESS
    assert emu.call('bus', 'faults').injected == {'corrupt': 2, 'drop': 1}


def test_port_vanishes_and_returns(fresh):
    """Unplugged: the SDK's port raises; plugged back: a reopened port works again."""
    emu, port, ph = fresh
    emu.call('link', 'vanish')
    with pytest.raises((serial.SerialException, OSError)):
        for _ in range(3):
            ph.ping(port, 1)
            port.is_using = False
    emu.call('link', 'restore')
    port, ph = connect(emu.path)
    assert ph.ping(port, 1)[1] == sdk.COMM_SUCCESS


def test_custom_baud_rate_on_pty(fresh):
    """4.5 Mbps is outside the SDK's list.

    Our Port sets it through pyserial, and only servos configured for 4.5 Mbps (Baud Rate 7) hear
    the line.
    """
    emu, _, _ = fresh
    assert not sdk.PortHandler(emu.path).setBaudRate(4_500_000)
    port = Port(emu.path, timeout_ms=20)
    assert port.openPort() and port.setBaudRate(4_500_000)
    ph = sdk.PacketHandler(2.0)
    assert ph.ping(port, 1)[1] == sdk.COMM_RX_TIMEOUT
    emu.call('servo', 'set', 'baud_rate', 7, servo_id=1)
    assert ph.ping(port, 1)[:2] == (1020, sdk.COMM_SUCCESS)
    port.closePort()


def test_return_delay_holds_the_replies(fresh):
    """Return Delay Time 250 (500 µs) delays each of the 21 replies of a Sync Read; 0 does not."""
    emu, sdk_port, ph = fresh
    sdk_port.closePort()
    port = Port(emu.path, timeout_ms=500)  # generous: a loaded machine may starve the emulator
    assert port.openPort() and port.setBaudRate(4_000_000)
    group = sdk.GroupSyncRead(port, ph, 132, 4)
    for servo_id in IDS:
        group.addParam(servo_id)

    def quickest_read():
        times = []
        for _ in range(10):
            t0 = time.perf_counter()
            assert group.txRxPacket() == sdk.COMM_SUCCESS
            times.append(time.perf_counter() - t0)
        return min(times)

    delays = len(IDS) * 500e-6     # each servo replies 500 µs after the one before it
    slow = quickest_read()
    zero = sdk.GroupSyncWrite(port, ph, 9, 1)
    for servo_id in IDS:
        zero.addParam(servo_id, [0])
    assert zero.txPacket() == sdk.COMM_SUCCESS
    fast = quickest_read()
    print(f'quickest Sync Read of {len(IDS)}: {slow * 1e3:.2f} ms with Return Delay Time 250, '
          f'{fast * 1e3:.2f} ms with 0')
    # A load can only lengthen a read: never quicker than the delays (which the emulator waits
    # out from the request's arrival), and without them one of ten reads is quicker than that.
    assert slow >= delays
    assert fast < delays
    port.closePort()


def test_old_firmware_ignores_fast_sync_read(tmp_path):
    """Servos before firmware 45 do not answer Fast Sync Read; plain Sync Read still works."""
    with EmulatorProcess('servos.yaml', tmp_path / 'ttyDXL', firmware=44) as emu:
        port, ph = connect(emu.path)
        group = sdk.GroupSyncRead(port, ph, 132, 4)
        group.addParam(1)
        assert group.fastSyncRead() == sdk.COMM_RX_TIMEOUT
        assert group.txRxPacket() == sdk.COMM_SUCCESS
        port.closePort()


@pytest.mark.parametrize('inherited', ['ignored', 'blocked'])
def test_sigint_stops_the_emulator_whatever_its_parent_left(tmp_path, inherited):
    """A child inherits ignored and blocked signals.

    An emulator started with SIGINT so used to hang at the end of the bring-up test. It stops on
    SIGINT either way.
    """
    import signal
    import subprocess
    import sys

    def preexec():
        if inherited == 'ignored':
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        else:
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})

    log = open(tmp_path / 'emulator.log', 'wb')
    proc = subprocess.Popen([sys.executable, '-m', 'rotation_control.cli', 'servo-emulator',
                             '--link', str(tmp_path / 'ttyDXL')], stdout=log,
                            stderr=subprocess.STDOUT, preexec_fn=preexec)
    try:
        deadline = time.monotonic() + 30
        while 'Ctrl-C to stop' not in (tmp_path / 'emulator.log').read_text():
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.1)
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=10) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
        log.close()
    assert 'served' in (tmp_path / 'emulator.log').read_text()


def test_the_packet_log_keeps_the_newest_and_counts_them_all():
    """The emulator keeps the last LOG_PACKETS packets (bounded memory over hours) and a count."""
    from rotation_control.servo.emulator import LOG_PACKETS, ServoBus
    bus = ServoBus.from_config(load_bus_config('servos.yaml'))
    ping = p.instruction_packet(1, p.Instruction.PING)
    packets = p.StreamParser().feed(ping)[0]
    for _ in range(LOG_PACKETS + 5):
        bus.handle(packets[0])
    assert bus.packets_received == LOG_PACKETS + 5 and len(bus.received()) == LOG_PACKETS
