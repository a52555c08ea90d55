# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The fast solver for Eq. 10: exact derivatives with casadi, interior point with IPOPT.

The same model code as the Gauss-Newton solver (:mod:`~rotation_control.planner.array_math`) is
evaluated on casadi SX symbols, so IPOPT gets exact sparse Jacobians and the exact Hessian of the
Lagrangian, and treats the dynamics and friction as constraints rather than penalties. The NLP is
built once per problem structure (knots, spline sizes, contact count, mass, weights, bounds) and
cached. The reference, state weights, contact points and support point are its parameters, so a
re-plan (the landing stage) only pays for the solve.
"""
from __future__ import annotations

import time
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import PlanningError
from rotation_control.planner.array_math import CasadiBackend
from rotation_control.planner.centroidal_model import STATE_SIZE, state_rate
from rotation_control.planner.solution import TrajectorySolution
from rotation_control.planner.trajectory_problem import TrajectoryProblem, combine_stages

# Measured on the back flip's phases (one thread): MUMPS's own scaling tripled the solve time
# (mumps_scaling 0), QAMD ordering saves a quarter on AMD/METIS (mumps_pivot_order 6), and the
# adaptive barrier update needs a quarter fewer iterations than the monotone one.
IPOPT_OPTIONS = {'expand': True, 'ipopt.print_level': 0, 'print_time': False, 'ipopt.sb': 'yes',
                 'ipopt.tol': 1e-9, 'ipopt.max_iter': 500, 'ipopt.mu_strategy': 'adaptive',
                 'ipopt.mumps_scaling': 0, 'ipopt.mumps_pivot_order': 6}
_CACHE: dict[tuple, tuple[Any, np.ndarray, np.ndarray]] = {}   # structure -> (solver, lbg, ubg)


def _structure_key(problem: TrajectoryProblem) -> tuple:
    return (problem.n_steps, problem.duration, problem.n_contacts, problem.force_points,
            problem.radii_points, problem.rotation_points, problem.mass, problem.force_weight,
            problem.radii_rate_weight, problem.rotation_rate_weight, problem.friction,
            problem.com_distance, problem.integrator, tuple(problem.gravity))


def _knot_rate(problem: TrajectoryProblem, backend: CasadiBackend) -> tuple[Any, Any]:
    """Eq. 9 at one time point as an SX Function (y, samples, contacts) -> y_dot.

    Mapped over the m steps and over the m + 1 knots.
    """
    ca = backend.ca
    n = problem.n_contacts
    y, samples = ca.SX.sym('y', STATE_SIZE, 1), ca.SX.sym('samples', 3 * n + 6, 1)
    contacts = ca.SX.sym('contacts', n, 3)
    y_dot = state_rate(y, samples[:3 * n, :], contacts, samples[3 * n:3 * n + 3, :],
                       samples[3 * n + 3:, :], problem.mass, problem.gravity, backend)
    rate = ca.Function('rate', [y, samples, contacts], [y_dot])
    return rate.map(problem.n_steps), rate.map(problem.n_steps + 1)


def _build(problem: TrajectoryProblem) -> tuple[Any, np.ndarray, np.ndarray]:
    """The NLP, lifted: x_nlp = (x, Hermite-Simpson midpoint states or RK4 stage derivatives).

    Lifted, every nonlinear term is one evaluation of Eq. 9 at one time point, so the Hessian of
    the Lagrangian is a sum of small per-knot blocks; the nested (compressed) step would make it
    several times costlier. The feasible set in x is that of the problem's defects.
    """
    try:
        backend = CasadiBackend()
    except ImportError as exc:
        raise PlanningError('the ipopt solver needs casadi (pip install casadi); the '
                            "'gauss_newton' solver needs only numpy and scipy") from exc
    ca = backend.ca
    m, n = problem.n_steps, problem.n_contacts
    x = ca.MX.sym('x', problem.n_variables)
    ref = ca.MX.sym('ref', STATE_SIZE, m + 1)
    sqrt_w = ca.MX.sym('sqrt_w', STATE_SIZE, m + 1)
    contacts = ca.MX.sym('contacts', n, 3)
    support = ca.MX.sym('support', 3)
    Y, Uf, Ue, Uv = problem.split(x, backend)

    def samples(t: np.ndarray) -> Any:
        rows = [ca.mtimes(Ue, problem.splines['radii'].basis(t).T),
                ca.mtimes(Uv, problem.splines['rotation'].basis(t).T)]
        if n:
            rows.insert(0, ca.mtimes(Uf, problem.splines['force'].basis(t).T))
        return ca.vertcat(*rows)

    mid_times = problem.times[:-1] + problem.step / 2
    at_knots, at_mids = samples(problem.times), samples(mid_times)
    step_rate, knot_rate = _knot_rate(problem, backend)
    cp = contacts if n else ca.MX(0, 3)
    Y0, Y1, h = Y[:, :-1], Y[:, 1:], problem.step
    if problem.integrator == 'hermite_simpson':
        lifted = [ca.MX.sym('y_mid', STATE_SIZE, m)]
        F = knot_rate(Y, at_knots, cp)
        Fm = step_rate(lifted[0], at_mids, cp)
        equalities = [ca.vec(lifted[0] - (Y0 + Y1) / 2 - (h / 8) * (F[:, :-1] - F[:, 1:])),
                      ca.vec(Y1 - Y0 - (h / 6) * (F[:, :-1] + 4 * Fm + F[:, 1:]))]
    else:
        n_stages = 1 if problem.integrator == 'euler' else 4
        lifted = [ca.MX.sym(f'k{i + 1}', STATE_SIZE, m) for i in range(n_stages)]
        inputs = [(Y0, at_knots[:, :-1])]
        if n_stages == 4:
            inputs += [(Y0 + (h / 2) * lifted[0], at_mids), (Y0 + (h / 2) * lifted[1], at_mids),
                       (Y0 + h * lifted[2], at_knots[:, 1:])]
        equalities = [ca.vec(k - step_rate(y, u, cp)) for k, (y, u) in zip(lifted, inputs)]
        equalities.append(ca.vec(Y1 - Y0 - h * combine_stages(lifted)))
    equalities = ca.vertcat(*equalities)
    r = problem.objective_residuals(x, backend, ref, sqrt_w)
    g = problem.limits(x, backend, support)
    g = g if isinstance(g, ca.MX) else ca.MX(0, 1)
    params = ca.vertcat(ca.vec(ref), ca.vec(sqrt_w), ca.vec(contacts), support)
    nlp = {'x': ca.vertcat(x, *[ca.vec(k) for k in lifted]),
           'p': params, 'f': 0.5 * ca.dot(r, r), 'g': ca.vertcat(equalities, g)}
    solver = ca.nlpsol('planner', 'ipopt', nlp, IPOPT_OPTIONS)
    lbg = np.concatenate([np.zeros(equalities.shape[0]), np.full(g.shape[0], -np.inf)])
    ubg = np.zeros(equalities.shape[0] + g.shape[0])
    return solver, lbg, ubg


def _lifted_start(problem: TrajectoryProblem, x0: np.ndarray) -> np.ndarray:
    """x_nlp at x0: with the midpoints or stage derivatives that x0 implies."""
    if problem.integrator == 'hermite_simpson':
        return np.concatenate([x0, problem.hermite_simpson_midpoints(x0)[0].T.ravel()])
    return np.concatenate([x0] + [k.T.ravel() for k in problem.stage_rates(x0)])


def clear_cache() -> None:
    """Forget the built solvers (the next solve of each structure builds again)."""
    _CACHE.clear()


def solve_ipopt(problem: TrajectoryProblem, x0: ArrayLike | None = None) -> TrajectorySolution:
    """Solve `problem` (Eq. 10) with IPOPT; returns a TrajectorySolution.

    Raises PlanningError if IPOPT fails outright (not for a merely inexact solve; check
    ``converged`` and the residuals).
    """
    key = _structure_key(problem)
    t0 = time.perf_counter()
    if key not in _CACHE:
        _CACHE[key] = _build(problem)
    build_time = time.perf_counter() - t0
    solver, lbg, ubg = _CACHE[key]
    params = np.concatenate([problem.reference.ravel(), np.sqrt(problem.state_weights).ravel(),
                             problem.contact_points.T.ravel(), problem.support])
    start = problem.initial_guess() if x0 is None else np.asarray(x0, dtype=float)
    lifted = _lifted_start(problem, start)
    t1 = time.perf_counter()
    try:
        result = solver(x0=lifted, p=params, lbg=lbg, ubg=ubg)
    except RuntimeError as exc:
        raise PlanningError(f'IPOPT failed on the trajectory problem: {exc}') from exc
    solve_time = time.perf_counter() - t1
    stats = solver.stats()
    return TrajectorySolution(
        problem=problem, x=np.array(result['x']).ravel()[:problem.n_variables], solver='ipopt',
        converged=bool(stats['success']), iterations=int(stats.get('iter_count', -1)),
        solve_time=solve_time, build_time=build_time,
        info={'return_status': stats.get('return_status', '')})
