# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""RobotModel: generic over URDFs, and clear errors for bad URDFs and configs."""
import numpy as np
import pytest

from rotation_control.errors import ConfigError, ModelError
from rotation_control.model import RobotModel


def test_any_floating_base_urdf_loads(tiny_robot_files):
    """A robot with none of the humanoid's names loads from its own config."""
    _, config = tiny_robot_files
    robot = RobotModel.from_config(config)
    assert robot.joint_names == ('hinge',)
    assert robot.contact_names == ('trunk_box', 'sole')
    assert robot.mass == pytest.approx(2.5)
    assert robot.pose('bent') == pytest.approx([0.3])
    q = robot.standing_configuration('bent')
    assert robot.lowest_point(q)[2] == pytest.approx(0.0, abs=1e-12)


def test_humanoid_conventions(robot):
    """Free-flyer first: nq = 7 + na, nv = 6 + na, quaternion (x, y, z, w) last-is-w."""
    assert robot.nq == 7 + robot.na and robot.nv == 6 + robot.na
    q = robot.standing_configuration()
    assert q[3:7] == pytest.approx([0, 0, 0, 1])
    assert robot.lowest_point(q)[2] == pytest.approx(0.0, abs=1e-12)
    assert np.all(robot.armature > 0)


@pytest.mark.parametrize('key, value, message', [
    ('feet', {'left': 'no_such_link'}, "feet.left names link 'no_such_link'"),
    ('head_links', ['nope'], "head_links names link 'nope'"),
    ('contacts', ['trunk_box', 'ghost'], "contacts names 'ghost'"),
    ('poses', {'p': {'elbow': 1.0}}, "names joint 'elbow'"),
])
def test_config_naming_missing_things_is_a_clear_error(tiny_robot_files, key, value, message):
    """The error names the bad entry and lists the valid choices."""
    _, config = tiny_robot_files
    config[key] = value
    with pytest.raises(ModelError, match=message) as info:
        RobotModel.from_config(config, 'tiny.yaml')
    assert 'tiny.yaml' in str(info.value)
    assert ('links:' in str(info.value) or 'collisions:' in str(info.value)
            or 'joints:' in str(info.value))


def test_without_contacts_every_collision_is_a_candidate(tiny_robot_files):
    """A robot config without `contacts`: every <collision> of the URDF is a candidate.

    With it, the unlisted ones still collide but are held out of control.
    """
    _, config = tiny_robot_files
    del config['contacts']
    robot = RobotModel.from_config(config, 'tiny.yaml')
    assert robot.contact_names == ('trunk_box', 'sole')
    assert not any(c.held_out for c in robot.contacts)
    config['contacts'] = ['leg']          # by link
    robot = RobotModel.from_config(config, 'tiny.yaml')
    assert robot.contact_names == ('trunk_box', 'sole')
    assert [c.held_out for c in robot.contacts] == [True, False]


def test_urdf_that_does_not_parse_names_the_file(tiny_robot_files):
    """Broken XML: the error names the URDF."""
    urdf, config = tiny_robot_files
    urdf.write_text('<robot name="x"><link name="a">')
    with pytest.raises(ModelError, match='tiny.urdf: the URDF does not parse'):
        RobotModel.from_config(config)


def test_missing_urdf_lists_the_available_ones(tiny_robot_files):
    """A URDF path that does not exist: the error lists urdf/ files."""
    _, config = tiny_robot_files
    config['urdf'] = 'missing.urdf'
    with pytest.raises(ConfigError, match='humanoid.urdf'):
        RobotModel.from_config(config)


def test_unknown_pose_lists_poses(robot):
    """Asking for a pose that is not in the config lists the poses."""
    with pytest.raises(ModelError, match='poses: stand, crouch'):
        robot.pose('cartwheel')


def test_link_transforms_place_every_link_where_mujoco_does(robot):
    """/tf's parent -> child transforms, chained from odom -> root link.

    Against MuJoCo's own body poses (its forward kinematics of the same URDF) at random
    configurations.
    """
    import mujoco
    import pinocchio as pin

    from rotation_control.model.link_transforms import LinkTransforms
    from rotation_control.sim import make_backend
    links = LinkTransforms(robot)
    children = [child for _, child in links.pairs]
    assert len(children) == robot.na and len(set(children)) == len(children)
    assert robot.root_link not in children
    backend = make_backend('mujoco', robot)
    rng = np.random.default_rng(5)
    compared = 0
    for _ in range(5):
        q = robot.standing_configuration('crouch', 0.3)
        q[7:] = rng.uniform(robot.lower, robot.upper)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
        backend.reset(q)
        world = {robot.root_link: pin.XYZQUATToSE3(q[:7])}
        for parent, child, xyz, xyzw in links(q):   # URDF order: parents come first
            world[child] = world[parent] * pin.XYZQUATToSE3(np.r_[xyz, xyzw])
        for name, pose in world.items():
            body = mujoco.mj_name2id(backend.model, mujoco.mjtObj.mjOBJ_BODY, name)
            if body < 0:
                continue   # a link MuJoCo merged into its parent
            np.testing.assert_allclose(pose.translation, backend.data.xpos[body], atol=1e-9)
            np.testing.assert_allclose(pose.rotation, backend.data.xmat[body].reshape(3, 3),
                                       atol=1e-9)
            compared += 1
    assert compared >= 5 * (robot.na + 1) - 5 * 2   # nearly every link is a MuJoCo body
