# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control launch GRAPH [name:=value ...]`: start a node graph of config/graphs/.

The processes, parameters and remappings are those ``ros2 launch rotation_control
GRAPH.launch.py`` starts (both read ``config/graphs/GRAPH.yaml``). Ctrl-C (SIGINT) shuts every
process down cleanly; the exit code is non-zero if a process died on its own or exited uncleanly.
"""


def register(sub):
    """Add the `launch` subcommand."""
    parser = sub.add_parser('launch', help='start a node graph (config/graphs/GRAPH.yaml)')
    parser.add_argument('graph', help='graph name under config/graphs/, or a path')
    parser.add_argument('assignments', nargs='*', metavar='name:=value',
                        help='launch arguments, as with ros2 launch')
    parser.add_argument('--show-args', action='store_true',
                        help="print the graph's arguments and exit")
    parser.add_argument('--dry-run', action='store_true',
                        help='print the command line of every process and exit')
    parser.set_defaults(func=main)


def parse_assignments(items):
    """{name: value} from ``name:=value`` strings."""
    from rotation_control.errors import ConfigError
    out = {}
    for item in items:
        if ':=' not in item:
            raise ConfigError(f"launch argument '{item}' is not of the form name:=value")
        name, value = item.split(':=', 1)
        out[name] = value
    return out


def main(args):
    """Run the graph until interrupted; return the launcher's exit code."""
    from rotation_control.graph_launcher import Launcher
    from rotation_control.launch_graph import Graph, command_line
    graph = Graph.load(args.graph)
    if args.show_args:
        for name, arg in graph.arguments.items():
            print(f"{name} (default {arg.get('default')!r}): {arg.get('description', '')}")
        return 0
    specs = graph.resolve(parse_assignments(args.assignments))
    launcher = Launcher(specs)
    if args.dry_run:
        for spec in specs:
            argv = command_line(spec, f'<{spec.name}.yaml>')
            print(f"{spec.name}: {' '.join(argv) if argv else '(skipped: not installed)'}")
            print(f'  parameters: {spec.params_document()}')
        launcher.tmp.cleanup()
        return 0
    return launcher.run()
