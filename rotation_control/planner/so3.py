# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rotation vectors: rotating vectors, exp/log, and the rate map W of Eq. 9.

Rotation vectors are used for the excursion phi and the ellipsoid orientation v because they need
no normality constraint (Appendix B). Functions named ``*_rows`` take 3-vectors as three rows
(see :mod:`rotation_control.planner.array_math`) and work on numpy and casadi alike; the others take
numpy arrays of shape (3,) or (3, 3).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.planner.array_math import NUMPY, Array, Ops, Rows

SMALL_ANGLE_SQ = 1e-2   # rad^2: below this, Taylor series (error < 1e-14) replace the closed forms


def cross_rows(a: Rows, b: Rows) -> Rows:
    """Cross product a x b of row-vectors (3 rows each)."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _angle_coefficients(theta_sq: Array, ops: Ops) -> tuple[Array, Array]:
    """sin(t)/t and (1 - cos t)/t^2 at t^2 = theta_sq, safe at 0."""
    small = theta_sq < SMALL_ANGLE_SQ
    safe_sq = ops.where(small, 1.0, theta_sq)
    t = ops.sqrt(safe_sq)
    s2 = theta_sq * theta_sq
    a = ops.where(small, 1 - theta_sq / 6 + s2 / 120 - s2 * theta_sq / 5040, ops.sin(t) / t)
    b = ops.where(small, 0.5 - theta_sq / 24 + s2 / 720 - s2 * theta_sq / 40320,
                  (1 - ops.cos(t)) / safe_sq)
    return a, b


def rotate_rows(rotvec: Rows, x: Rows, ops: Ops = NUMPY) -> Rows:
    """R(rotvec) x by Rodrigues' formula, row form."""
    theta_sq = rotvec[0] ** 2 + rotvec[1] ** 2 + rotvec[2] ** 2
    a, b = _angle_coefficients(theta_sq, ops)
    vx = cross_rows(rotvec, x)
    vvx = cross_rows(rotvec, vx)
    return (x[0] + a * vx[0] + b * vvx[0], x[1] + a * vx[1] + b * vvx[1],
            x[2] + a * vx[2] + b * vvx[2])


def rate_map_rows(phi: Rows, omega: Rows, ops: Ops = NUMPY) -> Rows:
    """W(phi) omega: rotation-vector rate phi_dot for world-frame angular velocity omega (Eq. 9).

    With R = exp([phi]x) and R_dot = [omega]x R, phi_dot = J_l(phi)^-1 omega, where
    J_l^-1 = I - [phi]x / 2 + c(t) [phi]x^2 and c(t) = (1 - (t/2) cot(t/2)) / t^2, t = |phi|.
    The chart is singular at |phi| = 2 pi; the planner keeps |phi| < pi within a phase (wrapping
    at phase boundaries, see :func:`wrap`). For omega parallel to phi, W omega = omega, which is
    Eq. 1's excursion rate.
    """
    theta_sq = phi[0] ** 2 + phi[1] ** 2 + phi[2] ** 2
    small = theta_sq < SMALL_ANGLE_SQ
    safe_sq = ops.where(small, 1.0, theta_sq)
    t = ops.sqrt(safe_sq)
    half = t / 2
    s2 = theta_sq * theta_sq
    c = ops.where(small, 1 / 12 + theta_sq / 720 + s2 / 30240 + s2 * theta_sq / 1209600,
                  (1 - half * ops.cos(half) / ops.sin(half)) / safe_sq)
    px = cross_rows(phi, omega)
    ppx = cross_rows(phi, px)
    return (omega[0] - 0.5 * px[0] + c * ppx[0], omega[1] - 0.5 * px[1] + c * ppx[1],
            omega[2] - 0.5 * px[2] + c * ppx[2])


def hat(w: ArrayLike) -> np.ndarray:
    """Skew matrix [w]x, shape (3, 3)."""
    w = np.asarray(w)
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def exp(rotvec: ArrayLike) -> np.ndarray:
    """Rotation matrix of a rotation vector, shape (3, 3)."""
    v = np.asarray(rotvec, dtype=float)
    a, b = _angle_coefficients(np.array(v @ v), NUMPY)
    k = hat(v)
    return np.eye(3) + float(a) * k + float(b) * k @ k


def log(rotation: ArrayLike) -> np.ndarray:
    """Rotation vector of a rotation matrix, |result| <= pi, shape (3,)."""
    R = np.asarray(rotation, dtype=float)
    cos_t = (np.trace(R) - 1) / 2
    axis_sin = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    t = np.arctan2(np.linalg.norm(axis_sin), cos_t)   # accurate at 0 and pi, unlike arccos
    if t < 1e-6:
        return axis_sin
    if np.pi - t > 1e-4:
        return axis_sin * (t / np.sin(t))
    # near pi: axis from the symmetric part, sign from the skew part
    B = (R + R.T) / 2 - cos_t * np.eye(3)   # (1 - cos t) axis axis^T
    k = int(np.argmax(np.diag(B)))
    axis = B[:, k] / np.linalg.norm(B[:, k])
    if axis @ axis_sin < 0:
        axis = -axis
    return axis * t


def wrap(rotvec: ArrayLike) -> np.ndarray:
    """The rotation vector of the same rotation with |phi| <= pi."""
    return log(exp(rotvec))


def angle_between(Ra: np.ndarray, Rb: np.ndarray) -> float:
    """Geodesic distance [rad] between two rotation matrices."""
    return float(np.linalg.norm(log(Ra.T @ Rb)))
