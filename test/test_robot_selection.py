# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Choosing a robot by name or path, and the per-robot settings of a robot config."""
import numpy as np
import pytest

from rotation_control.cli import main
from rotation_control.control.objectives.zero_work import zero_work_weight
from rotation_control.control.wbc_controller import load_config
from rotation_control.errors import ModelError
from rotation_control.model import RobotModel
from rotation_control.resources import robot_config_path, robot_names, share_dir


def test_robot_names_are_the_robot_configs():
    """`humanoid` (RC-1) and `hc1` (HC-1) are names.

    A name, a config file name and a path give the same file.
    """
    assert {'humanoid', 'hc1'} <= set(robot_names())
    assert 'wbc' not in robot_names() and 'hc1_body' not in robot_names()
    path = share_dir() / 'config' / 'hc1.yaml'
    assert robot_config_path('hc1') == path
    assert robot_config_path('hc1.yaml') == path
    assert robot_config_path(str(path)) == path


@pytest.mark.parametrize('argv', [['run', 'stand', '--duration', '0.1'], ['plan', 'back_flip'],
                                  ['bench', 'wbc', '--duration', '0.1']])
def test_an_unknown_robot_is_a_one_paragraph_error_before_any_work(argv, capsys):
    """Exit 2 and one line naming the bad robot and the valid names."""
    assert main(argv + ['--robot', 'no_such_robot']) == 2
    err = capsys.readouterr().err.strip()
    assert '\n' not in err
    assert "unknown robot 'no_such_robot'" in err and 'hc1' in err and 'humanoid' in err


def test_per_robot_controller_settings_and_size_normalised_zero_work_weight():
    """RC-1 keeps the paper's W_v = 1000 and its servo gains from its own config.

    HC-1 gets W_v scaled by (m l)^2 and its pose gains from a natural frequency and damping ratio.
    """
    rc1, hc1 = RobotModel.load('humanoid'), RobotModel.load('hc1')
    c1, c2 = load_config(robot=rc1), load_config(robot=hc1)
    assert zero_work_weight(rc1, c1['zero_work']) == pytest.approx(1000.0, rel=1e-12)
    ratio = zero_work_weight(hc1, c2['zero_work']) / zero_work_weight(rc1, c1['zero_work'])
    assert ratio == pytest.approx((hc1.mass * hc1.height / (rc1.mass * rc1.height)) ** 2)
    assert c1['servo_gains']['joints']['l_knee'] == {'kp': 60.0, 'kd': 0.8}
    assert c2['servo_gains'] == {'kp': 0.0, 'kd': 0.0}
    assert (c2['pose']['kp'], c2['pose']['kd']) == (25.0, 5.0)
    # a later layer's kp/kd replace an earlier natural frequency, and the other way round
    assert load_config({'pose': {'kd': 7.0}}, robot=hc1)['pose']['kd'] == 7.0
    assert load_config({'pose': {'natural_frequency': 2.0}})['pose'] == {
        'weight': 1.0, 'kp': 4.0, 'kd': 4.0}
    assert load_config({'zero_work': {'weight': 5.0}})['zero_work'] == {'weight': 5.0, 'hard': False}
    regularization = load_config({'regularization': {'weight_a': 5.0}})['regularization']
    assert regularization['weight_a'] == 5.0 and 'normalised_weight_a' not in regularization


def test_armature_and_damping_per_joint_from_the_robot_config(tiny_robot_files):
    """Exact names beat patterns, patterns beat `default`; both reach pinocchio's model.

    A pattern matching no joint is a clear error.
    """
    _, config = tiny_robot_files
    config['armature'] = {'default': 0.01, 'hin*': 0.02}
    config['damping'] = {'default': 0.3, 'h*': 0.4, 'hinge': 0.5}
    robot = RobotModel.from_config(config)
    assert robot.armature.tolist() == [0.02] and robot.damping.tolist() == [0.5]
    assert np.asarray(robot.model.armature)[6:].tolist() == [0.02]
    config['damping'] = {'knee*': 1.0}
    with pytest.raises(ModelError, match="damping names 'knee\\*', which matches no joint"):
        RobotModel.from_config(config)
