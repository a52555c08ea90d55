# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The colcon path.

``colcon build`` of this package in a fresh workspace, then the installed entry points
(``lib/rotation_control/*``) run from the install space with the data in
``share/rotation_control``, not from the source tree.

colcon-common-extensions and colcon-ros come from PyPI (the test extras). The workspace gets a
copy of the tracked files plus a graph file that exists only there, and the source copy is
removed after the build: what runs afterwards can only come from the install space.
"""
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from support.recording import read_all, stamp_ns
from support.graph import ros_env, next_domain, wait_for

REPO = Path(__file__).resolve().parents[1]
NODES = ['hardware_interface', 'state_estimator', 'contact_supervisor', 'wbc_controller',
         'behavior_manager']


def _tracked_files():
    out = subprocess.run(['git', 'ls-files', '-z'], cwd=REPO, capture_output=True, check=True)
    return [p for p in out.stdout.decode().split('\0') if p and (REPO / p).is_file()]


@pytest.fixture(scope='module')
def install(tmp_path_factory):
    if shutil.which('colcon') is None and not (Path(sys.executable).parent / 'colcon').exists():
        pytest.fail('colcon is not installed (pip install -e .[test] installs '
                    'colcon-common-extensions and colcon-ros)')
    ws = tmp_path_factory.mktemp('ws')
    src = ws / 'src' / 'rotation_control'
    for rel in _tracked_files():
        (src / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / rel, src / rel)
    graph = yaml.safe_load((src / 'config/graphs/sim_roll.yaml').read_text())
    graph['description'] = 'sim_roll, installed by the colcon test only'
    (src / 'config/graphs/colcon_only.yaml').write_text(yaml.safe_dump(graph))
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    env.pop('ROTATION_CONTROL_SHARE', None)
    build = subprocess.run(['colcon', 'build', '--packages-select', 'rotation_control',
                            '--event-handlers', 'console_direct-'], cwd=ws, env=env,
                           capture_output=True, text=True, timeout=900)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    shutil.rmtree(ws / 'src')   # nothing of the workspace's source is left to run from
    dump = subprocess.run(['bash', '-c', f'source {ws}/install/setup.bash && env -0'], env=env,
                          capture_output=True, check=True)
    installed_env = dict(item.split('=', 1) for item in dump.stdout.decode().split('\0') if '=' in item)
    installed_env.pop('ROTATION_CONTROL_SHARE', None)
    return ws / 'install' / 'rotation_control', installed_env


def run_installed(prefix, env, *argv, timeout=600, cwd=None):
    return subprocess.run([str(prefix / 'lib' / 'rotation_control' / argv[0]), *argv[1:]],
                          env=env, capture_output=True, text=True, timeout=timeout, cwd=cwd)


def test_colcon_installs_entry_points_and_data(install):
    prefix, env = install
    lib = prefix / 'lib' / 'rotation_control'
    from rotation_control.nodes import EXECUTABLES
    for name in [*EXECUTABLES, 'rotation_control_nodes', 'rotation-control']:
        assert (lib / name).is_file() and os.access(lib / name, os.X_OK), name
    share = prefix / 'share' / 'rotation_control'
    for rel in ('package.xml', 'urdf/humanoid.urdf', 'config/humanoid.yaml',
                'config/graphs/sim_roll.yaml', 'config/graphs/colcon_only.yaml',
                'config/foxglove/rotation_control.json', 'launch/sim_roll.launch.py'):
        assert (share / rel).is_file(), rel
    assert (prefix / 'share/ament_index/resource_index/packages/rotation_control').is_file()
    probe = subprocess.run([sys.executable, '-c', 'import rotation_control, rotation_control.resources as r; '
                            'print(rotation_control.__file__); print(r.share_dir())'],
                           env=env, capture_output=True, text=True, check=True, cwd=prefix)
    module, found = probe.stdout.split()
    assert Path(module).is_relative_to(prefix) and Path(found) == share


def test_installed_cli_runs_hold(install, tmp_path):
    prefix, env = install
    log, mcap = tmp_path / 'hold.npz', tmp_path / 'hold.mcap'
    done = run_installed(prefix, dict(env, MUJOCO_GL='egl'), 'rotation-control', 'run', 'hold',
                         '--duration', '2', '--log', str(log), '--mcap', str(mcap), cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    with np.load(log) as f:
        assert len(f['t']) == 120   # 2 s at 60 Hz
    messages, _ = read_all(mcap)
    assert len(messages['/joint_states']) == 120
    shown = run_installed(prefix, env, 'rotation-control', 'launch', '--show-args', 'colcon_only')
    assert shown.returncode == 0 and 'record' in shown.stdout, shown.stderr


def test_installed_composed_graph_and_recorder(install, tmp_path):
    """The whole sim_roll graph in the installed ``rotation_control_nodes``.

    Recorded by the installed ``recorder``, with the graph file only the install space has.
    """
    prefix, env = install
    env = dict(env, **{k: v for k, v in ros_env(next_domain()).items()
                       if k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE', 'MUJOCO_GL',
                                'PYTHONUNBUFFERED')})
    make_params = ('import sys, yaml; from rotation_control.launch_graph import Graph; '
                   'specs = Graph.load("colcon_only").resolve({"composed": "true", '
                   '"record": sys.argv[1]}); '
                   'docs = {s.name: s.params_document() for s in specs}; '
                   '[open(sys.argv[2] + "/" + n + ".yaml", "w").write(yaml.safe_dump(d)) '
                   'for n, d in docs.items()]; print(" ".join(docs))')
    mcap = tmp_path / 'composed.mcap'
    made = subprocess.run([sys.executable, '-c', make_params, str(mcap), str(tmp_path)], env=env,
                          capture_output=True, text=True, cwd=tmp_path)   # not the source tree
    assert made.stdout.split() == ['control', 'recorder'], made.stderr[-2000:]
    lib = prefix / 'lib' / 'rotation_control'
    logs = {n: open(tmp_path / f'{n}.log', 'w') for n in ('control', 'recorder')}
    procs = [subprocess.Popen([str(lib / 'recorder'), '--ros-args', '--params-file',
                               str(tmp_path / 'recorder.yaml')], env=env, cwd=tmp_path,
                              stdout=logs['recorder'], stderr=subprocess.STDOUT),
             subprocess.Popen([str(lib / 'rotation_control_nodes'), *NODES, '--ros-args',
                               '--params-file', str(tmp_path / 'control.yaml')], env=env,
                              cwd=tmp_path, stdout=logs['control'], stderr=subprocess.STDOUT)]
    try:
        def ticks():
            from rotation_control.recording.recover import read_records
            if not mcap.exists():
                return False
            msgs = read_records(mcap)[3]
            return len({m.log_time for m in msgs}) > 120
        wait_for(ticks, 240, period=1.0, what='2 s of the composed graph in the recording')
        assert all(p.poll() is None for p in procs), [p.poll() for p in procs]
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGINT)
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        for f in logs.values():
            f.close()
    assert procs[0].returncode == 0, (tmp_path / 'recorder.log').read_text()[-2000:]
    messages, _ = read_all(mcap)
    stamps = np.array([stamp_ns(m) for _, m in messages['/joint_states']])
    assert len(stamps) > 120 and np.all(np.diff(stamps) > 0)
    assert messages['/robot_description'][0][1].data.startswith('<?xml')
