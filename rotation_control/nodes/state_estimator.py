# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`state_estimator`: the floating-base state and the rotation indices, each tick.

Inputs of one tick (matched by stamp): ``/joint_states`` and ``/imu/data`` (estimated, see
:mod:`rotation_control.estimation`), ``/joint_states`` alone (``orientation_source: flat_foot``,
a robot without an IMU: the support foot is taken to be flat on the ground, see
:class:`rotation_control.estimation.FlatFootEstimator`), or ``/joint_states`` and
``/ground_truth/odom`` (``ground_truth: true``, simulation). Outputs, all stamped with the tick:
``/odom`` (nav_msgs/Odometry, odom -> base_link), the rotation indices of Section III-A in the odom
frame (``/rotation_indices/angular_momentum`` H about the CM, ``angular_velocity`` omega = Ic^-1 H,
``excursion`` phi of Eq. 1 as an unbounded rotation vector, ``excursion_orientation`` R_phi),
``/rotation_indices/com`` and ``/rotation_indices/linear_momentum``, and ``/tf``: odom -> base_link
and every moving joint's child link from its parent link, with the URDF's fixed joints latched
once on ``/tf_static`` (as robot_state_publisher does from ``/joint_states``), where tf2_msgs is
installed (.ci/bootstrap builds it when ROS 2 comes from the PyPI wheels).
"""
import sys

from geometry_msgs.msg import PointStamped, QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState

from rotation_control.errors import RotationControlError
from rotation_control.estimation.leg_imu_estimator import FLIGHT_ACCEL
from rotation_control.indices import AngularExcursion, centroidal_state
from rotation_control.nodes import conversions as cv
from rotation_control.nodes import qos
from rotation_control.nodes.node_spin import Parameters
from rotation_control.nodes.stamp_sync import StampSync
from rotation_control.nodes.tick_inputs import subscribe_state

PARAMETERS = {
    'robot': ('humanoid', 'robot: a name (humanoid, hc1) or the path of a robot config YAML'),
    'ground_truth': (False, 'use /ground_truth/odom (simulation) instead of IMU + leg kinematics'),
    'orientation_source': ('imu', 'imu (/imu/data) | flat_foot (no IMU: the lowest foot is '
                           'flat on the ground z = 0)'),
    'flight_accel': (FLIGHT_ACCEL, 'specific force below which the robot is in flight [m/s^2]'),
    'odom_frame': ('odom', 'world frame id (REP-105)'),
    'base_frame': ('base_link', 'floating-base frame id'),
    'publish_tf': (True, 'publish odom -> base_link and the links on /tf (needs tf2_msgs)'),
}
PENETRATION_WARNING = 0.03527336860670194  # of the robot's height below the ground (RC-1: 2 cm):
#                                            the flat-foot assumption does not hold
SOURCES = {'truth': ('joints', 'truth'), 'imu': ('joints', 'imu'), 'flat_foot': ('joints',)}
DESCRIPTIONS = {'truth': 'the simulator (ground truth)', 'imu': 'the IMU and leg kinematics',
                'flat_foot': 'leg kinematics alone, the lowest foot flat on the ground (no IMU)'}
INDEX_TOPICS = {
    'angular_momentum': Vector3Stamped, 'angular_velocity': Vector3Stamped,
    'excursion': Vector3Stamped, 'excursion_orientation': QuaternionStamped,
    'com': PointStamped, 'linear_momentum': Vector3Stamped,
}


class StateEstimator(Node):
    """Floating-base state and rotation indices from the hardware's measurements."""

    def __init__(self, **kwargs):
        super().__init__('state_estimator', **kwargs)
        self.p = Parameters(self, PARAMETERS)   # self.p(name): the value (floats as floats)
        from rotation_control.model import RobotModel
        self.robot = RobotModel.load(self.p('robot'))
        self.order = cv.JointOrder(self.robot.joint_names)
        self.frame, self.base = self.p('odom_frame'), self.p('base_frame')
        self.excursion = AngularExcursion()
        self._last = None  # (ns, omega) of the previous tick, to advance the excursion
        self.cache = []
        self.odom_pub = self.create_publisher(Odometry, '/odom', qos.STATE,
                                              event_callbacks=qos.quiet_publisher())
        self.index_pubs = {k: self.create_publisher(t, f'/rotation_indices/{k}', qos.STATE,
                                                    event_callbacks=qos.quiet_publisher())
                           for k, t in INDEX_TOPICS.items()}
        self.tf_pub = self._tf_publisher()
        source = 'truth' if self.p('ground_truth') else self.p('orientation_source')
        if source not in SOURCES:
            raise RotationControlError(f"state_estimator: orientation_source '{source}' is not "
                                       f"one of {', '.join(SOURCES)}")
        self.sync = StampSync(SOURCES[source], self._on_tick, self._republish)
        subscribe_state(self, 'joints', JointState, '/joint_states',
                        lambda m: self._add('joints', m))
        if source == 'truth':
            subscribe_state(self, 'truth', Odometry, '/ground_truth/odom',
                            lambda m: self._add('truth', m))
        elif source == 'imu':
            from rotation_control.estimation import LegImuEstimator
            self.estimator = LegImuEstimator(self.robot, self.p('flight_accel'))
            subscribe_state(self, 'imu', Imu, '/imu/data', lambda m: self._add('imu', m))
        else:
            from rotation_control.estimation import FlatFootEstimator
            self.estimator = FlatFootEstimator(self.robot)
        self.get_logger().info(f'base state from {DESCRIPTIONS[source]}')

    def _tf_publisher(self):
        if not self.p('publish_tf'):
            return None
        try:
            from tf2_msgs.msg import TFMessage
        except ImportError:
            self.get_logger().info('tf2_msgs is not installed: /tf is not published (the base '
                                   'pose is on /odom)')
            return None
        import pinocchio as pin

        from rotation_control.model.link_transforms import LinkTransforms
        from rotation_control.recording.run_topics import fixed_joint_pairs
        links = LinkTransforms(self.robot)
        fixed = fixed_joint_pairs(self.robot.urdf_text)
        self.links = lambda q: [t for t in links(q) if (t[0], t[1]) not in fixed]
        if self.robot.root_link != self.base:
            self.get_logger().warning(f"base_frame '{self.base}' is not the URDF's root link "
                                      f"'{self.robot.root_link}': /tf has two trees")
        # the fixed joints once, latched (their transforms do not depend on q)
        self.tf_static_pub = self.create_publisher(TFMessage, '/tf_static', qos.LATCHED)
        static = cv.tf_message(0, None, links=[t for t in links(pin.neutral(self.robot.model))
                                               if (t[0], t[1]) in fixed])
        self.tf_static_pub.publish(static)
        return self.create_publisher(TFMessage, '/tf', qos.TF,
                                     event_callbacks=qos.quiet_publisher())

    def _add(self, key, msg):
        ns = cv.stamp_ns(msg.header.stamp)
        if self.sync.last_complete is not None and ns < self.sync.last_complete - 10 ** 9:
            self.get_logger().info('time went backwards: a new run; resetting the excursion')
            self.sync.reset()
            self.excursion, self._last = AngularExcursion(), None
        self.sync.add(key, ns, msg)

    def _state(self, ns, msgs):
        if 'truth' in msgs:
            return cv.sim_state(ns, msgs['truth'], msgs['joints'], self.order)
        qj, vj = self.order.arrays(msgs['joints'])
        from rotation_control.sim.backend_interface import SimState
        if 'imu' not in msgs:
            q, v = self.estimator.update(ns, qj, vj)
            if self.estimator.penetration > PENETRATION_WARNING * self.robot.height:
                self.get_logger().warning(
                    f'flat-foot assumption violated: the estimated pose puts the robot '
                    f'{self.estimator.penetration * 1e3:.0f} mm below the ground',
                    throttle_duration_sec=1.0)
            return SimState(t=ns * 1e-9, q=q, v=v)
        m = msgs['imu']
        o, w, a = m.orientation, m.angular_velocity, m.linear_acceleration
        q, v = self.estimator.update(ns, qj, vj, [o.x, o.y, o.z, o.w], [w.x, w.y, w.z],
                                     [a.x, a.y, a.z])
        return SimState(t=ns * 1e-9, q=q, v=v)

    def _on_tick(self, ns, msgs):
        state = self._state(ns, msgs)
        if self._last is not None:
            self.excursion.step(self._last[1], (ns - self._last[0]) * 1e-9)
        c = centroidal_state(self.robot, state.q, state.v)
        self._last = (ns, c.angular_velocity)
        f = self.frame
        out = [  # what the supervisor and controller wait on goes first
            (self.odom_pub, lambda: cv.odometry(ns, state.q[:7], state.v[:6], f, self.base)),
            (self.index_pubs['excursion'],
             lambda: cv.vector3_stamped(ns, self.excursion.vector, f)),
            (self.index_pubs['excursion_orientation'],
             lambda: cv.quaternion_stamped(ns, cv.matrix_to_quat(self.excursion.rotation), f)),
            (self.index_pubs['angular_momentum'],
             lambda: cv.vector3_stamped(ns, c.angular_momentum, f)),
            (self.index_pubs['angular_velocity'],
             lambda: cv.vector3_stamped(ns, c.angular_velocity, f)),
            (self.index_pubs['com'], lambda: cv.point_stamped(ns, c.com, f)),
            (self.index_pubs['linear_momentum'],
             lambda: cv.vector3_stamped(ns, c.linear_momentum, f)),
        ]
        if self.tf_pub is not None:
            out.append((self.tf_pub, lambda: cv.tf_message(ns, state.q[:7], f, self.base,
                                                           self.links(state.q))))
        self.cache = [[pub, make, qos.publish_if_heard(pub, make)] for pub, make in out]

    def _republish(self, ns):
        """The tick again (the hardware is still waiting): to whoever listens by now."""
        for entry in self.cache:
            pub, make, msg = entry
            if msg is not None:
                pub.publish(msg)
            else:
                entry[2] = qos.publish_if_heard(pub, make)


def main(args=None):
    """Entry point of the ``state_estimator`` executable."""
    from rotation_control.nodes.node_spin import run_node
    sys.exit(run_node(StateEstimator, args, subscriptions_first=True))


if __name__ == '__main__':
    main()
