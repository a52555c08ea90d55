# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`wbc_controller`: joint commands for each tick on ``/joint_commands``.

Waits for ``/joint_states``, ``/odom``, the excursion and ``/active_contacts`` of one tick, runs
the behavior's controller with that contact set (the QP's second pass) and publishes a
sensor_msgs/JointState whose ``effort`` holds the torques [N m], whose ``position`` [rad] and
``velocity`` [rad/s] hold the targets of servos that close their own loop (torque-consistent:
with the gains below their loop makes the QP's torques over the step;
control/servo_targets.py), and whose stamp is the tick's, so the hardware applies it to exactly
that tick.

Each tick's QP status goes on ``~/qp_status`` (diagnostic_msgs/DiagnosticStatus: OK, or ERROR
when the QP failed and joint damping was commanded; each pass's solver status and iterations;
:func:`rotation_control.recording.run_topics.qp_status`), and a QP behavior's targets, as the
rotation indices they steer, on ``/rotation_targets/{excursion,angular_momentum,angular_velocity,
com_velocity}`` (geometry_msgs/Vector3Stamped in ``odom_frame``, the tick's stamp); both only
while someone subscribes (a recorder, a live view).

The gains go out latched on ``/joint_command_gains``, a sensor_msgs/JointState used as a named
per-joint array: ``position`` = stiffness kp [N m/rad], ``velocity`` = damping kd [N m s/rad],
``effort`` empty (common_interfaces has no gains type; see the README).
"""
import sys

from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import Vector3Stamped
from rclpy.node import Node
from sensor_msgs.msg import JointState

from rotation_control.nodes import conversions as cv
from rotation_control.nodes import qos
from rotation_control.nodes.contact_supervisor import behavior_step
from rotation_control.nodes.node_spin import Parameters
from rotation_control.nodes.tick_inputs import subscribe_tick
from rotation_control.sim.backend_interface import DEFAULT_CONTROL_RATE

PARAMETERS = {
    'robot': ('humanoid', 'robot: a name (humanoid, hc1) or the path of a robot config YAML'),
    'behavior': ('hold', 'behavior to run'),
    'control_rate': (DEFAULT_CONTROL_RATE, 'control rate [Hz] (the QP time step)'),
    'sim': ('', "simulator the robot is in (mujoco | lcp; '' on a robot): picks the "
            "behavior's by_sim settings"),
    'odom_frame': ('odom', 'world frame id (REP-105) of /rotation_targets/*'),
}


class WbcControllerNode(Node):
    """The whole-body controller of the active behavior."""

    def __init__(self, **kwargs):
        super().__init__('wbc_controller', **kwargs)
        self.p = Parameters(self, PARAMETERS)   # self.p(name): the value (floats as floats)
        self.step = behavior_step(self)
        self.robot = self.step.robot
        self.pub = self.create_publisher(JointState, '/joint_commands', qos.STATE,
                                         event_callbacks=qos.quiet_publisher())
        self.gains_pub = self.create_publisher(JointState, '/joint_command_gains', qos.LATCHED)
        self.status_pub = self.create_publisher(DiagnosticStatus, '~/qp_status', qos.STATE,
                                                event_callbacks=qos.quiet_publisher())
        from rotation_control.recording.run_topics import TARGETS
        self.target_pubs = {
            field: self.create_publisher(Vector3Stamped, f'/rotation_targets/{key}', qos.STATE,
                                         event_callbacks=qos.quiet_publisher())
            for key, field in TARGETS.items()}
        gains = self.step.gains
        self.gains_pub.publish(cv.joint_state(self.get_clock().now().nanoseconds,
                                              self.robot.joint_names, gains.kp, gains.kd))
        self.last = None
        self.failures = 0
        subscribe_tick(self, self._on_tick, lambda ns: self.last and self.pub.publish(self.last),
                       with_active=True, lazy_centroidal=True)   # unread when pass 1 is reused

    def _on_tick(self, ns, state, centroidal, excursion, active):
        reused = self.step.reused_first_pass
        tau = self.step.command(state, centroidal, excursion, active)
        if reused == 0 and self.step.reused_first_pass == 1:
            self.get_logger().info("pass 2 starts from the contact_supervisor's pass 1 of the "
                                   "same tick (both nodes in this process)")
        if not self.step.last_ok:
            self.failures += 1
            self.get_logger().warning('QP failed: joint damping commanded',
                                      throttle_duration_sec=1.0)
        position, velocity = self.step.targets
        self.last = cv.joint_state(ns, self.robot.joint_names, position, velocity, tau)
        self.pub.publish(self.last)
        qos.publish_if_heard(self.status_pub, lambda: self._status(ns))
        if any(qos.subscription_count(p) for p in self.target_pubs.values()):
            tracked = self.step.tracked_targets()
            if tracked is not None:
                frame = self.p('odom_frame')
                for field, pub in self.target_pubs.items():
                    pub.publish(cv.vector3_stamped(ns, tracked[field], frame))

    def _status(self, ns):
        """diagnostic_msgs/DiagnosticStatus of this tick's QP (OK, or ERROR: damping)."""
        from rotation_control.recording.run_topics import qp_status
        out = getattr(self.step, 'last_output', None)
        return cv.diagnostic_status(qp_status(ns, self.step.last_ok, out, self.failures,
                                              0.0 if out is None else out.gamma))


def main(args=None):
    """Entry point of the ``wbc_controller`` executable."""
    from rotation_control.nodes.node_spin import run_node
    sys.exit(run_node(WbcControllerNode, args, subscriptions_first=True))


if __name__ == '__main__':
    main()
