# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""An MCAP file in the layout ``ros2 bag record -s mcap`` writes, flushed as it goes.

Layout (the MCAP ``ros2`` profile, as rosbag2's MCAP storage writes it): header profile
``ros2``; one schema per message type, named ``pkg/msg/Type``, encoding ``ros2msg``, holding the
complete definition (:mod:`rotation_control.recording.msg_definitions`); one channel per topic,
message encoding ``cdr``, with the publisher's QoS in the channel metadata
``offered_qos_profiles`` (rosbag2's YAML; ``transient_local`` durability marks a latched topic
such as ``/robot_description``); messages stamped with the log time [ns] (the simulated time
in a simulation); zstd-compressed chunks with message indexes, and a summary at the end.

A run that is killed keeps what was flushed: a chunk is closed and written out when it reaches
``chunk_size`` bytes and at least every ``flush_period`` seconds of wall time, so a killed
recording holds every message up to its last closed chunk (read it back with
:func:`rotation_control.recording.recover.recover`).
"""
import time
from functools import lru_cache
from pathlib import Path

import yaml
from mcap.writer import CompressionType, Writer
from mcap_ros2._dynamic import serialize_dynamic

from rotation_control.recording.msg_definitions import full_definition

_NEVER = {'sec': 9223372036, 'nsec': 854775807}   # rmw's "infinite" duration, as rosbag2 writes
QOS = {   # role -> (history depth, reliability, durability), the graph's profiles (nodes/qos.py)
    'state': (10, 'reliable', 'volatile'),
    'latched': (1, 'reliable', 'transient_local'),
    'tf': (100, 'reliable', 'volatile'),
    'diagnostics': (10, 'reliable', 'volatile'),
}


def offered_qos_profiles(role):
    """rosbag2's ``offered_qos_profiles`` YAML for a publisher of QoS `role` (see :data:`QOS`)."""
    depth, reliability, durability = QOS[role]
    return yaml.safe_dump([{
        'history': 'keep_last', 'depth': depth, 'reliability': reliability,
        'durability': durability, 'deadline': dict(_NEVER), 'lifespan': dict(_NEVER),
        'liveliness': 'automatic', 'liveliness_lease_duration': dict(_NEVER),
        'avoid_ros_namespace_conventions': False}], sort_keys=False)


@lru_cache(maxsize=None)
def encoder(msg_type):
    """The CDR encoder of `msg_type` ('pkg/msg/Type'): callable(dict of fields) -> bytes."""
    return serialize_dynamic(msg_type, full_definition(msg_type))[msg_type]


class McapRecorder:
    """Writes ROS 2 messages (as dicts, or already CDR-encoded) to an MCAP file.

    Args:
        path: the ``.mcap`` to write (its folder is made).
        chunk_size: bytes of messages per chunk before it is closed and written.
        flush_period: wall seconds after which the open chunk is closed and written anyway.
    """

    def __init__(self, path, chunk_size=256 * 1024, flush_period=0.5):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(self.path, 'wb')
        self._writer = Writer(self._file, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        from rotation_control import __name__ as library
        self._writer.start(profile='ros2', library=f'{library} (rosbag2 mcap layout)')
        self.flush_period = float(flush_period)
        self._last_flush = time.monotonic()
        self._schemas = {}    # msg type -> schema id
        self.channels = {}    # topic -> (channel id, msg type)
        self._sequence = {}
        self.counts = {}      # topic -> messages written
        self.closed = False

    def add_topic(self, topic, msg_type, qos='state'):
        """Register `topic` of `msg_type` ('pkg/msg/Type') with QoS role `qos`; idempotent."""
        if topic in self.channels:
            return self.channels[topic][0]
        if msg_type not in self._schemas:
            text = full_definition(msg_type)
            self._schemas[msg_type] = self._writer.register_schema(
                name=msg_type, encoding='ros2msg', data=text.encode())
        channel = self._writer.register_channel(
            topic=topic, message_encoding='cdr', schema_id=self._schemas[msg_type],
            metadata={'offered_qos_profiles': offered_qos_profiles(qos)})
        self.channels[topic] = (channel, msg_type)
        self._sequence[topic] = 0
        self.counts[topic] = 0
        return channel

    def write(self, topic, message, t_ns, msg_type=None, qos='state'):
        """Write `message` (a dict of the type's fields) on `topic` at log time `t_ns` [ns]."""
        if topic not in self.channels:
            self.add_topic(topic, msg_type, qos)
        self.write_cdr(topic, encoder(self.channels[topic][1])(message), t_ns)

    def write_cdr(self, topic, data, t_ns, publish_ns=None):
        """Write CDR bytes (as a ROS 2 subscription takes them raw) on registered `topic`."""
        channel = self.channels[topic][0]
        self._writer.add_message(channel_id=channel, log_time=int(t_ns),
                                 publish_time=int(t_ns if publish_ns is None else publish_ns),
                                 sequence=self._sequence[topic], data=bytes(data))
        self._sequence[topic] += 1
        self.counts[topic] += 1
        now = time.monotonic()
        if now - self._last_flush >= self.flush_period:
            self.flush()

    def flush(self):
        """Close the open chunk and write it (and everything before it) to the file."""
        self._writer.flush()
        self._last_flush = time.monotonic()

    def close(self):
        """Write the last chunk, the summary and the footer; the file is then complete."""
        if not self.closed:
            self.closed = True
            self._writer.finish()
            self._file.close()
