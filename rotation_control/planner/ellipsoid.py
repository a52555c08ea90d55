# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Equimomental ellipsoid <-> inertia tensor (Lee and Goswami [36]; the e, v of Appendix B).

A solid ellipsoid of mass m and semi-axes (a1, a2, a3) has principal moments
    I1 = m (a2^2 + a3^2) / 5,  I2 = m (a1^2 + a3^2) / 5,  I3 = m (a1^2 + a2^2) / 5,
so a1^2 = 5 (I2 + I3 - I1) / (2 m), and cyclically. An inertia tensor has such an ellipsoid iff
its principal moments obey the strict triangle inequality I_i < I_j + I_k. The world-frame inertia
is I = R(v) diag(I1, I2, I3) R(v)^T with v the ellipsoid's rotation vector.
"""
import itertools

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import PlanningError
from rotation_control.planner import so3
from rotation_control.planner.array_math import NUMPY, Array, Ops, Rows


def principal_moments_rows(mass: Array, radii: Rows | np.ndarray) -> Rows:
    """Principal moments [kg m^2] of the ellipsoid with semi-axes `radii` [m] (row form)."""
    sq = [r * r for r in radii]
    return (mass * (sq[1] + sq[2]) / 5, mass * (sq[0] + sq[2]) / 5, mass * (sq[0] + sq[1]) / 5)


def inverse_inertia_times_rows(mass: Array, radii: Rows, rotvec: Rows, h: Rows,
                               ops: Ops = NUMPY) -> Rows:
    """I^-1 h for the ellipsoid (radii, rotvec) without forming I (row form): R D^-1 R^T h."""
    body = so3.rotate_rows((-rotvec[0], -rotvec[1], -rotvec[2]), h, ops)
    moments = principal_moments_rows(mass, radii)
    return so3.rotate_rows(rotvec, (body[0] / moments[0], body[1] / moments[1],
                                    body[2] / moments[2]), ops)


def inertia_from_ellipsoid(mass: float, radii: ArrayLike,
                           rotvec: ArrayLike = (0.0, 0.0, 0.0)) -> np.ndarray:
    """World-frame inertia [kg m^2], shape (3, 3), of the ellipsoid with semi-axes `radii` [m]."""
    if mass <= 0:
        raise PlanningError(f'mass must be positive, got {mass} kg')
    semi_axes = np.asarray(radii, dtype=float)
    if semi_axes.shape != (3,) or np.any(semi_axes <= 0):
        raise PlanningError(f'ellipsoid radii must be three positive lengths [m], got {semi_axes}')
    R = so3.exp(rotvec)
    moments = np.array(principal_moments_rows(mass, semi_axes))
    return R @ np.diag(moments) @ R.T


def _closest_to_identity(eigvecs: np.ndarray) -> tuple[tuple[int, ...], np.ndarray]:
    """Among the proper rotations whose columns are +-eigenvectors, the one of least angle."""
    best: tuple[float, tuple[int, ...], np.ndarray] | None = None
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1.0, -1.0), repeat=3):
            R = eigvecs[:, perm] * np.array(signs)
            if np.linalg.det(R) < 0:
                continue
            angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
            if best is None or angle < best[0] - 1e-12:
                best = (angle, perm, R)
    assert best is not None   # half of the 48 signed permutations are proper rotations
    return best[1], best[2]


def ellipsoid_from_inertia(mass: float, inertia: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Return (radii [m], rotvec) of the equimomental ellipsoid of `inertia` about the CM.

    The ellipsoid's axes are the principal axes, matched to the world axes so that the rotation
    is the smallest one (v = 0 for a diagonal tensor). Raises PlanningError for a tensor that is
    not symmetric positive definite or violates the triangle inequality.
    """
    tensor = np.asarray(inertia, dtype=float)
    if tensor.shape != (3, 3):
        raise PlanningError(f'inertia must be a 3x3 tensor [kg m^2], got shape {tensor.shape}')
    if mass <= 0:
        raise PlanningError(f'mass must be positive, got {mass} kg')
    scale = max(np.abs(tensor).max(), 1e-300)
    if np.abs(tensor - tensor.T).max() > 1e-9 * scale:
        raise PlanningError(f'inertia tensor is not symmetric:\n{tensor}')
    moments, vecs = np.linalg.eigh((tensor + tensor.T) / 2)
    if moments.min() <= 0:
        raise PlanningError(
            f'inertia tensor is not positive definite: principal moments {moments}')
    perm, R = _closest_to_identity(vecs)
    moments = moments[list(perm)]
    radii_sq = (moments.sum() - 2 * moments) * 5 / (2 * mass)   # I_j + I_k - I_i
    if radii_sq.min() <= 0:
        i = int(np.argmin(radii_sq))
        j, k = [n for n in range(3) if n != i]
        raise PlanningError(
            f'inertia tensor violates the triangle inequality (I{i + 1} = {moments[i]:.6g} >= '
            f'I{j + 1} + I{k + 1} = {moments[j] + moments[k]:.6g} kg m^2), so no equimomental '
            'ellipsoid exists; a physical body has I_i < I_j + I_k for every principal moment')
    return np.sqrt(radii_sq), so3.log(R)
