# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`hold`: released from a pose, the robot holds it with joint PD (no balance control)."""
import numpy as np


class HoldBehavior:
    """Joint PD on a named pose: tau = kp (q_ref - q) - kd q_dot, clipped to the effort limits."""

    name = 'hold'

    def __init__(self, robot, config, config_file='<config>', dt=1 / 60):
        self.robot = robot
        self.pose_name = config.get('pose', 'crouch')
        self.reference = robot.pose(self.pose_name)
        self.clearance = float(config.get('clearance', 0.01))
        self.kp = float(config.get('kp', 20.0))
        self.kd = float(config.get('kd', 0.4))
        self.targets = {}

    def initial_state(self):
        """Upright base, the pose's joints, lowest point `clearance` above the ground, at rest."""
        return self.robot.standing_configuration(self.pose_name, self.clearance), np.zeros(self.robot.nv)

    def command(self, state, centroidal=None, excursion=None):
        """PD torques [N m], shape (na,)."""
        tau = self.kp * (self.reference - state.q[7:]) - self.kd * state.v[6:]
        return np.clip(tau, -self.robot.effort_limit, self.robot.effort_limit)
