# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A live view over the Foxglove WebSocket protocol (``foxglove-sdk``), on localhost by default.

Foxglove (the app, or its web version pointed at ``ws://127.0.0.1:8765``) connects, sees one
channel per topic (schema ``pkg/msg/Type`` in ``ros2msg`` with the complete definition, message
encoding ``cdr``: the same bytes an MCAP recording holds) and subscribes to what its panels show.
A latched topic (``/robot_description``, ``/tf_static``, the terrain) is sent again whenever a
client subscribes to it, as a transient-local publisher serves a late subscriber.
"""
import threading

from rotation_control.errors import ConfigError
from rotation_control.recording.msg_definitions import full_definition

DEFAULT_HOST, DEFAULT_PORT = '127.0.0.1', 8765   # loopback only; Foxglove's usual port


class LiveView:
    """A Foxglove WebSocket server with one channel per topic.

    Args:
        host: address to listen on (loopback by default; another address exposes the view).
        port: TCP port (0 picks a free one; see :attr:`port`).
        name: the server name clients show.
    """

    def __init__(self, host=DEFAULT_HOST, port=DEFAULT_PORT, name='rotation_control'):
        import foxglove
        from foxglove.websocket import Capability
        self._foxglove = foxglove
        self.context = foxglove.Context()
        self.channels = {}     # topic -> (channel, qos role)
        self._latched = {}     # topic -> (last data, log time)
        self._resend = set()
        self._time = None
        self._lock = threading.Lock()
        view = self

        class Listener:
            def on_subscribe(self, client, channel):
                with view._lock:
                    if channel.topic in view._latched:
                        view._resend.add(channel.topic)

        try:
            self.server = foxglove.start_server(name=name, host=host, port=int(port),
                                                context=self.context, server_listener=Listener(),
                                                capabilities=[Capability.Time])
        except Exception as exc:   # the port is taken, or the address is not local
            raise ConfigError(f'live view: cannot listen on {host}:{port} ({exc}); pick another '
                              'port (view_port:=N, --view-port N) or stop what holds it') from exc
        self.host, self.port = host, self.server.port

    def add_topic(self, topic, msg_type, qos='state'):
        """Advertise `topic` of `msg_type` ('pkg/msg/Type')."""
        if topic in self.channels:
            return
        schema = self._foxglove.Schema(name=msg_type, encoding='ros2msg',
                                       data=full_definition(msg_type).encode())
        channel = self._foxglove.Channel(topic, schema=schema, message_encoding='cdr',
                                         context=self.context)
        self.channels[topic] = (channel, qos)

    def write_cdr(self, topic, data, t_ns, publish_ns=None):
        """Send CDR bytes on `topic` to the subscribed clients; keep a latched topic's last."""
        channel, qos = self.channels[topic]
        data = bytes(data)
        with self._lock:
            if qos == 'latched':
                self._latched[topic] = (data, int(t_ns))
            resend, self._resend = self._resend, set()
        for name in resend:
            old, old_t = self._latched[name]
            self.channels[name][0].log(old, log_time=old_t)
        channel.log(data, log_time=int(t_ns))
        if t_ns != self._time:   # the clients' clock: the simulated time, once per tick
            self._time = t_ns
            self.server.broadcast_time(int(t_ns))

    def flush(self):
        """Nothing buffered (for the sink interface)."""

    def close(self):
        """Stop the server."""
        self.server.stop()
