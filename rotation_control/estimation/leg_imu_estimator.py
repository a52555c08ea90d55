# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Floating-base estimate from the IMU and leg kinematics.

Orientation and angular velocity come from the IMU. On the ground (the accelerometer reads more
than ``flight_accel`` of specific force) the lowest candidate contact is taken to rest on the
ground plane z = 0 without slipping: it fixes the base height, and while the same point (a corner
of a box, a sphere's lowest point) stays the lowest its horizontal position stays put (leg
odometry); when another point becomes the lowest it is anchored where it is, so a foot rocking
from edge to edge moves the estimate by what the base moved, not by the foot's width. The linear
velocity is the change of position over the tick. In flight (free fall reads ~0) the base follows
a ballistic arc. Frames: world = odom (REP-105), twist in the base frame, as in the core's v.
"""
import numpy as np
import pinocchio as pin

FLIGHT_ACCEL = 2.0   # [m/s^2] specific force below which the robot is in flight (free fall: ~0)


class LegImuEstimator:
    """Base pose and twist of `robot` from IMU readings and joint angles.

    Args:
        robot: the robot model.
        flight_accel: specific-force norm below which the robot is taken to be in flight [m/s^2].
    """

    def __init__(self, robot, flight_accel=FLIGHT_ACCEL):
        self.robot = robot
        self.flight_accel = float(flight_accel)
        self.contacts = [c for c in robot.contacts if not c.is_head]
        self.p = None
        self.v_world = np.zeros(3)
        self.anchor = None  # ((contact index, corner), world xy of that point)
        self.last_ns = None
        self.in_flight = False

    def _lowest(self, q):
        """((geometry, corner), point).

        The lowest corner of any candidate, or a sphere's lowest point, relative to the base origin
        in world axes.
        """
        pin.forwardKinematics(self.robot.model, self.robot.data, q)
        corners = [c.lowest_corner(self.robot.data.oMi[c.joint_id]) for c in self.contacts]
        k = int(np.argmin([point[2] for _, point in corners]))
        return (k, corners[k][0]), corners[k][1]

    def update(self, ns, joint_q, joint_v, quat_xyzw, gyro, specific_force):
        """Estimate (q, v) at stamp `ns` [ns]; shapes (nq,), (nv,), pinocchio conventions."""
        dt = 0.0 if self.last_ns is None else (ns - self.last_ns) * 1e-9
        self.last_ns = ns
        q = np.concatenate([np.zeros(3), quat_xyzw, joint_q])
        R = pin.Quaternion(np.asarray(quat_xyzw, dtype=float)).normalized().matrix()
        self.in_flight = np.linalg.norm(specific_force) < self.flight_accel and self.p is not None
        if self.in_flight:
            g = self.robot.gravity
            self.p = self.p + self.v_world * dt + 0.5 * g * dt * dt
            self.v_world = self.v_world + g * dt
            self.anchor = None
        else:
            # the lowest point (which corner of which geometry) and where it is relative to the
            # base origin, world axes; a new lowest point is anchored where it is now
            k, rel = self._lowest(q)
            if self.anchor is None or self.anchor[0] != k or self.p is None:
                xy = (rel[:2] if self.p is None else self.p[:2] + rel[:2])
                self.anchor = (k, np.array(xy))
            p_new = np.array([self.anchor[1][0] - rel[0], self.anchor[1][1] - rel[1], -rel[2]])
            if self.p is not None and dt > 0:
                self.v_world = (p_new - self.p) / dt
            self.p = p_new
        q[:3] = self.p
        v = np.concatenate([R.T @ self.v_world, gyro, joint_v])
        return q, v
