# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The QP's torque bounds: the actuators' torque-speed envelope at the present joint speed.

Section V's QP bounds tau by the effort limits; a servo gives less at speed (issue 16): its
driving torque falls along the back-EMF line tau_s - k w to zero at the no-load speed, and its
braking torque is capped by the Current Limit (:mod:`rotation_control.model.actuator`). The QP
therefore bounds tau at tick t by the envelope at the tick's joint speeds w = qd,

    max(lower(w), -tau_max) <= tau <= min(upper(w), tau_max),

intersected with the command range the driver accepts (tau_max, the URDF effort = the stall
torque; ``servo/config.py: JointServo.max_torque``). The joint speed after the step is bounded in
:func:`rotation_control.control.wbc_problem.joint_acceleration_bounds`. Beyond twice the no-load
speed (only after an impact drives a joint there) the envelope lies below -tau_max: the bound is
then tau = -tau_max, and the servo itself brakes harder.
"""
import numpy as np


def envelope_torque_bounds(robot, joint_speed):
    """(lower, upper) torque [N m] the QP may ask of each joint at `joint_speed` [rad/s], (na,)."""
    lower, upper = robot.actuators.bounds(joint_speed)
    effort = robot.effort_limit
    upper = np.minimum(np.maximum(upper, -effort), effort)
    lower = np.minimum(np.maximum(lower, -effort), upper)
    return lower, upper


def torque_bounds(ctx):
    """The torque bounds of the tick `ctx` (a ControlContext): the envelope at ``ctx.v[6:]``."""
    return envelope_torque_bounds(ctx.robot, ctx.v[6:])
