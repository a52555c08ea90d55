# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The RC-1 humanoid URDF: structure, mass properties, limits from datasheets, contact coverage."""
import mujoco
import numpy as np
import pinocchio as pin
import pytest
import yaml

from rotation_control.config_files import load_yaml
from rotation_control.sim.mujoco_scene import build_spec

REQUIRED_JOINTS = ['neck_yaw', 'neck_pitch', 'waist_pitch'] + [
    f'{s}_{j}' for s in 'lr' for j in ('shoulder_pitch', 'shoulder_roll', 'elbow', 'hip_yaw',
                                       'hip_roll', 'hip_pitch', 'knee', 'ankle_pitch', 'ankle_roll')]
# Body part -> collision names that must cover it (the candidate contact points of the paper).
COVERAGE = {
    'head': ['head'], 'back': ['back_upper', 'back_lower'], 'chest': ['chest'],
    'shoulders': ['l_shoulder', 'r_shoulder'], 'pelvis': ['pelvis'],
    'upper arms': ['l_upper_arm', 'r_upper_arm'], 'lower arms': ['l_lower_arm', 'r_lower_arm'],
    'hands': ['l_hand', 'r_hand'], 'thighs': ['l_thigh', 'r_thigh'], 'knees': ['l_knee', 'r_knee'],
    'shins': ['l_shin', 'r_shin'], 'feet': ['l_foot', 'r_foot'],
}


def test_joints_are_the_required_revolute_set(robot):
    """At least 20 revolute joints: 2 neck, 3 per arm, 6 per leg, a waist pitch."""
    assert robot.na >= 20
    assert set(REQUIRED_JOINTS) <= set(robot.joint_names)
    for name in robot.joint_names:
        joint = robot.model.joints[robot.model.getJointId(name)]
        assert joint.shortname().startswith('JointModelR'), name


def test_size_and_mass_are_op3_scale(robot):
    """0.5-0.6 m tall standing and 3-4 kg."""
    straight = robot.configuration(np.zeros(robot.na))
    straight[2] -= robot.lowest_point(straight)[2]
    pin.forwardKinematics(robot.model, robot.data, straight)
    height = max(c.lowest_point(robot.data.oMi[c.joint_id], up=-np.array([0, 0, 1.0]))[2]
                 for c in robot.contacts)
    assert 0.5 <= height <= 0.6, height
    assert 3.0 <= robot.mass <= 4.0


def test_inertias_are_physical(robot):
    """Every link: positive mass, positive-definite inertia, triangle inequality of its moments."""
    for name, inertia in zip(robot.model.names[1:], robot.model.inertias[1:]):
        assert inertia.mass > 0, name
        moments = np.linalg.eigvalsh(inertia.inertia)
        assert moments.min() > 0, name
        a, b, c = sorted(moments)
        assert a + b >= c * (1 - 1e-9), (name, moments)


def test_limits_come_from_the_named_servo_datasheets(robot):
    """Effort and velocity limits equal each joint's Dynamixel model at 12 V; ranges are sane."""
    servos, _ = load_yaml('servos.yaml')
    models, _ = load_yaml('dynamixel_models.yaml')
    assert set(servos['joints']) == set(robot.joint_names)
    for i, name in enumerate(robot.joint_names):
        model = models[servos['joints'][name]['model']]
        assert robot.effort_limit[i] == pytest.approx(model['stall_torque'])
        assert robot.velocity_limit[i] == pytest.approx(model['no_load_speed'])
        assert robot.lower[i] <= 0.0 <= robot.upper[i], name  # the zero pose is reachable
        assert robot.upper[i] - robot.lower[i] <= 2 * np.pi


def test_servo_config_is_consistent():
    """Unique bus IDs, known models, directions of +-1, finite offsets."""
    servos, _ = load_yaml('servos.yaml')
    models, _ = load_yaml('dynamixel_models.yaml')
    ids = [entry['id'] for entry in servos['joints'].values()]
    assert len(ids) == len(set(ids))
    assert all(0 <= i <= 252 for i in ids)
    for entry in servos['joints'].values():
        assert entry['model'] in models
        assert entry['direction'] in (-1, 1)
        assert np.isfinite(entry['offset'])


def test_collision_primitives_cover_every_body_part(robot):
    """Head, back, chest, shoulders, pelvis, arms, hands, thighs, knees, shins, feet all have a primitive."""
    names = set(robot.contact_names)
    for part, required in COVERAGE.items():
        assert set(required) <= names, part
    assert {c.kind for c in robot.contacts} <= {'sphere', 'box'}
    assert [c.name for c in robot.contacts if c.is_head] == ['head']


def test_urdf_loads_in_mujoco_with_the_same_mass_and_limits(robot):
    """MuJoCo's import of the same URDF: same mass, joint ranges, one motor per joint."""
    model = build_spec(robot).compile()
    assert model.body_mass.sum() == pytest.approx(robot.mass)
    assert model.nu == robot.na
    for i, name in enumerate(robot.joint_names):
        j = model.joint(name)
        assert j.range == pytest.approx([robot.lower[i], robot.upper[i]])
        act = model.actuator(name)
        limit = robot.actuators.command_limit[i]   # Goal Current within the Current Limit
        assert act.ctrlrange == pytest.approx([-limit, limit])
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, 'head') >= 0


def test_urdf_is_valid_xml_with_named_collisions():
    """Every <collision> has a unique name (the robot config refers to them)."""
    import xml.etree.ElementTree as ET
    from rotation_control.resources import urdf_path
    root = ET.parse(urdf_path('humanoid.urdf')).getroot()
    names = [c.get('name') for c in root.iter('collision')]
    assert all(names) and len(names) == len(set(names))
    yaml.safe_dump(names)
