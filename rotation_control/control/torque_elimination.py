"""The whole-body QP without its torques: Eq. 2's joint rows substituted, Section V.

The dynamics (Eq. 2) have one row per joint that holds the joint's torque alone,

    tau = M_a a + h_a - J_a^T lambda        (M_a, h_a, J_a: the actuated rows of M, h and J),

so tau is an affine function tau = T y + t0 of the other unknowns y = (gamma, a, lambda). With it
substituted, the QP has nv + 1 + 3P variables instead of nv + na + 1 + 3P, the six floating-base
rows of Eq. 2 as its only equalities, and the effort limits as general inequalities on T y. It is
the same problem: its optimum y* gives the full one as x* = (T y* + t0, y*).
ProxQP solves it in about half the time (``rotation-control bench wbc`` reports both).

With H, g split into the torques t (the leading block of x, see qp_variables) and the rest y:

    H_y = H_yy + H_yt T + T^T H_ty + T^T H_tt T,    g_y = g_y + T^T g_t + (H_yt + T^T H_tt) t0.
"""
from dataclasses import dataclass

import numpy as np

from rotation_control.control.wbc_problem import QpMatrices


@dataclass
class TorqueFreeProblem(QpMatrices):
    """The QP of a :class:`~rotation_control.control.wbc_problem.WbcProblem` over
    y = (gamma, a, lambda): x without its leading tau block.

    ``full`` is the problem it came from; ``T`` and ``t0`` give the torques. Its inequalities
    are the friction pyramid rows, then the effort limits on T y + t0.
    """

    full: object
    T: np.ndarray
    t0: np.ndarray

    @property
    def vars(self):
        """The full problem's variable layout."""
        return self.full.vars

    def expand(self, y):
        """The full decision vector x = (tau, gamma, a, lambda) of a solution y."""
        return np.concatenate([self.T @ y + self.t0, y])

    def reduce(self, x):
        """y of a full decision vector x (its tau block dropped)."""
        return x[self.full.vars.na:]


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
                             problem.lb[na:], problem.ub[na:], problem, T, t0)
