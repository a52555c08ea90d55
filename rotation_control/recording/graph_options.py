# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""``record:=PATH.mcap`` and ``view:=true`` on every graph.

The arguments and the recorder process that :class:`rotation_control.launch_graph.Graph` adds to
each graph file's own.

Declared here once instead of in each ``config/graphs/*.yaml``, so a new graph has them too.
A graph file may declare an argument of the same name itself; then its own stays.
"""
from rotation_control.errors import ConfigError
from rotation_control.recording.live_view import DEFAULT_HOST, DEFAULT_PORT

ARGUMENTS = {
    'record': {'default': '', 'description': "MCAP file to record the graph's topics to "
                                             "('' = none; rosbag2 layout, docs/recording.md)"},
    'view': {'default': False, 'description': 'serve the topics live to Foxglove (WebSocket)'},
    'view_host': {'default': DEFAULT_HOST, 'description': 'live view address (loopback)'},
    'view_port': {'default': DEFAULT_PORT, 'description': 'live view TCP port'},
}


def add_arguments(graph):
    """Add :data:`ARGUMENTS` to `graph.arguments` where the graph file has no such argument."""
    for name, spec in ARGUMENTS.items():
        graph.arguments.setdefault(name, dict(spec))


def _on(value):
    return value if isinstance(value, bool) else str(value).lower() in ('true', '1', 'yes')


def processes(graph, values, specs=()):
    """The recorder's ProcessSpec when `values` ask to record or view, else [].

    The hardware_interface of `specs` (the graph's own processes) then waits for its subscription.
    """
    from rotation_control.launch_graph import ProcessSpec
    record, view = str(values.get('record') or ''), _on(values.get('view', False))
    if not record and not view:
        return []
    if record and not record.endswith('.mcap'):
        raise ConfigError(f"{graph.path}: record:={record}: the recording's name must end in "
                          ".mcap (e.g. record:=output/sim_roll.mcap), or record:='' for none")
    params = {'use_sim_time': True, 'mcap_path': record, 'view': view,
              'view_host': str(values.get('view_host', DEFAULT_HOST)),
              'view_port': int(values.get('view_port', DEFAULT_PORT))}
    if 'robot' in values:
        params['robot'] = values['robot']
    for spec in specs:   # the simulator's first tick waits for the recorder: no tick is lost
        if 'hardware_interface' in spec.parameters:
            spec.parameters['hardware_interface'].setdefault('start_after', 'recorder')
    return [ProcessSpec(name='recorder', executable='recorder', nodes=['recorder'],
                        parameters={'recorder': params})]
