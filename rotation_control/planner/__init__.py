# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Flight planner (Section VII, Appendices B-C): centroidal model, trajectory optimization.

Pure core: no ROS. Inputs are plain numbers (mass [kg], inertia [kg m^2], contact points [m]);
:mod:`rotation_control.planner.robot_body` is the only module that reads the robot model, for
``rotation-control plan`` and the ``flight_planner`` node, and
:mod:`rotation_control.planner.timeline` samples a plan at any time for the node.
"""
