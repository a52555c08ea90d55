# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`hold`: released from a pose, the robot holds it with joint PD (no balance control)."""
import numpy as np

from rotation_control.config_files import require
from rotation_control.sim.backend_interface import DEFAULT_CONTROL_DT


class HoldBehavior:
    """Joint PD on a named pose: tau = kp (q_ref - q) - kd q_dot, clipped to the effort limits."""

    name = 'hold'

    def __init__(self, robot, config, config_file='<config>', dt=DEFAULT_CONTROL_DT):
        self.robot = robot
        self.pose_name = require(config, 'pose', config_file)
        self.reference = robot.pose(self.pose_name)
        self.clearance = float(require(config, 'clearance', config_file))
        self.kp = float(require(config, 'kp', config_file))
        self.kd = float(require(config, 'kd', config_file))
        self.targets = {}

    def initial_state(self):
        """Upright base, the pose's joints, lowest point `clearance` above the ground, at rest."""
        return self.robot.standing_configuration(self.pose_name, self.clearance), np.zeros(self.robot.nv)

    def command(self, state, centroidal=None, excursion=None):
        """PD torques [N m], shape (na,)."""
        tau = self.kp * (self.reference - state.q[7:]) - self.kd * state.v[6:]
        return np.clip(tau, -self.robot.effort_limit, self.robot.effort_limit)
