# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Solving the whole-body QP: ProxSuite with a persistent, warm-started workspace per problem size.

The number of contact points changes the QP's size; a ProxSuite workspace is allocated once per
size and reused (updated and warm-started from its previous solution) whenever that size comes
back. Tolerance and iteration cap keep a solve bounded; a solve that does not converge comes back
with ``found = False`` and the status, never an exception.

:class:`DaqpSolver` is the controller's other choice (``solver: daqp`` in config/wbc.yaml): a
dual active-set method, warm-started with the previous solve's active set. ProxSuite is the
default; `rotation-control bench wbc --loop-solver daqp` measures the tick with DAQP in the loop.
"""
import time
from dataclasses import dataclass

import daqp
import numpy as np
import proxsuite

from rotation_control.config_files import load_yaml
from rotation_control.errors import ConfigError, unknown_choice

INF = 1e20  # ProxSuite's "no bound"


@dataclass
class QpSolution:
    """Result of one solve: x, whether it was found, and how it went."""

    x: np.ndarray
    found: bool
    status: str
    iterations: int
    primal_residual: float
    dual_residual: float
    solve_time: float  # [s], wall clock of the solve call


def solver_settings(name, config=None, given=None):
    """Settings of the controller's solver `name`.

    They are the section `name` of `config` (the controller config; config/wbc.yaml when None)
    with the keyword arguments `given` over it.
    """
    if config is None:
        config, _ = load_yaml('wbc.yaml')
    settings = {**config.get(name, {}), **(given or {})}
    return settings


def _finite(a):
    """`a` with infinite bounds as ProxSuite's +-INF (two ufuncs: np.clip's wrapper costs more)."""
    return np.maximum(np.minimum(a, INF), -INF)


class ProxQpSolver:
    """Dense ProxQP with box constraints, warm-started tick to tick.

    Settings come from config/wbc.yaml's ``proxqp`` section (keyword arguments override them):

    Args:
        eps_abs: absolute tolerance on primal and dual residuals. 1e-9 rather than 1e-6: near 1e-6
            the number of iterations, and so the solution's 7th digit, depends on where
            ProxSuite's buffers land in memory, which makes closed-loop runs differ from process
            to process. It costs warm-started solves on a roll 8 iterations instead of 5 (median),
            0.60 ms instead of 0.48.
        max_iter: iteration cap of a solve from the equality-constrained initial guess.
        warm_max_iter: iteration cap of a warm-started solve; one that does not converge within
            it is solved again from the equality-constrained guess (up to `max_iter`).
        warm_rho: ProxQP's proximal parameter at the start of a warm solve (its default, 1e-6,
            for cold ones). Smaller, the hard warm solves (contact changes, 20-50 iterations)
            take fewer iterations: on a roll's QPs the p99 per solve went from 1.8-2.1 to
            1.4-1.7 ms at 1e-7 and 1e-8, with every roll check unchanged; at 1e-9 the LCP roll
            loses a cycle, so 1e-7 keeps two decades from that.
    """

    name = 'proxqp'

    def __init__(self, config=None, **given):
        s = _settings('proxqp', config, given, ('eps_abs', 'max_iter', 'warm_max_iter',
                                                'warm_rho'))
        self.eps_abs, self.warm_rho = float(s['eps_abs']), float(s['warm_rho'])
        self.max_iter, self.warm_max_iter = int(s['max_iter']), int(s['warm_max_iter'])
        self._workspaces = {}

    def _workspace(self, problem):
        key = (problem.H.shape[0], problem.A.shape[0], problem.C.shape[0])
        qp = self._workspaces.get(key)
        fresh = qp is None
        if fresh:
            qp = proxsuite.proxqp.dense.QP(*key, True)
            settings = qp.settings
            settings.eps_abs = self.eps_abs
            settings.eps_rel = 0.0
            settings.verbose = False
            # the penalties a warm start begins from (see solve)
            self._workspaces[key] = qp = (qp, settings, settings.default_mu_eq,
                                          settings.default_mu_in, self.warm_rho)
        return qp, fresh

    def solve(self, problem):
        """Solve `problem` (a WbcProblem or TorqueFreeProblem); returns a :class:`QpSolution`."""
        (qp, settings, mu_eq, mu_in, rho), fresh = self._workspace(problem)
        args = (problem.H, problem.g, problem.A, problem.b, problem.C, _finite(problem.l),
                _finite(problem.u), _finite(problem.lb), _finite(problem.ub))
        t0 = time.perf_counter()
        if fresh:
            self._cold(qp, settings, args)
        else:
            # Warm: the previous tick's primal and dual solution, but ProxQP's penalty
            # parameters back at their defaults (the proximal one at `warm_rho`). Kept from the
            # previous solve they can be far from what this tick needs: a roll's warm solves
            # then took up to ~3000 iterations where a cold start takes 50 (see
            # `rotation-control bench wbc`).
            settings.initial_guess = _WARM
            settings.max_iter = self.warm_max_iter
            qp.update(*args, mu_eq=mu_eq, mu_in=mu_in, rho=rho)
            qp.solve()
            if qp.results.info.status != _SOLVED:
                # A warm start from a very different tick can stall ProxQP or make it report the
                # problem infeasible: once more from the equality-constrained initial guess.
                self._cold(qp, settings, args)
        elapsed = time.perf_counter() - t0
        results = qp.results
        info = results.info
        x = results.x.copy()
        found = info.status == _SOLVED and bool(np.isfinite(x.sum()))   # a NaN or inf sums to one
        return QpSolution(x, found, info.status.name, int(info.iter), float(info.pri_res),
                          float(info.dua_res), elapsed)

    def _cold(self, qp, settings, args):
        settings.initial_guess = _COLD
        settings.max_iter = self.max_iter
        qp.init(*args)
        qp.solve()


_WARM = proxsuite.proxqp.InitialGuess.WARM_START_WITH_PREVIOUS_RESULT
_COLD = proxsuite.proxqp.InitialGuess.EQUALITY_CONSTRAINED_INITIAL_GUESS
_SOLVED = proxsuite.proxqp.QPSolverOutput.PROXQP_SOLVED


class DaqpSolver:
    """DAQP (a dual active-set solver) on the same problem, warm-started tick to tick.

    DAQP takes simple bounds, then general rows ``blower <= A x <= bupper`` with a type per row:
    the bounds lb/ub come first, then the equalities A x = b (type 5), then l <= C x <= u. The
    warm start marks the rows that were active in the previous solve of the same size (type bit
    1), the way a workspace of :class:`ProxQpSolver` carries its previous solution. DAQP repairs
    a poor initial active set itself (tested with random ones), so there is no second, cold
    attempt; a failed solve forgets its size's active set.

    Settings come from config/wbc.yaml's ``daqp`` section (keyword arguments override them):

    Args:
        primal_tol: largest constraint violation of a solution (DAQP's default 1e-6).
        iter_limit: active-set changes before a solve gives up (reported, not raised): the
            roll's solves take at most 53 (p99 39), so 300 leaves room and bounds a solve at
            a few ms.
    """

    name = 'daqp'
    BIG = 1e30   # DAQP's "no bound"

    def __init__(self, config=None, **given):
        s = _settings('daqp', config, given, ('primal_tol', 'iter_limit'))
        self.settings = {'primal_tol': float(s['primal_tol']), 'iter_limit': int(s['iter_limit'])}
        self._active = {}   # (n, n_eq, n_in) -> rows active in the last solve of that size

    def solve(self, problem):
        """Solve `problem` (a WbcProblem or TorqueFreeProblem); returns a :class:`QpSolution`."""
        n, n_eq = problem.H.shape[0], problem.A.shape[0]
        key = (n, n_eq, problem.C.shape[0])
        rows = np.vstack([problem.A, problem.C])
        upper = np.minimum(np.concatenate([problem.ub, problem.b, problem.u]), self.BIG)
        lower = np.maximum(np.concatenate([problem.lb, problem.b, problem.l]), -self.BIG)
        sense = np.zeros(upper.size, dtype=np.int32)
        sense[n:n + n_eq] = 5
        active = self._active.get(key)
        if active is not None:
            sense[active] |= 1
        t0 = time.perf_counter()
        x, _, flag, info = daqp.solve(problem.H, problem.g, rows, upper, lower, sense,
                                      **self.settings)
        elapsed = time.perf_counter() - t0
        x = np.asarray(x, dtype=float)
        found = flag == 1 and bool(np.isfinite(x.sum()))   # a NaN or inf sums to one
        if found:
            lam = np.asarray(info['lam'])
            active = np.flatnonzero(lam)
            self._active[key] = active[(active < n) | (active >= n + n_eq)]
        else:
            self._active.pop(key, None)   # the next solve of this size starts from scratch
        status = _DAQP_STATUS.get(flag, f'exitflag {flag}')
        violation = max(problem.residuals(x).values()) if found else np.nan
        return QpSolution(x if found else np.full(n, np.nan), found, status,
                          int(info['iterations']), violation, np.nan, elapsed)


# DAQP's exit flags (https://darnstrom.github.io/daqp/parameters)
_DAQP_STATUS = {1: 'solved', 2: 'solved_soft', -1: 'infeasible', -2: 'cycling',
                -3: 'unbounded', -4: 'iteration_limit', -5: 'nonconvex',
                -6: 'overdetermined_initial_active_set', -7: 'time_limit', -8: 'unsupported'}


def _settings(name, config, given, keys):
    """The settings `keys` of solver `name` (see :func:`solver_settings`).

    A ConfigError names a missing or unknown one.
    """
    settings = solver_settings(name, config, given)
    unknown, missing = set(settings) - set(keys), set(keys) - set(settings)
    if unknown or missing:
        raise ConfigError(f"config/wbc.yaml ({name}): settings {', '.join(sorted(keys))} are "
                          f"needed; unknown: {', '.join(sorted(unknown)) or 'none'}, missing: "
                          f"{', '.join(sorted(missing)) or 'none'}")
    return settings


def make_solver(name, config=None):
    """The controller's QP solver called `name` in config/wbc.yaml's ``solver``.

    Its settings come from the controller config `config` (config/wbc.yaml when None).
    """
    solvers = {'proxqp': ProxQpSolver, 'daqp': DaqpSolver}
    if name not in solvers:
        raise unknown_choice('QP solver', name, solvers, where='config/wbc.yaml (solver)')
    return solvers[name](config)


class QpSolversSolver:
    """Any solver of the qpsolvers package (quadprog, daqp, ...), for cross-checks and benchmarks."""

    def __init__(self, solver='quadprog'):
        self.name = solver

    def solve(self, problem):
        """Solve `problem` with qpsolvers; returns a :class:`QpSolution`."""
        import qpsolvers
        upper, lower = np.isfinite(problem.u), np.isfinite(problem.l)
        G = np.vstack([problem.C[upper], -problem.C[lower]])   # l <= C x <= u as G x <= h
        h = np.concatenate([problem.u[upper], -problem.l[lower]])
        G, h = (G, h) if h.size else (None, None)
        lb = np.where(np.isfinite(problem.lb), problem.lb, -1e9)
        ub = np.where(np.isfinite(problem.ub), problem.ub, 1e9)
        t0 = time.perf_counter()
        x = qpsolvers.solve_qp(problem.H, problem.g, G, h, problem.A, problem.b, lb, ub,
                               solver=self.name)
        elapsed = time.perf_counter() - t0
        found = x is not None and bool(np.all(np.isfinite(x)))
        return QpSolution(x if found else np.full(problem.H.shape[0], np.nan), found,
                          'solved' if found else 'failed', 0, np.nan, np.nan, elapsed)


class ProxQpSparseSolver:
    """Sparse ProxQP on the same problem (bounds folded into the inequalities), for comparison."""

    name = 'proxqp_sparse'

    def __init__(self, eps_abs=1e-6, max_iter=300):
        self.eps_abs, self.max_iter = eps_abs, max_iter

    def solve(self, problem):
        """Solve `problem` with a fresh sparse workspace; returns a :class:`QpSolution`."""
        import scipy.sparse as sp
        n = problem.H.shape[0]
        C = sp.vstack([sp.csc_matrix(problem.C), sp.identity(n, format='csc')]).tocsc()
        l = _finite(np.concatenate([problem.l, problem.lb]))
        u = _finite(np.concatenate([problem.u, problem.ub]))
        t0 = time.perf_counter()
        qp = proxsuite.proxqp.sparse.QP(n, problem.A.shape[0], C.shape[0])
        qp.settings.eps_abs, qp.settings.eps_rel = self.eps_abs, 0.0
        qp.settings.max_iter = self.max_iter
        qp.init(sp.csc_matrix(problem.H), problem.g, sp.csc_matrix(problem.A), problem.b, C, l, u)
        qp.solve()
        elapsed = time.perf_counter() - t0
        info = qp.results.info
        x = np.array(qp.results.x)
        return QpSolution(x, info.status.name == 'PROXQP_SOLVED', info.status.name, int(info.iter),
                          float(info.pri_res), float(info.dua_res), elapsed)
