# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Left/right joint pairs from the model's structure: mirror-symmetric kinematic subtrees.

In the neutral configuration (every joint at 0, base at the origin, upright) a joint j on the
left (y > 0, REP-103) pairs with the joint k whose origin is j's reflected through the base's
sagittal x-z plane, whose axis is j's reflected axis (up to sign), whose parent joint is j's own
(both on the trunk) or j's parent's pair, and whose subtree has as many joints as j's. Names are
only a hint, for a tie: the candidate whose name is j's with left and right swapped wins (l_/r_,
left/right, L/R prefixes or suffixes). Joints on the plane (the spine, the neck) have no pair.

The pair's sign s makes theta_l = s theta_r the mirror image: with both joints' world axes u_l,
u_r in the neutral configuration, the reflection M of a rotation about u_l by theta is the
rotation about -M u_l (an axis is a pseudovector) by theta, so s = -u_r . (M u_l) = +-1.
"""
from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    from rotation_control.model import RobotModel

MIRROR = np.diag([1.0, -1.0, 1.0])   # reflection through the sagittal (x-z) plane
_SIDES = [(r'(^|_)l(_|$)', r'\1r\2'), (r'left', 'right'), (r'Left', 'Right'), (r'^L', 'R'),
          (r'L$', 'R')]   # (left token, its right replacement)


def _swapped(name: str) -> str | None:
    """`name` with its left token made right, or None when it has none."""
    for left, right in _SIDES:
        if re.search(left, name):
            return re.sub(left, right, name, count=1)
    return None


def structural_pairs(robot: RobotModel, tolerance: float = 1e-3
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mirrored actuated joint pairs of `robot`: (left indices, right indices, signs).

    Arrays of shape (p,), indices into ``robot.joint_names``, left joints in joint order.

    Args:
        tolerance: how far [fraction of the robot's height] an origin may be from the reflected
            one, and how far (1 - |cos|) an axis from the reflected axis.
    """
    model = robot.model
    data = model.createData()
    pin.computeJointJacobians(model, data, pin.neutral(model))
    ids = list(range(2, model.njoints))             # actuated joints (1 is the free flyer)
    pos = {j: np.array(data.oMi[j].translation) for j in ids}
    axis = {j: _world_axis(model, data, j) for j in ids}
    size = {j: len(model.subtrees[j]) for j in ids}
    tol = tolerance * max(robot.height, 1e-9)
    pair_of: dict[int, int] = {}
    for j in ids:
        if pos[j][1] <= tol:
            continue
        image, image_axis = MIRROR @ pos[j], MIRROR @ axis[j]
        parent = model.parents[j]
        found = [k for k in ids if k != j and np.linalg.norm(pos[k] - image) < tol
                 and abs(abs(axis[k] @ image_axis) - 1.0) < tolerance and size[k] == size[j]
                 and model.parents[k] in (parent, pair_of.get(parent))]
        if len(found) > 1:
            hint = _swapped(model.names[j])
            found = [k for k in found if model.names[k] == hint] or found
        if found:
            pair_of[j], pair_of[found[0]] = found[0], j
    il: list[int] = []
    ir: list[int] = []
    signs: list[float] = []
    for j in ids:
        k = pair_of.get(j)
        if k is None or pos[j][1] <= tol:
            continue
        il.append(j - 2)
        ir.append(k - 2)
        signs.append(float(np.sign(-axis[k] @ (MIRROR @ axis[j]))))
    return np.array(il, dtype=int), np.array(ir, dtype=int), np.array(signs)


def _world_axis(model: Any, data: Any, joint_id: int) -> np.ndarray:
    """World-frame rotation axis of a one-dof joint (after computeJointJacobians)."""
    J = pin.getJointJacobian(model, data, joint_id, pin.ReferenceFrame.WORLD)
    column = J[3:, model.joints[joint_id].idx_v]
    if np.linalg.norm(column) < 1e-12:      # prismatic: its translation direction
        column = J[:3, model.joints[joint_id].idx_v]
    return column / np.linalg.norm(column)
