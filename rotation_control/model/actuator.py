# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Actuator models: what torque a joint's actuator can give at a joint speed (the envelope).

Two models, chosen per joint by the robot config's ``actuators:`` section (see
:func:`build_actuators`):

:class:`DynamixelActuator` — a DC motor behind a gearbox, voltage-limited and current-limited
(the way BAM, Rhoban's "better actuator models" for Dynamixel servos, writes a servo: an
electrical model with torque constant, resistance and back-EMF at the output, plus friction).
With supply voltage V, winding resistance R, back-EMF constant k_e and torque constant k_t (all
at the joint, i.e. after the gear ratio), the current is i = (u - k_e w) / R for a drive voltage
u in [-V, V], and the Current Limit register bounds |i| <= I_lim, so the torque tau = k_t i at
joint speed w [rad/s] lies in

    [max(-tau_s - k w, -tau_I), min(tau_s - k w, tau_I)],   tau_s = k_t V / R,  tau_I = k_t I_lim,

with the slope k = k_t k_e / R = tau_s / w0 (w0 = V / k_e, the no-load speed): driving torque
falls linearly from the stall torque at w = 0 to zero at w0 (back-EMF); braking (torque against
the motion) grows with speed along the same line until the current limit caps it. The datasheet
fixes every constant (ROBOTIS e-Manual at 12 V, ``config/dynamixel_models.yaml``):

    k_t = tau_s / I_s            XM430-W350: 4.1 / 2.3 = 1.783 N m/A;  XM540-W270: 10.6/4.4 = 2.409
    R   = V / I_s                             12 / 2.3 = 5.22 ohm;                12 / 4.4 = 2.73
    k_e = V / w0                            12 / 4.817 = 2.491 V s/rad;       12 / 3.142 = 3.819
    I_lim = Current Limit(38) x current unit  1193 x 2.69 mA = 3.21 A;   2047 x 2.69 mA = 5.51 A
    tau_I = k_t I_lim                                        5.72 N m;                 13.26 N m

(k_t / k_e = 0.72 and 0.63 is the gearbox's efficiency: the datasheet's stall torque is measured
at the output, its no-load speed too). At another supply voltage V', tau_s and w0 scale by V'/V
(R, k_t, k_e are fixed), the slope k does not. The datasheet's no-load speed is the output's, with
the gearbox's friction acting: the joint's viscous damping d (``damping`` of the model, applied
by every plant as joint friction, "as now") is part of that line, so the motor's own line has
slope k_m = tau_s / w0 - d and the net output torque tau - d w reaches zero exactly at w0.
Reflected rotor inertia (``armature``) is unchanged.

:class:`IdealActuator` — the paper's simulated character: a torque source within +-effort, giving
no torque that would drive the joint beyond its velocity limit (at |w| >= v_max the torque in the
direction of motion is 0).

:class:`ActuatorSet` holds one model per joint as arrays, and is what plants and the controller
use: :meth:`ActuatorSet.bounds` (the envelope at a speed), :meth:`ActuatorSet.clip` (a command
through it), :meth:`ActuatorSet.linearized` (the clipped torque as tau0 - k w, for a semi-implicit
step). No joint names here: they come from the robot config.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from rotation_control.errors import ModelError

DEFAULT_SUPPLY_VOLTAGE = 12.0   # V, the datasheet's figures
DATASHEET_VOLTAGE = 12.0        # V at which config/dynamixel_models.yaml's figures hold
KINDS = ('dynamixel', 'ideal')


@dataclass(frozen=True)
class DynamixelActuator:
    """A Dynamixel servo at the joint: DC motor + gearbox, voltage- and current-limited.

    Attributes:
        stall_torque: tau_s at the supply voltage [N m].
        no_load_speed: w0 at the supply voltage [rad/s].
        current_limit_torque: tau_I = k_t I_lim [N m] (Current Limit register).
        damping: the joint's viscous friction d [N m s/rad] (part of the datasheet line).
        resolution: N m per count of Goal Current (commands are whole counts).
    """

    stall_torque: float
    no_load_speed: float
    current_limit_torque: float
    damping: float = 0.0
    resolution: float = 0.0
    kind = 'dynamixel'

    @classmethod
    def from_datasheet(cls, facts: dict, supply_voltage: float = DEFAULT_SUPPLY_VOLTAGE,
                       damping: float | None = None) -> DynamixelActuator:
        """Build from one entry of ``config/dynamixel_models.yaml`` and a supply voltage [V]."""
        for key in ('stall_torque', 'stall_current', 'no_load_speed', 'current_unit',
                    'current_limit'):
            if key not in facts:
                raise ModelError(f'Dynamixel model facts lack {key!r} (needed for the actuator '
                                 'model); have: ' + ', '.join(sorted(facts)))
        scale = float(supply_voltage) / DATASHEET_VOLTAGE
        kt = float(facts['stall_torque']) / float(facts['stall_current'])
        resolution = float(facts['current_unit']) * kt
        return cls(stall_torque=float(facts['stall_torque']) * scale,
                   no_load_speed=float(facts['no_load_speed']) * scale,
                   current_limit_torque=float(facts['current_limit']) * resolution,
                   damping=float(facts.get('damping', 0.0) if damping is None else damping),
                   resolution=resolution)

    @property
    def motor_slope(self) -> float:
        """k_m = tau_s / w0 - d [N m s/rad]: the motor's own back-EMF slope (>= 0)."""
        return max(self.stall_torque / self.no_load_speed - self.damping, 0.0)

    def bounds(self, omega: float) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) motor torque [N m] available at joint speed `omega` [rad/s]."""
        return _bounds(np.array([self.stall_torque]), np.array([self.motor_slope]),
                       np.array([self.current_limit_torque]), np.array([np.inf]),
                       np.atleast_1d(float(omega)))


@dataclass(frozen=True)
class IdealActuator:
    """A torque source within +-`effort` [N m] that stops driving at `velocity_limit` [rad/s]."""

    effort: float
    velocity_limit: float = np.inf
    kind = 'ideal'


def _bounds(peak: float | np.ndarray, slope: float | np.ndarray, cap: float | np.ndarray,
            vcut: float | np.ndarray, omega: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    upper = np.minimum(peak - slope * omega, cap)
    lower = np.maximum(-peak - slope * omega, -cap)
    upper = np.where(omega >= vcut, np.minimum(upper, 0.0), upper)
    lower = np.where(omega <= -vcut, np.maximum(lower, 0.0), lower)
    # beyond about 2.4 w0 even full reverse voltage would exceed the current limit: the servo
    # brakes with its current limit (the interval is one point)
    return np.minimum(lower, cap), np.maximum(upper, -cap)


class ActuatorSet:
    """One actuator per joint, as arrays over the joints (shape (na,)).

    Args:
        actuators: a sequence of :class:`DynamixelActuator` / :class:`IdealActuator`, joint order.
    """

    def __init__(self, actuators: Iterable[DynamixelActuator | IdealActuator]) -> None:
        # Any: read below by kind, through the `dyn` flags (no isinstance mypy could follow)
        self.actuators: tuple[Any, ...] = tuple(actuators)
        dyn = [isinstance(a, DynamixelActuator) for a in self.actuators]
        self.is_dynamixel = np.array(dyn, dtype=bool)
        self.kinds = tuple(a.kind for a in self.actuators)
        # upper = min(peak - slope w, cap), lower = max(-peak - slope w, -cap), no drive past vcut
        self.peak = np.array([a.stall_torque if d else a.effort
                              for a, d in zip(self.actuators, dyn)])
        self.slope = np.array([a.motor_slope if d else 0.0 for a, d in zip(self.actuators, dyn)])
        self.cap = np.array([a.current_limit_torque if d else a.effort
                             for a, d in zip(self.actuators, dyn)])
        self.vcut = np.array([np.inf if d else a.velocity_limit
                              for a, d in zip(self.actuators, dyn)])
        self.speed_limit = np.array([a.no_load_speed if d else a.velocity_limit
                                     for a, d in zip(self.actuators, dyn)])
        self.stall_torque = self.peak.copy()
        self.damping = np.array([a.damping if d else 0.0 for a, d in zip(self.actuators, dyn)])
        # the largest torque a command may ask for: Goal Current's range (the Current Limit) on a
        # Dynamixel, the effort on an ideal source
        self.command_limit = self.cap.copy()

    def __len__(self) -> int:
        return len(self.actuators)

    def bounds(self, omega: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Torque bounds the actuators give at joint speeds `omega` [rad/s].

        Returns (lower, upper) torque [N m] per joint, shape (na,) each; lower <= upper.
        """
        return _bounds(self.peak, self.slope, self.cap, self.vcut, np.asarray(omega, dtype=float))

    def clip(self, command: np.ndarray, omega: ArrayLike) -> np.ndarray:
        """The torque [N m] the actuators give for `command` [N m] at joint speeds `omega`."""
        lower, upper = self.bounds(omega)
        return np.minimum(np.maximum(command, lower), upper)

    def output_torque(self, tau: np.ndarray, omega: ArrayLike) -> np.ndarray:
        """Net output torque tau - d w [N m] (the motor's torque less the joint's friction).

        The quantity the datasheet's torque-speed line describes.
        """
        return tau - self.damping * np.asarray(omega, dtype=float)

    def linearized(self, command: np.ndarray, omega: ArrayLike,
                   omega_next: ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The clipped torque as tau0 - k w+ for a semi-implicit step.

        From the speed `omega` at its start (and, optionally, the end speed `omega_next` of a first
        solve): (tau0, k), shape (na,) each.

        Where the command lies within the envelope at both speeds, tau0 = command, k = 0; where a
        back-EMF line (driving or braking) cuts it at either, tau0 = +-tau_s and k = the line's
        slope, so a step that treats k like implicit joint damping gives the torque of the line
        at the step's end speed (a light joint that one step would carry past the no-load speed
        under a command inside the envelope at its start stays on the line instead, where the
        command drives it: of the sign of the line's cut); where the
        current limit or an ideal actuator's velocity cut binds, the bound itself with k = 0.
        """
        command = np.asarray(command, dtype=float)
        omega = np.asarray(omega, dtype=float)
        lower, upper = self.bounds(omega)
        tau0 = np.minimum(np.maximum(command, lower), upper)
        k = np.zeros_like(tau0)
        line_hi = self.peak - self.slope * omega
        line_lo = -self.peak - self.slope * omega
        cut_hi, cut_lo = command > upper, command < lower
        if omega_next is not None:
            line_hi_next = self.peak - self.slope * np.asarray(omega_next, dtype=float)
            line_lo_next = -self.peak - self.slope * np.asarray(omega_next, dtype=float)
            # only where the motor itself drives (a command of that sign): a joint carried by
            # gravity or its neighbours keeps the constant command (a line would drive it)
            cut_hi = cut_hi | ((command > 0) & (command > line_hi_next)
                               & (line_hi_next < self.cap) & (line_hi_next > -self.cap))
            cut_lo = cut_lo | ((command < 0) & (command < line_lo_next)
                               & (line_lo_next > -self.cap) & (line_lo_next < self.cap))
        # on a line where it is the bound at the start speed (not the current limit beyond it)
        on_hi = cut_hi & (line_hi <= self.cap) & (line_hi >= -self.cap) & (self.slope > 0)
        on_lo = cut_lo & (line_lo >= -self.cap) & (line_lo <= self.cap) & (self.slope > 0)
        tau0 = np.where(on_hi, self.peak, np.where(on_lo, -self.peak, tau0))
        k = np.where(on_hi | on_lo, self.slope, k)
        return tau0, k

    def describe(self, joint_names: Sequence[str]) -> dict[str, dict]:
        """{joint: plain figures of its actuator} for reports and docs."""
        out = {}
        for name, a, i in zip(joint_names, self.actuators, range(len(self))):
            out[name] = {'kind': a.kind, 'stall_torque_Nm': round(float(self.peak[i]), 4),
                         'speed_limit_rad_s': round(float(self.speed_limit[i]), 4),
                         'command_limit_Nm': round(float(self.command_limit[i]), 4)}
        return out


def build_actuators(config: Mapping[str, Any], joint_names: Sequence[str], effort: np.ndarray,
                    velocity_limit: np.ndarray, servo_facts: dict[str, dict], damping: np.ndarray,
                    where: str = '<config>') -> ActuatorSet:
    """The :class:`ActuatorSet` of a robot from its config's ``actuators:`` section.

    Schema (all optional)::

        actuators:
          supply_voltage: 12.0   # V, of every Dynamixel
          default: auto          # auto: dynamixel where the servo config names a model, else ideal
          joints: {JOINT: dynamixel | ideal}   # per-joint choice

    Args:
        config: the robot config mapping.
        joint_names: joint order, length na.
        effort, velocity_limit: URDF limits [N m], [rad/s], shape (na,).
        servo_facts: {joint: datasheet facts} of the joints a servo config names.
        damping: joint viscous friction [N m s/rad], shape (na,).
        where: the config file, for errors.
    """
    section = config.get('actuators') or {}
    if not isinstance(section, dict):
        raise ModelError(f'{where}: actuators must be a mapping (supply_voltage, default, joints)')
    unknown = sorted(set(section) - {'supply_voltage', 'default', 'joints'})
    if unknown:
        raise ModelError(f'{where}: actuators has unknown keys {unknown}; valid: supply_voltage, '
                         'default, joints')
    voltage = float(section.get('supply_voltage', DEFAULT_SUPPLY_VOLTAGE))
    if not voltage > 0:
        raise ModelError(f'{where}: actuators.supply_voltage must be > 0 V, got {voltage}')
    default = section.get('default', 'auto')
    if default not in KINDS + ('auto',):
        raise ModelError(f"{where}: actuators.default is '{default}'; valid choices: auto, "
                         + ', '.join(KINDS))
    choices = dict(section.get('joints') or {})
    for name, kind in choices.items():
        if name not in joint_names:
            raise ModelError(f"{where}: actuators.joints names joint '{name}', which is not "
                             f"in the URDF; joints: {', '.join(joint_names)}")
        if kind not in KINDS:
            raise ModelError(f"{where}: actuators.joints.{name} is '{kind}'; valid choices: "
                             + ', '.join(KINDS))
    out: list[DynamixelActuator | IdealActuator] = []
    for i, name in enumerate(joint_names):
        kind = choices.get(name, default)
        if kind == 'auto':
            kind = 'dynamixel' if name in servo_facts else 'ideal'
        if kind == 'dynamixel':
            if name not in servo_facts:
                raise ModelError(f"{where}: joint '{name}' is to be a dynamixel actuator but the "
                                 "servo config names no model for it; name one in the servo "
                                 "config, or choose ideal")
            out.append(DynamixelActuator.from_datasheet(servo_facts[name], voltage, damping[i]))
        else:
            vmax = float(velocity_limit[i]) if velocity_limit[i] > 0 else np.inf
            out.append(IdealActuator(effort=float(effort[i]), velocity_limit=vmax))
    return ActuatorSet(out)
