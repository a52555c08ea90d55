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
