# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`behavior_manager`: which behavior and phase are active, and its fixed targets.

Publishes, latched (transient local): ``/behavior/phase`` (std_msgs/String, JSON
``{"behavior", "phase", "targets"}`` with the behavior's fixed index targets) and
``/behavior/reference_pose`` (sensor_msgs/JointState, the reference joint angles [rad]).
A flight behavior's momentum and end-effector targets come from the ``flight_planner`` node
(``/flight_plan/*``); for the behaviors here the phase is the behavior's single phase.
"""
import json
import sys

import numpy as np
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from rotation_control.nodes import conversions as cv
from rotation_control.nodes import qos
from rotation_control.nodes.node_spin import Parameters

PARAMETERS = {
    'robot': ('humanoid', 'robot: a name (humanoid, hc1) or the path of a robot config YAML'),
    'behavior': ('hold', 'behavior to run'),
}


class BehaviorManager(Node):
    """Announces the active behavior, its phase and reference pose."""

    def __init__(self, **kwargs):
        super().__init__('behavior_manager', **kwargs)
        self.p = Parameters(self, PARAMETERS)   # self.p(name): the value (floats as floats)
        from rotation_control.behaviors import make_behavior
        from rotation_control.model import RobotModel
        robot = RobotModel.load(self.p('robot'))
        name = self.p('behavior')
        behavior = make_behavior(name, robot)
        fixed = getattr(behavior, 'targets', None)
        targets = ({k: np.asarray(v).tolist() for k, v in fixed.items()}
                   if isinstance(fixed, dict) else {})
        self.phase_pub = self.create_publisher(String, '/behavior/phase', qos.LATCHED)
        self.pose_pub = self.create_publisher(JointState, '/behavior/reference_pose', qos.LATCHED)
        self.phase_pub.publish(String(data=json.dumps(
            {'behavior': name, 'phase': getattr(behavior, 'phase', name), 'targets': targets})))
        reference = getattr(behavior, 'reference', None)
        if reference is None:
            reference = behavior.initial_state()[0][7:]
        self.pose_pub.publish(cv.joint_state(0, robot.joint_names, reference, ()))
        self.get_logger().info(f'behavior {name} active')


def main(args=None):
    """Entry point of the ``behavior_manager`` executable."""
    from rotation_control.nodes.node_spin import run_node
    sys.exit(run_node(BehaviorManager, args, subscriptions_first=True))


if __name__ == '__main__':
    main()
