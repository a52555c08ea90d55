# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Automatic blend tracking, Section V-C, Eq. 7.

E_B = 1/2 ||gamma tau_a + (1 - gamma) tau_b - tau||^2, with tau_a, tau_b from Eq. 6 for reference
poses r_a, r_b (target velocities zero) and 0 <= gamma <= 1 a decision variable: the QP picks the
blend. Rows: (tau_a - tau_b) gamma - tau = -tau_b. Gains per joint as in the pose tracker.
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.control.objectives import Objective, Term, term
from rotation_control.control.objectives.pose_tracker import JointGains, pose_torque

if TYPE_CHECKING:
    from rotation_control.control.wbc_problem import ControlContext


class BlendObjective(Objective):
    """Eq. 7 between the two poses of ``targets.blend``."""

    name = 'blend'
    uses_points = False
    kernel_slot = 'blend'

    def __init__(self, kp: float | ArrayLike | dict, kd: float | ArrayLike | dict,
                 weight: float) -> None:
        self.kp, self.kd, self.weight = kp, kd, weight
        self.gains = JointGains(kp, kd)

    def target(self, ctx: ControlContext) -> tuple[np.ndarray, np.ndarray] | None:
        """(tau_a - tau_b, tau_b) of Eq. 7 (None when the behavior sets no blend)."""
        if ctx.targets.blend is None:
            return None
        ra, rb = ctx.targets.blend
        kp, kd = self.gains.of(ctx.robot)
        return ctx.joint_inertia * kp * (ra - rb), pose_torque(ctx, rb, None, kp, kd)

    def terms(self, ctx: ControlContext) -> list[Term]:
        """One term (tau_a - tau_b) gamma - tau = -tau_b on (tau, gamma), none without a blend."""
        target = self.target(ctx)
        if target is None:
            return []
        difference, tau_b = target       # tau_a - tau_b: the damping cancels
        na = ctx.vars.na
        A = np.empty((na, na + 1))
        A[:, :na] = -_identity(na)
        A[:, na] = difference
        return [term(self.name, A, -tau_b, self.weight, ctx.vars.tau_gamma)]


@lru_cache(maxsize=4)
def _identity(n: int) -> np.ndarray:
    eye = np.eye(n)
    eye.flags.writeable = False
    return eye
