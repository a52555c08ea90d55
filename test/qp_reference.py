# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""An independent builder of the controller's torque-free QP, for the tests' cross-checks only.

It builds the QP over y = (gamma, a, lambda) from the objectives' terms without forming the full
QP first: the contact-free objectives' block with tau = K z + t0 substituted (z = (a, lambda),
K = [M_a, -J_a^T], t0 = h_a), the contact objectives added over y directly. The controller gets
the same QP from the compiled kernel (control/torque_free_assembly.py) or by eliminating tau
from the full QP (control/torque_elimination.py); the tests check all three against each other.

With H, g of the contact-free block split into the torques t and the rest:

    H_y = H_yy + H_yt T + T^T H_ty + T^T H_tt T,    g_y = g_y + T^T g_t + (H_yt + T^T H_tt) t0.
"""
from dataclasses import dataclass

import numpy as np

from rotation_control.control.actuator_limits import torque_bounds
from rotation_control.control.torque_elimination import TorqueFreeProblem
from rotation_control.control.wbc_problem import (FRICTION_ROWS, _accumulate,
                                                  _friction_rows, fixed_block,
                                                  joint_acceleration_bounds)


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
    """The :class:`TorqueSplit` of a FixedBlock."""
    H, g = fixed.H, fixed.g
    if np.count_nonzero(H[na + 1:, :na]):
        raise ValueError('the torque-free QP needs objectives that couple tau with gamma '
                         'alone, not with the accelerations (see control/objectives)')
    H_tt = H[:na, :na]
    d = H_tt.diagonal().copy()
    diagonal = d if np.count_nonzero(H_tt) == np.count_nonzero(d) else None
    return TorqueSplit(H_tt, g[:na], H[na, :na], H[na:, na:], g[na:], diagonal)


def _bounds_template(nv, npoints):
    """lb, ub over y with what does not change from tick to tick.

    0 <= gamma <= 1 and lambda_N >= 0 (the joint accelerations' bounds are written per tick).
    """
    n = 1 + nv + 3 * npoints
    lb, ub = np.full(n, -np.inf), np.full(n, np.inf)
    lb[0], ub[0] = 0.0, 1.0
    lb[1 + nv + 2::3] = 0.0
    return lb, ub


def build_torque_free_problem(ctx, objectives):
    """The :class:`TorqueFreeProblem` of context `ctx` and `objectives`, built from the terms.

    The same QP as ``eliminate_torques(build_problem(ctx, objectives))``: the contact-free
    objectives' block (made anew, whatever ``ctx.fixed`` holds) with
    tau = K z + t0 substituted, z = (a, lambda), K = [M_a, -J_a^T], t0 = h_a; the contact
    objectives added over y directly.
    """
    vs, robot = ctx.vars, ctx.robot
    na, nv, npoints = vs.na, vs.nv, vs.npoints
    ny = vs.n - na
    fixed = fixed_block(ctx, objectives)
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
    lb, ub = _bounds_template(nv, npoints)
    lb[7:1 + nv], ub[7:1 + nv] = joint_acceleration_bounds(ctx)
    return TorqueFreeProblem(H, g, A, -ctx.h[:6], C, l, u, lb, ub, vs, T, t0, ctx, objectives)
