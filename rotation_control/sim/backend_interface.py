# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The interface every simulated or real robot backend implements.

A backend is stepped at the control rate: ``step(tau)`` applies joint torques, held constant
(zero-order hold), for one control period ``control_dt`` and advances the state. States are in
pinocchio conventions (see :mod:`rotation_control.model.robot_model`).
"""
from __future__ import annotations

import abc
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from rotation_control.model import RobotModel

DEFAULT_CONTROL_RATE = 60.0  # [Hz], the paper's: where no argument or parameter sets one
DEFAULT_CONTROL_DT = 1.0 / DEFAULT_CONTROL_RATE  # [s]


def actuator_torque(robot: RobotModel, tau: np.ndarray) -> np.ndarray:
    """The torque command a simulated servo takes for `tau` [N m], shape (na,).

    As on the real bus in current mode, the command is an integer count of Goal Current: `tau` is
    rounded to the joint's ``robot.torque_resolution`` (one count, about 5-6 mN m on RC-1's servos;
    0 leaves it continuous) and clipped to the actuator's command range (Goal Current within the
    Current Limit register on a Dynamixel, the effort on an ideal actuator). Besides matching the
    hardware, the rounding makes a run reproducible: the QP's solution differs between processes
    in its last bits (ProxSuite's results depend on where its buffers sit in memory), far below
    one count. What the actuator then gives at a joint speed is :func:`actuator_output`.
    """
    counted = robot.torque_resolution > 0
    step = np.where(counted, robot.torque_resolution, 1.0)
    tau = np.where(counted, np.round(tau / step) * step, tau)
    command_limit = robot.actuators.command_limit
    limit = np.where(counted, np.floor(command_limit / step + 1e-9) * step, command_limit)
    return np.minimum(np.maximum(tau, -limit), limit)   # whole counts within the limit


def actuator_output(robot: RobotModel, command: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """The torque [N m] the joints' actuators give for `command` at joint speeds `omega` [rad/s].

    `command` as :func:`actuator_torque` makes it; the torque-speed envelope of model/actuator.py.
    """
    return robot.actuators.clip(command, omega)


@dataclass(frozen=True)
class SimState:
    """Robot state at time `t` [s]: q, shape (nq,), and v, shape (nv,), in pinocchio conventions."""

    t: float
    q: np.ndarray
    v: np.ndarray


@dataclass(frozen=True)
class ContactForces:
    """Force the environment applies to each candidate contact geometry.

    Attributes:
        names: contact geometry names, length K (the robot model's ``contact_names``).
        forces: world-frame forces [N], shape (K, 3); zero where a geometry does not touch.
    """

    names: tuple[str, ...]
    forces: np.ndarray

    @property
    def touching(self) -> np.ndarray:
        """Boolean mask, shape (K,), of geometries carrying a force."""
        return np.linalg.norm(self.forces, axis=1) > 0.0


class SimBackend(abc.ABC):
    """Reset to a state, apply joint torques for one control period, read state and contacts."""

    def __init__(self, robot: RobotModel, control_dt: float = DEFAULT_CONTROL_DT) -> None:
        self.robot = robot
        self.control_dt = float(control_dt)

    @abc.abstractmethod
    def reset(self, q: np.ndarray, v: np.ndarray | None = None, t: float = 0.0) -> None:
        """Set the state to (q, v) at time t; v defaults to zero."""

    @abc.abstractmethod
    def step(self, tau: np.ndarray) -> None:
        """Apply joint torques `tau` [N m], shape (na,), clipped to the effort limits, for one period."""

    @abc.abstractmethod
    def state(self) -> SimState:
        """Return the current :class:`SimState`."""

    @abc.abstractmethod
    def contact_forces(self) -> ContactForces:
        """Return the :class:`ContactForces` of the last step."""

    def apply_impulse(self, link: str, impulse: np.ndarray) -> None:
        """Apply a world-frame linear impulse [N s] at the CM of `link` (pushes); optional."""
        raise NotImplementedError(f'{type(self).__name__} does not support impulses')

    def close(self) -> None:
        """Release resources (renderers, ports)."""
