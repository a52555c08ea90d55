# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A minimal Foxglove WebSocket client for the live-view tests (no tests here).

Speaks the protocol as Foxglove does (ws-protocol: JSON ``serverInfo`` and ``advertise``, a
``subscribe`` op, binary MessageData frames: opcode 1, uint32 subscription id, uint64 log time,
payload), and decodes a payload with rosbags from the schema text the server advertised, so the
decoding shares nothing with the server's side.
"""
import json
import socket
import struct
import time

SUBPROTOCOLS = ['foxglove.sdk.v1', 'foxglove.websocket.v1']


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def connect(port, timeout):
    """A connected client, retried until the server listens or `timeout` [s] passes."""
    from websockets.sync.client import connect as ws_connect
    deadline = time.monotonic() + timeout
    while True:
        try:
            return ws_connect(f'ws://127.0.0.1:{port}', subprotocols=SUBPROTOCOLS,
                              open_timeout=5, max_size=None)
        except (OSError, TimeoutError) as exc:
            if time.monotonic() > deadline:
                raise AssertionError(f'no live view on port {port}: {exc}') from exc
            time.sleep(0.5)


def receive_topic(port, topic, timeout, want=1):
    """`want` messages of `topic` from the live view on `port`.

    Returns (advertised channels {topic: channel}, [(log time ns, decoded message)]).
    """
    from rosbags.typesys import Stores, get_typestore, get_types_from_msg
    deadline = time.monotonic() + timeout
    channels, messages, sub_id = {}, [], 7
    typestore = None
    with connect(port, timeout) as ws:
        while time.monotonic() < deadline and len(messages) < want:
            try:
                frame = ws.recv(timeout=max(0.1, deadline - time.monotonic()))
            except TimeoutError:
                break
            if isinstance(frame, str):
                op = json.loads(frame)
                if op.get('op') == 'advertise':
                    for ch in op['channels']:
                        channels[ch['topic']] = ch
                    if topic in channels and typestore is None:
                        ch = channels[topic]
                        assert ch['encoding'] == 'cdr' and ch['schemaEncoding'] == 'ros2msg', ch
                        typestore = get_typestore(Stores.EMPTY)
                        typestore.register(_types(ch['schemaName'], ch['schema'],
                                                  get_types_from_msg))
                        ws.send(json.dumps({'op': 'subscribe', 'subscriptions': [
                            {'id': sub_id, 'channelId': ch['id']}]}))
                continue
            if frame[0] == 1:
                sid, t_ns = struct.unpack_from('<IQ', frame, 1)
                if sid == sub_id:
                    msg = typestore.deserialize_cdr(bytes(frame[13:]), channels[topic]['schemaName'])
                    messages.append((t_ns, msg))
    return channels, messages


def _types(name, text, get_types_from_msg):
    """rosbags types of a ros2msg schema: the top type and each ``MSG:`` section."""
    types = {}
    sections = text.split('=' * 80 + '\n')
    types.update(get_types_from_msg(sections[0], name))
    for section in sections[1:]:
        first, _, body = section.partition('\n')
        assert first.startswith('MSG: '), first
        types.update(get_types_from_msg(body, first[5:].strip()))
    return types
