# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Floating-base estimate from joint encoders alone: the support foot is flat on the ground.

For a robot without an IMU (the servo bus has none). Assumptions, all of them needed:

- the ground is the horizontal plane z = 0 of the odom frame;
- one foot, the support foot, rests flat on it: the sole (the bottom face of the foot's contact
  box, whose local z axis is the sole normal) lies in z = 0, and the foot neither slips nor
  rotates while it stays the support foot;
- of the two feet, the support foot is the one that, assumed flat, leaves the other foot
  highest above the ground (the other foot is lifted, or at worst tilted into the ground the
  least); the current one is kept (double stance: both flat) until the other foot is better by
  more than ``switch_margin``.

Under these assumptions the joint angles fix the whole base pose up to the support foot's place
and heading on the ground, which are kept from the moment it became the support foot (at the
start: base at x = y = 0 with zero yaw). The base twist is the one that keeps the support foot
still: with the foot joint's body Jacobian J = [J_base | J_joints],
J_base v_base = -J_joints q_dot.
It is wrong whenever the assumptions are: in flight, rolling, on a slope, or on a foot that tips
onto its edge (:attr:`FlatFootEstimator.penetration` then reports how far below the ground the
assumed pose puts the rest of the robot). Frames: world = odom (REP-105), twist in the base frame,
as in the core's v.
"""
import math

import numpy as np
import pinocchio as pin

from rotation_control.errors import ModelError


def _yaw(rotation):
    """Heading [rad] of a rotation matrix (angle of its x axis about world z)."""
    return math.atan2(rotation[1, 0], rotation[0, 0])


def _rot_z(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


SWITCH_MARGIN = 0.003527336860670194   # of the robot's height (RC-1: 2 mm)


class FlatFootEstimator:
    """Base pose and twist of `robot` from joint angles and rates, no IMU.

    Args:
        robot: the robot model; ``robot.feet`` names the foot contact boxes.
        switch_margin: hysteresis of the support foot's choice [m] (default: SWITCH_MARGIN of
            the robot's height, 2 mm on RC-1).
        check_period: updates between checks of :attr:`penetration`.
    """

    def __init__(self, robot, switch_margin=None, check_period=10):
        self.robot = robot
        self.switch_margin = (SWITCH_MARGIN * robot.height if switch_margin is None
                              else float(switch_margin))
        self.check_period = int(check_period)
        self._updates = 0
        self.feet = [robot.contacts[robot.contact_index(robot.feet[side])]
                     for side in sorted(robot.feet)]
        for foot in self.feet:
            if foot.kind != 'box':
                raise ModelError(f"foot contact '{foot.name}' is a {foot.kind}; the flat-foot "
                                 'estimator needs a box (its bottom face is the sole)')
        self.others = [c for c in robot.contacts if not c.is_head]
        self.support = None       # index into self.feet
        self.anchor = None        # (world xy of the sole centre, heading of the foot) [m], [rad]
        self.penetration = 0.0    # lowest contact point below z = 0 under the assumption [m]
        self.rotation, self.position = np.eye(3), np.zeros(3)   # the last estimate

    # -- kinematics with the base at the origin -------------------------------------------------
    def _sole(self, foot):
        """(rotation of the sole box in the base frame, sole centre in the base frame)."""
        box = self.robot.data.oMi[foot.joint_id] * foot.placement
        return box.rotation, box.translation - box.rotation[:, 2] * foot.size[2]

    def _lowest(self, rotation, contacts):
        """Lowest z of `contacts` in a frame with the base at the origin, rotated by `rotation`."""
        world = pin.SE3(rotation, np.zeros(3))
        return min(c.lowest_point(world * self.robot.data.oMi[c.joint_id])[2] for c in contacts)

    def _height_of_other(self, k):
        """Lowest point of the other foot above foot k's sole, with foot k flat [m]."""
        rotation_in_base, sole_in_base = self._sole(self.feet[k])
        rotation = rotation_in_base.T
        sole_z = (rotation @ sole_in_base)[2]
        return self._lowest(rotation, [self.feet[1 - k]]) - sole_z

    def _choose_support(self):
        heights = [self._height_of_other(k) for k in range(len(self.feet))]
        if self.support is None:
            return int(np.argmax(heights))   # the foot that leaves the other one highest
        if heights[1 - self.support] > heights[self.support] + self.switch_margin:
            return 1 - self.support
        return self.support

    # -- estimate --------------------------------------------------------------------------------
    def update(self, ns, joint_q, joint_v):
        """Estimate (q, v) from joint angles [rad] and rates [rad/s].

        Pinocchio conventions, shapes (nq,), (nv,). `ns` is the stamp [ns] (unused: the estimate is
        instantaneous).
        """
        model, data = self.robot.model, self.robot.data
        q = self.robot.configuration(np.asarray(joint_q, dtype=float))
        pin.forwardKinematics(model, data, q)
        k = self._choose_support()
        foot = self.feet[k]
        rotation_in_base, sole_in_base = self._sole(foot)
        if k != self.support:
            self._anchor(k, rotation_in_base, sole_in_base)
        xy, heading = self.anchor
        rotation = _rot_z(heading) @ rotation_in_base.T
        sole_world = rotation @ sole_in_base
        position = np.array([xy[0] - sole_world[0], xy[1] - sole_world[1], -sole_world[2]])
        if self._updates % self.check_period == 0:    # 21 geometries: not every tick
            self.penetration = max(0.0, -(self._lowest(rotation, self.others) + position[2]))
        self._updates += 1
        self.rotation, self.position = rotation, position
        quat = pin.Quaternion(rotation)
        q[:3], q[3:7] = position, [quat.x, quat.y, quat.z, quat.w]
        jacobian = pin.computeJointJacobian(model, data, q, foot.joint_id)   # LOCAL, (6, nv)
        v_joints = np.asarray(joint_v, dtype=float)
        v_base = np.linalg.solve(jacobian[:, :6], -jacobian[:, 6:] @ v_joints)
        return q, np.concatenate([v_base, v_joints])

    def _anchor(self, k, rotation_in_base, sole_in_base):
        """Make foot k the support foot: fix its sole's place and heading on the ground."""
        if self.support is None:       # the start: base at x = y = 0 with zero heading
            heading = -_yaw(rotation_in_base.T)
            xy = (_rot_z(heading) @ rotation_in_base.T @ sole_in_base)[:2]
        else:                           # where the last estimate puts the new foot's sole
            heading = _yaw(self.rotation @ rotation_in_base)
            xy = self.position[:2] + (self.rotation @ sole_in_base)[:2]
        self.support, self.anchor = k, (np.array(xy), heading)

    @property
    def support_foot(self):
        """Name of the support foot's contact geometry, or None before the first update."""
        return None if self.support is None else self.feet[self.support].name
