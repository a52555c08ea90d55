# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Equimomental ellipsoid <-> inertia (Lee and Goswami), and the rotation-vector helpers."""
import numpy as np
import pytest

from rotation_control.errors import PlanningError
from rotation_control.planner import so3
from rotation_control.planner.ellipsoid import ellipsoid_from_inertia, inertia_from_ellipsoid

MASS = 3.92  # kg


def _random_rotation(rng):
    return so3.exp(rng.uniform(-1, 1, 3) * np.pi / np.sqrt(3))


def test_inertia_round_trips_through_the_ellipsoid():
    """Inertia -> ellipsoid -> inertia returns the same tensor for random bodies."""
    rng = np.random.default_rng(7)
    for _ in range(50):
        radii = rng.uniform(0.03, 0.35, 3)
        R = _random_rotation(rng)
        inertia = R @ np.diag(np.diag(inertia_from_ellipsoid(MASS, radii))) @ R.T
        e, v = ellipsoid_from_inertia(MASS, inertia)
        np.testing.assert_allclose(inertia_from_ellipsoid(MASS, e, v), inertia, atol=1e-12)
        np.testing.assert_allclose(np.sort(e), np.sort(radii), rtol=1e-9)


def test_ellipsoid_round_trips_through_the_inertia():
    """Ellipsoid -> inertia -> ellipsoid gives the same radii and rotation (small rotations)."""
    rng = np.random.default_rng(8)
    for _ in range(20):
        radii = np.sort(rng.uniform(0.03, 0.35, 3)) + np.array([0, 0.01, 0.02])
        v = rng.uniform(-0.4, 0.4, 3)
        e2, v2 = ellipsoid_from_inertia(MASS, inertia_from_ellipsoid(MASS, radii, v))
        np.testing.assert_allclose(e2, radii, rtol=1e-9)
        np.testing.assert_allclose(v2, v, atol=1e-9)


def test_solid_ellipsoid_moments():
    """A solid ellipsoid's moments are m (b^2 + c^2) / 5 and cyclic; diagonal means v = 0."""
    inertia = inertia_from_ellipsoid(2.0, [0.1, 0.2, 0.3])
    np.testing.assert_allclose(np.diag(inertia), 2.0 / 5 * np.array([0.13, 0.10, 0.05]))
    _, v = ellipsoid_from_inertia(2.0, inertia)
    np.testing.assert_allclose(v, 0.0, atol=1e-15)


def test_triangle_inequality_violation_is_rejected_with_a_clear_error():
    """A tensor with I1 >= I2 + I3 has no ellipsoid, and the error says why."""
    with pytest.raises(PlanningError, match='triangle inequality'):
        ellipsoid_from_inertia(MASS, np.diag([0.30, 0.10, 0.15]))


@pytest.mark.parametrize('inertia, words', [
    (np.array([[0.1, 0.02, 0], [0, 0.1, 0], [0, 0, 0.1]]), 'not symmetric'),
    (np.diag([0.1, 0.1, -0.05]), 'not positive definite'),
    (np.eye(2), 'shape'),
])
def test_malformed_tensors_are_rejected(inertia, words):
    """Non-symmetric, indefinite or wrongly shaped tensors raise PlanningError naming the cause."""
    with pytest.raises(PlanningError, match=words):
        ellipsoid_from_inertia(MASS, inertia)


def test_rotation_vector_log_inverts_exp_up_to_pi():
    """log(exp(phi)) = phi for |phi| < pi, including near 0 and near pi."""
    rng = np.random.default_rng(3)
    for angle in (0.0, 1e-9, 1e-3, 0.5, 2.0, np.pi - 1e-6):
        axis = rng.normal(size=3)
        phi = angle * axis / np.linalg.norm(axis)
        np.testing.assert_allclose(so3.log(so3.exp(phi)), phi, atol=1e-8)
