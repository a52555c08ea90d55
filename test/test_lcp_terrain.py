# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every terrain scene builds and steps in both backends; MuJoCo gets the same items."""
import numpy as np
import pytest

from rotation_control.errors import ConfigError
from rotation_control.sim import terrain as terrains
from rotation_control.sim.lcp.lcp_backend import LcpBackend
from rotation_control.sim.mujoco_backend import MujocoBackend
from rotation_control.sim.mujoco_scene import build_spec

SCENES = [terrains.flat(), terrains.slope(0.15), terrains.platform(0.1),
          terrains.steps([0.05, 0.1]),
          terrains.bumpy()]


@pytest.mark.parametrize('scene', SCENES, ids=[s.name for s in SCENES])
def test_scene_builds_and_steps_100_times_in_both_backends(robot, scene):
    """The collapsing humanoid stays finite and < 5 mm deep in the LCP simulator."""
    q = robot.standing_configuration('crouch', 0.15)
    mujoco = MujocoBackend(robot, spec=build_spec(robot, 1 / 540, terrain=scene))
    lcp = LcpBackend(robot, terrain=scene)
    for backend in (lcp, mujoco):
        backend.reset(q)
        for _ in range(100):
            backend.step(np.zeros(robot.na))
        assert np.all(np.isfinite(backend.state().q))
    assert lcp.penetration() < 5e-3
    n_geoms = sum(mujoco.model.geom(i).name.startswith('terrain_')
                  for i in range(mujoco.model.ngeom))
    assert n_geoms == len(scene.items)


def test_heightfield_height_is_bilinear():
    """Heights between grid points interpolate bilinearly; outside the grid they are zero."""
    field = terrains.Heightfield(center=[0, 0], half_size=[1, 1], heights=[[0.0, 0.1], [0.2, 0.3]])
    assert np.isclose(field.height_at(0, 0), 0.15)
    assert np.isclose(field.height_at(1, -1), 0.1)
    assert field.height_at(2, 0) == 0.0


def test_bad_terrain_items_are_rejected():
    """Shapes are checked at construction with messages naming the problem."""
    with pytest.raises(ConfigError, match='half extents'):
        terrains.Box(center=[0, 0, 0], half_extents=[0.1, -0.1, 0.1])
    with pytest.raises(ConfigError, match='normal'):
        terrains.Plane(normal=[0, 0, 0])
    with pytest.raises(ConfigError, match='Plane, Box or Heightfield'):
        terrains.Terrain(('ground',))
