# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A run log (the arrays of :mod:`rotation_control.runlog`) rebuilt from an MCAP recording.

So what reads ``.npz`` logs (``rotation-control report``, the roll's figures) reads recordings too.

From a recording of ``run --mcap`` or of a graph (``record:=``): one tick per distinct
``/joint_states`` stamp; ``q`` from ``/odom`` (base pose) and the joint positions, ``v`` from
its twist (base frame) and the joint rates, ``tau`` the joint efforts; the indices from
``/rotation_indices/*``, the targets from ``/rotation_targets/*``, ``contact_forces`` from
``/contact_forces/<geometry>`` (zero where a geometry has no message that tick),
``contact_active`` from ``/active_contacts``, ``qp_ok`` and ``gamma`` from the QP status.
A tick missing from a topic leaves NaN in its rows (a graph recording's first or last tick).
"""
import json

import numpy as np

from rotation_control.errors import ConfigError

VECTORS = {'/rotation_indices/excursion': 'phi', '/rotation_indices/angular_momentum': 'H',
           '/rotation_indices/angular_velocity': 'omega',
           '/rotation_indices/linear_momentum': 'L', '/rotation_targets/excursion': 'phi_target',
           '/rotation_targets/angular_momentum': 'H_target',
           '/rotation_targets/angular_velocity': 'omega_target',
           '/rotation_targets/com_velocity': 'com_velocity_target'}


class _Message:
    __slots__ = ('ros_msg', 'log_time_ns')

    def __init__(self, ros_msg, log_time_ns):
        self.ros_msg, self.log_time_ns = ros_msg, log_time_ns


def _stamp(msg):
    return msg.header.stamp.sec * 10 ** 9 + msg.header.stamp.nanosec


def _xyz(v):
    return [v.x, v.y, v.z]


def load_mcap_run(path):
    """The run log of recording `path` (dict of arrays, ``meta`` a dict).

    Raises:
        ConfigError: not a readable MCAP recording, or one without ``/joint_states``.
    """
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    topics = {}
    try:
        with open(path, 'rb') as f:
            reader = make_reader(f, decoder_factories=[DecoderFactory()])
            for _, channel, message, decoded in reader.iter_decoded_messages(log_time_order=True):
                topics.setdefault(channel.topic, []).append(_Message(decoded, message.log_time))
    except Exception as exc:   # mcap raises its own errors, struct errors, OSError
        raise ConfigError(f'{path}: not a readable MCAP recording ({exc}); a killed run\'s file '
                          'can be recovered with rotation_control.recording.recover') from exc
    joints = topics.get('/joint_states')
    if not joints:
        raise ConfigError(f"{path}: the recording has no /joint_states, so no run log; topics: "
                          f"{', '.join(sorted(topics)) or 'none'}")
    stamps = sorted({_stamp(m.ros_msg) for m in joints})
    row = {s: i for i, s in enumerate(stamps)}
    n = len(stamps)

    def array(width):
        return np.full((n, width), np.nan)
    first = joints[0].ros_msg
    names = list(first.name)
    na = len(names)
    q, v, tau = array(7 + na), array(6 + na), array(na)
    for m in joints:
        i = row[_stamp(m.ros_msg)]
        q[i, 7:], v[i, 6:], tau[i] = m.ros_msg.position, m.ros_msg.velocity, m.ros_msg.effort
    for m in topics.get('/odom', []):
        i = row.get(_stamp(m.ros_msg))
        if i is not None:
            pose, twist = m.ros_msg.pose.pose, m.ros_msg.twist.twist
            q[i, :7] = [*_xyz(pose.position), pose.orientation.x, pose.orientation.y,
                        pose.orientation.z, pose.orientation.w]
            v[i, :6] = [*_xyz(twist.linear), *_xyz(twist.angular)]
    log = {'t': np.array(stamps) * 1e-9, 'q': q, 'v': v, 'tau': tau,
           'joint_names': np.array(names)}
    for topic, key in VECTORS.items():
        if topic in topics:
            log[key] = array(3)
            for m in topics[topic]:
                i = row.get(_stamp(m.ros_msg))
                if i is not None:
                    log[key][i] = _xyz(m.ros_msg.vector)
    log['com'] = array(3)
    for m in topics.get('/rotation_indices/com', []):
        i = row.get(_stamp(m.ros_msg))
        if i is not None:
            log['com'][i] = _xyz(m.ros_msg.point)
    contact_topics = sorted(t for t in topics if t.startswith('/contact_forces/'))
    contact_names = _contact_names(path, topics)
    forces = np.zeros((n, len(contact_names), 3))
    index = {f'/contact_forces/{name}': k for k, name in enumerate(contact_names)}
    for topic in contact_topics:
        for m in topics[topic]:
            i = row.get(_stamp(m.ros_msg))
            if i is not None and topic in index:
                forces[i, index[topic]] = _xyz(m.ros_msg.wrench.force)
    log['contact_names'] = np.array(contact_names)
    log['contact_forces'] = forces
    if '/active_contacts' in topics:
        log['contact_active'] = np.zeros((n, len(contact_names)))
        for m in topics['/active_contacts']:
            body = json.loads(m.ros_msg.data)
            i = row.get(int(body['stamp_ns']))
            if i is not None:
                for name in body['active']:
                    if name in contact_names:
                        log['contact_active'][i, contact_names.index(name)] = 1.0
    status = topics.get('/wbc_controller/qp_status', [])
    if status:
        log['qp_ok'], log['gamma'] = np.full(n, np.nan), np.full(n, np.nan)
        for k, m in enumerate(status):
            values = {kv.key: kv.value for kv in m.ros_msg.values}
            i = row.get(int(values['stamp_ns'])) if 'stamp_ns' in values else \
                row.get(m.log_time_ns)
            if i is not None:
                log['qp_ok'][i] = 1.0 if m.ros_msg.level == 0 else 0.0
                log['gamma'][i] = float(values.get('gamma', 'nan'))
    urdf = topics.get('/robot_description')
    log['urdf'] = np.array(urdf[0].ros_msg.data if urdf else '')
    dt = float(np.median(np.diff(log['t']))) if n > 1 else float('nan')
    log['meta'] = {'source': str(path), 'control_dt': dt, 'ticks': n,
                   'behavior': _behavior(topics)}
    return log


def _contact_names(path, topics):
    """Candidate contact names.

    The channels ``/contact_forces/<name>`` (every one is registered, also those that never
    touched), in the order of ``/active_contacts``' candidates where that is known.
    """
    from mcap.reader import make_reader
    with open(path, 'rb') as f:
        summary = make_reader(f).get_summary()
    channels = [c.topic for c in summary.channels.values()] if summary else list(topics)
    names = [t[len('/contact_forces/'):] for t in channels if t.startswith('/contact_forces/')]
    return names


def _behavior(topics):
    phase = topics.get('/behavior/phase')
    if phase:
        return json.loads(phase[0].ros_msg.data).get('behavior')
    return None


def load_any_run(path):
    """A run log from an ``.npz`` (:func:`rotation_control.runlog.load_run`) or an ``.mcap``."""
    from pathlib import Path

    from rotation_control.runlog import load_run
    suffix = Path(path).suffix
    if suffix == '.mcap':
        return load_mcap_run(path)
    if suffix == '.npz':
        return load_run(path)
    raise ConfigError(f"{path}: a run log is an .npz (run --log) or an .mcap (run --mcap, "
                      f"record:=); got '{suffix or 'no suffix'}'")
