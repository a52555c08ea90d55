# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control plan back_flip` on the real humanoid, and the planner benchmark."""
import argparse

import numpy as np
import pytest

from rotation_control.cli import main


def test_plan_back_flip_writes_the_plan_and_reports_capacity(tmp_path, capsys):
    """The command writes y(t), controls and stage boundaries, and prints asks vs can-give."""
    out = tmp_path / 'plan.npz'
    assert main(['plan', 'back_flip', '--out', str(out)]) == 0
    printed = capsys.readouterr().out
    for words in ('angular_momentum_kg_m2_s', 'peak_takeoff_vertical_grf_N',
                  'legs_vertical_force_N', 'leg_extension_speed_m_s'):
        assert words in printed
    plan = np.load(out)
    np.testing.assert_allclose(plan['boundaries'], [0.0, 0.3, 0.7, 1.0])
    t, y, stage = plan['t'], plan['y'], plan['stage']
    assert y.shape == (t.size, 18) and set(stage) == {1, 2, 3}
    assert np.all(np.diff(t) >= 0)
    assert plan['forces'].shape[0] == t.size
    assert plan['forces'][stage == 2].max() == 0.0          # no contact force in flight
    assert y[-1, 4] == pytest.approx(-2 * np.pi, abs=0.01)  # one full turn backwards
    assert plan['takeoff_force_points'].shape[1] == plan['takeoff_contact_points'].size
    flight = stage == 2
    horizontal = plan['com_velocity'][flight][:, :2]
    assert np.ptp(horizontal, axis=0).max() < 1e-12     # ballistic: horizontal velocity constant
    assert plan['angular_velocity'][flight][:, 1].min() < -7.0         # spinning backwards


def test_planner_benchmark_times_both_solvers():
    """The benchmark solves each phase with both solvers and reports the speed-up."""
    from rotation_control.benchmarks import planner
    parser = argparse.ArgumentParser()
    planner.add_arguments(parser)
    figures = planner.run(parser.parse_args(['--steps', '8', '--repeat', '1']))
    for phase in ('landing', 'takeoff'):
        f = figures[phase]
        assert f['speedup_cpu'] > 0 and f['ipopt_cpu']['n'] == 1
        assert f['cost_gauss_newton'] == pytest.approx(f['cost_ipopt'], rel=0.05)


def test_config_fallback_body_matches_the_humanoid(robot):
    """The planner config's fallback numbers are the humanoid's (keep them in step)."""
    from rotation_control.planner.robot_body import body_from_robot
    from rotation_control.planner.flight_spec import FlightSpec
    measured = body_from_robot(robot, robot.pose_names)
    fallback = FlightSpec.load('back_flip').fallback_body()
    assert fallback.mass == pytest.approx(measured.mass, rel=0.02)
    for name in fallback.poses:
        np.testing.assert_allclose(fallback.pose(name).radii, measured.pose(name).radii, rtol=0.05)
        np.testing.assert_allclose(fallback.pose(name).com, measured.pose(name).com, atol=0.01)
    np.testing.assert_allclose(fallback.contacts, measured.contacts, atol=0.005)
