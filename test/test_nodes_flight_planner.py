# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""flight_planner alone: its targets against the core's plan, latching, stages, a bad config.

Real node processes on real DDS (loopback, a domain of their own); the test subscribes, asks for
re-plans, and plans the same behavior in-process with the core to compare.
"""
import signal
import time

import numpy as np
import pytest

from support.graph import (Probe, Processes, diagnostics_values, log_text, next_domain, stamp_of,
                           wait_for)

STARTUP = 60   # s: importing pinocchio and casadi, building and solving IPOPT, on a busy machine
STAGES = ['takeoff', 'flight', 'landing', 'done']


def topics():
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import PoseArray
    from nav_msgs.msg import Odometry, Path
    from std_msgs.msg import String

    from rotation_control.nodes import qos
    return {
        'target': (Odometry, '/flight_plan/centroidal_target', qos.STATE),
        'path': (Path, '/flight_plan/path', qos.LATCHED),
        'stage': (String, '/flight_plan/stage', qos.LATCHED),
        'feet': (PoseArray, '/flight_plan/end_effector_targets', qos.LATCHED),
        'diag': (DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS),
    }


def replan(probe):
    """Ask the node for a re-plan.

    (success, message) from the service, or (None, '') where std_srvs is missing and the node
    listens on /flight_plan/replan instead.
    """
    try:
        from std_srvs.srv import Trigger
    except ImportError:
        from std_msgs.msg import Empty

        from rotation_control.nodes import qos
        pub = probe.node.create_publisher(Empty, '/flight_plan/replan', qos.STATE)
        wait_for(lambda: pub.get_subscription_count() > 0, 10, what='the replan subscriber')
        pub.publish(Empty())
        return None, ''
    client = probe.node.create_client(Trigger, '/flight_planner/replan')
    assert client.wait_for_service(timeout_sec=10), 'no /flight_planner/replan service'
    future = client.call_async(Trigger.Request())
    wait_for(future.done, 30, what='the replan response')
    return future.result().success, future.result().message


@pytest.fixture(scope='module')
def core_plan():
    """The timeline (t, y, stage), boundaries, mass and landing foot targets of back_flip.

    Planned in this process by the core.
    """
    from rotation_control.model import RobotModel
    from rotation_control.planner.flight_spec import FlightSpec
    from rotation_control.planner.robot_body import body_from_robot, landing_foot_targets
    from rotation_control.planner.takeoff import plan_flight
    robot = RobotModel.load()
    spec = FlightSpec.load('back_flip')
    body = body_from_robot(robot, robot.pose_names)
    plan = plan_flight(spec, body)
    t, y, _, stage = plan.timeline()
    return {'t': t, 'y': y, 'stage': stage, 'boundaries': plan.boundaries, 'mass': body.mass,
            'feet': landing_foot_targets(robot, spec)}


@pytest.fixture(scope='module')
def planner(tmp_path_factory):
    """(procs, process, probe, domain) of a flight_planner that has planned back_flip."""
    domain = next_domain()
    procs = Processes(domain, tmp_path_factory.mktemp('flight_planner'))
    proc = procs.node('flight_planner', '-p', 'rate:=60.0', '-p', 'diagnostics_period:=0.5')
    probe = Probe(domain, topics())
    try:
        wait_for(lambda: diagnostics_values(probe.latest('diag')).get('behavior') == 'back_flip'
                 and 'boundaries_s' in diagnostics_values(probe.latest('diag')), STARTUP,
                 what='the plan on /diagnostics')
        wait_for(lambda: any(m.data == 'done' for _, m in probe.get('stage')), 10,
                 what='the first timeline to end')
        yield procs, proc, probe, domain
    finally:
        probe.close()
        procs.stop_all()


def test_plan_status_on_diagnostics(planner):
    """The plan's status.

    WARN naming the take-off speed the servos cannot give (RC-1 cannot back-flip from standing),
    with the stage times and the planning time; logged too.
    """
    from diagnostic_msgs.msg import DiagnosticStatus
    _, proc, probe, _ = planner
    status = probe.latest('diag').status[0]
    values = diagnostics_values(probe.latest('diag'))
    assert status.name == 'flight_planner: plan'
    assert status.level == DiagnosticStatus.WARN and 'take-off speed' in status.message
    assert values['boundaries_s'] == '[0.0, 0.3, 0.7, 1.0]'
    assert float(values['speed_asked_over_available']) > 1 and values['solver'] == 'ipopt'
    assert float(values['planning_time_s']) > 0
    assert 'planned back_flip in' in log_text(proc)


def test_path_and_foot_targets_are_latched(planner, core_plan):
    """A subscriber that joins after the timeline ended still gets the path.

    The landing foot targets and the last stage (transient local).
    """
    _, _, _, domain = planner
    late = Probe(domain, {k: v for k, v in topics().items() if k in ('path', 'feet', 'stage')})
    try:
        path = wait_for(lambda: late.latest('path'), 10, what='the latched path')
        feet = wait_for(lambda: late.latest('feet'), 10, what='the latched foot targets')
        assert wait_for(lambda: late.latest('stage'), 10, what='the latched stage').data == 'done'
    finally:
        late.close()
    assert path.header.frame_id == 'odom' and len(path.poses) > 100
    cm = np.array([[p.pose.position.x, p.pose.position.y, p.pose.position.z] for p in path.poses])
    y = core_plan['y']
    np.testing.assert_allclose(cm[0], y[0, :3], atol=1e-6)
    np.testing.assert_allclose(cm[-1], y[-1, :3], atol=1e-6)
    assert cm[:, 2].max() == pytest.approx(y[:, 2].max(), abs=1e-3)    # the apex
    stamps = np.array([stamp_of(p) for p in path.poses])
    assert np.all(np.diff(stamps) > 0)
    assert (stamps[-1] - stamps[0]) * 1e-9 == pytest.approx(1.0, abs=1e-6)
    expected = list(core_plan['feet'].values())
    assert len(feet.poses) == len(expected) == 2
    for pose, z in zip(feet.poses, expected):
        np.testing.assert_allclose([pose.position.x, pose.position.y, pose.position.z], z[:3],
                                   atol=1e-9)
        o = pose.orientation
        np.testing.assert_allclose([o.x, o.y, o.z, abs(o.w)], [0, 0, 0, 1], atol=1e-9)  # flat
    assert stamp_of(feet) - stamps[0] == pytest.approx(0.7e9, abs=1)   # touch-down


def test_replan_targets_follow_the_core_plan_through_every_stage(planner, core_plan):
    """After a re-plan: stages takeoff -> flight -> landing -> done.

    Each Odometry target at stamp start + t is the core's plan at t (CM, CM velocity, omega,
    R_phi), world frame.
    """
    from rotation_control.planner import so3
    from rotation_control.planner.centroidal_model import angular_velocity
    from rotation_control.nodes.conversions import quat_to_matrix
    _, _, probe, _ = planner
    asked = time.monotonic()
    success, _ = replan(probe)
    assert success in (True, None)
    wait_for(lambda: [m.data for t, m in probe.get('stage') if t > asked][-1:] == ['done'], 20,
             what='the re-planned timeline to end')
    assert [m.data for t, m in probe.get('stage') if t > asked] == STAGES
    start = stamp_of([m for t, m in probe.get('path') if t > asked][-1])
    targets = [m for t, m in probe.get('target') if t > asked and stamp_of(m) >= start]
    assert len(targets) > 20, f'{len(targets)} targets in 1 s at 60 Hz'
    t = np.array([(stamp_of(m) - start) * 1e-9 for m in targets])
    assert np.all(np.diff(t) > 0) and t[-1] == pytest.approx(1.0, abs=1e-9)   # end sent once
    assert {(m.header.frame_id, m.child_frame_id) for m in targets} == {('odom', 'odom')}

    T, y, stage, mass = core_plan['t'], core_plan['y'], core_plan['stage'], core_plan['mass']
    b = core_plan['boundaries']
    omega = angular_velocity(y.T, mass).T
    for tk, msg in zip(t, targets):
        rows = stage == (1 if tk < b[1] else 2 if tk < b[2] else 3)

        def at(values):
            return np.array([np.interp(tk, T[rows], v) for v in values[rows].T])
        p, v = msg.pose.pose.position, msg.twist.twist.linear
        w, o = msg.twist.twist.angular, msg.pose.pose.orientation
        np.testing.assert_allclose([p.x, p.y, p.z], at(y[:, 0:3]), atol=1e-4, err_msg=f't={tk}')
        np.testing.assert_allclose([v.x, v.y, v.z], at(y[:, 6:9]) / mass, atol=1e-3,
                                   err_msg=f't={tk}')
        np.testing.assert_allclose([w.x, w.y, w.z], at(omega), atol=1e-2, err_msg=f't={tk}')
        R = quat_to_matrix([o.x, o.y, o.z, o.w])
        assert so3.angle_between(R, so3.exp(at(y[:, 3:6]))) < 1e-3, f't={tk}'
    np.testing.assert_allclose([p.x, p.y, p.z], y[-1, :3], atol=1e-6)   # the plan's end
    np.testing.assert_allclose([v.x, v.y, v.z], y[-1, 6:9] / mass, atol=1e-6)
    print(f'{len(targets)} targets over the 1 s timeline match the core plan')


def test_sigint_exits_cleanly(planner):
    """SIGINT: the node exits 0."""
    _, proc, _, _ = planner
    assert proc.poll() is None
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=15) == 0, log_text(proc)[-2000:]


def test_unknown_behavior_is_an_error_diagnostic_and_the_node_stays_up(tmp_path):
    """behavior:=no_such_flip: ERROR on /diagnostics naming the valid behaviors, logged.

    No targets; the process keeps running (a re-plan fails the same way) and exits 0 on SIGINT.
    """
    from diagnostic_msgs.msg import DiagnosticStatus
    domain = next_domain()
    procs = Processes(domain, tmp_path)
    proc = procs.node('flight_planner', '-p', 'behavior:=no_such_flip',
                      '-p', 'diagnostics_period:=0.2')
    probe = Probe(domain, topics())
    try:
        diag = wait_for(lambda: probe.latest('diag'), STARTUP, what='/diagnostics')
        status = diag.status[0]
        assert status.level == DiagnosticStatus.ERROR
        assert "unknown behavior 'no_such_flip'" in status.message
        assert 'valid choices: back_flip' in status.message
        assert 'no_such_flip' in log_text(proc)
        success, message = replan(probe)
        assert success in (False, None) and (success is None or 'back_flip' in message)
        time.sleep(1.0)
        assert proc.poll() is None
        assert all(probe.latest(k) is None for k in ('target', 'path', 'stage', 'feet'))
        assert all(m.status[0].level == DiagnosticStatus.ERROR for _, m in probe.get('diag'))
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=15) == 0, log_text(proc)[-2000:]
    finally:
        probe.close()
        procs.stop_all()
