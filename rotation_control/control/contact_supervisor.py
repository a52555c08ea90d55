# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Ground contact supervisor, Section VI: which touching contacts the controller may use.

Pass 1 solves the QP with every touching candidate except the head's; a geometry is kept when the
force the controller would naively put on it, or that force's torque about the CM, is above a
threshold. Pass 2 (the caller's) solves with that subset and gives the torques. The simulator
always keeps every contact in its physics: the supervisor changes only the control strategy.
"""
import numpy as np

from rotation_control._jit import njit


class ContactSupervisor:
    """Two-pass inclusion test.

    Args:
        robot: the robot model (its ``contacts`` and which are on the head).
        force_threshold: keep a geometry whose pass-1 force exceeds this [N].
        torque_threshold: ... or whose torque about the CM exceeds this [N m].
    """

    def __init__(self, robot, force_threshold, torque_threshold):
        self.robot = robot
        self.force_threshold = float(force_threshold)
        self.torque_threshold = float(torque_threshold)
        self.candidates = [k for k, c in enumerate(robot.contacts) if not c.held_out]

    def first_pass_candidates(self, allowed=None):
        """Geometry indices of pass 1: every candidate (or the behavior's `allowed`) minus the head's."""
        if allowed is None:
            return list(self.candidates)
        return [k for k in allowed if not self.robot.contacts[k].held_out]

    def select(self, points, forces_world, com):
        """Geometries to keep, from pass-1 point forces.

        Args:
            points: the pass-1 ContactPoints.
            forces_world: world-frame force at each point, shape (P, 3).
            com: CM position [m].

        Returns:
            sorted list of geometry indices above a threshold.
        """
        if points.count == 0:
            return []
        wrench, touched = geometry_wrenches(points.geometry, points.positions, forces_world,
                                            np.asarray(com, dtype=float), len(self.robot.contacts))
        return np.flatnonzero(loaded_geometries(wrench, touched, self.force_threshold,
                                                self.torque_threshold)).tolist()


@njit
def geometry_wrenches(geometry, positions, forces_world, com, n_geometries):
    """Each geometry's total force and torque about the CM, shape (K, 6), and which have points.

    Args:
        geometry: each point's geometry index, shape (P,); positions, forces_world: (P, 3).
        com: CM position, shape (3,); n_geometries: K.
    """
    wrench = np.zeros((n_geometries, 6))
    touched = np.zeros(n_geometries, dtype=np.bool_)
    for i in range(geometry.shape[0]):
        k = geometry[i]
        touched[k] = True
        f = forces_world[i]
        rx, ry, rz = positions[i, 0] - com[0], positions[i, 1] - com[1], positions[i, 2] - com[2]
        wrench[k, 0] += f[0]
        wrench[k, 1] += f[1]
        wrench[k, 2] += f[2]
        wrench[k, 3] += ry * f[2] - rz * f[1]    # (p - c) x f
        wrench[k, 4] += rz * f[0] - rx * f[2]
        wrench[k, 5] += rx * f[1] - ry * f[0]
    return wrench, touched


@njit
def loaded_geometries(wrench, touched, force_threshold, torque_threshold):
    """Which geometries carry load, shape (K,) bool.

    Loaded: points and a force above `force_threshold` or a torque above `torque_threshold`
    (norms).
    """
    loaded = np.zeros(wrench.shape[0], dtype=np.bool_)
    for k in range(wrench.shape[0]):
        force2 = wrench[k, 0] ** 2 + wrench[k, 1] ** 2 + wrench[k, 2] ** 2
        torque2 = wrench[k, 3] ** 2 + wrench[k, 4] ** 2 + wrench[k, 5] ** 2
        loaded[k] = touched[k] and (force2 > force_threshold ** 2
                                    or torque2 > torque_threshold ** 2)
    return loaded
