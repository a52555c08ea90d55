# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The contact condition held as equalities (``zero_work.hard``) instead of weighed (Section V).

On the ticks of a recorded roll in MuJoCo: the three builders give the same QP, the solution
keeps every offered point still after the step where the weighted one lets loaded points move,
and a tick the equalities make infeasible is solved with the weighted condition.
"""
from dataclasses import replace

import numpy as np
import pytest

from rotation_control.behaviors import make_behavior
from rotation_control.control.torque_elimination import eliminate_torques
from rotation_control.control.wbc_controller import WholeBodyController
from rotation_control.control.wbc_problem import build_problem
from rotation_control.indices import centroidal_state


@pytest.fixture(scope='module')
def roll_ticks(roll_qps):
    """The pass-2 QPs with contact points of 1.5 s of forward roll (weighted condition, as shipped)."""
    out = [o.qp for _, _, o in roll_qps if o.ok and o.qp.context.points.count]
    assert len(out) > 60
    return out


def _hard_controller(robot):
    controller = make_behavior('forward_roll', robot).controller
    return WholeBodyController(robot, {**controller.config, 'zero_work': {
        **controller.config['zero_work'], 'hard': True}}, controller.dt)


def test_every_builder_gives_the_same_qp_with_hard_contacts(robot, roll_ticks):
    """Kernel + rows, term by term + rows with tau eliminated: equal, and 3P more equalities."""
    from test_wbc_qp import _same_qp
    controller = _hard_controller(robot)
    assert controller.hard_contacts and controller.assembler.compiled
    for qp in roll_ticks[::6]:
        ctx = replace(qp.context, fixed=None, hard_contacts=True)
        hard = controller.build(ctx)
        assert hard.A.shape[0] == qp.A.shape[0] + 3 * ctx.points.count
        _same_qp(hard, eliminate_torques(build_problem(replace(ctx, fixed=None),
                                                       controller.objectives)))


def test_hard_contacts_keep_every_offered_point_still(robot, roll_ticks):
    """Solved hard, |J (v + h a)| is at solver tolerance; solved weighted it is not, on the same ticks."""
    controller = _hard_controller(robot)
    hard_speed, soft_speed = [], []
    for qp in roll_ticks:
        ctx = qp.context
        J = ctx.points.stacked_jacobian()
        for hard, speeds in ((True, hard_speed), (False, soft_speed)):
            problem, solution = controller.solve(replace(ctx, fixed=None, hard_contacts=hard))
            if not solution.found or problem.context.hard_contacts != hard:
                continue      # an infeasible hard tick, solved weighted: the next test
            a = solution.x[ctx.vars.a]
            speeds.append(np.abs(J @ (ctx.v + ctx.dt * a)).max())
    assert len(hard_speed) > 0.8 * len(roll_ticks)
    assert max(hard_speed) < 1e-5    # m/s: ProxQP's equality tolerance
    assert max(soft_speed) > 100 * max(hard_speed)


def test_an_infeasible_hard_tick_is_solved_with_the_weighted_condition(robot, roll_ticks):
    """A point coming down at 5 m/s cannot be stopped in one step within the effort limits."""
    controller = _hard_controller(robot)
    ctx = roll_ticks[len(roll_ticks) // 2].context
    v = ctx.v.copy()
    v[2] = -5.0    # the base falling: every contact point with it
    q = ctx.q
    hard = controller.context(q, v, centroidal_state(robot, q, v), ctx.excursion_rotation,
                              ctx.targets)
    assert hard.hard_contacts and hard.points.count
    before = controller.soft_contact_retries
    problem, solution = controller.solve(hard)
    assert solution.found
    assert not problem.context.hard_contacts
    assert controller.soft_contact_retries == before + 1
