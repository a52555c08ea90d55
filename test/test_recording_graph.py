# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The sim_roll graph with ``record:=`` and ``view:=true``.

Its recording read back by rosbags, and a Foxglove WebSocket client on the live view while the
graph runs; ``run --view`` too.

Real processes on real DDS (loopback, a domain of their own), the live view on localhost.
"""
import json
import signal
import subprocess
import sys

import numpy as np

from support.foxglove_client import free_port, receive_topic
from support.recording import (PER_TICK_TOPICS, check_decisions, check_foxglove_layout,
                               check_issue_topics, check_layout, read_all, stamp_ns, status_values)
from support.graph import Processes, log_text, next_domain, wait_for

STARTUP = 120   # s: the graph's processes importing pinocchio and MuJoCo on a busy machine
TICK_NS = 16_666_667
PER_TICK = PER_TICK_TOPICS + ['/joint_commands', '/odom', '/ground_truth/odom', '/imu/data',
                              '/ground_truth/contacts']


def test_sim_roll_records_and_serves_a_live_view(tmp_path):
    procs = Processes(next_domain(), tmp_path)
    mcap, stats = tmp_path / 'sim_roll.mcap', tmp_path / 'stats.json'
    port = free_port()
    try:
        launch = procs.start('launch', [
            sys.executable, '-m', 'rotation_control.cli', 'launch', 'sim_roll', 'composed:=true',
            'behavior:=stand', 'flight_planner:=true', f'record:={mcap}', 'view:=true',
            f'view_port:={port}', f'stats_path:={stats}'])
        wait_for(lambda: 'live view: ws://' in log_text(launch), STARTUP, what='the live view')
        channels, got = receive_topic(port, '/joint_states', STARTUP)
        assert launch.poll() is None, log_text(launch)[-3000:]
        for topic in ('/robot_description', '/tf', '/joint_states', '/contact_markers',
                      '/rotation_indices/excursion', '/diagnostics'):
            assert topic in channels, sorted(channels)
        assert channels['/joint_states']['schemaName'] == 'sensor_msgs/msg/JointState'
        assert got, 'no /joint_states message on the live view'
        _, msg = got[0]
        assert len(msg.name) == 21 and len(msg.position) == 21 and np.all(np.isfinite(msg.position))
        wait_for(lambda: mcap.exists() and mcap.stat().st_size > 200_000, STARTUP,
                 what='a few chunks in the recording')
        wait_for(lambda: 'planned ' in log_text(launch), STARTUP, what="the flight planner's plan")
        size = mcap.stat().st_size   # then a few more chunks: the path goes out at the next tick
        wait_for(lambda: mcap.stat().st_size > size + 100_000, STARTUP, what='more chunks')
        launch.send_signal(signal.SIGINT)
        assert launch.wait(timeout=60) == 0, log_text(launch)[-3000:]
    finally:
        procs.stop_all()
    check_layout(mcap)
    messages, types = read_all(mcap)   # every message decodes (rosbags)
    assert types['/contact_markers'] == 'visualization_msgs/msg/MarkerArray'
    check_issue_topics(messages, types, with_plan=True)   # every topic issue 23 lists
    ticks = json.loads(stats.read_text())['ticks']
    stamps = np.array([stamp_ns(m) for _, m in messages['/joint_states']])
    assert stamps[0] == 0 and np.all(np.abs(np.diff(stamps) - TICK_NS) <= 1), \
        'the recording lost or repeated ticks of /joint_states'
    assert abs(len(stamps) - ticks) <= 1, (len(stamps), ticks)   # as many as the hardware ran
    for topic in PER_TICK:   # every per-tick topic at the control rate, tick for tick
        times = np.array([t for t, _ in messages[topic]])
        # SIGINT may cut the last tick's publications part way: one topic can hold that tick
        extra = set(times) - set(stamps)
        assert extra <= {stamps[-1] + TICK_NS} and len(times) >= len(stamps) - 2, \
            (topic, len(times), len(stamps), sorted(extra))
        assert len(np.unique(times)) == len(times), topic
    assert len(messages['/robot_description']) == 1
    check_graph_content(messages, types, stamps)
    plans = messages['/flight_plan/path']   # the planner's plan, as nav_msgs/Path
    assert types['/flight_plan/path'] == 'nav_msgs/msg/Path' and len(plans) >= 1
    assert len(plans[0][1].poses) > 2 and plans[0][1].header.frame_id == 'odom'
    touching = [len(json.loads(m.data)['forces']) for _, m in messages['/ground_truth/contacts']]
    arrows = [sum(1 for mk in m.markers if mk.action == 0) for _, m in messages['/contact_markers']]
    assert arrows == touching[:len(arrows)] and max(arrows) >= 2   # the feet, standing
    # the graph's recording gets the feasibility report of a run log (the same function)
    from rotation_control.cli.report import report
    from rotation_control.recording.mcap_log import load_mcap_run
    feasibility = report(load_mcap_run(mcap))['feasibility']
    assert feasibility['ticks'] == len(stamps) and len(feasibility['joints']) == 21
    ratios = {n: j['peak_speed_ratio'] for n, j in feasibility['joints'].items()}
    assert all(0 <= r <= 1.05 for r in ratios.values()), ratios


def check_graph_content(messages, types, stamps):
    """The graph's targets, decisions and indices, tick for tick."""
    from rotation_control.indices import centroidal_state
    from rotation_control.model import RobotModel
    from rotation_control.recording import layout
    robot = RobotModel.load('humanoid')
    names = robot.contact_names
    counts = check_decisions(messages, names)   # kept = the active set, with their reasons
    assert counts['kept'] > 0 and counts['not offered'] > 0, counts
    assert all(status_values(m)['pass1'] == 'solved' for _, m in
               messages['/contact_supervisor/decisions'][:10])   # standing: pass 1 solves
    for topic in ('excursion', 'angular_momentum', 'angular_velocity', 'com_velocity'):
        msgs = messages[f'/rotation_targets/{topic}']
        got = np.array([[m.vector.x, m.vector.y, m.vector.z] for _, m in msgs])
        assert np.all(np.isfinite(got)) and msgs[0][1].header.frame_id == 'odom', topic
    status = [status_values(m) for _, m in messages['/wbc_controller/qp_status']]
    assert all(s['pass2_status'] for s in status if s['ok'] == 'true')
    # a wrench per touching geometry and tick, the simulator's force (/ground_truth/contacts)
    truth = [json.loads(m.data) for _, m in messages['/ground_truth/contacts']]
    truth = {int(b['stamp_ns']): b['forces'] for b in truth}
    for name in names:
        topic = '/contact_forces/' + ''.join(c if c.isalnum() or c == '_' else '_' for c in name)
        touched = {t for t, f in truth.items() if name in f and np.any(np.asarray(f[name]) != 0)}
        got = {stamp_ns(m): m.wrench.force for _, m in messages.get(topic, [])}
        assert set(got) <= touched and len(touched - set(got)) <= 1, (name, len(got), len(touched))
        for t, f in got.items():
            np.testing.assert_allclose([f.x, f.y, f.z], truth[t][name], rtol=0, atol=1e-12)
    # the indices of each tick are the core's of that tick's recorded state (odom + joints)
    joints = {stamp_ns(m): m for _, m in messages['/joint_states']}
    order = None
    index = {'/rotation_indices/angular_momentum': 'H', '/rotation_indices/linear_momentum': 'L',
             '/rotation_indices/angular_velocity': 'omega'}
    recorded = {topic: {stamp_ns(m): m for _, m in messages[topic]} for topic in index}
    com = {stamp_ns(m): m for _, m in messages['/rotation_indices/com']}
    checked = 0
    for _, odom in messages['/odom'][::15]:
        t = stamp_ns(odom)
        if t not in joints or t not in com or any(t not in r for r in recorded.values()):
            continue
        js = joints[t]
        if order is None:
            order = [list(js.name).index(n) for n in robot.joint_names]
        p, o = odom.pose.pose.position, odom.pose.pose.orientation
        lin, ang = odom.twist.twist.linear, odom.twist.twist.angular
        quat = np.array([o.x, o.y, o.z, o.w])
        q = np.r_[p.x, p.y, p.z, quat / np.linalg.norm(quat), np.asarray(js.position)[order]]
        v = np.r_[lin.x, lin.y, lin.z, ang.x, ang.y, ang.z, np.asarray(js.velocity)[order]]
        c = centroidal_state(robot, q, v)
        for topic, field in index.items():
            m = recorded[topic][t].vector
            np.testing.assert_allclose([m.x, m.y, m.z], getattr(c, {
                'H': 'angular_momentum', 'L': 'linear_momentum',
                'omega': 'angular_velocity'}[field]), rtol=0, atol=1e-9, err_msg=topic)
        pt = com[t].point
        np.testing.assert_allclose([pt.x, pt.y, pt.z], c.com, rtol=0, atol=1e-9)
        checked += 1
    assert checked >= len(stamps) // 15 - 2, checked
    from rotation_control.resources import share_dir
    for path in sorted((share_dir() / layout.LAYOUT_FILE).parent.glob('*.json')):
        layout_json = json.loads(path.read_text())   # each layout reads what the graph recorded
        assert layout.topics_used(layout_json) <= set(types), path.name
        check_foxglove_layout(layout_json, messages, types)


def test_run_view_serves_joint_states(tmp_path):
    port = free_port()
    proc = subprocess.Popen([sys.executable, '-m', 'rotation_control.cli', 'run', 'hold',
                             '--duration', '600', '--view', '--view-port', str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        channels, got = receive_topic(port, '/joint_states', STARTUP, want=3)
        assert proc.poll() is None
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    assert {'/robot_description', '/tf', '/tf_static', '/joint_states'} <= set(channels)
    assert len(got) == 3
    times = [t for t, _ in got]
    assert times == sorted(times) and all(len(m.position) == 21 for _, m in got)
    assert all(stamp_ns(m) == t for t, m in got)   # log time = the tick's simulated time
