# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The robot as the flight planner sees it: the one planner module that reads a RobotModel.

Shared by ``rotation-control plan`` and the ``flight_planner`` node (no rclpy here). The rest of
the planner takes plain numbers; this module turns the humanoid (URDF + robot config) into them:
the planner's :class:`~.flight_spec.Body` (mass, each pose's equimomental ellipsoid and CM, heel
and toe contacts), what the legs can give at a pose (:func:`leg_capacity`) next to what a plan
asks (:func:`plan_figures`), and the feet's resting landing poses of Eq. 11
(:func:`landing_foot_targets`). Poses are those of
:meth:`RobotModel.standing_configuration`: base upright, lowest contact on z = 0.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.planner import so3
from rotation_control.planner.centroidal_model import (ANGULAR, COM, EXCURSION, LINEAR,
                                                       angular_velocity)
from rotation_control.planner.end_effector import flat_on_ground
from rotation_control.planner.flight_spec import Body, FlightSpec, PoseEllipsoid

if TYPE_CHECKING:
    from rotation_control.model import RobotModel
    from rotation_control.model.contact_geometry import ContactGeometry
    from rotation_control.planner.solution import TrajectorySolution
    from rotation_control.planner.takeoff import FlightPlan

    # (side, its foot box, the box's world placement pin.SE3) of :func:`feet_geometry`
    FootBox = tuple[str, ContactGeometry, Any]


def feet_geometry(robot: RobotModel, q: np.ndarray) -> list[FootBox]:
    """Per foot with box geometry, in the order of the config's ``feet``.

    (side, contact geometry, its world placement ``pin.SE3``) at configuration q.
    """
    import pinocchio as pin
    pin.forwardKinematics(robot.model, robot.data, q)
    feet: list[FootBox] = []
    for side, link in robot.feet.items():
        geometry = [c for c in robot.contacts if c.link == link and c.kind == 'box']
        if not geometry:
            from rotation_control.errors import ModelError
            kinds = sorted({c.kind for c in robot.contacts if c.link == link})
            raise ModelError(f"{robot.config_file}: foot '{link}' ({side}) has no box collision "
                             f"(it has: {', '.join(kinds) or 'none'}); the flight planner takes "
                             "heel, toe and sole from a foot box (docs/bring_your_own_humanoid.md)")
        for c in geometry[:1]:
            feet.append((side, c, robot.data.oMi[c.joint_id] * c.placement))
    return feet


def support_centre(feet: Sequence[FootBox]) -> np.ndarray:
    """Mean of the feet's box centres, on the ground (z = 0) [m], shape (3,)."""
    centre = np.mean([placement.translation for _, _, placement in feet], axis=0)
    centre[2] = 0.0
    return centre


def body_from_robot(robot: RobotModel, pose_names: Iterable[str]) -> Body:
    """The planner's :class:`Body`: mass, each pose's ellipsoid and CM, heel/toe contacts.

    CMs and contacts are relative to the support centre of the pose (the contacts, heel then toe
    of each foot, from the first pose).
    """
    from rotation_control.indices.centroidal import centroidal_state
    from rotation_control.planner.ellipsoid import ellipsoid_from_inertia
    poses, contacts = {}, None
    for name in pose_names:
        q = robot.standing_configuration(name)
        state = centroidal_state(robot, q, np.zeros(robot.nv))
        feet = feet_geometry(robot, q)
        centre = support_centre(feet)
        radii, rotation = ellipsoid_from_inertia(state.mass, state.inertia)
        poses[name] = PoseEllipsoid(radii, rotation, np.asarray(state.com) - centre)
        if contacts is None:
            contacts = np.array([
                [p.translation[0] + sx * c.size[0] - centre[0], p.translation[1] - centre[1], 0.0]
                for _, c, p in feet for sx in (-1, 1)])
    assert contacts is not None, 'a planner body needs at least one pose'
    return Body(mass=robot.mass, poses=poses, contacts=contacts)


def leg_capacity(robot: RobotModel, pose_name: str) -> dict[str, dict]:
    """Per leg at the stance pose.

    Max vertical GRF [N] its joint torques allow (tau = J^T f) and max foot-to-base vertical speed
    [m/s] its joint speed limits allow, with the limiting joint.
    """
    import pinocchio as pin
    q = robot.standing_configuration(pose_name)
    pin.computeJointJacobians(robot.model, robot.data, q)
    pin.updateFramePlacements(robot.model, robot.data)
    out = {}
    for side, link in robot.feet.items():
        frame = robot.model.getFrameId(link)
        J = pin.getFrameJacobian(robot.model, robot.data, frame, pin.LOCAL_WORLD_ALIGNED)[2, 6:]
        used = np.abs(J) > 1e-6
        ratio = np.full(J.size, np.inf)
        ratio[used] = robot.effort_limit[used] / np.abs(J[used])
        i = int(np.argmin(ratio))
        out[side] = {'max_vertical_force_N': float(ratio[i]),
                     'force_limited_by': robot.joint_names[i],
                     'max_extension_speed_m_s': float(np.abs(J) @ robot.velocity_limit),
                     'jacobian_z': J}
    return out


G = 9.81  # m/s^2


def _peak_vertical(solution: TrajectorySolution) -> float:
    forces = solution.forces(np.linspace(0, solution.problem.duration, 301))
    return float(forces[:, :, 2].sum(axis=1).max())


def _rounded(v: ArrayLike, digits: int = 3) -> list:
    return (np.round(np.asarray(v, dtype=float), digits) + 0.0).tolist()   # + 0.0: no '-0.0'


def plan_figures(plan: FlightPlan, robot: RobotModel, spec: FlightSpec, mass: float) -> dict:
    """What the plan asks for and what the legs can give, as a dict of plain numbers."""
    ya, yb = plan.ya, plan.yb
    omega_a = angular_velocity(ya, mass)
    capacity = leg_capacity(robot, spec.start_pose)
    legs_force = sum(c['max_vertical_force_N'] for c in capacity.values())
    legs_speed = min(c['max_extension_speed_m_s'] for c in capacity.values())
    peak_takeoff, peak_landing = _peak_vertical(plan.takeoff), _peak_vertical(plan.landing)
    return {
        'takeoff': {'com_velocity_m_s': _rounded(ya[LINEAR] / mass, 3),
                    'linear_momentum_kg_m_s': _rounded(ya[LINEAR], 3),
                    'angular_momentum_kg_m2_s': _rounded(ya[ANGULAR], 4),
                    'angular_velocity_rad_s': _rounded(omega_a, 3),
                    'excursion_rad': _rounded(ya[EXCURSION], 3),
                    'com_m': _rounded(ya[COM], 3)},
        'flight': {'turned_rad': _rounded(plan.flight.excursion_turned, 3),
                   'apex_com_height_m': float(plan.flight.states[:, 2].max())},
        'touchdown': {'com_velocity_m_s': _rounded(yb[LINEAR] / mass, 3),
                      'excursion_rad': _rounded(yb[EXCURSION], 3)},
        'asks': {'peak_takeoff_vertical_grf_N': peak_takeoff,
                 'peak_takeoff_vertical_grf_mg': peak_takeoff / (mass * G),
                 'peak_landing_vertical_grf_N': peak_landing,
                 'takeoff_vertical_speed_m_s': float(ya[LINEAR][2] / mass)},
        'can_give': {'legs_vertical_force_N': legs_force,
                     'legs_vertical_force_mg': legs_force / (mass * G),
                     'force_limited_by': sorted({c['force_limited_by']
                                                 for c in capacity.values()}),
                     'leg_extension_speed_m_s': legs_speed,
                     'at_pose': spec.start_pose},
        'ratios': {'grf_asked_over_available': peak_takeoff / legs_force,
                   'speed_asked_over_available': float(ya[LINEAR][2] / mass) / legs_speed},
        'solves': {name: getattr(plan, name).summary() for name in ('takeoff', 'landing')},
    }


def landing_foot_targets(robot: RobotModel, spec: FlightSpec) -> dict[str, np.ndarray]:
    """Eq. 11's touch-down targets zhat_k of the feet: {side: (p [m], phi [rad]), shape (6,)}.

    Each foot's sole (the bottom face of its box, centre) where the end pose puts it on the
    landing support of `spec` (a :class:`~.flight_spec.FlightSpec`), projected flat onto the
    ground by :func:`~.end_effector.flat_on_ground` (z = 0, roll and pitch removed). World frame,
    the take-off support centre at the origin, as the plan.
    """
    q = robot.standing_configuration(spec.end_pose)
    feet = feet_geometry(robot, q)
    centre = support_centre(feet)
    landing = np.asarray(spec.reference['landing_support'], dtype=float)
    targets = {}
    for side, c, placement in feet:
        sole = placement.translation - placement.rotation[:, 2] * c.size[2]
        pose = np.concatenate([landing + sole - centre, so3.log(placement.rotation)])
        targets[side] = flat_on_ground(pose)
    return targets
