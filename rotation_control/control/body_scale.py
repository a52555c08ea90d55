# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Size- and weight-dependent settings as fractions of the robot's body (scale-free configs).

A global config (config/wbc.yaml, config/behaviors.yaml) serves a 4 kg and a 90 kg robot, so a
setting in metres or newtons is given there as a fraction of the robot it is used on:

    {height_fraction: f}          f l       [m]     l = RobotModel.height (standing size)
    {weight_fraction: f}          f m g     [N]     m = RobotModel.mass, g = |gravity|
    {weight_height_fraction: f}   f m g l   [N m]
    {body_damping_fraction: f}    f m sqrt(g l^3)   [N m s/rad]   (m l^2 times sqrt(g / l), the
                                                   rate of a pendulum of the body's size)

A plain number is the setting itself, in its unit: for a robot's own config (its ``controller:``
section) or a test's override, where one robot is meant. Not in the paper.
"""
import numpy as np

from rotation_control.errors import ConfigError

SCALES = {
    'height_fraction': ('m', lambda robot: robot.height),
    'weight_fraction': ('N', lambda robot: robot.mass * float(np.linalg.norm(robot.gravity))),
    'weight_height_fraction': ('N m', lambda robot: (robot.mass * float(np.linalg.norm(robot.gravity))
                                                     * robot.height)),
    'body_damping_fraction': ('N m s/rad', lambda robot: robot.mass * float(
        np.sqrt(np.linalg.norm(robot.gravity) * robot.height ** 3))),
}


def scaled(value, robot, where):
    """The setting `value` for `robot`: a number as it is, or ``{<scale>: f}`` times a scale.

    The scale is the robot's (module docstring). Raises ConfigError naming `where` and the valid
    forms.
    """
    if isinstance(value, dict):
        if len(value) != 1 or next(iter(value)) not in SCALES:
            raise ConfigError(f'{where}: a scaled setting is one of '
                              f"{', '.join('{' + k + ': f}' for k in SCALES)}, or a number; "
                              f'got {value!r}')
        (key, fraction), = value.items()
        out = float(fraction) * SCALES[key][1](robot)
    else:
        try:
            out = float(value)
        except (TypeError, ValueError):
            raise ConfigError(f'{where}: expected a number or {{height_fraction: f}}-style '
                              f'scaled setting, got {value!r}') from None
    if not np.isfinite(out) or out < 0:
        raise ConfigError(f'{where}: must be finite and non-negative, got {value!r}')
    return out
