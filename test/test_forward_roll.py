# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Forward roll acceptance (issue 3, item 2; issue 4 under --sim lcp).

The real behavior, 10 s in MuJoCo and in our LCP simulator (and in MuJoCo with DAQP as the QP
solver), judged by roll_report.

From a crouch the humanoid rolls forward continuously: at least 3 full cycles (roll_report's
cycles: push-off of the feet to the next push-off), each advancing the whole-body excursion about
the lateral axis by 2 pi (+-15 %) and evenly paced (every cycle within +-15 % of the mean cycle
duration), out-of-plane excursion under 15 deg, no joint position limit exceeded (beyond
JOINT_TOLERANCE of MuJoCo's soft-constraint penetration) nor effort limit, and no head contact
carrying more than 10 % of body weight at any time.
"""
import numpy as np
import pytest

from rotation_control.behaviors import make_behavior
from rotation_control.control.qp_solver import make_solver
from rotation_control.roll_metrics import roll_checks, roll_report
from rotation_control.behavior_runner import Runner
from rotation_control.sim import make_backend

DURATION = 10.0          # s simulated, as `rotation-control run forward_roll --duration 10`
JOINT_TOLERANCE = 0.01   # rad: MuJoCo's soft joint limits let a joint sink this far past a limit
MIN_CYCLES = 3
PACE_TOLERANCE = 0.15    # each cycle's duration within +-15 % of the mean
ADVANCE_TOLERANCE = 0.15  # each cycle's excursion advance within +-15 % of 2 pi
MAX_OUT_OF_PLANE_DEG = 15.0
MAX_HEAD_LOAD = 0.10     # body weights

# Measured 2026-12-17 (docs/measurements/actuation.md): under the Dynamixel torque-speed envelope
# (issue 16) the roll as tuned before it makes one push-off and rotation over the hands, lands on
# its back and stays there.
UNDER_ENVELOPE = ('issue 17: under the servos\' torque-speed envelope the roll as tuned no longer '
                  'rolls: 0 cycles in both simulators (one push-off, at 1.47 s in MuJoCo and '
                  '1.75 s in the LCP simulator, a rotation over the hands, then it lands on the '
                  'pelvis/back at about 2.5 s and rests there; 4.13 and 4.18 rad of excursion '
                  'about y in 10 s); the QP holds the shoulders, elbows, knees, hip pitches and '
                  'waist at the envelope\'s edge in 16 % (MuJoCo) and 11 % (LCP) of the ticks, '
                  '82 % (MuJoCo) and all (LCP) within the first 3 s: push-off, rotation, landing')


@pytest.fixture(scope='module', params=['mujoco', 'lcp', 'mujoco+daqp'])
def roll(robot, request):
    """(run log, roll report) of the forward roll behavior of config/behaviors.yaml.

    In MuJoCo and in the LCP simulator (with the behavior's by_sim settings for it), and in MuJoCo
    with DAQP as the controller's QP solver (``solver: daqp``) instead of ProxSuite.
    """
    sim, _, solver = request.param.partition('+')
    behavior = make_behavior('forward_roll', robot, sim=sim)
    if solver:
        behavior.controller.solver = make_solver(solver)
    log = Runner(robot, make_backend(sim, robot), behavior).run(DURATION)
    report = roll_report(log, robot, joint_tolerance=JOINT_TOLERANCE)
    report['sim'] = sim
    # the checks `sweep` judges trials by, at this test's (looser) thresholds
    report['checks'] = roll_checks(log, robot, n_cycles=MIN_CYCLES,
                                   advance_tolerance=ADVANCE_TOLERANCE,
                                   max_out_of_plane_deg=MAX_OUT_OF_PLANE_DEG,
                                   max_head_load=MAX_HEAD_LOAD, joint_tolerance=JOINT_TOLERANCE)
    print(f'\nforward roll ({request.param}):', report)
    return log, report


@pytest.mark.xfail(strict=True, reason=UNDER_ENVELOPE)
def test_rolls_at_least_three_full_cycles(roll):
    _, report = roll
    assert report['checks']['cycles']['passed'], report
    assert report['revolutions'] >= MIN_CYCLES, report


@pytest.mark.xfail(strict=True, reason=UNDER_ENVELOPE)
def test_every_cycle_advances_the_excursion_by_two_pi(roll):
    _, report = roll
    advance = np.array(report['cycle_advance_rad'])
    assert advance.size >= 2, report  # the count itself: test_rolls_at_least_three_full_cycles
    assert report['checks']['cycle_advance']['passed'], advance


@pytest.mark.xfail(strict=True, reason=UNDER_ENVELOPE)
def test_cycles_are_evenly_paced(roll):
    """Not one of the issue's criteria, a check of our own.

    In every simulator alike (before the envelope, the LCP roll's cycles of 2.90, 2.15 and 2.45 s
    were 16 % from their mean).
    """
    _, report = roll
    durations = np.array(report['cycle_durations_s'])
    assert len(durations) >= 2, report  # the count itself: test_rolls_at_least_three_full_cycles
    spread = np.abs(durations / durations.mean() - 1.0)
    assert spread.max() <= PACE_TOLERANCE, (report['sim'], durations, spread)


def test_stays_in_the_sagittal_plane(roll):
    _, report = roll
    assert report['checks']['out_of_plane_deg']['passed'], report


def test_no_joint_position_or_effort_limit_is_exceeded(roll, robot):
    log, report = roll
    assert report['checks']['joint_limits']['passed'], report
    assert report['checks']['effort']['passed'], report
    assert np.all(np.abs(log['tau']) <= robot.effort_limit + 1e-9)


def test_the_head_never_carries_the_body(roll):
    _, report = roll
    assert report['checks']['head_load']['passed'], report


def test_every_tick_solved_its_qp(roll):
    _, report = roll
    assert report['checks']['qp_failures']['passed'], report


def _offset_roll(robot, offsets):
    """Roll report of the behavior started with joint angles offset by `offsets` {joint: rad}."""
    behavior = make_behavior('forward_roll', robot)
    start = behavior.initial_state

    def offset():
        q, v = start()
        q = q.copy()
        for joint, delta in offsets.items():
            q[7 + robot.joint_index(joint)] += delta
        return q, v

    behavior.initial_state = offset
    log = Runner(robot, make_backend('mujoco', robot), behavior).run(DURATION)
    return roll_report(log, robot, joint_tolerance=JOINT_TOLERANCE)


@pytest.mark.xfail(strict=True, reason='issue 17: under the torque-speed envelope the offset rolls '
                   'stop like the unperturbed one: 0 cycles, one push-off (1.48 s for +1e-5, '
                   '1.50 s for -1e-5), 4.17 and 4.25 rad in 10 s, 6.5 and 5.9 deg out of plane')
@pytest.mark.parametrize('delta', [1e-5, -1e-5])
def test_survives_a_small_asymmetry_at_the_start(robot, delta):
    """A 1e-5 rad offset of one hip roll joint: the roll goes on and stays in the plane.

    MuJoCo's first step makes the offset about 1e-3 rad between the legs; the symmetry objective
    keeps the roll going and in the plane.
    """
    report = _offset_roll(robot, {'l_hip_roll': delta})
    assert report['cycles'] >= MIN_CYCLES, report
    assert report['max_out_of_plane_deg'] < MAX_OUT_OF_PLANE_DEG, report


OPEN_OFFSETS = ('open (issue 3): the roll is still sensitive in the sagittal plane: other 1e-5 '
                'rad offsets, even a mirror-symmetric one of both hip pitches, change the first '
                'landing (over the hands again instead of back onto the feet) and end the roll '
                '(it falls back or leaves the plane); and a purely antisymmetric one (both hip '
                'rolls the same way) tips the body sideways although the symmetry objective keeps '
                'the joints together')


@pytest.mark.xfail(strict=True, reason=OPEN_OFFSETS)
@pytest.mark.parametrize('offsets', [{'l_ankle_roll': 1e-5},
                                     {'l_hip_pitch': 1e-5, 'r_hip_pitch': 1e-5},
                                     {'l_hip_roll': 1e-5, 'r_hip_roll': 1e-5}],
                         ids=['ankle_roll', 'both_hip_pitch', 'both_hip_roll_same_way'])
def test_survives_other_small_offsets_at_the_start(robot, offsets):
    report = _offset_roll(robot, offsets)
    assert report['cycles'] >= MIN_CYCLES, report
    assert report['max_out_of_plane_deg'] < MAX_OUT_OF_PLANE_DEG, report
