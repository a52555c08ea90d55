# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Terrain the robot meets, described once for every simulation backend.

A :class:`Terrain` is a tuple of solid items in the world frame (REP-103, z up, lengths in [m]):

* :class:`Plane` -- a half-space ``n . x <= offset``: the ground (``n = z``) or an infinite slope;
* :class:`Box` -- a fixed solid box: a step, an obstacle or a raised platform;
* :class:`Heightfield` -- a grid of heights over a rectangle (uneven ground), bilinear in a cell.

The LCP simulator (:mod:`rotation_control.sim.lcp.contacts`) collides the robot's primitives
with these items; :func:`add_to_mujoco_spec` adds the same items to a MuJoCo scene so both
backends see the same world. The constructors at the bottom build the scenes the tests and
benchmarks use.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any, TypeVar, Union

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import ConfigError

_Item = TypeVar('_Item')


def _vec(value: ArrayLike, n: int, what: str) -> np.ndarray:
    a = np.array(value, dtype=float).reshape(-1)
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise ConfigError(f'{what} must be {n} finite numbers, got {value!r}')
    return a


@dataclass(frozen=True)
class Plane:
    """Half-space below ``normal . x = offset`` (unit normal, pointing out of the solid)."""

    normal: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    offset: float = 0.0  # [m]

    def __post_init__(self) -> None:
        n = _vec(self.normal, 3, 'plane normal')
        if np.linalg.norm(n) < 1e-9:
            raise ConfigError('plane normal must not be zero')
        object.__setattr__(self, 'normal', n / np.linalg.norm(n))
        object.__setattr__(self, 'offset', float(self.offset))


@dataclass(frozen=True)
class Box:
    """Solid box: centre [m], half extents [m], rotation world_from_box (3x3)."""

    center: np.ndarray
    half_extents: np.ndarray
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))

    def __post_init__(self) -> None:
        object.__setattr__(self, 'center', _vec(self.center, 3, 'box centre'))
        half = _vec(self.half_extents, 3, 'box half extents')
        if np.any(half <= 0):
            raise ConfigError(f'box half extents must be positive, got {half}')
        object.__setattr__(self, 'half_extents', half)
        rot = np.array(self.rotation, dtype=float)
        if rot.shape != (3, 3) or not np.allclose(rot @ rot.T, np.eye(3), atol=1e-9):
            raise ConfigError('box rotation must be a 3x3 rotation matrix')
        object.__setattr__(self, 'rotation', rot)


@dataclass(frozen=True)
class Heightfield:
    """Heights [m] on a regular grid; solid below the surface, down to ``base`` below z = 0.

    Attributes:
        center: (x, y) of the grid's centre [m].
        half_size: (half length along x, half length along y) [m].
        heights: surface heights above z = 0 [m], shape (ny, nx), row i at y increasing with i;
            negative heights are dips below z = 0 (MuJoCo's field is then placed at the lowest).
        base: thickness of the solid below min(0, lowest height) [m] (MuJoCo's base).
    """

    center: np.ndarray
    half_size: np.ndarray
    heights: np.ndarray
    base: float = 0.05

    def __post_init__(self) -> None:
        object.__setattr__(self, 'center', _vec(self.center, 2, 'heightfield centre'))
        object.__setattr__(self, 'half_size', _vec(self.half_size, 2, 'heightfield half size'))
        h = np.array(self.heights, dtype=float)
        if h.ndim != 2 or min(h.shape) < 2 or not np.all(np.isfinite(h)):
            raise ConfigError('heightfield heights must be a finite (ny, nx) grid with nx, ny >= 2')
        object.__setattr__(self, 'heights', h)

    @property
    def spacing(self) -> np.ndarray:
        """Grid spacing (dx, dy) [m]."""
        ny, nx = self.heights.shape
        return 2.0 * self.half_size / np.array([nx - 1, ny - 1])

    def height_at(self, x: float, y: float, outside: float = 0.0) -> float:
        """Bilinear surface height [m] at (x, y); `outside` outside the grid."""
        ny, nx = self.heights.shape
        gx, gy = (np.array([x, y]) - self.center + self.half_size) / self.spacing
        if not (0 <= gx <= nx - 1 and 0 <= gy <= ny - 1):
            return outside
        i, j = min(int(gy), ny - 2), min(int(gx), nx - 2)
        fy, fx = gy - i, gx - j
        h = self.heights
        return float((1 - fy) * ((1 - fx) * h[i, j] + fx * h[i, j + 1])
                     + fy * ((1 - fx) * h[i + 1, j] + fx * h[i + 1, j + 1]))


@dataclass(frozen=True)
class Terrain:
    """The solid items of a scene; ``name`` labels benchmarks and logs."""

    items: tuple[TerrainItem, ...]
    name: str = 'terrain'

    def __post_init__(self) -> None:
        items = tuple(self.items)
        for item in items:
            if not isinstance(item, (Plane, Box, Heightfield)):
                raise ConfigError(f'terrain item {item!r} is not a Plane, Box or Heightfield')
        object.__setattr__(self, 'items', items)

    def of_kind(self, kind: type[_Item]) -> tuple[_Item, ...]:
        """Items of one class, in order."""
        return tuple(item for item in self.items if isinstance(item, kind))

    def surface_height(self, x: float, y: float) -> float:
        """Height [m] of the highest solid surface above (x, y) (a vertical line from above).

        -inf where no item lies under it (beyond a heightfield, beside a box, no plane).
        """
        return max((_item_height(item, x, y) for item in self.items), default=-np.inf)


TerrainItem = Union[Plane, Box, Heightfield]


def _item_height(item: TerrainItem, x: float, y: float) -> float:
    """Top of one terrain item on the vertical line through (x, y) [m], or -inf."""
    if isinstance(item, Plane):
        nx, ny, nz = item.normal
        return (item.offset - nx * x - ny * y) / nz if nz > 1e-9 else -np.inf
    if isinstance(item, Heightfield):
        return item.height_at(x, y, outside=-np.inf)
    # Box: slab test of the line (x, y, s) in the box frame; the top is the largest s inside.
    rot = item.rotation
    origin = rot.T @ (np.array([x, y, 0.0]) - item.center)
    direction = rot.T @ np.array([0.0, 0.0, 1.0])
    lo, hi = -np.inf, np.inf
    for k in range(3):
        if abs(direction[k]) < 1e-12:
            if abs(origin[k]) > item.half_extents[k]:
                return -np.inf
            continue
        a = (-item.half_extents[k] - origin[k]) / direction[k]
        b = (item.half_extents[k] - origin[k]) / direction[k]
        lo, hi = max(lo, min(a, b)), min(hi, max(a, b))
    return hi if lo <= hi else -np.inf


# -- scenes ---------------------------------------------------------------------------------------
def flat() -> Terrain:
    """The ground plane z = 0."""
    return Terrain((Plane(),), name='flat')


def slope(angle: float) -> Terrain:
    """An infinite incline through the origin rising along +x by `angle` [rad]."""
    return Terrain((Plane(normal=np.array([-np.sin(angle), 0.0, np.cos(angle)])),),
                   name=f'slope_{angle:.3f}')


def platform(height: float, x_range: tuple[float, float] = (-0.5, 0.5),
             y_range: tuple[float, float] = (-0.5, 0.5), ground: bool = True) -> Terrain:
    """A raised platform with its top at `height` [m] over x_range, y_range; ground z = 0 below."""
    lo, hi = np.array([x_range[0], y_range[0]]), np.array([x_range[1], y_range[1]])
    center = np.array([*(lo + hi) / 2, height / 2])
    box = Box(center=center, half_extents=np.array([*(hi - lo) / 2, height / 2]))
    return Terrain(((Plane(),) if ground else ()) + (box,), name=f'platform_{height:.3f}')


def steps(heights: Iterable[float], depth: float = 0.3, width: float = 1.0,
          x0: float = 0.3) -> Terrain:
    """Ground and a row of boxes of the given heights [m], each `depth` long along +x from x0."""
    boxes = tuple(Box(center=np.array([x0 + (i + 0.5) * depth, 0.0, h / 2]),
                      half_extents=np.array([depth / 2, width / 2, h / 2]))
                  for i, h in enumerate(heights) if h > 0)
    return Terrain((Plane(),) + boxes, name='steps')


def bumpy(amplitude: float = 0.02, wavelength: float = 0.4, half_size: float = 1.0,
          cells: int = 40) -> Terrain:
    """Bumps sin(kx) sin(ky) of peak-to-peak `amplitude` [m] over a square; ground around."""
    xs = np.linspace(-half_size, half_size, cells + 1)
    k = 2 * np.pi / wavelength
    heights = 0.5 * amplitude * (1 + np.outer(np.sin(k * xs), np.sin(k * xs)))
    field_ = Heightfield(center=np.array([0.0, 0.0]), half_size=np.array([half_size, half_size]),
                         heights=heights)
    return Terrain((Plane(offset=0.0), field_), name='bumpy')


def random_heightfield(amplitude: float, wavelength: float, seed: int | Sequence[int],
                       center: ArrayLike = (0.0, 0.0), half_size: ArrayLike | None = None,
                       waves: int = 16) -> Terrain:
    """Seeded uneven ground: heights within +-`amplitude` [m] about z = 0, of one `wavelength`.

    The surface is a sum of `waves` plane waves of the given wavelength [m], each with a random
    horizontal direction and phase (``numpy.random.default_rng(seed)``), scaled so its largest
    height magnitude on the grid is exactly `amplitude`. The grid spans ``half_size`` (default
    25 wavelengths each way) about `center`, with a spacing of an eighth of a wavelength; a
    plane at the lowest height continues the ground beyond it.

    Args:
        amplitude: peak height [m] above and below z = 0, >= 0.
        wavelength: [m], > 0.
        seed: integer seed (or seed sequence) of the directions and phases.
        center: (x, y) of the grid's centre [m].
        half_size: (half length along x, along y) [m].
        waves: number of plane waves summed.
    """
    half = np.full(2, 25.0 * wavelength) if half_size is None else _vec(half_size, 2, 'half size')
    rng = np.random.default_rng(seed)
    angle = rng.uniform(0.0, 2 * np.pi, waves)
    phase = rng.uniform(0.0, 2 * np.pi, waves)
    n = np.maximum(2, np.ceil(2 * half / (wavelength / 8.0)).astype(int) + 1)
    xs = np.linspace(-half[0], half[0], n[0])
    ys = np.linspace(-half[1], half[1], n[1])
    gx, gy = np.meshgrid(xs, ys)   # (ny, nx): row i at y increasing with i
    k = 2 * np.pi / wavelength
    surface = sum(np.cos(k * (np.cos(a) * gx + np.sin(a) * gy) + p) for a, p in zip(angle, phase))
    peak = np.abs(surface).max()
    heights = amplitude * surface / peak if peak > 0 else np.zeros_like(surface)
    field_ = Heightfield(center=np.asarray(center, dtype=float), half_size=half, heights=heights)
    return Terrain((Plane(offset=float(heights.min())), field_),
                   name=f'heightfield_{amplitude:g}_{wavelength:g}_{seed}')


# -- MuJoCo -----------------------------------------------------------------------------------
def _quat_z_to(normal: np.ndarray) -> np.ndarray:
    """Quaternion (w, x, y, z) rotating +z onto `normal`."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, normal)
    s, c = np.linalg.norm(axis), float(z @ normal)
    if s < 1e-12:
        return np.array([1.0, 0.0, 0.0, 0.0]) if c > 0 else np.array([0.0, 1.0, 0.0, 0.0])
    angle = np.arctan2(s, c)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis / s])


def _quat_of_matrix(rot: ArrayLike) -> np.ndarray:
    import mujoco
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.asarray(rot, dtype=float).reshape(-1))
    return quat


def add_to_mujoco_spec(spec: Any, terrain: Terrain, friction: float) -> Any:
    """Add the items of `terrain` to an ``mujoco.MjSpec``: static geoms touching the robot."""
    import mujoco
    fr = [friction, 0.005, 0.0001]
    for i, item in enumerate(terrain.items):
        name = f'terrain_{i}'
        if isinstance(item, Plane):
            spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05],
                                    pos=item.normal * item.offset, quat=_quat_z_to(item.normal),
                                    contype=0, conaffinity=1, friction=fr, rgba=[0.3, 0.4, 0.5, 1])
        elif isinstance(item, Box):
            spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX,
                                    size=item.half_extents, pos=item.center,
                                    quat=_quat_of_matrix(item.rotation), contype=0,
                                    conaffinity=1, friction=fr, rgba=[0.5, 0.45, 0.4, 1])
        else:
            ny, nx = item.heights.shape
            bottom = min(0.0, float(item.heights.min()))   # MuJoCo's elevations are >= 0
            top = max(float(item.heights.max()) - bottom, 1e-6)
            spec.add_hfield(name=name, nrow=ny, ncol=nx,
                            size=[item.half_size[0], item.half_size[1], top, item.base],
                            userdata=((item.heights - bottom) / top).reshape(-1).tolist())
            spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname=name,
                                    pos=[item.center[0], item.center[1], bottom], contype=0,
                                    conaffinity=1, friction=fr, rgba=[0.35, 0.45, 0.35, 1])
    return spec
