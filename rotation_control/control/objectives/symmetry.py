# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Left/right symmetry of mirrored joint pairs: not in the paper.

The paper's objectives (Eqs. 3-7) contain nothing that keeps the two sides of the body alike: a
symmetric behavior stays symmetric only as long as the state does. A forward roll is unstable in
its mirror-antisymmetric modes: the supervisor's hard thresholds split a near-symmetric pair of
contacts (one foot held by the zero-work condition, the other left to the physics) and the
one-sided control tips the body out of the sagittal plane, so a difference of 1e-5 rad between the
hips grows to a fall within two cycles (README, forward roll). This objective acts on the joints'
part of that mode: for every mirrored pair of joints (found from the model's structure, not
from names: model/mirror_joints.py) it drives the pair's difference d = theta_l - s theta_r
to zero with a spring-damper on the accelerations,

    E_S = 1/2 sum_pairs w ||I_p ((a_l - s a_r) - (-kp d - kd d_dot))||^2,

where s is the mirror sign of the pair (+1 when the mirror image of a rotation of the left joint
is the same rotation of the right joint, as for pitch axes parallel to the sagittal plane's
normal; -1 for roll and yaw axes, which the mirror reverses) and I_p the mean of the pair's
diagonal joint inertias, so the gains are in [1/s^2], [1/s] and a weight means what it means for
the pose tracker (Eq. 6). The signs come from the joint axes in the model (see
:func:`mirror_pairs`), not from the names.

It acts on the joints only: a trunk tilted out of the plane (and the world-frame asymmetry of the
limbs that follows from it with symmetric joints) is left to Eq. 4's excursion spring on the
out-of-plane axes. Nor does it act on differences far below the solver's tolerance: in the
unperturbed MuJoCo roll d grows from 1e-15 to 4e-6 rad over 6 s alike with and without it.

It has no target from the behavior: ``weight: 0`` (config/wbc.yaml's default) leaves it out of the
controller altogether.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from rotation_control._jit import njit
from rotation_control.control.objectives import AccelerationRows, Objective, Term, term
from rotation_control.model.mirror_joints import structural_pairs

if TYPE_CHECKING:
    from rotation_control.control.wbc_problem import ControlContext
    from rotation_control.model import RobotModel

MIRROR = np.diag([1.0, -1.0, 1.0])   # reflection through the sagittal (x-z) plane


def mirror_pairs(robot: RobotModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mirrored joint pairs of `robot`: (left indices, right indices, signs), arrays of shape (p,).

    They come from the model's structure, names only a hint
    (:func:`rotation_control.model.mirror_joints.structural_pairs`: origins and axes reflected
    through the sagittal plane, mirror-symmetric subtrees). The sign s makes theta_l = s theta_r
    the mirror image, s = -u_r . (M u_l).
    """
    return structural_pairs(robot)


def pair_differences(q: np.ndarray, v: np.ndarray, pairs: tuple[np.ndarray, np.ndarray, np.ndarray]
                     ) -> tuple[np.ndarray, np.ndarray]:
    """(d, d_dot) of each pair.

    Theta_l - s theta_r and its rate, from the full q and v (the plain-numpy statement of what the
    compiled rows below compute; the tests check one with the other).
    """
    il, ir, s = pairs
    return q[7 + il] - s * q[7 + ir], v[6 + il] - s * v[6 + ir]


@njit
def _rows(q: np.ndarray, v: np.ndarray, joint_inertia: np.ndarray, il: np.ndarray, ir: np.ndarray,
          s: np.ndarray, kp: float, kd: float, nv: int) -> tuple[np.ndarray, np.ndarray]:
    """The rows of :meth:`SymmetryObjective.rows`.

    Pair by pair (compiled: a control tick builds them, and a dozen numpy calls cost more than the
    QP assembly they feed).
    """
    A = np.zeros((il.size, nv))
    b = np.empty(il.size)
    for k in range(il.size):
        left, right = il[k], ir[k]
        scale = 0.5 * (joint_inertia[left] + joint_inertia[right])
        A[k, 6 + left] = scale
        A[k, 6 + right] = -s[k] * scale
        d = q[7 + left] - s[k] * q[7 + right]
        d_dot = v[6 + left] - s[k] * v[6 + right]
        b[k] = scale * (-kp * d - kd * d_dot)
    return A, b


class SymmetryObjective(Objective):
    """E_S above on every mirrored joint pair of the robot."""

    name = 'symmetry'
    uses_points = False
    kernel_slot = 'acceleration_rows'
    weight: float

    def __init__(self, kp: float, kd: float, weight: float) -> None:
        self.kp, self.kd, self.weight = float(kp), float(kd), weight
        self._robot: RobotModel | None = None
        self._pairs: Any = None   # mirror_pairs(self._robot)

    def pairs(self, robot: RobotModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:func:`mirror_pairs` of `robot`, resolved once."""
        if robot is not self._robot:
            self._robot, self._pairs = robot, mirror_pairs(robot)
        return self._pairs

    def rows(self, ctx: ControlContext) -> tuple[np.ndarray, np.ndarray]:
        """(A over a, b) of the rows A a = b: I_p (a_l - s a_r) = I_p (-kp d - kd d_dot)."""
        il, ir, s = self.pairs(ctx.robot)
        return _rows(ctx.q, ctx.v, ctx.joint_inertia, il, ir, s, self.kp, self.kd, ctx.robot.nv)

    def acceleration_rows(self, ctx: ControlContext) -> AccelerationRows:
        """(A, b, weight) of :meth:`rows`, straight from the compiled rows."""
        A, b = self.rows(ctx)
        return A, b, self.weight

    def terms(self, ctx: ControlContext) -> list[Term]:
        """One term of the pairs' rows on a, none for a robot without mirrored pairs."""
        A, b = self.rows(ctx)
        if A.shape[0] == 0:
            return []
        return [term(self.name, A, b, self.weight, ctx.vars.a)]
