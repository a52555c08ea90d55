# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Candidate contact geometry: the URDF's collision primitives the controller may push with."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

KINDS = ('sphere', 'box')


@dataclass(frozen=True)
class ContactGeometry:
    """One collision primitive of the robot.

    Attributes:
        name: the URDF ``<collision name=...>``.
        link: the link (pinocchio body frame) it belongs to.
        joint_id: pinocchio id of the joint that moves it.
        placement: primitive frame in the joint frame (``pin.SE3``).
        kind: ``'sphere'`` or ``'box'``.
        size: radius, shape (1,), or half extents, shape (3,), in [m].
        is_head: True for geometry on a head link (held out of control, Section VI).
    """

    name: str
    link: str
    joint_id: int
    placement: pin.SE3
    kind: str
    size: np.ndarray
    is_head: bool

    def corners_local(self) -> np.ndarray:
        """Box corners in the primitive frame, shape (8, 3); a sphere's centre, shape (1, 3)."""
        if self.kind == 'sphere':
            return np.zeros((1, 3))
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        return signs * self.size

    def lowest_point(self, world_from_joint: pin.SE3,
                     up: np.ndarray = np.array([0.0, 0.0, 1.0])) -> np.ndarray:
        """Return the primitive's lowest point along ``up`` in the world, shape (3,).

        Args:
            world_from_joint: placement of the moving joint in the world (``pin.SE3``).
            up: unit vector of the world's vertical.
        """
        return self.lowest_corner(world_from_joint, up)[1]

    def lowest_corner(self, world_from_joint: pin.SE3,
                      up: np.ndarray = np.array([0.0, 0.0, 1.0])) -> tuple[int, np.ndarray]:
        """(index into ``corners_local()``, world point) of the lowest point along ``up``.

        A box's lowest corner, or a sphere's lowest point (index 0).
        """
        frame = world_from_joint * self.placement
        pts = frame.rotation @ self.corners_local().T + frame.translation[:, None]
        i = int(np.argmin(up @ pts))
        lowest = pts[:, i]
        if self.kind == 'sphere':
            lowest = lowest - self.size[0] * up
        return i, lowest
