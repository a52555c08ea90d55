# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The torque-free whole-body QP assembled in one compiled call: the controller's fast path.

:func:`~rotation_control.control.torque_elimination.build_torque_free_problem` assembles the QP
over y = (gamma, a, lambda) from the objectives' terms, one numpy call at a time; on this 2-core
machine that costs about 0.4 ms per pass, mostly in calling numpy. For the objectives of
config/wbc.yaml the rows are known in advance, and this module assembles the same matrices in
one numba call from what each objective computes per tick (its ``target``):

    momentum (Eqs. 3, 4)   Ag a = b_m                        on a,          weights w_m per row
    any other objective    R a = b_R (its terms' rows)       on a only,     weight w_R
    pose (Eqs. 5, 6)       tau = tau_d                       on tau,        weight w_p
    blend (Eq. 7)          (tau_a - tau_b) gamma - tau = -tau_b  on (tau, gamma), weight w_b
    zero work (Section V)  h J a = -J v                      on a,          weight Wv
    regularization         a, tau, gamma, lambda = 0                        small weights

with tau = K z + t0 substituted, z = (a, lambda), K = [M_a, -J_a^T], t0 = h_a (see
:mod:`~rotation_control.control.torque_elimination` for the derivation). The tau terms are
diagonal with scalar weights, so with D = w_p + w_b + w_tau, the linear part
g_t = -(w_p tau_d + w_b tau_b) and the blend's coupling c = -w_b (tau_a - tau_b):

    H_zz += D K^T K,   g_z += K^T (g_t + D t0),   H_gamma,z += c^T K,   g_gamma += c^T t0.

:class:`TorqueFreeAssembler` uses the kernel when the controller's objectives include these (with
scalar weights on the tau terms) and every other objective's terms are rows on the accelerations
alone (contact-independent); otherwise the term-by-term builder. The tests check that both give
the same QP on the ticks of a recorded roll.
"""
import numpy as np

from rotation_control._jit import njit
from rotation_control.control.objectives.blend_tracker import BlendObjective
from rotation_control.control.objectives.momentum import (AngularMomentumObjective,
                                                          LinearMomentumObjective)
from rotation_control.control.objectives.pose_tracker import PoseObjective
from rotation_control.control.objectives.zero_work import (ForceRegularizationObjective,
                                                           RegularizationObjective,
                                                           ZeroWorkObjective)
from rotation_control.control.torque_elimination import (TorqueFreeProblem,
                                                         build_torque_free_problem)
from rotation_control.control.actuator_limits import torque_bounds
from rotation_control.control.wbc_problem import joint_acceleration_bounds

# the objective types the kernel knows, each exactly once
KNOWN = (LinearMomentumObjective, AngularMomentumObjective, PoseObjective, BlendObjective,
         ZeroWorkObjective, RegularizationObjective, ForceRegularizationObjective)


@njit
def assemble(M, h, J, v, dt, rows, rows_b, rows_w, extra, extra_b, extra_w, tau_d, pose_w,
             blend_d, tau_b, blend_w, zero_work_w, reg_a, reg_tau, reg_gamma, reg_lam, mu, tau_lo,
             tau_hi, a_lo, a_hi):
    """The torque-free QP's (H, g, A, b, C, l, u, lb, ub, T) over y = (gamma, a, lambda).

    Args:
        M, h: joint-space inertia (symmetric) and nonlinear effects, shapes (nv, nv), (nv,).
        J: contact point Jacobians, stacked rows (t1, t2, n) per point, shape (3P, nv).
        v, dt: velocity and control period of the zero-work rows.
        rows, rows_b, rows_w: the rows on a of the momentum objectives: Ag, shape (6, nv), their
            right-hand side (6,) and weights (6,) (zero for a half without a target).
        extra, extra_b, extra_w: the rows on a of any other objective, R (r, nv) (r may be 0),
            their right-hand side (r,) and one weight.
        tau_d, pose_w: Eq. 6's torques and the pose weight (0 without a pose).
        blend_d, tau_b, blend_w: tau_a - tau_b, tau_b and the blend weight (0 without a blend).
        zero_work_w: Wv. reg_a, reg_tau, reg_gamma, reg_lam: the regularization weights.
        mu: friction coefficient of the pyramid rows.
        tau_lo, tau_hi: torque bounds, the actuators' envelope at the present speed, (na,).
        a_lo, a_hi: bounds on the joint accelerations, shape (na,).
    """
    nv = M.shape[0]
    na = nv - 6
    m = J.shape[0]
    npoints = m // 3
    ny = 1 + nv + m
    lam0 = 1 + nv
    # tau = T y + t0: K = [M_a, -J_a^T] after a zero column for gamma
    T = np.zeros((na, ny))
    for i in range(na):
        for k in range(nv):
            T[i, 1 + k] = M[6 + i, k]
        for r in range(m):
            T[i, lam0 + r] = -J[r, 6 + i]
    K = np.ascontiguousarray(T[:, 1:])
    t0 = h[6:]
    D = pose_w + blend_w + reg_tau
    H = np.zeros((ny, ny))
    g = np.zeros(ny)
    # the tau terms, substituted
    H[1:, 1:] = D * np.dot(K.T, K)
    lin = np.empty(na)
    c = np.empty(na)
    g_gamma = 0.0
    h_gamma = reg_gamma
    for i in range(na):
        lin[i] = -(pose_w * tau_d[i] + blend_w * tau_b[i]) + D * t0[i]
        c[i] = -blend_w * blend_d[i]
        g_gamma += blend_w * blend_d[i] * tau_b[i] + c[i] * t0[i]
        h_gamma += blend_w * blend_d[i] * blend_d[i]
    cK = np.dot(c, K)
    gz = np.dot(lin, K)
    H[0, 0] = h_gamma
    g[0] = g_gamma
    for k in range(nv + m):
        H[0, 1 + k] = cK[k]
        H[1 + k, 0] = cK[k]
        g[1 + k] = gz[k]
    # the rows on a (momentum and others) and the zero-work rows
    WR = np.empty((rows.shape[0], nv))
    for r in range(rows.shape[0]):
        for k in range(nv):
            WR[r, k] = rows_w[r] * rows[r, k]
    Jv = np.dot(J, v)
    H_aa = np.dot(rows.T, WR) + (zero_work_w * dt * dt) * np.dot(J.T, J)
    g_a = (zero_work_w * dt) * np.dot(J.T, Jv) - np.dot(WR.T, rows_b)
    if extra.shape[0]:
        H_aa += extra_w * np.dot(extra.T, extra)
        g_a -= extra_w * np.dot(extra.T, extra_b)
    for i in range(nv):
        for k in range(nv):
            H[1 + i, 1 + k] += H_aa[i, k]
        H[1 + i, 1 + i] += reg_a
        g[1 + i] += g_a[i]
    for r in range(m):
        H[lam0 + r, lam0 + r] += reg_lam
    # Eq. 2's floating-base rows: M_b a - J_b^T lambda = -h_b
    A = np.zeros((6, ny))
    b = np.empty(6)
    for r in range(6):
        for k in range(nv):
            A[r, 1 + k] = M[r, k]
        for s in range(m):
            A[r, lam0 + s] = -J[s, r]
        b[r] = -h[r]
    # friction pyramid rows (+-1 on a tangent, -mu on the normal) <= 0, then the effort limits
    n_friction = 4 * npoints
    C = np.zeros((n_friction + na, ny))
    l = np.empty(n_friction + na)
    u = np.empty(n_friction + na)
    for p in range(npoints):
        col = lam0 + 3 * p
        for j in range(4):
            row = 4 * p + j
            C[row, col + j // 2] = 1.0 if j % 2 == 0 else -1.0
            C[row, col + 2] = -mu
            l[row] = -np.inf
            u[row] = 0.0
    for i in range(na):
        C[n_friction + i, :] = T[i, :]
        l[n_friction + i] = tau_lo[i] - t0[i]
        u[n_friction + i] = tau_hi[i] - t0[i]
    # bounds: 0 <= gamma <= 1, the joints' accelerations, lambda_N >= 0
    lb = np.full(ny, -np.inf)
    ub = np.full(ny, np.inf)
    lb[0], ub[0] = 0.0, 1.0
    for i in range(na):
        lb[7 + i] = a_lo[i]
        ub[7 + i] = a_hi[i]
    for p in range(npoints):
        lb[lam0 + 3 * p + 2] = 0.0
    return H, g, A, b, C, l, u, lb, ub, T


class TorqueFreeAssembler:
    """Builds the torque-free QP for a fixed list of objectives: compiled when it can.

    Args:
        objectives: the controller's objectives (see control/objectives).
    """

    def __init__(self, objectives):
        self.objectives = objectives
        self.by_type = {type(o): o for o in objectives}
        # objectives the kernel takes as plain rows on a (each must say so per tick, see build)
        self.others = [o for o in objectives if type(o) not in KNOWN]
        self._no_rows = None
        self.compiled = (len(objectives) == len(self.by_type) and set(KNOWN) <= set(self.by_type)
                         and all(not getattr(o, 'uses_points', True) for o in self.others)
                         and all(np.isscalar(self.by_type[t].weight)
                                 for t in (PoseObjective, BlendObjective, ZeroWorkObjective,
                                           ForceRegularizationObjective)))
        if self.compiled:
            lin, ang = self.by_type[LinearMomentumObjective], self.by_type[AngularMomentumObjective]
            self._momentum_w = {}
            for on_lin in (False, True):
                for on_ang in (False, True):
                    w = np.zeros(6)
                    w[:3] = lin.weight if on_lin else 0.0
                    w[3:] = ang.weight if on_ang else 0.0
                    self._momentum_w[on_lin, on_ang] = w

    def build(self, ctx):
        """The :class:`~rotation_control.control.torque_elimination.TorqueFreeProblem` of `ctx`."""
        if not self.compiled:
            return build_torque_free_problem(ctx, self.objectives)
        fixed = ctx.fixed
        if not (isinstance(fixed, _Targets) and fixed.assembler is self):
            fixed = self._targets(ctx)
            if fixed is None:   # another objective's terms are not rows on a alone
                ctx.fixed = None
                return build_torque_free_problem(ctx, self.objectives)
            ctx.fixed = fixed
        robot, vs = ctx.robot, ctx.vars
        by_type = self.by_type
        reg = by_type[RegularizationObjective].weights
        a_lo, a_hi = joint_acceleration_bounds(ctx)
        tau_lo, tau_hi = torque_bounds(ctx)
        H, g, A, b, C, l, u, lb, ub, T = assemble(
            ctx.M, ctx.h, ctx.points.stacked_jacobian(), ctx.v, ctx.dt, ctx.Ag, fixed.rows_b,
            fixed.rows_w, fixed.extra, fixed.extra_b, fixed.extra_w, fixed.tau_d, fixed.pose_w,
            fixed.blend_d, fixed.tau_b,
            fixed.blend_w, float(by_type[ZeroWorkObjective].weight), float(reg[0]),
            float(reg[1]), float(reg[2]), float(by_type[ForceRegularizationObjective].weight),
            float(robot.friction), tau_lo, tau_hi, a_lo, a_hi)
        return TorqueFreeProblem(H, g, A, b, C, l, u, lb, ub, vs, T, ctx.h[6:], ctx,
                                 self.objectives)

    def _targets(self, ctx):
        """The contact-independent inputs of the kernel (shared by both passes of a tick).

        Or None when another objective's terms are not rows on the accelerations alone.
        """
        by_type, na = self.by_type, ctx.vars.na
        lin = by_type[LinearMomentumObjective].target(ctx)
        ang = by_type[AngularMomentumObjective].target(ctx)
        zero3 = np.zeros(3)
        rows_b = np.concatenate((zero3 if lin is None else lin, zero3 if ang is None else ang))
        rows_w = self._momentum_w[lin is not None, ang is not None]
        extra = self._extra_rows(ctx)
        if extra is None:
            return None
        pose, blend = by_type[PoseObjective], by_type[BlendObjective]
        tau_d = pose.target(ctx)
        blend_target = blend.target(ctx)
        zeros = np.zeros(na)
        blend_d, tau_b = (zeros, zeros) if blend_target is None else blend_target
        return _Targets(self, rows_b, rows_w, *extra, zeros if tau_d is None else tau_d,
                        0.0 if tau_d is None else float(pose.weight),
                        blend_d, tau_b, 0.0 if blend_target is None else float(blend.weight))

    def _extra_rows(self, ctx):
        """(R, b_R, w_R) of the other objectives' rows on a (none: zero rows).

        Or None when one of their terms is not a row on a alone. An objective with ``rows(ctx)`` ->
        (R, b) and a scalar weight gives them directly; otherwise its terms are read.
        """
        if not self.others:
            if self._no_rows is None:
                self._no_rows = (np.zeros((0, ctx.robot.nv)), np.zeros(0), 0.0)
            return self._no_rows
        if len(self.others) == 1 and hasattr(self.others[0], 'rows') \
                and np.isscalar(self.others[0].weight):
            R, b_R = self.others[0].rows(ctx)
            return R, b_R, float(self.others[0].weight)
        terms = [t for o in self.others for t in o.terms(ctx)]
        if any(t.cols != ctx.vars.a or t.A is None for t in terms):
            return None
        # one weight per block: scale each term's rows by sqrt(w) (weights are >= 0)
        R = np.vstack([t.A * np.sqrt(t.w if np.isscalar(t.w) else t.w[:, None]) for t in terms])
        b_R = np.concatenate([t.b * np.sqrt(t.w) for t in terms])
        return R, b_R, 1.0


class _Targets:
    """What the objectives give the kernel at one tick (``ctx.fixed`` of the compiled path)."""

    __slots__ = ('assembler', 'rows_b', 'rows_w', 'extra', 'extra_b', 'extra_w', 'tau_d',
                 'pose_w', 'blend_d', 'tau_b', 'blend_w')

    def __init__(self, assembler, rows_b, rows_w, extra, extra_b, extra_w, tau_d, pose_w,
                 blend_d, tau_b, blend_w):
        self.assembler, self.rows_b, self.rows_w = assembler, rows_b, rows_w
        self.extra, self.extra_b, self.extra_w = extra, extra_b, extra_w
        self.tau_d, self.pose_w, self.blend_d, self.tau_b = tau_d, pose_w, blend_d, tau_b
        self.blend_w = blend_w
