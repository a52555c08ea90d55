# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rotation indices (Section III-A) against independent computations, conservation and FD checks."""
import mujoco
import numpy as np
import pinocchio as pin
import pytest

from rotation_control.indices import (AngularExcursion, centroidal_state, excursion_distance,
                                      momentum_rate_affine)
from rotation_control.model import RobotModel
from rotation_control.sim.mujoco_backend import MujocoBackend
from rotation_control.sim.mujoco_scene import build_spec


def random_state(robot, rng):
    q = pin.randomConfiguration(robot.model, robot.model.lowerPositionLimit.clip(-1, 1),
                                robot.model.upperPositionLimit.clip(-1, 1))
    q[3:7] = pin.Quaternion(pin.exp3(rng.normal(size=3))).coeffs()
    return q, rng.normal(size=robot.nv)


def per_body_indices(robot, q, v):
    """CM, L, H about the CM and Ic summed body by body from kinematics alone."""
    model, data = robot.model, robot.data
    pin.forwardKinematics(model, data, q, v)
    masses, coms, com_vels, rot_inertias, omegas = [], [], [], [], []
    for i in range(1, model.njoints):
        inertia, placement, twist = model.inertias[i], data.oMi[i], data.v[i]
        R = placement.rotation
        masses.append(inertia.mass)
        coms.append(placement.act(inertia.lever))
        com_vels.append(R @ (twist.linear + np.cross(twist.angular, inertia.lever)))
        rot_inertias.append(R @ inertia.inertia @ R.T)
        omegas.append(R @ twist.angular)
    m = sum(masses)
    c = sum(mi * ci for mi, ci in zip(masses, coms)) / m
    L = sum(mi * vi for mi, vi in zip(masses, com_vels))
    H = np.zeros(3)
    Ic = np.zeros((3, 3))
    for mi, ci, vi, Ii, wi in zip(masses, coms, com_vels, rot_inertias, omegas):
        r = ci - c
        H += mi * np.cross(r, vi) + Ii @ wi
        Ic += Ii + mi * (r @ r * np.eye(3) - np.outer(r, r))
    return c, L, H, Ic


def test_indices_match_a_per_body_sum(robot):
    """CM, L, H, Ic and omega = Ic^-1 H equal the body-by-body sums, at random states."""
    rng = np.random.default_rng(1)
    for _ in range(10):
        q, v = random_state(robot, rng)
        s = centroidal_state(robot, q, v)
        c, L, H, Ic = per_body_indices(robot, q, v)
        np.testing.assert_allclose(s.com, c, atol=1e-12)
        np.testing.assert_allclose(s.linear_momentum, L, atol=1e-10)
        np.testing.assert_allclose(s.angular_momentum, H, atol=1e-10)
        np.testing.assert_allclose(s.inertia, Ic, atol=1e-12)
        np.testing.assert_allclose(s.inertia @ s.angular_velocity, H, atol=1e-10)
        np.testing.assert_allclose(s.com_velocity, L / robot.mass, atol=1e-12)


def test_indices_match_mujoco_subtree_momentum(robot):
    """MuJoCo's own subtree CM, linear and angular momentum at the same state agree."""
    backend = MujocoBackend(robot)
    rng = np.random.default_rng(2)
    for _ in range(5):
        q, v = random_state(robot, rng)
        backend.reset(q, v)
        mujoco.mj_subtreeVel(backend.model, backend.data)
        root = backend.model.body(robot.root_link).id
        s = centroidal_state(robot, q, v)
        np.testing.assert_allclose(backend.data.subtree_com[root], s.com, atol=1e-10)
        np.testing.assert_allclose(backend.data.subtree_linvel[root] * robot.mass,
                                   s.linear_momentum, atol=1e-9)
        np.testing.assert_allclose(backend.data.subtree_angmom[root], s.angular_momentum, atol=1e-9)


def flight_backend(robot, integrator, max_physics_dt=0.002):
    spec = build_spec(robot, ground=False)
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.integrator = integrator
    return MujocoBackend(robot, spec=spec, max_physics_dt=max_physics_dt)


def angular_momentum_drift(robot, integrator, seconds=2.0, max_physics_dt=0.002):
    """Relative drift per second of H about the CM in MuJoCo free flight, joints driven."""
    backend = flight_backend(robot, integrator, max_physics_dt)
    q = robot.standing_configuration('stand')
    v = np.zeros(robot.nv)
    v[3:6] = [0.4, 1.5, -0.3]
    backend.reset(q, v)
    H0 = centroidal_state(robot, q, v).angular_momentum
    drift = 0.0
    n = int(seconds / backend.control_dt)
    for k in range(n):
        t = k * backend.control_dt
        tau = 0.1 * robot.effort_limit * np.sin(2 * np.pi * 1.5 * t + np.arange(robot.na))
        backend.step(tau)
        s = backend.state()
        H = centroidal_state(robot, s.q, s.v).angular_momentum
        drift = max(drift, np.linalg.norm(H - H0) / np.linalg.norm(H0))
    moved = np.abs(s.q[7:] - q[7:]).max()
    return drift / seconds, moved, backend.physics_dt


def test_angular_momentum_is_conserved_in_free_flight(robot):
    """No gravity, joints driven: H about the CM drifts <= 1e-6 per second (MuJoCo RK4)."""
    rate, moved, dt = angular_momentum_drift(robot, mujoco.mjtIntegrator.mjINT_RK4,
                                             max_physics_dt=0.0005)
    print(f'\nH drift, RK4 at {dt * 1e3:.2f} ms: {rate:.2e} per second; joints moved {moved:.2f} rad')
    assert moved > 0.3  # the joints really moved
    assert rate <= 1e-6


def test_default_integrator_drift_is_reported(robot):
    """MuJoCo's implicitfast (the default backend integrator) is first order: report its drift."""
    rate, _, dt = angular_momentum_drift(robot, mujoco.mjtIntegrator.mjINT_IMPLICITFAST, 1.0)
    print(f'\nH drift, implicitfast at {dt * 1e3:.2f} ms: {rate:.2e} per second')
    assert rate < 0.1


def test_excursion_of_a_spinning_rigid_body_is_omega_t(tiny_robot_files):
    """A free rigid body spinning about a principal axis: phi(t) = omega t, R_phi = exp(omega t)."""
    _, config = tiny_robot_files
    config['urdf'] = str(config['urdf'])
    robot = RobotModel.from_config(config)
    robot.model.lowerPositionLimit[7:] = 0.0  # keep the hinge still: it has no motor torque here
    backend = flight_backend(robot, mujoco.mjtIntegrator.mjINT_RK4)
    q = robot.configuration([0.0], base_position=(0, 0, 2.0))
    v = np.zeros(robot.nv)
    omega = np.array([0.0, 0.0, 2.5])  # z is a principal axis of trunk + leg at hinge = 0
    v[3:6] = omega
    backend.reset(q, v)
    excursion = AngularExcursion()
    n = 240
    for _ in range(n):
        s = backend.state()
        excursion.step(centroidal_state(robot, s.q, s.v).angular_velocity, backend.control_dt)
        backend.step(np.zeros(robot.na))
    T = n * backend.control_dt
    np.testing.assert_allclose(excursion.vector, omega * T, atol=1e-6)
    assert excursion.vector[2] > 2 * np.pi  # more than a revolution, unwrapped
    np.testing.assert_allclose(excursion.rotation, pin.exp3(omega * T), atol=1e-6)


def test_product_of_exponentials_and_distance():
    """R_phi is the product of exponentials; D takes R_phi to R_phi_hat (exp(D) R = R_hat)."""
    rng = np.random.default_rng(3)
    omegas = rng.normal(size=(50, 3))
    h = 0.02
    e = AngularExcursion()
    for w in omegas:
        e.step(w, h)
    np.testing.assert_allclose(e.rotation, AngularExcursion.product_of_exponentials(omegas, h))
    np.testing.assert_allclose(e.vector, omegas.sum(0) * h)
    target = pin.exp3(rng.normal(size=3) * 0.5) @ e.rotation
    D = excursion_distance(target, e.rotation)
    np.testing.assert_allclose(pin.exp3(D) @ e.rotation, target, atol=1e-12)
    assert np.linalg.norm(excursion_distance(e.rotation, e.rotation)) < 1e-12


def momentum(robot, q, v):
    s = centroidal_state(robot, q, v)
    return np.concatenate([s.linear_momentum, s.angular_momentum])


def fd_momentum_rate(robot, q, v, a, h=1e-6):
    """Central difference of (L, H) along q(t) = q (+) (v t + a t^2 / 2), v(t) = v + a t."""
    def at(t):
        return momentum(robot, pin.integrate(robot.model, q, v * t + 0.5 * a * t * t), v + a * t)
    return (at(h) - at(-h)) / (2 * h)


def test_momentum_rate_matches_finite_differences_on_the_manifold(robot):
    """d/dt (L, H) = Ag a + Ag_dot v (used by the QP) equals its finite difference."""
    rng = np.random.default_rng(4)
    for _ in range(5):
        q, v = random_state(robot, rng)
        a = rng.normal(size=robot.nv)
        Ag, bias = momentum_rate_affine(robot, q, v)
        np.testing.assert_allclose(Ag @ a + bias, fd_momentum_rate(robot, q, v, a),
                                   rtol=1e-5, atol=1e-5)


def test_finite_difference_check_catches_a_wrong_bias(robot):
    """Negative control: dropping the Ag_dot v term fails the same check."""
    rng = np.random.default_rng(5)
    q, v = random_state(robot, rng)
    a = rng.normal(size=robot.nv)
    Ag, bias = momentum_rate_affine(robot, q, v)
    with pytest.raises(AssertionError):
        np.testing.assert_allclose(Ag @ a, fd_momentum_rate(robot, q, v, a), rtol=1e-5, atol=1e-5)
