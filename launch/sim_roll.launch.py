# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""ros2 launch rotation_control sim_roll.launch.py [sim:=mujoco] [behavior:=forward_roll] ...

The simulated humanoid and the control graph in lockstep. The graph (processes, parameters,
remappings, arguments) is declared once in config/graphs/sim_roll.yaml, which
`rotation-control launch sim_roll` starts the same way without ROS 2's launch installed.
Arguments: see `rotation-control launch --show-args sim_roll`.
"""
from rotation_control.launch_graph import launch_description

GRAPH = 'sim_roll'


def generate_launch_description():
    """DeclareLaunchArgument per graph argument, then the graph's Node/LifecycleNode actions."""
    return launch_description(GRAPH)
