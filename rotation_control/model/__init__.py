# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Robot model: a humanoid URDF with a free-floating base in pinocchio, plus its robot config."""
from rotation_control.model.contact_geometry import ContactGeometry
from rotation_control.model.robot_model import RobotModel

__all__ = ['ContactGeometry', 'RobotModel']
