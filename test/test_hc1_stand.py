# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""HC-1 stands under the whole-body QP at 60 Hz, in MuJoCo and in the LCP simulator.

Thresholds are fractions of HC-1's size (height, weight), the same ones RC-1's stand test uses
in absolute terms at its scale.
"""
import pytest

from rotation_control.behaviors import make_behavior
from rotation_control.model import RobotModel
from rotation_control.behavior_runner import Runner
from rotation_control.sim import make_backend
from support.standing import stand_and_check


@pytest.fixture(scope='module')
def hc1():
    return RobotModel.load('hc1')


@pytest.mark.slow
@pytest.mark.parametrize('sim', ['mujoco', 'lcp'])
def test_hc1_stands_20_s_at_60_hz(hc1, sim):
    """20 s of QP standing at 60 Hz.

    No QP failure, the feet always in the control and the only parts touching, the CM at standing
    height within 3 % and within 2 % of the height of where it started horizontally, and still at
    the end (CM speed below 1 % of the height per s).
    """
    stand_and_check(hc1, sim, [hc1.contact_index(link) for link in hc1.feet.values()])


def test_hc1_stands_with_daqp_in_the_loop(hc1):
    """The same 20 s with DAQP as the controller's solver (it stays measured beside ProxSuite).

    With the acceleration regularization at a fixed 1e-6 (RC-1's) DAQP ran out of its 300
    active-set changes from the first tick on (26 of the first 240 ticks) and HC-1 fell; scaled
    as the zero-work weight (normalised_weight_a) it solves every tick.
    """
    stand_and_check(hc1, 'mujoco', [hc1.contact_index(link) for link in hc1.feet.values()],
                    solver='daqp')


def test_hc1_with_the_papers_pose_damping_falls(hc1):
    """Negative control for the gains in config/hc1.yaml.

    With config/wbc.yaml's pose gains (kp 100/s^2, kd 20/s) Eq. 6's diag(M) scaling overshoots on
    HC-1's trunk and hips at 60 Hz, and it is down (CM below 80 % of its start) within 3 s.
    """
    behavior = make_behavior('stand', hc1, dt=1 / 60, sim='mujoco')
    from rotation_control.control.wbc_controller import WholeBodyController, load_config
    cfg = load_config({'pose': {'kp': 100.0, 'kd': 20.0},
                       'linear_momentum': {'kp': [30.0] * 3, 'kd': [12.0] * 3},
                       'angular_momentum': {'kp': [30.0] * 3, 'kd': [12.0] * 3}}, robot=hc1)
    behavior.controller = WholeBodyController(hc1, cfg, 1 / 60)
    runner = Runner(hc1, make_backend('mujoco', hc1, control_dt=1 / 60), behavior)
    try:
        log = runner.run(3.0)
        fell = log['com'][:, 2].min() < 0.8 * log['com'][0, 2]
    except Exception:   # MuJoCo's instability check may end it first
        fell = True
    assert fell
