# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""What the hardware node drives: a simulator stepped in time, or the servo bus.

No rclpy here.

Both give one :class:`Reading` per tick in the robot's joint order; the simulated one adds
ground truth (base state, contacts) and a simulated IMU.
"""
from dataclasses import dataclass

import numpy as np

from rotation_control.errors import ConfigError
from rotation_control.nodes.conversions import quat_to_matrix, seconds_to_ns


@dataclass(frozen=True)
class Reading:
    """One tick of measurements.

    Attributes:
        stamp_ns: time of the reading [ns] (simulated time in simulation).
        q: joint angles [rad], shape (na,); v: joint rates [rad/s]; tau: torques applied [N m].
        base_q: base pose (p, quat x y z w), shape (7,), ground truth; None on hardware.
        base_v: base twist in the base frame, shape (6,), ground truth; None on hardware.
        imu: (quat x y z w, angular velocity [rad/s], specific force [m/s^2]), base frame, or None.
        contacts: core ContactForces, or None.
    """

    stamp_ns: int
    q: np.ndarray
    v: np.ndarray
    tau: np.ndarray
    base_q: np.ndarray = None
    base_v: np.ndarray = None
    imu: tuple = None
    contacts: object = None


class SimPlant:
    """A core SimBackend seen as hardware: ``reading()`` then ``step(tau)`` each tick."""

    simulated = True

    def __init__(self, robot, backend):
        self.robot, self.backend = robot, backend
        self.control_dt = backend.control_dt
        self._tau = np.zeros(robot.na)
        self._v_world_prev = self._v_world_now = None

    def reset(self, q, v):
        """Put the simulator in state (q, v) at t = 0."""
        self.backend.reset(q, v)
        self._tau = np.zeros(self.robot.na)
        self._v_world_prev = self._v_world_now = None

    def reading(self, contacts=True):
        """The state now, with the IMU's specific force from the change of base velocity.

        ``contacts=False`` leaves the contact forces out (None), for a tick nobody reads them.
        """
        s = self.backend.state()
        R = quat_to_matrix(s.q[3:7])
        v_world = R @ s.v[:3]
        self._v_world_now = v_world  # the base velocity step() starts from, until it steps
        accel = np.zeros(3) if self._v_world_prev is None else (
            (v_world - self._v_world_prev) / self.control_dt)
        specific_force = R.T @ (accel - self.robot.gravity)
        return Reading(stamp_ns=seconds_to_ns(s.t), q=s.q[7:].copy(), v=s.v[6:].copy(),
                       tau=self._tau.copy(), base_q=s.q[:7].copy(), base_v=s.v[:6].copy(),
                       imu=(s.q[3:7].copy(), s.v[3:6].copy(), specific_force),
                       contacts=self.backend.contact_forces() if contacts else None)

    def contact_forces(self):
        """The core ContactForces now."""
        return self.backend.contact_forces()

    def step(self, tau, command=None):
        """Apply torques `tau` [N m] for one control period."""
        if self._v_world_now is None:   # no reading since the last step
            before = self.backend.state()
            self._v_world_now = quat_to_matrix(before.q[3:7]) @ before.v[:3]
        self._v_world_prev, self._v_world_now = self._v_world_now, None
        self.backend.step(tau)
        self._tau = getattr(self.backend, 'applied_torque', lambda: np.asarray(tau))()

    def close(self):
        """Release the simulator."""
        self.backend.close()


class ServoPlant:
    """The servo bus through :class:`rotation_control.servo.driver.ServoDriver`.

    A tick reads the joints (:meth:`read`), then writes the command (:meth:`write`), both in the
    robot's joint order (mapped to the driver's by name); :meth:`tick` does both at once.
    """

    simulated = False

    def __init__(self, robot, driver):
        self.robot, self.driver = robot, driver
        names = [j.name for j in driver.joints]
        missing = sorted(set(robot.joint_names) - set(names))
        if missing:
            raise ConfigError(f"the servo config has no servo for joints {', '.join(missing)}")
        self._to_robot = np.array([names.index(n) for n in robot.joint_names])
        self._to_bus = np.array([robot.joint_names.index(n) for n in names])
        self.last = None

    def activate(self):
        """Torque on, from the present positions (the driver's activate)."""
        self.driver.activate()

    def deactivate(self):
        """Torque off, port kept open."""
        from rotation_control.servo.driver import State
        if self.driver.state in (State.ACTIVE, State.SAFE):
            self.driver.deactivate()

    def tick(self, tau, position=None, velocity=None, gains=None):
        """Read, then write torques and, for position loops, targets (see :meth:`write`)."""
        result = self.read()
        return self.write(tau, position, velocity, gains) if result.reason == 'pending' else result

    def read(self):
        """Read the joints (the driver's read); :meth:`reading` has them. Returns TickResult."""
        self.last = self.driver.read()
        return self.last

    def write(self, tau, position=None, velocity=None, gains=None):
        """Write torques and, for position loops, targets after :meth:`read`.

        Targets [rad, rad/s] with `gains` (kp [N m/rad], kd [N m s/rad]), all in the robot's order;
        `tau` None writes nothing. Returns TickResult.
        """
        from rotation_control.servo.command_encoding import Command

        def bus(values):
            return None if values is None else np.asarray(values, dtype=float)[self._to_bus]

        kp, kd = (None, None) if gains is None else gains
        cmd = None if tau is None else Command(tau=bus(tau), q=bus(position), v=bus(velocity),
                                               kp=bus(kp), kd=bus(kd))
        return self.driver.write(cmd)

    def reading(self):
        """The last reading in the robot's order, or None when the bus failed."""
        r = None if self.last is None else self.last.reading
        if r is None:
            return None
        return Reading(stamp_ns=seconds_to_ns(r.t), q=r.q[self._to_robot], v=r.v[self._to_robot],
                       tau=r.tau[self._to_robot])

    def close(self):
        """Torque off and close the port."""
        self.driver.shutdown()


def make_plant(robot, backend, control_dt, servo_config='servos.yaml', port='', baudrate=0,
               operating_mode='', perturb=''):
    """A SimPlant for ``mujoco``/``lcp``, a ServoPlant (configured) for ``dynamixel``.

    `port`, `baudrate` and every servo's `operating_mode` override the bus config when set;
    `perturb`, a perturbation spec (:mod:`rotation_control.sim.perturbation`), perturbs a simulated
    plant.
    """
    if backend == 'dynamixel' and perturb:
        raise ConfigError('perturb applies to a simulated plant (backend mujoco or lcp), not to '
                          "the servo bus; leave it '' with backend dynamixel")
    if backend == 'dynamixel':
        try:
            from rotation_control.servo.config import load_bus_config
            from rotation_control.servo.driver import ServoDriver
        except ImportError as exc:
            raise ConfigError(f'backend dynamixel needs rotation_control.servo.driver, which does '
                              f'not import here ({exc}); install the servo extras or choose a '
                              'simulator (mujoco, lcp)') from exc
        from dataclasses import replace

        from rotation_control.servo.config import MODES
        config = load_bus_config(servo_config)
        if port or baudrate:
            config = replace(config, **({'port': port} if port else {}),
                             **({'baudrate': int(baudrate)} if baudrate else {}))
        if operating_mode:
            if operating_mode not in MODES:
                from rotation_control.errors import unknown_choice
                raise unknown_choice('operating_mode', operating_mode, MODES)
            config = replace(config, joints=tuple(replace(j, mode=MODES[operating_mode])
                                                  for j in config.joints))
        driver = ServoDriver(config)
        driver.configure()
        return ServoPlant(robot, driver)
    from rotation_control.sim import make_backend
    if perturb:
        from rotation_control.sim.perturbation import Perturbation
        perturbation = Perturbation.realize(perturb, robot)
        return SimPlant(robot, perturbation.make_backend(backend, robot, control_dt=control_dt))
    return SimPlant(robot, make_backend(backend, robot, control_dt=control_dt))
