# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures: the real humanoid loaded once per module, environment defaults."""
import os

import pytest

os.environ.setdefault('MUJOCO_GL', 'egl')
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')


def pytest_sessionstart(session):
    """Compile (first run on a machine, about 20 s) or load the controller's numba kernels once.

    Before tests start processes that would otherwise each compile them at the same time.
    """
    from rotation_control.control.wbc_controller import WholeBodyController
    from rotation_control.model import RobotModel
    WholeBodyController(RobotModel.load())


@pytest.fixture(scope='module')
def robot():
    """The RC-1 humanoid of config/humanoid.yaml."""
    from rotation_control.model import RobotModel
    return RobotModel.load()


@pytest.fixture(scope='module')
def roll_qps(robot):
    """(problem, pass-2 solution, output) of every tick of 1.5 s of forward roll in MuJoCo."""
    from rotation_control.behavior_runner import Runner
    from rotation_control.behaviors import make_behavior
    from rotation_control.sim import make_backend
    behavior = make_behavior('forward_roll', robot)
    runner = Runner(robot, make_backend('mujoco', robot), behavior)
    runner.reset()
    qps = []
    for _ in range(90):
        runner.tick()
        out = behavior.last
        qps.append((out.problem, out.solutions[-1], out))
    return qps


TINY_URDF = """<?xml version="1.0"?>
<robot name="tiny">
  <link name="trunk">
    <inertial><origin xyz="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial>
    <collision name="trunk_box"><origin xyz="0 0 0"/><geometry><box size="0.2 0.3 0.4"/></geometry></collision>
  </link>
  <link name="leg">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
    <collision name="sole"><origin xyz="0 0 -0.2"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute"><parent link="trunk"/><child link="leg"/>
    <origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="3"/>
  </joint>
</robot>
"""  # noqa: E501 (URDF text)


@pytest.fixture
def tiny_robot_files(tmp_path):
    """A two-link robot with names unlike the humanoid's: (urdf path, config mapping)."""
    urdf = tmp_path / 'tiny.urdf'
    urdf.write_text(TINY_URDF)
    config = {'urdf': str(urdf), 'root_link': 'trunk', 'friction': 0.8,
              'contacts': ['trunk_box', 'sole'],
              'head_links': [], 'feet': {'only': 'leg'}, 'poses': {'bent': {'hinge': 0.3}}}
    return urdf, config
