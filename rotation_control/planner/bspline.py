# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Uniform cubic B-splines: the control parameterization of Appendix B (Cf, Ce, Cv) and Eq. 11.

A spline with p >= 4 control points over [0, T] has p - 3 segments of length T / (p - 3). On a
segment s with local parameter tau in [0, 1] the value is sum_k b_k(tau) P[s + k] with
    b0 = (1 - tau)^3 / 6,  b1 = (3 tau^3 - 6 tau^2 + 4) / 6,
    b2 = (-3 tau^3 + 3 tau^2 + 3 tau + 1) / 6,  b3 = tau^3 / 6.
Values are linear in the control points, so a spline is a basis matrix times the control points.
Each value is a convex combination of four control points (convex-hull property), which lets the
planner enforce convex constraints (the friction pyramid) on the control points for all t.
"""
import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import PlanningError


def _local_basis(tau: ArrayLike, derivative: int) -> np.ndarray:
    """Basis weights, shape (len(tau), 4), of a segment at local parameters tau."""
    t = np.asarray(tau, dtype=float)[:, None]
    if derivative == 0:
        return np.hstack([(1 - t) ** 3, 3 * t ** 3 - 6 * t ** 2 + 4,
                          -3 * t ** 3 + 3 * t ** 2 + 3 * t + 1, t ** 3]) / 6
    if derivative == 1:
        return np.hstack([-3 * (1 - t) ** 2, 9 * t ** 2 - 12 * t,
                          -9 * t ** 2 + 6 * t + 3, 3 * t ** 2]) / 6
    if derivative == 2:
        return np.hstack([6 * (1 - t), 18 * t - 12, -18 * t + 6, 6 * t]) / 6
    raise PlanningError(f'B-spline derivative order must be 0, 1 or 2, got {derivative}')


class UniformCubicBSpline:
    """Uniform cubic B-spline with `n_control` control points over [0, duration] [s]."""

    def __init__(self, n_control: int, duration: float) -> None:
        if int(n_control) < 4:
            raise PlanningError(
                f'a cubic B-spline needs at least 4 control points, got {n_control}')
        if not duration > 0:
            raise PlanningError(f'spline duration must be positive, got {duration} s')
        self.n_control = int(n_control)
        self.duration = float(duration)
        self.segments = self.n_control - 3
        self.segment_length = self.duration / self.segments

    def basis(self, t: ArrayLike, derivative: int = 0) -> np.ndarray:
        """Matrix B, shape (len(t), n_control), with spline(t) = B @ control_points.

        t in [s] is clamped to [0, duration]; `derivative` 1 or 2 gives d/dt or d^2/dt^2.
        """
        clamped = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0, self.duration)
        s = clamped / self.segment_length
        seg = np.minimum(np.floor(s).astype(int), self.segments - 1)
        local = _local_basis(s - seg, derivative) / self.segment_length ** derivative
        B = np.zeros((s.size, self.n_control))
        rows = np.arange(s.size)
        for k in range(4):
            B[rows, seg + k] = local[:, k]
        return B

    def evaluate(self, control_points: ArrayLike, t: ArrayLike, derivative: int = 0) -> np.ndarray:
        """Spline values, shape (len(t), dim), for control points of shape (n_control, dim)."""
        return self.basis(t, derivative) @ np.asarray(control_points, dtype=float)

    def fit(self, t: ArrayLike, values: ArrayLike) -> np.ndarray:
        """Least-squares control points, shape (n_control, dim), through samples `values` at t."""
        B = self.basis(t)
        return np.linalg.lstsq(B, np.asarray(values, dtype=float), rcond=None)[0]
