# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""LCP simulator against analytic mechanics: free fall, dropped box, resting, Coulomb friction."""
import numpy as np
import pytest

from rotation_control.sim.lcp.lcp_backend import LcpBackend
from rotation_control.sim.lcp.bodies import box_robot
from rotation_control.sim import terrain as terrains

G = 9.81
H = 1 / 60
HALF = 0.05  # half side of the 0.1 m test cube [m]
NOTHING = terrains.Terrain((terrains.Plane(offset=-1e3),), name='nothing')


@pytest.fixture(scope='module')
def cube():
    """A 1 kg, 0.1 m cube with mu = 0.5."""
    return box_robot(size=(0.1, 0.1, 0.1), mass=1.0, friction=0.5)


def _run(backend, steps):
    states = []
    for _ in range(steps):
        backend.step(np.zeros(0))
        states.append(backend.state())
    return states


def _rotation_xyzw(quat):
    x, y, z, w = quat
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_free_fall_is_semi_implicit_euler_and_close_to_the_parabola(cube):
    """Free fall is z_n = z0 + v0 t - g t^2/2 - g h t/2 exactly, within g h t/2 of the parabola."""
    sim = LcpBackend(cube, terrain=NOTHING)
    v0 = np.array([0.4, -0.2, 2.0, 0.0, 0.0, 0.0])
    sim.reset(cube.configuration([], base_position=(0, 0, 1.0)), v0)
    states = _run(sim, 60)
    t = np.array([s.t for s in states])
    z = np.array([s.q[2] for s in states])
    xy = np.array([s.q[:2] for s in states])
    np.testing.assert_allclose(z, 1.0 + 2.0 * t - G * t ** 2 / 2 - G * H * t / 2, atol=1e-12)
    assert np.all(np.abs(z - (1.0 + 2.0 * t - G * t ** 2 / 2)) <= G * H * t / 2 + 1e-12)
    np.testing.assert_allclose(xy, np.outer(t, [0.4, -0.2]), atol=1e-12)


def test_dropped_box_lands_on_time_and_comes_to_rest(cube):
    """Dropped from 0.3 m: contact within one step of sqrt(2 d / g), then at rest on its face."""
    sim = LcpBackend(cube)
    sim.reset(cube.configuration([], base_position=(0, 0, 0.3)))
    onset, depth = None, 0.0
    for _ in range(90):
        sim.step(np.zeros(0))
        depth = max(depth, sim.penetration())
        if onset is None and sim.contact_forces().touching.any():
            onset = sim.state().t
    t_impact = np.sqrt(2 * (0.3 - HALF) / G)
    assert onset is not None and abs(onset - t_impact) <= H
    state = sim.state()
    assert abs(state.q[2] - HALF) < 1e-3 and depth < 1e-3
    assert np.abs(state.v).max() < 1e-6
    np.testing.assert_allclose(sim.contact_forces().forces.sum(axis=0), [0, 0, G], atol=1e-6)


def test_box_rests_for_30_s_without_drift_or_jitter(cube):
    """30 s at 60 Hz: a resting box sinks < 5 mm, drifts < 1 um, |v| < 1e-5, < 1e-9 after 1 s."""
    sim = LcpBackend(cube)
    q0 = cube.configuration([], base_position=(0.1, 0.2, HALF))
    sim.reset(q0)
    states = _run(sim, 1800)
    speeds = np.array([np.abs(s.v).max() for s in states])
    assert sim.penetration() < 5e-3
    assert np.abs(states[-1].q[:3] - q0[:3]).max() < 1e-6
    assert speeds.max() < 1e-5 and speeds[60:].max() < 1e-9, f'residual speed {speeds.max():.2e}'


@pytest.mark.parametrize('angle_deg', [20.0, 35.0])
def test_block_on_incline_sticks_or_slides_with_coulomb_acceleration(cube, angle_deg):
    """mu = 0.5: sticks at 20 deg (tan < mu); at 35 deg slides at g (sin - mu cos) within 0.5 %."""
    angle = np.radians(angle_deg)
    sim = LcpBackend(cube, terrain=terrains.slope(angle))
    normal = np.array([-np.sin(angle), 0.0, np.cos(angle)])
    quat = [0.0, -np.sin(angle / 2), 0.0, np.cos(angle / 2)]  # about -y: box face on the slope
    sim.reset(cube.configuration([], base_position=normal * HALF, base_quaternion_xyzw=quat))
    states = _run(sim, 120)
    down_slope = -np.array([np.cos(angle), 0.0, np.sin(angle)])
    speed = np.array([down_slope @ _rotation_xyzw(s.q[3:7]) @ s.v[:3] for s in states])
    t = np.array([s.t for s in states])
    assert sim.penetration() < 1e-3
    if np.tan(angle) < 0.5:
        assert np.abs(speed).max() < 1e-6
        assert np.linalg.norm(states[-1].q[:3] - normal * HALF) < 1e-6
    else:
        expected = G * (np.sin(angle) - 0.5 * np.cos(angle))
        slope = np.polyfit(t[10:], speed[10:], 1)[0]
        assert abs(slope - expected) < 5e-3 * expected


@pytest.mark.parametrize('scene,height', [
    (terrains.platform(0.2), 0.2),
    (terrains.Terrain((terrains.Plane(), terrains.Heightfield(
        center=[0, 0], half_size=[0.5, 0.5], heights=np.full((5, 5), 0.07)))), 0.07)])
def test_box_lands_on_platform_and_heightfield(cube, scene, height):
    """Dropped over a raised platform or a heightfield the box rests on its top surface."""
    sim = LcpBackend(cube, terrain=scene)
    sim.reset(cube.configuration([], base_position=(0.05, -0.05, height + 0.25)))
    _run(sim, 90)
    state = sim.state()
    assert abs(state.q[2] - (height + HALF)) < 1e-3
    assert np.abs(state.v).max() < 1e-5


def test_impulse_at_the_cm_changes_the_velocity_by_impulse_over_mass(cube):
    """A 0.5 N s push at the CM of the free cube adds 0.5 m/s along it and no spin."""
    sim = LcpBackend(cube, terrain=NOTHING)
    sim.reset(cube.configuration([], base_position=(0, 0, 1.0)))
    sim.apply_impulse('box', [0.5, 0.0, 0.0])
    sim.step(np.zeros(0))
    v = sim.state().v
    np.testing.assert_allclose(v[:3], [0.5, 0.0, -G * H], atol=1e-12)
    np.testing.assert_allclose(v[3:], 0.0, atol=1e-12)


def test_bar_rests_on_a_ridge_edge_between_its_corners():
    """A 0.4 m bar dropped across a 1 cm ridge rests on the ridge's edges, not on the ground."""
    bar = box_robot(size=(0.4, 0.05, 0.05), mass=1.0, friction=0.5)
    ridge = terrains.Terrain((terrains.Plane(), terrains.Box(center=[0, 0, 0.1],
                                                             half_extents=[0.005, 0.5, 0.1])))
    sim = LcpBackend(bar, terrain=ridge)
    sim.reset(bar.configuration([], base_position=(0.0, 0.0, 0.3)))
    _run(sim, 120)
    assert abs(sim.state().q[2] - 0.225) < 1e-3 and sim.penetration() < 1e-3
    np.testing.assert_allclose(sim.contact_forces().forces.sum(axis=0), [0, 0, G], atol=1e-3)


def test_split_impulse_removes_penetration_without_adding_velocity(cube):
    """A cube started 2 cm deep is lifted to within the 1 mm slop in 12 steps, |v| < 1e-5."""
    sim = LcpBackend(cube)
    sim.reset(cube.configuration([], base_position=(0.0, 0.0, HALF - 0.02)))
    for _ in range(12):
        sim.step(np.zeros(0))
        assert np.abs(sim.state().v).max() < 1e-5
        assert sim.last_report.correction_iterations > 0
    assert sim.penetration() < sim.slop + 1e-4
