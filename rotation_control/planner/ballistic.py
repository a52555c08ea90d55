# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Stage 2 of Fig. 3: the ballistic flight, computed directly rather than optimized (Section VII).

In flight no contact force acts: c follows gravity, L_dot = m g, H (about the CM, world frame) is
constant, and the body turns with omega = I(t)^-1 H while its inertia follows a planned schedule.
The schedule gives the ellipsoid radii e(t) in the body frame; the ellipsoid (and the excursion)
turn with the body, R_e(t) = dR(t) R_e(t0), R_phi(t) = dR(t) R_phi(t0), with dR_dot = [omega]x dR.
For a rigid body (constant radii) this is torque-free rigid-body motion, which MuJoCo reproduces.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import PlanningError
from rotation_control.planner import so3
from rotation_control.planner.centroidal_model import (ANGULAR, COM, EXCURSION, GRAVITY, LINEAR,
                                                       RADII, ROTATION, STATE_SIZE)
from rotation_control.planner.ellipsoid import principal_moments_rows


@dataclass
class InertiaSchedule:
    """Ellipsoid radii [m] over the flight: key radii at key times, smoothstep in between.

    Attributes:
        times: increasing key times [s] from 0 (take-off) to the flight duration, shape (k,).
        radii: radii at the key times, shape (k, 3); the rate is zero at every key.
    """

    times: np.ndarray
    radii: np.ndarray

    def __post_init__(self) -> None:
        self.times = np.asarray(self.times, dtype=float)
        self.radii = np.asarray(self.radii, dtype=float)
        if self.times.ndim != 1 or self.times.size < 1 or np.any(np.diff(self.times) <= 0):
            raise PlanningError(f'schedule times must increase strictly, got {self.times}')
        if self.radii.shape != (self.times.size, 3) or np.any(self.radii <= 0):
            raise PlanningError(f'schedule radii must be positive, shape ({self.times.size}, 3); '
                                f'got shape {self.radii.shape}')

    @classmethod
    def constant(cls, radii: ArrayLike, duration: float) -> InertiaSchedule:
        """The same radii throughout [0, duration]."""
        return cls(np.array([0.0, duration]), np.array([radii, radii], dtype=float))

    @property
    def duration(self) -> float:
        """Last key time [s]."""
        return float(self.times[-1])

    def __call__(self, t: float) -> np.ndarray:
        """Radii [m], shape (3,), at time t [s] (held constant outside the keys)."""
        if t <= self.times[0]:
            return self.radii[0].copy()
        if t >= self.times[-1]:
            return self.radii[-1].copy()
        i = int(np.searchsorted(self.times, t)) - 1
        s = (t - self.times[i]) / (self.times[i + 1] - self.times[i])
        w = s * s * (3 - 2 * s)
        return (1 - w) * self.radii[i] + w * self.radii[i + 1]


@dataclass
class FlightResult:
    """Samples of the flight and its far-end state.

    Attributes:
        times: sample times [s] from take-off, shape (k,).
        states: y at the samples, shape (k, 18) (excursion as a rotation vector, |phi| <= pi).
        excursion_path: integral of omega from take-off to each sample [rad], shape (k, 3):
            Eq. 1's excursion change, not wrapped (ends near -2 pi for a back flip).
    """

    times: np.ndarray
    states: np.ndarray
    excursion_path: np.ndarray

    @property
    def excursion_turned(self) -> np.ndarray:
        """Integral of omega over the whole flight [rad], shape (3,)."""
        return self.excursion_path[-1] - self.excursion_path[0]

    @property
    def takeoff(self) -> np.ndarray:
        """y_a, shape (18,)."""
        return self.states[0]

    @property
    def landing(self) -> np.ndarray:
        """y_b, shape (18,)."""
        return self.states[-1]


def _omega(mass: float, radii: np.ndarray, Re: np.ndarray, H: np.ndarray) -> np.ndarray:
    moments = np.array(principal_moments_rows(mass, radii))
    return Re @ ((Re.T @ H) / moments)


def _orthonormalize(R: np.ndarray) -> np.ndarray:
    u, _, vt = np.linalg.svd(R)
    return u @ vt


def integrate_flight(y_known: np.ndarray, duration: float, schedule: InertiaSchedule, mass: float,
                     known: str = 'takeoff', steps: int = 400,
                     gravity: np.ndarray = GRAVITY) -> FlightResult:
    """Integrate the ballistic flight from its known end (RK4 on the rotation, exact CM).

    Args:
        y_known: state at take-off (known='takeoff') or at touch-down (known='landing').
        duration: flight time T2 [s]; schedule: :class:`InertiaSchedule` over [0, T2].
        mass: [kg]; steps: RK4 steps over the flight.

    Returns:
        FlightResult with samples ordered from take-off to touch-down.
    """
    if known not in ('takeoff', 'landing'):
        raise PlanningError(f"known must be 'takeoff' or 'landing', got '{known}'")
    if not duration > 0:
        raise PlanningError(f'flight duration must be positive, got {duration} s')
    y_known = np.asarray(y_known, dtype=float)
    if y_known.shape != (STATE_SIZE,):
        raise PlanningError(f'state must have shape (18,), got {y_known.shape}')
    t_known = 0.0 if known == 'takeoff' else duration
    dt = (duration if known == 'takeoff' else -duration) / steps
    H = y_known[ANGULAR]
    R_e0, R_phi0 = so3.exp(y_known[ROTATION]), so3.exp(y_known[EXCURSION])
    dR = np.eye(3)
    times, rotations, turned = [t_known], [dR], [np.zeros(3)]
    total = np.zeros(3)
    t = t_known

    def rate(t: float, dR: np.ndarray) -> np.ndarray:
        return so3.hat(_omega(mass, schedule(t), dR @ R_e0, H)) @ dR

    for i in range(steps):
        w0 = _omega(mass, schedule(t), dR @ R_e0, H)
        k1 = rate(t, dR)
        k2 = rate(t + dt / 2, dR + dt / 2 * k1)
        k3 = rate(t + dt / 2, dR + dt / 2 * k2)
        k4 = rate(t + dt, dR + dt * k3)
        dR = _orthonormalize(dR + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4))
        t = t_known + (i + 1) * dt if i + 1 < steps else duration - t_known
        w1 = _omega(mass, schedule(t), dR @ R_e0, H)
        total = total + dt * (w0 + w1) / 2
        times.append(t)
        rotations.append(dR)
        turned.append(total.copy())
    order = slice(None) if known == 'takeoff' else slice(None, None, -1)
    knots = np.array(times)[order]
    states = np.array([_state_at(y_known, t_known, tk, Rk, schedule, mass, gravity, R_e0, R_phi0)
                       for tk, Rk in zip(knots, rotations[order])])
    path = np.array(turned)[order]
    return FlightResult(times=knots, states=states, excursion_path=path - path[0])


def _state_at(y_known: np.ndarray, t_known: float, t: float, dR: np.ndarray,
              schedule: InertiaSchedule, mass: float, gravity: np.ndarray, R_e0: np.ndarray,
              R_phi0: np.ndarray) -> np.ndarray:
    tau = t - t_known
    v_known = y_known[LINEAR] / mass
    y = np.empty(STATE_SIZE)
    y[COM] = y_known[COM] + v_known * tau + 0.5 * gravity * tau ** 2
    y[LINEAR] = y_known[LINEAR] + mass * gravity * tau
    y[ANGULAR] = y_known[ANGULAR]
    y[RADII] = schedule(t)
    y[ROTATION] = so3.log(dR @ R_e0)
    y[EXCURSION] = so3.log(dR @ R_phi0)
    return y
