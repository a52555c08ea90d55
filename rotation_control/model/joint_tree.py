# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Forward kinematics of a pinocchio tree as flat arrays, compiled (joint placements in the world).

Reading ``data.oMi`` element by element costs microseconds per joint from Python, more than the
whole dynamics; the LCP simulator and the controller's contact points therefore run the same
recursion over arrays taken once from the model:
world_from_joint[j] = world_from_joint[parent[j]] * joint_placement[j] * motion_j(q).
``test_joint_tree.py`` checks it against pinocchio's ``forwardKinematics``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from rotation_control.errors import ModelError
from rotation_control._jit import njit

UNIVERSE, FREE_FLYER, REVOLUTE, PRISMATIC = 0, 1, 2, 3
_AXES = {'X': (1.0, 0.0, 0.0), 'Y': (0.0, 1.0, 0.0), 'Z': (0.0, 0.0, 1.0)}


@dataclass(frozen=True)
class JointTree:
    """The joint tree of a pinocchio model as arrays (njoints entries, index 0 the universe).

    Attributes:
        parent: parent joint id, shape (nj,).
        kind: UNIVERSE, FREE_FLYER, REVOLUTE or PRISMATIC, shape (nj,).
        axis: joint axis in the joint frame, shape (nj, 3).
        placement_rotation: parent_from_joint rotation at q = 0, shape (nj, 3, 3).
        placement_translation: parent_from_joint translation [m], shape (nj, 3).
        idx_q: first configuration index of each joint, shape (nj,).
        support: support[j, k] = 1.0 if velocity k moves joint j, shape (nj, nv).
    """

    parent: np.ndarray
    kind: np.ndarray
    axis: np.ndarray
    placement_rotation: np.ndarray
    placement_translation: np.ndarray
    idx_q: np.ndarray
    support: np.ndarray

    @classmethod
    def from_model(cls, model: pin.Model) -> JointTree:
        """Arrays of `model` (a ``pin.Model``); ModelError on joint types it cannot handle."""
        nj = model.njoints
        kind = np.zeros(nj, dtype=np.int64)
        axis = np.zeros((nj, 3))
        for j in range(1, nj):
            joint = model.joints[j]
            name = joint.shortname()
            if name == 'JointModelFreeFlyer':
                kind[j] = FREE_FLYER
            elif name in ('JointModelRX', 'JointModelRY', 'JointModelRZ'):
                kind[j], axis[j] = REVOLUTE, _AXES[name[-1]]
            elif name == 'JointModelRevoluteUnaligned':
                kind[j], axis[j] = REVOLUTE, np.array(joint.extract().axis)
            elif name in ('JointModelPX', 'JointModelPY', 'JointModelPZ'):
                kind[j], axis[j] = PRISMATIC, _AXES[name[-1]]
            else:
                raise ModelError(f"joint '{model.names[j]}' is a {name}; JointTree (the LCP "
                                 'simulator, contact points) handles one free flyer and '
                                 'revolute or prismatic joints')
        support = np.zeros((nj, model.nv))
        for j in range(1, nj):
            for s in model.supports[j]:
                if s > 0:
                    a = model.joints[s].idx_v
                    support[j, a:a + model.joints[s].nv] = 1.0
        return cls(
            parent=np.array(model.parents, dtype=np.int64), kind=kind, axis=axis,
            placement_rotation=np.array([np.array(p.rotation) for p in model.jointPlacements]),
            placement_translation=np.array([np.array(p.translation)
                                            for p in model.jointPlacements]),
            idx_q=np.array([model.joints[j].idx_q if j else 0 for j in range(nj)], dtype=np.int64),
            support=support)

    def placements(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World placements of every joint at q: rotations (nj, 3, 3), translations (nj, 3)."""
        return joint_placements(np.ascontiguousarray(q, dtype=float), self.parent, self.kind,
                                self.axis, self.placement_rotation, self.placement_translation,
                                self.idx_q)


@njit
def _quat_matrix(x: float, y: float, z: float, w: float) -> np.ndarray:
    n = np.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    r = np.empty((3, 3))
    r[0, 0], r[0, 1], r[0, 2] = 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)
    r[1, 0], r[1, 1], r[1, 2] = 2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)
    r[2, 0], r[2, 1], r[2, 2] = 2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)
    return r


@njit
def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    x, y, z = axis[0], axis[1], axis[2]
    t = 1 - c
    r = np.empty((3, 3))
    r[0, 0], r[0, 1], r[0, 2] = c + x * x * t, x * y * t - z * s, x * z * t + y * s
    r[1, 0], r[1, 1], r[1, 2] = y * x * t + z * s, c + y * y * t, y * z * t - x * s
    r[2, 0], r[2, 1], r[2, 2] = z * x * t - y * s, z * y * t + x * s, c + z * z * t
    return r


@njit
def _compose(r_a: np.ndarray, t_a: np.ndarray, r_b: np.ndarray, t_b: np.ndarray,
             r_out: np.ndarray, t_out: np.ndarray) -> None:
    """(r_out, t_out) = (r_a, t_a) * (r_b, t_b), written out (tiny products beat BLAS calls)."""
    for i in range(3):
        t_out[i] = t_a[i] + r_a[i, 0] * t_b[0] + r_a[i, 1] * t_b[1] + r_a[i, 2] * t_b[2]
        for j in range(3):
            r_out[i, j] = r_a[i, 0] * r_b[0, j] + r_a[i, 1] * r_b[1, j] + r_a[i, 2] * r_b[2, j]


@njit
def joint_placements(q: np.ndarray, parent: np.ndarray, kind: np.ndarray, axis: np.ndarray,
                     placement_rotation: np.ndarray, placement_translation: np.ndarray,
                     idx_q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World rotation (nj, 3, 3) and translation (nj, 3) of each joint frame at configuration q."""
    nj = parent.shape[0]
    rot = np.zeros((nj, 3, 3))
    pos = np.zeros((nj, 3))
    rot[0] = np.eye(3)
    r_parent = np.empty((3, 3))
    t_parent = np.empty(3)
    zero = np.zeros(3)
    for j in range(1, nj):
        _compose(rot[parent[j]], pos[parent[j]], placement_rotation[j], placement_translation[j],
                 r_parent, t_parent)
        a = idx_q[j]
        if kind[j] == FREE_FLYER:
            _compose(r_parent, t_parent, _quat_matrix(q[a + 3], q[a + 4], q[a + 5], q[a + 6]),
                     q[a:a + 3], rot[j], pos[j])
        elif kind[j] == REVOLUTE:
            _compose(r_parent, t_parent, _axis_angle(axis[j], q[a]), zero, rot[j], pos[j])
        else:
            _compose(r_parent, t_parent, np.eye(3), axis[j] * q[a], rot[j], pos[j])
    return rot, pos


def pinocchio_placements(model: pin.Model, data: pin.Data,
                         q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The same placements from pinocchio (slow; for tests)."""
    pin.forwardKinematics(model, data, q)
    return (np.array([np.array(m.rotation) for m in data.oMi]),
            np.array([np.array(m.translation) for m in data.oMi]))
