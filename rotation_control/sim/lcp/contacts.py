# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Collision detection of the robot's spheres and boxes against the terrain (Section IV).

Every robot collision shape becomes contact *points with a radius*
(:mod:`rotation_control.model.contact_geometry`): a sphere is its centre with its radius, a
capsule its two end centres with its radius, a box its 8 corners, a cylinder its rim points and
a mesh its convex hull's support points, with radius 0. Each point is tested against each terrain item
and yields (point on the robot, outward terrain normal n, signed gap phi [m], phi < 0 when
penetrating) when phi is below a search margin; the constraint rows keep the ones that can close
within the step (speculative contacts, :mod:`.rows`).

Point against
    plane ``n . x = d``:   phi = n . c - d - r, contact at c - r n;
    solid box:             signed distance to the box (outside: closest point, inside: the
                           nearest face), minus r;
    heightfield:           the tangent plane of the bilinear surface under the point,
                           phi = n . (c - s) - r with s the surface point below c.
Terrain box edges against robot boxes (:func:`detect_edges`): each of the 12 edges of a terrain
box is clipped to the robot box grown by the margin; of the clipped ends and midpoint, the one
deepest in the robot box gives the contact (normal: away from the nearest robot face, so the
robot is pushed off the edge). This catches a step or platform edge pressing into the middle of
a limb or the trunk, which the corners alone miss.
Limits (stated): terrain box corners are not tested against robot boxes (an edge through the
corner is), the heightfield has no edges and is bilinear per cell (MuJoCo's: two triangles).
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from rotation_control._jit import njit
from rotation_control.sim.terrain import Box, Heightfield, Plane, Terrain

if TYPE_CHECKING:
    from rotation_control.model.contact_geometry import ContactGeometry

# (item (C,), point (C,), position (C, 3), normal (C, 3), phi (C,)) of :func:`detect`
Detected = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]

_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)],
                  dtype=float)


@dataclass(frozen=True)
class RobotPoints:
    """The robot's contact points in their joint frames (P points).

    Attributes:
        geom: index of the candidate contact geometry (``robot.contacts``), shape (P,).
        joint: pinocchio joint moving the point, shape (P,).
        local: point in the joint frame [m], shape (P, 3).
        radius: sphere radius [m] (0 for box corners), shape (P,).
        slot: which corner of its geometry (0 for spheres), shape (P,).
    """

    geom: np.ndarray
    joint: np.ndarray
    local: np.ndarray
    radius: np.ndarray
    slot: np.ndarray

    @classmethod
    def from_contacts(cls, contacts: Sequence[ContactGeometry]) -> RobotPoints:
        """Points of a sequence of :class:`rotation_control.model.ContactGeometry`."""
        geom: list[int] = []
        joint: list[int] = []
        local: list[np.ndarray] = []
        radius: list[float] = []
        slot: list[int] = []
        for g, c in enumerate(contacts):
            rot, trans = np.array(c.placement.rotation), np.array(c.placement.translation)
            for s, corner in enumerate(c.corners_local()):
                geom.append(g)
                joint.append(c.joint_id)
                local.append(rot @ corner + trans)
                radius.append(c.radius)
                slot.append(s)
        return cls(np.array(geom, dtype=np.int64), np.array(joint, dtype=np.int64),
                   np.array(local, dtype=float).reshape(-1, 3), np.array(radius, dtype=float),
                   np.array(slot, dtype=np.int64))

    def world(self, rotations: np.ndarray, translations: np.ndarray) -> np.ndarray:
        """World positions, shape (P, 3), given joint placements from :mod:`.kinematics`."""
        return points_in_world(self.local, self.joint, rotations, translations)


@dataclass(frozen=True)
class RobotBoxes:
    """The robot's box primitives (B boxes) in their joint frames, for the edge test.

    Attributes:
        geom: index of the candidate contact geometry, shape (B,).
        joint: pinocchio joint moving the box, shape (B,).
        rotation: joint_from_box rotation, shape (B, 3, 3).
        translation: box centre in the joint frame [m], shape (B, 3).
        half: half extents [m], shape (B, 3).
    """

    geom: np.ndarray
    joint: np.ndarray
    rotation: np.ndarray
    translation: np.ndarray
    half: np.ndarray

    @classmethod
    def from_contacts(cls, contacts: Sequence[ContactGeometry]) -> RobotBoxes:
        """Boxes of a sequence of :class:`rotation_control.model.ContactGeometry`."""
        boxes = [(g, c) for g, c in enumerate(contacts) if c.kind == 'box']
        return cls(np.array([g for g, _ in boxes], dtype=np.int64),
                   np.array([c.joint_id for _, c in boxes], dtype=np.int64),
                   np.array([np.array(c.placement.rotation) for _, c in boxes]).reshape(-1, 3, 3),
                   np.array([np.array(c.placement.translation) for _, c in boxes]).reshape(-1, 3),
                   np.array([c.size for _, c in boxes], dtype=float).reshape(-1, 3))


@dataclass(frozen=True)
class TerrainArrays:
    """A :class:`rotation_control.sim.terrain.Terrain` as flat arrays for the compiled tests."""

    planes: np.ndarray        # (NP, 4): normal, offset
    plane_item: np.ndarray    # (NP,): index in terrain.items
    box_center: np.ndarray    # (NB, 3)
    box_rotation: np.ndarray  # (NB, 3, 3) world_from_box
    box_half: np.ndarray      # (NB, 3)
    box_item: np.ndarray      # (NB,)
    hf_params: np.ndarray     # (NH, 6): cx, cy, half x, half y, nx, ny
    hf_offset: np.ndarray     # (NH,): start of each grid in hf_heights
    hf_heights: np.ndarray    # concatenated row-major grids
    hf_item: np.ndarray       # (NH,)

    @classmethod
    def from_terrain(cls, terrain: Terrain) -> TerrainArrays:
        """Arrays of `terrain`'s planes, boxes and heightfields."""
        planes: list[list[float]] = []
        boxes: list[Box] = []
        fields: list[Heightfield] = []
        plane_item: list[int] = []
        box_item: list[int] = []
        hf_item: list[int] = []
        for i, item in enumerate(terrain.items):
            if isinstance(item, Plane):
                planes.append([*item.normal, item.offset])
                plane_item.append(i)
            elif isinstance(item, Box):
                boxes.append(item)
                box_item.append(i)
            elif isinstance(item, Heightfield):
                fields.append(item)
                hf_item.append(i)
        offsets = np.cumsum([0] + [f.heights.size for f in fields])[:-1]
        return cls(
            planes=np.array(planes, dtype=float).reshape(-1, 4),
            plane_item=np.array(plane_item, dtype=np.int64),
            box_center=np.array([b.center for b in boxes], dtype=float).reshape(-1, 3),
            box_rotation=np.array([b.rotation for b in boxes], dtype=float).reshape(-1, 3, 3),
            box_half=np.array([b.half_extents for b in boxes], dtype=float).reshape(-1, 3),
            box_item=np.array(box_item, dtype=np.int64),
            hf_params=np.array([[*f.center, *f.half_size, f.heights.shape[1], f.heights.shape[0]]
                                for f in fields], dtype=float).reshape(-1, 6),
            hf_offset=np.array(offsets, dtype=np.int64),
            hf_heights=(np.concatenate([f.heights.reshape(-1) for f in fields]) if fields
                        else np.zeros(0)),
            hf_item=np.array(hf_item, dtype=np.int64))

    def detect(self, points: np.ndarray, radius: np.ndarray, margin: float) -> Detected:
        """Contacts of world `points` (P, 3) with radii (P,) whose gap is below `margin` [m].

        Returns (item, point, position, normal, phi) with shapes (C,), (C,), (C, 3), (C, 3), (C,).
        """
        return detect(points, radius, margin, self.planes, self.plane_item, self.box_center,
                      self.box_rotation, self.box_half, self.box_item, self.hf_params,
                      self.hf_offset, self.hf_heights, self.hf_item)


@njit
def points_in_world(local: np.ndarray, joint: np.ndarray, rotations: np.ndarray,
                    translations: np.ndarray) -> np.ndarray:
    """x_world = R_joint x_local + p_joint for each point, shape (P, 3)."""
    out = np.empty((local.shape[0], 3))
    for k in range(local.shape[0]):
        j = joint[k]
        for a in range(3):
            out[k, a] = (rotations[j, a, 0] * local[k, 0] + rotations[j, a, 1] * local[k, 1]
                         + rotations[j, a, 2] * local[k, 2] + translations[j, a])
    return out


@njit
def _box_gap(x: np.ndarray, center: np.ndarray, rot: np.ndarray, half: np.ndarray
             ) -> tuple[float, np.ndarray]:
    """Signed distance [m] from x to a solid box and the outward normal at the nearest point."""
    local = rot.T @ (x - center)
    outside = np.maximum(np.abs(local) - half, 0.0)
    dist_out = np.sqrt(np.sum(outside * outside))
    n_local = np.zeros(3)
    if dist_out > 1e-12:
        for a in range(3):
            n_local[a] = np.sign(local[a]) * outside[a] / dist_out
        return dist_out, rot @ n_local
    depth = half - np.abs(local)  # all >= 0 inside
    nearest = np.argmin(depth)
    n_local[nearest] = 1.0 if local[nearest] >= 0 else -1.0
    return -depth[nearest], rot @ n_local


@njit
def _heightfield_gap(x: np.ndarray, params: np.ndarray, heights: np.ndarray
                     ) -> tuple[float, np.ndarray]:
    """Gap [m] above a bilinear heightfield and its normal; (inf, 0) outside the grid."""
    cx, cy, hx, hy = params[0], params[1], params[2], params[3]
    nx, ny = int(params[4]), int(params[5])
    dx, dy = 2 * hx / (nx - 1), 2 * hy / (ny - 1)
    gx, gy = (x[0] - cx + hx) / dx, (x[1] - cy + hy) / dy
    normal = np.zeros(3)
    if gx < 0 or gy < 0 or gx > nx - 1 or gy > ny - 1:
        return np.inf, normal
    j, i = min(int(gx), nx - 2), min(int(gy), ny - 2)
    fx, fy = gx - j, gy - i
    h00, h01 = heights[i * nx + j], heights[i * nx + j + 1]
    h10, h11 = heights[(i + 1) * nx + j], heights[(i + 1) * nx + j + 1]
    h = (1 - fy) * ((1 - fx) * h00 + fx * h01) + fy * ((1 - fx) * h10 + fx * h11)
    dh_dx = ((1 - fy) * (h01 - h00) + fy * (h11 - h10)) / dx
    dh_dy = ((1 - fx) * (h10 - h00) + fx * (h11 - h01)) / dy
    norm = np.sqrt(dh_dx * dh_dx + dh_dy * dh_dy + 1.0)
    normal[0], normal[1], normal[2] = -dh_dx / norm, -dh_dy / norm, 1.0 / norm
    return (x[2] - h) / norm, normal


@njit
def detect(points: np.ndarray, radius: np.ndarray, margin: float, planes: np.ndarray,
           plane_item: np.ndarray, box_center: np.ndarray, box_rotation: np.ndarray,
           box_half: np.ndarray, box_item: np.ndarray, hf_params: np.ndarray,
           hf_offset: np.ndarray, hf_heights: np.ndarray, hf_item: np.ndarray) -> Detected:
    """Compiled collision loop; see :meth:`TerrainArrays.detect`."""
    n_points = points.shape[0]
    cap = n_points * (planes.shape[0] + box_center.shape[0] + hf_params.shape[0])
    item = np.empty(cap, dtype=np.int64)
    pidx = np.empty(cap, dtype=np.int64)
    pos = np.empty((cap, 3))
    nrm = np.empty((cap, 3))
    phi = np.empty(cap)
    c = 0
    for k in range(n_points):
        x, r = points[k], radius[k]
        for i in range(planes.shape[0]):
            n = planes[i, :3]
            gap = n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - planes[i, 3] - r
            if gap < margin:
                item[c], pidx[c], phi[c] = plane_item[i], k, gap
                nrm[c] = n
                pos[c] = x - r * n
                c += 1
        for i in range(box_center.shape[0]):
            dist, n = _box_gap(x, box_center[i], box_rotation[i], box_half[i])
            if dist - r < margin:
                item[c], pidx[c], phi[c] = box_item[i], k, dist - r
                nrm[c] = n
                pos[c] = x - r * n
                c += 1
        for i in range(hf_params.shape[0]):
            ny_nx = int(hf_params[i, 4] * hf_params[i, 5])
            grid = hf_heights[hf_offset[i]:hf_offset[i] + ny_nx]
            gap, n = _heightfield_gap(x, hf_params[i], grid)
            if gap - r < margin:
                item[c], pidx[c], phi[c] = hf_item[i], k, gap - r
                nrm[c] = n
                pos[c] = x - r * n
                c += 1
    return item[:c].copy(), pidx[:c].copy(), pos[:c].copy(), nrm[:c].copy(), phi[:c].copy()


_EDGES = np.array([[a, b] for a in range(8) for b in range(a + 1, 8)
                   if bin(a ^ b).count('1') == 1], dtype=np.int64)  # corner pairs, (12, 2)


@njit
def _clip_to_box(a: np.ndarray, d: np.ndarray, half: np.ndarray) -> tuple[float, float]:
    """Parameter range [t0, t1] of the segment a + t d, t in [0, 1], inside |x| <= half."""
    t0, t1 = 0.0, 1.0
    for k in range(3):
        if abs(d[k]) < 1e-12:
            if abs(a[k]) > half[k]:
                return 1.0, 0.0
        else:
            ta, tb = (-half[k] - a[k]) / d[k], (half[k] - a[k]) / d[k]
            t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
    return t0, t1


@njit
def detect_edges(rotations: np.ndarray, translations: np.ndarray, rb_joint: np.ndarray,
                 rb_rotation: np.ndarray, rb_translation: np.ndarray, rb_half: np.ndarray,
                 box_center: np.ndarray, box_rotation: np.ndarray, box_half: np.ndarray,
                 margin: float) -> tuple[np.ndarray, ...]:
    """Contacts of terrain box edges with robot boxes whose gap is below `margin` [m].

    Returns (robot box, terrain box, edge, position, normal, phi); the position is the robot
    point nearest the edge, the normal points from the terrain into the robot.
    """
    n_rb, n_tb = rb_joint.shape[0], box_center.shape[0]
    cap = n_rb * n_tb * 12
    rbox, tbox, edge = (np.empty(cap, dtype=np.int64), np.empty(cap, dtype=np.int64),
                        np.empty(cap, dtype=np.int64))
    pos, nrm, phi = np.empty((cap, 3)), np.empty((cap, 3)), np.empty(cap)
    zero, eye = np.zeros(3), np.eye(3)
    c = 0
    rot, center = np.empty((3, 3)), np.empty(3)
    for r in range(n_rb if n_tb > 0 else 0):
        j = rb_joint[r]
        for a in range(3):
            center[a] = translations[j, a]
            for b in range(3):
                center[a] += rotations[j, a, b] * rb_translation[r, b]
                rot[a, b] = (rotations[j, a, 0] * rb_rotation[r, 0, b]
                             + rotations[j, a, 1] * rb_rotation[r, 1, b]
                             + rotations[j, a, 2] * rb_rotation[r, 2, b])
        grown = rb_half[r] + margin
        for i in range(n_tb):
            reach = np.sqrt(np.sum(rb_half[r] ** 2)) + np.sqrt(np.sum(box_half[i] ** 2)) + margin
            if np.sqrt(np.sum((center - box_center[i]) ** 2)) > reach:
                continue
            for e in range(12):
                ca = _SIGNS[_EDGES[e, 0]] * box_half[i]
                cb = _SIGNS[_EDGES[e, 1]] * box_half[i]
                a = rot.T @ (box_rotation[i] @ ca + box_center[i] - center)
                d = rot.T @ (box_rotation[i] @ cb + box_center[i] - center) - a
                t0, t1 = _clip_to_box(a, d, grown)
                if t0 > t1:
                    continue
                best, best_n, best_p = np.inf, np.zeros(3), np.zeros(3)
                for t in (t0, t1, 0.5 * (t0 + t1)):
                    p = a + t * d
                    gap, n_local = _box_gap(p, zero, eye, rb_half[r])
                    if gap < best:
                        best, best_n, best_p = gap, n_local, p
                if best < margin:
                    rbox[c], tbox[c], edge[c], phi[c] = r, i, e, best
                    surface = best_p - max(best, 0.0) * best_n
                    pos[c] = rot @ surface + center
                    nrm[c] = -(rot @ best_n)
                    c += 1
    return (rbox[:c].copy(), tbox[:c].copy(), edge[:c].copy(), pos[:c].copy(), nrm[:c].copy(),
            phi[:c].copy())
