# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Messages to and from core types; no node machinery here.

Frames (REP-105): ``odom`` is the world frame of the core (REP-103, z up), ``base_link`` the
floating base. ``nav_msgs/Odometry`` carries exactly the core's base state: pose of base_link in
odom (q[:7], quaternion x, y, z, w) and twist in base_link (v[:6]: linear velocity of the base
origin and angular velocity, both in the base frame, pinocchio's convention). Stamps are integer
nanoseconds of simulated (or hardware) time so a tick is matched exactly across nodes.
"""
import json
import math

import numpy as np
import pinocchio as pin
from builtin_interfaces.msg import Time
from geometry_msgs.msg import (PointStamped, Pose, PoseArray, PoseStamped, QuaternionStamped,
                               Vector3Stamped)
from nav_msgs.msg import Odometry, Path
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import String

from rotation_control.planner import so3
from rotation_control.sim.backend_interface import SimState

NS = 1_000_000_000


def seconds_to_ns(t):
    """Integer nanoseconds of a time `t` [s]."""
    return int(round(float(t) * 1e9))


def stamp(ns):
    """builtin_interfaces/Time of integer nanoseconds."""
    sec, nanosec = divmod(int(ns), NS)
    return Time(sec=sec, nanosec=nanosec)


def stamp_ns(time_msg):
    """Integer nanoseconds of a builtin_interfaces/Time (or a header's stamp)."""
    return int(time_msg.sec) * NS + int(time_msg.nanosec)


def joint_state(ns, names, position, velocity, effort=()):
    """sensor_msgs/JointState: angles [rad], rates [rad/s], torques [N m] of the named joints."""
    msg = JointState()
    msg.header.stamp = stamp(ns)
    msg.name = list(names)
    msg.position = floats(position)
    msg.velocity = floats(velocity)
    msg.effort = floats(effort)
    return msg


def floats(values):
    """A list of Python floats of `values` (a numpy array or a sequence of numbers).

    Converted in one numpy call rather than element by element.
    """
    return np.asarray(values, dtype=float).ravel().tolist()


def odometry(ns, q, v, frame_id='odom', child_frame_id='base_link'):
    """nav_msgs/Odometry of the base: pose q[:7] in `frame_id`, twist v[:6] in `child_frame_id`."""
    msg = Odometry()
    msg.header.stamp = stamp(ns)
    msg.header.frame_id = frame_id
    msg.child_frame_id = child_frame_id
    p, o = msg.pose.pose.position, msg.pose.pose.orientation
    p.x, p.y, p.z, o.x, o.y, o.z, o.w = floats(q[:7])
    lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
    lin.x, lin.y, lin.z, ang.x, ang.y, ang.z = floats(v[:6])
    return msg


def base_from_odometry(msg):
    """(q_base, shape (7,), v_base, shape (6,)) from nav_msgs/Odometry, quaternion normalised."""
    p, o = msg.pose.pose.position, msg.pose.pose.orientation
    lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
    x, y, z, w = o.x, o.y, o.z, o.w
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    quat = [x / norm, y / norm, z / norm, w / norm] if norm > 0 else [0.0, 0.0, 0.0, 1.0]
    return (np.array([p.x, p.y, p.z, *quat]),
            np.array([lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]))


class JointOrder:
    """Reorders JointState arrays into the robot's joint order (``robot.joint_names``)."""

    def __init__(self, joint_names):
        self.joint_names = tuple(joint_names)
        self._index = {n: i for i, n in enumerate(self.joint_names)}
        self._cache = {}

    def permutation(self, names):
        """Indices into a message's arrays giving the robot's order; KeyError on unknown names."""
        names = tuple(names)
        if names == self.joint_names:
            return None
        if names not in self._cache:
            if len(names) != len(self.joint_names) or set(names) != set(self.joint_names):
                raise KeyError(f'joint names {names} are not those of the robot')
            self._cache[names] = np.array([names.index(n) for n in self.joint_names])
        return self._cache[names]

    def arrays(self, msg):
        """(position, velocity) of a JointState in the robot's order."""
        perm = self.permutation(msg.name)
        pos, vel = np.asarray(msg.position, dtype=float), np.asarray(msg.velocity, dtype=float)
        return (pos, vel) if perm is None else (pos[perm], vel[perm])


def sim_state(ns, base_odometry, joints_msg, order):
    """Core SimState (pinocchio q, v) from the base odometry and the joint states of one tick."""
    qb, vb = base_from_odometry(base_odometry)
    qj, vj = order.arrays(joints_msg)
    return SimState(t=ns / NS, q=np.concatenate([qb, qj]), v=np.concatenate([vb, vj]))


def imu(ns, quat_xyzw, angular_velocity, specific_force, frame_id='base_link'):
    """sensor_msgs/Imu.

    Orientation of `frame_id` in odom, rates [rad/s] and specific force [m/s^2] in `frame_id` (an
    accelerometer at rest reads +9.81 up).
    """
    msg = Imu()
    msg.header.stamp = stamp(ns)
    msg.header.frame_id = frame_id
    o = msg.orientation
    o.x, o.y, o.z, o.w = floats(quat_xyzw)
    w, a = msg.angular_velocity, msg.linear_acceleration
    w.x, w.y, w.z = floats(angular_velocity)
    a.x, a.y, a.z = floats(specific_force)
    return msg


def vector3_stamped(ns, vector, frame_id='odom'):
    """geometry_msgs/Vector3Stamped."""
    msg = Vector3Stamped()
    msg.header.stamp = stamp(ns)
    msg.header.frame_id = frame_id
    msg.vector.x, msg.vector.y, msg.vector.z = floats(vector)
    return msg


def point_stamped(ns, point, frame_id='odom'):
    """geometry_msgs/PointStamped."""
    msg = PointStamped()
    msg.header.stamp = stamp(ns)
    msg.header.frame_id = frame_id
    msg.point.x, msg.point.y, msg.point.z = floats(point)
    return msg


def quaternion_stamped(ns, quat_xyzw, frame_id='odom'):
    """geometry_msgs/QuaternionStamped (x, y, z, w)."""
    msg = QuaternionStamped()
    msg.header.stamp = stamp(ns)
    msg.header.frame_id = frame_id
    q = msg.quaternion
    q.x, q.y, q.z, q.w = floats(quat_xyzw)
    return msg


def diagnostic_status(fields):
    """diagnostic_msgs/DiagnosticStatus of a dict of its fields.

    ``level`` is an int 0-3, ``values`` a list of ``{'key', 'value'}``, as run_topics.qp_status
    and decisions_status build them.
    """
    from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
    return DiagnosticStatus(level=bytes([int(fields['level'])]), name=fields['name'],
                            message=fields['message'], hardware_id=fields['hardware_id'],
                            values=[KeyValue(key=kv['key'], value=kv['value'])
                                    for kv in fields['values']])


def vector(msg):
    """numpy (3,) of a Vector3Stamped."""
    return np.array([msg.vector.x, msg.vector.y, msg.vector.z])


def quaternion(msg):
    """numpy (4,) x, y, z, w of a QuaternionStamped."""
    q = msg.quaternion
    return np.array([q.x, q.y, q.z, q.w])


def contact_set(ns, active, candidates=None):
    """std_msgs/String holding JSON ``{"stamp_ns", "active": [names], "candidates": [names]}``.

    No message of common_interfaces pairs a stamp with a list of names; a custom
    ``ContactSet.msg`` would be the typed form of this on a full ROS 2 build.
    """
    body = {'stamp_ns': int(ns), 'active': list(active)}
    if candidates is not None:
        body['candidates'] = list(candidates)
    return String(data=json.dumps(body))


def contact_forces(ns, names, forces, frame_id='odom'):
    """Contact forces as a std_msgs/String holding JSON.

    ``{"stamp_ns", "frame_id", "forces": {name: [fx, fy, fz]}}`` with the world-frame force [N] on
    every touching candidate geometry.
    """
    forces = np.asarray(forces, dtype=float)
    touching = np.flatnonzero(np.any(forces != 0.0, axis=1))
    body = {'stamp_ns': int(ns), 'frame_id': frame_id,
            'forces': {names[k]: forces[k].round(6).tolist() for k in touching}}
    return String(data=json.dumps(body))


def parse_stamped_json(msg):
    """(stamp_ns, body dict) of a String from :func:`contact_set` or :func:`contact_forces`."""
    body = json.loads(msg.data)
    return int(body['stamp_ns']), body


def quat_to_matrix(quat_xyzw):
    """Rotation matrix, shape (3, 3), of a quaternion (x, y, z, w)."""
    return pin.Quaternion(np.asarray(quat_xyzw, dtype=float)).normalized().matrix()


def matrix_to_quat(rotation):
    """Quaternion (x, y, z, w) of a rotation matrix."""
    import pinocchio as pin
    q = pin.Quaternion(np.asarray(rotation, dtype=float))
    return np.array([q.x, q.y, q.z, q.w])


def _set_pose(pose, position, rotation):
    """Fill a geometry_msgs/Pose from a position [m] and a rotation matrix."""
    p, o = pose.position, pose.orientation
    p.x, p.y, p.z = floats(position)
    o.x, o.y, o.z, o.w = floats(matrix_to_quat(rotation))


def centroidal_target(ns, sample, frame_id='odom'):
    """nav_msgs/Odometry of a flight-plan sample.

    The sample is a :class:`~rotation_control.planner.timeline.PlanSample`: pose = CM [m] and
    R_phi, twist = CM velocity [m/s] and omega [rad/s].

    Both header.frame_id and child_frame_id are `frame_id`: Odometry's twist is expressed in
    child_frame_id, and the plan's velocities are world-frame.
    """
    msg = Odometry()
    msg.header.stamp = stamp(ns)
    msg.header.frame_id = msg.child_frame_id = frame_id
    _set_pose(msg.pose.pose, sample.com, sample.excursion_rotation)
    lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
    lin.x, lin.y, lin.z = floats(sample.com_velocity)
    ang.x, ang.y, ang.z = floats(sample.angular_velocity)
    return msg


def path(stamps_ns, samples, frame_id='odom'):
    """nav_msgs/Path of plan samples: CM [m] and R_phi, each pose stamped; header at the first."""
    msg = Path()
    msg.header.stamp = stamp(stamps_ns[0])
    msg.header.frame_id = frame_id
    for ns, sample in zip(stamps_ns, samples):
        pose = PoseStamped()
        pose.header.stamp = stamp(ns)
        pose.header.frame_id = frame_id
        _set_pose(pose.pose, sample.com, sample.excursion_rotation)
        msg.poses.append(pose)
    return msg


def pose_array(ns, poses, frame_id='odom'):
    """geometry_msgs/PoseArray of poses (p [m], rotation vector [rad]), each shape (6,)."""
    msg = PoseArray()
    msg.header.stamp = stamp(ns)
    msg.header.frame_id = frame_id
    for z in poses:
        z = np.asarray(z, dtype=float)
        pose = Pose()
        _set_pose(pose, z[:3], so3.exp(z[3:]))
        msg.poses.append(pose)
    return msg


def tf_message(ns, q_base, frame_id='odom', child_frame_id='base_link', links=()):
    """tf2_msgs/TFMessage: the base transform and each link's from its parent link.

    `links`: (parent, child, translation, quaternion xyzw) as
    :class:`rotation_control.model.link_transforms.LinkTransforms` gives them; `q_base` None:
    the links only (``/tf_static``). None where tf2_msgs is not installed.
    """
    try:
        from geometry_msgs.msg import TransformStamped
        from tf2_msgs.msg import TFMessage
    except ImportError:
        return None
    header_stamp = stamp(ns)

    def transform(parent, child, xyz, xyzw):
        t = TransformStamped()
        t.header.stamp = header_stamp
        t.header.frame_id = parent
        t.child_frame_id = child
        tr, r = t.transform.translation, t.transform.rotation
        tr.x, tr.y, tr.z = floats(xyz)
        r.x, r.y, r.z, r.w = floats(xyzw)
        return t

    base = [] if q_base is None else [transform(frame_id, child_frame_id, q_base[:3], q_base[3:7])]
    return TFMessage(transforms=base + [transform(*link) for link in links])
