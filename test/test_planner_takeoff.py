# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Fig. 3's landing re-plan, Eq. 11's end-effector path, and the planner config's errors."""
import numpy as np
import pytest

from rotation_control.errors import ConfigError, PlanningError
from rotation_control.planner import so3
from rotation_control.planner.centroidal_model import FIELDS
from rotation_control.planner.end_effector import (flat_on_ground, landing_targets,
                                                   plan_end_effector)
from rotation_control.planner.flight_spec import FlightSpec
from rotation_control.planner.takeoff import plan_flight, replan_landing


@pytest.fixture(scope='module')
def spec():
    return FlightSpec.load('back_flip')


def test_landing_replans_from_the_actual_end_of_flight(spec):
    """Stage 3 re-planned from a state off the plan starts there and still ends at y1."""
    body = spec.fallback_body()
    plan = plan_flight(spec, body)
    actual = plan.yb.copy()
    actual[FIELDS['com']] += [0.01, 0.0, -0.01]
    actual[FIELDS['linear_momentum']] += [0.1, 0.0, 0.3]
    actual[FIELDS['excursion']] += [0.0, 0.05, 0.0]
    landing = replan_landing(spec, body, actual)
    assert np.abs(landing.start - actual).max() < 3e-3
    assert np.abs(landing.end - plan.y1).max() < 3e-3
    f = landing.forces(np.linspace(0, landing.problem.duration, 501))
    assert f[..., 2].min() > -1e-6


def test_end_effector_lands_flat_and_at_rest():
    """Eq. 11: the foot path starts at the simulated apex state, ends flat and at rest."""
    start = np.array([0.05, 0.04, 0.30, 0.4, 2.5, 0.1])
    start_velocity = np.array([-0.3, 0.0, -1.2, 0.0, -8.0, 0.0])
    landing = np.array([-0.12, 0.04, 0.03, 0.1, 0.3, 0.2])
    z, z_dot = landing_targets(start, start_velocity, landing, k=25)
    path = plan_end_effector(0.2, z, z_dot)
    end = path.pose([0.2])[0]
    np.testing.assert_allclose(end, flat_on_ground(landing), atol=1e-3)
    np.testing.assert_allclose(path.velocity([0.2])[0], 0.0, atol=1e-2)
    np.testing.assert_allclose(path.pose([0.0])[0], start, atol=1e-3)
    np.testing.assert_allclose(path.velocity([0.0])[0], start_velocity, atol=1e-2)
    R = so3.exp(end[3:])
    assert R[2, 2] == pytest.approx(1.0, abs=1e-6)   # sole parallel to the ground


def test_unknown_behavior_lists_the_behaviors():
    """A behavior not in the config names the ones that are."""
    with pytest.raises(ConfigError, match='back_flip'):
        FlightSpec.load('front_flip')


def test_unknown_solver_lists_the_solvers(spec):
    """A solver name not known lists gauss_newton and ipopt."""
    with pytest.raises(ConfigError, match='gauss_newton, ipopt'):
        plan_flight(spec, spec.fallback_body(), solver='snopt')


def test_problem_rejects_a_wrong_reference_shape(spec):
    """A reference trajectory of the wrong shape is a PlanningError naming the expected shape."""
    from rotation_control.planner.trajectory_problem import TrajectoryProblem
    with pytest.raises(PlanningError, match=r'\(11, 18\)'):
        TrajectoryProblem(mass=3.9, duration=0.3, n_steps=10, contact_points=np.zeros((1, 3)),
                          reference=np.zeros((10, 18)), state_weights=np.ones((11, 18)),
                          friction=0.8)


def test_an_infeasible_solver_result_is_a_planning_error(spec):
    """A stage whose solution violates the dynamics is refused with the residuals named."""
    from rotation_control.planner.solution import TrajectorySolution
    from rotation_control.planner.takeoff import checked, contact_stage, rest_state
    body = spec.fallback_body()
    problem = contact_stage(spec, body, 'takeoff', rest_state(body, 'crouch', np.zeros(3)),
                            rest_state(body, 'stand', np.zeros(3)), 1e4, np.zeros(3))
    unsolved = TrajectorySolution(problem=problem, x=problem.initial_guess(), solver='none',
                                  converged=False, iterations=0, solve_time=0.0)
    with pytest.raises(PlanningError, match='takeoff stage.*infeasible plan.*defect') as info:
        checked(unsolved, 'takeoff')
    assert info.value.solution is unsolved
