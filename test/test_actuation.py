# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Dynamixel torque-speed envelope (model/actuator.py) in MuJoCo.

The LCP simulator and the servo emulator, on a one-joint test stand, against the model's own curve
(issue 16).

The stand: a heavy base (its yaw inertia 500 times the disk's) resting on the ground, one
XM430-W350 turning a disk about the vertical, so gravity puts no load on the joint. The joint's
inertia is I = disk + the servo's reflected rotor inertia (armature). The model's curve is the
ODE I w' = tau(w) - d w with tau(w) = clip(command, envelope(w)), integrated here by RK4 at 0.1 ms
(independent of every plant's integrator).

Tolerances (stated once, used everywhere):
* torque at a tick: within TOL_TAU = 1 count of Goal Current + 0.5 % of the stall torque of the
  envelope at the tick's speeds (between the bounds at its start and end speed, since a plant
  reports the mean over its substeps (MuJoCo) or the torque at the step's end speed (LCP));
* speed trajectory against the model's ODE: MuJoCo 1.5 % of the no-load speed (explicit envelope at
  1.85 ms substeps), LCP 4 % (one implicit step of 16.7 ms against a time constant of 0.12 s),
  emulator 2 % (MuJoCo behind it, Present Velocity in counts of 0.024 rad/s);
  (the ODE's time constant is 0.235 s: 14 LCP steps);
* never above the no-load speed: by more than 0.5 % (MuJoCo), 0.5 % (LCP), one velocity count
  (emulator).
"""
import dynamixel_sdk as sdk
import numpy as np
import pytest
import yaml

from rotation_control.model import RobotModel
from rotation_control.model.actuator import ActuatorSet, DynamixelActuator, IdealActuator
from rotation_control.servo import units
from rotation_control.servo import protocol as p
from rotation_control.servo.emulator_process import EmulatorProcess
from rotation_control.sim.lcp.lcp_backend import LcpBackend
from rotation_control.sim.mujoco_backend import MujocoBackend

DT = 1.0 / 60.0
DISK_IZZ = 0.195   # kg m^2; + armature 0.005 = 0.2 (time constant I w0 / tau_s = 0.235 s)

STAND_URDF_TEMPLATE = """<?xml version="1.0"?>
<robot name="stand">
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="20.0"/>
      <inertia ixx="100" ixy="0" ixz="0" iyy="100" iyz="0" izz="100"/></inertial>
    <collision name="base_box"><origin xyz="0 0 0"/><geometry><box size="0.4 0.4 0.1"/></geometry></collision>
  </link>
  <link name="disk">
    <inertial><origin xyz="0 0 0"/><mass value="1.0"/>
      <inertia ixx="{disk_ixx}" ixy="0" ixz="0" iyy="{disk_ixx}" iyz="0" izz="{disk_izz}"/></inertial>
  </link>
  <joint name="spin" type="revolute"><parent link="base"/><child link="disk"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-0.3" upper="300" effort="4.1" velocity="4.817"/>
    <dynamics damping="0.05"/>
  </joint>
</robot>
"""


STAND_URDF = STAND_URDF_TEMPLATE.format(disk_ixx=0.1, disk_izz=DISK_IZZ)


@pytest.fixture(scope='module')
def stand(tmp_path_factory):
    """(robot config path, servo config path) of the one-joint stand."""
    return write_stand(tmp_path_factory.mktemp('stand'), STAND_URDF)


def write_stand(root, urdf):
    """Write the stand's URDF, servo config and robot config under `root`; return the configs."""
    (root / 'stand.urdf').write_text(urdf)
    servos = {'port': '/dev/null', 'baudrate': 4000000, 'protocol': 2.0,
              'joints': {'spin': {'id': 1, 'model': 'XM430-W350', 'direction': 1, 'offset': 0.0,
                                  'operating_mode': 'current'}}}
    (root / 'servos.yaml').write_text(yaml.safe_dump(servos))
    robot = {'urdf': str(root / 'stand.urdf'), 'root_link': 'base',
             'servos': str(root / 'servos.yaml'), 'friction': 0.8, 'contacts': ['base_box'],
             'feet': {'left': 'base', 'right': 'base'},
             'actuators': {'supply_voltage': 12.0, 'default': 'auto'},
             'poses': {'stand': {'spin': 0.0}, 'stall': {'spin': -0.3}}}
    (root / 'robot.yaml').write_text(yaml.safe_dump(robot))
    return root / 'robot.yaml', root / 'servos.yaml'


def test_a_light_joint_stays_on_the_back_emf_line_within_one_lcp_step(tmp_path):
    """The LCP step keeps a light joint's torque on the back-EMF line.

    A joint so light (6e-3 kg m^2 with the armature) that one 16.7 ms step at 70 % of the
    stall torque (inside the envelope at rest) would carry it to 8 rad/s, far past its no-load
    speed: the LCP step predicts the end speed and keeps the torque on the back-EMF line, so it
    never passes w0 (without the prediction the first step ends at 8 rad/s).
    """
    light = RobotModel.load(str(write_stand(tmp_path, STAND_URDF_TEMPLATE.format(
        disk_ixx=0.001, disk_izz=0.001))[0]))
    command = 0.7 * light.actuators.stall_torque[0]
    _, _, w_end, tau = run_plant(LcpBackend(light, DT), light, [command] * 30)
    w0 = light.actuators.speed_limit[0]
    assert w_end.max() <= 1.005 * w0
    assert w_end[-1] >= 0.99 * w0      # the line meets the friction d w exactly at w0
    assert np.all(tau <= command + 1e-12)


@pytest.fixture(scope='module')
def robot(stand):
    return RobotModel.load(str(stand[0]))


def inertia(robot):
    return DISK_IZZ + robot.armature[0]


def model_speed(robot, command, t_end, w0=0.0, dt=1e-4):
    """The model's ODE, I w' = clip(command, envelope(w)) - d w, by RK4: (t, w, tau)."""
    act, inert, d = robot.actuators, inertia(robot), robot.damping[0]
    cmd = np.array([command])

    def rate(w):
        return (act.clip(cmd, np.array([w]))[0] - d * w) / inert

    n = int(round(t_end / dt))
    ws, w = [w0], w0
    for _ in range(n):
        k1 = rate(w)
        k2 = rate(w + 0.5 * dt * k1)
        k3 = rate(w + 0.5 * dt * k2)
        k4 = rate(w + dt * k3)
        w += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6
        ws.append(w)
    t = np.arange(n + 1) * dt
    return t, np.array(ws)


def run_plant(backend, robot, commands, pose='stand'):
    """Step `backend` with one command per tick from rest in `pose`: (t, w_start, w_end, tau)."""
    backend.reset(robot.standing_configuration(pose))
    t, w0, w1, tau = [], [], [], []
    for command in commands:
        state = backend.state()
        backend.step(np.array([command]))
        t.append(state.t)
        w0.append(state.v[6])
        w1.append(backend.state().v[6])
        tau.append(backend.applied_torque()[0])
    return tuple(np.array(x) for x in (t, w0, w1, tau))


def tol_tau(robot):
    return robot.torque_resolution[0] + 0.005 * robot.actuators.stall_torque[0]


def assert_on_envelope(robot, w_start, w_end, tau, ticks):
    """At each tick of `ticks`, tau lies on the envelope between its start and end speeds."""
    act = robot.actuators
    tol = tol_tau(robot)
    for k in ticks:
        lo_a, hi_a = act.bounds(np.array([w_start[k]]))
        lo_b, hi_b = act.bounds(np.array([w_end[k]]))
        edge = (min(hi_a[0], hi_b[0]), max(hi_a[0], hi_b[0])) if tau[k] > 0 else \
            (min(lo_a[0], lo_b[0]), max(lo_a[0], lo_b[0]))
        assert edge[0] - tol <= tau[k] <= edge[1] + tol, (k, w_start[k], w_end[k], tau[k], edge)


# --- the model itself ------------------------------------------------------------------------
def test_the_model_is_the_datasheet_line_and_the_current_limit(robot):
    """Constants from the datasheet.

    Stall torque at w = 0, zero net torque at w0, the back-EMF slope tau_s / w0 of the net output
    torque, braking capped by the Current Limit's torque.
    """
    act = robot.actuators
    assert act.kinds == ('dynamixel',)
    ts, w0 = 4.1, 4.817
    kt = 4.1 / 2.3
    tau_i = 1193 * 0.00269 * kt
    assert act.stall_torque[0] == pytest.approx(ts)
    assert act.speed_limit[0] == pytest.approx(w0)
    assert act.command_limit[0] == pytest.approx(tau_i)
    for w in np.linspace(0, w0, 6):
        hi = act.bounds(np.array([w]))[1][0]
        assert act.output_torque(hi, w) == pytest.approx(ts * (1 - w / w0), abs=1e-12)
    for w in np.linspace(3.0, 8.0, 6):   # at speed, braking is the current limit's
        assert act.bounds(np.array([w]))[0][0] == pytest.approx(-tau_i)
        assert act.bounds(np.array([-w]))[1][0] == pytest.approx(tau_i)
    lo = act.bounds(np.array([1.0]))[0][0]   # slower: the braking line -tau_s - k w
    assert lo == pytest.approx(-ts - act.slope[0] * 1.0)


def test_supply_voltage_scales_stall_torque_and_no_load_speed_not_the_slope():
    facts = {'stall_torque': 4.1, 'stall_current': 2.3, 'no_load_speed': 4.817,
             'current_unit': 0.00269, 'current_limit': 1193}
    a12 = DynamixelActuator.from_datasheet(facts, 12.0)
    a10 = DynamixelActuator.from_datasheet(facts, 10.0)
    assert a10.stall_torque == pytest.approx(4.1 * 10 / 12)
    assert a10.no_load_speed == pytest.approx(4.817 * 10 / 12)
    slope = a12.stall_torque / a12.no_load_speed
    assert a10.stall_torque / a10.no_load_speed == pytest.approx(slope)


def test_ideal_actuator_gives_effort_until_its_velocity_limit():
    act = ActuatorSet([IdealActuator(effort=30.0, velocity_limit=8.0)])
    assert act.bounds(np.array([7.9])) == (pytest.approx([-30.0]), pytest.approx([30.0]))
    lo, hi = act.bounds(np.array([8.0]))
    assert hi[0] == 0.0 and lo[0] == -30.0
    assert act.clip(np.array([30.0]), np.array([9.0]))[0] == 0.0


def test_humanoid_joints_are_dynamixels_with_their_models_figures():
    humanoid = RobotModel.load()
    assert set(humanoid.actuators.kinds) == {'dynamixel'}
    knee = humanoid.joint_index('l_knee')
    assert humanoid.actuators.speed_limit[knee] == pytest.approx(3.142)
    assert humanoid.actuators.command_limit[knee] == pytest.approx(2047 * 0.00269 * 10.6 / 4.4)


def test_a_joint_without_servo_config_is_ideal_and_bad_choices_are_refused(stand, tmp_path):
    data = yaml.safe_load(stand[0].read_text())
    del data['servos']
    del data['actuators']
    (tmp_path / 'r.yaml').write_text(yaml.safe_dump(data))
    robot = RobotModel.load(str(tmp_path / 'r.yaml'))
    assert robot.actuators.kinds == ('ideal',)
    assert robot.actuators.speed_limit[0] == pytest.approx(4.817)
    from rotation_control.errors import RotationControlError
    data['actuators'] = {'joints': {'spin': 'dynamixel'}}
    (tmp_path / 'r.yaml').write_text(yaml.safe_dump(data))
    with pytest.raises(RotationControlError, match='servo config names no model'):
        RobotModel.load(str(tmp_path / 'r.yaml'))
    data['actuators'] = {'default': 'stepper'}
    (tmp_path / 'r.yaml').write_text(yaml.safe_dump(data))
    with pytest.raises(RotationControlError, match='valid choices: auto, dynamixel, ideal'):
        RobotModel.load(str(tmp_path / 'r.yaml'))


# --- the plants --------------------------------------------------------------------------------
PLANTS = {'mujoco': (MujocoBackend, 0.015), 'lcp': (LcpBackend, 0.04)}


@pytest.fixture(scope='module', params=sorted(PLANTS))
def plant(request, robot):
    cls, speed_tol = PLANTS[request.param]
    return request.param, cls(robot, DT), speed_tol


def speed_up(plant, robot, seconds=2.5):
    name, backend, _ = plant
    full = robot.actuators.command_limit[0]
    return run_plant(backend, robot, [full] * int(round(seconds / DT)))


def test_full_command_from_rest_reaches_and_never_exceeds_the_no_load_speed(plant, robot):
    name, backend, speed_tol = plant
    t, w_start, w_end, tau = speed_up(plant, robot)
    w0 = robot.actuators.speed_limit[0]
    assert w_end.max() <= 1.005 * w0, name
    assert w_end[-1] >= 0.99 * w0, name           # 10 time constants: at the no-load speed
    tm, wm = model_speed(robot, robot.actuators.command_limit[0], t[-1] + DT)
    model_at = np.interp(t + DT, tm, wm)
    assert np.abs(w_end - model_at).max() <= speed_tol * w0, name
    ticks = np.linspace(0, 40, 8).astype(int)   # >= 5 points along the curve
    assert_on_envelope(robot, w_start, w_end, tau, ticks)


def test_at_stall_the_joint_gives_the_stall_torque(plant, robot):
    """The joint pushed into its lower limit at full command: speed 0, torque -tau_s."""
    name, backend, _ = plant
    full = robot.actuators.command_limit[0]
    t, w_start, w_end, tau = run_plant(backend, robot, [-full] * 30, pose='stall')
    for k in range(20, 30):     # after the first contact with the limit: >= 5 points
        assert abs(w_end[k]) < 0.01
        assert tau[k] == pytest.approx(-robot.actuators.stall_torque[0], abs=tol_tau(robot)), name


def test_braking_at_speed_gives_the_current_limited_torque(plant, robot):
    """Spun up to the no-load speed, then full reverse command.

    The Current Limit's torque while fast, then the braking line; the speed follows the model's
    ODE.
    """
    name, backend, speed_tol = plant
    full = robot.actuators.command_limit[0]
    up = int(round(2.0 / DT))
    t, w_start, w_end, tau = run_plant(backend, robot, [full] * up + [-full] * 20)
    act = robot.actuators
    # above (tau_I - tau_s) / k = 2.02 rad/s the braking line lies beyond the Current Limit
    fast = [k for k in range(up, up + 20) if w_end[k] > (act.cap[0] - act.peak[0]) / act.slope[0]]
    assert len(fast) >= 5, (name, w_end[up:up + 20])
    for k in fast:
        assert tau[k] == pytest.approx(-act.cap[0], abs=tol_tau(robot)), name
    assert_on_envelope(robot, w_start, w_end, tau, range(up, up + 20))
    tm, wm = model_speed(robot, -full, 20 * DT, w0=w_start[up])
    model_at = np.interp(t[up:up + 20] - t[up] + DT, tm, wm)
    assert np.abs(w_end[up:up + 20] - model_at).max() <= speed_tol * act.speed_limit[0], name


# --- the emulator ------------------------------------------------------------------------------
def emulator_speed_up(stand, tmp_path, physics, counts, ticks):
    """Goal Current `counts` per Sync Write through dynamixel-sdk: (w, tau) read back per tick."""
    robot_yaml, servos_yaml = stand
    with EmulatorProcess(str(servos_yaml), tmp_path / 'ttyDXL', physics=physics,
                         robot=str(robot_yaml), pose='stand', return_delay=0) as emu:
        port = sdk.PortHandler(emu.path)
        assert port.openPort() and port.setBaudRate(4_000_000)
        ph = sdk.PacketHandler(2.0)
        assert ph.write1ByteTxRx(port, 1, 64, 1)[0] == sdk.COMM_SUCCESS   # torque on
        ws, taus = [], []
        for c in counts[:ticks]:
            group = sdk.GroupSyncWrite(port, ph, 102, 2)
            group.addParam(1, list(p.le(int(c), 2)))
            assert group.txPacket() == sdk.COMM_SUCCESS
            emu.call('physics', 'read')   # the emulator has stepped its physics for the write
            vel, cur = read(ph.read4ByteTxRx, port, 128), read(ph.read2ByteTxRx, port, 126)
            vel = vel - (1 << 32) if vel >= 1 << 31 else vel
            cur = cur - (1 << 16) if cur >= 1 << 15 else cur
            ws.append(vel)
            taus.append(cur)
        port.closePort()
    return np.array(ws), np.array(taus)


def read(method, port, address, attempts=5):
    """A register of servo 1 read with dynamixel-sdk.

    Retried on a reply timeout (a loaded machine can delay the emulator's reply past the SDK's
    short packet timeout).
    """
    for _ in range(attempts):
        value, result, _ = method(port, 1, address)
        if result == sdk.COMM_SUCCESS:
            return value
    raise AssertionError(f'no reply to a read of address {address}: {result}')


@pytest.fixture(scope='module')
def emulated(stand, robot, tmp_path_factory):
    """The emulator (MuJoCo physics) at full Goal Current for 2.5 s: (w [rad/s], tau [N m])."""
    servos = load_servos(stand)
    joint = servos.joints[0]
    limit = joint.model.current_limit
    n = int(round(2.5 / DT))
    ws, cur = emulator_speed_up(stand, tmp_path_factory.mktemp('bus'), 'mujoco',
                                [limit] * n, n)
    w = np.array([units.velocity_to_rad_s(int(x)) * joint.direction for x in ws])
    tau = np.array([units.current_to_torque(int(x), joint.model, joint.direction) for x in cur])
    return w, tau


def load_servos(stand):
    from rotation_control.servo.config import load_bus_config
    return load_bus_config(str(stand[1]))


def test_emulator_present_velocity_reaches_but_never_exceeds_the_no_load_speed(robot, emulated):
    w, tau = emulated
    w0 = robot.actuators.speed_limit[0]
    count = units.velocity_to_rad_s(1)
    assert w.max() <= w0 + count
    assert w[-1] >= 0.99 * w0 - count
    t = (np.arange(len(w)) + 1) * DT
    tm, wm = model_speed(robot, robot.actuators.command_limit[0], t[-1])
    assert np.abs(w - np.interp(t, tm, wm)).max() <= 0.02 * w0
    # Present Current is the envelope's torque (in counts) along the curve, at >= 5 points
    act = robot.actuators
    for k in np.linspace(1, 40, 8).astype(int):
        hi = act.bounds(np.array([[w[k - 1]], [w[k]]]))[1][:, 0]
        assert hi.min() - 2 * tol_tau(robot) <= tau[k] <= hi.max() + 2 * tol_tau(robot)


def test_the_three_plants_agree_on_the_same_speed_up(plant, robot, emulated):
    """MuJoCo, the LCP simulator and the emulator.

    The same speed and torque trajectory of the full-command speed-up, speed within 5 % of w0 and
    torque within 10 % of the stall torque.
    """
    name, backend, _ = plant
    t, w_start, w_end, tau = speed_up(plant, robot)
    w_emu, tau_emu = emulated
    w0, ts = robot.actuators.speed_limit[0], robot.actuators.stall_torque[0]
    assert np.abs(w_end - w_emu).max() <= 0.05 * w0, name
    assert np.abs(tau - tau_emu).max() <= 0.1 * ts, name
