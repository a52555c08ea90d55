# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control run` options for recording (``--mcap``) and viewing (``--view``) a run.

Kept out of ``cli/run.py`` (which only adds the options and attaches the hook), so the
recording's logic lives in one place.
"""
import time
from pathlib import Path

from rotation_control.errors import ConfigError
from rotation_control.recording.live_view import DEFAULT_HOST, DEFAULT_PORT


def add_arguments(parser):
    """Add ``--mcap``, ``--view``, ``--view-host``, ``--view-port``, ``--no-tf``."""
    group = parser.add_argument_group('recording and live view (docs/recording.md)')
    group.add_argument('--mcap', type=Path, default=None, metavar='PATH.mcap',
                       help='also record the run as ROS 2 messages in an MCAP file (rosbag2 layout)')
    group.add_argument('--view', action='store_true',
                       help='serve the run live to Foxglove over WebSocket (paced to real time)')
    group.add_argument('--view-host', default=DEFAULT_HOST, help='live view address (loopback)')
    group.add_argument('--view-port', type=int, default=DEFAULT_PORT, help='live view TCP port')
    group.add_argument('--no-tf', action='store_true',
                       help='leave /tf, /tf_static and /robot_description out (a robot_state_publisher '
                            'of your own provides them)')


def check(args):
    """Refuse bad recording options before any work (one paragraph, exit code 2)."""
    path = getattr(args, 'mcap', None)
    if path is not None:
        if path.suffix != '.mcap':
            raise ConfigError(f"--mcap {path}: the recording's name must end in .mcap "
                              "(e.g. --mcap output/run.mcap)")
        if path.exists() and path.is_dir():
            raise ConfigError(f'--mcap {path}: is a folder; give a file name ending in .mcap')
    port = getattr(args, 'view_port', DEFAULT_PORT)
    if not 0 <= int(port) <= 65535:
        raise ConfigError(f'--view-port {port}: a TCP port is 0..65535 (0 picks a free one)')


class _Pace:
    """Runner hook that keeps simulated time from running ahead of wall time (live viewing)."""

    def __init__(self):
        self.t0 = None

    def __call__(self, runner, state):
        if self.t0 is None:
            self.t0 = time.monotonic() - state.t
        ahead = state.t - (time.monotonic() - self.t0)
        if ahead > 0:
            time.sleep(ahead)


def attach(args, robot, runner):
    """Attach the recording/view hook `args` ask for to `runner`; returns it (or None).

    Call ``close()`` on the result after the run, also when it failed: the MCAP file then gets
    its summary (a killed run's file is still readable up to its last chunk).
    """
    check(args)
    sinks = []
    if getattr(args, 'mcap', None) is not None:
        from rotation_control.recording.mcap_writer import McapRecorder
        sinks.append(McapRecorder(args.mcap))
    if getattr(args, 'view', False):
        from rotation_control.recording.live_view import LiveView
        view = LiveView(args.view_host, args.view_port)
        print(f'live view: ws://{view.host}:{view.port} (Foxglove: Open connection, '
              'Foxglove WebSocket)', flush=True)
        sinks.append(view)
    if not sinks:
        return None
    from rotation_control.recording.run_recording import RunRecording
    no_tf = getattr(args, 'no_tf', False)
    recording = RunRecording(robot, sinks, publish_tf=not no_tf, publish_description=not no_tf)
    runner.on_tick.append(recording)
    if getattr(args, 'view', False):
        runner.on_tick.append(_Pace())
    return recording
