# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Semi-implicit Euler of the reduced-coordinate dynamics with implicit joint damping.

With mass matrix M(q) (CRBA, armature included), bias forces b(q, v) = C(q, v) v + g(q) (RNEA at
zero acceleration), viscous joint damping D (diagonal, zero on the free flyer), joint torques
tau and constraint impulses J^T lambda, one step of h is
    (M + h D) v+ = M v + h (S^T tau - b) + J^T lambda,        q+ = q (+) h v+,
i.e. M~ = M + h D is the operator the Delassus matrix J M~^-1 J^T of Eq. 8 is built on. Damping
is implicit so it can only remove energy at any h. M~ is factored once per step (Cholesky).
"""
from __future__ import annotations

import numpy as np

from rotation_control._jit import njit


@njit
def factor(mass_upper: np.ndarray, damping: np.ndarray, h: float) -> np.ndarray:
    """Cholesky factor L (lower) of M~ = M + h D; `mass_upper` needs only its upper triangle."""
    n = mass_upper.shape[0]
    mt = np.empty((n, n))
    for i in range(n):
        for j in range(i, n):
            mt[i, j] = mass_upper[i, j]
            mt[j, i] = mass_upper[i, j]
        mt[i, i] += h * damping[i]
    return np.linalg.cholesky(mt)


@njit
def solve_factored(chol: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """X = M~^-1 rhs for rhs of shape (n, k), by forward and back substitution."""
    n, k = rhs.shape
    x = rhs.copy()
    for c in range(k):
        for i in range(n):
            s = x[i, c]
            for j in range(i):
                s -= chol[i, j] * x[j, c]
            x[i, c] = s / chol[i, i]
        for i in range(n - 1, -1, -1):
            s = x[i, c]
            for j in range(i + 1, n):
                s -= chol[j, i] * x[j, c]
            x[i, c] = s / chol[i, i]
    return x


@njit
def solve_rows(chol: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Each row of `rows` (k, n) times M~^-1: returns J M~^-1 = (M~^-1 J^T)^T for rows = J."""
    k, n = rows.shape
    if k > 4:  # many rows: one explicit inverse and a matrix product (BLAS) are cheaper
        chol_inv = np.linalg.inv(chol)
        return rows @ (chol_inv.T @ chol_inv)
    upper = np.ascontiguousarray(chol.T)
    out = rows.copy()
    for c in range(k):
        x = out[c]
        for i in range(n):
            s = x[i]
            for j in range(i):
                s -= chol[i, j] * x[j]
            x[i] = s / chol[i, i]
        for i in range(n - 1, -1, -1):
            s = x[i]
            for j in range(i + 1, n):
                s -= upper[i, j] * x[j]
            x[i] = s / chol[i, i]
    return out


@njit
def free_velocity(chol: np.ndarray, mass_upper: np.ndarray, v: np.ndarray,
                  generalized_force: np.ndarray, h: float) -> np.ndarray:
    """v_free = M~^-1 (M v + h f), f = S^T tau - b (+ external forces), shape (n,)."""
    n = v.shape[0]
    rhs = np.empty((n, 1))
    for i in range(n):
        s = h * generalized_force[i]
        for j in range(n):
            s += (mass_upper[i, j] if j >= i else mass_upper[j, i]) * v[j]
        rhs[i, 0] = s
    return solve_factored(chol, rhs)[:, 0]
