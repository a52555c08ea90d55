# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation_control_nodes NODE...`: several of the graph's nodes in one process.

Composition as in ros2/examples' ``composed.py``: the nodes are the same classes, spun together
(:func:`rotation_control.nodes.node_spin.run_node`), so a tick crosses no process boundary: in
sim_roll with ``composed:=true`` the hardware (simulator), estimator, supervisor, controller
and behavior manager share one process, and a lockstep tick is a chain of callbacks in one
thread. A message on a per-tick topic that only these nodes subscribe to is handed over
in-process (:class:`rotation_control.nodes.node_spin.IntraProcess`); with a subscriber
elsewhere it goes through DDS as between processes. ``hardware_interface`` is configured and
activated on start (its ``autostart``). Parameters come from the usual ``--ros-args`` (a params
file with one section per node name).
"""
import sys

COMPOSABLE = {
    'hardware_interface': 'rotation_control.nodes.hardware_interface:HardwareInterface',
    'state_estimator': 'rotation_control.nodes.state_estimator:StateEstimator',
    'contact_supervisor': 'rotation_control.nodes.contact_supervisor:ContactSupervisorNode',
    'wbc_controller': 'rotation_control.nodes.wbc_controller:WbcControllerNode',
    'behavior_manager': 'rotation_control.nodes.behavior_manager:BehaviorManager',
}


def node_classes(names):
    """The node classes named, in order; unknown names list the valid ones."""
    import importlib

    from rotation_control.errors import unknown_choice
    classes = []
    for name in names:
        if name not in COMPOSABLE:
            raise unknown_choice('composable node', name, COMPOSABLE)
        module, cls = COMPOSABLE[name].split(':')
        classes.append(getattr(importlib.import_module(module), cls))
    return classes


def main(args=None):
    """Entry point of ``rotation_control_nodes``: node names before ``--ros-args``."""
    from rotation_control.nodes.node_spin import run_node
    argv = list(sys.argv if args is None else args)
    cut = argv.index('--ros-args') if '--ros-args' in argv else len(argv)
    names = argv[1:cut]
    if not names:
        print(f"usage: rotation_control_nodes NODE... [--ros-args ...]; nodes: "
              f"{', '.join(COMPOSABLE)}", file=sys.stderr)
        sys.exit(2)
    after_create = None
    if 'hardware_interface' in names:  # first: it is the node autostart configures
        names = ['hardware_interface'] + [n for n in names if n != 'hardware_interface']
        from rotation_control.nodes.hardware_interface import _autostart as after_create
    sys.exit(run_node(node_classes(names), argv, after_create=after_create,
                      subscriptions_first=True))


if __name__ == '__main__':
    main()
