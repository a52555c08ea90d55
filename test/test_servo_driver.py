# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The servo driver against the emulator: bring-up, ticks, command validation, every fault."""
import dataclasses
import json
import os
import re

import numpy as np
import pytest

from rotation_control.errors import ServoError
from rotation_control.servo import units
from rotation_control.servo.command_encoding import Command
from rotation_control.servo.config import DriverSettings, load_bus_config
from rotation_control.servo.control_table import OperatingMode
from rotation_control.servo.driver import ServoDriver, State
from rotation_control.servo.emulator_process import EmulatorProcess
from rotation_control.servo.protocol import Instruction as I

BASE = load_bus_config()
N = len(BASE.joints)
SETTINGS = DriverSettings(retries=1, fault_ticks=3, timeout=0.2, hardware_error_period=2,
                          reconnect_period=2)


def bus_config(link, mode=None, **settings):
    """servos.yaml at `link`, optionally every joint in `mode`, with test driver settings."""
    joints = BASE.joints
    if mode is not None:
        joints = tuple(dataclasses.replace(j, mode=mode) for j in joints)
    return dataclasses.replace(BASE, port=str(link), joints=joints,
                               driver=dataclasses.replace(SETTINGS, **settings))


@pytest.fixture
def emu(tmp_path):
    with EmulatorProcess('servos.yaml', tmp_path / 'ttyDXL') as process:
        yield process


@pytest.fixture
def driver(emu):
    d = ServoDriver(bus_config(emu.path))
    d.configure()
    d.activate()
    yield d
    d.shutdown()


def servo(emu, servo_id, name):
    return emu.call('servo', 'get', name, servo_id=servo_id)


def sent_since(emu, count, instruction=None):
    return [p for p in emu.call('bus', 'received')[count:]
            if instruction is None or p.instruction == instruction]


def run(driver, ticks, tau=None):
    return [driver.tick(Command(np.zeros(N) if tau is None else tau)) for _ in range(ticks)]


def run_until_active(driver, max_ticks=40):
    """Tick until the driver is active again (recovery takes a few ticks; more on a loaded machine)."""
    for _ in range(max_ticks):
        driver.tick(Command(np.zeros(N)))
        if driver.state == State.ACTIVE:
            return


def test_configure_checks_servos_and_writes_settings(emu):
    """Configure pings all, then writes return delay 0, operating mode and torque off."""
    d = ServoDriver(bus_config(emu.path))
    d.configure()
    assert d.state == State.INACTIVE and d.fast_read
    assert {servo(emu, i, 'return_delay_time') for i in (1, 3, 21)} == {0}
    assert servo(emu, 3, 'operating_mode') == OperatingMode.CURRENT
    assert len(emu.call('bus', 'received', I.PING)) == N
    d.shutdown()


def test_configure_names_every_problem(emu):
    """A wrong model and a missing servo are both listed in one error."""
    joints = list(BASE.joints)
    joints[0] = dataclasses.replace(joints[0], model=joints[2].model)      # neck_yaw as XM540
    joints.append(dataclasses.replace(joints[1], name='extra', id=42))
    config = dataclasses.replace(bus_config(emu.path), joints=tuple(joints))
    with pytest.raises(ServoError) as info:
        ServoDriver(config).configure()
    message = str(info.value)
    assert 'servo 1 (neck_yaw) is model number 1020, the config says XM540-W270 (1120)' in message
    assert 'servo 42 (extra) does not answer' in message


def test_configure_refuses_old_firmware(tmp_path):
    """Firmware below the model's minimum is refused with the version needed."""
    with EmulatorProcess('servos.yaml', tmp_path / 'ttyDXL', firmware=30) as emu:
        with pytest.raises(ServoError, match='runs firmware 30, at least 38'):
            ServoDriver(bus_config(emu.path)).configure()


def test_plain_sync_read_before_firmware_45(tmp_path):
    """Firmware 44 has no Fast Sync Read: the driver uses Sync Read, one per tick."""
    with EmulatorProcess('servos.yaml', tmp_path / 'ttyDXL', firmware=44) as emu:
        d = ServoDriver(bus_config(emu.path, hardware_error_period=1000))
        d.configure()
        d.activate()
        start = len(emu.call('bus', 'received'))
        run(d, 3)
        assert not d.fast_read
        kinds = [p.instruction for p in sent_since(emu, start)]
        assert kinds == [I.SYNC_READ, I.SYNC_WRITE] * 3
        d.shutdown()


def test_open_fails_with_a_hint(tmp_path):
    """A port that does not exist is a ServoError saying what to check."""
    with pytest.raises(ServoError, match='plugged in'):
        ServoDriver(bus_config(tmp_path / 'nothing')).configure()


def test_latency_timer_warning(emu, tmp_path):
    """A USB latency timer above 1 ms gives a warning with the command that fixes it."""
    device = os.path.basename(os.path.realpath(emu.path))
    sysfs = tmp_path / 'sysfs'
    (sysfs / device).mkdir(parents=True)
    (sysfs / device / 'latency_timer').write_text('16\n')
    d = ServoDriver(bus_config(emu.path), usb_sysfs=str(sysfs))
    d.configure()
    assert len(d.warnings) == 1 and '16 ms' in d.warnings[0] and 'latency_timer' in d.warnings[0]
    assert d.status()['warnings'] == d.warnings
    d.shutdown()


def test_activate_starts_from_present_positions(emu):
    """In current-based position mode, torque comes on with Goal Position = Present Position."""
    emu.call('physics', 'set_position', 'l_knee', 0.3)
    emu.call('physics', 'set_position', 'r_hip_roll', -0.2)     # a mirrored joint
    d = ServoDriver(bus_config(emu.path, mode=OperatingMode.CURRENT_BASED_POSITION))
    d.configure()
    d.activate()
    for servo_id in (13, 17, 1):
        assert servo(emu, servo_id, 'goal_position') == servo(emu, servo_id, 'present_position')
        assert servo(emu, servo_id, 'torque_enable') == 1
    assert servo(emu, 13, 'present_position') == units.rad_to_ticks(0.3)
    assert servo(emu, 17, 'present_position') == units.rad_to_ticks(0.2)
    d.shutdown()
    assert servo(emu, 13, 'torque_enable') == 0


def test_tick_reads_joints_and_writes_currents(emu, driver):
    """One Fast Sync Read and one Sync Write per tick; torques become currents with direction."""
    emu.call('physics', 'set_position', 'r_shoulder_roll', 0.25, 1.5)
    start = len(emu.call('bus', 'received'))
    tau = np.linspace(0.1, 1.0, N)
    result = driver.tick(Command(tau))
    assert result.written
    k = BASE.joint_names.index('r_shoulder_roll')
    assert result.reading.q[k] == pytest.approx(0.25, abs=units.RAD_PER_TICK)
    assert result.reading.v[k] == pytest.approx(1.5, abs=units.RAD_S_PER_VELOCITY_UNIT)
    kinds = [p.instruction for p in sent_since(emu, start)]
    assert kinds == [I.FAST_SYNC_READ, I.SYNC_WRITE]
    joint = BASE.joints[k]
    expected = units.torque_to_current(tau[k], joint.model, joint.direction)
    assert expected < 0 < tau[k]
    assert servo(emu, joint.id, 'goal_current') == expected
    torques = emu.call('physics', 'tau')
    assert torques['r_shoulder_roll'] == pytest.approx(tau[k], abs=0.01)
    run(driver, 1)
    assert [p.instruction for p in sent_since(emu, start)][2:] == [
        I.FAST_SYNC_READ, I.FAST_SYNC_READ, I.SYNC_WRITE]         # hardware error check


def test_mixed_modes_come_on_holding_without_current(emu):
    """Torque on with some joints in current-based position mode and the others in current mode.

    The position joints hold their present angle, the current-mode ones get 0 current.
    """
    joints = tuple(dataclasses.replace(j, mode=OperatingMode.CURRENT_BASED_POSITION)
                   if j.name.startswith('l_') else j for j in BASE.joints)
    d = ServoDriver(dataclasses.replace(bus_config(emu.path), joints=joints))
    d.configure()
    d.activate()
    for j in joints:
        if j.mode == OperatingMode.CURRENT_BASED_POSITION:
            assert servo(emu, j.id, 'goal_position') == servo(emu, j.id, 'present_position')
        else:
            assert servo(emu, j.id, 'goal_current') == 0, j.name
    d.shutdown()


def test_current_based_position_command(emu):
    """In current-based position mode the goal angle is written.

    With the current of the stall torque as the loop's limit (the loop makes the torque); without
    gains, none are written.
    """
    d = ServoDriver(bus_config(emu.path, mode=OperatingMode.CURRENT_BASED_POSITION))
    d.configure()
    d.activate()
    start = len(emu.call('bus', 'received'))
    q = np.full(N, 0.1)
    assert d.tick(Command(np.full(N, -2.0), q)).written
    joint = BASE.joints[7]                                  # r_shoulder_roll, direction -1
    assert servo(emu, joint.id, 'goal_position') == units.rad_to_ticks(0.1, -1)
    assert servo(emu, joint.id, 'goal_current') == units.amps_to_current(2.3, joint.model)
    assert servo(emu, joint.id, 'position_p_gain') == 800         # the servo's default, kept
    assert [p.instruction for p in sent_since(emu, start)] == [I.FAST_SYNC_READ, I.SYNC_WRITE]
    d.shutdown()


def test_position_loop_gains_are_written_once_and_lead_the_goal(emu):
    """Stiffness and damping become Position P and D Gain (I = 0) in one Sync Write.

    Repeated only when they change; the goal angle is q + kd v / kp, since the servo's loop has no
    rate input; the emulated loop then makes kp (q_goal - q) - kd dq/dt.
    """
    d = ServoDriver(bus_config(emu.path, mode=OperatingMode.CURRENT_BASED_POSITION))
    d.configure()
    d.activate()
    kp, kd = np.full(N, 40.0), np.full(N, 0.4)
    kp[0] = 10.0
    q, v = np.full(N, 0.1), np.full(N, 0.5)
    start = len(emu.call('bus', 'received'))
    for _ in range(3):
        assert d.tick(Command(np.zeros(N), q, v, kp, kd)).written
    gain_writes = [p for p in sent_since(emu, start, I.SYNC_WRITE)
                   if int.from_bytes(p.params[:2], 'little') == 80]
    assert len(gain_writes) == 1 and d.status()['counters']['gain_writes'] == 1
    joint = BASE.joints[12]                                 # l_knee, XM540-W270
    assert joint.name == 'l_knee'
    p_gain = servo(emu, joint.id, 'position_p_gain')
    d_gain = servo(emu, joint.id, 'position_d_gain')
    assert servo(emu, joint.id, 'position_i_gain') == 0
    assert units.p_gain_to_stiffness(p_gain, joint.model) == pytest.approx(40.0, rel=0.01)
    assert units.d_gain_to_damping(d_gain, joint.model) == pytest.approx(0.4, rel=0.01)
    assert servo(emu, joint.id, 'goal_position') == units.rad_to_ticks(0.1 + 0.4 * 0.5 / 40.0)
    assert servo(emu, BASE.joints[0].id, 'goal_position') == units.rad_to_ticks(
        0.1 + 0.4 * 0.5 / 10.0)
    kp[3] = 41.0
    assert d.tick(Command(np.zeros(N), q, v, kp, kd)).written
    assert d.status()['counters']['gain_writes'] == 2
    d.shutdown()


@pytest.mark.parametrize('change, reason', [
    ({'kp': np.full(N, -1.0)}, 'beyond_limits'),
    ({'kd': np.full(N, 1e3)}, 'beyond_limits'),             # D Gain register holds 16383
    ({'kp': np.full(N, np.nan)}, 'not_finite'),
    ({'kd': None}, 'wrong_size'),                           # one gain without the other
    ({'v': np.zeros(N - 1)}, 'wrong_size'),
])
def test_bad_gains_never_reach_the_bus(emu, change, reason):
    """Negative, non-finite or unrepresentable gains, or half a pair, refuse the command."""
    d = ServoDriver(bus_config(emu.path, mode=OperatingMode.CURRENT_BASED_POSITION))
    d.configure()
    d.activate()
    good = dict(tau=np.zeros(N), q=np.zeros(N), v=np.zeros(N), kp=np.full(N, 30.0),
                kd=np.full(N, 0.3))
    start = len(emu.call('bus', 'received'))
    result = d.tick(Command(**dict(good, **change)))
    assert (result.written, result.reason) == (False, reason)
    assert sent_since(emu, start, I.SYNC_WRITE) == []
    assert d.tick(Command(**good)).written
    d.shutdown()


@pytest.mark.parametrize('tau, reason', [
    (np.full(N, np.nan), 'not_finite'),
    (np.full(N, np.inf), 'not_finite'),
    (np.zeros(N - 1), 'wrong_size'),
    (np.full(N, 4.2), 'beyond_limits'),           # XM430-W350 stall torque is 4.1 N·m
])
def test_bad_commands_never_reach_the_bus(emu, driver, tau, reason):
    """A refused command is counted and no Sync Write leaves the driver."""
    start = len(emu.call('bus', 'received'))
    result = driver.tick(Command(tau))
    assert (result.written, result.reason) == (False, reason)
    assert result.reading is not None
    assert sent_since(emu, start, I.SYNC_WRITE) == []
    assert driver.status()['counters'][f'rejected.{reason}'] == 1
    assert driver.tick(Command(np.zeros(N))).written


def test_bad_commands_in_a_row_mean_safe_state(emu, driver):
    """`fault_ticks` refused commands in a row turn torque off."""
    run(driver, 3, np.full(N, np.nan))
    assert driver.state == State.SAFE
    assert servo(emu, 5, 'torque_enable') == 0


def test_corrupt_reply_is_retried_within_the_tick(emu, driver):
    """One CRC error: counted, retried, and the tick still reads and writes."""
    emu.call('bus', 'corrupt_replies', 1)
    result = driver.tick(Command(np.zeros(N)))
    assert result.written and result.reading is not None
    counters = driver.status()['counters']
    assert counters['crc_error'] == 1 and counters['retries'] == 1
    assert counters.get('failed_ticks', 0) == 0
    assert driver.status()['level'] == 'ok' and driver.status()['recent_faults'] == {'retry': 1}


def test_diagnostics_level_follows_recent_faults(emu):
    """Retried transfers are counted and warn only above `warn_retries` within `warn_window`.

    A failed tick warns for `warn_window`; then the level is OK again, the counters kept.
    """
    now = [100.0]
    d = ServoDriver(bus_config(emu.path, warn_window=5.0, warn_retries=2), clock=lambda: now[0])
    d.configure()
    d.activate()
    try:
        for _ in range(2):
            emu.call('bus', 'corrupt_replies', 1)
            assert d.tick(Command(np.zeros(N))).written
        assert d.status()['level'] == 'ok' and d.status()['recent_faults'] == {'retry': 2}
        emu.call('bus', 'corrupt_replies', 1)
        assert d.tick(Command(np.zeros(N))).written
        assert d.status()['level'] == 'warn'          # a third retry within the window
        now[0] += 5.1
        assert d.status()['level'] == 'ok' and d.status()['recent_faults'] == {}
        emu.call('bus', 'drop_replies', 2)            # the transfer and its one retry
        assert d.tick(Command(np.zeros(N))).reading is None
        assert d.status()['recent_faults'] == {'retry': 1, 'failed_tick': 1}
        now[0] += 4.9
        assert d.tick(Command(np.zeros(N))).written
        assert d.status()['level'] == 'warn'          # the failed tick is 4.9 s old
        now[0] += 0.2
        status = d.status()
        assert status['level'] == 'ok' and status['state'] == 'active'
        assert status['counters']['failed_ticks'] == 1 and status['counters']['retries'] == 4
    finally:
        d.shutdown()


def test_missing_replies_safe_state_then_recovery(emu, driver):
    """Replies stop: after `fault_ticks` failed ticks torque goes off while ticks go on.

    When replies come back the driver brings torque back from the present positions.
    """
    emu.call('bus', 'drop_replies', 8)
    results = run(driver, 4)
    assert [r.reading is None for r in results] == [True] * 4
    assert driver.state == State.SAFE and driver.status()['level'] == 'error'
    assert servo(emu, 10, 'torque_enable') == 0
    results = run(driver, 6)
    assert results[-1].reading is not None and driver.state == State.ACTIVE
    assert servo(emu, 10, 'torque_enable') == 1
    counters = driver.status()['counters']
    assert counters['missing_reply'] == 8 and counters['safe_state_entries'] == 1
    assert counters['recoveries'] == 1


@pytest.mark.parametrize('kind', ['overload', 'overheating', 'voltage', 'encoder'])
def test_hardware_error_reboot_and_recover(emu, driver, kind):
    """A hardware error: counted by kind, safe state, reboot, torque back on."""
    emu.call('bus', 'hardware_error', 12, kind)
    run(driver, 2)
    assert driver.state == State.SAFE
    assert driver.status()['hardware_errors'] in ({12: [kind]}, {})
    run_until_active(driver)
    assert driver.state == State.ACTIVE
    counters = driver.status()['counters']
    assert counters[f'hardware_error.{kind}'] == 1 and counters['reboots'] == 1
    assert emu.call('servo', 'reboots', servo_id=12) == 1
    assert servo(emu, 12, 'torque_enable') == 1


def test_persistent_hardware_error_keeps_the_safe_state(emu, driver):
    """While the fault persists the driver stays safe and retries the reboot; then recovers."""
    emu.call('bus', 'hardware_error', 7, 'overheating', persistent=True)
    run(driver, 8)
    assert driver.state == State.SAFE
    assert driver.status()['hardware_errors'] == {7: ['overheating']}
    assert driver.status()['counters']['reboots'] >= 2
    emu.call('servo', 'clear_persistent_error', servo_id=7)
    run_until_active(driver)
    assert driver.state == State.ACTIVE and driver.status()['hardware_errors'] == {}


def test_port_lost_and_back(emu, driver):
    """Unplugged adapter: ticks keep returning, counted as port_lost; plugged back.

    Reconnect, torque off (the pending safe state), then back up.
    """
    run(driver, 1)
    emu.call('link', 'vanish')
    results = run(driver, 5)
    assert all(r.reading is None for r in results) and driver.state == State.SAFE
    assert not driver.status()['port_open']
    emu.call('link', 'restore')
    run_until_active(driver)
    assert driver.state == State.ACTIVE
    counters = driver.status()['counters']
    assert counters['port_lost'] >= 1 and counters['reconnects'] == 1
    assert counters['recoveries'] == 1
    assert driver.tick(Command(np.zeros(N))).written


def test_hold_safe_state(emu):
    """safe_state 'hold': the servos switch to current-based position at the last positions."""
    emu.call('physics', 'set_position', 'l_elbow', 0.4)
    d = ServoDriver(bus_config(emu.path, safe_state='hold'))
    d.configure()
    d.activate()
    run(d, 1)
    emu.call('bus', 'drop_replies', 6)
    run(d, 3)
    assert d.state == State.SAFE
    assert servo(emu, 6, 'operating_mode') == OperatingMode.CURRENT_BASED_POSITION
    assert servo(emu, 6, 'torque_enable') == 1
    assert servo(emu, 6, 'goal_position') == units.rad_to_ticks(0.4)
    run(d, 6)
    assert d.state == State.ACTIVE
    assert servo(emu, 6, 'operating_mode') == OperatingMode.CURRENT
    d.shutdown()


def test_lifecycle_order_and_status(emu):
    """Out-of-order transitions name the state; status() is JSON-ready plain data."""
    d = ServoDriver(bus_config(emu.path))
    with pytest.raises(ServoError, match='state unconfigured; it must be active or safe'):
        d.tick()
    d.configure()
    with pytest.raises(ServoError, match='cannot configure'):
        d.configure()
    d.activate()
    assert d.tick().reason == 'no_command' and d.status()['level'] == 'ok'
    d.deactivate()
    assert servo(emu, 1, 'torque_enable') == 0 and d.state == State.INACTIVE
    json.dumps(d.status())
    d.shutdown()
    assert d.status()['state'] == 'finalized'


@pytest.mark.parametrize('physics, timeout, ticks', [('mujoco', 0.05, 40)])
def test_simulator_physics_behind_the_emulator(tmp_path, physics, timeout, ticks):
    """With --physics the servos' torques move the simulated humanoid.

    With zero torque it sags under gravity and the driver reads the motion through the bus.
    """
    with EmulatorProcess('servos.yaml', tmp_path / 'ttyDXL', physics=physics) as emu:
        d = ServoDriver(bus_config(emu.path, timeout=timeout))
        d.configure()
        d.activate()
        first = d.tick(Command(np.zeros(N))).reading
        results = run(d, ticks)
        last = results[-1].reading
        assert all(r.written for r in results)
        assert np.all(np.isfinite(last.q)) and np.max(np.abs(last.q - first.q)) > 1e-3
        assert emu.call('link', 'handler_errors') == []
        torques = emu.call('physics', 'tau')
        assert np.allclose(torques, 0.0)
        d.shutdown()


def test_bring_up_reboots_a_servo_in_hardware_error(emu):
    """A servo already in overload at bring-up is rebooted; a persistent fault refuses it."""
    emu.call('bus', 'hardware_error', 9, 'overload')
    d = ServoDriver(bus_config(emu.path))
    d.configure()
    assert emu.call('servo', 'reboots', servo_id=9) == 1
    assert d.status()['counters']['reboots'] == 1 and d.status()['level'] == 'warn'
    d.activate()
    assert d.tick(Command(np.zeros(N))).written
    d.shutdown()
    emu.call('bus', 'hardware_error', 9, 'encoder', persistent=True)
    with pytest.raises(ServoError, match='servo 9 .* even after a reboot'):
        ServoDriver(bus_config(emu.path)).configure()


def test_a_retried_transfer_says_how_long_it_waited_and_what_came_later(emu, driver):
    """A dropped reply: its retry is recorded with the wait and the bytes that came after it."""
    emu.call('bus', 'drop_replies', 1)
    result = driver.tick(Command(np.zeros(N)))
    assert result.written and result.reading is not None
    (text,) = driver.status()['transfer_errors']
    waited = float(re.search(r'after ([0-9.]+) ms', text).group(1))
    assert waited >= 1e3 * driver.settings.timeout
    assert 'missing reply' in text and text.endswith('0 bytes came later')   # dropped, not late
