# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Physics behind the emulated servos: an object with ``apply(joint_torques)`` and ``read()``.

``apply`` takes {joint name: torque [N·m]} and advances one control period; ``read`` returns
{joint name: (q [rad], v [rad/s], tau [N·m])}. :class:`StaticPhysics` holds every joint still
(a bench test rig); :class:`SimulatorPhysics` drives a simulator backend of the humanoid
(``rotation_control.sim``: MuJoCo, or the LCP simulator once it is registered there).
"""
import inspect

import numpy as np

from rotation_control.errors import ConfigError, ServoError


class StaticPhysics:
    """Joints held where they are; the applied torque is reported back.

    Tests move joints with :meth:`set_position`.
    """

    def __init__(self, joint_names, q0=None):
        self.q = {n: 0.0 for n in joint_names}
        self.q.update(q0 or {})
        self.v = {n: 0.0 for n in joint_names}
        self.tau = {n: 0.0 for n in joint_names}
        self.steps = 0

    def set_position(self, name, q, v=0.0):
        """Put joint `name` at angle `q` [rad] moving at `v` [rad/s]."""
        self.q[name], self.v[name] = q, v

    def apply(self, joint_torques):
        """Record the torques [N·m]; nothing moves."""
        self.tau.update(joint_torques)
        self.steps += 1

    def read(self):
        """{joint: (q, v, tau)}."""
        return {n: (self.q[n], self.v[n], self.tau[n]) for n in self.q}


class SimulatorPhysics:
    """The servos' joints of a simulator backend with ``step(tau)`` and ``state()``.

    `backend` follows :class:`rotation_control.sim.mujoco_backend.MujocoBackend`: ``state()``
    has `.q` and `.v` in pinocchio order (floating base first, then ``robot.joint_names``), and
    ``step(tau)`` takes the actuated joint torques in ``robot.joint_names`` order.
    """

    def __init__(self, backend, joint_names):
        self.backend = backend
        self.names = list(backend.robot.joint_names)
        missing = sorted(set(joint_names) - set(self.names))
        if missing:
            raise ConfigError(f"servo joints {missing} are not joints of the simulated robot; "
                              f"its joints: {', '.join(self.names)}")
        self.tau = np.zeros(len(self.names))
        self._substep_feedback = 'feedback' in inspect.signature(backend.step).parameters
        self._warm_up()

    def _warm_up(self):
        """One step and back: a JIT-compiled simulator compiles now, not on the first write."""
        start = self.backend.state()
        self.backend.step(self.tau)
        self.backend.reset(start.q, start.v, start.t)

    def apply(self, joint_torques):
        """Step the simulator one control period with these torques (others 0)."""
        self.tau = np.array([joint_torques.get(n, 0.0) for n in self.names])
        self.backend.step(self.tau)

    def snapshot(self):
        """The simulated robot now, as plain data.

        Time `t` [s], base pose `base` (p, quat x y z w), CM `com` [m], joint angles `q` [rad] and
        torques `tau` [N·m] of the last step, in ``robot.joint_names`` order, and the names of the
        contact geometries `touching` the ground.
        """
        import pinocchio as pin
        state = self.backend.state()
        robot = self.backend.robot
        com = pin.centerOfMass(robot.model, robot.data, np.asarray(state.q))
        contacts = self.backend.contact_forces()
        return {'t': round(float(state.t), 9), 'base': np.round(state.q[:7], 6).tolist(),
                'com': np.round(com, 6).tolist(), 'q': np.round(state.q[7:], 6).tolist(),
                'tau': np.round(self.tau, 5).tolist(),
                'touching': [n for n, t in zip(contacts.names, contacts.touching) if t]}

    def apply_law(self, law):
        """Step one control period with the torques `law(state)` of the joint state.

        State = {joint: (q [rad], v [rad/s])} -> {joint: torque [N·m]} (others 0): servos closing
        their own loop. A backend whose ``step`` takes ``feedback`` (MuJoCo) evaluates it at every
        physics substep; others (the LCP simulator, one step per period) once, at the start.
        """
        names, index = self.names, {n: k for k, n in enumerate(self.names)}

        def feedback(q, v):
            torques = law({n: (float(q[k]), float(v[k])) for k, n in enumerate(names)})
            tau = np.zeros(len(names))
            for name, value in torques.items():
                tau[index[name]] = value
            self.tau = tau
            return tau

        if self._substep_feedback:
            self.backend.step(self.tau, feedback=feedback)
        else:
            state = self.backend.state()
            n = len(names)
            self.backend.step(feedback(np.asarray(state.q)[-n:], np.asarray(state.v)[-n:]))

    def read(self):
        """{joint: (q, v, tau)} from the simulator state."""
        state = self.backend.state()
        n = len(self.names)
        q, v = np.asarray(state.q)[-n:], np.asarray(state.v)[-n:]
        tau = getattr(self.backend, 'applied_torque', lambda: self.tau)()
        return {name: (float(q[i]), float(v[i]), float(tau[i]))
                for i, name in enumerate(self.names)}


def make_physics(kind, joint_names, control_dt=None, robot_config='humanoid.yaml', pose='stand'):
    """Return the physics called `kind` ('static', 'mujoco' or 'lcp') for these joints.

    `control_dt` [s] is the period one bus write advances the simulator by (default: the
    stack's control period, ``rotation_control.sim.backend_interface.DEFAULT_CONTROL_DT``). A simulator
    starts at rest in the named `pose` of the robot config, base upright and the lowest point
    on the ground (``RobotModel.standing_configuration``).
    """
    if kind in (None, 'static'):
        return StaticPhysics(joint_names)
    if kind in ('mujoco', 'lcp'):
        backend_class = _backend_class(kind)
        from rotation_control.model import RobotModel
        from rotation_control.sim.backend_interface import DEFAULT_CONTROL_DT
        robot = RobotModel.load(robot_config)
        q0 = robot.standing_configuration(pose)
        backend = backend_class(robot, control_dt or DEFAULT_CONTROL_DT)
        backend.reset(q0)
        return SimulatorPhysics(backend, joint_names)
    raise ConfigError(f"unknown physics '{kind}'; valid choices: static, mujoco, lcp")


def _backend_class(kind):
    try:
        from rotation_control.sim import backend_class
        return backend_class(kind)
    except (ImportError, ConfigError) as exc:
        raise ServoError(f'--physics {kind} is not available yet: no {kind} backend in '
                         f'rotation_control.sim ({exc}); use --physics static or mujoco') from exc
