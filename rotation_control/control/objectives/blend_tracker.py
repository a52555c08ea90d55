"""Automatic blend tracking, Section V-C, Eq. 7.

E_B = 1/2 ||gamma tau_a + (1 - gamma) tau_b - tau||^2, with tau_a, tau_b from Eq. 6 for reference
poses r_a, r_b (target velocities zero) and 0 <= gamma <= 1 a decision variable: the QP picks the
blend. Rows: (tau_a - tau_b) gamma - tau = -tau_b. Gains per joint as in the pose tracker.
"""
import numpy as np

from rotation_control.control.objectives import term
from rotation_control.control.objectives.pose_tracker import JointGains, pose_torque


class BlendObjective:
    """Eq. 7 between the two poses of ``targets.blend``."""

    name = 'blend'
    uses_points = False

    def __init__(self, kp, kd, weight=1.0):
        self.kp, self.kd, self.weight = kp, kd, weight
        self.gains = JointGains(kp, kd)

    def terms(self, ctx):
        if ctx.targets.blend is None:
            return []
        ra, rb = ctx.targets.blend
        kp, kd = self.gains.of(ctx.robot)
        tau_a = pose_torque(ctx, ra, None, kp, kd)
        tau_b = pose_torque(ctx, rb, None, kp, kd)
        A = np.hstack([-np.eye(ctx.vars.na), (tau_a - tau_b)[:, None]])
        cols = np.r_[ctx.vars.tau.start:ctx.vars.tau.stop, ctx.vars.gamma]
        return [term(self.name, A, -tau_b, self.weight, cols)]
