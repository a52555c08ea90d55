# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Momentum tracking objectives, Section V-A, Eqs. 3 and 4.

E_L = 1/2 ||L_dot_d - L_dot||^2 with L_dot_d = m (Ks_L (c_hat - c) + Kd_L (c_hat_dot - c_dot))  (Eq. 3)
E_H = 1/2 ||H_dot_d - H_dot||^2 with H_dot_d = Ic (Ks_H D(phi_hat, phi) + Kd_H (omega_hat - omega))  (Eq. 4)
The momentum rate is affine in the accelerations: (L_dot, H_dot) = Ag a + Ag_dot v.
Gains are per world axis (x, y, z); a zero gain drops that axis's spring or damper (e.g. the
roll axis of a forward roll has no excursion spring: it is driven by its angular velocity alone).
"""
from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.control.objectives import Objective, Term, term
from rotation_control.indices import excursion_distance

if TYPE_CHECKING:
    from rotation_control.control.targets import Targets
    from rotation_control.control.wbc_problem import ControlContext


class _MomentumObjective(Objective):
    """1/2 ||desired rate - (Ag a + Ag_dot v)[rows]||^2 for one half of the centroidal momentum.

    Gains `kp`, `kd` [1/s^2], [1/s] per world axis; `weight` per axis or scalar. Subclasses set
    `rows` (slice of (L; H)) and implement `active(targets)` and `desired_rate(ctx)`.
    """

    name: str
    active: Callable[[Targets], bool]
    desired_rate: Callable[[ControlContext], np.ndarray]
    rows = slice(0, 3)
    uses_points = False
    kernel_slot = 'momentum'

    def __init__(self, kp: ArrayLike, kd: ArrayLike, weight: float | ArrayLike) -> None:
        self.kp, self.kd, self.weight = np.asarray(kp, float), np.asarray(kd, float), weight

    def target(self, ctx: ControlContext) -> np.ndarray | None:
        """b of the term's rows Ag[rows] a = b.

        The desired rate minus Ag_dot v (None when the behavior sets no target for this half).
        """
        if not self.active(ctx.targets):
            return None
        return self.desired_rate(ctx) - ctx.Ag_bias[self.rows]

    def terms(self, ctx: ControlContext) -> list[Term]:
        """One term Ag[rows] a = b (weight per world axis), none without a target."""
        b = self.target(ctx)
        if b is None:
            return []
        return [term(self.name, ctx.Ag[self.rows], b, self.weight, ctx.vars.a)]


class LinearMomentumObjective(_MomentumObjective):
    """Eq. 3."""

    name = 'linear_momentum'
    rows = slice(0, 3)

    @staticmethod
    def active(targets: Targets) -> bool:
        """Whether `targets` set anything this half of the momentum tracks."""
        return targets.com is not None or targets.com_velocity is not None

    def desired_rate(self, ctx: ControlContext) -> np.ndarray:
        """L_dot_d [N] of Eq. 3."""
        t, s = ctx.targets, ctx.centroidal
        rate = np.zeros(3)
        if t.com is not None:
            rate += self.kp * (t.com - s.com)
        if t.com_velocity is not None:
            rate += self.kd * (t.com_velocity - s.com_velocity)
        return s.mass * rate


class AngularMomentumObjective(_MomentumObjective):
    """Eq. 4 through the rotation indices AE (excursion) and AV (angular velocity)."""

    name = 'angular_momentum'
    rows = slice(3, 6)

    @staticmethod
    def active(targets: Targets) -> bool:
        """Whether `targets` set anything this half of the momentum tracks."""
        return targets.excursion is not None or targets.angular_velocity is not None

    def desired_rate(self, ctx: ControlContext) -> np.ndarray:
        """H_dot_d [N m] of Eq. 4."""
        t, s = ctx.targets, ctx.centroidal
        rate = np.zeros(3)
        if t.excursion is not None:
            rate += self.kp * excursion_distance(t.excursion, ctx.excursion_rotation)
        if t.angular_velocity is not None:
            rate += self.kd * (t.angular_velocity - s.angular_velocity)
        return s.inertia @ rate
