# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Unit conversions and model facts against the ROBOTIS datasheet figures (12.0 V)."""
import math

import pytest

from rotation_control.errors import ConfigError
from rotation_control.servo import units
from rotation_control.servo.config import load_bus_config
from rotation_control.servo.control_table import BY_ADDRESS, TABLE, load_models

MODELS = load_models()
XM430, XM540 = MODELS['XM430-W350'], MODELS['XM540-W270']


def test_control_table_addresses_match_emanual():
    """The items the driver uses sit at the e-Manual's addresses with the e-Manual's sizes."""
    expected = {'model_number': (0, 2), 'firmware_version': (6, 1), 'id': (7, 1),
                'baud_rate': (8, 1), 'return_delay_time': (9, 1), 'operating_mode': (11, 1),
                'current_limit': (38, 2), 'torque_enable': (64, 1),
                'hardware_error_status': (70, 1), 'goal_current': (102, 2),
                'goal_velocity': (104, 4), 'goal_position': (116, 4),
                'present_current': (126, 2), 'present_velocity': (128, 4),
                'present_position': (132, 4)}
    assert {n: (TABLE[n].address, TABLE[n].size) for n in expected} == expected
    assert len(BY_ADDRESS) == len(TABLE)


def test_items_do_not_overlap():
    """No two control-table items share a byte."""
    spans = sorted((i.address, i.address + i.size) for i in TABLE.values())
    assert all(a_end <= b_start for (_, a_end), (b_start, _) in zip(spans, spans[1:]))


def test_model_numbers_and_torque_constants():
    """XM430-W350 is 1020 with 4.1 N·m / 2.3 A; XM540-W270 is 1120 with 10.6 N·m / 4.4 A."""
    assert (XM430.model_number, XM540.model_number) == (1020, 1120)
    assert XM430.torque_constant == pytest.approx(1.783, abs=1e-3)
    assert XM540.torque_constant == pytest.approx(2.409, abs=1e-3)


@pytest.mark.parametrize('model, amps, torque', [(XM430, 2.3, 4.1), (XM540, 4.4, 10.6)])
def test_stall_current_gives_stall_torque(model, amps, torque):
    """The datasheet's stall current in Goal Current counts (2.69 mA) yields the stall torque."""
    counts = units.amps_to_current(amps, model)
    assert counts == round(amps / 0.00269)
    assert units.current_to_torque(counts, model) == pytest.approx(torque, rel=2e-3)
    assert units.torque_to_current(torque, model) == counts
    assert units.torque_to_current(-torque, model, direction=-1) == counts


def test_current_limit_in_amps():
    """Current Limit 1193 counts is 3.21 A (XM430); 2047 counts is 5.51 A (XM540)."""
    assert XM430.max_current == pytest.approx(3.209, abs=1e-3)
    assert XM540.max_current == pytest.approx(5.506, abs=1e-3)


def test_position_ticks_to_radians():
    """4096 ticks per turn; 2048 is the joint offset; direction mirrors about the centre."""
    assert units.ticks_to_rad(2048) == 0.0
    assert units.ticks_to_rad(3072) == pytest.approx(math.pi / 2)
    assert units.ticks_to_rad(1024, direction=-1, offset=0.1) == pytest.approx(math.pi / 2 + 0.1)
    assert units.rad_to_ticks(math.pi) == 4096
    for ticks in (0, 1, 2047, 2048, 4095, -5000, 100000):
        assert units.rad_to_ticks(units.ticks_to_rad(ticks, -1, 0.3), -1, 0.3) == ticks
    assert units.RAD_PER_TICK == pytest.approx(math.radians(0.088), rel=0.002)


def test_velocity_units():
    """0.229 rev/min per count: the no-load speed 46 rev/min (XM430-W350) is 201 counts."""
    assert units.velocity_to_rad_s(1) == pytest.approx(0.229 * 2 * math.pi / 60)
    assert units.rad_s_to_velocity(XM430.no_load_speed) == round(46 / 0.229)
    assert units.velocity_to_rad_s(-201, direction=-1) == pytest.approx(4.82, abs=0.01)


def test_bus_config_reads_joints_by_name():
    """servos.yaml gives 21 joints with unique IDs, mirrored joints at direction -1."""
    config = load_bus_config()
    assert len(config.joints) == 21 and len(set(j.id for j in config.joints)) == 21
    by_name = {j.name: j for j in config.joints}
    assert by_name['r_shoulder_roll'].direction == -1
    assert by_name['waist_pitch'].model is not None and by_name['waist_pitch'].id == 3
    assert by_name['l_knee'].max_torque == pytest.approx(10.6)


def test_bus_config_errors_list_choices(tmp_path):
    """An unknown model or operating mode is a ConfigError listing the valid ones."""
    bad = tmp_path / 'servos.yaml'
    bad.write_text('baudrate: 4000000\njoints:\n  a: {id: 1, model: XM999}\n')
    with pytest.raises(ConfigError, match='XM430-W210, XM430-W350, XM540-W150, XM540-W270'):
        load_bus_config(bad)
    bad.write_text('baudrate: 4000000\njoints:\n  a: {id: 1, model: XM430-W350, '
                   'operating_mode: velocity}\n')
    with pytest.raises(ConfigError, match='current, current_based_position'):
        load_bus_config(bad)
    bad.write_text('baudrate: 1234\njoints: {}\n')
    with pytest.raises(ConfigError, match='4000000'):
        load_bus_config(bad)


def test_bus_config_overrides_port_and_baud():
    """A launch parameter can point the config at another port and baud rate."""
    config = load_bus_config(port='/tmp/ttyDXL', baudrate=2_000_000)
    assert (config.port, config.baudrate) == ('/tmp/ttyDXL', 2_000_000)
    assert config.driver.timeout == pytest.approx(0.04)


@pytest.mark.parametrize('model', [XM430, XM540], ids=lambda m: m.name)
def test_gain_registers_round_trip_stiffness_and_damping(model):
    """kp [N·m/rad] and kd [N·m·s/rad] to Position P/D Gain and back, within one count.

    The default P Gain of 800 is about 20-26 N·m/rad.
    """
    for kp in (1.0, 25.0, 120.0):
        gain = units.stiffness_to_p_gain(kp, model)
        step = units.p_gain_to_stiffness(1, model)
        assert abs(units.p_gain_to_stiffness(gain, model) - kp) <= step / 2 + 1e-12
    for kd in (0.01, 0.3, 2.0):
        gain = units.damping_to_d_gain(kd, model)
        step = units.d_gain_to_damping(1, model)
        assert abs(units.d_gain_to_damping(gain, model) - kd) <= step / 2 + 1e-12
    assert 19 < units.p_gain_to_stiffness(800, model) < 27


def test_emulated_position_loop_is_kp_error_minus_kd_rate():
    """The emulator's current-based position loop, registers set from (kp, kd).

    Gives kp (q_goal - q) - kd v in joint units, mirrored joints included, clipped to Goal Current.
    """
    from rotation_control.servo.emulator import ServoBus
    bus = ServoBus.from_config(load_bus_config())
    kp, kd, q_goal = 35.0, 0.25, 0.3
    for servo_id, joint in bus.joints.items():
        s = bus.servos[servo_id]
        s.set('operating_mode', 5)
        s.set('torque_enable', 1)
        s.set('position_p_gain', units.stiffness_to_p_gain(kp, joint.model))
        s.set('position_d_gain', units.damping_to_d_gain(kd, joint.model))
        s.set('goal_position', units.rad_to_ticks(q_goal, joint.direction, joint.offset))
        s.set('goal_current', joint.model.current_limit)
    state = {j.name: (0.28, 0.4) for j in bus.joints.values()}
    torques = bus.joint_torques(state)
    for joint in bus.joints.values():
        expected = kp * (q_goal - 0.28) - kd * 0.4
        resolution = units.current_to_torque(1, joint.model) + kp * units.RAD_PER_TICK
        assert torques[joint.name] == pytest.approx(expected, abs=resolution), joint.name
    s = bus.servos[next(iter(bus.joints))]
    s.set('goal_current', 10)                                  # the mode's current limit
    joint = bus.joints[s.id]
    assert abs(bus.joint_torques(state)[joint.name]) == pytest.approx(
        units.current_to_torque(10, joint.model))
