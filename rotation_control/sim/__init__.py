# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Simulation backends behind one interface (:class:`rotation_control.sim.backend_interface.SimBackend`)."""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

from rotation_control.errors import unknown_choice

if TYPE_CHECKING:
    from rotation_control.model import RobotModel
    from rotation_control.sim.backend_interface import SimBackend

BACKENDS = {
    'mujoco': 'rotation_control.sim.mujoco_backend:MujocoBackend',
    'lcp': 'rotation_control.sim.lcp.lcp_backend:LcpBackend',
}


def backend_class(name: str) -> type[SimBackend]:
    """Return the backend class registered as `name`; unknown names list the valid ones."""
    if name not in BACKENDS:
        raise unknown_choice('simulator', name, BACKENDS)
    module_name, cls_name = BACKENDS[name].split(':')
    import importlib
    return getattr(importlib.import_module(module_name), cls_name)


def make_backend(name: str, robot: RobotModel, **kwargs: Any) -> SimBackend:
    """Instantiate the backend `name` for `robot`."""
    return backend_class(name)(robot, **kwargs)
