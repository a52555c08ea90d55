"""Contact points the controller may use: where candidate geometry touches the ground.

A sphere contributes its lowest point, a box the corners within `margin` of the ground. Each point
carries its world position, the contact frame (columns: tangent 1, tangent 2, normal) and the
Jacobian of its world velocity, J_p = J_lin - [p - o]x J_ang, from the joint Jacobian expressed in
the world-aligned frame at the joint origin o.
"""
from dataclasses import dataclass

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
            drop += [c.size[0] if c.kind == 'sphere' else 0.0] * local.shape[1]
        self.corners = np.vstack(corners)          # (C, 3) in each geometry's joint frame
        self.owner = np.array(owner)               # (C,) geometry index of each corner
        self.drop = np.array(drop)                 # (C,) sphere radius below the centre
        self.joint_of = np.array([c.joint_id for c in robot.contacts])
        # joints carrying geometry, and each corner's row among them
        self.joints, corner_joint = np.unique(self.joint_of[self.owner], return_inverse=True)
        self.corner_joint = corner_joint.ravel()

    def find(self, data, candidates, margin=0.005):
        """Points of `candidates` (geometry indices) within `margin` [m] of the ground z = 0.

        Needs joint placements and Jacobians in `data` (e.g. after ``pin.computeAllTerms``).
        """
        robot = self.robot
        placements = [data.oMi[int(j)] for j in self.joints]
        R = np.array([m.rotation for m in placements])[self.corner_joint]      # (C, 3, 3)
        o = np.array([m.translation for m in placements])[self.corner_joint]   # (C, 3)
        world = (R @ self.corners[:, :, None])[:, :, 0] + o
        world[:, 2] -= self.drop
        allowed = np.zeros(len(robot.contacts), dtype=bool)
        allowed[list(candidates)] = True
        near = np.flatnonzero((world[:, 2] < margin) & allowed[self.owner])
        joints = self.joints[self.corner_joint[near]]
        cache = {}
        for j in joints:
            if j not in cache:
                cache[j] = pin.getJointJacobian(robot.model, data, int(j),
                                                pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        J = np.array([cache[j] for j in joints]).reshape(near.size, 6, robot.nv)
        # v_p = v_o + w x (p - o) = v_o - (p - o) x w, column by column of the angular rows
        r = (world[near] - o[near])[:, :, None]
        w = J[:, 3:]
        cross = np.stack([r[:, 1] * w[:, 2] - r[:, 2] * w[:, 1],
                          r[:, 2] * w[:, 0] - r[:, 0] * w[:, 2],
                          r[:, 0] * w[:, 1] - r[:, 1] * w[:, 0]], axis=1)
        frames = np.repeat(GROUND_FRAME[None], near.size, axis=0)
        jacobians = frames.transpose(0, 2, 1) @ (J[:, :3] - cross)  # rows into each contact frame
        return ContactPoints(self.owner[near], world[near], frames, jacobians)


def find_contact_points(robot, data, candidates, margin=0.005):
    """Points of `candidates` within `margin` of the ground (see :class:`ContactPointFinder`)."""
    return ContactPointFinder(robot).find(data, candidates, margin)
