# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The `rotation-control` command: run logs, the demo's outputs, and bad input (exit 2, no traceback)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from rotation_control.runlog import REQUIRED, load_run


def cli(*args, cwd=None):
    env = dict(os.environ, MUJOCO_GL='egl')
    return subprocess.run([sys.executable, '-m', 'rotation_control.cli', *map(str, args)],
                          capture_output=True, text=True, env=env, cwd=cwd, timeout=300)


def test_run_writes_a_complete_log(tmp_path, robot):
    """`run hold` writes every field with the documented shapes and pinocchio conventions."""
    log_path = tmp_path / 'run.npz'
    result = cli('run', 'hold', '--sim', 'mujoco', '--duration', 1, '--log', log_path,
                 '--seed', 3)
    assert result.returncode == 0, result.stderr
    log = load_run(log_path)
    assert set(REQUIRED) <= set(log)
    n, k = len(log['t']), len(log['contact_names'])
    assert n == 60
    assert log['q'].shape == (n, robot.nq) and log['v'].shape == (n, robot.nv)
    assert log['tau'].shape == (n, robot.nv - 6)
    assert log['contact_forces'].shape == (n, k, 3)
    assert list(log['joint_names']) == list(robot.joint_names)
    assert str(log['urdf']) == robot.urdf_text
    np.testing.assert_allclose(np.linalg.norm(log['q'][:, 3:7], axis=1), 1.0)
    meta = log['meta']
    assert meta['behavior'] == 'hold' and meta['sim'] == 'mujoco' and meta['seed'] == 3
    assert meta['control_dt'] == pytest.approx(1 / 60)
    assert meta['physics_dt'] < meta['control_dt']
    assert json.loads(result.stdout.split('\nlog:')[0])['ticks'] == 60


def test_demo_writes_a_video_and_a_plot(tmp_path):
    """`demo` writes an MP4 showing the humanoid and a PNG, and prints where they are."""
    import imageio.v2 as imageio
    result = cli('demo', '--out', tmp_path, '--duration', 1)  # the forward roll, first second
    assert result.returncode == 0, result.stderr
    video, plot = tmp_path / 'forward_roll.mp4', tmp_path / 'forward_roll_indices.png'
    assert str(video.resolve()) in result.stdout and str(plot.resolve()) in result.stdout
    frames = [f for f in imageio.get_reader(str(video), format='FFMPEG')]  # len() is infinite
    assert len(frames) == 30
    frame = frames[-1].astype(int)
    orange = (frame[..., 0] > 150) & (frame[..., 1] > 80) & (frame[..., 1] < 170) & (frame[..., 2] < 90)
    assert orange.sum() > 500  # the robot's links are in view
    assert plot.stat().st_size > 10_000 and plot.read_bytes()[:4] == b'\x89PNG'


def bad_input(result, *needles):
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert 'Traceback' not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    for needle in needles:
        assert needle in result.stderr, result.stderr


def test_unknown_behavior_lists_the_behaviors():
    bad_input(cli('run', 'moonwalk', '--duration', 0.1), "unknown behavior 'moonwalk'", 'hold')


def test_unknown_simulator_lists_the_simulators():
    bad_input(cli('run', 'hold', '--sim', 'bullet', '--duration', 0.1), "unknown simulator 'bullet'",
              'mujoco')


@pytest.fixture
def humanoid_config(tmp_path):
    from rotation_control.resources import config_path, urdf_path
    config = yaml.safe_load(config_path('humanoid.yaml').read_text())
    config['urdf'] = str(urdf_path('humanoid.urdf'))
    config['servos'] = str(config_path('servos.yaml'))
    return config


def write(tmp_path, config, name='robot.yaml'):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(config))
    return path


def test_config_naming_a_missing_link(tmp_path, humanoid_config):
    humanoid_config['feet']['left'] = 'l_flipper'
    bad_input(cli('run', 'hold', '--robot', write(tmp_path, humanoid_config), '--duration', 0.1),
              'robot.yaml', "'l_flipper'", 'l_foot')


def test_config_naming_a_missing_contact(tmp_path, humanoid_config):
    """`contacts` is optional; naming neither a link with collisions nor a collision is an error.

    Every collision is a candidate without it; the error is the one-paragraph error.
    """
    humanoid_config['contacts'] = ['l_foot', 'l_flipper']
    bad_input(cli('run', 'hold', '--robot', write(tmp_path, humanoid_config), '--duration', 0.1),
              'robot.yaml', "'l_flipper'", 'l_foot')


def test_urdf_that_does_not_parse(tmp_path, humanoid_config):
    broken = tmp_path / 'broken.urdf'
    broken.write_text('<robot name="x"><link name="a">')
    humanoid_config['urdf'] = str(broken)
    bad_input(cli('run', 'hold', '--robot', write(tmp_path, humanoid_config), '--duration', 0.1),
              'broken.urdf', 'does not parse')


def test_malformed_yaml(tmp_path):
    path = tmp_path / 'bad.yaml'
    path.write_text('urdf: [unclosed\n')
    bad_input(cli('run', 'hold', '--robot', path, '--duration', 0.1), 'bad.yaml', 'not valid YAML')


def test_missing_config_file_lists_configs():
    bad_input(cli('run', 'hold', '--robot', 'nope.yaml', '--duration', 0.1), "'nope.yaml' not found",
              'humanoid.yaml')


@pytest.mark.parametrize('loop_solver', ['', 'daqp'])
def test_bench_wbc_prints_its_figures_as_json(loop_solver):
    """`rotation-control bench wbc --json` on a short roll.

    Per-tick and per-solve figures, each solver's ratio to the loop's own (warm ProxQP, or DAQP
    with --loop-solver daqp), the QP sizes with and without tau, and the targets.
    """
    import json
    import subprocess
    import sys
    extra = ['--loop-solver', loop_solver] if loop_solver else []
    out = subprocess.run([sys.executable, '-m', 'rotation_control.cli', 'bench', 'wbc',
                          '--duration', '0.5', '--json', *extra], capture_output=True, text=True,
                         timeout=300, check=True)
    figures = json.loads(out.stdout)
    in_loop = f"{loop_solver or 'proxqp'}_warm"
    assert figures['loop_solver'] == (loop_solver or 'proxqp')
    assert figures['ticks'] == 30 and figures['tick']['n'] == 30
    assert 0 <= figures['ticks_pass2_reused_pass1'] <= 30
    assert set(figures['where_the_time_goes_median_ms']) == {
        'indices', 'targets', 'context', 'build', 'solve', 'select', 'output'}
    solvers = figures['qp_solve']
    assert {in_loop, 'proxqp_cold', 'proxqp_sparse', 'quadprog', 'daqp',
            'proxqp_warm_replay', 'proxqp_warm_replay_with_tau'} <= set(solvers)
    assert solvers[in_loop]['ratio_to_in_loop'] == 1.0
    assert solvers[in_loop]['n'] >= 30   # one per tick, two on ticks with a second pass
    for name, s in solvers.items():
        assert s['median_ms'] > 0 and s['p99_ms'] >= s['median_ms'], name
        assert s['ratio_to_in_loop'] == s['median_ms'] / solvers[in_loop]['median_ms']
    sizes = figures['qp_size_median']
    assert sizes['variables_with_tau'] - sizes['variables'] == 21   # the humanoid's joints
    assert figures['targets_ms'] == {'median_tick': 1.0, 'p99_tick': 2.5}


def test_bench_graph_real_time_factor_over_the_first_10_s():
    """The lockstep figures' first-10-s real-time factor.

    600 ticks of 1/60 s over their wall time; None when the run had fewer ticks.
    """
    from rotation_control.benchmarks.graph import _lockstep_figures
    stats = {'real_time_factor': 4.0, 'ticks': 700, 'step_wall_s': [0.5 + 0.004 * i for i in range(700)],
             'cpu_ms_per_tick': {}, 'exit_codes': {'control': 0}}
    figures = _lockstep_figures(stats)
    assert abs(figures['real_time_factor_first_10_s'] - 10.0 / 2.4) < 1e-9
    assert figures['clean_exit']
    stats['step_wall_s'] = stats['step_wall_s'][:600]
    assert _lockstep_figures(stats)['real_time_factor_first_10_s'] is None
