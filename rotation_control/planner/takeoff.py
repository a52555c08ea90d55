# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Take-off control of Fig. 3: plan landing, then the ballistic flight backwards, then take-off.

Given the current state y0 (on the ground) and the desired end state y1 (after landing):
  1. Stage 3 (landing) is optimized first, from the reference touch-down state (loosely weighted)
     to y1 (strongly weighted); its optimized start is the estimate yb.
  2. Stage 2 (flight) is ballistic: ya follows from yb backwards (c under gravity, H constant, the
     body turning with the planned inertia schedule); see :mod:`~.ballistic`.
  3. Stage 1 (take-off) is optimized from y0 to ya, both strongly weighted.
Landing re-plans Stage 3 from the actual end state of flight (:func:`replan_landing`).
Excursions are rotation vectors, wrapped to |phi| <= pi at every stage; the unwrapped total (Eq. 1)
is in :meth:`FlightPlan.timeline`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import PlanningError
from rotation_control.planner.ballistic import FlightResult, InertiaSchedule, integrate_flight
from rotation_control.planner.centroidal_model import (ANGULAR, COM, EXCURSION, GRAVITY, LINEAR,
                                                       RADII, ROTATION, STATE_SIZE)
from rotation_control.planner.ellipsoid import principal_moments_rows
from rotation_control.planner.solvers import get_solver
from rotation_control.planner.trajectory_problem import TrajectoryProblem

if TYPE_CHECKING:
    from rotation_control.planner.flight_spec import Body, FlightSpec
    from rotation_control.planner.solution import TrajectorySolution


def rest_state(body: Body, pose_name: str, support: ArrayLike) -> np.ndarray:
    """y of `body` at rest in pose `pose_name` on the support centre `support` [m]."""
    pose = body.pose(pose_name)
    y = np.zeros(STATE_SIZE)
    y[COM] = np.asarray(support, dtype=float) + pose.com
    y[RADII] = pose.radii
    y[ROTATION] = pose.rotation
    return y


def flight_schedule(spec: FlightSpec, body: Body, landing_radii: ArrayLike) -> InertiaSchedule:
    """The flight's inertia schedule: take-off pose, tucked window, then `landing_radii`."""
    ref = spec.reference
    T = spec.durations['flight']
    takeoff = body.pose(ref['takeoff']['pose']).radii
    tuck = np.asarray(ref['tuck']['radii_scale'], dtype=float) * np.asarray(landing_radii)
    w0, w1 = ref['tuck']['window']
    return InertiaSchedule(np.array([0.0, w0 * T, w1 * T, T]),
                           np.array([takeoff, tuck, tuck, landing_radii], dtype=float))


def reference_touchdown(spec: FlightSpec, body: Body) -> np.ndarray:
    """The reference touch-down state: ballistic from a reference lift-off consistent with it.

    The lift-off CM velocity lands the CM on the touch-down CM after the flight time; the angular
    momentum about y turns the body by 2 pi turns + (phi_td - phi_to) given the inertia schedule
    (rotation about the y principal axis, as in a planar flip).
    """
    ref, T, m = spec.reference, spec.durations['flight'], body.mass
    landing_support = np.asarray(ref['landing_support'], dtype=float)
    touchdown_pose = body.pose(ref['touchdown']['pose'])
    schedule = flight_schedule(spec, body, touchdown_pose.radii)
    c_to = np.asarray(ref['takeoff']['com'], dtype=float)
    c_td = landing_support + np.asarray(ref['touchdown']['com'], dtype=float)
    v_to = (c_td - c_to - 0.5 * GRAVITY * T ** 2) / T
    phi_to = np.asarray(ref['takeoff']['excursion'], dtype=float)
    phi_td = np.asarray(ref['touchdown']['excursion'], dtype=float)
    turn = 2 * np.pi * float(ref['turns']) + phi_td[1] - phi_to[1]
    t = np.linspace(0, T, 401)
    inverse_iyy = [1 / principal_moments_rows(m, schedule(tk))[1] for tk in t]
    y = np.zeros(STATE_SIZE)
    y[COM], y[LINEAR], y[EXCURSION] = c_to, m * v_to, phi_to
    y[ANGULAR] = [0.0, turn / np.trapezoid(inverse_iyy, t), 0.0]
    y[RADII] = schedule(0.0)
    y[ROTATION] = body.pose(ref['takeoff']['pose']).rotation
    return integrate_flight(y, T, schedule, m, known='takeoff').landing


def contact_stage(spec: FlightSpec, body: Body, stage: str, y_start: np.ndarray,
                  y_end: np.ndarray, start_weight: float | np.ndarray,
                  support: ArrayLike) -> TrajectoryProblem:
    """The Eq. 10 problem of a contact stage from y_start to y_end on the support centre [m]."""
    steps, T = spec.steps[stage], spec.durations[stage]
    w = spec.weights
    s = np.linspace(0, 1, steps + 1)[:, None]
    reference = (1 - s) * y_start + s * y_end
    weights = np.full((steps + 1, STATE_SIZE), float(w['path']))
    weights[0] = start_weight
    weights[-1] = float(w['boundary'])
    return TrajectoryProblem(
        mass=body.mass, duration=T, n_steps=steps,
        contact_points=body.contacts + np.asarray(support, dtype=float),
        reference=reference, state_weights=weights, friction=spec.friction,
        support=np.asarray(support, dtype=float), com_distance=spec.com_distance,
        integrator=spec.integrator, force_weight=float(w['force']),
        radii_rate_weight=float(w['radii_rate']), rotation_rate_weight=float(w['rotation_rate']),
        **_spline_points(spec.splines))


def _spline_points(splines: dict[str, Any]) -> dict[str, Any]:
    """The stage's B-spline control point counts (config ``splines``), as keyword arguments."""
    return {k: int(v) for k, v in splines.items()}


FEASIBILITY = 1e-4   # largest dynamics defect / limit violation accepted from a solver


def checked(solution: TrajectorySolution, stage: str) -> TrajectorySolution:
    """Return `solution` if it satisfies Eq. 10's constraints, else raise PlanningError.

    The error names the stage, the solver's status and the residuals, and carries the solution
    (``error.solution``) for inspection.
    """
    defect, violation = solution.max_defect, solution.max_violation
    if defect <= FEASIBILITY and violation <= FEASIBILITY:
        return solution
    status = solution.info.get('return_status', 'converged' if solution.converged else
                               'not converged')
    error = PlanningError(
        f'{stage} stage: {solution.solver} returned an infeasible plan ({status}; max dynamics '
        f'defect {defect:.2e}, max limit violation {violation:.2e}, accepted {FEASIBILITY:.0e}); '
        'check that the stage duration, friction and CM-distance bounds allow the requested '
        'boundary states, or try the other solver')
    error.solution = solution
    raise error


@dataclass
class FlightPlan:
    """The three stages of Fig. 3 and their boundary states.

    Attributes:
        takeoff, landing: TrajectorySolution of Stages 1 and 3; flight: FlightResult of Stage 2.
        y0, ya, yb, y1: current, lift-off, touch-down and desired end states, shape (18,).
        boundaries: stage start/end times [s] from now: (0, T1, T1 + T2, T1 + T2 + T3).
    """

    takeoff: TrajectorySolution
    flight: FlightResult
    landing: TrajectorySolution
    y0: np.ndarray
    ya: np.ndarray
    yb: np.ndarray
    y1: np.ndarray
    boundaries: tuple[float, float, float, float]

    def timeline(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(t [s], y (k, 18) with Eq. 1's unwrapped excursion, forces (k, n, 3), stage (k,))."""
        T1, T12 = self.boundaries[1], self.boundaries[2]
        take, land, fl = self.takeoff, self.landing, self.flight
        fly = fl.states.copy()
        fly[:, EXCURSION] = self.ya[EXCURSION] + fl.excursion_path
        wrap_offset = fly[-1, EXCURSION] - fl.landing[EXCURSION]
        ground = land.states.copy()
        ground[:, EXCURSION] += wrap_offset
        n = take.problem.n_contacts
        t = np.concatenate([take.times, T1 + fl.times, T12 + land.times])
        y = np.vstack([take.states, fly, ground])
        forces = np.concatenate([take.forces(), np.zeros((fl.times.size, n, 3)), land.forces()])
        stage = np.concatenate([np.full(take.times.size, 1), np.full(fl.times.size, 2),
                                np.full(land.times.size, 3)])
        return t, y, forces, stage


def plan_flight(spec: FlightSpec, body: Body, y0: ArrayLike | None = None,
                solver: str | None = None) -> FlightPlan:
    """Plan a flight behavior (Fig. 3) for `body` from y0 (default: rest in the start pose)."""
    solve = get_solver(solver or spec.solver)
    support0 = np.zeros(3)
    support1 = np.asarray(spec.reference['landing_support'], dtype=float)
    y0 = rest_state(body, spec.start_pose, support0) if y0 is None else np.asarray(y0, dtype=float)
    y1 = rest_state(body, spec.end_pose, support1)
    landing = checked(solve(contact_stage(spec, body, 'landing', reference_touchdown(spec, body),
                                          y1, float(spec.weights['estimate']), support1)),
                      'landing')
    yb = landing.start
    flight = integrate_flight(yb, spec.durations['flight'], flight_schedule(spec, body, yb[RADII]),
                              body.mass, known='landing')
    ya = flight.takeoff
    takeoff = checked(solve(contact_stage(spec, body, 'takeoff', y0, ya,
                                          float(spec.weights['boundary']), support0)), 'takeoff')
    T1, T2, T3 = (spec.durations[s] for s in ('takeoff', 'flight', 'landing'))
    return FlightPlan(takeoff=takeoff, flight=flight, landing=landing, y0=y0, ya=ya, yb=yb, y1=y1,
                      boundaries=(0.0, T1, T1 + T2, T1 + T2 + T3))


def replan_landing(spec: FlightSpec, body: Body, y_actual: ArrayLike,
                   solver: str | None = None) -> TrajectorySolution:
    """Stage 3 again, from the actual end state of flight (strongly weighted) to y1."""
    support1 = np.asarray(spec.reference['landing_support'], dtype=float)
    y1 = rest_state(body, spec.end_pose, support1)
    return checked(get_solver(solver or spec.solver)(contact_stage(
        spec, body, 'landing', np.asarray(y_actual, dtype=float), y1,
        float(spec.weights['boundary']), support1)), 'landing re-plan')
