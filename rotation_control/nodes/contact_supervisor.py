# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`contact_supervisor`: the active contact set of each tick on ``/active_contacts``.

Section VI's first pass (see :class:`rotation_control.nodes.behavior_steps.BehaviorStep`), from
``/joint_states``, ``/odom`` and the excursion of the same tick. The set is a std_msgs/String of
JSON ``{"stamp_ns": ..., "active": [names], "candidates": [names]}``.

The decisions behind it go on ``~/decisions`` (diagnostic_msgs/DiagnosticStatus, only while
someone subscribes): per geometry kept, dropped or not offered, and why (the pass-1 force and
torque against the thresholds; :mod:`rotation_control.control.supervisor_decisions`,
:func:`rotation_control.recording.run_topics.decisions_status`).
"""
import sys

from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.node import Node
from std_msgs.msg import String

from rotation_control.nodes import conversions as cv
from rotation_control.nodes import qos
from rotation_control.nodes.node_spin import Parameters
from rotation_control.nodes.tick_inputs import subscribe_tick
from rotation_control.sim.backend_interface import DEFAULT_CONTROL_RATE

PARAMETERS = {
    'robot': ('humanoid', 'robot: a name (humanoid, hc1) or the path of a robot config YAML'),
    'behavior': ('hold', 'behavior whose contact strategy is supervised'),
    'control_rate': (DEFAULT_CONTROL_RATE, 'control rate [Hz] (the QP time step)'),
    'sim': ('', "simulator the robot is in (mujoco | lcp; '' on a robot): picks the "
            "behavior's by_sim settings"),
    'touch_height': (-1.0, 'behaviors without a QP: touching below this height [m]; negative: '
                     "the robot's contact margin (config/wbc.yaml, a fraction of its height)"),
}


class ContactSupervisorNode(Node):
    """Publishes which touching contacts the controller may push with."""

    def __init__(self, **kwargs):
        super().__init__('contact_supervisor', **kwargs)
        self.p = Parameters(self, PARAMETERS)   # self.p(name): the value (floats as floats)
        self.step = behavior_step(self)
        self.robot = self.step.robot
        self.candidates = [c.name for c in self.robot.contacts if not c.held_out]
        self.pub = self.create_publisher(String, '/active_contacts', qos.STATE,
                                         event_callbacks=qos.quiet_publisher())
        self.decisions_pub = self.create_publisher(DiagnosticStatus, '~/decisions', qos.STATE,
                                                   event_callbacks=qos.quiet_publisher())
        self.last = None
        subscribe_tick(self, self._on_tick, lambda ns: self.last and self.pub.publish(self.last),
                       lazy_centroidal=self.step.qp is None)

    def _on_tick(self, ns, state, centroidal, excursion, _):
        active = self.step.active_contacts(state, centroidal, excursion, self.p('touch_height'))
        self.last = cv.contact_set(ns, active, self.candidates)
        self.pub.publish(self.last)
        qos.publish_if_heard(self.decisions_pub, lambda: self._decisions(ns))

    def _decisions(self, ns):
        from rotation_control.recording.run_topics import decisions_status
        return cv.diagnostic_status(decisions_status(ns, self.step.last_decisions()))


def behavior_step(node):
    """The BehaviorStep of the node's ``robot``, ``behavior`` and ``control_rate``.

    Shared by the supervisor and controller nodes of one process (see behavior_steps.shared_step).
    """
    from rotation_control.nodes.behavior_steps import BehaviorStep, shared_step
    key = (node.p('robot'), node.p('behavior'), node.p('control_rate'), node.p('sim'))
    return shared_step(key, lambda: BehaviorStep(load_behavior(node)[1]))


def load_behavior(node):
    """(robot, behavior) the node's parameters name.

    From its ``robot``, ``behavior``, ``control_rate`` and ``sim`` parameters.
    """
    from rotation_control.behaviors import make_behavior
    from rotation_control.model import RobotModel
    robot = RobotModel.load(node.p('robot'))
    behavior = make_behavior(node.p('behavior'), robot, dt=1.0 / node.p('control_rate'),
                             sim=node.p('sim') or None)
    return robot, behavior


def main(args=None):
    """Entry point of the ``contact_supervisor`` executable."""
    from rotation_control.nodes.node_spin import run_node
    sys.exit(run_node(ContactSupervisorNode, args, subscriptions_first=True))


if __name__ == '__main__':
    main()
