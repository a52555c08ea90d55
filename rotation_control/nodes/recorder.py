# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`recorder`.

The graph's topics into an MCAP file (``record:=PATH.mcap``) and/or a live Foxglove view
(``view:=true``), as ``ros2 bag record`` and a Foxglove bridge would.

Subscribes to every topic of :data:`rotation_control.recording.topic_table.TOPICS` that the graph
publishes and whose message package is installed, with the publishers' QoS (latched topics
transient local, so a late start still gets ``/robot_description``), and writes each message's
CDR bytes as they came off DDS, log time = the message's own stamp (sim time). From the
simulator's contact forces (``/ground_truth/contacts``), the base pose and the joint states of
one tick it adds what the graph has no message for: a ``geometry_msgs/WrenchStamped`` per
touching geometry on ``/contact_forces/<geometry>`` and arrows on ``/contact_markers``
(:class:`rotation_control.recording.run_topics.RunTopics`), the same as ``rotation-control run
--mcap``. At shutdown (SIGINT) the file gets its summary; if the process is killed, the file
holds every chunk written until then (one at least every 0.5 s).
"""
import importlib
import json
import re
import struct
import sys

import numpy as np
from rclpy.node import Node

from rotation_control.nodes.node_spin import Parameters
from rotation_control.nodes.stamp_sync import StampSync
from rotation_control.recording.live_view import DEFAULT_HOST, DEFAULT_PORT

PARAMETERS = {
    'robot': ('humanoid.yaml', 'robot config, a config/ name or a path (for the contact arrows)'),
    'mcap_path': ('', "MCAP file to write ('' = none)"),
    'view': (False, 'serve the topics to Foxglove over WebSocket'),
    'view_host': (DEFAULT_HOST, 'live view address (loopback by default)'),
    'view_port': (DEFAULT_PORT, 'live view TCP port'),
    'odom_frame': ('odom', 'world frame id (REP-105) of the contact wrenches and arrows'),
}

QUEUE_DEPTH = 20000   # messages per topic the recorder's subscriptions hold until taken
# s: at a stop, take queued messages until none came for DRAIN_QUIET, for at most DRAIN_LIMIT
# (wall time)
DRAIN_QUIET, DRAIN_LIMIT = 0.3, 10.0


def message_class(msg_type):
    """The rclpy class of 'pkg/msg/Type', or None where that package is not installed."""
    package, _, name = msg_type.split('/')
    try:
        return getattr(importlib.import_module(f'{package}.msg'), name)
    except (ImportError, AttributeError):
        return None


_STAMP_NS = re.compile(rb'stamp_ns\D{1,12}?(\d{1,19})')


def stamp_reader(msg_type):
    """A function CDR bytes -> the stamp [ns] a message of `msg_type` carries, or None.

    Read from the bytes without decoding the message (the recorder must keep up with the
    graph): a Header or a Time first (after CDR's 4-byte encapsulation: int32 sec, uint32
    nanosec), the first transform's header of a TFMessage (after its uint32 length), or a
    ``stamp_ns`` in a JSON String or a DiagnosticStatus' values.
    """
    from rotation_control.recording.msg_definitions import full_definition
    text = full_definition(msg_type)
    first = next((line.split('#')[0].split() for line in text.splitlines()
                  if line.split('#')[0].strip()), [''])
    if first[0] in ('std_msgs/Header', 'builtin_interfaces/Time', 'Header'):
        return lambda data: _time_at(data, 4)
    if msg_type == 'tf2_msgs/msg/TFMessage':
        return lambda data: _time_at(data, 8) if len(data) >= 16 and data[4:8] != b'\0\0\0\0' \
            else None

    if msg_type == 'diagnostic_msgs/msg/DiagnosticStatus':
        return _key_value_stamp

    def search(data):
        match = _STAMP_NS.search(data)
        return int(match.group(1)) if match else None
    return search


_KEY = b'stamp_ns\x00'


def _key_value_stamp(data):
    """The ``stamp_ns`` KeyValue of a DiagnosticStatus' CDR bytes, or None.

    After the key's string comes the value's uint32 length, aligned to 4 from the CDR origin
    (byte 4; padding bytes are not zeroed by every serializer, so the value is read by its
    length), then the digits.
    """
    at = data.find(_KEY)
    if at < 0:
        return None
    pos = at + len(_KEY)
    pos += (4 - (pos - 4) % 4) % 4
    if pos + 4 > len(data):
        return None
    (length,) = struct.unpack_from('<I', data, pos)
    text = bytes(data[pos + 4:pos + 4 + length]).rstrip(b'\x00')
    return int(text) if text.isdigit() and len(text) <= 19 else None


def _time_at(data, offset):
    sec, nanosec = struct.unpack_from('<iI', data, offset)
    return sec * 10 ** 9 + nanosec


class RecorderNode(Node):
    """Records and/or serves the graph's topics (see the module docstring)."""

    def __init__(self, **kwargs):
        super().__init__('recorder', **kwargs)
        self.p = Parameters(self, PARAMETERS)
        from rclpy.serialization import deserialize_message

        from rotation_control.model import RobotModel
        from rotation_control.nodes import qos
        from rotation_control.recording.run_topics import RunTopics
        from rotation_control.recording.topic_table import DERIVED, TOPICS, WRENCH_TYPE
        self._deserialize = deserialize_message
        self.robot = RobotModel.load(self.p('robot'))
        self.derived = RunTopics(self.robot, odom_frame=self.p('odom_frame'))
        self.sinks = []
        if self.p('mcap_path'):
            from rotation_control.recording.mcap_writer import McapRecorder
            self.sinks.append(McapRecorder(self.p('mcap_path')))
            self.get_logger().info(f"recording to {self.p('mcap_path')}")
        if self.p('view'):
            from rotation_control.recording.live_view import LiveView
            view = LiveView(self.p('view_host'), self.p('view_port'))
            self.sinks.append(view)
            self.get_logger().info(f'live view: ws://{view.host}:{view.port}')
        # The publishers' profiles, with a deep history on the recorder's side: DDS acknowledges a
        # sample once it is in the reader's cache, so the cache must hold the ticks that arrive
        # while the recorder is busy (writing a chunk, or pre-empted on a loaded machine).
        from rclpy.qos import HistoryPolicy, QoSProfile
        deep = {role: QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=QUEUE_DEPTH,
                                 reliability=p.reliability, durability=p.durability)
                for role, p in (('state', qos.STATE), ('tf', qos.TF),
                                ('diagnostics', qos.DIAGNOSTICS))}
        profiles = dict(deep, latched=qos.LATCHED)
        self.types = {}
        self.subs = []
        for topic, (msg_type, role) in TOPICS.items():
            if topic in DERIVED:
                continue
            cls = message_class(msg_type)
            if cls is None:
                self.get_logger().warning(f'{topic}: {msg_type} is not installed; not recorded')
                continue
            self._add(topic, msg_type, role)
            profile = qos.CLOCK if topic == '/clock' else profiles[role]   # as the publisher's
            self.subs.append(self.create_subscription(
                cls, topic, self._callback(topic, msg_type, cls), profile, raw=True))
        for name in self.robot.contact_names:
            self._add(self.derived.contact_topic(name), WRENCH_TYPE, 'state')
        for topic in DERIVED:
            self._add(topic, *TOPICS[topic])
        self.sync = StampSync(('contacts', 'odom', 'joints', 'active'), self._on_contacts)
        self._joint_index = None

    def _add(self, topic, msg_type, role):
        self.types[topic] = msg_type
        for sink in self.sinks:
            sink.add_topic(topic, msg_type, role)

    def _callback(self, topic, msg_type, cls):
        sync_key = {'/ground_truth/contacts': 'contacts', '/ground_truth/odom': 'odom',
                    '/joint_states': 'joints', '/active_contacts': 'active'}.get(topic)
        stamp = stamp_reader(msg_type)
        sinks = self.sinks

        def on_message(data):
            t_ns = stamp(data)
            if t_ns is None:
                t_ns = self.get_clock().now().nanoseconds
            for sink in sinks:
                sink.write_cdr(topic, data, t_ns)
            if sync_key is not None:   # decoded only for the contact arrows
                self.sync.add(sync_key, t_ns, self._deserialize(data, cls))
        return on_message

    def _write(self, topic, data, t_ns):
        for sink in self.sinks:
            sink.write_cdr(topic, data, t_ns)

    def _on_contacts(self, t_ns, msgs):
        """One tick's contact wrenches and arrows from the simulator's forces."""
        from rotation_control.recording.mcap_writer import encoder
        joints, pose = msgs['joints'], msgs['odom'].pose.pose
        if self._joint_index is None:
            index = {name: i for i, name in enumerate(joints.name)}
            self._joint_index = np.array([index[n] for n in self.robot.joint_names])
        q = np.concatenate([[pose.position.x, pose.position.y, pose.position.z,
                             pose.orientation.x, pose.orientation.y, pose.orientation.z,
                             pose.orientation.w],
                            np.asarray(joints.position)[self._joint_index]])
        body = json.loads(msgs['contacts'].data)
        names = self.robot.contact_names
        forces = np.zeros((len(names), 3))
        for name, f in body.get('forces', {}).items():
            if name in names:
                forces[names.index(name)] = f
        active_names = set(json.loads(msgs['active'].data).get('active', []))
        active = np.array([1.0 if n in active_names else 0.0 for n in names])
        for topic, message in self.derived.contacts(t_ns, q, forces, active):
            self._write(topic, encoder(self.types[topic])(message), t_ns)

    def drain(self, quiet=DRAIN_QUIET, limit=DRAIN_LIMIT):
        """Take what the subscriptions' caches still hold; returns the messages taken.

        A stop comes while the last ticks are in them (the graph's processes stop together); this
        takes messages until none came for `quiet` [s] or `limit` [s] passed.
        """
        import time
        taken, start = 0, time.monotonic()
        last = start
        while time.monotonic() - last < quiet and time.monotonic() - start < limit:
            got = 0
            for sub in self.subs:
                while True:
                    with sub.handle:
                        info = sub.handle.take_message(sub.msg_type, sub.raw)
                    if info is None:
                        break
                    sub.callback(info[0])
                    got += 1
            taken += got
            if got:
                last = time.monotonic()
            else:
                time.sleep(0.01)
        return taken

    def close(self):
        """Record what the subscriptions still hold, complete the MCAP file and stop the view.

        Completing the file writes its summary and footer.
        """
        try:
            taken = self.drain()
            if taken:
                self.get_logger().info(f'{taken} messages still queued at the stop, recorded')
        except Exception as exc:   # a context already shut down: record what we have
            self.get_logger().warning(f'could not take the queued messages: {exc}')
        for sink in self.sinks:
            sink.close()
        self.sinks = []


def main(args=None):
    """Entry point of the ``recorder`` executable."""
    from rotation_control.nodes.node_spin import run_node
    sys.exit(run_node(RecorderNode, args, subscriptions_first=True))


if __name__ == '__main__':
    main()
