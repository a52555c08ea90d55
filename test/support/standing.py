# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A 20 s QP stand and the checks every robot's stand test makes of it."""
import numpy as np
import pytest

from rotation_control.behaviors import make_behavior
from rotation_control.behavior_runner import Runner
from rotation_control.sim import make_backend


def stand_and_check(robot, sim, feet, solver=None):
    """Stand `robot` for 20 s at 60 Hz in `sim`; assert the checks shared by the stand tests.

    `solver`: the controller's QP solver by name (config/wbc.yaml's when None).

    No QP failure, only the `feet` (contact indices) touching and always in the control, the CM
    within 3 % of its start height and 2 % of the robot's height horizontally, still at the end
    (CM speed below 1 % of the height per s), the feet carrying m g within 2 % over the last 5 s.

    Returns:
        The run log, for a test's own further checks.
    """
    behavior = make_behavior('stand', robot, dt=1 / 60, sim=sim)
    if solver is not None:
        from rotation_control.control.qp_solver import make_solver
        behavior.controller.solver = make_solver(solver)
    log = Runner(robot, make_backend(sim, robot, control_dt=1 / 60), behavior).run(20.0)
    assert len(log['t']) == 1200
    others = np.delete(np.linalg.norm(log['contact_forces'], axis=2), feet, axis=1)
    assert others.max() == 0.0
    assert log['qp_ok'].all()
    assert (log['contact_active'][:, feet] == 1).all()
    com = log['com']
    assert com[:, 2].min() > 0.97 * com[0, 2]
    assert np.abs(com[:, :2] - com[0, :2]).max() < 0.02 * robot.height
    speed = np.linalg.norm(log['L'][-60:], axis=1) / robot.mass
    assert speed.max() < 0.01 * robot.height
    support = log['contact_forces'][-300:, feet, 2].sum(axis=1).mean()
    assert support == pytest.approx(robot.mass * 9.81, rel=0.02)
    return log
