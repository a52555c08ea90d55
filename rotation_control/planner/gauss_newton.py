# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The paper's solver for Eq. 10 (Appendix B): penalty method, Gauss-Newton, forward differences.

The constrained problem becomes a series of unconstrained least-squares problems
    min_x 1/2 |r(x)|^2 + rho/2 (|d(x)|^2 + |max(0, g(x))|^2),   rho = rho_1 < rho_2 < ...,
each solved by Gauss-Newton with a backtracking line search, warm-started from the previous one;
the steps are sparse least-squares solves. (Levenberg-Marquardt damping was tried and crawled:
the full steps point well but are too long where the dynamics bend.) Jacobians are forward
differences, one column per variable, evaluated in one vectorized batch (the problem's numpy path
accepts x of shape (n, P)); that is still n + 1 model evaluations per Jacobian. Their rounding
(~1e-8 relative) can stall the line search at large penalty weights; only then is the step
retried with central differences (counted in ``info['jacobians']``).
"""
from __future__ import annotations

import time
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike
import scipy.sparse as sparse
import scipy.sparse.linalg as sparse_linalg

from rotation_control.planner.solution import TrajectorySolution
from rotation_control.planner.trajectory_problem import TrajectoryProblem

Residuals = Callable[[np.ndarray], np.ndarray]   # x (n,) -> r (k,), and x (n, P) -> r (k, P)
Jacobian = Callable[[Residuals, np.ndarray], tuple[np.ndarray, np.ndarray]]

PENALTIES = (1e4, 1e6, 1e8)   # rho: from the boundary weight upwards; the defects shrink ~ 1/rho
MIN_STEP = 1e-6


def penalized_residuals(problem: TrajectoryProblem, x: np.ndarray, rho: float) -> np.ndarray:
    """Residual vector (matrix, for x of shape (n, P)) of the penalized least-squares problem."""
    s = np.sqrt(rho)
    parts = [problem.objective_residuals(x), s * problem.defects(x)]
    g = problem.limits(x)
    if g.size:
        parts.append(s * np.maximum(g, 0.0))
    return np.concatenate(parts, axis=0)


def forward_difference_jacobian(fun: Residuals, x: np.ndarray, relative_step: float = 1.5e-8
                                ) -> tuple[np.ndarray, np.ndarray]:
    """(fun(x), Jacobian at x) by forward differences; fun maps (n,) -> (k,) and (n, P) -> (k, P).

    x itself is the batch's first column, so every column sees the same arithmetic and entries of
    residuals that do not depend on a variable come out exactly zero (the Jacobian is sparse).
    """
    steps = relative_step * np.maximum(1.0, np.abs(x))
    X = np.hstack([x[:, None], x[:, None] + np.diag(steps)])
    F = fun(X)
    return F[:, 0], (F[:, 1:] - F[:, :1]) / steps


def solve_gauss_newton(problem: TrajectoryProblem, x0: ArrayLike | None = None,
                       penalties: Sequence[float] = PENALTIES, max_inner: int = 40,
                       tolerance: float = 1e-9, damping: float = 1e-10) -> TrajectorySolution:
    """Solve `problem` by the penalty method with Gauss-Newton inner solves.

    Args:
        problem: a TrajectoryProblem.
        x0: starting decision vector (default: ``problem.initial_guess()``).
        penalties: increasing penalty weights rho.
        max_inner: Gauss-Newton iterations per penalty weight.
        tolerance: relative cost decrease below which an inner solve stops.
        damping: Tikhonov term of each step, relative to the column norms of J (keeps the
            normal equations regular where a variable has no effect).

    Returns:
        TrajectorySolution; ``converged`` is True if the last inner solve met `tolerance`.
    """
    t0 = time.perf_counter()
    x = problem.initial_guess() if x0 is None else np.array(x0, dtype=float)
    total = 0
    converged = False
    counts = {'forward_difference_jacobian': 0, 'central_difference_jacobian': 0}
    for rho in penalties:
        def fun(z: np.ndarray, rho: float = rho) -> np.ndarray:
            return penalized_residuals(problem, z, rho)
        x, iterations, converged = _gauss_newton(fun, x, max_inner, tolerance, damping, counts)
        total += iterations
    return TrajectorySolution(problem=problem, x=x, solver='gauss_newton', converged=converged,
                              iterations=total, solve_time=time.perf_counter() - t0,
                              info={'penalties': list(penalties), 'jacobians': counts})


def _damped_step(J: sparse.csc_matrix, r: np.ndarray, damping: float) -> np.ndarray:
    """Solve min |J dx + r|^2 + damping |D dx|^2 (D: column norms of J) by normal equations.

    The columns are scaled to unit norm first (Jacobi): with the penalty weight the raw normal
    matrix has a condition number near 1e20, the scaled one about 1e9, which LU handles.
    """
    scale = np.sqrt(np.maximum(np.asarray(J.multiply(J).sum(axis=0)).ravel(), 1e-300))
    Jn = J @ sparse.diags(1 / scale)
    A = (Jn.T @ Jn + damping * sparse.identity(J.shape[1])).tocsc()
    return sparse_linalg.spsolve(A, -(Jn.T @ r), permc_spec='MMD_AT_PLUS_A') / scale


def central_difference_jacobian(fun: Residuals, x: np.ndarray, relative_step: float = 6e-6
                                ) -> tuple[np.ndarray, np.ndarray]:
    """(fun(x), Jacobian at x) by central differences: two evaluations per variable."""
    steps = relative_step * np.maximum(1.0, np.abs(x))
    n = x.size
    X = np.hstack([x[:, None], x[:, None] + np.diag(steps), x[:, None] - np.diag(steps)])
    F = fun(X)
    return F[:, 0], (F[:, 1:n + 1] - F[:, n + 1:]) / (2 * steps)


def _line_search(fun: Residuals, x: np.ndarray, dx: np.ndarray, cost: float
                 ) -> tuple[float | None, float]:
    step = 1.0
    while step >= MIN_STEP:
        r_new = fun(x + step * dx)
        cost_new = float(r_new @ r_new)
        if np.isfinite(cost_new) and cost_new < cost:
            return step, cost_new
        step /= 2
    return None, cost


def _gauss_newton(fun: Residuals, x: np.ndarray, max_iterations: int, tolerance: float,
                  damping: float, counts: dict[str, int]) -> tuple[np.ndarray, int, bool]:
    """Gauss-Newton with backtracking: x += a dx, a = 1, 1/2, ... until the cost decreases.

    Where the forward-difference direction does not descend (their rounding, ~1e-8 relative,
    matters once the penalty weight is large), the iteration is retried once with central
    differences before the solve is declared stationary; central differences are kept for the
    rest of this penalty weight once needed.
    """
    jacobians: tuple[Jacobian, ...] = (forward_difference_jacobian, central_difference_jacobian)
    for it in range(1, max_iterations + 1):
        for jacobian in jacobians:
            r, J = jacobian(fun, x)
            cost = float(r @ r)
            dx = _damped_step(sparse.csc_matrix(J), r, damping)
            step, cost_new = _line_search(fun, x, dx, cost)
            counts[jacobian.__name__] += 1
            if step is not None:
                break
            jacobians = (central_difference_jacobian,)
        else:
            return x, it, True   # no descent along either direction: stationary
        x = x + step * dx
        if (cost - cost_new) / max(cost, 1e-300) < tolerance:
            return x, it, True
    return x, max_iterations, False
