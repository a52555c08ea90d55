# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run logs survive: signals and exceptions leave a valid log that says how far the run got.

Real ``rotation-control run`` processes are signalled (SIGTERM, SIGINT, SIGHUP; SIGINT also
with the parent ignoring it, as a script's background job does); exceptions in the controller
and the simulator are raised in the real loop (MuJoCo, the hold behavior) by a behavior and a
backend that fail at a given tick. Each log must load with :func:`load_run` and carry ``meta``
ticks, sim_time, wall_time and end_reason consistent with its arrays.
"""
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from rotation_control.errors import ControlError, SimulationError
from rotation_control.runlog import load_run
from support.graph import ros_env, wait_for

STARTED = 'a signal (Ctrl-C) ends it'


def _check_meta(log, reason):
    meta = log['meta']
    assert meta['end_reason'].startswith(reason), meta['end_reason']
    assert meta['ticks'] == len(log['t'])
    assert meta['sim_time'] == pytest.approx(meta['ticks'] * meta['control_dt'])
    assert meta['wall_time'] >= 0
    for key in ('q', 'v', 'tau', 'contact_forces', 'com', 'phi'):
        if key in log:
            assert len(log[key]) == meta['ticks']


def _start_run(tmp_path, log, preexec=None):
    err = open(tmp_path / 'stderr.txt', 'w')
    proc = subprocess.Popen([sys.executable, '-m', 'rotation_control.cli', 'run', 'hold',
                             '--duration', '600', '--log', str(log)],
                            stdout=subprocess.PIPE, stderr=err, env=ros_env(1),
                            preexec_fn=preexec)
    wait_for(lambda: STARTED in (tmp_path / 'stderr.txt').read_text() or proc.poll() is not None,
             180, what='the run to start ticking')
    assert proc.poll() is None, (tmp_path / 'stderr.txt').read_text()
    time.sleep(0.5)        # some more ticks
    return proc


@pytest.mark.parametrize('sig', ['SIGTERM', 'SIGINT', 'SIGHUP'])
def test_signal_leaves_a_valid_log(sig, tmp_path):
    """The signal ends the run with exit 128 + signum, one line, and a valid partial log."""
    log = tmp_path / 'run.npz'
    proc = _start_run(tmp_path, log)
    signum = getattr(signal, sig)
    proc.send_signal(signum)
    code = proc.wait(timeout=60)
    err = (tmp_path / 'stderr.txt').read_text()
    assert code == 128 + signum, err
    assert 'Traceback' not in err and f'interrupted ({sig})' in err
    data = load_run(log)
    _check_meta(data, f'interrupted: {sig}')
    assert data['meta']['ticks'] > 0
    print(f"{sig}: exit {code}, {data['meta']['ticks']} ticks, "
          f"{data['meta']['sim_time']:.3f} s simulated")


def test_sigint_interrupts_a_run_whose_parent_ignores_it(tmp_path):
    """Started as a script's background job is (SIGINT ignored), SIGINT still ends the run."""
    log = tmp_path / 'run.npz'
    proc = _start_run(tmp_path, log,
                      preexec=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=60) == 130
    _check_meta(load_run(log), 'interrupted: SIGINT')


def test_completed_run_log_says_how_far_it_got(tmp_path):
    """A completed run: end_reason completed, ticks = duration x rate."""
    from rotation_control.cli import main
    log = tmp_path / 'run.npz'
    assert main(['run', 'hold', '--duration', '0.5', '--log', str(log)]) == 0
    data = load_run(log)
    _check_meta(data, 'completed')
    assert data['meta']['ticks'] == 30


class _Failing:
    """Wraps a behavior or backend: `method` raises `error` on its `at`-th call."""

    def __init__(self, inner, method, at, error):
        self.inner, self.method, self.at, self.error, self.calls = inner, method, at, error, 0

    def __getattr__(self, name):
        value = getattr(self.inner, name)
        if name != self.method:
            return value

        def call(*args, **kwargs):
            self.calls += 1
            if self.calls == self.at:
                raise self.error
            return value(*args, **kwargs)
        return call


@pytest.mark.parametrize('where', ['controller', 'simulator'])
def test_exception_in_the_loop_leaves_a_valid_log(where, tmp_path):
    """An exception in the behavior's command or the simulator's step at tick 10.

    The run raises it, and the log holds the 9 ticks done with end_reason naming the error.
    """
    from rotation_control.behaviors import make_behavior
    from rotation_control.model import RobotModel
    from rotation_control.behavior_runner import Runner
    from rotation_control.sim import make_backend
    robot = RobotModel.load()
    behavior = make_behavior('hold', robot)
    backend = make_backend('mujoco', robot)
    if where == 'controller':
        error = ControlError('the QP failed (injected)')
        behavior = _Failing(behavior, 'command', 10, error)
    else:
        error = SimulationError('non-finite state (injected)')
        backend = _Failing(backend, 'step', 10, error)
    log = tmp_path / 'run.npz'
    with pytest.raises(type(error)):
        Runner(robot, backend, behavior).run(5.0, log_path=log)
    data = load_run(log)
    _check_meta(data, f'error: {type(error).__name__}: {error}')
    assert data['meta']['ticks'] == 9
    assert np.all(np.isfinite(data['q']))


def test_run_stopped_before_its_first_tick_still_has_a_log(tmp_path):
    """A reset that fails (before tick 1): a valid log with 0 ticks and the error."""
    from rotation_control.behaviors import make_behavior
    from rotation_control.model import RobotModel
    from rotation_control.behavior_runner import Runner
    from rotation_control.sim import make_backend
    robot = RobotModel.load()
    backend = _Failing(make_backend('mujoco', robot), 'reset', 1,
                       SimulationError('cannot place the robot (injected)'))
    log = tmp_path / 'run.npz'
    with pytest.raises(SimulationError):
        Runner(robot, backend, make_behavior('hold', robot)).run(1.0, log_path=log)
    data = load_run(log)
    _check_meta(data, 'error: SimulationError')
    assert data['meta']['ticks'] == 0 and data['q'].shape == (0, robot.nq)
