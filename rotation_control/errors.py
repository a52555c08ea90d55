# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Exceptions of rotation_control: one root, one small subclass per area.

Every message names the cause and, where there is a choice, the valid choices, so the CLI can
print it as one paragraph and exit with code 2.
"""
from typing import Any


class RotationControlError(Exception):
    """Root of every error this package raises on purpose."""


class ConfigError(RotationControlError):
    """A configuration file (YAML, URDF) is missing, malformed or names something that does not exist."""


class ModelError(ConfigError):
    """The robot model cannot be built from the URDF and its robot config."""


class SimulationError(RotationControlError):
    """A simulator reported a non-finite or unstable state, or was used out of order."""


class ControlError(RotationControlError):
    """The controller could not produce a command (e.g. the QP failed)."""


class ServoError(RotationControlError):
    """A Dynamixel bus, packet or servo fault."""


class PlanningError(RotationControlError):
    """The flight planner could not produce a plan.

    Attributes:
        solution: the infeasible TrajectorySolution, when a solver returned one (set by
            :func:`rotation_control.planner.takeoff.checked`; absent otherwise).
    """

    solution: Any


def unknown_choice(kind, name, choices, where=None):
    """Return a ConfigError for an unknown `name` of `kind`, listing the valid `choices`."""
    place = f' in {where}' if where else ''
    valid = ', '.join(sorted(str(c) for c in choices)) or '(none)'
    return ConfigError(f"unknown {kind} '{name}'{place}; valid choices: {valid}")
