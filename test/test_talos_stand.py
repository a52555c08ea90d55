# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""TALOS from the example-robot-data wheel stands under the whole-body QP at 60 Hz in both simulators.

It stands in MuJoCo and in the LCP simulator: its URDF unedited (package:// meshes, every
collision a mesh or a cylinder), config/robots/talos.yaml written for it, config/wbc.yaml and
config/behaviors.yaml as for RC-1.

The thresholds are HC-1's stand test's, fractions of the robot's height and weight.
"""
import numpy as np
import pinocchio as pin
import pytest

from rotation_control.behaviors import make_behavior
from rotation_control.model import RobotModel
from rotation_control.behavior_runner import Runner
from rotation_control.sim import make_backend
from support.standing import stand_and_check


@pytest.fixture(scope='module')
def talos():
    return RobotModel.load('talos')


def test_talos_loads_unedited(talos):
    """The wheel's URDF as it is: 32 joints, about 90 kg, every collision a candidate.

    The candidates are mesh hulls and cylinders; the standing pose puts the base where
    talos.srdf's half_sitting does (1.019 m, from the mesh soles' support points).
    """
    assert talos.na == 32
    assert 80.0 < talos.mass < 100.0
    kinds = {c.kind for c in talos.contacts}
    assert {'mesh', 'cylinder'} <= kinds
    assert len(talos.contacts) == len(talos.collision_names)
    q = talos.standing_configuration()
    assert q[2] == pytest.approx(1.01927, abs=0.005)


def base_tilt(q):
    """Angle [rad] between the base's z axis and the world's vertical."""
    rotation = pin.Quaternion(q[6], q[3], q[4], q[5]).toRotationMatrix()
    return float(np.arccos(np.clip(rotation[2, 2], -1.0, 1.0)))


@pytest.mark.slow
@pytest.mark.parametrize('sim', ['mujoco', 'lcp'])
def test_talos_stands_20_s_at_60_hz(talos, sim):
    """20 s of QP standing at 60 Hz without a QP failure, on the feet.

    Only the feet touch and both stay in the control, the CM within 3 % of its height and 2 % of
    the robot's height horizontally, still at the end, the feet carrying the weight. The base
    leans back to a steady tilt (docs/bring_your_own_humanoid.md: the pose tracker's offset at
    config/wbc.yaml's gains), bounded here at 0.25 rad.
    """
    log = stand_and_check(talos, sim, talos.foot_contacts)
    assert max(base_tilt(q) for q in log['q']) < 0.25
    # no joint pinned at its effort limit, no tick-to-tick chatter (a pose-damping loop that
    # overshoots every tick alternates the rate's sign: the torso yaw at kd = 20/s reached
    # +-78 N·m and 4 rad/s per tick; config/robots/talos.yaml)
    assert (np.abs(log['tau']).max(axis=0) < 0.9 * talos.effort_limit).all()
    assert np.abs(np.diff(log['v'][-300:, 6:], axis=0)).mean(axis=0).max() < 0.2


def test_talos_at_the_global_pose_damping_chatters_in_the_lcp(talos):
    """Negative control for talos.yaml's torso-yaw pose damping.

    With config/wbc.yaml's kd = 20/s on every joint, kd h diag(M) (M^-1)_ii = 2.5 > 2 on the torso
    yaw, and within 3 s of the LCP stand that joint alternates between its effort limits.
    """
    from rotation_control.control.wbc_controller import WholeBodyController, load_config
    behavior = make_behavior('stand', talos, dt=1 / 60, sim='lcp')
    section = dict(behavior.config.get('controller') or {})
    section['pose'] = {'kd': 20.0}
    behavior.controller = WholeBodyController(talos, load_config(section, robot=talos), 1 / 60)
    log = Runner(talos, make_backend('lcp', talos, control_dt=1 / 60), behavior).run(3.0)
    k = talos.joint_index('torso_1_joint')
    tau = log['tau'][-60:, k]
    assert np.abs(tau).min() > 0.9 * talos.effort_limit[k]
    assert (np.sign(tau[1:]) != np.sign(tau[:-1])).all()
