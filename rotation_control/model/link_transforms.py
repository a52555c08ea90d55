# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every URDF link's pose from its parent link, for ``/tf`` (what robot_state_publisher does).

For each joint of the URDF (revolute, prismatic, fixed, ...), the transform parent link -> child
link at configuration q, computed with pinocchio's forward kinematics of the body frames. With the
floating base's odom -> root link, the transforms let RViz and Foxglove place every link of
``/robot_description``.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET

from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from rotation_control.errors import ConfigError

if TYPE_CHECKING:
    from rotation_control.model import RobotModel


class LinkTransforms:
    """Parent -> child link transforms of `robot`'s URDF joints.

    Args:
        robot: a :class:`rotation_control.model.RobotModel` (its URDF text and pinocchio model).
    """

    def __init__(self, robot: RobotModel) -> None:
        self.robot = robot
        self.model = robot.model
        self.data = self.model.createData()   # its own: never disturbs robot.data
        try:
            root = ET.fromstring(robot.urdf_text)
        except ET.ParseError as exc:
            raise ConfigError(f'{robot.urdf_path}: not valid URDF XML ({exc})') from exc
        self.pairs: list[tuple[str, str]] = []       # (parent link, child link), in URDF order
        self._frames: list[tuple[int, int]] = []     # (parent frame id, child frame id)
        for joint in root.iter('joint'):
            parent, child = joint.find('parent'), joint.find('child')
            if parent is None or child is None:
                raise ConfigError(f"{robot.urdf_path}: joint '{joint.get('name')}' needs a "
                                  f"<parent link=...> and a <child link=...>")
            names = parent.get('link', ''), child.get('link', '')
            self.pairs.append(names)
            self._frames.append((self._body_frame(names[0]), self._body_frame(names[1])))

    def _body_frame(self, link: str) -> int:
        if not self.model.existBodyName(link):
            raise ConfigError(f"{self.robot.urdf_path}: link '{link}' is not a body of the model")
        return self.model.getBodyId(link)

    def __call__(self, q: ArrayLike) -> list[tuple[str, str, np.ndarray, np.ndarray]]:
        """[(parent, child, translation (3,) [m], quaternion (x, y, z, w))] at configuration q."""
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
        oMf = self.data.oMf
        out: list[tuple[str, str, np.ndarray, np.ndarray]] = []
        for (parent, child), (i, j) in zip(self.pairs, self._frames):
            placement = oMf[i].actInv(oMf[j])
            out.append((parent, child, placement.translation.copy(),
                        pin.Quaternion(placement.rotation).coeffs().copy()))
        return out
