# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Floating-base state estimation.

From the IMU and leg kinematics, or from the joints alone with a flat support foot (core, no ROS).
"""
from rotation_control.estimation.flat_foot_estimator import FlatFootEstimator
from rotation_control.estimation.leg_imu_estimator import LegImuEstimator

__all__ = ['FlatFootEstimator', 'LegImuEstimator']
