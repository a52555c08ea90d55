# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The nodes' pure helpers, without rclpy.init.

Commands, stamp matching, conversions, the estimator, the shm cleaner.
"""
import fcntl
import math
import os

import numpy as np
import pytest
from sensor_msgs.msg import JointState

from rotation_control.nodes import conversions as cv
from rotation_control.nodes.command_checks import (CommandRejected, check_tick, parse_command,
                                                   parse_gains, safe_torque)
from rotation_control.nodes.stamp_sync import StampSync

NAMES = ('a', 'b', 'c')


def msg(names=NAMES, effort=(1.0, 2.0, 3.0), position=(), velocity=()):
    m = JointState()
    m.name, m.effort = list(names), list(effort)
    m.position, m.velocity = list(position), list(velocity)
    return m


def test_gains_in_another_order_are_reordered():
    """/joint_command_gains: position = kp, velocity = kd, put in the robot's order."""
    kp, kd = parse_gains(msg(('c', 'a', 'b'), (), (3.0, 1.0, 2.0), (0.3, 0.1, 0.2)), NAMES)
    np.testing.assert_array_equal(kp, [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(kd, [0.1, 0.2, 0.3])


@pytest.mark.parametrize('bad, reason', [
    (msg(effort=(), position=(1.0, 2.0, 3.0), velocity=(0.1, math.nan, 0.1)), 'not_finite'),
    (msg(effort=(), position=(1.0, -2.0, 3.0), velocity=(0.1, 0.1, 0.1)), 'negative'),
    (msg(effort=(), position=(1.0, 2.0, 3.0), velocity=()), 'field_length'),
    (msg(('a', 'b'), (), (1.0, 2.0), (0.1, 0.1)), 'wrong_count'),
    (msg(('a', 'b', 'x'), (), (1.0, 2.0, 3.0), (0.1, 0.1, 0.1)), 'unknown_names'),
])
def test_bad_gains_are_rejected_with_a_reason(bad, reason):
    """Gains with a NaN, a negative value, a missing field or wrong names are refused."""
    with pytest.raises(CommandRejected) as err:
        parse_gains(bad, NAMES)
    assert err.value.reason == reason


def test_command_in_another_order_is_reordered():
    """A command naming the joints in another order is put in the robot's order."""
    cmd = parse_command(msg(('c', 'a', 'b'), (3.0, 1.0, 2.0)), NAMES, 7)
    np.testing.assert_array_equal(cmd.tau, [1.0, 2.0, 3.0])
    assert cmd.position is None and cmd.stamp_ns == 7


@pytest.mark.parametrize('bad, reason', [
    (msg(effort=(1.0, math.nan, 3.0)), 'not_finite'),
    (msg(effort=(1.0, 2.0, 3.0), position=(0.0, math.inf, 0.0)), 'not_finite'),
    (msg(('a', 'b'), (1.0, 2.0)), 'wrong_count'),
    (msg(('a', 'b', 'x')), 'unknown_names'),
    (msg(('a', 'a', 'b')), 'duplicate_names'),
    (msg(effort=(1.0, 2.0)), 'field_length'),
    (msg(effort=()), 'field_length'),
    (msg(velocity=(0.0,)), 'field_length'),
])
def test_malformed_command_is_rejected_with_its_reason(bad, reason):
    """NaN, wrong count, unknown or repeated names, bad field lengths: rejected by reason."""
    with pytest.raises(CommandRejected) as info:
        parse_command(bad, NAMES, 0)
    assert info.value.reason == reason


def test_command_for_another_tick_is_late_or_future():
    """Only the command answering this tick's state is applied."""
    cmd = parse_command(msg(), NAMES, 100)
    check_tick(cmd, 100)
    with pytest.raises(CommandRejected, match='arrived'):
        check_tick(cmd, 200)
    with pytest.raises(CommandRejected, match='ahead'):
        check_tick(cmd, 50)


def test_safe_torque_is_damping_within_limits():
    """The safe command is -d q_dot, clipped, and finite even for a non-finite rate."""
    tau = safe_torque([1.0, -100.0, math.nan], 0.5, np.array([1.0, 1.0, 1.0]))
    np.testing.assert_array_equal(tau, [-0.5, 1.0, 0.0])


def test_stamp_sync_completes_drops_and_repeats():
    """A tick completes once per stamp; older incomplete ones are dropped; repeats re-send."""
    done, repeats = [], []
    sync = StampSync(('x', 'y'), lambda ns, m: done.append((ns, dict(m))), repeats.append)
    sync.add('x', 1, 'x1')
    sync.add('x', 2, 'x2')
    sync.add('y', 2, 'y2')
    assert done == [(2, {'x': 'x2', 'y': 'y2'})] and sync.dropped == 1
    sync.add('y', 1, 'late')  # older than the last complete: ignored
    sync.add('x', 2, 'again')
    sync.add('y', 2, 'again')
    assert repeats == [2] and len(done) == 1


def test_odometry_round_trip_is_the_core_base_state():
    """Odometry carries q[:7] and v[:6] of the core unchanged."""
    q = np.array([0.1, -0.2, 0.3, 0.0, 0.0, math.sin(0.3), math.cos(0.3)])
    v = np.arange(6, dtype=float)
    qb, vb = cv.base_from_odometry(cv.odometry(5, q, v))
    np.testing.assert_allclose(qb, q)
    np.testing.assert_allclose(vb, v)
    assert cv.stamp_ns(cv.stamp(3 * cv.NS + 17)) == 3 * cv.NS + 17


def test_leg_imu_estimator_recovers_a_standing_base(robot):
    """At rest on the feet, IMU + leg kinematics give the base height and zero velocity."""
    from rotation_control.estimation import LegImuEstimator
    q = robot.standing_configuration('stand')
    est = LegImuEstimator(robot)
    for k in range(3):
        qe, ve = est.update(k * 16_666_667, q[7:], np.zeros(robot.na), q[3:7], np.zeros(3),
                            np.array([0.0, 0.0, 9.81]))
    assert qe[2] == pytest.approx(q[2], abs=1e-9)
    np.testing.assert_allclose(ve, 0.0, atol=1e-9)


def test_leg_imu_estimator_does_not_jump_when_another_corner_of_the_foot_is_lowest(robot):
    """Standing flat, a tiny ankle roll back and forth makes one edge of the foot the lowest.

    Then the other: the foot rocks, the base barely moves. The estimate must follow that (the
    lowest point that rests on the ground changed, so it is re-anchored), not jump by the foot's
    width (the graph test saw 7 cm for one tick when the anchor was the geometry).
    """
    from rotation_control.estimation import LegImuEstimator
    q = robot.standing_configuration('stand')
    ankle = robot.joint_index('l_ankle_roll')
    est = LegImuEstimator(robot)
    positions = []
    for k, eps in enumerate([0.0, 1e-4, -1e-4, 1e-4, -1e-4]):
        qj = q[7:].copy()
        qj[ankle] += eps
        qe, _ = est.update(k * 16_666_667, qj, np.zeros(robot.na), q[3:7], np.zeros(3),
                           np.array([0.0, 0.0, 9.81]))
        positions.append(qe[:3])
    steps = np.abs(np.diff(positions, axis=0)).max()
    assert steps < 1e-3, f'the base estimate jumped {steps * 1e3:.1f} mm'


def test_leg_imu_estimator_is_ballistic_in_free_fall(robot):
    """Reading zero specific force, the base falls at g."""
    from rotation_control.estimation import LegImuEstimator
    q = robot.standing_configuration('stand')
    est = LegImuEstimator(robot)
    est.update(0, q[7:], np.zeros(robot.na), q[3:7], np.zeros(3), np.array([0.0, 0.0, 9.81]))
    z0 = est.p[2]
    dt_ns = 10_000_000
    for k in range(1, 11):
        qe, ve = est.update(k * dt_ns, q[7:], np.zeros(robot.na), q[3:7], np.zeros(3), np.zeros(3))
    assert est.in_flight
    assert ve[2] == pytest.approx(-9.81 * 0.1, rel=1e-9)
    assert qe[2] == pytest.approx(z0 - 0.5 * 9.81 * 0.1 ** 2, rel=1e-6)


def test_shm_cleaner_removes_only_unheld_new_files(tmp_path):
    """Files whose lock is free go; held ones and ones that existed before stay."""
    from rotation_control.nodes.dds_shm import remove_stale, snapshot
    for name in ('fastdds_old', 'fastdds_old_el'):
        (tmp_path / name).write_text('')
    before = snapshot(tmp_path)
    for name in ('fastdds_dead', 'fastdds_dead_el', 'fastdds_live', 'fastdds_live_el',
                 'fastdds_port9', 'sem.fastdds_port9_mutex'):
        (tmp_path / name).write_text('')
    fd = os.open(tmp_path / 'fastdds_live_el', os.O_RDWR)
    pid = os.fork()
    if pid == 0:  # a child holds the lock the way a live participant does
        fcntl.flock(fd, fcntl.LOCK_EX)
        os.write(w := os.open(tmp_path / 'ready', os.O_CREAT | os.O_WRONLY), b'1')
        os.close(w)
        import time
        time.sleep(5)
        os._exit(0)
    try:
        import time
        while not (tmp_path / 'ready').exists():
            time.sleep(0.01)
        removed = remove_stale(since=before, root=tmp_path)
    finally:
        os.kill(pid, 9)
        os.waitpid(pid, 0)
        os.close(fd)
    assert set(removed) == {'fastdds_dead', 'fastdds_dead_el', 'fastdds_port9',
                            'sem.fastdds_port9_mutex'}
    assert (tmp_path / 'fastdds_live').exists() and (tmp_path / 'fastdds_old').exists()


def test_touching_set_is_that_of_each_geometry_lowest_point(robot):
    """The supervisor's touching test for behaviors without a QP agrees with lowest_point.

    Testing all corners at once, it names the same geometry as ContactGeometry.lowest_point, pose
    by pose.
    """
    import pinocchio as pin

    from rotation_control.behaviors import make_behavior
    from rotation_control.nodes.behavior_steps import BehaviorStep
    step = BehaviorStep(make_behavior('hold', robot))
    rng = np.random.default_rng(3)
    q0 = robot.standing_configuration('crouch', 0.01)
    for _ in range(200):
        q = q0.copy()
        q[7:] += rng.normal(0, 0.5, robot.na)
        q[2] += rng.normal(0, 0.1)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
        for height in (0.005, 0.1, 0.25):
            pin.forwardKinematics(robot.model, robot.data, q)
            expected = [c.name for c in robot.contacts if not c.is_head
                        and c.lowest_point(robot.data.oMi[c.joint_id])[2] < height]
            assert step._touching(q, height) == expected


def test_a_shared_step_gives_the_one_process_torques_and_reuses_only_its_own_tick(robot):
    """Supervisor then controller on one shared BehaviorStep (composition).

    The second pass starts from the first pass of the same tick, and the torques are exactly those
    of the one-process controller; a command for other inputs computes afresh.
    """
    from rotation_control.behaviors import make_behavior
    from rotation_control.indices import centroidal_state
    from rotation_control.nodes.behavior_steps import BehaviorStep
    from rotation_control.behavior_runner import Runner
    from rotation_control.sim import make_backend
    reference = make_behavior('forward_roll', robot)
    runner = Runner(robot, make_backend('mujoco', robot), reference)
    runner.reset()
    step = BehaviorStep(make_behavior('forward_roll', robot))
    for tick in range(40):
        state = runner.backend.state()
        centroidal = centroidal_state(robot, state.q, state.v)
        active = step.active_contacts(state, centroidal, runner.excursion)
        tau = step.command(state, centroidal, runner.excursion, active)
        expected = runner.tick()   # the reference behavior: both passes in one call
        assert np.array_equal(expected.q, state.q)
        np.testing.assert_allclose(tau, reference.last.tau, atol=1e-6)  # two ProxQP workspaces
        assert active == [robot.contacts[k].name for k in reference.last.active]
    assert step.reused_first_pass == 40
    # another tick's inputs: no reuse (the pass-1 result is used once, for its own tick)
    state = runner.backend.state()
    centroidal = centroidal_state(robot, state.q, state.v)
    step.active_contacts(state, centroidal, runner.excursion)
    moved = type(state)(**{**state.__dict__, 'v': state.v + 1e-9})
    step.command(moved, centroidal_state(robot, moved.q, moved.v), runner.excursion, active)
    assert step.reused_first_pass == 40


def test_sim_plant_imu_from_the_base_velocity_before_each_step(robot):
    """SimPlant's specific force is (R v_now - R v_before_step) / dt - g in the base frame.

    The velocity before the step taken from the reading when there was one, else from the
    simulator, and the contact forces are left out only when asked.
    """
    from rotation_control.behaviors import make_behavior
    from rotation_control.nodes.plants import SimPlant
    from rotation_control.sim import make_backend
    dt = 1 / 60
    plant = SimPlant(robot, make_backend('mujoco', robot, control_dt=dt))
    plant.reset(*make_behavior('hold', robot).initial_state())
    tau = np.zeros(robot.na)
    for k in range(12):
        state = plant.backend.state()
        before = cv.quat_to_matrix(state.q[3:7]) @ state.v[:3]
        if k % 3:                       # some ticks read first, some step straight away
            with_contacts = k % 2 == 0
            assert (plant.reading(contacts=with_contacts).contacts is None) != with_contacts
        plant.step(tau)
        s = plant.backend.state()
        R = cv.quat_to_matrix(s.q[3:7])
        expected = R.T @ ((R @ s.v[:3] - before) / dt - robot.gravity)
        if k % 4:                       # (else the next step has no reading to start from)
            np.testing.assert_array_equal(plant.reading().imu[2], expected)
    plant.close()
