# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control sweep` (issue 17) on a real Dask LocalCluster of 2 worker processes.

Every run log, the summary and the PNG are written, each trial's seeds are the base seed plus its
index, and a trial repeats exactly as a plain `run` with the spec recorded in its log.
"""
import json
import subprocess
import sys

import numpy as np
import pytest

from rotation_control.runlog import load_run

SPEC = ('{joint_offsets: {amplitude: 0.03}, velocity_noise: {amplitude: 0.05, seed: 20}, '
        'pushes: {count: 1, impulse: 0.2, time: [0.05, 0.25]}, friction: {range: [0.7, 1.3]}}')
TRIALS = 3
DURATION = 0.4   # s: `hold` is cheap; the checks are on the sweep, not on the behavior


def _cli(*args):
    return subprocess.run([sys.executable, '-m', 'rotation_control.cli', *args],
                          capture_output=True, text=True, timeout=900)


@pytest.fixture(scope='module')
def sweep(tmp_path_factory):
    out = tmp_path_factory.mktemp('sweep')
    done = _cli('sweep', 'hold', '--trials', str(TRIALS), '--workers', '2', '--seed', '7',
                '--duration', str(DURATION), '--perturb', SPEC, '--out', str(out))
    assert done.returncode == 0, done.stderr[-3000:]
    return out, done, json.loads((out / 'summary.json').read_text())


def test_writes_every_log_a_summary_and_a_png(sweep):
    out, done, summary = sweep
    assert summary['trials'] == TRIALS and len(summary['results']) == TRIALS
    assert summary['cluster'] == 'LocalCluster(2 processes)'
    for r in summary['results']:
        log = load_run(out / r['log'])
        assert len(log['t']) == round(DURATION * 60)
        assert set(r['checks']) >= {'height_ratio', 'joint_limits', 'effort'}
        assert r['passed'] == all(c['passed'] for c in r['checks'].values())
    assert summary['passed'] == sum(r['passed'] for r in summary['results'])
    png = (out / 'summary.png').read_bytes()
    assert png[:8] == b'\x89PNG\r\n\x1a\n' and len(png) > 10_000
    assert '100%' in done.stderr   # the progress bar ran to the end
    assert json.loads(done.stdout[:done.stdout.rindex('}') + 1])['trials'] == TRIALS


def test_each_trial_has_its_own_seeds(sweep):
    out, _, summary = sweep
    offsets = []
    for r in summary['results']:
        i = r['trial']
        spec = load_run(out / r['log'])['meta']['perturbation']['spec']
        assert spec['joint_offsets']['seed'] == 7 + i         # the base seed + i
        assert spec['velocity_noise']['seed'] == 20 + i       # its own seed + i
        assert spec['pushes']['seed'] == 7 + i and spec['friction']['seed'] == 7 + i
        assert spec == r['spec']
        offsets.append(list(r['perturbation']['drawn']['joint_offsets_rad'].values()))
    assert len({tuple(o) for o in offsets}) == TRIALS


def test_a_trial_repeats_as_a_plain_run_with_its_recorded_spec(sweep, tmp_path):
    out, _, summary = sweep
    trial = summary['results'][1]
    log = load_run(out / trial['log'])
    again = tmp_path / 'again.npz'
    done = _cli('run', 'hold', '--duration', str(DURATION), '--seed', str(log['meta']['seed']),
                '--perturb', json.dumps(log['meta']['perturbation']['spec']), '--log', str(again))
    assert done.returncode == 0, done.stderr
    repeat = load_run(again)
    assert repeat['meta']['perturbation'] == log['meta']['perturbation']
    assert np.array_equal(repeat['q'], log['q']) and np.array_equal(repeat['tau'], log['tau'])


def test_an_existing_scheduler_runs_the_trials(tmp_path):
    """--scheduler.

    The trials go to the workers of a running scheduler (here a LocalCluster of 2 processes started
    by the test) and come back to this process's output folder.
    """
    import os
    os.environ.setdefault('MUJOCO_GL', 'egl')
    from distributed import LocalCluster

    from rotation_control.sweep import run_sweep
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host='127.0.0.1',
                      dashboard_address='127.0.0.1:0') as cluster:
        summary = run_sweep('hold', 2, '{joint_offsets: {amplitude: 0.01}}', 'lcp', tmp_path,
                            scheduler=cluster.scheduler_address, duration=0.2, progress=False)
    assert summary['cluster'] == cluster.scheduler_address
    assert sorted(p.name for p in (tmp_path / 'trials').iterdir()) == ['trial_000.npz',
                                                                       'trial_001.npz']
    assert (tmp_path / 'summary.png').is_file()


@pytest.mark.parametrize('args, names', [
    (['--trials', '0'], ['--trials', '>= 1']),
    (['--trials', '2', '--perturb', '{mass_scale: {amplitude: -0.1}}'], ['mass_scale.amplitude']),
    (['--trials', '2', '--sim', 'bullet'], ["'bullet'", 'lcp, mujoco']),
])
def test_bad_input_is_refused_before_a_cluster_starts(tmp_path, args, names):
    done = _cli('sweep', 'hold', *args, '--out', str(tmp_path / 'out'))
    assert done.returncode == 2
    for name in names:
        assert name in done.stderr, done.stderr
    assert not (tmp_path / 'out').exists()
