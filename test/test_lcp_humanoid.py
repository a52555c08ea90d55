# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The humanoid in the LCP simulator: resting, momentum in flight, energy, and MuJoCo agreement."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotation_control.behaviors import make_behavior
from rotation_control.indices import centroidal_state
from rotation_control.behavior_runner import Runner
from rotation_control.sim import terrain as terrains
from rotation_control.sim.lcp.lcp_backend import LcpBackend
from rotation_control.sim.mujoco_backend import MujocoBackend
from rotation_control.sim.mujoco_scene import build_spec

H = 1 / 60
NOTHING = terrains.Terrain((terrains.Plane(offset=-1e3),), name='nothing')


def test_hold_rests_30_s_without_drift_or_jitter(robot, monkeypatch):
    """PD-held crouch, 30 s at 60 Hz: depth < 5 mm, drift < 10 um after 5 s, |v| < 1e-9 at 20 s.

    A property of the simulator, so the PD torques are applied unrounded: with whole current
    counts (the actuator model) the hold dithers by a count and creeps about 12 um in 25 s.
    """
    monkeypatch.setattr(robot, 'torque_resolution', np.zeros(robot.na))
    behavior = make_behavior('hold', robot)
    sim = LcpBackend(robot)
    sim.reset(*behavior.initial_state())
    depth, base, speed = [], [], []
    for _ in range(1800):
        state = sim.state()
        sim.step(behavior.command(state))
        depth.append(sim.penetration())
        base.append(state.q[:3])
        speed.append(np.abs(state.v).max())
    base, speed = np.array(base), np.array(speed)
    assert max(depth) < 5e-3
    assert np.abs(base[-1] - base[300]).max() < 1e-5          # no drift over the last 25 s
    assert speed[600:].max() < 1e-5 and speed[1200:].max() < 1e-9, f'{speed[600:].max():.2e}'
    total = sim.contact_forces().forces.sum(axis=0)  # at rest the ground carries the weight
    np.testing.assert_allclose(total, -robot.mass * robot.gravity, atol=1e-6)


def _flight(robot, h, conserve=True, seconds=0.5):
    sim = LcpBackend(robot, control_dt=h, terrain=NOTHING, conserve_momentum=conserve)
    q = robot.configuration(robot.pose('stand'), base_position=(0, 0, 2.0))
    v = np.zeros(robot.nv)
    v[:6] = [0.3, 0.0, 1.0, 0.5, 2.0, 0.3]
    sim.reset(q, v)
    start = centroidal_state(robot, q, v)
    amplitude = 0.1 * robot.effort_limit
    H_dev, L_dev, limits = 0.0, 0.0, 0
    for i in range(int(round(seconds / h))):
        sim.step(amplitude * np.sin(2 * np.pi * 2 * i * h + np.arange(robot.na)))
        s = sim.state()
        now = centroidal_state(robot, s.q, s.v)
        H_dev = max(H_dev, np.abs(now.angular_momentum - start.angular_momentum).max())
        L_expected = start.linear_momentum + robot.mass * robot.gravity * s.t
        L_dev = max(L_dev, np.abs(now.linear_momentum - L_expected).max())
        limits = max(limits, sim.last_report.limits)
    return H_dev, L_dev, np.linalg.norm(start.angular_momentum), limits


def test_flight_conserves_angular_momentum_about_the_cm(robot):
    """In flight with joints driven (and hitting limits), H about the CM stays; L gains m g t."""
    H_dev, L_dev, H_norm, limits = _flight(robot, H)
    assert limits > 0
    assert H_dev < 1e-9 * max(1.0, H_norm) and L_dev < 1e-9


def test_plain_semi_implicit_euler_momentum_error_is_first_order(robot):
    """Without the momentum projection the H drift shrinks with h (> 2.5x from 60 to 240 Hz)."""
    coarse = _flight(robot, 1 / 60, conserve=False)[0]
    fine = _flight(robot, 1 / 240, conserve=False)[0]
    assert coarse / fine > 2.5


def _scenario(robot, name):
    v = np.zeros(robot.nv)
    if name == 'falling_over':
        q = robot.standing_configuration('stand')
        v[3] = 0.3
    elif name == 'tumbling':
        q = robot.standing_configuration('crouch', 0.3)
        v[:6] = [0.5, 0.0, 0.0, 1.0, 4.0, 0.5]
    else:  # lying on its back
        quat = Rotation.from_euler('y', -90, degrees=True).as_quat()
        q = robot.configuration(robot.pose('stand'), base_quaternion_xyzw=quat)
        q[2] += 0.005 - robot.lowest_point(q)[2]
    return q, v


@pytest.mark.parametrize('name', ['falling_over', 'tumbling', 'lying'])
def test_energy_never_increases_without_input(robot, name):
    """Zero torque, 3 s at 60 Hz: T + V never rises by more than 1e-4 J, in a step or overall."""
    sim = LcpBackend(robot)
    sim.reset(*_scenario(robot, name))
    energy = [sim.mechanical_energy()]
    for _ in range(180):
        sim.step(np.zeros(robot.na))
        energy.append(sim.mechanical_energy())
        assert sim.penetration() < 5e-3
    energy = np.array(energy)
    assert np.diff(energy).max() < 1e-4
    assert (energy - np.minimum.accumulate(energy)).max() < 1e-4


def _drop(robot, backend, behavior, q0, ticks=90):
    backend.reset(q0)
    com, onset, first = [], None, None
    for _ in range(ticks):
        state = backend.state()
        com.append(centroidal_state(robot, state.q, state.v).com)
        backend.step(behavior.command(state))
        forces = backend.contact_forces()
        if onset is None and forces.touching.any():
            onset = backend.state().t
            first = {n for n, t in zip(forces.names, forces.touching) if t}
    return np.array(com), onset, first


DROPS = {  # name: (pose, base rotation, terrain, CM tolerance during / at the end [m])
    'crouch': ('crouch', Rotation.identity(), None, 0.015, 0.005),
    'stand': ('stand', Rotation.identity(), None, 0.015, 0.005),
    'pitched_20deg': ('crouch', Rotation.from_euler('y', 20, degrees=True), None, 0.02, 0.01),
    'rolled_15deg': ('crouch', Rotation.from_euler('x', 15, degrees=True), None, 0.025, 0.015),
    'onto_platform': ('crouch', Rotation.identity(), terrains.platform(0.1), 0.015, 0.005),
}


@pytest.mark.parametrize('name', DROPS)
def test_drop_agrees_with_mujoco(robot, name):
    """PD-held, dropped 0.1 m: same onset tick and first geometries; CM within tolerances."""
    pose, rotation, scene, during, end = DROPS[name]
    behavior = make_behavior('hold', robot)
    behavior.reference = robot.pose(pose)
    q0 = robot.configuration(robot.pose(pose), base_quaternion_xyzw=rotation.as_quat())
    q0[2] += 0.1 - robot.lowest_point(q0)[2] + (0.1 if scene else 0.0)
    spec = build_spec(robot, 1 / 540, terrain=scene) if scene else None
    com_lcp, onset_lcp, first_lcp = _drop(robot, LcpBackend(robot, terrain=scene), behavior, q0)
    com_mj, onset_mj, first_mj = _drop(robot, MujocoBackend(robot, spec=spec), behavior, q0)
    assert abs(onset_lcp - onset_mj) <= H / 2 and first_lcp == first_mj
    assert np.abs(com_lcp - com_mj).max() < during
    assert np.abs(com_lcp[-1] - com_mj[-1]).max() < end


def test_stand_balances_in_both_backends(robot):
    """The QP stand behavior keeps the CM within 1 cm of MuJoCo's over 3 s, at standing height."""
    finals = []
    for backend in (LcpBackend(robot), MujocoBackend(robot)):
        log = Runner(robot, backend, make_behavior('stand', robot)).run(3.0)
        assert log['com'][:, 2].min() > 0.2
        finals.append(log['com'][-1])
    assert np.abs(finals[0] - finals[1]).max() < 0.01


def test_stable_up_to_a_tenth_of_a_second_step(robot):
    """At h = 0.1 s (10 Hz) falling over, tumbling and lying are stable: no energy gain, < 2 cm."""
    from rotation_control.benchmarks.sim import stability
    result = stability(robot, steps=(0.1,), seconds=3.0)
    assert result['largest_stable_dt_s'] == 0.1, result
