# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Graph files of config/graphs, the launcher's view of them and the .launch.py files."""
import ast
import os
import py_compile
import sys
import time
import types
from pathlib import Path

import pytest
import yaml

from rotation_control.errors import ConfigError
from rotation_control.launch_graph import Graph, command_line
from rotation_control.nodes import EXECUTABLES
from rotation_control.realtime_priority import fifo_permitted

ROOT = Path(__file__).resolve().parents[1]
GRAPHS = sorted(p.stem for p in (ROOT / 'config' / 'graphs').glob('*.yaml'))


def test_each_graph_has_its_launch_file():
    """Every graph file has launch/<name>.launch.py and the other way round."""
    launch_files = sorted(p.name[:-len('.launch.py')]
                          for p in (ROOT / 'launch').glob('*.launch.py'))
    assert GRAPHS == launch_files == ['servo_bringup', 'sim_roll']


@pytest.mark.parametrize('name', GRAPHS)
def test_launch_file_compiles_and_reads_its_graph(name):
    """The launch file compiles, defines generate_launch_description and names its own graph."""
    path = ROOT / 'launch' / f'{name}.launch.py'
    py_compile.compile(str(path), doraise=True)
    tree = ast.parse(path.read_text())
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    assert 'generate_launch_description' in functions
    graph = [n.value.value for n in tree.body if isinstance(n, ast.Assign)
             and n.targets[0].id == 'GRAPH']
    assert graph == [name]


@pytest.mark.parametrize('name', GRAPHS)
def test_graph_resolves_to_known_executables(name):
    """Every rotation_control process names an executable of ours; parameters are typed."""
    specs = Graph.load(name).resolve()
    for spec in specs:
        if spec.package == 'rotation_control':
            assert spec.executable in EXECUTABLES or spec.executable == 'rotation_control_nodes'
            assert command_line(spec, '/tmp/p.yaml')[-2:] == ['--params-file', '/tmp/p.yaml']
    hw = next(s for s in specs if s.name == 'hardware_interface')
    params = hw.parameters['hardware_interface']
    assert isinstance(params['control_rate'], float) and isinstance(params['autostart'], bool)


def test_arguments_substitute_with_yaml_types_and_conditions():
    """name:=value arguments reach every node; `composed` runs the graph in one process."""
    graph = Graph.load('sim_roll')
    specs = {s.name: s for s in graph.resolve({'behavior': 'forward_roll', 'control_rate': '120'})}
    assert specs['wbc_controller'].parameters['wbc_controller']['behavior'] == 'forward_roll'
    assert specs['hardware_interface'].parameters['hardware_interface']['control_rate'] == 120
    assert specs['wbc_controller'].respawn
    composed = {s.name: s for s in graph.resolve({'composed': 'true'})}
    assert set(composed) == {'control'}
    assert composed['control'].nodes == ['hardware_interface', 'state_estimator',
                                         'contact_supervisor', 'wbc_controller', 'behavior_manager']
    assert set(composed['control'].params_document()) == set(composed['control'].nodes)


def test_flight_planner_is_started_only_when_asked():
    """sim_roll runs the flight planner with flight_planner:=true, on sim time.

    At the control rate; by default it is not started.
    """
    graph = Graph.load('sim_roll')
    assert 'flight_planner' not in {s.name for s in graph.resolve()}
    specs = {s.name: s for s in graph.resolve({'flight_planner': 'true', 'control_rate': '120'})}
    params = specs['flight_planner'].parameters['flight_planner']
    assert specs['flight_planner'].executable == 'flight_planner'
    assert params == {'use_sim_time': True, 'robot': 'humanoid', 'behavior': 'back_flip',
                      'planner_config': 'flight_planner.yaml', 'solver': '', 'rate': 120.0}


def test_every_executable_is_a_console_script():
    """setup.py installs each node executable (ros2 run / ros2 launch find them in lib/)."""
    tree = ast.parse((ROOT / 'setup.py').read_text())
    scripts = next(n for n in ast.walk(tree) if isinstance(n, ast.Dict)
                   and any(isinstance(k, ast.Constant) and k.value == 'console_scripts'
                           for k in n.keys))
    entries = ast.literal_eval(scripts.values[0])
    declared = dict(e.replace(' ', '').split('=') for e in entries)
    for name, module in EXECUTABLES.items():
        assert declared.get(name) == f'{module}:main'


def test_unknown_argument_lists_the_valid_ones():
    """A misspelt argument is an error naming the arguments there are."""
    with pytest.raises(ConfigError, match='behavior'):
        Graph.load('sim_roll').resolve({'behaviour': 'hold'})


def test_bad_process_entry_is_a_config_error(tmp_path):
    """A process without an executable, or with an unknown key, is refused with the keys."""
    path = tmp_path / 'g.yaml'
    path.write_text(yaml.safe_dump({'processes': [{'name': 'x', 'respwan': True}]}))
    with pytest.raises(ConfigError, match='executable'):
        Graph.load(str(path))


@pytest.mark.parametrize('priority', ['high', 100, -1, True])
def test_a_realtime_priority_outside_0_to_99_is_a_config_error(tmp_path, priority):
    """A process's realtime_priority must be an integer 0..99; the message says so."""
    path = tmp_path / 'g.yaml'
    path.write_text(yaml.safe_dump({'processes': [
        {'name': 'x', 'executable': 'hardware_interface', 'realtime_priority': priority}]}))
    with pytest.raises(ConfigError, match=r'realtime_priority .* 0\.\.99'):
        Graph.load(str(path)).resolve()


def test_the_bring_up_runs_its_tick_path_at_the_argument_priority():
    """servo_bringup: the hardware and control processes at realtime_priority, the rest not."""
    for overrides, expected in (({}, 50), ({'realtime_priority': '0'}, 0),
                                ({'realtime_priority': '20', 'composed': 'false'}, 20)):
        specs = {s.name: s.realtime_priority
                 for s in Graph.load('servo_bringup').resolve(overrides)}
        assert specs.pop('behavior_manager') == 0
        assert set(specs.values()) == {expected}, (overrides, specs)


def test_a_realtime_process_runs_every_thread_under_sched_fifo():
    """A realtime_priority process promotes every thread to SCHED_FIFO once it has started.

    The launcher passes the priority in the environment; the process (here the promotion that
    run_node makes before it spins) moves every thread it has, and a thread made later inherits
    it. Where SCHED_FIFO is not permitted everything stays at normal priority and the process says
    why.
    """
    from rotation_control.graph_launcher import Launcher
    from rotation_control.launch_graph import ProcessSpec
    spec = ProcessSpec(name='rt', executable='hardware_interface', realtime_priority=7)
    code = ('import os, threading, time\n'
            'from rotation_control.realtime_priority import promote_from_environment\n'
            'def show(who):\n'
            '    print(who, os.sched_getscheduler(0), os.sched_getparam(0).sched_priority)\n'
            'done = threading.Event()\n'
            'early = threading.Thread(target=lambda: (done.wait(), show("early")))\n'
            'early.start()\n'
            'show("before")\n'
            'print("promoted", *promote_from_environment())\n'
            'show("main"); done.set(); early.join()\n'
            't = threading.Thread(target=show, args=("later",)); t.start(); t.join()\n')
    lines = []

    class Sink:
        def write(self, text):
            lines.append(text.strip())

        def flush(self):
            pass

    launcher = Launcher([spec], log=lambda line: None, output=Sink())
    launcher._spawn(spec, [sys.executable, '-c', code])
    assert launcher.procs['rt'].wait(timeout=60) == 0
    launcher.stop()
    deadline = time.monotonic() + 5
    while len(lines) < 5 and time.monotonic() < deadline:
        time.sleep(0.05)
    shown = {line.split()[1]: line.split()[2:] for line in lines if len(line.split()) == 4}
    assert shown['before'] == [str(os.SCHED_OTHER), '0']   # the start-up at normal priority
    if fifo_permitted(7):
        assert '[rt] promoted 7' in lines
        for who in ('main', 'early', 'later'):
            assert shown[who] == [str(os.SCHED_FIFO), '7'], (who, lines)
    else:
        assert any(line.startswith('[rt] promoted 7 cannot run at SCHED_FIFO') for line in lines)
        for who in ('main', 'early', 'later'):
            assert shown[who] == [str(os.SCHED_OTHER), '0'], (who, lines)


class _Recorder:
    """Stand-in for a launch action class: records its constructor arguments."""

    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


def _fake_launch_api(monkeypatch):
    """Minimal `launch` and `launch_ros` modules that record what the builder creates."""
    launch = types.ModuleType('launch')
    actions = types.ModuleType('launch.actions')
    launch_ros = types.ModuleType('launch_ros')
    ros_actions = types.ModuleType('launch_ros.actions')
    for name in ('DeclareLaunchArgument', 'OpaqueFunction', 'Shutdown'):
        setattr(actions, name, type(name, (_Recorder,), {}))
    for name in ('Node', 'LifecycleNode'):
        setattr(ros_actions, name, type(name, (_Recorder,), {}))
    launch.LaunchDescription = type('LaunchDescription', (_Recorder,), {})
    launch.actions, launch_ros.actions = actions, ros_actions
    for mod in (launch, actions, launch_ros, ros_actions):
        monkeypatch.setitem(sys.modules, mod.__name__, mod)


@pytest.mark.parametrize('name, overrides', [(g, {}) for g in GRAPHS]
                         + [('sim_roll', {'flight_planner': 'true'})])
def test_launch_description_starts_what_the_launcher_starts(name, overrides, monkeypatch):
    """The ros2 launch builder matches `rotation-control launch`.

    It declares every argument and makes one Node per process with the same parameters the
    `rotation-control launch` command writes (also with an argument given, as launch passes it: a
    string).
    """
    _fake_launch_api(monkeypatch)
    from rotation_control.launch_graph import launch_description
    graph = Graph.load(name)
    description = launch_description(name)
    entities = description.args[0]
    declared = [e.args[0] for e in entities if type(e).__name__ == 'DeclareLaunchArgument']
    assert declared == list(graph.arguments)
    opaque = entities[-1]
    configurations = {k: str(v.get('default')).lower() if isinstance(v.get('default'), bool)
                      else str(v.get('default')) for k, v in graph.arguments.items()}
    context = types.SimpleNamespace(launch_configurations={**configurations, **overrides})
    nodes = opaque.kwargs['function'](context)
    expected = [s for s in graph.resolve(overrides) if s.package == 'rotation_control']
    if overrides:
        assert 'flight_planner' in [n.kwargs['executable'] for n in nodes]
    assert [n.kwargs['executable'] for n in nodes] == [s.executable for s in expected]
    for node, spec in zip(nodes, expected):
        with open(node.kwargs['parameters'][0]) as f:
            assert yaml.safe_load(f) == spec.params_document()
        assert (type(node).__name__ == 'LifecycleNode') == spec.lifecycle
        assert node.kwargs['respawn'] == spec.respawn
        assert ('on_exit' in node.kwargs) != spec.respawn
        priority = spec.realtime_priority
        assert node.kwargs.get('additional_env') == (
            {'ROTATION_CONTROL_REALTIME_PRIORITY': str(priority)} if priority else None)


def test_cli_dry_run_prints_every_process(capsys):
    """`rotation-control launch --dry-run sim_roll` lists the processes with their parameters."""
    from rotation_control.cli import main
    assert main(['launch', '--dry-run', 'sim_roll', 'behavior:=stand']) == 0
    out = capsys.readouterr().out
    for name in ('hardware_interface', 'state_estimator', 'contact_supervisor', 'wbc_controller'):
        assert f'{name}: ' in out
    assert "'behavior': 'stand'" in out


def test_a_process_of_another_package_is_skipped_only_when_optional():
    """A process from a package that is not installed.

    Started nowhere when `optional`, a ConfigError naming the package otherwise.
    """
    from rotation_control.launch_graph import ProcessSpec, executable_command
    spec = ProcessSpec(name='viewer', package='no_such_ros_package', executable='viewer')
    with pytest.raises(ConfigError, match='no_such_ros_package'):
        executable_command(spec)
    spec.optional = True
    assert executable_command(spec) is None
