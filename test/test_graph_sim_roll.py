# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""sim_roll through `rotation-control launch`, in launch_testing's shape.

Bring the graph up, wait for topics, assert on them, kill the controller, then check every exit
code.

Real processes on real DDS (loopback, a domain per test). The whole-graph run uses `hold`, whose
torques are cheap, so the checks are on the graph and not on the QP; the forward roll through
the graph is its own test.
"""
import math
import signal
import sys
import time

import numpy as np
import pytest

from support.graph import (Probe, Processes, diagnostics_values, launcher_pids, log_text,
                           next_domain, stamp_of, wait_for)

STARTUP = 90  # s: five Python processes importing pinocchio and MuJoCo on a busy 2-core machine
TICK_NS = 16_666_667  # 1/60 s


def launch(procs, *assignments):
    return procs.start('launch', [sys.executable, '-m', 'rotation_control.cli', 'launch',
                                  'sim_roll', *assignments])


def topics():
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import Vector3Stamped
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String

    from rotation_control.nodes import qos
    return {
        'clock': (Clock, '/clock', qos.CLOCK),
        'joints': (JointState, '/joint_states', qos.STATE),
        'odom': (Odometry, '/odom', qos.STATE),
        'excursion': (Vector3Stamped, '/rotation_indices/excursion', qos.STATE),
        'active': (String, '/active_contacts', qos.STATE),
        'applied': (JointState, '/hardware_interface/applied_command', qos.STATE),
        'commands': (JointState, '/joint_commands', qos.STATE),
        'diag': (DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS),
        'description': (String, '/robot_description', qos.LATCHED),
        'gains': (JointState, '/joint_command_gains', qos.LATCHED),
    }


@pytest.fixture(scope='module')
def graph(tmp_path_factory):
    """(procs, launcher process, probe) of sim_roll with `hold`, up and ticking."""
    domain = next_domain()
    procs = Processes(domain, tmp_path_factory.mktemp('sim_roll'))
    # 0.5 s of wall time before a tick falls back: a loaded machine must not make a lockstep run
    # diverge from the in-process one (the killed-controller test counts ticks, not seconds).
    launcher = launch(procs, 'command_timeout:=0.5')
    probe = Probe(domain, topics())
    try:
        wait_for(lambda: len(probe.get('applied')) > 30, STARTUP,
                 what='the graph to tick (applied commands)')
        yield procs, launcher, probe
    finally:
        probe.close()
        procs.stop_all()


def test_clock_and_joint_states_rates(graph):
    """/clock and /joint_states come once per tick, 1/60 s of sim time apart, steadily."""
    _, _, probe = graph
    t0, n_clock, n_joints = time.monotonic(), len(probe.get('clock')), len(probe.get('joints'))
    time.sleep(3.0)
    wall = time.monotonic() - t0
    clock_hz = (len(probe.get('clock')) - n_clock) / wall
    joints_hz = (len(probe.get('joints')) - n_joints) / wall
    print(f'/clock {clock_hz:.1f} Hz, /joint_states {joints_hz:.1f} Hz (wall)')
    assert joints_hz > 15, 'lockstep graph slower than a quarter of real time'
    assert clock_hz == pytest.approx(joints_hz, rel=0.1)
    stamps = np.array([stamp_of(m) for _, m in probe.get('joints')[-100:]])
    steps = np.diff(stamps)
    assert np.all((np.abs(steps - TICK_NS) <= 1) | (steps == 0)), 'a tick skipped or repeated'
    description = probe.latest('description')
    assert description is not None and '<robot name="rc_humanoid">' in description.data


def test_tf_places_every_link_and_the_base_where_odom_says(graph):
    """/tf.

    Odom -> base_link (the pose /odom has for the same stamp) and a transform to every other link
    of /robot_description from its parent, so RViz and Foxglove show the robot.
    """
    import xml.etree.ElementTree as ET

    from tf2_msgs.msg import TFMessage   # built by .ci/bootstrap where ROS 2 is the PyPI wheels

    from rotation_control.nodes import qos
    procs, _, probe = graph
    # a probe of its own: a /tf subscriber makes the estimator publish 22 transforms a tick,
    # which the other tests' probe need not deserialize
    tf_probe = Probe(procs.domain, {'tf': (TFMessage, '/tf', qos.TF)})
    try:
        wait_for(lambda: len(tf_probe.get('tf')) > 30, 30, what='/tf')
        tf = tf_probe.get('tf')[-20:]
    finally:
        tf_probe.close()
    links = {link.get('name')
             for link in ET.fromstring(probe.latest('description').data).iter('link')}
    odom = {stamp_of(m): m for _, m in probe.get('odom')}
    checked = 0
    for _, msg in tf:
        by_child = {t.child_frame_id: t for t in msg.transforms}
        base = by_child['base_link']
        assert base.header.frame_id == 'odom'
        assert set(by_child) == links   # base_link from odom, every other link from its parent
        assert len({stamp_of(t) for t in msg.transforms}) == 1
        ns = stamp_of(base)
        if ns in odom:
            p, tr = odom[ns].pose.pose.position, base.transform.translation
            assert (tr.x, tr.y, tr.z) == (p.x, p.y, p.z)
            checked += 1
    assert checked > 0, 'no /tf stamp matched an /odom stamp'


def test_joint_commands_carry_position_and_velocity_targets(graph):
    """/joint_commands.

    Torques, and for servos that close their own loop a position and a velocity per joint; `hold`
    has no QP, so its targets are its reference pose at rest.
    """
    from rotation_control.model import RobotModel
    _, _, probe = graph
    robot = RobotModel.load()
    wait_for(lambda: len(probe.get('commands')) > 10, 30, what='/joint_commands')
    for _, msg in probe.get('commands')[-10:]:
        assert list(msg.name) == list(robot.joint_names)
        assert len(msg.effort) == len(msg.position) == len(msg.velocity) == robot.na
        np.testing.assert_allclose(msg.position, robot.pose('crouch'), atol=1e-12)
        np.testing.assert_array_equal(msg.velocity, 0.0)


def test_joint_command_gains_are_latched_with_the_configured_gains(graph):
    """/joint_command_gains (latched, so a probe that joins late gets it).

    Every joint named, position = kp [N m/rad] and velocity = kd [N m s/rad] of the robot's
    servo_gains.
    """
    from rotation_control.control.servo_targets import ServoGains
    from rotation_control.control.wbc_controller import load_config
    from rotation_control.model import RobotModel
    _, _, probe = graph
    robot = RobotModel.load()
    wait_for(lambda: probe.get('gains'), 30, what='/joint_command_gains')
    gains = ServoGains.from_config(robot, load_config(robot=robot)['servo_gains'])
    for _, msg in probe.get('gains'):    # one per controller start
        assert list(msg.name) == list(robot.joint_names) and not msg.effort
        np.testing.assert_array_equal(msg.position, gains.kp)
        np.testing.assert_array_equal(msg.velocity, gains.kd)
    assert min(gains.kp) > 0 and min(gains.kd) > 0


def assert_odom_matches_the_runner(odom):
    """/odom (stamp -> msg) of a `hold` graph.

    Its base position two ticks before the newest equals the in-process Runner's after as many
    ticks, to 1e-9 m.
    """
    from rotation_control.behaviors import make_behavior
    from rotation_control.model import RobotModel
    from rotation_control.behavior_runner import Runner
    from rotation_control.sim import make_backend
    tick = max(odom) // TICK_NS - 2
    robot = RobotModel.load()
    runner = Runner(robot, make_backend('mujoco', robot, control_dt=1 / 60),
                    make_behavior('hold', robot))
    runner.reset()
    for _ in range(tick):
        runner.tick()
    msg = odom[min(odom, key=lambda s: abs(s - tick * TICK_NS))]
    p = msg.pose.pose.position
    np.testing.assert_allclose([p.x, p.y, p.z], runner.backend.state().q[:3], atol=1e-9)


def test_graph_reproduces_the_in_process_runner(graph):
    """Two paths, one answer: base position after N lockstep ticks equals the Runner's."""
    _, _, probe = graph
    assert_odom_matches_the_runner({stamp_of(m): m for _, m in probe.get('odom')})


def test_controller_killed_safe_command_then_resume(graph):
    """Controller killed: safe command within 3 ticks, logged, WARN on /diagnostics.

    The launcher respawns it and the hardware resumes controller commands.
    """
    from diagnostic_msgs.msg import DiagnosticStatus
    _, launcher, probe = graph
    pid = launcher_pids(log_text(launcher))['wbc_controller']
    import os
    os.kill(pid, signal.SIGKILL)
    killed_at = time.monotonic()
    warn_t, warn = wait_for(
        lambda: next(((t, m) for t, m in probe.get('diag') if t > killed_at
                      and m.status[0].level == DiagnosticStatus.WARN), None), 10,
        what='WARN on /diagnostics after the controller died')
    assert diagnostics_values(warn)['command_source'] == 'safe'
    assert int(diagnostics_values(warn)['last_fallback_ticks']) <= 3
    # From the applied commands: after the last controller tick, the next ones are joint damping.
    # The /diagnostics WARN can reach the probe before that tick's applied command and joint
    # state do (on loaded cores by a good fraction of a second): poll for them.

    def safe_commands():
        joints = {stamp_of(m): np.asarray(m.velocity) for _, m in probe.get('joints')}
        applied = [(t, stamp_of(m), np.asarray(m.effort)) for t, m in probe.get('applied')]
        safe = {s for t, s, e in applied if t > killed_at and s in joints
                and np.allclose(e, -0.5 * joints[s], atol=1e-9)}
        return safe and (applied, safe)

    applied, safe = wait_for(safe_commands, 5, what='a safe command among the applied ones')
    first_safe = min(safe)
    # by stamp, not by arrival: the probe may receive a tick's command after the kill
    last_controller = max(s for _, s, _ in applied if s < first_safe)
    assert (first_safe - last_controller) // TICK_NS <= 3
    wait_for(lambda: 'applying the safe command' in log_text(launcher), 10,
             what='the fallback in the log')
    wait_for(lambda: 'respawning wbc_controller' in log_text(launcher), 10, what='respawn')
    back = wait_for(lambda: next((m for t, m in reversed(probe.get('diag')) if t > warn_t
                                  and diagnostics_values(m).get('command_source') == 'controller'),
                                 None), STARTUP, what='controller commands to resume')
    assert int(diagnostics_values(back)['resumes']) >= 1
    assert 'resuming the controller' in log_text(launcher)


def test_every_process_exits_cleanly_on_sigint(graph):
    """SIGINT to the launcher: every node exits 0, the launcher exits 0."""
    _, launcher, _ = graph
    pids = launcher_pids(log_text(launcher))
    launcher.send_signal(signal.SIGINT)
    assert launcher.wait(timeout=30) == 0, log_text(launcher)[-3000:]
    text = log_text(launcher)
    assert 'every process exited cleanly' in text
    import os
    for name, pid in pids.items():
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)


def test_composed_graph_in_one_process_reproduces_the_in_process_runner(tmp_path):
    """composed:=true.

    Hardware, estimator, supervisor, controller and behavior manager in one process, messages
    handed over in-process where nothing else listens (this probe listens to /odom and
    /active_contacts, which then go through DDS); lockstep ticks every 1/60 s, the same base
    position as the Runner's, and a clean exit on SIGINT.
    """
    domain = next_domain()
    procs = Processes(domain, tmp_path)
    launcher = launch(procs, 'composed:=true', 'command_timeout:=0.5')
    probe = Probe(domain, {key: topic for key, topic in topics().items()
                           if key in ('odom', 'active', 'diag')})
    try:
        wait_for(lambda: len(probe.get('odom')) > 120, STARTUP, what='2 s of /odom')
        assert set(launcher_pids(log_text(launcher))) == {'control'}
        odom = {stamp_of(m): m for _, m in probe.get('odom')}
        steps = np.diff(sorted(odom))
        assert np.all(np.abs(steps - TICK_NS) <= 1), 'a tick skipped'
        assert_odom_matches_the_runner(odom)
        assert probe.latest('active') is not None
        values = diagnostics_values(probe.latest('diag'))
        assert values['command_source'] == 'controller' and int(values.get('timeouts', 0)) == 0
        launcher.send_signal(signal.SIGINT)
        assert launcher.wait(timeout=30) == 0, log_text(launcher)[-3000:]
        assert 'every process exited cleanly' in log_text(launcher)
    finally:
        probe.close()
        procs.stop_all()


def test_launcher_exits_non_zero_when_a_node_dies(tmp_path):
    """A process that dies on its own takes the graph down with a non-zero exit code."""
    import os
    graph_file = tmp_path / 'one.yaml'
    graph_file.write_text('nodes: {behavior_manager: {behavior: hold}}\n'
                          'processes: [{name: behavior_manager, executable: behavior_manager}]\n')
    procs = Processes(next_domain(), tmp_path)
    try:
        launcher = procs.start('launch', [sys.executable, '-m', 'rotation_control.cli', 'launch',
                                          str(graph_file)])
        pid = wait_for(lambda: launcher_pids(log_text(launcher)).get('behavior_manager'), 30,
                       what='the node to start')
        wait_for(lambda: 'behavior hold active' in log_text(launcher), 60, what='the node to run')
        os.kill(pid, signal.SIGKILL)
        assert launcher.wait(timeout=30) != 0
        assert 'behavior_manager died' in log_text(launcher)
    finally:
        procs.stop_all()


UNDER_ENVELOPE = ('issue 17: under the servos\' torque-speed envelope (issue 16) the roll as '
                  'tuned makes one rotation over the hands and lands on its back: in one process '
                  'the excursion about y peaks at 4.44 rad (0.71 revolutions, MuJoCo) and 4.40 '
                  'rad (LCP) and rests at 4.13-4.18 rad (docs/measurements/actuation.md)')


@pytest.mark.xfail(strict=True, reason=UNDER_ENVELOPE)
@pytest.mark.parametrize('composed, sim, target', [(False, 'mujoco', 1.0), (True, 'mujoco', 1.0),
                                                   (True, 'lcp', 2.0)],
                         ids=['one_process_per_node', 'composed', 'composed_lcp'])
def test_forward_roll_completes_through_the_graph(tmp_path, composed, sim, target):
    """forward_roll through the graph.

    Revolutions counted from /rotation_indices/excursion within 8 s of simulated time (one in
    MuJoCo; two in the LCP simulator, which the roll reaches only with the behavior's by_sim
    settings reaching the supervisor and the controller: with MuJoCo's it stops at 0.9).

    Composed, the controller's second pass starts from the supervisor's first (one shared
    BehaviorStep), which the controller logs.
    """
    domain = next_domain()
    procs = Processes(domain, tmp_path)
    launcher = launch(procs, 'behavior:=forward_roll', 'command_timeout:=0.5', f'sim:={sim}',
                      f'composed:={str(composed).lower()}')
    probe = Probe(domain, topics())
    try:
        wait_for(lambda: probe.latest('excursion'), STARTUP, what='the excursion topic')
        start = time.monotonic()
        revolutions = 0.0
        while time.monotonic() - start < 40 and revolutions < target:
            phi = probe.latest('excursion').vector.y
            revolutions = phi / (2 * math.pi)
            if stamp_of(probe.latest('excursion')) > 8 * 10 ** 9:
                break
            time.sleep(0.2)
        print(f'forward_roll: {revolutions:.2f} revolutions through the graph ({sim})')
        assert revolutions >= target
        shared = "starts from the contact_supervisor's pass 1" in log_text(launcher)
        assert shared == composed
    finally:
        probe.close()
        procs.stop_all()
    # SIGINT from stop_all: the launcher stops every process and exits 0 only if all exited cleanly
    assert launcher.returncode == 0, launcher.log_path.read_text(errors='replace')[-3000:]


def test_estimator_from_imu_and_legs_tracks_ground_truth(tmp_path):
    """ground_truth:=false.

    /odom from the IMU and leg kinematics stays near the simulator's base (orientation from the
    IMU, height and drift from the lowest contact).
    """
    from nav_msgs.msg import Odometry

    from rotation_control.nodes import qos
    domain = next_domain()
    procs = Processes(domain, tmp_path)
    launch(procs, 'ground_truth:=false')
    probe = Probe(domain, {'odom': (Odometry, '/odom', qos.STATE),
                           'truth': (Odometry, '/ground_truth/odom', qos.STATE)})
    try:
        # the graph may be seconds into the run before the probe is matched: count what it got
        SETTLED = 3 * 10 ** 9   # ns of sim time

        def pairs():
            truth = {stamp_of(m) for _, m in probe.get('truth')}
            return sum(stamp_of(m) >= SETTLED and stamp_of(m) in truth
                       for _, m in probe.get('odom'))

        wait_for(lambda: pairs() >= 30, STARTUP,
                 what='30 ticks after 3 s with both estimate and truth')
        truth = {stamp_of(m): m for _, m in probe.get('truth')}
        errors = []
        # every estimate after 3 s that has its tick's truth
        for _, m in probe.get('odom'):
            if stamp_of(m) < SETTLED:
                continue
            t = truth.get(stamp_of(m))
            if t is None:
                continue
            a, b = m.pose.pose.position, t.pose.pose.position
            errors.append([a.x - b.x, a.y - b.y, a.z - b.z])
        errors = np.abs(np.array(errors))
        print(f'estimator error after 3 s, {len(errors)} ticks: max |dx, dy, dz| = '
              f'{errors.max(0)} m')
        assert len(errors) >= 30
        assert errors[:, 2].max() < 0.01
        assert errors[:, :2].max() < 0.03
    finally:
        probe.close()
        procs.stop_all()


def test_perturbed_plant_through_the_graph(tmp_path):
    """perturb:= reaches the hardware_interface's simulated plant (composed, in one process).

    It logs the spec and what it drew, starts from the offset pose and ticks.
    """
    import json
    domain = next_domain()
    procs = Processes(domain, tmp_path)
    spec = '{joint_offsets: {waist_pitch: 0.1}, friction: 0.7}'
    launcher = launch(procs, 'composed:=true', 'command_timeout:=0.5', 'sim:=lcp',
                      f'perturb:={spec}')
    probe = Probe(domain, {key: topic for key, topic in topics().items() if key == 'joints'})
    try:
        wait_for(lambda: 'perturbed plant: ' in log_text(launcher), STARTUP,
                 what='the hardware to report its perturbed plant')
        line = log_text(launcher).split('perturbed plant: ', 1)[1].splitlines()[0]
        record = json.loads(line)
        assert record['spec'] == {'joint_offsets': {'waist_pitch': 0.1}, 'friction': 0.7}
        assert record['drawn']['joint_offsets_rad']['waist_pitch'] == 0.1
        assert record['drawn']['friction'] == pytest.approx(0.56)
        wait_for(lambda: len(probe.get('joints')) > 30, STARTUP, what='the graph to tick')
        launcher.send_signal(signal.SIGINT)
        assert launcher.wait(timeout=30) == 0, log_text(launcher)[-3000:]
    finally:
        probe.close()
        procs.stop_all()
