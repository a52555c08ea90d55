# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Whole-body angular excursion phi (Eq. 1) and the distance D of Eq. 4.

Eq. 1 integrates the whole-body angular velocity: phi(t) = integral_0^t omega dt + phi_0. We keep it
in two forms, updated by the same step:
    * as an orientation, the product of exponentials of Section V-A,
      R_phi(t + h) = exp(omega h) R_phi(t)  (omega in the world frame, so it multiplies on the left),
      used by the distance D(phi_hat, phi) = log(R_phi_hat R_phi^T) in the world frame (Eq. 4);
    * as the unbounded rotation vector phi_vec(t + h) = phi_vec(t) + omega h, which counts
      revolutions (2 pi per turn about a fixed axis).
"""
from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import pinocchio as pin


def excursion_distance(target_rotation: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """D(phi_hat, phi) of Eq. 4: the rotation vector [rad], world frame, taking R_phi to R_phi_hat."""
    return np.array(pin.log3(np.asarray(target_rotation) @ np.asarray(rotation).T))


class AngularExcursion:
    """Integrator of the angular excursion (Eq. 1), both as an orientation and as a vector.

    Args:
        rotation: initial orientation R_phi_0, shape (3, 3) (identity: phi_0 = 0).
        vector: initial rotation vector phi_0 [rad], shape (3,).
    """

    def __init__(self, rotation: np.ndarray | None = None,
                 vector: np.ndarray | None = None) -> None:
        self.rotation = np.eye(3) if rotation is None else np.array(rotation, dtype=float)
        self.vector = np.zeros(3) if vector is None else np.array(vector, dtype=float)

    def step(self, omega: np.ndarray, dt: float) -> AngularExcursion:
        """Advance by one step of `dt` [s] at world-frame angular velocity `omega` [rad/s]."""
        omega = np.asarray(omega, dtype=float)
        self.rotation = pin.exp3(omega * dt) @ self.rotation
        self.vector = self.vector + omega * dt
        return self

    def copy(self) -> AngularExcursion:
        """An independent copy."""
        return AngularExcursion(self.rotation.copy(), self.vector.copy())

    @staticmethod
    def product_of_exponentials(omegas: Iterable[np.ndarray], dt: float) -> np.ndarray:
        """R = prod_i exp(omega_i h) for a sequence of world-frame angular velocities (Section V-A)."""
        R = np.eye(3)
        for omega in omegas:
            R = pin.exp3(np.asarray(omega) * dt) @ R
        return R
