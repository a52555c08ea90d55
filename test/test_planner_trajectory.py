# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Eq. 10 solved for the back flip's contact stages: dynamics, friction, end states, two solvers.

The plan uses config/flight_planner.yaml's back_flip with its fallback body (plain numbers, no
robot model), so these tests exercise the planner core alone.
"""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotation_control.planner.centroidal_model import ANGULAR, COM, EXCURSION, FIELDS, LINEAR
from rotation_control.planner.flight_spec import FlightSpec
from rotation_control.planner.gauss_newton import solve_gauss_newton
from rotation_control.planner.takeoff import plan_flight

# Tolerances of the independent re-integration (DOP853, rtol 1e-11) against the knot states.
REINTEGRATION = {'com': 1e-5, 'excursion': 1e-5, 'linear_momentum': 1e-4,
                 'angular_momentum': 1e-5, 'radii': 1e-7, 'rotation': 1e-7}
# Boundary states are soft (Eq. 10's strong weights): how close they are met.
BOUNDARY = {'com': 3e-3, 'excursion': 1e-3, 'linear_momentum': 1e-3, 'angular_momentum': 1e-3,
            'radii': 1e-3, 'rotation': 1e-3}
FRICTION_SLACK = 1e-6   # N


@pytest.fixture(scope='module')
def spec():
    return FlightSpec.load('back_flip')


@pytest.fixture(scope='module')
def plan(spec):
    return plan_flight(spec, spec.fallback_body(), solver='ipopt')


def reintegration_error(solution, x=None):
    """Largest |y_ode(t_j) - y_j| per state block, integrating Eq. 9 with the plan's controls."""
    p = solution.problem
    x = solution.x if x is None else x
    ode = solve_ivp(lambda t, y: p.rate_at(x, t, y), (0, p.duration), solution.start,
                    t_eval=p.times, method='DOP853', rtol=1e-11, atol=1e-12)
    error = np.abs(ode.y.T - solution.states).max(axis=0)
    return {block: float(error[FIELDS[block]].max()) for block in REINTEGRATION}


@pytest.mark.parametrize('stage', ['takeoff', 'landing'])
def test_planned_states_satisfy_the_dynamics(plan, stage):
    """Re-integrating Eq. 9 with the planned controls reproduces the planned states."""
    error = reintegration_error(getattr(plan, stage))
    for block, tolerance in REINTEGRATION.items():
        assert error[block] < tolerance, (block, error)


def test_reintegration_check_catches_a_wrong_plan(plan):
    """The same check fails when one force control point is off by 5 N."""
    solution = plan.takeoff
    x = solution.x.copy()
    x[solution.problem.sizes[0] + 2] += 5.0
    error = reintegration_error(solution, x)
    assert error['com'] > 10 * REINTEGRATION['com']


@pytest.mark.parametrize('stage', ['takeoff', 'landing'])
def test_contact_forces_stay_in_the_friction_pyramid(plan, stage):
    """f_n >= 0 and |f_t|_inf <= mu f_n at 2001 instants, not only at the knots."""
    solution = getattr(plan, stage)
    mu = solution.problem.friction
    f = solution.forces(np.linspace(0, solution.problem.duration, 2001))
    assert f[..., 2].min() >= -FRICTION_SLACK
    assert (np.abs(f[..., :2]).max(axis=-1) - mu * f[..., 2]).max() <= FRICTION_SLACK


@pytest.mark.parametrize('stage', ['takeoff', 'landing'])
def test_com_stays_within_the_support_distance_bounds(plan, stage):
    """c_min <= |c_j - support| <= c_max at every knot."""
    p = getattr(plan, stage).problem
    d = np.linalg.norm(getattr(plan, stage).states[:, :3] - p.support, axis=1)
    lo, hi = p.com_distance
    assert d.min() >= lo - 1e-6 and d.max() <= hi + 1e-6


def _assert_close_state(y, target, tolerances=BOUNDARY):
    for block, tolerance in tolerances.items():
        s = FIELDS[block]
        assert np.abs(y[s] - target[s]).max() < tolerance, (block, y[s], target[s])


def test_takeoff_joins_the_current_state_to_the_flight_start(plan):
    """Stage 1 starts at y0 and ends at the ballistic ya (within the soft-boundary tolerance)."""
    _assert_close_state(plan.takeoff.start, plan.y0)
    _assert_close_state(plan.takeoff.end, plan.ya)


def test_landing_reaches_the_desired_end_state(plan):
    """Stage 3 ends at y1, at rest in the end pose on the landing support."""
    _assert_close_state(plan.landing.end, plan.y1)
    np.testing.assert_array_equal(plan.landing.start, plan.yb)


def test_the_plan_is_a_back_flip(plan):
    """The flight turns about -y by nearly a full turn; the timeline's excursion ends at -2 pi."""
    turned = plan.flight.excursion_turned
    assert -2 * np.pi < turned[1] < -4.5
    assert np.abs(turned[[0, 2]]).max() < 1e-9
    _, y, _, _ = plan.timeline()
    assert y[-1, EXCURSION][1] == pytest.approx(-2 * np.pi, abs=1e-3)


@pytest.mark.parametrize('stage', ['takeoff', 'landing'])
def test_gauss_newton_and_ipopt_agree(plan, stage):
    """The paper's penalty Gauss-Newton and IPOPT reach the same plan within tolerance."""
    reference = getattr(plan, stage)
    gn = solve_gauss_newton(reference.problem)
    assert gn.cost == pytest.approx(reference.cost, rel=1e-3)
    assert gn.max_defect < 1e-5 and gn.max_violation < 1e-6
    diff = np.abs(gn.states - reference.states).max(axis=0)
    assert diff[COM].max() < 2e-4          # m
    assert diff[EXCURSION].max() < 1e-3    # rad
    assert diff[LINEAR].max() < 5e-3       # kg m/s
    assert diff[ANGULAR].max() < 1e-3      # kg m^2/s
    assert np.abs(gn.forces() - reference.forces()).max() < 0.2   # N
