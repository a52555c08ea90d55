# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Zero-work contact condition as a heavily weighted objective (Section V), and the QP's regularization.

The small regularization weights keep the QP strictly convex.

The post-half-step velocity of each contact point, v_{t+h} = J (v + h a) (after velocity
integration, before position integration), is driven to zero with weight Wv = 1000.
"""
from __future__ import annotations

from collections.abc import Mapping
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np

from rotation_control.control.objectives import Objective, Term, term

if TYPE_CHECKING:
    from rotation_control.control.wbc_problem import ControlContext
    from rotation_control.model import RobotModel


def zero_work_weight(robot: RobotModel, section: Mapping[str, Any]) -> float:
    """W_v of the zero-work objective.

    ``weight`` as given, or ``normalised_weight`` x (m l)^2 with the robot's mass m [kg] and height
    l [m] (:attr:`RobotModel.height`), so one setting weighs the contact velocities alike against
    the momentum and torque terms at any size.
    """
    if 'weight' in section:
        return section['weight']
    return float(section['normalised_weight']) * (robot.mass * robot.height) ** 2


class ZeroWorkObjective(Objective):
    """||J (v + h a)||^2 with weight `weight` (the paper's Wv = 1000)."""

    name = 'zero_work'
    uses_points = True
    kernel_slot = 'zero_work'

    def __init__(self, weight: float) -> None:
        self.weight = weight

    @classmethod
    def from_config(cls, robot: RobotModel, section: Mapping[str, Any]) -> ZeroWorkObjective:
        """W_v from ``weight`` or ``normalised_weight`` (see :func:`zero_work_weight`)."""
        return cls(weight=zero_work_weight(robot, section))

    def terms(self, ctx: ControlContext) -> list[Term]:
        """One term h J a = -J v over the contact points' rows, none without points."""
        if ctx.points.count == 0:
            return []
        J = ctx.points.stacked_jacobian()
        return [term(self.name, ctx.dt * J, -J @ ctx.v, self.weight, ctx.vars.a)]


class RegularizationObjective(Objective):
    """Small weights on a, tau and gamma so the QP is strictly convex.

    The settings are config/wbc.yaml's ``regularization``. The weight on a scales as the
    zero-work weight does (``normalised_weight_a`` x (m l)^2, or ``weight_a`` as given): both
    act on accelerations, and with a fixed weight the ratio of the two grows with the robot's
    size, from 10^9 on RC-1 to 3 x 10^12 on HC-1, where DAQP then needed up to 13 352 active-set
    changes per solve (median 792) for HC-1's stand instead of 63 (median 36).
    """

    name = 'regularization'
    uses_points = False
    kernel_slot = 'regularization'

    def __init__(self, weight_a: float, weight_tau: float, weight_gamma: float) -> None:
        self.weights = (weight_a, weight_tau, weight_gamma)
        self.weight = self.weights   # the objective's weight: (w_a, w_tau, w_gamma)
        self._w: dict[int, np.ndarray] = {}

    @classmethod
    def from_config(cls, robot: RobotModel, section: Mapping[str, Any]) -> RegularizationObjective:
        """The weights of ``regularization``; w_a from ``weight_a`` or ``normalised_weight_a``."""
        settings = dict(section)
        if 'normalised_weight_a' in settings:
            settings['weight_a'] = (float(settings.pop('normalised_weight_a'))
                                    * (robot.mass * robot.height) ** 2)
        return cls(**settings)

    def terms(self, ctx: ControlContext) -> list[Term]:
        """One diagonal term (a, tau, gamma) = 0 over the contact-independent prefix of x."""
        vs = ctx.vars
        w = self._w.get(vs.n_fixed)
        if w is None:   # per layout, read-only: the same for every tick
            w = np.empty(vs.n_fixed)
            w[vs.a], w[vs.tau], w[vs.gamma] = self.weights
            w.flags.writeable = False
            self._w[vs.n_fixed] = w
        return [Term(self.name, None, _zeros(vs.n_fixed), w, slice(0, vs.n_fixed))]


class ForceRegularizationObjective(Objective):
    """A small weight on the contact forces lambda (strict convexity in every pass).

    The setting is config/wbc.yaml's ``regularization_lambda``.
    """

    name = 'regularization_lambda'
    uses_points = True
    kernel_slot = 'force_regularization'
    weight: float   # a scalar (the kernel's slot takes one weight)

    def __init__(self, weight: float) -> None:
        self.weight = weight

    def terms(self, ctx: ControlContext) -> list[Term]:
        """One diagonal term lambda = 0, none without points."""
        if ctx.points.count == 0:
            return []
        return [Term(self.name, None, _zeros(3 * ctx.points.count), float(self.weight),
                     ctx.vars.lam)]


@lru_cache(maxsize=64)
def _zeros(n: int) -> np.ndarray:
    zero = np.zeros(n)
    zero.flags.writeable = False
    return zero
