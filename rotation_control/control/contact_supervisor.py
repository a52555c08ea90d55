"""Ground contact supervisor, Section VI: which touching contacts the controller may use.

Pass 1 solves the QP with every touching candidate except the head's; a geometry is kept when the
force the controller would naively put on it, or that force's torque about the CM, is above a
threshold. Pass 2 (the caller's) solves with that subset and gives the torques. The simulator
always keeps every contact in its physics: the supervisor changes only the control strategy.
"""
import numpy as np


class ContactSupervisor:
    """Two-pass inclusion test.

    Args:
        robot: the robot model (its ``contacts`` and which are on the head).
        force_threshold: keep a geometry whose pass-1 force exceeds this [N].
        torque_threshold: ... or whose torque about the CM exceeds this [N m].
    """

    def __init__(self, robot, force_threshold=1.0, torque_threshold=0.1):
        self.robot = robot
        self.force_threshold = float(force_threshold)
        self.torque_threshold = float(torque_threshold)
        self.candidates = [k for k, c in enumerate(robot.contacts) if not c.is_head]

    def first_pass_candidates(self, allowed=None):
        """Geometry indices of pass 1: every candidate (or the behavior's `allowed`) minus the head's."""
        if allowed is None:
            return list(self.candidates)
        return [k for k in allowed if not self.robot.contacts[k].is_head]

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
        geometry = points.geometry.tolist()
        order = None
        if any(b < a for a, b in zip(geometry, geometry[1:])):   # group each geometry's points
            order = np.argsort(points.geometry, kind='stable')
            geometry, forces_world = [geometry[i] for i in order], forces_world[order]
        r = (points.positions if order is None else points.positions[order]) - com
        f = forces_world
        wrench = np.empty((len(f), 6))
        wrench[:, :3] = f
        wrench[:, 3] = r[:, 1] * f[:, 2] - r[:, 2] * f[:, 1]   # (p - c) x f about the CM
        wrench[:, 4] = r[:, 2] * f[:, 0] - r[:, 0] * f[:, 2]
        wrench[:, 5] = r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]
        starts = [i for i, k in enumerate(geometry) if i == 0 or k != geometry[i - 1]]
        per_geometry = np.add.reduceat(wrench, starts, axis=0) ** 2
        loaded = ((per_geometry[:, :3].sum(axis=1) > self.force_threshold ** 2)
                  | (per_geometry[:, 3:].sum(axis=1) > self.torque_threshold ** 2))
        return [geometry[starts[i]] for i in np.flatnonzero(loaded).tolist()]
