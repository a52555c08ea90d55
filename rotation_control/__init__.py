# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""rotation_control: rotation-index whole-body control of rolling and flipping.

The core (model, rotation indices, control, simulators, planner, servo protocol) never imports
rclpy; the ROS 2 nodes in :mod:`rotation_control.nodes` are thin adapters over it.
"""
import os

# MuJoCo picks its OpenGL platform when it is first imported: default to offscreen EGL so videos
# render on machines without a display (set MUJOCO_GL=osmesa or glfw to choose otherwise).
os.environ.setdefault('MUJOCO_GL', 'egl')

__version__ = '0.1.0'
