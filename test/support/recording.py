# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Checks of MCAP recordings shared by the recording tests (no tests here).

A recording is read twice, by two libraries that share no code with our writer: ``rosbags``
(its own MCAP reader and CDR decoder, types from the schemas in the file) and ``mcap``'s
stream reader for the raw layout (profile, schema encoding, channel metadata).
"""
from collections import defaultdict
from pathlib import Path

import numpy as np
import yaml


def read_layout(path):
    """The layout of an MCAP file, by mcap's stream reader.

    Returns (header, {topic: (schema name, schema encoding, schema text, message encoding,
    metadata)}).
    """
    from mcap.records import Channel, Header, Schema
    from mcap.stream_reader import StreamReader
    header, schemas, topics = None, {}, {}
    with open(path, 'rb') as f:
        for record in StreamReader(f).records:
            if isinstance(record, Header):
                header = record
            elif isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel):
                s = schemas[record.schema_id]
                topics[record.topic] = (s.name, s.encoding, s.data.decode(),
                                        record.message_encoding, dict(record.metadata))
    return header, topics


def read_all(path):
    """{topic: [(log time ns, decoded message)]} of every message.

    Decoded by rosbags with the types of the file's own schemas; also {topic: msgtype}. Raises if
    any message fails.
    """
    from rosbags.highlevel import AnyReader
    out, types = defaultdict(list), {}
    with AnyReader([Path(path)]) as reader:
        for con in reader.connections:
            types[con.topic] = con.msgtype
        for con, t, raw in reader.messages():
            out[con.topic].append((t, reader.deserialize(raw, con.msgtype)))
    return out, types


def stamp_ns(msg):
    return msg.header.stamp.sec * 10 ** 9 + msg.header.stamp.nanosec


def check_layout(path):
    """The rosbag2 MCAP layout.

    Profile ros2, ros2msg schemas with their dependencies, cdr, offered_qos_profiles on every
    channel, /robot_description transient local.
    """
    header, topics = read_layout(path)
    assert header.profile == 'ros2'
    assert topics, 'no channels'
    for topic, (name, encoding, text, message_encoding, metadata) in topics.items():
        assert encoding == 'ros2msg' and message_encoding == 'cdr', topic
        assert name.count('/') == 2 and '/msg/' in name, (topic, name)
        qos = yaml.safe_load(metadata['offered_qos_profiles'])
        assert qos and {'history', 'depth', 'reliability', 'durability'} <= set(qos[0]), topic
        if 'Header header' in text or 'std_msgs/Header' in text:
            assert 'MSG: std_msgs/msg/Header' in text and 'MSG: builtin_interfaces/msg/Time' in text
    durability = yaml.safe_load(topics['/robot_description'][4]['offered_qos_profiles'])[0]
    assert durability['durability'] == 'transient_local'
    return topics


def check_against_log(messages, log, tol=1e-9):
    """The joint states and indices in a recording equal the run log's, tick for tick."""
    t = np.asarray(log['t'])
    n = len(t)
    joints = messages['/joint_states']
    assert len(joints) == n, (len(joints), n)
    stamps = np.array([stamp_ns(m) for _, m in joints])
    np.testing.assert_array_equal(stamps, np.round(t * 1e9).astype(np.int64))
    names = [str(x) for x in log['joint_names']]
    assert all(list(m.name) == names for _, m in joints)
    pos = np.array([m.position for _, m in joints])
    vel = np.array([m.velocity for _, m in joints])
    eff = np.array([m.effort for _, m in joints])
    np.testing.assert_allclose(pos, log['q'][:, 7:], rtol=0, atol=tol)
    np.testing.assert_allclose(vel, log['v'][:, 6:], rtol=0, atol=tol)
    np.testing.assert_allclose(eff, log['tau'], rtol=0, atol=tol)
    for topic, key in (('excursion', 'phi'), ('angular_momentum', 'H'),
                       ('angular_velocity', 'omega'), ('linear_momentum', 'L')):
        msgs = messages[f'/rotation_indices/{topic}']
        assert len(msgs) == n
        got = np.array([[m.vector.x, m.vector.y, m.vector.z] for _, m in msgs])
        np.testing.assert_allclose(got, log[key], rtol=0, atol=tol, err_msg=topic)
    com = np.array([[m.point.x, m.point.y, m.point.z] for _, m in messages['/rotation_indices/com']])
    np.testing.assert_allclose(com, log['com'], rtol=0, atol=tol)


# Every topic issue 23 lists for a recording, as (topic or prefix, message type). The planner's
# plans (/flight_plan/path) exist where a flight planner runs: the graph with flight_planner:=true.
ISSUE_TOPICS = {
    '/robot_description': 'std_msgs/msg/String',
    '/tf': 'tf2_msgs/msg/TFMessage',
    '/tf_static': 'tf2_msgs/msg/TFMessage',
    '/joint_states': 'sensor_msgs/msg/JointState',
    '/rotation_indices/excursion': 'geometry_msgs/msg/Vector3Stamped',
    '/rotation_indices/angular_momentum': 'geometry_msgs/msg/Vector3Stamped',
    '/rotation_indices/angular_velocity': 'geometry_msgs/msg/Vector3Stamped',
    '/rotation_indices/linear_momentum': 'geometry_msgs/msg/Vector3Stamped',
    '/rotation_indices/com': 'geometry_msgs/msg/PointStamped',
    '/rotation_targets/excursion': 'geometry_msgs/msg/Vector3Stamped',
    '/rotation_targets/angular_momentum': 'geometry_msgs/msg/Vector3Stamped',
    '/rotation_targets/angular_velocity': 'geometry_msgs/msg/Vector3Stamped',
    '/rotation_targets/com_velocity': 'geometry_msgs/msg/Vector3Stamped',
    '/contact_forces/': 'geometry_msgs/msg/WrenchStamped',
    '/contact_markers': 'visualization_msgs/msg/MarkerArray',
    '/active_contacts': 'std_msgs/msg/String',
    '/contact_supervisor/decisions': 'diagnostic_msgs/msg/DiagnosticStatus',
    '/wbc_controller/qp_status': 'diagnostic_msgs/msg/DiagnosticStatus',
    '/diagnostics': 'diagnostic_msgs/msg/DiagnosticArray',
}
PLAN_TOPIC = ('/flight_plan/path', 'nav_msgs/msg/Path')
# per tick in both recordings (a QP behavior): everything above but the latched and the periodic
PER_TICK_TOPICS = ['/tf', '/joint_states', '/rotation_indices/excursion',
                   '/rotation_indices/angular_momentum', '/rotation_indices/angular_velocity',
                   '/rotation_indices/linear_momentum', '/rotation_indices/com',
                   '/rotation_targets/excursion', '/rotation_targets/angular_momentum',
                   '/rotation_targets/angular_velocity', '/rotation_targets/com_velocity',
                   '/contact_markers', '/active_contacts', '/contact_supervisor/decisions',
                   '/wbc_controller/qp_status']


def check_issue_topics(messages, types, with_plan=False):
    """Every topic of ISSUE_TOPICS (and the plan's) is in the recording with a message.

    Each has its type and at least one message; a /contact_forces/<geometry> topic per geometry
    that touched.
    """
    wanted = dict(ISSUE_TOPICS, **({PLAN_TOPIC[0]: PLAN_TOPIC[1]} if with_plan else {}))
    for topic, msg_type in wanted.items():
        if topic.endswith('/'):
            found = [t for t in types if t.startswith(topic) and messages.get(t)]
            assert found, f'no {topic}* topic with messages'
            assert all(types[t] == msg_type for t in found), {t: types[t] for t in found}
        else:
            assert topic in types, f'{topic} is not in the recording'
            assert types[topic] == msg_type, (topic, types[topic])
            assert messages.get(topic), f'{topic} has no message'


def status_values(msg):
    """{key: value} of a DiagnosticStatus."""
    return {kv.key: kv.value for kv in msg.values}


def check_decisions(messages, contact_names):
    """The supervisor's decisions, tick for tick; returns the number of decisions of each kind.

    The kept set is the active set published at the same stamp, and each decision agrees with
    the numbers it gives (Section VI: kept iff its pass-1 force or torque about the CM is above
    the threshold it states). The count is of (tick, geometry) decisions.
    """
    active = {}
    for _, m in messages['/active_contacts']:
        body = yaml.safe_load(m.data)
        active[int(body['stamp_ns'])] = set(body['active'])
    counts = {'kept': 0, 'dropped': 0, 'not offered': 0}
    for _, m in messages['/contact_supervisor/decisions']:
        values = status_values(m)
        stamp = int(values['stamp_ns'])
        decided = {n: values[n].split(':', 1)[0] for n in contact_names}
        kept = {n for n, d in decided.items() if d == 'kept'}
        if stamp in active:
            assert kept == active[stamp], (stamp, kept, active[stamp])
        dropped = [n for n, d in decided.items() if d == 'dropped']
        assert m.message == f"kept: {', '.join(n for n in contact_names if n in kept) or '-'} | " \
                            f"dropped: {', '.join(dropped) or '-'}", m.message
        for name, what in decided.items():
            counts[what] += 1
            if values['pass1'] == 'solved' and what != 'not offered':
                f, t = float(values[f'{name}/force_N']), float(values[f'{name}/torque_Nm'])
                loaded = (f > float(values['force_threshold_N'])
                          or t > float(values['torque_threshold_Nm']))
                assert loaded == (what == 'kept'), (stamp, name, f, t, what)
        expected_level = 2 if values['pass1'] not in ('', 'solved') else 1 if dropped else 0
        assert m.level == expected_level, (m.level, values['pass1'], dropped)
    return counts


def _resolve(msg, fields):
    for field in fields:
        assert hasattr(msg, field), (type(msg).__name__, field)
        msg = getattr(msg, field)
    return msg


def check_foxglove_layout(layout_json, messages, types):
    """`layout_json` is a layout Foxglove reads, and every panel reads what the recording holds.

    Foxglove reads it with Import from file.

    The structure is the app's layout data (foxglove/studio ``LayoutData``: ``configById``,
    ``layout``, ``globalVariables``, ``userNodes``; a panel id ``<type>!<suffix>``; the layout a
    react-mosaic tree whose leaves are exactly the panels of ``configById``). The panels: a 3D
    scene with the URDF from a recorded topic and visible recorded marker topics; plots whose
    every path resolves to a number in the recorded messages, stamped by a Header where they say
    ``headerStamp``; a state transitions panel whose paths resolve in the recorded messages.
    Returns the panel types.
    """
    assert {'configById', 'layout', 'globalVariables', 'userNodes'} <= set(layout_json)
    assert isinstance(layout_json['globalVariables'], dict) and isinstance(
        layout_json['userNodes'], dict)

    def leaves(node):
        if isinstance(node, str):
            return [node]
        assert set(node) <= {'direction', 'first', 'second', 'splitPercentage'}, node
        assert node['direction'] in ('row', 'column'), node
        assert 0 < node.get('splitPercentage', 50) < 100, node
        return leaves(node['first']) + leaves(node['second'])
    ids = leaves(layout_json['layout'])
    assert sorted(ids) == sorted(layout_json['configById']), (ids, list(layout_json['configById']))
    kinds = {}
    for panel_id, config in layout_json['configById'].items():
        kind, sep, suffix = panel_id.partition('!')
        assert sep and suffix, panel_id
        kinds.setdefault(kind, []).append(config)
    assert {'3D', 'Plot', 'StateTransitions'} <= set(kinds), kinds
    assert set(kinds) <= {'3D', 'Plot', 'StateTransitions', 'RawMessages', 'DiagnosticSummary'}
    for scene in kinds['3D']:
        assert scene['followMode'] in ('follow-pose', 'follow-position', 'follow-none')
        tf_frames = {t.child_frame_id for _, m in messages['/tf'] for t in m.transforms}
        assert scene['followTf'] in tf_frames, scene['followTf']
        layers = {layer['layerId']: layer for layer in scene['layers'].values()}
        assert layers['foxglove.Urdf']['sourceType'] == 'topic'
        urdf_topic = layers['foxglove.Urdf']['topic']
        assert types.get(urdf_topic) == 'std_msgs/msg/String' and '<robot' in \
            messages[urdf_topic][0][1].data
        for topic, settings in scene['topics'].items():
            assert types.get(topic) == 'visualization_msgs/msg/MarkerArray', topic
            assert settings.get('visible') is True
    for kind in ('Plot', 'StateTransitions'):
        for config in kinds[kind]:
            assert config['paths'], kind
            for series in config['paths']:
                assert series.get('enabled', True) is True, series
                method = series['timestampMethod']
                assert method in ('receiveTime', 'headerStamp'), series
                topic, _, fields = series['value'].partition('.')
                assert messages.get(topic), f'{kind} reads {topic}, not in the recording'
                first = messages[topic][0][1]
                value = _resolve(first, fields.split('.'))
                if kind == 'Plot':
                    assert isinstance(value, (int, float)) and not isinstance(value, bool), \
                        (series['value'], value)
                if method == 'headerStamp':
                    assert hasattr(first, 'header'), series['value']
    return set(kinds)
