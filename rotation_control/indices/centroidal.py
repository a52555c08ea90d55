# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Centroidal quantities and the rotation indices AM and AV (Section III-A).

All vectors are in the world frame (REP-103); H is about the centre of mass (CM).
    L = m c_dot,   H = sum_i (c_i - c) x m_i c_i_dot + R_i I_i R_i^T w_i,
    Ic = composite rotational inertia about the CM,   omega = Ic^-1 H  (angular velocity, AV).
The momentum rate used by the QP's objectives (Eqs. 3-4) is affine in the acceleration:
    d/dt (L, H) = Ag(q) a + Ag_dot(q, v) v.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from rotation_control._jit import njit

if TYPE_CHECKING:
    from rotation_control.model import RobotModel


@dataclass(frozen=True)
class CentroidalState:
    """Centroidal state of the robot at (q, v); arrays are read-only copies.

    Attributes:
        com: CM position [m], shape (3,).
        com_velocity: CM velocity [m/s], shape (3,).
        linear_momentum: L [kg m/s], shape (3,).
        angular_momentum: H about the CM [kg m^2/s], shape (3,).
        inertia: composite inertia Ic about the CM [kg m^2], shape (3, 3).
        angular_velocity: omega = Ic^-1 H [rad/s], shape (3,).
        mass: total mass [kg].
    """

    com: np.ndarray
    com_velocity: np.ndarray
    linear_momentum: np.ndarray
    angular_momentum: np.ndarray
    inertia: np.ndarray
    angular_velocity: np.ndarray
    mass: float


def _frozen(a: ArrayLike) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def centroidal_state(robot: RobotModel, q: np.ndarray, v: np.ndarray) -> CentroidalState:
    """Return the :class:`CentroidalState` of `robot` at configuration q, velocity v.

    Uses pinocchio's CCRBA (centroidal momentum matrix and composite inertia) on ``robot.data``.
    """
    model, data = robot.model, robot.data
    pin.ccrba(model, data, q, v)
    momentum = _frozen(data.hg.vector)          # (L; H), read-only: its halves are views
    L, H = momentum[:3], momentum[3:]
    inertia = _frozen(data.Ig.inertia)
    return CentroidalState(
        com=_frozen(data.com[0]), com_velocity=_frozen(L / robot.mass),
        linear_momentum=L, angular_momentum=H, inertia=inertia,
        angular_velocity=_frozen(solve_3x3(inertia, H)), mass=robot.mass)


@njit
def solve_3x3(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x with A x = b for an invertible 3x3 A.

    By Cramer's rule (np.linalg.solve costs ~20 us of overhead on a 3x3 from Python).
    """
    c00 = A[1, 1] * A[2, 2] - A[1, 2] * A[2, 1]
    c01 = A[1, 2] * A[2, 0] - A[1, 0] * A[2, 2]
    c02 = A[1, 0] * A[2, 1] - A[1, 1] * A[2, 0]
    det = A[0, 0] * c00 + A[0, 1] * c01 + A[0, 2] * c02
    x = np.empty(3)
    x[0] = (b[0] * c00 + A[0, 1] * (b[2] * A[1, 2] - b[1] * A[2, 2])
            + A[0, 2] * (b[1] * A[2, 1] - b[2] * A[1, 1])) / det
    x[1] = (A[0, 0] * (b[1] * A[2, 2] - b[2] * A[1, 2]) + b[0] * c01
            + A[0, 2] * (b[2] * A[1, 0] - b[1] * A[2, 0])) / det
    x[2] = (A[0, 0] * (b[2] * A[1, 1] - b[1] * A[2, 1]) + A[0, 1] * (b[1] * A[2, 0] - b[2] * A[1, 0])
            + b[0] * c02) / det
    return x


def momentum_rate_affine(robot: RobotModel, q: np.ndarray,
                         v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (Ag, bias), with d/dt (L, H) = Ag a + bias.

    Ag is the centroidal momentum matrix, shape (6, nv), rows (L; H); bias = Ag_dot v, shape (6,).
    """
    model, data = robot.model, robot.data
    pin.dccrba(model, data, q, v)
    Ag = np.array(data.Ag)
    bias = np.array(data.dAg) @ v
    return Ag, bias
