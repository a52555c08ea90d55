# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The hook that records an in-process run (`rotation-control run --mcap/--view`).

After each tick the :class:`rotation_control.behavior_runner.Runner` has appended to its run log, the
hook turns that tick's log entries (the very arrays the ``.npz`` gets) into ROS 2 messages
(:class:`RunTopics`), encodes each once (CDR) and hands the bytes to every sink: an
:class:`McapRecorder` and/or a :class:`LiveView`. Log time = the tick's simulated time.
"""
from rotation_control.control.supervisor_decisions import from_controller
from rotation_control.recording.mcap_writer import encoder
from rotation_control.recording.run_topics import RunTopics


class RunRecording:
    """Runner ``on_tick`` callable writing a run's topics to `sinks`.

    Args:
        robot: the robot model.
        sinks: objects with ``add_topic(topic, type, qos)``, ``write_cdr(topic, data, t_ns)``,
            ``flush()`` and ``close()``.
        **topic_options: for :class:`RunTopics` (frames, publish_tf, publish_description).
    """

    def __init__(self, robot, sinks, **topic_options):
        self.topics = RunTopics(robot, **topic_options)
        self.sinks = list(sinks)
        self.types = self.topics.topics()
        for sink in self.sinks:
            for topic, (msg_type, qos) in self.types.items():
                sink.add_topic(topic, msg_type, qos)
        self.started = False

    def __call__(self, runner, state):
        """Write the runner's last tick as messages."""
        values = {key: series[-1] for key, series in runner.recorder.series.items()}
        t_ns = int(round(float(values['t']) * 1e9))
        messages = [] if self.started else self.topics.start(t_ns, runner.meta.get('behavior'))
        self.started = True
        controller = getattr(runner.behavior, 'controller', None)
        decisions = from_controller(controller) if controller is not None else None
        messages += self.topics.tick(values['t'], values, getattr(runner.behavior, 'last', None),
                                     decisions)
        for topic, message in messages:
            data = encoder(self.types[topic][0])(message)
            for sink in self.sinks:
                sink.write_cdr(topic, data, t_ns)

    def close(self):
        """Flush and close every sink (an MCAP file is then complete)."""
        for sink in self.sinks:
            sink.close()
