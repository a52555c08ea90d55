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
from support.recording import check_layout, read_all, stamp_ns
from support.graph import Processes, log_text, next_domain, wait_for

STARTUP = 120   # s: the graph's processes importing pinocchio and MuJoCo on a busy machine
TICK_NS = 16_666_667
PER_TICK = ['/joint_states', '/joint_commands', '/odom', '/ground_truth/odom', '/imu/data', '/tf',
            '/rotation_indices/excursion', '/rotation_indices/angular_momentum',
            '/rotation_indices/com', '/active_contacts', '/wbc_controller/qp_status',
            '/ground_truth/contacts', '/contact_markers']


def test_sim_roll_records_and_serves_a_live_view(tmp_path):
    procs = Processes(next_domain(), tmp_path)
    mcap, stats = tmp_path / 'sim_roll.mcap', tmp_path / 'stats.json'
    port = free_port()
    try:
        launch = procs.start('launch', [
            sys.executable, '-m', 'rotation_control.cli', 'launch', 'sim_roll', 'composed:=true',
            'flight_planner:=true', f'record:={mcap}', 'view:=true', f'view_port:={port}',
            f'stats_path:={stats}'])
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
