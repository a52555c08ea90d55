# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""One tick of a behavior split the way the graph splits it (no rclpy).

The contact supervisor node asks :meth:`BehaviorStep.active_contacts` (Section VI's first pass);
the controller node asks :meth:`BehaviorStep.command` with that set (the second pass). For the
QP behaviors both go through the behavior's own :class:`WholeBodyController`
(``first_pass`` and ``second_pass``, with its fallback); for behaviors without a QP (``hold``)
the active set is the touching non-head geometry and the command is the behavior's own.

When both nodes run in one process (composition) they share one step (:func:`shared_step`):
the second pass then starts from the first pass of the same tick — its targets, dynamics terms,
contact points and, when the supervisor keeps every point, its solution — as the one-process
controller does, instead of computing them again. A tick is recognized by its inputs (q, v and
the excursion orientation, bit for bit); anything else computes afresh.
"""
import numpy as np

from rotation_control.control.wbc_controller import hold_position
from rotation_control.indices import AngularExcursion
from rotation_control.nodes.conversions import quat_to_matrix


def touch_height(robot):
    """Height [m] below which a behavior without a QP counts geometry as touching.

    The controller config's ``contact_margin`` for `robot` (config/wbc.yaml, a fraction of its
    height): what the QP offers as candidate points, so both mean the same; 5 mm on RC-1.
    """
    from rotation_control.control.wbc_controller import robot_settings
    return float(robot_settings(robot)['contact_margin'])


def excursion_from(vector, quat_xyzw):
    """The core AngularExcursion from its published vector [rad] and orientation."""
    return AngularExcursion(rotation=quat_to_matrix(quat_xyzw), vector=np.asarray(vector))


class BehaviorStep:
    """Supervisor and controller passes of `behavior` for one tick.

    Args:
        behavior: a behavior of :mod:`rotation_control.behaviors`.
        touch: ``hold``-like behaviors: geometry whose lowest point is below this height above
            the ground counts as touching [m] (default: :func:`touch_height` of the robot).
    """

    def __init__(self, behavior, touch=None):
        self.behavior = behavior
        self.robot = behavior.robot
        self.qp = getattr(behavior, 'controller', None)
        self.touch_height = touch_height(self.robot) if touch is None else float(touch)
        self.names = self.robot.contact_names
        self.last_ok = True
        self.reused_first_pass = 0   # second passes that started from this tick's first pass
        self.targets = None          # (position, velocity) of the last command
        self.gains = self.qp.servo_gains if self.qp is not None else _default_gains(self.robot)
        self._heights = None
        self._first = None           # (inputs, ctx, problem, solution) of the last pass 1
        self.decisions = None        # the last active_contacts' supervisor_decisions.Decisions
        self._tracked = None         # (targets, centroidal, excursion) of the last command

    def active_contacts(self, state, centroidal, excursion, touch_height=None):
        """Names of the contacts the controller may use this tick.

        `touch_height` [m] overrides the step's for behaviors without a QP (None or negative:
        the step's).
        """
        if self.qp is None:
            height = (self.touch_height if touch_height is None or touch_height < 0
                      else float(touch_height))
            touching = self._touching(state.q, height)
            self.decisions = (self.robot, touching, height)
            return touching
        targets = self.behavior.targets(state, centroidal, excursion)
        ctx, problem, first, active = self.qp.first_pass(state.q, state.v, centroidal,
                                                         excursion.rotation, targets)
        self.decisions = self.qp
        self._first = (_inputs(state, excursion), ctx, problem, first)
        return [self.names[k] for k in active]

    def last_decisions(self):
        """The supervisor's decisions with their reasons of the last :meth:`active_contacts`, or None.

        A :class:`rotation_control.control.supervisor_decisions.Decisions`, built when asked (only
        when someone listens).
        """
        from rotation_control.control import supervisor_decisions as sd
        if self.decisions is None:
            return None
        if self.qp is None:
            return sd.from_touching(*self.decisions)
        return sd.from_controller(self.qp)

    def tracked_targets(self):
        """The last command's targets as the indices they steer, or None for behaviors without a QP.

        ``phi_target`` [rad], ``H_target`` [kg m^2/s], ``omega_target`` [rad/s],
        ``com_velocity_target`` [m/s], each shape (3,) (qp_behavior.tracked_targets).
        """
        if self._tracked is None:
            return None
        from rotation_control.behaviors.qp_behavior import tracked_targets
        targets, centroidal, excursion = self._tracked
        return tracked_targets(targets, centroidal, excursion.vector, excursion.rotation)

    def command(self, state, centroidal, excursion, active):
        """Joint torques [N m], shape (na,), using only the contacts named in `active`.

        ``self.targets`` is then (position [rad], velocity [rad/s]) for servos that close their
        own loop with ``self.gains`` (a ServoGains): the QP's torque-consistent targets
        (control/servo_targets.py), or, for behaviors without a QP, their reference pose (else
        the present angles) at rest.
        """
        if self.qp is None:
            reference = getattr(self.behavior, 'reference', None)
            position = (hold_position(self.robot, state.q) if reference is None
                        else np.clip(reference, self.robot.lower, self.robot.upper))
            self.targets = (position, np.zeros(self.robot.na))
            return self.behavior.command(state, centroidal, excursion)
        keep = [self.names.index(n) for n in active if n in self.names]
        first, self._first = self._first, None
        if (first is not None and np.all(np.isfinite(state.q)) and np.all(np.isfinite(state.v))
                and _same_inputs(first[0], _inputs(state, excursion))):
            _, ctx, problem, solution = first
            self.reused_first_pass += 1
            self._tracked = (ctx.targets, centroidal, excursion)
            out = self.qp.second_pass(ctx, keep, problem, solution)
        else:
            targets = self.behavior.targets(state, centroidal, excursion)
            self._tracked = (targets, centroidal, excursion)
            out = self.qp.compute(state.q, state.v, centroidal, excursion.rotation, targets,
                                  active=keep)
        self.last_ok = out.ok
        self.last_output = out
        self.targets = (out.position, out.velocity)
        return out.tau

    def _touching(self, q, touch_height):
        """Names of the non-head geometry whose lowest point is below ``touch_height``.

        The lowest point as ``ContactGeometry.lowest_point`` has it (up = z); every corner's height
        at once, from each moving joint's placement (the corners in their joint frame are constant,
        built once).
        """
        import pinocchio as pin
        pin.forwardKinematics(self.robot.model, self.robot.data, q)
        if self._heights is None:
            self._heights = _CornerHeights([c for c in self.robot.contacts if not c.is_head])
        z = self._heights.lowest(self.robot.data.oMi)
        return [self._heights.names[k] for k in np.flatnonzero(z < touch_height)]


def _default_gains(robot):
    """The servo gains of config/wbc.yaml and the robot config, for behaviors without a QP."""
    from rotation_control.control.servo_targets import ServoGains
    from rotation_control.control.wbc_controller import load_config
    return ServoGains.from_config(robot, load_config(robot=robot).get('servo_gains'))


def _inputs(state, excursion):
    return (state.q, state.v, excursion.rotation)


def _same_inputs(a, b):
    return all(np.array_equal(x, y) for x, y in zip(a, b))


_SHARED = {}


def shared_step(key, make):
    """The process's BehaviorStep for `key`, made by ``make()`` on first use.

    The supervisor and controller nodes of one behavior (same robot, behavior and rate) in one
    process get the same step, so the controller's second pass reuses the supervisor's first.
    Nodes in one process are spun by one thread (:func:`rotation_control.nodes.node_spin.run_node`).
    """
    if key not in _SHARED:
        _SHARED[key] = make()
    return _SHARED[key]


class _CornerHeights:
    """Lowest height of each contact geometry.

    Its box corners (or sphere centre, less the radius) in its joint's frame, placed by that
    joint's world placement.
    """

    def __init__(self, contacts):
        self.names = [c.name for c in contacts]
        self.joints = sorted({c.joint_id for c in contacts})
        slot = {j: k for k, j in enumerate(self.joints)}
        points, owner, starts, radius = [], [], [], []
        for c in contacts:
            local = c.corners_local()                      # (m, 3) in the primitive frame
            in_joint = local @ c.placement.rotation.T + c.placement.translation
            starts.append(sum(len(p) for p in points))
            points.append(in_joint)
            owner += [slot[c.joint_id]] * len(in_joint)
            radius.append(c.radius)
        self.points = np.vstack(points)                     # (N, 3) in joint frames
        self.owner = np.array(owner)
        self.starts = np.array(starts)
        self.radius = np.array(radius)

    def lowest(self, oMi):
        """Lowest height [m] of each geometry, shape (n,), for the joint placements `oMi`."""
        rows = np.array([oMi[j].homogeneous[2] for j in self.joints])[self.owner]  # R[2], p_z
        z = np.einsum('ij,ij->i', self.points, rows[:, :3]) + rows[:, 3]
        return np.minimum.reduceat(z, self.starts) - self.radius
