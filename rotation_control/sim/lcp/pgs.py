# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Erleben's projected Gauss-Seidel on the box LCP of Eq. 8.

With impulses lambda (m,), the post-step constraint velocities are affine in lambda:
    w = J v+ + b = J (v_free + W lambda) + b,   W = M~^-1 J^T  (nv, m),   A = J W (Delassus).
W is passed as its transpose ``w_rows`` = J M~^-1, shape (m, nv), so each row's update reads
and writes contiguous memory.
One sweep visits each row i and sets
    lambda_i <- clamp(lambda_i - w_i / A_ii, lo_i, hi_i),    v+ <- v+ + W_i * change,
where a friction row's bounds are +-mu_i * lambda of its normal row (``normal_of``), so they
follow the normal impulse as it changes. Sweeps stop when the largest velocity change of a
sweep, |change_i| A_ii, is below ``tolerance`` [m/s], or after ``max_iterations``.
The reported residual is the largest violation of Eq. 8's complementarity in velocity units,
max_i |lambda_i - clamp(lambda_i - w_i / A_ii, lo_i, hi_i)| A_ii.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from rotation_control._jit import njit


@dataclass(frozen=True)
class PgsResult:
    """Impulses (m,), velocity change W lambda (nv,), sweeps and residual [m/s] of one LCP."""

    impulses: np.ndarray
    delta_v: np.ndarray
    iterations: int
    residual: float

    @property
    def converged(self) -> bool:
        """True when the residual is below 1e-4 m/s."""
        return self.residual < 1e-4


@njit
def _bounds(i: int, lam: np.ndarray, lo: np.ndarray, hi: np.ndarray, normal_of: np.ndarray,
            mu: np.ndarray) -> tuple[float, float]:
    k = normal_of[i]
    if k >= 0:
        b = mu[i] * lam[k]
        return -b, b
    return lo[i], hi[i]


@njit
def pgs_sweeps(jac: np.ndarray, w_rows: np.ndarray, bias: np.ndarray, v_free: np.ndarray,
               lo: np.ndarray, hi: np.ndarray, normal_of: np.ndarray, mu: np.ndarray,
               lam: np.ndarray, max_iterations: int, tolerance: float
               ) -> tuple[np.ndarray, int, float]:
    """Sweep in place on `lam` (the warm start); returns (delta_v, iterations, residual)."""
    m, nv = jac.shape
    diag = np.empty(m)
    for i in range(m):
        a_ii = 0.0
        for k in range(nv):
            a_ii += jac[i, k] * w_rows[i, k]
        diag[i] = max(a_ii, 1e-12)
    for i in range(m):  # project the warm start into its bounds (normal rows come first)
        low, high = _bounds(i, lam, lo, hi, normal_of, mu)
        lam[i] = min(max(lam[i], low), high)
    dv = w_rows.T @ lam
    v = v_free + dv
    iterations = 0
    for it in range(max_iterations):
        iterations = it + 1
        largest = 0.0
        for i in range(m):
            w_i = bias[i]
            for k in range(nv):
                w_i += jac[i, k] * v[k]
            low, high = _bounds(i, lam, lo, hi, normal_of, mu)
            new = min(max(lam[i] - w_i / diag[i], low), high)
            change = new - lam[i]
            if change != 0.0:
                lam[i] = new
                for k in range(nv):
                    v[k] += w_rows[i, k] * change
                largest = max(largest, abs(change) * diag[i])
        if largest < tolerance:
            break
    residual = 0.0
    for i in range(m):
        w_i = bias[i] + jac[i] @ v
        low, high = _bounds(i, lam, lo, hi, normal_of, mu)
        proj = min(max(lam[i] - w_i / diag[i], low), high)
        residual = max(residual, abs(lam[i] - proj) * diag[i])
    return v - v_free, iterations, residual


def solve(jac: np.ndarray, w_rows: np.ndarray, bias: ArrayLike, v_free: np.ndarray,
          lo: ArrayLike, hi: ArrayLike, normal_of: ArrayLike | None = None,
          mu: ArrayLike | None = None, warm_start: ArrayLike | None = None,
          max_iterations: int = 100, tolerance: float = 1e-7) -> PgsResult:
    """Solve Eq. 8 by projected Gauss-Seidel.

    Args:
        jac: constraint Jacobian J, shape (m, nv).
        w_rows: W^T = J M~^-1, shape (m, nv).
        bias: constant part b of w, shape (m,).
        v_free: velocity without constraint impulses, shape (nv,).
        lo, hi: bounds of rows without a normal row, shape (m,) (may be +-inf).
        normal_of: index of the normal row of each friction row, -1 otherwise, shape (m,).
        mu: friction coefficient of each friction row, shape (m,).
        warm_start: initial impulses, shape (m,); zeros by default.

    Returns:
        :class:`PgsResult`.
    """
    m = jac.shape[0]
    normal_of = (np.full(m, -1, dtype=np.int64) if normal_of is None
                 else np.asarray(normal_of, dtype=np.int64))
    mu = np.zeros(m) if mu is None else np.asarray(mu, dtype=float)
    lam = np.zeros(m) if warm_start is None else np.array(warm_start, dtype=float)
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    if m == 0:
        return PgsResult(lam, np.zeros_like(v_free), 0, 0.0)
    dv, iterations, residual = pgs_sweeps(
        np.ascontiguousarray(jac), np.ascontiguousarray(w_rows), np.asarray(bias, dtype=float),
        np.asarray(v_free, dtype=float), lo, hi, normal_of, mu, lam, int(max_iterations),
        float(tolerance))
    return PgsResult(lam, dv, int(iterations), float(residual))
