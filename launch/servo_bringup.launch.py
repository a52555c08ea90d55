# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""ros2 launch rotation_control servo_bringup.launch.py [port:=/dev/ttyUSB0] [baud:=4000000] ...

The real robot on its Dynamixel bus, free-running at the control rate, with the control graph.
Declared once in config/graphs/servo_bringup.yaml, which `rotation-control launch servo_bringup`
starts the same way without ROS 2's launch installed. Arguments: port, baud, servo_config,
operating_mode,
behavior, robot, control_rate, orientation_source (flat_foot: the bus has no IMU), arm_ticks,
composed, realtime_priority, stats_path (see `rotation-control launch --show-args
servo_bringup`).
"""
from rotation_control.launch_graph import launch_description

GRAPH = 'servo_bringup'


def generate_launch_description():
    """DeclareLaunchArgument per graph argument, then the graph's Node/LifecycleNode actions."""
    return launch_description(GRAPH)
