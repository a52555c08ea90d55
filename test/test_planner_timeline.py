# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plan sampled at any time (what the flight_planner node publishes).

And the robot's Eq. 11 landing foot targets.
"""
import numpy as np
import pytest

from rotation_control.planner import so3
from rotation_control.planner.centroidal_model import COM, EXCURSION, LINEAR
from rotation_control.planner.flight_spec import FlightSpec
from rotation_control.planner.takeoff import plan_flight
from rotation_control.planner.timeline import DONE, PlanTimeline


@pytest.fixture(scope='module')
def planned():
    spec = FlightSpec.load('back_flip')
    plan = plan_flight(spec, spec.fallback_body())
    return spec, plan, PlanTimeline(plan)


def test_samples_at_the_knots_are_the_plan(planned):
    """At each stage's own knots the sample is the stage's state; stage names by boundary."""
    _, plan, timeline = planned
    mass = plan.takeoff.problem.mass
    T1, T2 = plan.boundaries[1:3]
    for offset, states, times in ((0.0, plan.takeoff.states, plan.takeoff.times),
                                  (T2, plan.landing.states, plan.landing.times)):
        for tk, y in zip(times[:-1], states[:-1]):
            s = timeline.sample(offset + tk)
            np.testing.assert_allclose(s.com, y[COM], atol=1e-12)
            np.testing.assert_allclose(s.com_velocity, y[LINEAR] / mass, atol=1e-12)
            assert so3.angle_between(s.excursion_rotation, so3.exp(y[EXCURSION])) < 1e-9
    assert [timeline.stage_at(t) for t in (0.0, T1 - 1e-9, T1, T2, plan.boundaries[3],
                                           plan.boundaries[3] + 1e-6)] == \
        ['takeoff', 'takeoff', 'flight', 'landing', 'landing', DONE]
    end = timeline.sample(5.0)
    assert end.stage == DONE
    np.testing.assert_allclose(end.com, plan.landing.end[COM])


def test_samples_between_knots_are_continuous_and_turn_once(planned):
    """Fine sampling.

    CM and velocity continuous (no jump at stage boundaries beyond the plan's feasibility), R_phi
    turns one full revolution backwards in step with Eq. 1's excursion.
    """
    _, _, timeline = planned
    t = np.linspace(0, timeline.duration, 2001)
    samples = [timeline.sample(tk) for tk in t]
    com = np.array([s.com for s in samples])
    vel = np.array([s.com_velocity for s in samples])
    dt = t[1] - t[0]
    assert np.abs(np.diff(com, axis=0)).max() < 3.0 * dt        # |v| < 3 m/s
    assert np.abs(np.diff(vel, axis=0)).max() < 40.0 * dt       # |a| < 4 g
    excursion = np.array([s.excursion for s in samples])
    assert excursion[-1, 1] == pytest.approx(-2 * np.pi, abs=0.01)
    gaps = [so3.angle_between(s.excursion_rotation, so3.exp(s.excursion)) for s in samples]
    assert max(gaps) < 1e-3     # a planar flip: the unwrapped excursion is R_phi's vector


def test_landing_foot_targets_are_flat_on_the_landing_support(robot, planned):
    """Eq. 11's touch-down poses: each sole flat on z = 0, beside the landing support centre."""
    from rotation_control.planner.robot_body import landing_foot_targets
    spec, _, _ = planned
    feet = landing_foot_targets(robot, spec)
    assert list(feet) == list(robot.feet)
    support = np.asarray(spec.reference['landing_support'])
    left, right = feet['left'], feet['right']
    np.testing.assert_allclose([left[2], right[2]], 0.0, atol=1e-12)
    np.testing.assert_allclose(np.r_[left[3:], right[3:]], 0.0, atol=1e-9)
    np.testing.assert_allclose((left[:2] + right[:2]) / 2, support[:2], atol=1e-9)
    assert left[1] > right[1]
