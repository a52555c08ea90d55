# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Eq. 9: the rate map W, B-splines, and the model's numpy and casadi evaluations agreeing."""
import casadi as ca
import numpy as np
import pytest

from rotation_control.planner import so3
from rotation_control.planner.bspline import UniformCubicBSpline
from rotation_control.planner.centroidal_model import (ANGULAR, COM, GRAVITY, LINEAR, make_state,
                                                       state_rate)

MASS = 3.92


def _rows(v):
    return tuple(np.atleast_1d(c) for c in v)


@pytest.mark.parametrize('phi', [[0.0, 0.0, 0.0], [0.02, -0.01, 0.03], [0.3, -1.2, 0.4],
                                 [0.0, 2.8, 0.0]])
def test_rate_map_is_the_derivative_of_log(phi):
    """W(phi) omega equals d/dt log(exp([omega] t) exp(phi)) at t = 0 (central differences)."""
    phi = np.array(phi)
    omega = np.array([0.7, -1.3, 0.4])
    h = 1e-6
    numeric = (so3.log(so3.exp(omega * h) @ so3.exp(phi))
               - so3.log(so3.exp(-omega * h) @ so3.exp(phi))) / (2 * h)
    analytic = np.array(so3.rate_map_rows(_rows(phi), _rows(omega))).ravel()
    np.testing.assert_allclose(analytic, numeric, atol=1e-6)


def test_rate_map_keeps_omega_along_phi():
    """For omega parallel to phi the excursion rate is omega (Eq. 1), even at large angles."""
    phi = np.array([0.0, -3.0, 0.0])
    omega = np.array([0.0, -7.0, 0.0])
    rate = np.array(so3.rate_map_rows(_rows(phi), _rows(omega))).ravel()
    np.testing.assert_allclose(rate, omega)


def test_small_angle_series_meets_the_closed_form():
    """Series and closed forms of the rotation coefficients agree across the switch-over."""
    x = np.array([0.3, -0.2, 0.5])
    for angle in (0.0999, 0.1001):
        v = angle * np.array([0.6, 0.0, 0.8])
        np.testing.assert_allclose(np.array(so3.rotate_rows(_rows(v), _rows(x))).ravel(),
                                   so3.exp(v) @ x, atol=1e-15)


def test_bspline_partition_of_unity_and_derivatives():
    """Basis rows sum to 1, and the derivative bases match finite differences."""
    spline = UniformCubicBSpline(7, 0.3)
    t = np.linspace(0.001, 0.299, 50)
    np.testing.assert_allclose(spline.basis(t).sum(axis=1), 1.0)
    h = 1e-6
    for order in (1, 2):
        fd = (spline.basis(t + h, order - 1) - spline.basis(t - h, order - 1)) / (2 * h)
        np.testing.assert_allclose(spline.basis(t, order), fd, atol=1e-3 * order ** 3)


def test_bspline_reproduces_cubics():
    """A least-squares fit reproduces a cubic exactly (cubics lie in the spline space)."""
    spline = UniformCubicBSpline(6, 2.0)
    t = np.linspace(0, 2, 40)
    values = (1 - 2 * t + 0.5 * t ** 3)[:, None]
    np.testing.assert_allclose(spline.evaluate(spline.fit(t, values), t), values, atol=1e-10)


def _random_inputs(rng, K, n=2):
    y = np.stack([make_state(MASS, rng.uniform(-0.1, 0.3, 3), np.diag([0.09, 0.08, 0.02]),
                             rng.normal(size=3), rng.normal(size=3), rng.uniform(-1, 1, 3))
                  for _ in range(K)], axis=1)
    return (y, rng.normal(size=(3 * n, K)) * 20, rng.uniform(-0.1, 0.1, (n, 3)),
            rng.normal(size=(3, K)) * 0.1, rng.normal(size=(3, K)))


def test_momentum_rates_are_newton_euler():
    """L_dot = sum f + m g and H_dot = sum (r - c) x f, c_dot = L / m."""
    rng = np.random.default_rng(1)
    y, f, r, e_dot, v_dot = _random_inputs(rng, 5)
    yd = state_rate(y, f, r, e_dot, v_dot, MASS)
    forces = f.T.reshape(5, 2, 3)
    np.testing.assert_allclose(yd[LINEAR].T, forces.sum(axis=1) + MASS * GRAVITY)
    arms = r[None] - y[COM].T[:, None]
    np.testing.assert_allclose(yd[ANGULAR].T, np.cross(arms, forces).sum(axis=1))
    np.testing.assert_allclose(yd[COM], y[LINEAR] / MASS)


def test_casadi_and_numpy_models_agree():
    """The same Eq. 9 code evaluated on casadi symbols gives the numpy numbers."""
    from rotation_control.planner.array_math import CasadiBackend
    rng = np.random.default_rng(2)
    y, f, r, e_dot, v_dot = _random_inputs(rng, 4)
    sym = [ca.SX.sym(name, *a.shape) for name, a in zip('yfrev', (y, f, r, e_dot, v_dot))]
    fun = ca.Function('rate', sym,
                      [state_rate(*sym[:3], *sym[3:], MASS, GRAVITY, CasadiBackend())])
    np.testing.assert_allclose(np.array(fun(y, f, r, e_dot, v_dot)),
                               state_rate(y, f, r, e_dot, v_dot, MASS), atol=1e-12)
