# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control run ... --mcap`: a recording ROS 2 tools read, equal to the run's log.

Real runs in real processes (MuJoCo, the whole-body QP); read back by ``rosbags``, a reader
that shares no code with our writer.
"""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

from support.recording import (PER_TICK_TOPICS, check_against_log, check_decisions,
                               check_foxglove_layout, check_issue_topics, check_layout, read_all,
                               stamp_ns, status_values)
from rotation_control.runlog import load_run

DURATION = 3.0   # s of the forward roll: push-off, hands down and the first rotation


def run_cli(*args, timeout=900):
    env = dict(os.environ, MUJOCO_GL='egl')
    return subprocess.run([sys.executable, '-m', 'rotation_control.cli', *args], env=env,
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope='module')
def roll(tmp_path_factory):
    out = tmp_path_factory.mktemp('roll')
    mcap, npz = out / 'roll.mcap', out / 'roll.npz'
    done = run_cli('run', 'forward_roll', '--duration', str(DURATION), '--log', str(npz),
                   '--mcap', str(mcap))
    assert done.returncode == 0, done.stderr[-3000:]
    return mcap, load_run(npz)


def test_forward_roll_recording_is_rosbag2_layout_and_decodes(roll):
    mcap, log = roll
    layout = check_layout(mcap)
    messages, types = read_all(mcap)   # every message decoded by rosbags
    assert types['/joint_states'] == 'sensor_msgs/msg/JointState'
    assert types['/tf'] == 'tf2_msgs/msg/TFMessage'
    assert types['/contact_markers'] == 'visualization_msgs/msg/MarkerArray'
    assert types['/wbc_controller/qp_status'] == 'diagnostic_msgs/msg/DiagnosticStatus'
    assert all(t.startswith('/contact_forces/') for t, ty in types.items()
               if ty == 'geometry_msgs/msg/WrenchStamped')
    assert set(layout) == set(types)
    check_issue_topics(messages, types)   # every topic issue 23 lists (no planner in `run`)
    urdf = messages['/robot_description']
    assert len(urdf) == 1 and urdf[0][1].data == str(log['urdf'])


def test_forward_roll_recording_counts_and_rates_match_ticks(roll):
    mcap, log = roll
    messages, _ = read_all(mcap)
    n = len(log['t'])
    dt = log['meta']['control_dt']
    assert n == int(round(DURATION / dt))
    for topic in PER_TICK_TOPICS + ['/clock', '/odom']:
        msgs = messages[topic]
        assert len(msgs) == n, topic
        times = np.array([t for t, _ in msgs])
        np.testing.assert_array_equal(times, np.round(log['t'] * 1e9).astype(np.int64))
        assert np.allclose(np.diff(times) * 1e-9, dt, atol=1e-9), topic   # rate = control rate
    touching = np.any(log['contact_forces'] != 0.0, axis=2)   # (N, K)
    for k, name in enumerate(log['contact_names']):
        msgs = messages.get(f'/contact_forces/{name}', [])
        assert len(msgs) == touching[:, k].sum(), name
        if msgs:
            ticks = np.flatnonzero(touching[:, k])
            f = np.array([[m.wrench.force.x, m.wrench.force.y, m.wrench.force.z] for _, m in msgs])
            np.testing.assert_allclose(f, log['contact_forces'][ticks, k], rtol=0, atol=1e-9)
    arrows = [sum(1 for mk in m.markers if mk.type == 0 and mk.action == 0)
              for _, m in messages['/contact_markers']]
    np.testing.assert_array_equal(arrows, touching.sum(axis=1))
    assert len(messages['/diagnostics']) == int(np.ceil(DURATION))   # one per simulated second
    assert len(messages['/tf_static']) == 1


def test_forward_roll_recording_equals_run_log(roll):
    mcap, log = roll
    messages, _ = read_all(mcap)
    check_against_log(messages, log)
    for topic, key in (('excursion', 'phi_target'), ('angular_velocity', 'omega_target'),
                       ('angular_momentum', 'H_target'), ('com_velocity', 'com_velocity_target')):
        got = np.array([[m.vector.x, m.vector.y, m.vector.z]
                        for _, m in messages[f'/rotation_targets/{topic}']])
        np.testing.assert_allclose(got, log[key], rtol=0, atol=1e-9, err_msg=topic)
    status = messages['/wbc_controller/qp_status']
    np.testing.assert_array_equal([m.level == 0 for _, m in status], log['qp_ok'] > 0.5)
    gamma = [float(dict((kv.key, kv.value) for kv in m.values)['gamma']) for _, m in status]
    np.testing.assert_allclose(gamma, log['gamma'], rtol=0, atol=1e-12)
    # /tf: odom -> the URDF's root link is the base pose of the log
    base = np.array([[tf.transforms[0].transform.translation.x, tf.transforms[0].transform.translation.y,
                      tf.transforms[0].transform.translation.z, tf.transforms[0].transform.rotation.x,
                      tf.transforms[0].transform.rotation.y, tf.transforms[0].transform.rotation.z,
                      tf.transforms[0].transform.rotation.w] for _, tf in messages['/tf']])
    np.testing.assert_allclose(base, log['q'][:, :7], rtol=0, atol=1e-12)
    first = messages['/tf'][0][1].transforms
    assert first[0].header.frame_id == 'odom' and first[0].child_frame_id == 'base_link'
    # every link of the URDF reaches odom through /tf and /tf_static: one tree (REP-105)
    parents = {t.child_frame_id: t.header.frame_id for t in first}
    parents.update({t.child_frame_id: t.header.frame_id
                    for t in messages['/tf_static'][0][1].transforms})
    import xml.etree.ElementTree as ET
    links = {link.get('name') for link in ET.fromstring(str(log['urdf'])).iter('link')}
    for link in links:
        frame, hops = link, 0
        while frame != 'odom':
            frame, hops = parents[frame], hops + 1
            assert hops < 100
    active = [yaml.safe_load(m.data)['active'] for _, m in messages['/active_contacts']]
    names = [str(x) for x in log['contact_names']]
    expect = [[names[k] for k in np.flatnonzero(row > 0.5)] for row in log['contact_active']]
    assert active == expect


def test_sigkilled_run_reads_back_to_its_last_flushed_chunk(tmp_path):
    from rotation_control.recording.recover import read_records, recover
    mcap = tmp_path / 'killed.mcap'
    env = dict(os.environ, MUJOCO_GL='egl')
    proc = subprocess.Popen([sys.executable, '-m', 'rotation_control.cli', 'run', 'hold',
                             '--duration', '600', '--mcap', str(mcap)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 600
        # wait for a few chunks to be written out (the writer closes one every 0.5 s of wall time)
        while time.monotonic() < deadline and proc.poll() is None:
            _, _, _, msgs, _ = read_records(mcap) if mcap.exists() else (0, 0, 0, [], 0)
            if len({m.log_time for m in msgs}) > 120:   # more than 2 s of simulated ticks
                break
            time.sleep(0.5)
        assert proc.poll() is None, proc.stderr.read().decode()[-2000:]
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    from rosbags.highlevel import AnyReader
    with pytest.raises(Exception):   # no footer: a footer-first reader refuses the killed file
        with AnyReader([mcap]):
            pass
    _, _, _, records, complete = read_records(mcap)
    assert not complete
    fixed = tmp_path / 'recovered.mcap'
    report = recover(mcap, fixed)
    assert report == {'messages': len(records), 'complete': False}
    messages, _ = read_all(fixed)   # rosbags reads the recovered file, every message decodes
    joints = messages['/joint_states']
    assert len(joints) > 120
    stamps = np.array([stamp_ns(m) for _, m in joints])
    dt_ns = np.round(np.diff(stamps))
    assert stamps[0] == 0 and np.all(np.abs(dt_ns - 1e9 / 60) <= 1), 'ticks missing inside chunks'
    n = len(joints)
    # up to the last flushed chunk: every per-tick topic has the same ticks, give or take the
    # last tick, whose messages may straddle the chunk boundary
    for topic in ('/tf', '/clock', '/odom', '/rotation_indices/excursion'):
        assert abs(len(messages[topic]) - n) <= 1, topic
    assert len(messages['/robot_description']) == 1


def test_forward_roll_recording_has_the_supervisor_decisions(roll):
    """Per tick: kept = the log's active set, and each decision agrees with its figures.

    Each geometry's decision agrees with its pass-1 force and torque against the thresholds, and
    the QP status names each pass's solver status.
    """
    mcap, log = roll
    messages, _ = read_all(mcap)
    names = [str(x) for x in log['contact_names']]
    counts = check_decisions(messages, names)
    assert counts['kept'] == int((log['contact_active'] > 0.5).sum())
    assert counts['not offered'] > 0   # the head's geometry, and whatever is off the ground
    decisions = [status_values(m) for _, m in messages['/contact_supervisor/decisions']]
    from rotation_control.model import RobotModel
    robot = RobotModel.load('humanoid')
    heads = [c.name for c in robot.contacts if c.is_head]
    assert heads and all(d[h].startswith('not offered: head') for d in decisions for h in heads)
    for k, row in enumerate(log['contact_active']):   # kept ones pushed in pass 2 as well
        kept = [names[i] for i in np.flatnonzero(row > 0.5)]
        assert all(decisions[k][n].startswith('kept') for n in kept)
    status = [status_values(m) for _, m in messages['/wbc_controller/qp_status']]
    assert all(s['pass1_status'] and s['pass2_status'] and int(s['pass1_iterations']) >= 0
               for s, ok in zip(status, log['qp_ok']) if ok > 0.5)
    stamps = [int(s['stamp_ns']) for s in status]
    assert stamps == np.round(log['t'] * 1e9).astype(np.int64).tolist()


def test_foxglove_layout_is_current_and_reads_recorded_topics(roll):
    from rotation_control.recording import layout
    from rotation_control.resources import share_dir
    committed = (share_dir() / layout.LAYOUT_FILE).read_text()
    assert committed == layout.text(), 'regenerate: python -m rotation_control.recording.layout'
    used = layout.topics_used(json.loads(committed))
    assert {'/robot_description', '/contact_markers', '/rotation_indices/excursion',
            '/rotation_targets/excursion', '/contact_supervisor/decisions',
            '/wbc_controller/qp_status'} <= used
    messages, types = read_all(roll[0])
    layouts = sorted((share_dir() / layout.LAYOUT_FILE).parent.glob('*.json'))
    assert layouts
    for path in layouts:   # every layout shipped: Foxglove's layout data, reading this recording
        data = json.loads(path.read_text())
        assert layout.topics_used(data) <= set(types), (path.name, used - set(types))
        check_foxglove_layout(data, messages, types)


def test_layout_check_refuses_what_foxglove_would_not_show(roll):
    """The layout check fails on each kind of layout Foxglove would not show.

    They are foxglove-sdk's embed format (an empty layout for Import from file), a panel left out
    of the mosaic, a topic or field the recording lacks, a plot of a non-number, and a
    header-stamped series of a message without a Header.
    """
    import copy

    import foxglove.layouts as fl

    from rotation_control.recording import layout
    messages, types = read_all(roll[0])
    good = layout.build()
    check_foxglove_layout(good, messages, types)
    sdk_format = json.loads(fl.Layout(content=layout.panels()['3D!scene'][1]).to_json())
    bad = [sdk_format]
    lost = copy.deepcopy(good)
    lost['layout']['second'] = 'Plot!excursion'
    bad.append(lost)
    for path, method in (('/rotation_targets/no_such_topic.vector.y', 'headerStamp'),
                         ('/rotation_indices/excursion.vector.w', 'headerStamp'),
                         ('/rotation_indices/excursion.header.frame_id', 'headerStamp'),
                         ('/wbc_controller/qp_status.level', 'headerStamp')):
        wrong = copy.deepcopy(good)
        wrong['configById']['Plot!excursion']['paths'][0].update(value=path,
                                                                 timestampMethod=method)
        bad.append(wrong)
    for data in bad:
        with pytest.raises((AssertionError, KeyError)):
            check_foxglove_layout(data, messages, types)


def test_report_reads_the_recording_as_the_log(roll, robot):
    """`rotation-control report` figures from the .mcap equal those from the .npz."""
    from rotation_control.cli.report import report
    from rotation_control.recording.mcap_log import load_mcap_run
    mcap, log = roll
    rebuilt = load_mcap_run(mcap)
    for key in ('q', 'v', 'tau', 'phi', 'H', 'omega', 'com', 'contact_forces', 'contact_active',
                'qp_ok', 'gamma', 'phi_target'):
        np.testing.assert_allclose(rebuilt[key], log[key], rtol=0, atol=1e-9, err_msg=key)
    np.testing.assert_allclose(rebuilt['t'], log['t'], rtol=0, atol=1e-9)
    assert list(rebuilt['contact_names']) == list(log['contact_names'])
    from_mcap, from_npz = report(rebuilt), report(log)
    assert from_mcap['behavior'] == 'forward_roll' and 'roll' in from_mcap
    assert json.dumps(from_mcap['roll'], default=float) == json.dumps(from_npz['roll'], default=float)
    done = run_cli('report', str(mcap), '--json')
    assert done.returncode == 0 and '"roll"' in done.stdout, done.stderr
    bad = run_cli('report', str(mcap.with_suffix('.txt')))
    assert bad.returncode == 2 and '.mcap' in bad.stderr


def test_bad_recording_names_are_refused_before_any_work(tmp_path):
    done = run_cli('run', 'hold', '--duration', '1', '--mcap', str(tmp_path / 'x.txt'))
    assert done.returncode == 2 and '.mcap' in done.stderr and not (tmp_path / 'x.txt').exists()
    graph = run_cli('launch', '--dry-run', 'sim_roll', f'record:={tmp_path / "x.bag"}')
    assert graph.returncode == 2 and 'must end in .mcap' in graph.stderr, graph.stderr
    shown = run_cli('launch', '--show-args', 'servo_bringup')   # every graph has record and view
    assert 'record (default' in shown.stdout and 'view (default' in shown.stdout
