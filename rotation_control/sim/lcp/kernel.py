# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The compiled part of one step: everything between pinocchio's dynamics and the integration.

Calling a compiled function from Python costs microseconds per array argument, so the pieces
of :mod:`.dynamics`, :mod:`.kinematics`, :mod:`.contacts`, :mod:`.rows` and :mod:`.pgs` are
chained here in one compiled call per step (they call each other without that overhead):
free velocity, collision, rows, W^T = J M~^-1, PGS on Eq. 8, impulses to world forces and warm
starts, and the split-impulse pseudo-velocity.
"""
from __future__ import annotations

import numpy as np

from rotation_control._jit import njit
from rotation_control.sim.lcp.contacts import detect, detect_edges, points_in_world
from rotation_control.sim.lcp.dynamics import factor, free_velocity, solve_rows
from rotation_control.model.joint_tree import joint_placements
from rotation_control.sim.lcp.pgs import pgs_sweeps
from rotation_control.sim.lcp.rows import contact_rows, limit_rows, stack_rows

# indices of the stats vector returned by constrained_step
N_CONTACTS, N_LIMITS, ITERATIONS, RESIDUAL, CORRECTION_ITERATIONS, MAX_PENETRATION = range(6)


@njit
def constrained_step(q: np.ndarray, v: np.ndarray, mass_upper: np.ndarray, force: np.ndarray,
                     jacobian_world: np.ndarray, h: float,
                     params: tuple[np.ndarray, np.ndarray], tree: tuple[np.ndarray, ...],
                     points: tuple[np.ndarray, ...], boxes: tuple[np.ndarray, ...],
                     terrain: tuple[np.ndarray, ...],
                     limits: tuple[np.ndarray, np.ndarray], warm_contacts: np.ndarray,
                     warm_limits: np.ndarray, forces_out: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One step's constraint resolution; returns (v_new, v_corr, stats).

    Args:
        q, v: state, shapes (nq,), (nv,).
        mass_upper: M(q) (upper triangle used), shape (nv, nv).
        force: generalized force S^T tau - b (+ pushes / h), shape (nv,).
        jacobian_world: pinocchio ``data.J`` after computeJointJacobians, shape (6, nv).
        h: step [s].
        params: (damping (nv,), [mu, slop, erp, margin, max_iterations, tolerance]).
        tree: (parent, kind, axis, placement_rotation, placement_translation, idx_q, support).
        points: (local, joint, radius, geom) of the robot's contact points.
        boxes: (geom, joint, rotation, translation, half) of the robot's boxes (edge test).
        terrain: the arrays of :class:`.contacts.TerrainArrays`, in field order.
        limits: (lower, upper) joint limits [rad], shape (na,) each.
        warm_contacts: world impulse per contact key (see :func:`contact_keys`), (K, 3);
            replaced in place.
        warm_limits: impulse per (joint, side), (na, 2); replaced in place.
        forces_out: world force per contact geometry [N], (G, 3); overwritten.
    """
    damping, scalars = params
    mu, slop, erp, margin = scalars[0], scalars[1], scalars[2], scalars[3]
    max_iterations, tolerance = int(scalars[4]), scalars[5]
    parent, kind, axis, p_rot, p_trans, idx_q, support = tree
    local, joint, radius, geom = points
    nv = v.shape[0]
    stats = np.zeros(6)

    chol = factor(mass_upper, damping, h)
    v_free = free_velocity(chol, mass_upper, v, force, h)
    rot, pos = joint_placements(q, parent, kind, axis, p_rot, p_trans, idx_q)
    world = points_in_world(local, joint, rot, pos)
    item, pidx, p_pos, p_normal, p_phi = detect(world, radius, margin, *terrain)
    b_geom, b_joint, b_rot, b_trans, b_half = boxes
    box_center, box_rotation, box_half, box_item = terrain[2], terrain[3], terrain[4], terrain[5]
    rbox, tbox, edge, e_pos, e_normal, e_phi = detect_edges(
        rot, pos, b_joint, b_rot, b_trans, b_half, box_center, box_rotation, box_half, margin)
    n_p, n_e = p_phi.shape[0], e_phi.shape[0]
    n_points, per_item = local.shape[0], local.shape[0] + 12 * b_joint.shape[0]
    cpos, normal = np.concatenate((p_pos, e_pos)), np.concatenate((p_normal, e_normal))
    phi = np.concatenate((p_phi, e_phi))
    n_all = n_p + n_e
    c_joint = np.empty(n_all, dtype=np.int64)
    c_geom = np.empty(n_all, dtype=np.int64)
    c_key = np.empty(n_all, dtype=np.int64)
    for k in range(n_p):
        c_joint[k], c_geom[k] = joint[pidx[k]], geom[pidx[k]]
        c_key[k] = item[k] * per_item + pidx[k]
    for k in range(n_e):
        c_joint[n_p + k], c_geom[n_p + k] = b_joint[rbox[k]], b_geom[rbox[k]]
        c_key[n_p + k] = box_item[tbox[k]] * per_item + n_points + 12 * rbox[k] + edge[k]
    c_jac, c_bias, c_lo, c_hi, c_normal_of, c_mu, c_row, c_dir = contact_rows(
        cpos, normal, phi, c_joint, jacobian_world, support, v_free, h, mu, slop)
    n_c = c_row.shape[0] // 3
    keys = np.empty(n_c, dtype=np.int64)
    c_phi = np.empty(n_c)
    c_warm = np.empty((n_c, 3))
    for c in range(n_c):
        k = c_row[3 * c]
        keys[c] = c_key[k]
        c_phi[c] = phi[k]
        c_warm[c] = warm_contacts[keys[c]]
    na = limits[0].shape[0]
    l_jac, l_bias, l_gap, which, side = limit_rows(q[q.shape[0] - na:], v_free[nv - na:],
                                                   limits[0], limits[1], h, slop, nv - na, nv)
    l_warm = np.empty(which.shape[0])
    for i in range(which.shape[0]):
        l_warm[i] = warm_limits[which[i], side[i]]
    jac, bias, lo, hi, normal_of, mu_row, lam, gap = stack_rows(
        c_jac, c_bias, c_lo, c_hi, c_normal_of, c_mu, c_dir, c_phi, c_warm, l_jac, l_bias, l_gap,
        l_warm)

    warm_contacts[:] = 0.0
    warm_limits[:] = 0.0
    forces_out[:] = 0.0
    m = jac.shape[0]
    stats[N_CONTACTS], stats[N_LIMITS] = n_c, m - 3 * n_c
    if m == 0:
        return v_free, np.zeros(nv), stats
    w_rows = solve_rows(chol, jac)
    dv, iterations, residual = pgs_sweeps(jac, w_rows, bias, v_free, lo, hi, normal_of, mu_row,
                                          lam,
                                          max_iterations, tolerance)
    stats[ITERATIONS], stats[RESIDUAL] = iterations, residual
    for c in range(n_c):
        for a in range(3):
            f = (lam[3 * c] * c_dir[3 * c, a] + lam[3 * c + 1] * c_dir[3 * c + 1, a]
                 + lam[3 * c + 2] * c_dir[3 * c + 2, a])
            warm_contacts[keys[c], a] = f
            forces_out[c_geom[c_row[3 * c]], a] += f / h
    for i in range(which.shape[0]):
        warm_limits[which[i], side[i]] = lam[3 * n_c + i]

    v_corr = np.zeros(nv)
    deepest = 0.0
    n_deep = 0
    for i in range(m):
        if np.isfinite(gap[i]):
            deepest = max(deepest, -gap[i])
            if -gap[i] > slop:
                n_deep += 1
    stats[MAX_PENETRATION] = deepest
    if n_deep > 0:
        v_corr, corr_iterations = _split_impulse(jac, w_rows, gap, h, slop, erp, max_iterations,
                                                 tolerance)
        stats[CORRECTION_ITERATIONS] = corr_iterations
    return v_free + dv, v_corr, stats


@njit
def _split_impulse(jac: np.ndarray, w_rows: np.ndarray, gap: np.ndarray, h: float, slop: float,
                   erp: float, max_iterations: int, tolerance: float
                   ) -> tuple[np.ndarray, int]:
    """Pseudo-velocity from a normal-only PGS removing `erp` of the depth beyond `slop`."""
    rows = np.flatnonzero(np.isfinite(gap))
    n, nv = rows.shape[0], jac.shape[1]
    sub_jac = np.empty((n, nv))
    sub_w = np.empty((n, nv))
    bias = np.empty(n)
    for r in range(n):
        i = rows[r]
        sub_jac[r] = jac[i]
        sub_w[r] = w_rows[i]
        bias[r] = -erp * max(-gap[i] - slop, 0.0) / h
    lam = np.zeros(n)
    zeros = np.zeros(n)
    no_friction = np.full(n, -1, dtype=np.int64)
    dv, iterations, _ = pgs_sweeps(sub_jac, sub_w, bias, np.zeros(nv), zeros, np.full(n, np.inf),
                                   no_friction, zeros, lam, max_iterations, tolerance)
    return dv, iterations


def contact_keys(n_items: int, n_points: int, n_boxes: int) -> int:
    """Number of warm-start keys: per terrain item, one per robot point and per box edge pair."""
    return max(1, n_items * (n_points + 12 * n_boxes))
