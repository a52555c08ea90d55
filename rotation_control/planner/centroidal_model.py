# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The abstract centroidal model with inertia shaping, Eq. 9 (Appendix B).

State y = (c, phi, L, H, e, v), shape (18,): CM [m], excursion (rotation vector) [rad], linear
momentum [kg m/s], angular momentum about the CM [kg m^2/s], equimomental-ellipsoid radii [m] and
rotation vector [rad]; all in the world frame. Controls: contact forces f_i [N] at fixed points
r_i [m], the radii rate e_dot [m/s] and the rotation-vector rate v_dot [rad/s]. Dynamics:
    c_dot = L / m,  L_dot = sum_i f_i + m g,  phi_dot = W(phi) I(e, v)^-1 H,
    H_dot = sum_i (r_i - c) x f_i,  e_dot = Ce(t),  v_dot = Cv(t).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.planner import so3
from rotation_control.planner.array_math import NUMPY, Array, Ops, Rows
from rotation_control.planner.ellipsoid import (ellipsoid_from_inertia,
                                                inverse_inertia_times_rows)

if TYPE_CHECKING:
    from rotation_control.indices.centroidal import CentroidalState

GRAVITY = np.array([0.0, 0.0, -9.81])   # m/s^2, REP-103 world
STATE_SIZE = 18
COM, EXCURSION, LINEAR, ANGULAR, RADII, ROTATION = (slice(0, 3), slice(3, 6), slice(6, 9),
                                                    slice(9, 12), slice(12, 15), slice(15, 18))
FIELDS = {'com': COM, 'excursion': EXCURSION, 'linear_momentum': LINEAR,
          'angular_momentum': ANGULAR, 'radii': RADII, 'rotation': ROTATION}


def _rows(a: Array, sl: slice) -> Rows:
    return tuple(a[i, :] for i in range(sl.start, sl.stop))


def state_rate(y: Array, forces: Array, contact_points: Array, radii_rate: Array,
               rotation_rate: Array, mass: float, gravity: np.ndarray = GRAVITY,
               ops: Ops = NUMPY) -> Array:
    """y_dot of Eq. 9 at K time points.

    Args:
        y: states, shape (18, K).
        forces: contact forces [N], shape (3 n, K), contact i in rows 3i..3i+2.
        contact_points: r_i [m], shape (n, 3) (numbers, or a casadi matrix).
        radii_rate, rotation_rate: e_dot [m/s] and v_dot [rad/s], shape (3, K).
        mass: total mass [kg]; gravity: shape (3,) [m/s^2].
        ops: :data:`~rotation_control.planner.array_math.NUMPY` or a casadi backend.

    Returns:
        y_dot, shape (18, K), built with ``ops.stack``.
    """
    c, phi, L, H, e, v = (_rows(y, s) for s in (COM, EXCURSION, LINEAR, ANGULAR, RADII, ROTATION))
    n = contact_points.shape[0]
    force_sum: list[Array] = [0.0, 0.0, 0.0]
    torque: list[Array] = [0.0, 0.0, 0.0]
    for i in range(n):
        f = tuple(forces[3 * i + k, :] for k in range(3))
        arm = tuple(contact_points[i, k] - c[k] for k in range(3))
        tau = so3.cross_rows(arm, f)
        for k in range(3):
            force_sum[k] = force_sum[k] + f[k]
            torque[k] = torque[k] + tau[k]
    omega = inverse_inertia_times_rows(mass, e, v, H, ops)
    phi_dot = so3.rate_map_rows(phi, omega, ops)
    rows = ([L[k] / mass for k in range(3)]
            + list(phi_dot)
            + [force_sum[k] + mass * gravity[k] + 0 * c[k] for k in range(3)]
            + [torque[k] + 0 * c[k] for k in range(3)]
            + [radii_rate[k, :] for k in range(3)]
            + [rotation_rate[k, :] for k in range(3)])
    return ops.stack(rows)


def angular_velocity(y: ArrayLike, mass: float) -> np.ndarray:
    """omega = I(e, v)^-1 H [rad/s] of states y, shape (18,) -> (3,) or (18, K) -> (3, K)."""
    states = np.asarray(y, dtype=float)
    if states.ndim == 1:
        return angular_velocity(states[:, None], mass)[:, 0]
    out = inverse_inertia_times_rows(mass, _rows(states, RADII), _rows(states, ROTATION),
                                     _rows(states, ANGULAR))
    return np.array(out)


def make_state(mass: float, com: ArrayLike, inertia: ArrayLike,
               com_velocity: ArrayLike = (0, 0, 0), angular_velocity: ArrayLike = (0, 0, 0),
               excursion: ArrayLike = (0, 0, 0)) -> np.ndarray:
    """State y, shape (18,), from CM [m], inertia about the CM [kg m^2] and velocities.

    Raises PlanningError (from :func:`ellipsoid_from_inertia`) for a non-physical inertia.
    """
    tensor = np.asarray(inertia, dtype=float)
    radii, rotvec = ellipsoid_from_inertia(mass, tensor)
    y = np.zeros(STATE_SIZE)
    y[COM] = com
    y[EXCURSION] = excursion
    y[LINEAR] = mass * np.asarray(com_velocity, dtype=float)
    y[ANGULAR] = tensor @ np.asarray(angular_velocity, dtype=float)
    y[RADII] = radii
    y[ROTATION] = rotvec
    return y


def state_from_centroidal(centroidal: CentroidalState, excursion: ArrayLike = (0, 0, 0)
                          ) -> np.ndarray:
    """State y from a :class:`rotation_control.indices.centroidal.CentroidalState`."""
    radii, rotvec = ellipsoid_from_inertia(centroidal.mass, centroidal.inertia)
    return np.concatenate([centroidal.com, excursion, centroidal.linear_momentum,
                           centroidal.angular_momentum, radii, rotvec])
