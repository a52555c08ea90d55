# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""MuJoCo backend: pinocchio conventions, zero-order hold at the control rate, contacts, warnings."""
import mujoco
import numpy as np
import pinocchio as pin
import pytest

from rotation_control.behaviors import make_behavior
from rotation_control.errors import SimulationError
from rotation_control.behavior_runner import Runner
from rotation_control.sim import make_backend
from rotation_control.sim.mujoco_backend import MujocoBackend


@pytest.fixture(scope='module')
def backend(robot):
    return MujocoBackend(robot)


def random_state(robot, rng):
    q = pin.randomConfiguration(robot.model, robot.model.lowerPositionLimit.clip(-1, 1),
                                robot.model.upperPositionLimit.clip(-1, 1))
    q[3:7] = pin.Quaternion(pin.exp3(rng.normal(size=3))).coeffs()
    return q, rng.normal(size=robot.nv)


def test_state_conversion_matches_pinocchio_kinematics(robot, backend):
    """Body placements and body velocities in MuJoCo equal pinocchio's for the converted state."""
    rng = np.random.default_rng(0)
    for _ in range(5):
        q, v = random_state(robot, rng)
        backend.reset(q, v)
        pin.forwardKinematics(robot.model, robot.data, q, v)
        for j in range(1, robot.model.njoints):
            body_name = [f.name for f in robot.model.frames if f.parentJoint == j
                         and f.type == pin.FrameType.BODY][0]
            body = backend.model.body(body_name).id
            np.testing.assert_allclose(backend.data.xpos[body], robot.data.oMi[j].translation,
                                       atol=1e-10, err_msg=body_name)
            np.testing.assert_allclose(backend.data.xmat[body].reshape(3, 3),
                                       robot.data.oMi[j].rotation, atol=1e-10)
            # Body twist: MuJoCo's (angular, linear) in the body frame at its origin.
            vel = np.zeros(6)
            mujoco.mj_objectVelocity(backend.model, backend.data, mujoco.mjtObj.mjOBJ_XBODY, body,
                                     vel, 1)
            np.testing.assert_allclose(vel[:3], robot.data.v[j].angular, atol=1e-9)
            np.testing.assert_allclose(vel[3:], robot.data.v[j].linear, atol=1e-9)


def test_state_round_trips(robot, backend):
    """reset(q, v) then state() gives back (q, v)."""
    q, v = random_state(robot, np.random.default_rng(1))
    backend.reset(q, v)
    s = backend.state()
    np.testing.assert_allclose(s.q, q, atol=1e-12)
    np.testing.assert_allclose(s.v, v, atol=1e-12)


def test_control_period_and_physics_timestep(robot):
    """One step advances one control period; the physics timestep divides it and is independent."""
    b = make_backend('mujoco', robot, control_dt=1 / 60)
    assert b.substeps * b.physics_dt == pytest.approx(1 / 60)
    assert b.physics_dt <= 0.002
    b2 = MujocoBackend(robot, control_dt=1 / 60, max_physics_dt=0.0005)
    assert b2.substeps == 34
    b.reset(robot.standing_configuration('crouch'))
    b.step(np.zeros(robot.na))
    assert b.state().t == pytest.approx(1 / 60)


def test_torques_are_clipped_to_the_actuator_envelope(robot, backend):
    """A command beyond every limit is applied at the envelope's edge.

    The Current Limit's last whole count cut by the back-EMF line at the joint speed of each
    substep (model/actuator.py): never more than the stall torque in the direction of motion from
    rest, and the mean over the period between the envelope at the period's end speed and the stall
    torque.
    """
    backend.reset(robot.standing_configuration('stand', clearance=0.2))
    backend.step(10 * robot.effort_limit)
    applied = backend.applied_torque()
    speed = backend.state().v[6:]
    assert np.all(speed > 0)
    assert np.all(applied <= robot.actuators.stall_torque + 1e-12)
    assert np.all(applied >= robot.actuators.bounds(speed)[1] - 1e-12)


def test_hold_rests_on_the_feet_with_weight_on_the_ground(robot):
    """Released from a crouch, joint PD holds it: contact forces sum to m g, only the feet touch."""
    b = make_backend('mujoco', robot)
    log = Runner(robot, b, make_behavior('hold', robot)).run(3.0)
    forces = log['contact_forces'][-30:].mean(0)
    total = forces.sum(0)
    assert total[2] == pytest.approx(robot.mass * 9.81, rel=0.01)
    assert np.linalg.norm(total[:2]) < 0.02 * total[2]
    touching = {n for n, f in zip(log['contact_names'], forces) if np.linalg.norm(f) > 1e-6}
    assert touching == {'l_foot', 'r_foot'}
    assert np.abs(log['v'][-1]).max() < 0.05  # [m/s], [rad/s]: at rest


def test_non_finite_commands_are_refused(robot, backend):
    """NaN torques raise SimulationError before touching the simulation."""
    backend.reset(robot.standing_configuration())
    with pytest.raises(SimulationError, match='NaN'):
        backend.step(np.full(robot.na, np.nan))
    with pytest.raises(SimulationError, match='shape'):
        backend.step(np.zeros(robot.na + 1))


def test_mujoco_instability_warnings_raise(robot, backend):
    """A state MuJoCo would silently reset (bad qvel or qacc) raises instead."""
    backend.reset(robot.standing_configuration())
    backend.data.qvel[:] = 1e12
    with pytest.raises(SimulationError, match='mjWARN_BADQ(VEL|ACC)'):
        backend.step(np.zeros(robot.na))


def test_impulse_changes_linear_momentum_by_its_value(robot):
    """apply_impulse in free fall adds the impulse to the linear momentum."""
    from rotation_control.indices import centroidal_state
    from rotation_control.sim.mujoco_scene import build_spec
    spec = build_spec(robot, ground=False)
    spec.option.gravity = [0, 0, 0]
    b = MujocoBackend(robot, spec=spec)
    b.reset(robot.standing_configuration())
    b.apply_impulse(robot.root_link, [2.0, -1.0, 0.5])
    b.step(np.zeros(robot.na))
    s = b.state()
    np.testing.assert_allclose(centroidal_state(robot, s.q, s.v).linear_momentum,
                               [2.0, -1.0, 0.5], rtol=5e-3)  # first-order integrator
