# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Single free bodies as robot models, for checks against analytic solutions and benchmarks.

:func:`box_robot` writes a one-link URDF (a solid box on a free flyer, no joints) and loads it
as a :class:`rotation_control.model.RobotModel`, so both backends simulate it unchanged.
"""
from __future__ import annotations

import tempfile
from collections.abc import Iterable
from pathlib import Path

from rotation_control.model import RobotModel

_URDF = """<?xml version="1.0"?>
<robot name="box">
  <link name="box">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="{mass}"/>
      <inertia ixx="{ixx}" iyy="{iyy}" izz="{izz}" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision name="box">
      <origin xyz="0 0 0"/>
      <geometry><box size="{sx} {sy} {sz}"/></geometry>
    </collision>
  </link>
</robot>
"""


def box_robot(size: Iterable[float] = (0.1, 0.1, 0.1), mass: float = 1.0, friction: float = 0.5,
              folder: str | Path | None = None) -> RobotModel:
    """A solid box of full `size` [m] and `mass` [kg] as a RobotModel with Coulomb `friction`.

    The URDF goes to `folder` (a fresh temporary folder by default).
    """
    sx, sy, sz = (float(s) for s in size)
    inertia = dict(ixx=mass * (sy ** 2 + sz ** 2) / 12, iyy=mass * (sx ** 2 + sz ** 2) / 12,
                   izz=mass * (sx ** 2 + sy ** 2) / 12)
    folder = Path(folder or tempfile.mkdtemp(prefix='lcp_box_'))
    path = folder / 'box.urdf'
    path.write_text(_URDF.format(mass=mass, sx=sx, sy=sy, sz=sz, **inertia))
    config = {'urdf': str(path), 'root_link': 'box', 'friction': float(friction),
              'contacts': ['box'], 'feet': {'left': 'box', 'right': 'box'}, 'poses': {'stand': {}}}
    return RobotModel.from_config(config, config_file=f'<box_robot {sx}x{sy}x{sz}>')
