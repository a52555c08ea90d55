# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Stage 2: the ballistic flight against MuJoCo and against an independent ODE solve.

Against MuJoCo, twice: a rigid body (constant inertia) thrown with ya, tumbling in 3D; and a
shape-changing body for a time-varying schedule: a core with two masses on opposed slide joints
along its x axis, driven by stiff position servos through the planned tuck d(t), so that
I(t) = I_core + 2 m d(t)^2 (about y and z). The back flip's own tucked schedule is checked against
scipy's solve_ivp of the same physics written independently (quaternion kinematics).
"""
import mujoco
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

from rotation_control.planner import so3
from rotation_control.planner.ballistic import InertiaSchedule, integrate_flight
from rotation_control.planner.centroidal_model import (ANGULAR, COM, EXCURSION, LINEAR, RADII,
                                                       ROTATION, make_state)
from rotation_control.planner.ellipsoid import inertia_from_ellipsoid
from rotation_control.planner.flight_spec import FlightSpec
from rotation_control.planner.takeoff import flight_schedule

MASS = 3.92
POSITION_TOL = 1e-6   # m
ANGLE_TOL = 1e-6      # rad


def _thrown_body_xml(mass, radii, timestep=1e-4):
    diag = ' '.join(f'{v:.17g}' for v in np.diag(inertia_from_ellipsoid(mass, radii)))
    return f"""<mujoco><option timestep="{timestep}" integrator="RK4" gravity="0 0 -9.81"/>
      <worldbody><body name="thrown"><freejoint/>
        <inertial pos="0 0 0" mass="{mass}" diaginertia="{diag}"/>
      </body></worldbody></mujoco>"""


def _throw_in_mujoco(ya, duration):
    """Simulate a free rigid body from ya; return (CM, body rotation at the end, at the start)."""
    model = mujoco.MjModel.from_xml_string(_thrown_body_xml(MASS, ya[RADII]))
    data = mujoco.MjData(model)
    R0 = so3.exp(ya[ROTATION])   # body frame = ellipsoid principal frame
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, R0.ravel())
    data.qpos[:3], data.qpos[3:] = ya[COM], quat
    omega = np.linalg.solve(inertia_from_ellipsoid(MASS, ya[RADII], ya[ROTATION]), ya[ANGULAR])
    data.qvel[:3] = ya[LINEAR] / MASS       # free joint: linear velocity in the world frame ...
    data.qvel[3:] = R0.T @ omega            # ... angular velocity in the body frame
    for _ in range(int(round(duration / model.opt.timestep))):
        mujoco.mj_step(model, data)
    mujoco.mj_forward(model, data)
    return data.qpos[:3].copy(), data.xmat[1].reshape(3, 3).copy(), R0


@pytest.mark.parametrize('omega', [[0.0, -13.0, 0.0], [0.6, -11.0, 0.4]])
def test_mujoco_throw_from_planned_takeoff_lands_on_the_plan(omega):
    """A rigid body thrown with ya lands with the planned c and phi (planar and tumbling)."""
    duration = 0.42
    inertia = inertia_from_ellipsoid(MASS, [0.09, 0.13, 0.26], [0.1, -0.2, 0.05])
    yb = make_state(MASS, [-0.12, 0.0, 0.29], inertia, com_velocity=[-0.25, 0.0, -1.9],
                    angular_velocity=omega, excursion=[0.0, 0.4, 0.0])
    flight = integrate_flight(yb, duration, InertiaSchedule.constant(yb[RADII], duration), MASS,
                              known='landing')
    ya = flight.takeoff
    com, R_end, R_start = _throw_in_mujoco(ya, duration)
    np.testing.assert_allclose(com, yb[COM], atol=POSITION_TOL)
    excursion_end = R_end @ R_start.T @ so3.exp(ya[EXCURSION])
    assert so3.angle_between(excursion_end, so3.exp(yb[EXCURSION])) < ANGLE_TOL
    assert so3.angle_between(R_end, so3.exp(yb[ROTATION])) < ANGLE_TOL


CORE_MASS, SLIDER_MASS = 2.92, 0.5             # kg
CORE_INERTIA = np.array([0.03, 0.05, 0.025])    # kg m^2, principal, core body frame
REACH, TUCK = 0.16, 0.07                        # m, slider mass distance from the core centre


def _slider_distance(t, duration):
    return REACH + (TUCK - REACH) * np.sin(np.pi * np.clip(t / duration, 0, 1)) ** 2


def _slider_inertia(t, duration):
    extra = 2 * SLIDER_MASS * _slider_distance(t, duration) ** 2
    return np.diag(CORE_INERTIA + np.array([0.0, extra, extra]))


def _slider_body_xml(timestep):
    sliders = ''.join(
        f"""<body name="arm_{name}"><joint name="slide_{name}" type="slide" axis="{axis} 0 0"/>
            <inertial pos="0 0 0" mass="{SLIDER_MASS}" diaginertia="1e-9 1e-9 1e-9"/></body>"""
        for name, axis in (('pos', 1), ('neg', -1)))
    servos = ''.join(f'<position joint="slide_{name}" kp="2e6" kv="2e3"/>'
                     for name in ('pos', 'neg'))
    diag = ' '.join(str(v) for v in CORE_INERTIA)
    return f"""<mujoco><option timestep="{timestep}" integrator="RK4" gravity="0 0 -9.81"/>
      <worldbody><body name="core"><freejoint/>
        <inertial pos="0 0 0" mass="{CORE_MASS}" diaginertia="{diag}"/>{sliders}
      </body></worldbody><actuator>{servos}</actuator></mujoco>"""


def test_mujoco_shape_changing_body_lands_on_the_plan():
    """A body tucking through the planned inertia schedule lands with the planned c and phi."""
    duration, mass = 0.42, CORE_MASS + 2 * SLIDER_MASS
    inertia = lambda t: _slider_inertia(t, duration)  # noqa: E731

    def schedule(t):   # radii of the equimomental ellipsoid of the diagonal I(t)
        moments = np.diag(inertia(t))
        return np.sqrt((moments.sum() - 2 * moments) * 5 / (2 * mass))

    R_landing = so3.exp([0.0, 0.3, 0.0])
    yb = make_state(mass, [-0.12, 0.0, 0.29], R_landing @ inertia(duration) @ R_landing.T,
                    com_velocity=[-0.25, 0.0, -1.9], angular_velocity=[0.0, -12.0, 0.0],
                    excursion=[0.0, 0.4, 0.0])
    flight = integrate_flight(yb, duration, schedule, mass, known='landing', steps=800)
    ya = flight.takeoff
    model = mujoco.MjModel.from_xml_string(_slider_body_xml(5e-5))
    data = mujoco.MjData(model)
    R0 = so3.exp(ya[ROTATION])
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, R0.ravel())
    data.qpos[:3], data.qpos[3:7] = ya[COM], quat
    data.qpos[7:9] = _slider_distance(0.0, duration)
    omega = R0 @ np.linalg.solve(inertia(0.0), R0.T @ ya[ANGULAR])
    data.qvel[:3], data.qvel[3:6] = ya[LINEAR] / mass, R0.T @ omega
    for _ in range(int(round(duration / model.opt.timestep))):
        data.ctrl[:] = _slider_distance(data.time + model.opt.timestep, duration)
        mujoco.mj_step(model, data)
    mujoco.mj_forward(model, data)
    assert flight.excursion_turned[1] < -4.0     # a real flip, tucked in the middle
    np.testing.assert_allclose(data.subtree_com[1], yb[COM], atol=POSITION_TOL)
    excursion_end = data.xmat[1].reshape(3, 3) @ R0.T @ so3.exp(ya[EXCURSION])
    assert so3.angle_between(excursion_end, so3.exp(yb[EXCURSION])) < 1e-3


def _independent_flight(ya, schedule, duration):
    """solve_ivp of quaternion kinematics with omega = R_e D(e(t))^-1 R_e^T H; returns R_phi(T)."""
    H = ya[ANGULAR]
    R_e0 = Rotation.from_rotvec(ya[ROTATION])

    def rate(t, q):
        dR = Rotation.from_quat(q / np.linalg.norm(q))
        R_e = (dR * R_e0).as_matrix()
        radii = schedule(t)
        sq = radii ** 2
        moments = MASS / 5 * (sq.sum() - sq)
        w = R_e @ ((R_e.T @ H) / moments)
        v, s = q[:3], q[3]   # scipy order (x, y, z, w); q_dot = 1/2 (0, w) (x) q, w in world
        return 0.5 * np.concatenate([s * w + np.cross(w, v), [-w @ v]])

    ode = solve_ivp(rate, (0, duration), [0, 0, 0, 1.0], method='DOP853', rtol=1e-12, atol=1e-12,
                    max_step=duration / 200)
    dR = Rotation.from_quat(ode.y[:, -1] / np.linalg.norm(ode.y[:, -1]))
    return (dR * Rotation.from_rotvec(ya[EXCURSION])).as_matrix()


def test_tucked_flight_matches_an_independent_integration():
    """With the back flip's time-varying (tucked) inertia, phi and c at touch-down agree."""
    spec = FlightSpec.load('back_flip')
    body = spec.fallback_body()
    duration = spec.durations['flight']
    schedule = flight_schedule(spec, body, body.pose('crouch').radii)
    inertia = inertia_from_ellipsoid(MASS, body.pose('crouch').radii, [0.05, 0.1, -0.03])
    yb = make_state(MASS, [-0.13, 0.0, 0.29], inertia, com_velocity=[-0.25, 0.0, -2.0],
                    angular_velocity=[0.3, -9.0, 0.2], excursion=[0.0, 0.4, 0.0])
    flight = integrate_flight(yb, duration, schedule, MASS, known='landing', steps=800)
    ya = flight.takeoff
    np.testing.assert_allclose(ya[RADII], schedule(0.0))
    R_end = _independent_flight(ya, schedule, duration)
    assert so3.angle_between(R_end, so3.exp(yb[EXCURSION])) < 1e-5
    g = np.array([0.0, 0.0, -9.81])
    com = ya[COM] + ya[LINEAR] / MASS * duration + 0.5 * g * duration ** 2
    np.testing.assert_allclose(com, yb[COM], atol=1e-12)


def test_forward_and_backward_flights_agree():
    """Integrating forward from the computed ya returns to yb."""
    spec = FlightSpec.load('back_flip')
    body = spec.fallback_body()
    duration = spec.durations['flight']
    schedule = flight_schedule(spec, body, body.pose('crouch').radii)
    yb = make_state(MASS, [-0.13, 0.0, 0.29], inertia_from_ellipsoid(MASS, schedule(duration)),
                    com_velocity=[-0.25, 0.0, -2.0], angular_velocity=[0.0, -9.0, 0.0],
                    excursion=[0.0, 0.4, 0.0])
    ya = integrate_flight(yb, duration, schedule, MASS, known='landing').takeoff
    back = integrate_flight(ya, duration, schedule, MASS, known='takeoff').landing
    np.testing.assert_allclose(back, yb, atol=1e-9)
