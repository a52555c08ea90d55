# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Unit conversions between the servo's counts and SI joint quantities.

Joint angle q [rad] = direction * (ticks - 2048) * 2π/4096 + offset; joint velocity [rad/s] =
direction * counts * 0.229 rev/min; joint torque [N·m] = direction * counts * current_unit [A] *
torque_constant [N·m/A]. `direction` is +1 or -1 and `offset` the joint angle at the servo's
centre (config/servos.yaml).

Position-loop gains (current-based position mode) follow the loop law of our emulator
(:meth:`rotation_control.servo.emulator.ServoBus.position_loop`): current [counts] =
P/128 * e [ticks] + D/16 * de/dt [ticks/ms], e = Goal Position - Present Position. A joint
stiffness kp [N·m/rad] and damping kd [N·m·s/rad] map to the registers Position P Gain(84) and
Position D Gain(80) through it. ROBOTIS gives the registers' scale (KPP = P/128, KPD = D/16) but
not the loop's physical units; on a real servo these conversions want a calibration (a step
response per model) before the gains are trusted.
"""
import math

from rotation_control.servo.control_table import CENTER_TICKS, TICKS_PER_REV, VELOCITY_UNIT

GAIN_MAX = 16383             # largest value of the Position P/D Gain registers
P_GAIN_SCALE = 128.0         # KPP = Position P Gain / 128
D_GAIN_SCALE = 16.0          # KPD = Position D Gain / 16
LOOP_TIME_UNIT = 1e-3        # s: the D term's error rate is in ticks per ms

RAD_PER_TICK = 2.0 * math.pi / TICKS_PER_REV
RAD_S_PER_VELOCITY_UNIT = VELOCITY_UNIT * 2.0 * math.pi / 60.0


def ticks_to_rad(ticks, direction=1, offset=0.0):
    """Joint angle [rad] of a Present Position in ticks."""
    return direction * (ticks - CENTER_TICKS) * RAD_PER_TICK + offset


def rad_to_ticks(q, direction=1, offset=0.0):
    """Goal Position [ticks, rounded] for joint angle `q` [rad]."""
    return int(round(direction * (q - offset) / RAD_PER_TICK)) + CENTER_TICKS


def velocity_to_rad_s(counts, direction=1):
    """Joint velocity [rad/s] of a Present Velocity in 0.229 rev/min counts."""
    return direction * counts * RAD_S_PER_VELOCITY_UNIT


def rad_s_to_velocity(v, direction=1):
    """Velocity counts [0.229 rev/min, rounded] for joint velocity `v` [rad/s]."""
    return int(round(direction * v / RAD_S_PER_VELOCITY_UNIT))


def current_to_amps(counts, model):
    """Motor current [A] of Present/Goal Current counts."""
    return counts * model.current_unit


def amps_to_current(amps, model):
    """Current counts [rounded] for `amps` [A]."""
    return int(round(amps / model.current_unit))


def current_to_torque(counts, model, direction=1):
    """Joint torque [N·m] produced by a current in counts."""
    return direction * current_to_amps(counts, model) * model.torque_constant


def torque_to_current(tau, model, direction=1):
    """Goal Current counts [rounded] that produce joint torque `tau` [N·m]."""
    return amps_to_current(direction * tau / model.torque_constant, model)


def _torque_per_count(model):
    """Joint torque of one current count [N·m]."""
    return model.current_unit * model.torque_constant


def stiffness_to_p_gain(kp, model):
    """Position P Gain(84) [rounded] for a joint stiffness `kp` [N·m/rad]."""
    return int(round(P_GAIN_SCALE * kp * RAD_PER_TICK / _torque_per_count(model)))


def p_gain_to_stiffness(gain, model):
    """Joint stiffness [N·m/rad] of a Position P Gain(84) value."""
    return gain / P_GAIN_SCALE * _torque_per_count(model) / RAD_PER_TICK


def damping_to_d_gain(kd, model):
    """Position D Gain(80) [rounded] for a joint damping `kd` [N·m·s/rad]."""
    per_count = LOOP_TIME_UNIT * _torque_per_count(model)
    return int(round(D_GAIN_SCALE * kd * RAD_PER_TICK / per_count))


def d_gain_to_damping(gain, model):
    """Joint damping [N·m·s/rad] of a Position D Gain(80) value."""
    return gain / D_GAIN_SCALE * LOOP_TIME_UNIT * _torque_per_count(model) / RAD_PER_TICK
