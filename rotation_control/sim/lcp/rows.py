# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Constraint rows of Eq. 8: Jacobian J, bias, bounds (lambda_lo, lambda_hi) per row.

Unknowns are impulses lambda [N s] over one step h. Each row i has a post-step constraint
velocity w_i = J_i v+ + b_i [m/s or rad/s] and the complementarity of Eq. 8:
    lambda_lo < lambda_i < lambda_hi  ->  w_i = 0;   lambda_i = lambda_lo -> w_i >= 0;
    lambda_i = lambda_hi -> w_i <= 0.

Contact point c with terrain normal n and gap phi gives three rows:
    normal:   J_n = n^T J_p,  b = max(phi, 0) / h,  bounds [0, inf)   (speculative: a point
              phi above the ground may close its gap within the step but not pass it);
    friction: J_t = t^T J_p for t1, t2,  b = 0,  bounds [-mu lambda_n, +mu lambda_n]
              (the Coulomb cone replaced by a four-sided pyramid, |f_t1|, |f_t2| <= mu f_n,
              with t1 along the point's tangential free velocity so that a sliding contact gets
              exactly mu f_n against its slip; when still, t1 is world x projected on the plane).
Joint-limit rows: +-e_k with the gap to the limit, bounds [0, inf).
J_p = J_lin - [p]x J_ang (world-frame joint Jacobian of pinocchio, masked to the joint's support).
A candidate is kept when it can touch within the step: phi < slop + 1.5 h max(0, -v_n_free).
"""
from __future__ import annotations

import numpy as np

from rotation_control._jit import njit


@njit
def _tangents(n: np.ndarray, v_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    speed = np.sqrt(np.sum(v_t * v_t))
    if speed > 1e-6:
        t1 = v_t / speed
    else:
        ref = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        t1 = ref - (ref @ n) * n
        t1 /= np.sqrt(np.sum(t1 * t1))
    t2 = np.cross(n, t1)
    return t1, t2


@njit
def contact_rows(position: np.ndarray, normal: np.ndarray, phi: np.ndarray, joint: np.ndarray,
                 jacobian_world: np.ndarray, support: np.ndarray, v_free: np.ndarray, h: float,
                 mu: float, slop: float) -> tuple[np.ndarray, ...]:
    """Rows for the contacts; returns (J, bias, lo, hi, normal_of, mu_row, contact, direction).

    Args:
        position: contact points on the robot [m], shape (C, 3).
        normal: terrain normals, shape (C, 3).
        phi: gaps [m], shape (C,).
        joint: joint moving each point, shape (C,).
        jacobian_world: pinocchio ``data.J`` (world frame, after computeJointJacobians), (6, nv).
        support: :attr:`JointTree.support`, shape (nj, nv).
        v_free: generalized velocity after the step without contact impulses, shape (nv,).
        h: step [s]. mu: friction coefficient [-]. slop: gap kept as touching [m].
    Rows come in triples (normal, t1, t2) per kept contact; ``contact`` maps a row to its
    candidate index and ``direction`` gives its world direction.
    """
    n_c, nv = phi.shape[0], v_free.shape[0]
    jac = np.zeros((3 * n_c, nv))
    bias = np.zeros(3 * n_c)
    lo = np.zeros(3 * n_c)
    hi = np.full(3 * n_c, np.inf)
    normal_of = np.full(3 * n_c, -1, dtype=np.int64)
    mu_row = np.zeros(3 * n_c)
    contact = np.zeros(3 * n_c, dtype=np.int64)
    direction = np.zeros((3 * n_c, 3))
    # spatial velocity (at the world origin) of every joint: (v_O, omega) = (mask_j * J) v_free
    n_joints = support.shape[0]
    twist = np.zeros((n_joints, 6))
    for j in range(n_joints):
        for k in range(nv):
            if support[j, k] != 0.0:
                for a in range(6):
                    twist[j, a] += jacobian_world[a, k] * v_free[k]
    jp = np.zeros((3, nv))
    v_point = np.zeros(3)
    m = 0
    for c in range(n_c):
        p, n, mask, tw = position[c], normal[c], support[joint[c]], twist[joint[c]]
        v_point[0] = tw[0] + tw[4] * p[2] - tw[5] * p[1]  # v_p = v_O + omega x p
        v_point[1] = tw[1] + tw[5] * p[0] - tw[3] * p[2]
        v_point[2] = tw[2] + tw[3] * p[1] - tw[4] * p[0]
        v_n = v_point[0] * n[0] + v_point[1] * n[1] + v_point[2] * n[2]
        if phi[c] >= slop + 1.5 * h * max(0.0, -v_n):
            continue
        # point Jacobian J_p = mask * (J_lin + J_ang x p)
        for k in range(nv):
            if mask[k] != 0.0:
                lx, ly, lz = jacobian_world[0, k], jacobian_world[1, k], jacobian_world[2, k]
                wx, wy, wz = jacobian_world[3, k], jacobian_world[4, k], jacobian_world[5, k]
                jp[0, k] = lx + wy * p[2] - wz * p[1]
                jp[1, k] = ly + wz * p[0] - wx * p[2]
                jp[2, k] = lz + wx * p[1] - wy * p[0]
            else:
                jp[0, k] = jp[1, k] = jp[2, k] = 0.0
        t1, t2 = _tangents(n, v_point - v_n * n)
        for a in range(3):
            direction[m, a], direction[m + 1, a], direction[m + 2, a] = n[a], t1[a], t2[a]
        for r in range(3):
            contact[m + r] = c
            for k in range(nv):
                jac[m + r, k] = (direction[m + r, 0] * jp[0, k] + direction[m + r, 1] * jp[1, k]
                                 + direction[m + r, 2] * jp[2, k])
        bias[m] = max(phi[c], 0.0) / h
        normal_of[m + 1], normal_of[m + 2] = m, m
        mu_row[m + 1], mu_row[m + 2] = mu, mu
        lo[m + 1], lo[m + 2] = -np.inf, -np.inf
        m += 3
    return (jac[:m], bias[:m], lo[:m], hi[:m], normal_of[:m], mu_row[:m], contact[:m],
            direction[:m])


@njit
def limit_rows(q_joint: np.ndarray, v_free_joint: np.ndarray, lower: np.ndarray,
               upper: np.ndarray, h: float, slop: float, v_offset: int, nv: int
               ) -> tuple[np.ndarray, ...]:
    """Joint-limit rows; returns (J, bias, gap, joint index, side 0 lower / 1 upper)."""
    na = q_joint.shape[0]
    jac = np.zeros((2 * na, nv))
    bias = np.zeros(2 * na)
    gap = np.zeros(2 * na)
    which = np.zeros(2 * na, dtype=np.int64)
    side = np.zeros(2 * na, dtype=np.int64)
    m = 0
    for a in range(na):
        for s in range(2):
            sign = 1.0 if s == 0 else -1.0
            g = q_joint[a] - lower[a] if s == 0 else upper[a] - q_joint[a]
            if not np.isfinite(g) or g >= slop + 1.5 * h * max(0.0, -sign * v_free_joint[a]):
                continue
            jac[m, v_offset + a] = sign
            bias[m] = max(g, 0.0) / h
            gap[m], which[m], side[m] = g, a, s
            m += 1
    return jac[:m], bias[:m], gap[:m], which[:m], side[:m]


@njit
def stack_rows(c_jac: np.ndarray, c_bias: np.ndarray, c_lo: np.ndarray, c_hi: np.ndarray,
               c_normal_of: np.ndarray, c_mu: np.ndarray, c_dir: np.ndarray, c_phi: np.ndarray,
               c_warm_world: np.ndarray, l_jac: np.ndarray, l_bias: np.ndarray,
               l_gap: np.ndarray, l_warm: np.ndarray) -> tuple[np.ndarray, ...]:
    """Contact rows then limit rows, with warm starts and gaps (inf on friction rows)."""
    mc, ml, nv = c_jac.shape[0], l_jac.shape[0], c_jac.shape[1]
    m = mc + ml
    jac = np.empty((m, nv))
    bias, lo, hi, mu, warm, gap = (np.empty(m), np.zeros(m), np.full(m, np.inf), np.zeros(m),
                                   np.empty(m), np.full(m, np.inf))
    normal_of = np.full(m, -1, dtype=np.int64)
    jac[:mc], jac[mc:] = c_jac, l_jac
    bias[:mc], bias[mc:] = c_bias, l_bias
    lo[:mc], hi[:mc], mu[:mc], normal_of[:mc] = c_lo, c_hi, c_mu, c_normal_of
    for i in range(mc):
        c = i // 3
        warm[i] = (c_dir[i, 0] * c_warm_world[c, 0] + c_dir[i, 1] * c_warm_world[c, 1]
                   + c_dir[i, 2] * c_warm_world[c, 2])
        if i % 3 == 0:
            gap[i] = c_phi[c]
    warm[mc:] = l_warm
    gap[mc:] = l_gap
    return jac, bias, lo, hi, normal_of, mu, warm, gap
