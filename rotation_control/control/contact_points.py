# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Contact points the controller may use: where candidate geometry touches the ground.

Each shape's collision points (model/contact_geometry.py: a sphere's or capsule's centres less
the radius, a box's corners, a cylinder's rims, a mesh's hull support points) within `margin`
of the ground are contact points. Each point
carries its world position, the contact frame (columns: tangent 1, tangent 2, normal) and the
Jacobian of its world velocity, J_p = J_lin - [p]x J_ang, from its joint's Jacobian in the world
frame (pinocchio's data.J: the velocity of the point at the world origin and the angular velocity).
The search and the Jacobians are one compiled call (numba): from Python they cost more than
pinocchio's whole dynamics.
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from rotation_control._jit import njit
from rotation_control.model.joint_tree import JointTree

GROUND_FRAME = np.eye(3)  # flat ground z = 0: tangents x, y; normal z


@dataclass(frozen=True)
class ContactPoints:
    """Contact points at one instant.

    Attributes:
        geometry: index into ``robot.contacts`` of each point's geometry, shape (P,).
        positions: world positions [m], shape (P, 3).
        frames: contact frames, shape (P, 3, 3) (columns t1, t2, n).
        jacobians: J of the point velocity in the contact frame, shape (P, 3, nv).
    """

    geometry: np.ndarray
    positions: np.ndarray
    frames: np.ndarray
    jacobians: np.ndarray

    @property
    def count(self):
        """Number of contact points P."""
        return len(self.geometry)

    def stacked_jacobian(self):
        """All point Jacobians stacked, shape (3P, nv), rows (t1, t2, n) per point."""
        return self.jacobians.reshape(-1, self.jacobians.shape[-1])

    def world_forces(self, lam):
        """World-frame force at each point from contact-frame forces lambda, shape (P, 3)."""
        return np.matmul(self.frames, lam.reshape(-1, 3, 1))[:, :, 0]

    def subset(self, geometries):
        """The points belonging to the given geometry indices."""
        wanted = np.asarray(list(geometries), dtype=int)
        keep = (self.geometry[:, None] == wanted[None, :]).any(axis=1)
        return ContactPoints(self.geometry[keep], self.positions[keep], self.frames[keep],
                             self.jacobians[keep])


@lru_cache(maxsize=None)
def _ground_frames(count):
    """`count` copies of the flat ground's contact frame, read-only, shape (count, 3, 3)."""
    return np.broadcast_to(GROUND_FRAME, (count, 3, 3))


@njit
def near_corners(rot, pos, corners, corner_joint, drop, usable, margin, Jw, support):
    """Corners within `margin` of the ground z = 0 and their world-velocity Jacobians.

    Args:
        rot, pos: world placement of every joint, shapes (nj, 3, 3), (nj, 3).
        corners: each corner in its joint's frame, shape (C, 3); corner_joint: its joint, (C,).
        drop: how far below the corner the contact point is (a sphere's radius), shape (C,).
        usable: which corners may be used, shape (C,) bool.
        Jw: pinocchio's data.J, every joint's Jacobian in the world frame, shape (6, nv).
        support: support[j, k] = 1 if velocity k moves joint j, shape (nj, nv).

    Returns:
        (corner indices (P,), world positions (P, 3), Jacobians (P, 3, nv)).
    """
    count = 0
    near = np.empty(corners.shape[0], dtype=np.int64)
    world = np.empty((corners.shape[0], 3))
    for c in range(corners.shape[0]):
        if not usable[c]:
            continue
        r, t, x = rot[corner_joint[c]], pos[corner_joint[c]], corners[c]
        z = t[2] + r[2, 0] * x[0] + r[2, 1] * x[1] + r[2, 2] * x[2] - drop[c]
        if z < margin:
            for i in range(2):
                world[count, i] = t[i] + r[i, 0] * x[0] + r[i, 1] * x[1] + r[i, 2] * x[2]
            world[count, 2] = z
            near[count] = c
            count += 1
    nv = Jw.shape[1]
    jacobians = np.zeros((count, 3, nv))
    for i in range(count):
        p, moves = world[i], support[corner_joint[near[i]]]
        for k in range(nv):
            if moves[k] != 0.0:   # v_p = v_O + w x p over the columns that move the joint
                jacobians[i, 0, k] = Jw[0, k] + Jw[4, k] * p[2] - Jw[5, k] * p[1]
                jacobians[i, 1, k] = Jw[1, k] + Jw[5, k] * p[0] - Jw[3, k] * p[2]
                jacobians[i, 2, k] = Jw[2, k] + Jw[3, k] * p[1] - Jw[4, k] * p[0]
    return near[:count].copy(), world[:count].copy(), jacobians


class ContactPointFinder:
    """Finds contact points of a robot's candidate geometry; per-geometry corners precomputed.

    Args:
        robot: the robot model.
    """

    def __init__(self, robot):
        self.robot = robot
        corners, owner, drop = [], [], []
        for k, c in enumerate(robot.contacts):
            local = c.placement.rotation @ c.corners_local().T + c.placement.translation[:, None]
            corners.append(local.T)
            owner += [k] * local.shape[1]
            drop += [c.radius] * local.shape[1]
        self.corners = np.ascontiguousarray(np.vstack(corners))   # (C, 3) in the joint frames
        self.owner = np.array(owner)               # (C,) geometry index of each corner
        self.drop = np.array(drop)                 # (C,) sphere radius below the centre
        self.corner_joint = np.array([robot.contacts[k].joint_id for k in owner], dtype=np.int64)
        self.tree = JointTree.from_model(robot.model)
        self._allowed = np.zeros(len(robot.contacts), dtype=bool)

    def find(self, q, data, candidates, margin):
        """Points of `candidates` (geometry indices) within `margin` [m] of the ground z = 0.

        Joint placements come from q (compiled forward kinematics); the Jacobians from the
        joint Jacobians in `data` (``pin.computeAllTerms`` or ``pin.computeJointJacobians`` at q).
        """
        rot, pos = self.tree.placements(q)
        allowed = self._allowed
        allowed[:] = False
        allowed[list(candidates)] = True
        near, positions, jacobians = near_corners(
            rot, pos, self.corners, self.corner_joint, self.drop, allowed[self.owner], margin,
            data.J, self.tree.support)
        return ContactPoints(self.owner[near], positions, _ground_frames(near.size), jacobians)


def find_contact_points(robot, q, data, candidates, margin):
    """Points of `candidates` within `margin` of the ground (see :class:`ContactPointFinder`)."""
    return ContactPointFinder(robot).find(q, data, candidates, margin)
