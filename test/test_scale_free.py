# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Scale-free settings: one config/wbc.yaml and config/behaviors.yaml for every robot.

Margins and thresholds are fractions of the robot's height and weight (RC-1 keeps its 5 mm, 1 N,
0.1 N·m, 14 N and 0.5 N·m); left/right joint pairs come from the model's structure, not names;
the global configs name no joint or contact of any robot; a robot config naming a joint its
URDF lacks is the one-paragraph error.
"""
import re
import subprocess
import sys

import numpy as np
import pytest
import yaml

from rotation_control.behaviors import make_behavior
from rotation_control.control.objectives.symmetry import mirror_pairs
from rotation_control.control.wbc_controller import WholeBodyController
from rotation_control.model import RobotModel
from rotation_control.resources import share_dir
from support.graph import next_domain, ros_env

ROBOTS = ('humanoid', 'hc1', 'talos')


@pytest.fixture(scope='module')
def robots():
    return {name: RobotModel.load(name) for name in ROBOTS}


def test_rc1_keeps_its_absolute_settings(robots):
    """RC-1 gets what the settings were before they were fractions."""
    rc1 = robots['humanoid']
    stand = WholeBodyController(rc1)
    assert stand.config['contact_margin'] == pytest.approx(0.005, rel=1e-12)
    assert stand.supervisor.force_threshold == pytest.approx(1.0, rel=1e-12)
    assert stand.supervisor.torque_threshold == pytest.approx(0.1, rel=1e-12)
    roll = make_behavior('forward_roll', rc1, sim='mujoco').controller
    assert roll.supervisor.force_threshold == pytest.approx(14.0, rel=1e-12)
    assert roll.supervisor.torque_threshold == pytest.approx(0.5, rel=1e-12)
    lcp = make_behavior('forward_roll', rc1, sim='lcp').controller
    assert lcp.config['contact_margin'] == pytest.approx(0.009, rel=1e-12)


def test_settings_scale_with_height_and_weight(robots):
    """Each robot's margin over its height and thresholds over m g (m g l) are RC-1's ratios."""
    ratios = set()
    for robot in robots.values():
        c = WholeBodyController(robot)
        weight = robot.mass * np.linalg.norm(robot.gravity)
        ratios.add((round(c.config['contact_margin'] / robot.height, 12),
                    round(c.supervisor.force_threshold / weight, 12),
                    round(c.supervisor.torque_threshold / (weight * robot.height), 12)))
    assert len(ratios) == 1


def test_acceleration_regularization_scales_as_the_zero_work_weight(robots):
    """w_a / Wv is RC-1's on every robot, and RC-1 keeps its 1e-6 exactly."""
    ratios = set()
    for name, robot in robots.items():
        objectives = {o.name: o for o in WholeBodyController(robot).objectives}
        w_a = objectives['regularization'].weights[0]
        if name == 'humanoid':
            assert w_a == 1e-6
        ratios.add(round(w_a / objectives['zero_work'].weight, 15))
    assert len(ratios) == 1


def test_the_safe_commands_damping_scales_with_the_body(robots):
    """fallback_damping (and safe_damping's default): RC-1's 0.5 N m s/rad, m sqrt(g l^3) alike."""
    from rotation_control.control.wbc_controller import robot_settings

    def fallback_damping(robot):
        return robot_settings(robot)['fallback_damping']
    from rotation_control.nodes.hardware_parameters import PARAMETERS
    assert fallback_damping(robots['humanoid']) == pytest.approx(0.5, rel=1e-12)
    assert WholeBodyController(robots['humanoid']).config['fallback_damping'] == pytest.approx(0.5)
    ratios = {round(fallback_damping(r) / (r.mass * np.sqrt(9.81 * r.height ** 3)), 12)
              for r in robots.values()}
    assert len(ratios) == 1
    assert fallback_damping(robots['hc1']) > 40 * fallback_damping(robots['humanoid'])
    assert PARAMETERS['safe_damping'][0] == -1.0   # the hardware interface's default: the robot's


def test_estimator_margins_are_fractions_of_the_height(robots):
    """The flat-foot estimator's support hysteresis: about RC-1's 2 mm, the same ratio everywhere."""
    from rotation_control.estimation.flat_foot_estimator import FlatFootEstimator
    assert FlatFootEstimator(robots['humanoid']).switch_margin == pytest.approx(0.002, rel=1e-12)
    ratios = {round(FlatFootEstimator(robots[n]).switch_margin / robots[n].height, 12)
              for n in ('humanoid', 'hc1')}   # (Talos's mesh soles: no flat-foot estimator)
    assert len(ratios) == 1


def test_touching_without_a_qp_is_the_robots_contact_margin(robots):
    """hold's touch height is each robot's contact margin: RC-1's 5 mm, the same height ratio."""
    from rotation_control.nodes.behavior_steps import BehaviorStep, touch_height
    assert touch_height(robots['humanoid']) == pytest.approx(0.005, rel=1e-12)
    ratios = {round(touch_height(r) / r.height, 12) for r in robots.values()}
    assert len(ratios) == 1
    hc1 = robots['hc1']
    step = BehaviorStep(make_behavior('hold', hc1))
    assert step.touch_height == pytest.approx(0.005 * hc1.height / robots['humanoid'].height)
    assert BehaviorStep(make_behavior('hold', hc1), touch=0.02).touch_height == 0.02


def test_a_scaled_setting_of_the_wrong_form_is_a_clear_error(robots):
    from rotation_control.control.wbc_controller import load_config
    from rotation_control.errors import ConfigError
    cfg = load_config({'contact_margin': {'metres': 0.01}})
    with pytest.raises(ConfigError, match='contact_margin: a scaled setting is one of'):
        WholeBodyController(robots['humanoid'], cfg)


def test_pairs_come_from_structure_not_names(robots, tmp_path):
    """RC-1 with every joint renamed to an opaque name pairs the same joints with the same signs.

    HC-1's pairs are its l_/r_ joints; TALOS's are its *_left_*/*_right_* joints.
    """
    rc1 = robots['humanoid']
    text = rc1.urdf_path.read_text()
    for k, name in enumerate(rc1.joint_names):
        text = re.sub(rf'(<joint\s+name=")({name})(")', rf'\g<1>j{k:02d}\3', text)
    urdf = tmp_path / 'opaque.urdf'
    urdf.write_text(text)
    opaque = RobotModel.from_config({'urdf': str(urdf), 'root_link': rc1.root_link, 'friction': 0.8,
                                     'feet': dict(rc1.feet)}, tmp_path / 'opaque.yaml')
    assert opaque.joint_names == tuple(f'j{k:02d}' for k in range(rc1.na))
    for a, b in zip(mirror_pairs(opaque), mirror_pairs(rc1)):
        np.testing.assert_array_equal(a, b)
    il, ir, _ = mirror_pairs(rc1)
    assert {rc1.joint_names[i] for i in il} == {n for n in rc1.joint_names if n.startswith('l_')}
    talos = robots['talos']
    il, ir, s = mirror_pairs(talos)
    names = talos.joint_names
    assert {names[i] for i in il} == {n for n in names if '_left' in n}
    assert all(names[j] == names[i].replace('_left', '_right') for i, j in zip(il, ir))
    assert set(np.abs(s)) == {1.0}


def test_global_configs_name_no_joint_or_contact(robots):
    """config/wbc.yaml and config/behaviors.yaml hold no joint, link or collision name of any robot.

    Per-robot settings live in the robot's config.
    """
    names = set()
    for robot in robots.values():
        names |= set(robot.joint_names) | {c.name for c in robot.contacts}
        names |= {c.link for c in robot.contacts}
    for file in ('wbc.yaml', 'behaviors.yaml'):
        data = yaml.safe_load((share_dir() / 'config' / file).read_text())
        words = set(re.findall(r'[A-Za-z_][A-Za-z0-9_]*', yaml.safe_dump(data)))
        assert not (words & names), (file, sorted(words & names))


def test_an_unknown_joint_in_a_robot_config_is_a_one_paragraph_error(tmp_path):
    """A robot's blend gains keyed by a joint its URDF lacks: exit 2 and a one-line error.

    One stderr line naming the joint and listing the robot's joints, no traceback.
    """
    config = yaml.safe_load((share_dir() / 'config' / 'humanoid.yaml').read_text())
    config['urdf'] = str(share_dir() / 'urdf' / 'humanoid.urdf')
    config['servos'] = str(share_dir() / 'config' / 'servos.yaml')
    config['behaviors']['forward_roll']['controller']['blend']['kp']['lumbar_pitch'] = 50.0
    path = tmp_path / 'rc1_with_hc1_gain.yaml'
    path.write_text(yaml.safe_dump(config))
    done = subprocess.run([sys.executable, '-m', 'rotation_control.cli', 'run', 'forward_roll',
                           '--robot', str(path), '--duration', '0.1'],
                          capture_output=True, text=True, timeout=180, env=ros_env(next_domain()),
                          cwd=tmp_path)
    assert done.returncode == 2, done.stderr
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and 'Traceback' not in done.stderr
    assert 'lumbar_pitch' in lines[0] and 'l_knee' in lines[0]
