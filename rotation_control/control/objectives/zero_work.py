# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Zero-work contact condition as a heavily weighted objective (Section V).

The post-half-step velocity of each contact point, v_{t+h} = J (v + h a) (after velocity
integration, before position integration), is driven to zero with weight Wv = 1000.
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from rotation_control.control.objectives import Term, term

if TYPE_CHECKING:
    from rotation_control.control.wbc_problem import ControlContext


class ZeroWorkObjective:
    """||J (v + h a)||^2 with weight `weight` (the paper's Wv = 1000)."""

    name = 'zero_work'
    uses_points = True

    def __init__(self, weight: float = 1000.0) -> None:
        self.weight = weight

    def terms(self, ctx: ControlContext) -> list[Term]:
        """The zero-work term on a (none without contact points)."""
        if ctx.points.count == 0:
            return []
        J = ctx.points.stacked_jacobian()
        return [term(self.name, ctx.dt * J, -J @ ctx.v, self.weight, ctx.vars.a)]


class RegularizationObjective:
    """Small weights on a, tau and gamma so the QP is strictly convex."""

    name = 'regularization'
    uses_points = False

    def __init__(self, weight_a: float = 1e-6, weight_tau: float = 1e-4,
                 weight_gamma: float = 1e-8) -> None:
        self.weights = (weight_a, weight_tau, weight_gamma)
        self._w: dict[int, np.ndarray] = {}

    def terms(self, ctx: ControlContext) -> list[Term]:
        """The regularization term on a, tau and gamma."""
        vs = ctx.vars
        w = self._w.get(vs.n_fixed)
        if w is None:   # per layout, read-only: the same for every tick
            w = np.empty(vs.n_fixed)
            w[vs.a], w[vs.tau], w[vs.gamma] = self.weights
            w.flags.writeable = False
            self._w[vs.n_fixed] = w
        return [Term(self.name, None, _zeros(vs.n_fixed), w, slice(0, vs.n_fixed))]


class ForceRegularizationObjective:
    """A small weight on the contact forces lambda (strict convexity in every pass)."""

    name = 'regularization_lambda'
    uses_points = True

    def __init__(self, weight: float = 1e-6) -> None:
        self.weight = weight

    def terms(self, ctx: ControlContext) -> list[Term]:
        """The regularization term on lambda (none without contact points)."""
        if ctx.points.count == 0:
            return []
        return [Term(self.name, None, _zeros(3 * ctx.points.count), float(self.weight),
                     ctx.vars.lam)]


@lru_cache(maxsize=64)
def _zeros(n):
    zero = np.zeros(n)
    zero.flags.writeable = False
    return zero
