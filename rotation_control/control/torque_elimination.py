# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The whole-body QP without its torques: Eq. 2's joint rows substituted, Section V.

The dynamics (Eq. 2) have one row per joint that holds the joint's torque alone,

    tau = M_a a + h_a - J_a^T lambda        (M_a, h_a, J_a: the actuated rows of M, h and J),

so tau is an affine function tau = T y + t0 of the other unknowns y = (gamma, a, lambda). With it
substituted, the QP has nv + 1 + 3P variables instead of nv + na + 1 + 3P, the six floating-base
rows of Eq. 2 as its only equalities, and the effort limits as general inequalities on T y. It is
the same problem: its optimum y* gives the full one as x* = (T y* + t0, y*).
ProxQP solves it in about two thirds of the time (``rotation-control bench wbc`` reports both).

:func:`build_torque_free_problem` builds it from the objectives' terms without forming the full
QP first, and :func:`eliminate_torques` from a full QP's matrices; the controller's compiled fast
path (control/torque_free_assembly.py) falls back to the first, and the tests check that all
three give the same problem.

With H, g split into the torques t (the leading block of x, see qp_variables) and the rest y:

    H_y = H_yy + H_yt T + T^T H_ty + T^T H_tt T,    g_y = g_y + T^T g_t + (H_yt + T^T H_tt) t0.
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from rotation_control.control.actuator_limits import torque_bounds
from rotation_control.control.wbc_problem import (FRICTION_ROWS, FixedBlock, QpMatrices,
                                                  _accumulate, _friction_rows, build_problem,
                                                  fixed_block, joint_acceleration_bounds)


@dataclass
class TorqueFreeProblem(QpMatrices):
    """The whole-body QP over y = (gamma, a, lambda).

    X = (tau, gamma, a, lambda) without its leading tau block.

    Its inequalities are the friction pyramid rows, then the effort limits on T y + t0. ``T`` and
    ``t0`` give the torques; ``full`` is the full WbcProblem (built on first use when this one
    was built directly).
    """

    vars: object      # the full problem's QpVariables
    T: np.ndarray
    t0: np.ndarray
    context: object = None
    objectives: list = None
    source: object = None

    @property
    def full(self):
        """The full :class:`~rotation_control.control.wbc_problem.WbcProblem` of the same tick."""
        if self.source is None:
            self.source = build_problem(self.context, self.objectives)
        return self.source

    def expand(self, y):
        """The full decision vector x = (tau, gamma, a, lambda) of a solution y."""
        return np.concatenate([self.T @ y + self.t0, y])

    def reduce(self, x):
        """y of a full decision vector x (its tau block dropped)."""
        return x[self.vars.na:]


def eliminate_torques(problem):
    """The :class:`TorqueFreeProblem` of a full WbcProblem (x = (tau, gamma, a, lambda))."""
    na = problem.vars.na
    joint_rows = problem.A[6:]
    if not np.array_equal(joint_rows[:, :na], -np.eye(na)):
        raise ValueError('eliminate_torques needs the joint rows of Eq. 2 as [-I, 0, M_a, -J_a^T]')
    # joint rows: -tau + A_y y = b  ->  tau = A_y y - b
    T = joint_rows[:, na:]
    t0 = -problem.b[6:]
    H, g = problem.H, problem.g
    H_tt, H_yt = H[:na, :na], H[na:, :na]
    cross = H_yt @ T
    Hy = H[na:, na:] + cross + cross.T + T.T @ (H_tt @ T)
    gy = g[na:] + T.T @ (g[:na] + H_tt @ t0) + H_yt @ t0
    C = np.vstack([problem.C[:, na:], T])
    l = np.concatenate([problem.l, problem.lb[:na] - t0])
    u = np.concatenate([problem.u, problem.ub[:na] - t0])
    return TorqueFreeProblem(Hy, gy, problem.A[:6, na:], problem.b[:6], C, l, u,
                             problem.lb[na:], problem.ub[na:], problem.vars, T, t0,
                             problem.context, None, problem)


@dataclass(frozen=True)
class TorqueSplit:
    """A FixedBlock's objective split into its torque part and the rest, for the substitution.

    Over x's prefix (tau, gamma, a): H_tt, g_t on tau; H_gt, the gamma-tau coupling (the blend
    objective's); H_y, g_y over (gamma, a). ``diagonal`` is diag(H_tt) when H_tt is diagonal
    (every objective of config/wbc.yaml), else None.
    """

    H_tt: np.ndarray
    g_t: np.ndarray
    H_gt: np.ndarray
    H_y: np.ndarray
    g_y: np.ndarray
    diagonal: np.ndarray


def torque_split(fixed, na):
    """The :class:`TorqueSplit` of a FixedBlock, kept on it (both passes of a tick share it)."""
    if fixed.split is None:
        H, g = fixed.H, fixed.g
        if np.count_nonzero(H[na + 1:, :na]):
            raise ValueError('the torque-free QP needs objectives that couple tau with gamma '
                             'alone, not with the accelerations (see control/objectives)')
        H_tt = H[:na, :na]
        d = H_tt.diagonal().copy()
        diagonal = d if np.count_nonzero(H_tt) == np.count_nonzero(d) else None
        fixed.split = TorqueSplit(H_tt, g[:na], H[na, :na], H[na:, na:], g[na:], diagonal)
    return fixed.split


@lru_cache(maxsize=64)
def _bounds_template(nv, npoints):
    """lb, ub over y with what does not change from tick to tick.

    0 <= gamma <= 1 and lambda_N >= 0 (read-only; the joint accelerations' bounds are written per
    tick).
    """
    n = 1 + nv + 3 * npoints
    lb, ub = np.full(n, -np.inf), np.full(n, np.inf)
    lb[0], ub[0] = 0.0, 1.0
    lb[1 + nv + 2::3] = 0.0
    lb.flags.writeable = ub.flags.writeable = False
    return lb, ub


def build_torque_free_problem(ctx, objectives):
    """The :class:`TorqueFreeProblem` of context `ctx` and `objectives`, built from the terms.

    The same QP as ``eliminate_torques(build_problem(ctx, objectives))``: the contact-free
    objectives' block (shared with the full QP and the other pass through ``ctx.fixed``) with
    tau = K z + t0 substituted, z = (a, lambda), K = [M_a, -J_a^T], t0 = h_a; the contact
    objectives added over y directly.
    """
    vs, robot = ctx.vars, ctx.robot
    na, nv, npoints = vs.na, vs.nv, vs.npoints
    ny = vs.n - na
    fixed = ctx.fixed
    if not isinstance(fixed, FixedBlock) or fixed.objectives is not objectives:
        fixed = fixed_block(ctx, objectives)
        if ctx.fixed is None:   # kept for the tick's other pass (not over another builder's)
            ctx.fixed = fixed
    split = torque_split(fixed, na)
    J = ctx.points.stacked_jacobian()               # (3P, nv)
    T = np.zeros((na, ny))                            # tau = T y + t0 (nothing on gamma)
    T[:, 1:1 + nv] = ctx.M[6:]
    T[:, 1 + nv:] = -J[:, 6:].T
    K, t0 = T[:, 1:], ctx.h[6:]
    H, g = np.zeros((ny, ny)), np.zeros(ny)
    H[:1 + nv, :1 + nv] = split.H_y
    g[:1 + nv] = split.g_y
    if split.diagonal is None:
        HK, Ht0 = split.H_tt @ K, split.H_tt @ t0
    else:
        HK, Ht0 = split.diagonal[:, None] * K, split.diagonal * t0
    H[1:, 1:] += np.dot(K.T, HK)
    cross = split.H_gt @ K
    H[0, 1:] += cross
    H[1:, 0] += cross
    g[1:] += K.T @ (split.g_t + Ht0)
    g[0] += split.H_gt @ t0
    terms = list(fixed.terms)
    for objective in objectives:
        if getattr(objective, 'uses_points', True):
            _accumulate(H, g, objective.terms(ctx), terms, offset=na)
    # Eq. 2's floating-base rows: M_b a - J_b^T lambda = -h_b
    A = np.zeros((6, ny))
    A[:, 1:1 + nv] = ctx.M[:6]
    A[:, 1 + nv:] = -J[:, :6].T
    friction = FRICTION_ROWS * npoints
    C = np.zeros((friction + na, ny))
    C[:friction, 1 + nv:] = _friction_rows(npoints, robot.friction)
    C[friction:] = T
    l = np.empty(friction + na)
    u = np.empty(friction + na)
    l[:friction], u[:friction] = -np.inf, 0.0
    tau_lo, tau_hi = torque_bounds(ctx)   # the actuators' envelope at the present speed
    np.subtract(tau_lo, t0, out=l[friction:])
    np.subtract(tau_hi, t0, out=u[friction:])
    lb, ub = (bound.copy() for bound in _bounds_template(nv, npoints))
    lb[7:1 + nv], ub[7:1 + nv] = joint_acceleration_bounds(ctx)
    return TorqueFreeProblem(H, g, A, -ctx.h[:6], C, l, u, lb, ub, vs, T, t0, ctx, objectives)
