# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Exact solutions of a small box LCP (Eq. 8) by enumerating which bound each row sits on.

Each row is at its lower bound (w_i >= 0), free (w_i = 0) or at its upper bound (w_i <= 0); a
friction row's bounds are -+mu lambda_normal, which stays linear. Every assignment gives one
linear system in lambda; the solutions that satisfy all the inequalities are the LCP's solutions.
The cost is 3^m linear solves, so this is for checking :mod:`.pgs` on problems of up to ~10 rows.
"""
from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

LOWER, FREE, UPPER = 0, 1, 2


def _states(i: int, lo: np.ndarray, hi: np.ndarray, normal_of: np.ndarray) -> list[int]:
    states = [FREE]
    if normal_of[i] >= 0 or np.isfinite(lo[i]):
        states.append(LOWER)
    if normal_of[i] >= 0 or np.isfinite(hi[i]):
        states.append(UPPER)
    return states


def enumerate_solutions(A: ArrayLike, q: ArrayLike, lo: np.ndarray, hi: np.ndarray,
                        normal_of: np.ndarray, mu: np.ndarray, tol: float = 1e-9
                        ) -> list[np.ndarray]:
    """All solutions lambda of w = A lambda + q with Eq. 8's complementarity, as (m,) arrays."""
    A, q = np.asarray(A, dtype=float), np.asarray(q, dtype=float)
    m = len(q)
    solutions: list[np.ndarray] = []
    for assignment in itertools.product(*[_states(i, lo, hi, normal_of) for i in range(m)]):
        K, r = np.zeros((m, m)), np.zeros(m)
        for i, s in enumerate(assignment):
            k = normal_of[i]
            if s == FREE:
                K[i], r[i] = A[i], -q[i]
            else:
                K[i, i] = 1.0
                if k >= 0:
                    K[i, k] = mu[i] if s == LOWER else -mu[i]
                else:
                    r[i] = lo[i] if s == LOWER else hi[i]
        try:
            lam = np.linalg.solve(K, r)
        except np.linalg.LinAlgError:
            continue
        if _satisfies(lam, A @ lam + q, assignment, lo, hi, normal_of, mu, tol):
            solutions.append(lam)
    return solutions


def _satisfies(lam: np.ndarray, w: np.ndarray, assignment: Sequence[int], lo: np.ndarray,
               hi: np.ndarray, normal_of: np.ndarray, mu: np.ndarray, tol: float) -> bool:
    scale = tol * (1.0 + np.abs(lam).max())
    for i, s in enumerate(assignment):
        k = normal_of[i]
        low, high = (-mu[i] * lam[k], mu[i] * lam[k]) if k >= 0 else (lo[i], hi[i])
        if lam[i] < low - scale or lam[i] > high + scale:
            return False
        if ((s == LOWER and w[i] < -tol) or (s == UPPER and w[i] > tol)
                or (s == FREE and abs(w[i]) > tol)):
            return False
    return True
