# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""End-effector trajectory optimization, Eq. 11 (Appendix C): apex to a flat, resting landing.

The path z(t) = (p, phi) of a foot (or hand) that will support the landing, position [m] and
rotation vector [rad] in the world, is a uniform cubic B-spline with control points u, fitted by
    min_u sum_i |zhat_i - z(t_i)|^2_Wz + |zhat_dot_i - z_dot(t_i)|^2_Wzd + |z_ddot(t_i)|^2_Wzdd
over k trajectory steps from the apex (i = 1, zhat_1 from the simulation) to touch-down (i = k,
zhat_k the reference pose projected flat onto the ground, zhat_dot_k = 0). z is linear in u, so
Gauss-Newton converges in a single step from any start: its Jacobian is the spline's basis
matrix (what forward differences would return, without their rounding), and that step is one
linear least-squares solve.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import PlanningError
from rotation_control.planner import so3
from rotation_control.planner.bspline import UniformCubicBSpline

ENDPOINT_WEIGHT = 1e6    # Wz, Wzd at i = 1 and i = k: "extremely high" (Appendix C)
PATH_WEIGHT = 1.0        # Wz, Wzd elsewhere: follow the reference loosely
ACCELERATION_WEIGHT = 1e-4   # Wzdd [s^4]: smoothness against tracking


def flat_on_ground(pose: ArrayLike, ground_height: float = 0.0) -> np.ndarray:
    """Pose (p, phi), shape (6,), projected flat: p_z = ground_height, roll and pitch removed."""
    z = np.asarray(pose, dtype=float)
    R = so3.exp(z[3:])
    yaw = np.arctan2(R[1, 0], R[0, 0])
    return np.concatenate([[z[0], z[1], ground_height], [0.0, 0.0, yaw]])


@dataclass
class EndEffectorTrajectory:
    """Solved Eq. 11: the spline and its control points, shape (n, 6)."""

    spline: UniformCubicBSpline
    control_points: np.ndarray

    def pose(self, t: ArrayLike) -> np.ndarray:
        """z(t) = (p, phi), shape (K, 6)."""
        return self.spline.evaluate(self.control_points, t)

    def velocity(self, t: ArrayLike) -> np.ndarray:
        """z_dot(t), shape (K, 6)."""
        return self.spline.evaluate(self.control_points, t, derivative=1)

    def acceleration(self, t: ArrayLike) -> np.ndarray:
        """z_ddot(t), shape (K, 6): the feed-forward for the acceleration-level tracker."""
        return self.spline.evaluate(self.control_points, t, derivative=2)


def landing_targets(start_pose: ArrayLike, start_velocity: ArrayLike, landing_pose: ArrayLike,
                    k: int, reference_poses: ArrayLike | None = None,
                    ground_height: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """(zhat, zhat_dot), each shape (k, 6): from the apex state to a flat, resting landing.

    Interior targets come from `reference_poses` (shape (k, 6), rows 2..k-1 used) or, without a
    reference, a straight line; their rates are finite differences of the targets (per step).
    """
    if k < 3:
        raise PlanningError(f'need at least 3 trajectory steps, got {k}')
    z = np.empty((k, 6))
    end = flat_on_ground(landing_pose, ground_height)
    if reference_poses is None:
        s = np.linspace(0, 1, k)[:, None]
        z[:] = (1 - s) * np.asarray(start_pose, dtype=float) + s * end
    else:
        z[:] = np.asarray(reference_poses, dtype=float)
    z[0], z[-1] = start_pose, end
    rates = np.asarray(np.gradient(z, axis=0))
    rates[0], rates[-1] = start_velocity, 0.0
    return z, rates


def plan_end_effector(duration: float, z_targets: ArrayLike, rate_targets: ArrayLike,
                      n_control: int = 8, weights: Sequence[np.ndarray] | None = None
                      ) -> EndEffectorTrajectory:
    """Solve Eq. 11 over [0, duration] [s] with targets at k uniform steps.

    Args:
        duration: apex to touch-down [s].
        z_targets, rate_targets: zhat (k, 6) and zhat_dot (k, 6) [m, rad, m/s, rad/s]; the rate
            targets of interior rows are per step and are rescaled to per second here.
        n_control: spline control points.
        weights: optional (Wz, Wzd, Wzdd), each shape (k, 6); default: endpoints
            :data:`ENDPOINT_WEIGHT`, interior :data:`PATH_WEIGHT`, accelerations
            :data:`ACCELERATION_WEIGHT`.
    """
    z_hat = np.asarray(z_targets, dtype=float)
    rate_hat = np.array(rate_targets, dtype=float)
    k = z_hat.shape[0]
    if z_hat.shape != (k, 6) or rate_hat.shape != (k, 6):
        raise PlanningError(f'targets must have shape (k, 6), got {z_hat.shape} and '
                            f'{rate_hat.shape}')
    t = np.linspace(0, duration, k)
    rate_hat[1:-1] /= t[1] - t[0]
    if weights is None:
        wz = np.full((k, 6), PATH_WEIGHT)
        wz[[0, -1]] = ENDPOINT_WEIGHT
        weights = (wz, wz.copy(), np.full((k, 6), ACCELERATION_WEIGHT))
    spline = UniformCubicBSpline(n_control, duration)
    rows: list[np.ndarray] = []
    rhs: list[np.ndarray] = []
    for derivative, target, w in zip((0, 1, 2), (z_hat, rate_hat, np.zeros((k, 6))),
                                     weights):
        B = spline.basis(t, derivative)
        for d in range(6):
            sw = np.sqrt(w[:, d])
            block = np.zeros((k, n_control * 6))
            block[:, d::6] = sw[:, None] * B
            rows.append(block)
            rhs.append(sw * target[:, d])
    u = np.linalg.lstsq(np.vstack(rows), np.concatenate(rhs), rcond=None)[0]
    return EndEffectorTrajectory(spline=spline, control_points=u.reshape(n_control, 6))
