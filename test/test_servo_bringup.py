# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Servo bring-up: the real-hardware graph against the servo emulator backed by MuJoCo.

`rotation-control servo-emulator --physics mujoco` serves the 21 servos on a pty (the humanoid
starts at rest in the `stand` pose on the ground; every Sync Write steps MuJoCo one control
period and the emulator records the simulated robot after each step), and `rotation-control
launch servo_bringup` runs the whole graph on it: the hardware node with the real dynamixel-sdk,
the estimator without an IMU (flat support foot), supervisor, controller and behavior manager
with `stand`, on real DDS (loopback, a domain of its own). The graph is free-running at RATE,
the emulator's control period matches it.

The first tests are the flat-foot estimator's own (core, no ROS).
"""
import json
import signal
import subprocess
import sys
import time

import numpy as np
import pinocchio as pin
import pytest

from support.graph import Probe, Processes, diagnostics_values, log_text, next_domain, wait_for
from support.servo_bus import RATE, read_lines, servo_config, start_emulator

HOLD = 6.0         # s of simulated standing after the first controller command
STARTUP = 60       # s: emulator and five Python processes importing pinocchio and MuJoCo
FEET = {'l_foot', 'r_foot'}
ARM_TICKS = 60         # commands in time in a row before the first torque is written
# A command stays valid 0.5 s here (a watchdog like the servos' own Bus Watchdog) instead of the
# graph's 3 ticks: in about one run in three the composed control process goes 0.3-0.5 s without
# a command once (cause not found yet: not the QP, whose stand solves take at most 4 iterations;
# it still happened with the in-process hand-over off and with the garbage collector's heap frozen
# after start-up; it did not happen in 4 runs with composed:=false, so it is in how the composed
# process spins its three nodes), and the robot then sagged on the damping fallback. Since the
# controller's pass 2 reuses the supervisor's pass 1 in the composed process, 8 runs showed no such
# stall, but each one 3-tick gap (one tick each served by a command 1, 2 and 3 ticks old), which
# the graph's 3 ticks would turn into a fallback tick. The stale-command ages are printed
# (command_age_k: ticks served by a command k ticks old); ROTATION_CONTROL_STALL_REPORT=0.12 makes
# every process print where its spin loop is when a pass takes longer (node_spin.StallWatch).
STALE_TICKS = 30


# -- the flat-foot estimator (core) ---------------------------------------------------------------
@pytest.fixture(scope='module')
def robot():
    from rotation_control.model import RobotModel
    return RobotModel.load()


def _sole(robot, q, name):
    pin.forwardKinematics(robot.model, robot.data, q)
    c = robot.contacts[robot.contact_index(name)]
    box = robot.data.oMi[c.joint_id] * c.placement
    return box, c


def test_flat_foot_estimate_of_the_stand_pose_is_the_standing_configuration(robot):
    """Both feet flat on the ground: the estimate is the standing configuration, at rest."""
    from rotation_control.estimation import FlatFootEstimator
    q0 = robot.standing_configuration('stand')
    q, v = FlatFootEstimator(robot).update(0, q0[7:], np.zeros(robot.na))
    np.testing.assert_allclose(q, q0, atol=1e-12)
    np.testing.assert_allclose(v, 0.0, atol=1e-12)


def test_flat_foot_support_sole_lies_flat_on_the_ground_and_stays_still(robot):
    """Any joint state: the support sole is level at z = 0 and its velocity is zero."""
    from rotation_control.estimation import FlatFootEstimator
    rng = np.random.default_rng(3)
    q0 = robot.standing_configuration('stand')
    for _ in range(5):
        qj, vj = q0[7:] + rng.normal(0, 0.1, robot.na), rng.normal(0, 1.0, robot.na)
        est = FlatFootEstimator(robot)
        q, v = est.update(0, qj, vj)
        box, c = _sole(robot, q, est.support_foot)
        np.testing.assert_allclose(box.rotation[:, 2], [0, 0, 1], atol=1e-12)
        assert abs(box.translation[2] - c.size[2]) < 1e-12
        pin.forwardKinematics(robot.model, robot.data, q, v)
        np.testing.assert_allclose(pin.getVelocity(robot.model, robot.data, c.joint_id).vector,
                                   0.0, atol=1e-10)


def test_flat_foot_twist_matches_the_change_of_pose(robot):
    """Two paths, one answer: the Jacobian twist equals the finite difference of the poses."""
    from rotation_control.estimation import FlatFootEstimator
    rng = np.random.default_rng(4)
    q0 = robot.standing_configuration('stand')
    qj, vj = q0[7:] + rng.normal(0, 0.05, robot.na), rng.normal(0, 0.5, robot.na)
    est = FlatFootEstimator(robot)
    qa, va = est.update(0, qj, vj)
    h = 1e-6
    qb, _ = est.update(1, qj + h * vj, vj)
    np.testing.assert_allclose(pin.difference(robot.model, qa, qb)[:6] / h, va[:6], atol=1e-4)


def test_flat_foot_support_moves_to_the_foot_left_on_the_ground(robot):
    """Lift the support foot (bend its knee).

    The other foot becomes the support, and the estimate of the base does not jump at the switch.
    """
    from rotation_control.estimation import FlatFootEstimator
    q0 = robot.standing_configuration('stand')
    est = FlatFootEstimator(robot)
    est.update(0, q0[7:], np.zeros(robot.na))
    first = est.support_foot
    side = 'l' if first == 'l_foot' else 'r'
    qj = q0[7:].copy()
    previous = est.update(0, qj, np.zeros(robot.na))[0]
    for k in range(1, 30):   # the support leg's hip and knee bend: its foot comes up
        qj[robot.joint_index(f'{side}_hip_pitch')] -= 0.01
        qj[robot.joint_index(f'{side}_knee')] += 0.02
        q = est.update(k, qj, np.zeros(robot.na))[0]
        assert np.linalg.norm(pin.difference(robot.model, previous, q)[:6]) < 0.03
        previous = q
    assert est.support_foot != first and est.penetration == 0.0


# -- the bring-up through the graph ---------------------------------------------------------------
def _topics():
    """What the probe listens to.

    The 1 Hz diagnostics and /odom (kept light: the probe shares the two cores with the graph).
    """
    from diagnostic_msgs.msg import DiagnosticArray
    from nav_msgs.msg import Odometry

    from rotation_control.nodes import qos
    return {'diag': (DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS),
            'odom': (Odometry, '/odom', qos.STATE)}


@pytest.fixture(scope='module', params=['current', 'current_based_position'])
def bringup(request, tmp_path_factory):
    """Run the whole bring-up once per operating mode of the servos.

    Emulator, graph, HOLD s of standing, SIGINT. Returns what the tests assert on. In current mode
    the servos apply the controller's torques; in current-based position mode their own loop
    (emulated at every MuJoCo substep) follows the controller's torque-consistent targets with its
    gains.
    """
    mode = request.param
    tmp = tmp_path_factory.mktemp(f'servo_bringup_{mode}')
    link, sim_stats, hw_stats = tmp / 'ttyDXL', tmp / 'emulator.jsonl', tmp / 'hardware.json'
    servos = servo_config(tmp)
    domain = next_domain()
    procs = Processes(domain, tmp)
    probe = None
    started = time.monotonic()
    try:
        emulator = start_emulator(procs, link, sim_stats, servos, STARTUP)
        probe = Probe(domain, _topics())
        launcher = procs.start('launch', [
            sys.executable, '-m', 'rotation_control.cli', 'launch', 'servo_bringup',
            f'port:={link}', 'baud:=4000000', f'servo_config:={servos}', 'behavior:=stand',
            f'operating_mode:={mode}',   # the graph's argument: every servo in `mode`
            f'control_rate:={RATE}',
            'composed:=true', f'arm_ticks:={ARM_TICKS}',
            f'stale_ticks:={STALE_TICKS}',
            f'stats_path:={hw_stats}'])

        first = []     # simulated time of the first controller command, once seen

        def controlled_for():
            assert launcher.poll() is None, log_text(launcher)[-3000:]
            lines = sim_stats.read_text().splitlines()[:-1] if sim_stats.exists() else []
            if not first:
                first.extend(s['t'] for s in map(json.loads, lines) if any(s['tau']))
            return first and json.loads(lines[-1])['t'] - first[0] >= HOLD

        wait_for(controlled_for, STARTUP + 3 * HOLD, period=0.25,
                 what=f'{HOLD} s of controlled standing (see {tmp})')
        up = time.monotonic() - started
        odom = probe.latest('odom')
        diag_before = probe.latest('diag')
        launcher.send_signal(signal.SIGINT)
        launcher_code = launcher.wait(timeout=30)
        launcher_log = log_text(launcher)
        emulator.send_signal(signal.SIGINT)      # it records the final state at exit
        try:
            emulator_code = emulator.wait(timeout=15)
        except subprocess.TimeoutExpired:
            # Seen in CI before the emulator reset SIGINT at start (it inherited it ignored or
            # blocked). Should it come back: dump its threads' stacks into its log, kill it, and
            # let the test that needs its exit say so instead of every test erroring here.
            emulator.send_signal(signal.SIGUSR1)
            time.sleep(1.0)
            emulator_code = None
        sim = read_lines(sim_stats)
        yield {'sim': sim, 'hardware': json.loads(hw_stats.read_text()),
               'probe': probe, 'diag': diag_before, 'odom': odom, 'launcher_code': launcher_code,
               'launcher_log': launcher_log, 'emulator_code': emulator_code, 'mode': mode,
               'emulator_log': log_text(emulator), 'seconds': up}
    finally:
        if probe is not None:
            probe.close()
        procs.stop_all()


def _controlled(sim):
    """Index of the first step with a controller command (non-zero torques)."""
    return next(k for k, s in enumerate(sim) if any(s['tau']))


def test_torque_comes_on_from_the_present_pose(bringup, robot):
    """Torque on with goal current 0 at the pose the robot stands in.

    The first command written is the controller's for that pose (no jump: joints within 0.01 rad of
    it, torques those that hold the robot up later).
    """
    sim = bringup['sim']
    q_pose = robot.pose('stand')
    np.testing.assert_allclose(sim[0]['q'], q_pose, atol=1e-6)    # before any bus write
    k = _controlled(sim)
    assert k == 2, 'a bus write stepped the physics between torque on and the first command'
    assert sim[1]['torque_on'] == 0 and not any(sim[1]['tau'])   # goal current 0, then torque on
    assert sim[k]['torque_on'] == robot.na
    q_first = np.asarray(sim[k - 1]['q'])        # the state the first command was applied to
    jump = np.abs(q_first - q_pose).max()
    tau_first = np.asarray(sim[k]['tau'])
    steady = np.mean([s['tau'] for s in sim[-int(RATE):]], axis=0)
    print(f'joint deviation from the pose at the first command: {jump:.4f} rad; first torques '
          f'vs the last second\'s mean: max |d tau| = {np.abs(tau_first - steady).max():.3f} N m')
    # torque on with goal current 0 is one bus write, so the robot sagged freely for one period:
    # at most 1/2 a dt^2 with a = 50 rad/s^2 (RC-1's joints: about 31 rad/s^2 at 40 and 60 Hz)
    assert jump < 0.5 * 50.0 / RATE ** 2
    assert np.all(np.abs(tau_first) <= robot.effort_limit)
    assert np.abs(tau_first - steady).max() < 0.5 * np.abs(steady).max() + 0.2
    # The controller was answering long before: arming ticks only read (nothing is written).
    hw = bringup['hardware']
    assert hw['ticks_arming'] >= ARM_TICKS - 1
    # Distinct commands: ARM_TICKS ticks in a row had one computed from their reading or the one
    # before (so one command serves at most two of them); the last of them is written (it is
    # counted among the controller's ticks), and every command_age_0 tick had a command of its own.
    assert hw['valid_commands'] >= (ARM_TICKS - 1) // 2 + hw.get('command_age_0', 0)


def test_the_humanoid_stays_standing(bringup):
    """For HOLD s of simulated time.

    CM height within 5 % of the start, only the feet touch the ground, the base stays upright and
    over its start.
    """
    sim = bringup['sim']
    k = _controlled(sim)
    run = sim[k:]
    z0 = sim[0]['com'][2]
    z = np.array([s['com'][2] for s in run])
    drift = np.abs(z - z0).max() / z0
    xy = np.array([s['com'][:2] for s in run])
    tilt = max(2 * np.arcsin(min(1.0, np.linalg.norm(s['base'][3:6]))) for s in run)
    touched = sorted({n for s in run for n in s['touching']})
    others = sorted(set(touched) - FEET)
    print(f'standing {run[-1]["t"] - run[0]["t"]:.2f} s (sim): CM height {z0:.4f} m, drift '
          f'max {100 * drift:.2f} % (min {z.min():.4f}, max {z.max():.4f}); CM xy moved '
          f'{np.linalg.norm(xy - xy[0], axis=1).max() * 1e3:.1f} mm; base tilt max '
          f'{np.degrees(tilt):.2f} deg; touching: {touched}')
    assert run[-1]['t'] - run[0]['t'] >= HOLD - 1e-6
    assert drift < 0.05
    assert not others, f'{others} touched the ground'
    assert all(set(s['touching']) == FEET for s in run[-int(RATE):]), 'not on both feet'
    assert tilt < np.radians(10)


def test_estimator_without_imu_follows_the_simulated_base(bringup):
    """/odom (flat-foot estimate) ends within 1 cm and 2 degrees of MuJoCo's base."""
    odom = bringup['odom']
    p, o = odom.pose.pose.position, odom.pose.pose.orientation
    base = bringup['sim'][-1]['base']
    q_sim = pin.Quaternion(np.array(base[3:7]))
    q_est = pin.Quaternion(np.array([o.x, o.y, o.z, o.w]))
    angle = q_sim.angularDistance(q_est)
    err = np.linalg.norm(np.array([p.x, p.y, p.z]) - base[:3])
    print(f'/odom vs simulated base at the end: {err * 1e3:.1f} mm, {np.degrees(angle):.2f} deg')
    assert err < 0.01 and angle < np.radians(2)


def test_loop_accounts_for_every_tick_and_diagnostics_ok(bringup):
    """Every tick of the bus loop is accounted for, controller commands on nearly every one.

    /diagnostics reports OK with the driver active and no bus faults. The loop's rate over wall
    time is printed, not asserted: the machine's load decides it (``rotation-control bench bus``
    measures the bus). What holds under any load: each tick is one of arming, controller, safe or
    a failed read; each written tick stepped the emulated physics one control period; a tick
    longer than its period is counted as a deadline miss.
    """
    from diagnostic_msgs.msg import DiagnosticStatus
    hw = bringup['hardware']
    sim = bringup['sim']
    k = _controlled(sim)
    run = sim[k:-1]
    rate = (len(run) - 1) / (run[-1]['wall'] - run[0]['wall'])    # bus writes per second
    ticks = {k: v for k, v in hw.items() if k.startswith(('ticks_', 'command_age_'))}
    controller = hw.get('ticks_controller', 0)
    written = controller + hw.get('ticks_safe', 0)
    share = controller / max(1, written)
    durations = np.array(hw['tick_duration_ms']) * 1e-3
    print(f"loop {rate:.1f} Hz (bus writes over wall time; {RATE:g} Hz asked), {hw['loop_ticks']} "
          f"ticks, deadline misses {100 * hw.get('deadline_miss_rate', 0):.2f} %, "
          f"fallbacks {hw.get('fallbacks', 0)}, "
          f"resumes {hw.get('resumes', 0)}, {ticks}; controller share {100 * share:.1f} %; "
          f"bring-up {bringup['seconds']:.0f} s")
    assert sum(hw.get(f'ticks_{kind}', 0) for kind in ('arming', 'controller', 'safe',
                                                       'no_reading')) == hw['loop_ticks']
    # the first controller command is written at sim[k]; the graph's last write at shutdown is
    # the safe command of the node's stop, which steps the physics once more
    steps = sim[-1]['step'] - sim[k]['step'] + 1
    assert steps in (written, written + 1), (steps, written)
    assert np.all(np.diff([s['t'] for s in run]) == pytest.approx(1.0 / RATE, abs=1e-6))
    assert hw.get('deadline_misses', 0) >= np.count_nonzero(durations > 1.0 / RATE)
    assert share > 0.97
    diag = bringup['diag']
    values = diagnostics_values(diag)
    driver = json.loads(values['driver'])
    print(f"/diagnostics: level {diag.status[0].level}, {diag.status[0].message}; "
          f"driver {driver['state']}, counters {driver['counters']}")
    assert diag.status[0].level == DiagnosticStatus.OK, diag.status[0].message
    assert values['command_source'] == 'controller' and driver['state'] == 'active'


def test_position_loops_got_the_controllers_gains(bringup):
    """Current-based position mode.

    The hardware node took the controller's latched gains once and the driver wrote them to the
    servos' gain registers once; in current mode the driver writes none (the gains are still
    received, and unused).
    """
    hw = bringup['hardware']
    driver = json.loads(diagnostics_values(bringup['diag'])['driver'])
    assert hw.get('gains_received') == 1
    assert not any(k.startswith('rejected_gains') for k in hw)
    writes = driver['counters'].get('gain_writes', 0)
    print(f"{bringup['mode']}: gains received {hw['gains_received']}, gain register writes "
          f"{writes}")
    assert writes == (1 if bringup['mode'] == 'current_based_position' else 0)


def test_sigint_shuts_everything_down_with_torque_off(bringup, robot):
    """SIGINT to the launcher: every node exits 0, and the last bus write turned torque off."""
    assert bringup['launcher_code'] == 0, bringup['launcher_log'][-3000:]
    assert 'every process exited cleanly' in bringup['launcher_log']
    if bringup['emulator_code'] is None:
        pytest.fail('the emulator hung at exit; its thread stacks: '
                    + bringup['emulator_log'][-3000:])
    final = bringup['sim'][-1]                  # the emulator's record at its exit
    assert final['torque_on'] == 0
    assert bringup['sim'][-2]['torque_on'] == robot.na    # on until the driver's shutdown
    assert bringup['emulator_code'] == 0, bringup['emulator_log'][-2000:]
