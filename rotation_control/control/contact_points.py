"""Contact points the controller may use: where candidate geometry touches the ground.

A sphere contributes its lowest point, a box the corners within `margin` of the ground. Each point
carries its world position, the contact frame (columns: tangent 1, tangent 2, normal) and the
Jacobian of its world velocity, J_p = J_lin - [p]x J_ang, from its joint's Jacobian in the world
frame (pinocchio's data.J: the velocity of the point at the world origin and the angular velocity).
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pinocchio as pin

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
        return len(self.geometry)

    def stacked_jacobian(self):
        """All point Jacobians stacked, shape (3P, nv), rows (t1, t2, n) per point."""
        return self.jacobians.reshape(-1, self.jacobians.shape[-1])

    def subset(self, geometries):
        """The points belonging to the given geometry indices."""
        wanted = np.asarray(list(geometries), dtype=int)
        keep = (self.geometry[:, None] == wanted[None, :]).any(axis=1)
        return ContactPoints(self.geometry[keep], self.positions[keep], self.frames[keep],
                             self.jacobians[keep])


# rows 3k..3k+2 of _UNIT_CROSS @ w: e_k x w, for the unit vectors e_k
_UNIT_CROSS = np.array([[[0, 0, 0], [0, 0, -1], [0, 1, 0]],
                        [[0, 0, 1], [0, 0, 0], [-1, 0, 0]],
                        [[0, -1, 0], [1, 0, 0], [0, 0, 0]]], dtype=float).reshape(9, 3)


@lru_cache(maxsize=None)
def _ground_frames(count):
    """`count` copies of the flat ground's contact frame, read-only, shape (count, 3, 3)."""
    return np.broadcast_to(GROUND_FRAME, (count, 3, 3))


class ContactPointFinder:
    """Finds contact points of a robot's candidate geometry; per-geometry corners precomputed.

    Args:
        robot: the robot model.
    """

    def __init__(self, robot):
        self.robot = robot
        model = robot.model
        corners, owner, drop = [], [], []
        for k, c in enumerate(robot.contacts):
            local = c.placement.rotation @ c.corners_local().T + c.placement.translation[:, None]
            corners.append(local.T)
            owner += [k] * local.shape[1]
            drop += [c.size[0] if c.kind == 'sphere' else 0.0] * local.shape[1]
        self.corners = np.vstack(corners)          # (C, 3) in each geometry's joint frame
        self.owner = np.array(owner)               # (C,) geometry index of each corner
        self.drop = np.array(drop)                 # (C,) sphere radius below the centre
        self.joint_of = np.array([c.joint_id for c in robot.contacts])
        # joints carrying geometry, and each corner's row among them
        self.joints, corner_joint = np.unique(self.joint_of[self.owner], return_inverse=True)
        self.corner_joint = corner_joint.ravel()
        # support[i, :]: the velocity columns that move joint self.joints[i] (its ancestors' dofs)
        self.support = np.zeros((len(self.joints), robot.nv))
        for i, j in enumerate(self.joints):
            for k in model.supports[int(j)]:
                if k > 0:
                    start = model.idx_vs[k]
                    self.support[i, start:start + model.nvs[k]] = 1.0
        self.allowed = np.zeros(len(robot.contacts), dtype=bool)
        self._joint_ids = [int(j) for j in self.joints]
        self.corners_h = np.vstack([self.corners.T, np.ones(len(self.corners))])  # (4, C)
        self._corner_index = np.arange(len(self.corners))

    def find(self, data, candidates, margin=0.005):
        """Points of `candidates` (geometry indices) within `margin` [m] of the ground z = 0.

        Needs joint placements and the joint Jacobians in `data` (``pin.computeAllTerms`` or
        ``pin.computeJointJacobians``).
        """
        oMi = data.oMi
        placements = np.concatenate([oMi[j].homogeneous for j in self._joint_ids])  # (4 J, 4)
        # every corner in every joint frame, then each corner's own: (J, 4, C) -> (C, 3)
        world = (placements @ self.corners_h).reshape(len(self._joint_ids), 4, -1)
        world = world[self.corner_joint, :3, self._corner_index]
        world[:, 2] -= self.drop
        allowed = self.allowed
        allowed[:] = False
        allowed[list(candidates)] = True
        near = np.flatnonzero((world[:, 2] < margin) & allowed[self.owner])
        p = world[near]
        # data.J: the joints' Jacobians in the world frame (velocity of the point at the world
        # origin, and angular velocity); a point p on joint j moves with v_p = v_O - p x w over
        # the columns that support j. p x w = sum_k p_k (e_k x w): one product for all points.
        Jw = data.J
        nv = Jw.shape[1]
        e_cross_w = (_UNIT_CROSS @ Jw[3:]).reshape(3, 3 * nv)                  # (3, 3 nv)
        jacobians = Jw[:3] - (p @ e_cross_w).reshape(-1, 3, nv)
        jacobians *= self.support[self.corner_joint[near]][:, None, :]
        frames = _ground_frames(near.size)
        return ContactPoints(self.owner[near], p, frames, jacobians)


def find_contact_points(robot, data, candidates, margin=0.005):
    """Points of `candidates` within `margin` of the ground (see :class:`ContactPointFinder`)."""
    return ContactPointFinder(robot).find(data, candidates, margin)
