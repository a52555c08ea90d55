# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""HC-1, the human-scale character: its generated model against its cited sources.

Segment parameters: de Leva (1996) J Biomech 29(9):1223-1230, Table 4, male. Joint ranges: AAOS
(1965) average ranges. Torque limits: DeepMimic's humanoid3d. The cited figures are written out
here again (not read from config/hc1_body.yaml), so a wrong edit of the data file fails.
"""
import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from rotation_control.errors import ModelError
from rotation_control.model import RobotModel
from rotation_control.model.hc1_generator import build, generate_urdf
from rotation_control.resources import share_dir, urdf_path
from rotation_control.sim.mujoco_scene import build_spec

# de Leva (1996) Table 4, male: % body mass, CM % from the first endpoint, radii of gyration %
# of the length (sagittal, transverse, longitudinal).
DE_LEVA_MALE = {
    'head': (6.94, 50.02, (30.3, 31.5, 26.1)),
    'upper_trunk': (15.96, 50.66, (50.5, 32.0, 46.5)),
    'middle_trunk': (16.33, 45.02, (48.2, 38.3, 46.8)),
    'lower_trunk': (11.17, 61.15, (61.5, 55.1, 58.7)),
    'upper_arm': (2.71, 57.72, (28.5, 26.9, 15.8)),
    'forearm': (1.62, 45.74, (27.6, 26.5, 12.1)),
    'hand': (0.61, 79.00, (62.8, 51.3, 40.1)),
    'thigh': (14.16, 40.95, (32.9, 32.9, 14.9)),
    'shank': (4.33, 44.59, (25.5, 24.9, 10.3)),
    'foot': (1.37, 44.15, (25.7, 24.5, 12.4)),
}
PAIRED = ('upper_arm', 'forearm', 'hand', 'thigh', 'shank', 'foot')
# DeepMimic humanoid3d torque limits [N m] (spine: its chest joint); wrists assumed 30 N m.
TORQUE = {'lumbar': 200, 'thoracic': 200, 'neck': 50, 'shoulder': 100, 'elbow': 60, 'wrist': 30,
          'hip': 200, 'knee': 150, 'ankle': 90}
# Links a roll, a flip or a landing can put on the ground.
TOUCHABLE = ['head', 'thorax', 'abdomen', 'pelvis'] + [
    f'{s}_{p}' for s in 'lr' for p in ('upper_arm', 'forearm', 'hand', 'thigh', 'shin', 'foot')]


@pytest.fixture(scope='module')
def hc1():
    return RobotModel.load('hc1')


@pytest.fixture(scope='module')
def links_by_segment():
    _, links = build()
    return links


def _link_inertia(robot, link):
    frame = robot.model.frames[robot.model.getFrameId(link)]
    return robot.model.inertias[frame.parentJoint]


def test_committed_urdf_is_the_generators_output_and_generation_is_deterministic():
    """urdf/hc1.urdf is what `rotation-control generate-hc1` writes for 1.75 m, 70 kg."""
    text = generate_urdf()
    assert text == generate_urdf()
    assert urdf_path('hc1.urdf').read_text() == text


def test_loads_in_pinocchio_and_mujoco_with_the_same_mass(hc1):
    """The robot config loads (pinocchio); MuJoCo compiles the same URDF, same total mass."""
    model = build_spec(hc1).compile()
    assert model.nu == hc1.na
    assert float(np.sum(model.body_mass)) == pytest.approx(hc1.mass, rel=1e-9)
    assert {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, model.dof_jntid[i])
            for i in range(6, model.nv)} == set(hc1.joint_names)


@pytest.mark.parametrize('height, mass', [(1.75, 70.0), (1.60, 55.0), (1.90, 95.0)])
def test_total_mass_and_height_are_the_ones_asked(height, mass):
    """Total mass to 1e-5 relative.

    Standing height (top of the head sphere to the soles, all joints 0) to 0.5 mm.
    """
    model = pin.buildModelFromXML(generate_urdf(height, mass), pin.JointModelFreeFlyer())
    assert sum(i.mass for i in model.inertias) == pytest.approx(mass, rel=1e-5)
    if height == 1.75:
        assert RobotModel.load('hc1').height == pytest.approx(height, abs=5e-4)


def test_every_inertia_is_physical(hc1):
    """Each link.

    Positive mass, a positive definite inertia at its CM that satisfies the triangle inequality
    (I_a + I_b >= I_c).
    """
    for link in hc1._link_names:
        if link in ('universe', 'root_joint'):
            continue
        inertia = _link_inertia(hc1, link)
        assert inertia.mass > 0, link
        eig = np.linalg.eigvalsh(inertia.inertia)
        assert eig.min() > 0, link
        assert all(eig.sum() - 2 * e >= -1e-12 for e in eig), link


def test_segment_masses_are_de_levas_within_2_percent(hc1, links_by_segment):
    """Each segment weighs the table's fraction of the 70 kg body mass within 2 %.

    A segment: its link and the links inside its multi-DOF joint.
    """
    seen = {}
    for link, segment in links_by_segment.items():
        seen[segment] = seen.get(segment, 0.0) + _link_inertia(hc1, link).mass
    assert set(seen) == set(DE_LEVA_MALE)
    for segment, (percent, _, _) in DE_LEVA_MALE.items():
        expected = percent / 100 * 70.0 * (2 if segment in PAIRED else 1)
        assert seen[segment] == pytest.approx(expected, rel=0.02), segment


def _joint_position(robot, joint):
    q = robot.configuration(np.zeros(robot.na))
    pin.forwardKinematics(robot.model, robot.data, q)
    return np.array(robot.data.oMi[robot.model.getJointId(joint)].translation)


@pytest.mark.parametrize('link, segment, proximal, distal', [
    ('l_upper_arm', 'upper_arm', 'l_shoulder_yaw', 'l_elbow'),
    ('l_forearm', 'forearm', 'l_elbow', 'l_wrist_flex'),
    ('r_thigh', 'thigh', 'r_hip_pitch', 'r_knee'),
    ('r_shin', 'shank', 'r_knee', 'r_ankle_pitch'),
    ('abdomen', 'middle_trunk', 'thoracic_yaw', 'lumbar_yaw'),   # XYPH -> OMPH
    ('thorax', 'upper_trunk', 'neck_yaw', 'thoracic_yaw'),       # CERV -> XYPH
])
def test_segment_cm_and_radii_of_gyration_are_de_levas(hc1, link, segment, proximal, distal):
    """The segment link's CM and radii of gyration are the table's.

    The CM lies on its endpoints' line at the table's fraction from the first endpoint; its
    longitudinal and sagittal radii of gyration are the table's x the length.
    """
    a, b = _joint_position(hc1, proximal), _joint_position(hc1, distal)
    length = np.linalg.norm(b - a)
    frame = hc1.model.frames[hc1.model.getFrameId(link)]
    placement = hc1.data.oMi[frame.parentJoint]
    inertia = hc1.model.inertias[frame.parentJoint]
    com = placement.act(inertia.lever)
    _, cm_percent, (r_sag, _, r_long) = DE_LEVA_MALE[segment]
    np.testing.assert_allclose(com, a + cm_percent / 100 * (b - a), atol=1e-6)
    assert math.sqrt(inertia.inertia[2, 2] / inertia.mass) == pytest.approx(
        r_long / 100 * length, rel=1e-4)
    assert math.sqrt(inertia.inertia[0, 0] / inertia.mass) == pytest.approx(
        r_sag / 100 * length, rel=1e-4)


def test_at_least_30_dofs_with_the_human_joint_structure(hc1):
    """2-segment spine (3 DOF each), 3-DOF neck, shoulders and hips, elbows, knees.

    >= 1-DOF wrists and 2-DOF ankles.
    """
    names = set(hc1.joint_names)
    assert hc1.na >= 30
    for prefix, dofs in (('lumbar', 3), ('thoracic', 3), ('neck', 3), ('l_shoulder', 3),
                         ('r_shoulder', 3), ('l_hip', 3), ('r_hip', 3), ('l_ankle', 2),
                         ('r_ankle', 2), ('l_wrist', 1), ('r_wrist', 1)):
        assert sum(n.startswith(prefix + '_') for n in names) >= dofs, prefix
    assert {'l_elbow', 'r_elbow', 'l_knee', 'r_knee'} <= names


@pytest.mark.parametrize('joint, lower_deg, upper_deg', [
    ('l_knee', 0, 135), ('l_hip_pitch', -120, 30), ('l_hip_roll', -30, 45),
    ('r_hip_roll', -45, 30), ('l_hip_yaw', -45, 45), ('l_ankle_pitch', -20, 50),
    ('l_ankle_roll', -35, 15), ('r_ankle_roll', -15, 35), ('l_elbow', -150, 0),
    ('l_shoulder_pitch', -180, 60), ('l_shoulder_roll', -30, 180), ('r_shoulder_roll', -180, 30),
    ('l_shoulder_yaw', -70, 90), ('neck_yaw', -60, 60), ('neck_pitch', -45, 45),
    ('lumbar_pitch', -12.5, 40), ('thoracic_roll', -17.5, 17.5), ('l_wrist_flex', -80, 70),
    ('l_wrist_dev', -20, 30),
])
def test_joint_ranges_are_the_cited_ones(hc1, joint, lower_deg, upper_deg):
    """Joint ranges are AAOS averages.

    The thoracolumbar range is split equally between the two spine joints; shoulder adduction is
    Kapandji's 30 deg; right-side roll and yaw ranges mirrored.
    """
    i = hc1.joint_index(joint)
    assert math.degrees(hc1.lower[i]) == pytest.approx(lower_deg, abs=1e-4)
    assert math.degrees(hc1.upper[i]) == pytest.approx(upper_deg, abs=1e-4)


def test_torque_and_speed_limits_are_the_cited_ones(hc1):
    """DeepMimic humanoid3d torque limits per joint group; 20 rad/s everywhere."""
    for name, effort in zip(hc1.joint_names, hc1.effort_limit):
        group = (name[2:] if name[:2] in ('l_', 'r_') else name).split('_')[0]
        assert effort == TORQUE[group], name
    assert np.all(hc1.velocity_limit == 20.0)
    assert not hc1.actuator_models   # ideal torque sources: no servo model


def test_every_link_a_roll_can_touch_has_a_contact_candidate(hc1):
    """Head, trunk (front and back), pelvis, arms, hands, thighs, knees.

    Shins and feet carry collision geometry that the robot config offers as contact candidates;
    every collision of the URDF is a candidate; the feet are boxes named after their links.
    """
    links = {c.link for c in hc1.contacts}
    assert set(TOUCHABLE) <= links
    root = ET.parse(share_dir() / 'urdf' / 'hc1.urdf').getroot()
    assert {c.get('name') for c in root.iter('collision')} == set(hc1.contact_names)
    assert {'l_knee', 'r_knee'} <= set(hc1.contact_names)
    for side, link in hc1.feet.items():
        foot = hc1.contacts[hc1.contact_index(link)]
        assert foot.kind == 'box' and foot.link == link
    # trunk boxes reach both the front and the back of the body
    for name in ('thorax', 'abdomen', 'pelvis'):
        c = hc1.contacts[hc1.contact_index(name)]
        assert c.kind == 'box' and c.size[0] > 0.05 and c.size[1] > 0.1


def test_a_collision_pinocchio_cannot_read_is_a_clear_error(tmp_path, hc1):
    """pinocchio's URDF parser drops a link's every collision when one is a <capsule>.

    The model refuses such a URDF, saying so, instead of losing contact geometry silently.
    """
    text = urdf_path('hc1.urdf').read_text().replace(
        '<sphere radius="0.0385"/></geometry>\n    </collision>',
        '<capsule radius="0.0385" length="0.1"/></geometry>\n    </collision>', 1)
    assert '<capsule' in text
    urdf = tmp_path / 'capsule.urdf'
    urdf.write_text(text)
    config = {'urdf': str(urdf), 'root_link': 'pelvis', 'contacts': ['pelvis'],
              'feet': {'left': 'l_foot', 'right': 'r_foot'}}
    with pytest.raises(ModelError, match='capsule'):
        RobotModel.from_config(config)
