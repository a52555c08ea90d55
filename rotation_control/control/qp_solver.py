"""Solving the whole-body QP: ProxSuite with a persistent, warm-started workspace per problem size.

The number of contact points changes the QP's size; a ProxSuite workspace is allocated once per
size and reused (updated and warm-started from its previous solution) whenever that size comes
back. Tolerance and iteration cap keep a solve bounded; a solve that does not converge comes back
with ``found = False`` and the status, never an exception.
"""
import time
from dataclasses import dataclass

import numpy as np
import proxsuite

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


def _finite(a):
    return np.clip(a, -INF, INF)


class ProxQpSolver:
    """Dense ProxQP with box constraints, warm-started tick to tick.

    Args:
        eps_abs: absolute tolerance on primal and dual residuals. 1e-9 rather than 1e-6: near 1e-6
            the number of iterations, and so the solution's 7th digit, depends on where
            ProxSuite's buffers land in memory, which makes closed-loop runs differ from process
            to process. It costs warm-started solves on a roll 8 iterations instead of 5 (median),
            0.60 ms instead of 0.48.
        max_iter: iteration cap of a solve from the equality-constrained initial guess.
        warm_max_iter: iteration cap of a warm-started solve; one that does not converge within
            it is solved again from the equality-constrained guess (up to `max_iter`).
    """

    name = 'proxqp'

    def __init__(self, eps_abs=1e-9, max_iter=300, warm_max_iter=50):
        self.eps_abs, self.max_iter, self.warm_max_iter = eps_abs, max_iter, warm_max_iter
        self._workspaces = {}

    def _workspace(self, problem):
        key = (problem.H.shape[0], problem.A.shape[0], problem.C.shape[0])
        qp = self._workspaces.get(key)
        fresh = qp is None
        if fresh:
            qp = proxsuite.proxqp.dense.QP(*key, True)
            qp.settings.eps_abs = self.eps_abs
            qp.settings.eps_rel = 0.0
            qp.settings.max_iter = self.max_iter
            qp.settings.verbose = False
            self._workspaces[key] = qp
        return qp, fresh

    def solve(self, problem):
        """Solve `problem` (a WbcProblem or TorqueFreeProblem); returns a :class:`QpSolution`."""
        qp, fresh = self._workspace(problem)
        args = (problem.H, problem.g, problem.A, problem.b, problem.C, _finite(problem.l),
                _finite(problem.u), _finite(problem.lb), _finite(problem.ub))
        t0 = time.perf_counter()
        if fresh:
            qp.settings.initial_guess = proxsuite.proxqp.InitialGuess.EQUALITY_CONSTRAINED_INITIAL_GUESS
            qp.init(*args)
        else:
            # Warm: the previous tick's primal and dual solution, but ProxQP's penalty
            # parameters back at their defaults. Kept from the previous solve they can be far
            # from what this tick needs: a roll's warm solves then took up to ~3000 iterations
            # where a cold start takes 50 (see `rotation-control bench wbc`).
            qp.settings.initial_guess = proxsuite.proxqp.InitialGuess.WARM_START_WITH_PREVIOUS_RESULT
            qp.settings.max_iter = self.warm_max_iter
            settings = qp.settings
            qp.update(*args, mu_eq=settings.default_mu_eq, mu_in=settings.default_mu_in,
                      rho=settings.default_rho)
        qp.solve()
        if not fresh and qp.results.info.status.name != 'PROXQP_SOLVED':
            # A warm start from a very different tick can stall ProxQP or make it report the
            # problem infeasible: once more from the equality-constrained initial guess.
            qp.settings.initial_guess = proxsuite.proxqp.InitialGuess.EQUALITY_CONSTRAINED_INITIAL_GUESS
            qp.settings.max_iter = self.max_iter
            qp.init(*args)
            qp.solve()
        elapsed = time.perf_counter() - t0
        info = qp.results.info
        status = info.status.name
        x = np.array(qp.results.x)
        found = status == 'PROXQP_SOLVED' and bool(np.all(np.isfinite(x)))
        return QpSolution(x, found, status, int(info.iter), float(info.pri_res),
                          float(info.dua_res), elapsed)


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
