# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The ground contact supervisor's decisions of one tick, with their reasons (Section VI).

Section VI's supervisor offers the first-pass QP every touching candidate geometry except the
head's and keeps a geometry when its pass-1 force, or that force's torque about the CM, is above a
threshold (:class:`rotation_control.control.contact_supervisor.ContactSupervisor`). This module
says, per geometry, what became of it and why, from the very numbers the supervisor compared:

- ``kept``: offered to pass 1 and loaded: force |f| [N] or torque |(p - c) x f| [N m] above its
  threshold;
- ``dropped``: offered, but both under their thresholds (or pass 1 failed, so nothing is kept);
- ``not offered``: a head geometry (never controlled), released by the behavior for this phase,
  or no point within the controller's ``contact_margin`` of the ground.

No rclpy: the recordings and the ``contact_supervisor`` node turn a :class:`Decisions` into a
diagnostic_msgs/DiagnosticStatus (:func:`rotation_control.recording.run_topics.decisions_status`).
"""
from dataclasses import dataclass, field

import numpy as np

from rotation_control.control.contact_supervisor import geometry_wrenches

KEPT, DROPPED, NOT_OFFERED = 'kept', 'dropped', 'not offered'


@dataclass
class Decisions:
    """One tick's decisions.

    Attributes:
        pass1: 'solved', or the pass-1 solver status when it failed ('' without a QP).
        decision: geometry name -> KEPT | DROPPED | NOT_OFFERED, every geometry of the robot.
        reason: geometry name -> why, in words with the numbers compared.
        force: geometry name -> pass-1 force norm [N] (offered geometries of a solved pass 1).
        torque: geometry name -> pass-1 torque norm about the CM [N m] (same geometries).
        thresholds: (force [N], torque [N m]) the supervisor compared with, or None.
    """

    pass1: str
    decision: dict
    reason: dict
    force: dict = field(default_factory=dict)
    torque: dict = field(default_factory=dict)
    thresholds: tuple = None

    def named(self, what):
        """Names whose decision is `what`, in the robot's geometry order."""
        return [n for n, d in self.decision.items() if d == what]


def from_first_pass(robot, supervisor, ctx, solution, forces, kept):
    """Decisions of a QP first pass.

    Args:
        robot: the robot model.
        supervisor: the ContactSupervisor that chose (its thresholds).
        ctx: the pass-1 ControlContext (its points and the behavior's targets).
        solution: the pass-1 QpSolution.
        forces: world force at each pass-1 point [N], shape (P, 3), or None when pass 1 failed.
        kept: geometry indices the supervisor kept.
    """
    names = robot.contact_names
    offered = sorted(set(int(k) for k in ctx.points.geometry))
    candidates = set(supervisor.first_pass_candidates(ctx.targets.contact_candidates))
    decision, reason, force, torque = {}, {}, {}, {}
    fmax, tmax = supervisor.force_threshold, supervisor.torque_threshold
    if forces is not None and ctx.points.count:
        wrench, _ = geometry_wrenches(ctx.points.geometry, ctx.points.positions,
                                      np.asarray(forces, float),
                                      np.asarray(ctx.centroidal.com, float), len(names))
    else:
        wrench = np.zeros((len(names), 6))
    kept = set(int(k) for k in kept)
    for k, name in enumerate(names):
        if k not in offered:
            decision[name] = NOT_OFFERED
            reason[name] = ('head: never offered (Section VI)' if robot.contacts[k].is_head
                            else 'released by the behavior' if k not in candidates
                            else 'not within contact_margin of the ground')
            continue
        if forces is None:
            decision[name], reason[name] = DROPPED, f'pass 1 failed ({solution.status})'
            continue
        f, t = float(np.linalg.norm(wrench[k, :3])), float(np.linalg.norm(wrench[k, 3:]))
        force[name], torque[name] = f, t
        if k in kept:
            decision[name] = KEPT
            reason[name] = (f'force {f:.3g} N > {fmax:g} N' if f > fmax
                            else f'torque about the CM {t:.3g} N m > {tmax:g} N m')
        else:
            decision[name] = DROPPED
            reason[name] = (f'force {f:.3g} N <= {fmax:g} N and torque about the CM '
                            f'{t:.3g} N m <= {tmax:g} N m')
    return Decisions(pass1='solved' if forces is not None else str(solution.status),
                     decision=decision, reason=reason, force=force, torque=torque,
                     thresholds=(fmax, tmax))


def from_controller(controller):
    """Decisions of the WholeBodyController's last first pass, or None (no pass 1 this tick)."""
    last = getattr(controller, 'last_first_pass', None)
    if last is None:
        return None
    ctx, solution, forces, kept = last
    return from_first_pass(controller.robot, controller.supervisor, ctx, solution, forces, kept)


def from_touching(robot, touching, touch_height):
    """Decisions of a behavior without a QP: every touching non-head geometry is kept.

    Args:
        robot: the robot model.
        touching: names of the non-head geometries whose lowest point is below `touch_height`.
        touch_height: the touching height [m].
    """
    touching = set(touching)
    decision, reason = {}, {}
    for c in robot.contacts:
        if c.name in touching:
            decision[c.name], reason[c.name] = KEPT, f'touching: lowest point < {touch_height:g} m'
        else:
            decision[c.name] = NOT_OFFERED
            reason[c.name] = ('head: never offered (Section VI)' if c.is_head
                              else f'not touching: lowest point >= {touch_height:g} m')
    return Decisions(pass1='', decision=decision, reason=reason)
