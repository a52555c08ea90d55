# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Candidate contact geometry: every collision shape of the URDF, as points with a radius.

Each collision shape pinocchio loads becomes a set of points in its primitive frame plus one
radius, the form every consumer (the controller's contact points, the LCP simulator, the lowest
point of the robot) collides with the ground:

- sphere: its centre, radius r (exact);
- capsule (axis z, half length h): the two end centres (0, 0, +-h), radius r (exact against a
  plane: the lowest point of a segment is an end, or the whole segment);
- box: its 8 corners, radius 0 (exact against a plane);
- cylinder (axis z): ``CYLINDER_RIM`` points on each rim circle, radius 0 (a regular polygon: the
  lowest point is at most r (1 - cos(pi / CYLINDER_RIM)) too high, 3.4 % of r);
- mesh: the support points of its vertices' convex hull in the 26 directions of a cube's faces,
  edges and corners, radius 0 (a sampled set: a flat sole gives its corners and edge midpoints;
  MuJoCo collides the same hull).
"""
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

KINDS = ('sphere', 'capsule', 'box', 'cylinder', 'mesh')
CYLINDER_RIM = 12    # points on each rim circle of a cylinder
_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
_DIRECTIONS = np.array([[x, y, z] for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1)
                        if (x, y, z) != (0, 0, 0)], dtype=float)


def support_points(vertices: ArrayLike) -> np.ndarray:
    """Support points of a point cloud's convex hull in the 26 cube directions, shape (m, 3).

    m <= 26 (duplicates removed, first-seen order).
    """
    vertices = np.asarray(vertices, dtype=float).reshape(-1, 3)
    picks = np.argmax(vertices @ _DIRECTIONS.T, axis=0)
    _, first = np.unique(picks, return_index=True)
    return vertices[picks[np.sort(first)]]


def shape_points(shape: Any) -> tuple[str, np.ndarray, np.ndarray, float] | None:
    """(kind, size, points (m, 3), radius [m]) of a coal collision shape.

    None when the shape is none of :data:`KINDS`. `size`: radius (1,), half extents (3,),
    (radius, half length) (2,) or the mesh's bounding half extents (3,).
    """
    name = type(shape).__name__
    if name == 'Sphere':
        r = float(shape.radius)
        return 'sphere', np.array([r]), np.zeros((1, 3)), r
    if name == 'Capsule':
        r, h = float(shape.radius), float(shape.halfLength)
        return 'capsule', np.array([r, h]), np.array([[0.0, 0.0, -h], [0.0, 0.0, h]]), r
    if name == 'Box':
        half = np.array(shape.halfSide, dtype=float)
        return 'box', half, _SIGNS * half, 0.0
    if name == 'Cylinder':
        r, h = float(shape.radius), float(shape.halfLength)
        a = 2 * np.pi * np.arange(CYLINDER_RIM) / CYLINDER_RIM
        rim = np.stack([r * np.cos(a), r * np.sin(a), np.zeros_like(a)], axis=1)
        points = np.vstack([rim + [0.0, 0.0, -h], rim + [0.0, 0.0, h]])
        return 'cylinder', np.array([r, h]), points, 0.0
    vertices = _mesh_vertices(shape)
    if vertices is None or len(vertices) == 0:
        return None
    points = support_points(vertices)
    half = 0.5 * (vertices.max(axis=0) - vertices.min(axis=0))
    return 'mesh', half, points, 0.0


def _mesh_vertices(shape: Any) -> np.ndarray | None:
    """Vertices (n, 3) of a coal mesh (BVH model or convex), scale applied; None otherwise."""
    for attribute in ('vertices', 'points'):
        getter = getattr(shape, attribute, None)
        if getter is None:
            continue
        try:
            values = getter() if callable(getter) else getter
            return np.array([np.asarray(v, dtype=float) for v in values]).reshape(-1, 3)
        except (TypeError, RuntimeError, ValueError):
            continue
    return None


@dataclass(frozen=True)
class ContactGeometry:
    """One collision shape of the robot.

    Attributes:
        name: the URDF ``<collision name=...>``, or ``<link>_<i>`` for an unnamed one (its index
            among the link's collisions).
        link: the link (pinocchio body frame) it belongs to.
        joint_id: pinocchio id of the joint that moves it.
        placement: primitive frame in the joint frame (``pin.SE3``).
        kind: one of :data:`KINDS`.
        size: radius (1,) of a sphere, half extents (3,) of a box (and a mesh's bounding box),
            (radius, half length) (2,) of a capsule or cylinder, in [m].
        is_head: True for geometry on a head link (held out of control, Section VI).
        points: the points it collides with, in the primitive frame [m], shape (m, 3).
        radius: distance from the points to the surface [m] (spheres, capsules; 0 otherwise).
        controlled: False for geometry the robot config's ``contacts`` leaves out: it collides
            in both simulators but the supervisor never offers it to the controller.
    """

    name: str
    link: str
    joint_id: int
    placement: pin.SE3
    kind: str
    size: np.ndarray
    is_head: bool
    points: np.ndarray = None  # type: ignore[assignment]  # None: from kind and size (__post_init__)
    radius: float = None  # type: ignore[assignment]  # None: from kind and size (__post_init__)
    controlled: bool = True

    def __post_init__(self) -> None:
        if self.points is None:   # sphere or box given by kind and size alone
            pts = np.zeros((1, 3)) if self.kind == 'sphere' else _SIGNS * self.size
            object.__setattr__(self, 'points', pts)
        if self.radius is None:
            object.__setattr__(self, 'radius', float(self.size[0]) if self.kind == 'sphere' else 0.0)

    @property
    def held_out(self) -> bool:
        """True when the controller may not push with it: a head link's, or not controlled."""
        return self.is_head or not self.controlled

    def corners_local(self) -> np.ndarray:
        """The collision points in the primitive frame, shape (m, 3).

        A box's 8 corners, a sphere's centre, a capsule's 2 end centres, a cylinder's rim or a
        mesh's support points.
        """
        return self.points

    def lowest_point(self, world_from_joint: pin.SE3,
                     up: np.ndarray = np.array([0.0, 0.0, 1.0])) -> np.ndarray:
        """Return the shape's lowest point along ``up`` in the world, shape (3,).

        Args:
            world_from_joint: placement of the moving joint in the world (``pin.SE3``).
            up: unit vector of the world's vertical.
        """
        return self.lowest_corner(world_from_joint, up)[1]

    def lowest_corner(self, world_from_joint: pin.SE3,
                      up: np.ndarray = np.array([0.0, 0.0, 1.0])) -> tuple[int, np.ndarray]:
        """(index into ``corners_local()``, world point) of the lowest point along ``up``.

        It is the lowest collision point, less the radius along ``up``.
        """
        frame = world_from_joint * self.placement
        pts = frame.rotation @ self.points.T + frame.translation[:, None]
        i = int(np.argmin(up @ pts))
        return i, pts[:, i] - self.radius * up
