# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""ROS 2 nodes: thin rclpy adapters over the core (message conversion, timers, parameters).

Every node module has a ``main(args=None)``; :data:`EXECUTABLES` maps the executable names of
``setup.py``'s console scripts (and of ``config/graphs/*.yaml``) to their modules. The helpers
``conversions``, ``commands``, ``stamp_sync`` and ``qos`` import no rclpy node
machinery beyond message classes and are tested without ``rclpy.init``.
"""

EXECUTABLES = {
    'hardware_interface': 'rotation_control.nodes.hardware_interface',
    'state_estimator': 'rotation_control.nodes.state_estimator',
    'contact_supervisor': 'rotation_control.nodes.contact_supervisor',
    'wbc_controller': 'rotation_control.nodes.wbc_controller',
    'behavior_manager': 'rotation_control.nodes.behavior_manager',
    'flight_planner': 'rotation_control.nodes.flight_planner',
    'recorder': 'rotation_control.nodes.recorder',
}


def _stop_quietly_while_starting():
    """In a process the launcher starts (``ROTATION_CONTROL_NODE_PROCESS=1``).

    Until :func:`rotation_control.nodes.node_spin.run_node` installs its handlers, SIGINT, SIGTERM
    and SIGHUP end the process with exit code 0 and no traceback. A graph shut down while a peer is
    still importing (a node failed its configuration) so stops without KeyboardInterrupt tracebacks
    from half-done imports.
    """
    import os
    import signal
    import sys
    if os.environ.get('ROTATION_CONTROL_NODE_PROCESS') != '1':
        return

    def early(signum, frame):
        sys.exit(0)

    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, early)


_stop_quietly_while_starting()
