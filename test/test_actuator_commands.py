# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Simulated servos take whole counts of Goal Current, as the real bus does, and a run reproduces.

Each joint's torque command is rounded to one count of Goal Current (current_unit x stall torque /
stall current of its Dynamixel model) and clipped to the effort limit, in both simulators. The
rounding also makes a closed-loop run bitwise reproducible from process to process: ProxSuite's
solutions differ between processes in their last bits, and a chaotic roll amplifies that.
"""
import os
import subprocess
import sys

import numpy as np
import pytest

from rotation_control.servo.control_table import load_models
from rotation_control.sim import make_backend
from rotation_control.sim.backend_interface import actuator_torque


def test_resolution_is_one_count_of_goal_current(robot):
    """XM430-W350: 2.69 mA x 4.1 N m / 2.3 A = 4.80 mN m; XM540-W270: 2.69 mA x 10.6 / 4.4 = 6.48."""
    models = load_models()
    for name, model_name in robot.actuator_models.items():
        m = models[model_name]
        expected = m.current_unit * m.stall_torque / m.stall_current
        assert robot.torque_resolution[robot.joint_index(name)] == pytest.approx(expected, rel=1e-12)
    assert robot.torque_resolution[robot.joint_index('l_elbow')] == pytest.approx(4.795e-3, rel=1e-3)
    assert robot.torque_resolution[robot.joint_index('l_knee')] == pytest.approx(6.480e-3, rel=1e-3)


def test_commands_round_to_whole_counts_within_the_limits(robot):
    rng = np.random.default_rng(3)
    tau = rng.uniform(-1.5, 1.5, robot.na) * robot.effort_limit
    out = actuator_torque(robot, tau)
    counts = out / robot.torque_resolution
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-9)
    limit = robot.actuators.command_limit   # Goal Current within the Current Limit register
    inside = np.abs(tau) < limit - robot.torque_resolution
    assert np.all(np.abs(out - tau)[inside] <= robot.torque_resolution[inside] / 2 + 1e-12)
    assert np.all(np.abs(out) <= limit + 1e-12)
    np.testing.assert_array_equal(actuator_torque(robot, -tau), -out)  # no left/right bias


@pytest.mark.parametrize('sim', ['mujoco', 'lcp'])
def test_both_simulators_apply_the_rounded_command(robot, sim):
    backend = make_backend(sim, robot)
    backend.reset(robot.standing_configuration('stand', clearance=0.2))
    tau = np.linspace(-0.3, 0.3, robot.na) + 1e-4
    backend.step(tau)
    # within the envelope (slow joints), the applied torque is the rounded command (MuJoCo's is
    # the mean over its substeps, equal to the last bits)
    np.testing.assert_allclose(backend.applied_torque(), actuator_torque(robot, tau), rtol=0,
                               atol=1e-12)


RUN = '''
import sys, numpy as np
from rotation_control.model import RobotModel
from rotation_control.behaviors import make_behavior
from rotation_control.sim import make_backend
from rotation_control.behavior_runner import Runner
import rotation_control.cli.bench, rotation_control.cli.plan  # a different heap than the test's
robot = RobotModel.load()
log = Runner(robot, make_backend('mujoco', robot), make_behavior('forward_roll', robot)).run(3.0)
np.save(sys.argv[1], np.hstack([log['q'], log['v']]))
'''


def test_a_closed_loop_roll_is_bitwise_reproducible_across_processes(tmp_path):
    """Three concurrent processes run the first 3 s of the forward roll: identical states."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS='1')
    paths = [tmp_path / f'run{i}.npy' for i in range(3)]
    procs = [subprocess.Popen([sys.executable, '-c', RUN, str(p)], env=env) for p in paths]
    assert all(p.wait(timeout=300) == 0 for p in procs)
    runs = [np.load(p) for p in paths]
    for other in runs[1:]:
        np.testing.assert_array_equal(runs[0], other)
