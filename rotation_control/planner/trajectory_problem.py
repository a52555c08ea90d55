# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The segment trajectory optimization of Eq. 10, built apart from any solver.

Decision vector x = (y_0 .. y_m, Uf, Ue, Uv): the states at the m + 1 knots t_j = j h (h = T/m),
then the B-spline control points of the contact forces (pf points of 3n forces), the radii rate
(pe points) and the rotation-vector rate (pv points), each stored point-major. Solvers see
    objective  1/2 |r(x)|^2,  r = (sqrt(Wy_j) (y_j - yhat_j), sqrt(Wu) (u - 0))   (Eq. 10's sum)
    defects    d(x) = 0       the dynamics, one defect per step: Hermite-Simpson by default
                              (4th order; 'rk4' and Eq. 10's explicit 'euler' are the others)
    limits     g(x) <= 0      unilateral contact and friction pyramid, CM-support distance bounds.
Friction is imposed on the force control points: by the B-spline's convex-hull property the force
then lies in the (convex) pyramid at every t, not only at the knots.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import cast

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import PlanningError
from rotation_control.planner.array_math import NUMPY, Array, CasadiBackend, Ops
from rotation_control.planner.bspline import UniformCubicBSpline
from rotation_control.planner.centroidal_model import COM, GRAVITY, STATE_SIZE, state_rate

INTEGRATORS = ('hermite_simpson', 'rk4', 'euler')
# The code's defaults where a planner config (config/flight_planner.yaml: `splines`, `weights`)
# is silent; a behavior's entry there sets them.
SPLINE_POINTS = {'force_points': 8, 'radii_points': 6, 'rotation_points': 6}   # pf, pe, pv
EFFORT_WEIGHTS = {   # Wu on the control points: effort traded against tracking
    'force': 1e-4,          # [1/N^2] on the contact forces
    'radii_rate': 1.0,      # [s^2/m^2] on the ellipsoid radii rate (inertia shaping)
    'rotation_rate': 0.1,   # [s^2/rad^2] on the ellipsoid rotation-vector rate
}


# y_dot of the states Yk (18, K) under forces (3n, K), e_dot (3, K) and v_dot (3, K)
RateFunction = Callable[[Array, Array, Array, Array], Array]


def combine_stages(stages: Sequence[Array]) -> Array:
    """The step's mean slope from stage derivatives: RK4's (k1 + 2 k2 + 2 k3 + k4) / 6, or k1."""
    if len(stages) == 1:
        return stages[0]
    k1, k2, k3, k4 = stages
    return (k1 + 2 * k2 + 2 * k3 + k4) / 6


@dataclass
class TrajectoryProblem:
    """One phase of Eq. 10.

    Attributes:
        mass: total mass [kg].
        duration: phase length T [s].
        n_steps: integration steps m (m + 1 knots).
        contact_points: r_i [m], shape (n, 3); may be empty (shape (0, 3)).
        reference: yhat_j, shape (m + 1, 18).
        state_weights: diagonal of Wy_j, shape (m + 1, 18); large at j = 0 and j = m to meet the
            phase's start and end states, small elsewhere (tracking the reference loosely).
        force_points, radii_points, rotation_points: B-spline control point counts pf, pe, pv
            (default :data:`SPLINE_POINTS`).
        force_weight: Wu on force control points [1/N^2]: trades effort against tracking.
        radii_rate_weight [s^2/m^2], rotation_rate_weight [s^2/rad^2]: Wu on inertia shaping
            (the three Wu default to :data:`EFFORT_WEIGHTS`).
        friction: Coulomb coefficient mu of the pyramid |f_t|_inf <= mu f_n (normal = world z).
        support: point the CM distance is measured from [m], shape (3,).
        com_distance: (c_min, c_max) [m] or None for no bound.
        integrator: 'hermite_simpson' (default), 'rk4' or 'euler' (Eq. 10 as printed). Euler's
            O(h) error over a phase is centimetres at the knot counts used here.
    """

    mass: float
    duration: float
    n_steps: int
    contact_points: np.ndarray
    reference: np.ndarray
    state_weights: np.ndarray
    friction: float
    force_points: int = SPLINE_POINTS['force_points']
    radii_points: int = SPLINE_POINTS['radii_points']
    rotation_points: int = SPLINE_POINTS['rotation_points']
    force_weight: float = EFFORT_WEIGHTS['force']
    radii_rate_weight: float = EFFORT_WEIGHTS['radii_rate']
    rotation_rate_weight: float = EFFORT_WEIGHTS['rotation_rate']
    support: np.ndarray = field(default_factory=lambda: np.zeros(3))
    com_distance: tuple[float, float] | None = None
    integrator: str = 'hermite_simpson'
    gravity: np.ndarray = field(default_factory=lambda: GRAVITY.copy())

    def __post_init__(self) -> None:
        self.contact_points = np.asarray(self.contact_points, dtype=float).reshape(-1, 3)
        self.reference = np.asarray(self.reference, dtype=float)
        self.state_weights = np.asarray(self.state_weights, dtype=float)
        self.support = np.asarray(self.support, dtype=float)
        knots = (self.n_steps + 1, STATE_SIZE)
        for name in ('reference', 'state_weights'):
            if getattr(self, name).shape != knots:
                raise PlanningError(f'{name} must have shape {knots} (knots, state), got '
                                    f'{getattr(self, name).shape}')
        if np.any(self.state_weights < 0):
            raise PlanningError('state_weights must be non-negative')
        if self.integrator not in INTEGRATORS:
            raise PlanningError(f"unknown integrator '{self.integrator}'; valid choices: "
                                f"{', '.join(INTEGRATORS)}")
        if self.mass <= 0 or self.duration <= 0 or self.n_steps < 2:
            raise PlanningError(f'need mass > 0, duration > 0 and n_steps >= 2; got {self.mass} '
                                f'kg, '
                                f'{self.duration} s, {self.n_steps} steps')
        self.splines = {
            'force': UniformCubicBSpline(self.force_points, self.duration),
            'radii': UniformCubicBSpline(self.radii_points, self.duration),
            'rotation': UniformCubicBSpline(self.rotation_points, self.duration)}
        h = self.step
        self.times = np.linspace(0, self.duration, self.n_steps + 1)
        starts = self.times[:-1]
        self._sample_times = {'start': starts, 'mid': starts + h / 2, 'end': starts + h}
        self._bases = {(name, when): spline.basis(t).T
                       for name, spline in self.splines.items()
                       for when, t in self._sample_times.items()}
        self._knot_basis = {name: spline.basis(self.times).T
                            for name, spline in self.splines.items()}

    # -- layout ---------------------------------------------------------------------------------
    @property
    def step(self) -> float:
        """Integration step h = T / m [s]."""
        return self.duration / self.n_steps

    @property
    def n_contacts(self) -> int:
        """Number n of contact points."""
        return self.contact_points.shape[0]

    @property
    def sizes(self) -> tuple[int, int, int, int]:
        """Lengths of the blocks of x: states, force, radii-rate and rotation-rate points."""
        return (STATE_SIZE * (self.n_steps + 1), 3 * self.n_contacts * self.force_points,
                3 * self.radii_points, 3 * self.rotation_points)

    @property
    def n_variables(self) -> int:
        """Length of x."""
        return sum(self.sizes)

    def split(self, x: Array, ops: Ops = NUMPY) -> tuple[Array, Array, Array, Array]:
        """(Y, Uf, Ue, Uv) as column matrices: Y (18, m+1), Uf (3n, pf), Ue (3, pe), Uv (3, pv).

        Uf is None for a problem without contacts.
        """
        a, b, c, _ = self.sizes
        Y = ops.columns(x[:a], STATE_SIZE, self.n_steps + 1)
        Uf = ops.columns(x[a:a + b], 3 * self.n_contacts, self.force_points) if b else None
        Ue = ops.columns(x[a + b:a + b + c], 3, self.radii_points)
        Uv = ops.columns(x[a + b + c:], 3, self.rotation_points)
        return Y, Uf, Ue, Uv

    def join(self, Y: np.ndarray, Uf: np.ndarray | None, Ue: np.ndarray, Uv: np.ndarray
             ) -> np.ndarray:
        """x from the column matrices of :meth:`split` (numpy)."""
        parts = [NUMPY.flat(Y), NUMPY.flat(Ue), NUMPY.flat(Uv)]
        if self.n_contacts:
            parts.insert(1, NUMPY.flat(Uf))
        return np.concatenate(parts)

    # -- the three parts of Eq. 10 --------------------------------------------------------------
    def _rate(self, Yk: Array, controls: tuple[Array, Array, Array], when: str, ops: Ops,
              rate: RateFunction) -> Array:
        Uf, Ue, Uv = controls
        if self.n_contacts:
            forces = ops.matmul(Uf, self._bases[('force', when)])
        else:
            forces = np.zeros((0, self.n_steps))  # no contact: the loop over contacts is empty
        return rate(Yk, forces, ops.matmul(Ue, self._bases[('radii', when)]),
                    ops.matmul(Uv, self._bases[('rotation', when)]))

    def _model(self, ops: Ops, contact_points: Array | None) -> RateFunction:
        cp = self.contact_points if contact_points is None else contact_points

        def rate(Yk: Array, forces: Array, e_dot: Array, v_dot: Array) -> Array:
            return state_rate(Yk, forces, cp, e_dot, v_dot, self.mass, self.gravity, ops)
        return rate

    def stage_rates(self, x: Array, ops: Ops = NUMPY, contact_points: Array | None = None
                    ) -> tuple[Array, ...]:
        """RK4's stage derivatives (k1, k2, k3, k4), each shape (18, m); (k1,) for Euler."""
        rate = self._model(ops, contact_points)
        Y, Uf, Ue, Uv = self.split(x, ops)
        u = (Uf, Ue, Uv)
        Y0, h = Y[:, :-1], self.step
        k1 = self._rate(Y0, u, 'start', ops, rate)
        if self.integrator == 'euler':
            return (k1,)
        k2 = self._rate(Y0 + (h / 2) * k1, u, 'mid', ops, rate)
        k3 = self._rate(Y0 + (h / 2) * k2, u, 'mid', ops, rate)
        k4 = self._rate(Y0 + h * k3, u, 'end', ops, rate)
        return k1, k2, k3, k4

    def knot_rate(self, x: Array, ops: Ops = NUMPY, contact_points: Array | None = None) -> Array:
        """Eq. 9 at the knots, y_dot_j, shape (18, m + 1)."""
        cp = self.contact_points if contact_points is None else contact_points
        Y, Uf, Ue, Uv = self.split(x, ops)
        forces = (ops.matmul(Uf, self._knot_basis['force']) if self.n_contacts
                  else np.zeros((0, self.n_steps + 1)))
        return state_rate(Y, forces, cp, ops.matmul(Ue, self._knot_basis['radii']),
                          ops.matmul(Uv, self._knot_basis['rotation']), self.mass, self.gravity,
                          ops)

    def hermite_simpson_midpoints(self, x: Array, ops: Ops = NUMPY,
                                  contact_points: Array | None = None) -> tuple[Array, Array]:
        """(y_mid (18, m), y_dot at the knots): y_mid = (y_j + y_j+1) / 2 + h (f_j - f_j+1) / 8."""
        Y = self.split(x, ops)[0]
        F = self.knot_rate(x, ops, contact_points)
        return (Y[:, :-1] + Y[:, 1:]) / 2 + (self.step / 8) * (F[:, :-1] - F[:, 1:]), F

    def defects(self, x: Array, ops: Ops = NUMPY, contact_points: Array | None = None) -> Array:
        """Dynamics residuals y_{j+1} - step(y_j), length 18 m (zero for a feasible x).

        With numpy, x of shape (n, P) evaluates P decision vectors at once (shape (18 m, P)).
        """
        Y = self.split(x, ops)[0]
        if self.integrator == 'hermite_simpson':
            Ym, F = self.hermite_simpson_midpoints(x, ops, contact_points)
            _, Uf, Ue, Uv = self.split(x, ops)
            Fm = self._rate(Ym, (Uf, Ue, Uv), 'mid', ops, self._model(ops, contact_points))
            return ops.flat(Y[:, 1:] - Y[:, :-1]
                            - (self.step / 6) * (F[:, :-1] + 4 * Fm + F[:, 1:]))
        return ops.flat(Y[:, 1:] - Y[:, :-1] - self.step * combine_stages(
            self.stage_rates(x, ops, contact_points)))

    def limits(self, x: Array, ops: Ops = NUMPY, support: Array | None = None) -> Array:
        """Inequality residuals g(x) <= 0: friction on force control points, then CM distance."""
        s = self.support if support is None else support
        Y, Uf, _, _ = self.split(x, ops)
        parts: list[Array] = []
        mu = self.friction
        for i in range(self.n_contacts):
            fx, fy, fz = (Uf[3 * i + k, :] for k in range(3))
            parts += [-fz, fx - mu * fz, -fx - mu * fz, fy - mu * fz, -fy - mu * fz]
        if self.com_distance is not None:
            lo, hi = self.com_distance
            d_sq = sum((Y[COM.start + k, :] - s[k]) ** 2 for k in range(3))
            parts += [lo * lo - d_sq, d_sq - hi * hi]
        if not parts:
            return np.zeros(0)
        return ops.concat_rows(parts)

    def objective_residuals(self, x: Array, ops: Ops = NUMPY, reference: Array | None = None,
                            sqrt_weights: Array | None = None) -> Array:
        """r(x) with objective 1/2 |r|^2: weighted state tracking, then controls towards zero."""
        ref = self.reference if reference is None else reference
        w = np.sqrt(self.state_weights) if sqrt_weights is None else sqrt_weights
        a, b, c, _ = self.sizes
        Y = ops.columns(x[:a], STATE_SIZE, self.n_steps + 1)
        if ops is NUMPY:
            extra = (None,) * (np.ndim(x) - 1)
            tracking = ops.flat(w.T[(...,) + extra] * (Y - ref.T[(...,) + extra]))
        else:
            tracking = ops.flat(w * (Y - ref))
        weights = np.concatenate([np.full(b, np.sqrt(self.force_weight)),
                                  np.full(c, np.sqrt(self.radii_rate_weight)),
                                  np.full(3 * self.rotation_points,
                                          np.sqrt(self.rotation_rate_weight))])
        if ops is NUMPY:
            controls = weights.reshape((-1,) + (1,) * (np.ndim(x) - 1)) * x[a:]
        else:
            controls = x[a:] * cast(CasadiBackend, ops).ca.DM(weights)
        return ops.concat([tracking, controls])

    # -- helpers for solvers and checks ---------------------------------------------------------
    def initial_guess(self) -> np.ndarray:
        """x with y = reference, forces carrying the weight equally, and zero inertia rates."""
        Y = self.reference.T.copy()
        Uf = np.zeros((3 * self.n_contacts, self.force_points))
        if self.n_contacts:
            Uf[2::3, :] = -self.mass * self.gravity[2] / self.n_contacts
        return self.join(Y, Uf, np.zeros((3, self.radii_points)),
                         np.zeros((3, self.rotation_points)))

    def controls_at(self, x: ArrayLike, t: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(forces (3n, K), radii rate (3, K), rotation rate (3, K)) at times t [s]."""
        _, Uf, Ue, Uv = self.split(np.asarray(x, dtype=float))
        times = np.atleast_1d(t)
        forces = (Uf @ self.splines['force'].basis(times).T if self.n_contacts
                  else np.zeros((0, times.size)))
        return (forces, Ue @ self.splines['radii'].basis(times).T,
                Uv @ self.splines['rotation'].basis(times).T)

    def rate_at(self, x: ArrayLike, t: float, y: ArrayLike) -> np.ndarray:
        """y_dot, shape (18,), of the continuous dynamics (Eq. 9) at time t [s] and state y."""
        f, e_dot, v_dot = self.controls_at(x, [t])
        state = np.asarray(y, dtype=float)[:, None]
        return state_rate(state, f, self.contact_points, e_dot, v_dot,
                          self.mass, self.gravity)[:, 0]
