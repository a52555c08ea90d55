# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`hardware_interface`: the robot (a simulator or the servo bus) as a lifecycle node.

configure: load the robot and the backend (open the port); activate: start ticking; deactivate:
stop ticking and leave the robot on the safe command; cleanup: release the backend.

Simulation (``lockstep: true``): the node owns ``/clock`` and steps only when the command for the
current tick (stamped with that tick's state) has arrived; after ``command_timeout`` [s] of wall
time without one it logs a warning, applies the safe command (joint damping), reports it on
``/diagnostics`` and steps. Before the first command ever it re-publishes the current tick instead
(the graph is still connecting). Free-running (hardware, or ``lockstep: false``): a fixed-rate loop
with deadline accounting; each tick applies the newest valid command if it is at most
``stale_ticks - 1`` ticks old, else the safe command. On the servo bus a tick reads the joints,
publishes them, and waits until ``write_at`` of its period for the command computed from that
reading; it writes that one, or if it came too late the newest valid one (a read-to-write latency
of the pipeline's own instead of a whole period). A tick only reads (arming) until ``arm_ticks``
ticks in a row had a command in time (computed from their reading or the one before): the servos
keep what torque-on left them (goal current 0, or goal position = present position), so the first
command written is the controller's for the present pose, from a pipeline that has shown it keeps
up. Malformed commands are rejected and counted
(see :mod:`rotation_control.nodes.command_checks`), never applied.

Servos in current-based position mode get the command's position and velocity targets with the
gains last received on ``/joint_command_gains`` (latched; the driver writes them to the servos'
gain registers when they change), and as the safe command the present angles at rest: the
loop then makes -kd v, joint damping. The simulators' actuators are torque sources: they apply
the torques and ignore targets and gains.
"""
import collections
import json
import threading
import time

from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from rotation_control.errors import RotationControlError
from rotation_control.nodes import conversions as cv
from rotation_control.nodes import qos
from rotation_control.nodes.command_checks import (CommandRejected, check_tick, parse_command,
                                                   parse_gains, safe_torque)
from rotation_control.nodes.free_running_loop import FreeRunningLoop
from rotation_control.nodes.hardware_parameters import PARAMETERS, check_parameter
from rotation_control.nodes.hardware_reporting import HardwareReporting
from rotation_control.nodes.node_spin import Parameters


class HardwareInterface(FreeRunningLoop, HardwareReporting, LifecycleNode):
    """The robot behind /joint_states, /imu/data, /clock and /joint_commands."""

    def __init__(self, **kwargs):
        super().__init__('hardware_interface', **kwargs)
        self.p = Parameters(self, PARAMETERS, check=check_parameter)   # self.p(name): floats as floats
        self._validate_all()
        self.group = MutuallyExclusiveCallbackGroup()
        self.robot = self.plant = None
        self._robot_damping = 0.0   # the robot's fallback_damping, from on_configure
        self.active = self.lockstep = False
        self.loop_error = ''
        self.reading = None
        self.armed, self._in_time = False, 0
        self.tick = 0
        self.counts = collections.Counter()
        self.latency = collections.deque(maxlen=100000)
        self.step_walls = collections.deque(maxlen=100000)  # lockstep: wall time of each step [s]
        self.source = 'none'
        self.gains = None     # (kp [N m/rad], kd [N m s/rad]) from /joint_command_gains
        self._lock = threading.Lock()
        self._command_arrived = threading.Condition(self._lock)   # the bus tick waits on it
        self._latest = None
        self._thread = None
        self._timeout_timer = self._diag_timer = self._start_timer = None
        self._created = time.monotonic()

    # -- parameters ----------------------------------------------------------------------------
    def _validate_all(self):
        for name in PARAMETERS:
            problem = check_parameter(name, self.p(name))
            if problem:
                raise RotationControlError(f'hardware_interface: {problem}')

    # -- lifecycle -----------------------------------------------------------------------------
    def on_configure(self, state):
        """Load the robot and the backend; create publishers; latch /robot_description."""
        from rotation_control.model import RobotModel
        from rotation_control.nodes.plants import make_plant
        try:
            self.robot = RobotModel.load(self.p('robot'))
            from rotation_control.control.wbc_controller import robot_settings
            self._robot_damping = robot_settings(self.robot)['fallback_damping']
            self.dt = 1.0 / self.p('control_rate')
            self.plant = self._make_plant(make_plant)
            if self.plant.simulated:
                from rotation_control.behaviors import make_behavior
                q, v = make_behavior(self.p('behavior'), self.robot).initial_state()
                self.plant.reset(q, v)
        except RotationControlError as exc:
            self.get_logger().error(f"configure failed: {' '.join(str(exc).split())}")
            return TransitionCallbackReturn.FAILURE
        perturbation = getattr(getattr(self.plant, 'backend', None), 'perturbation', None)
        if perturbation is not None:
            self.get_logger().info(f'perturbed plant: {json.dumps(perturbation.meta(self.robot))}')
        self.lockstep = self.plant.simulated and self.p('lockstep')
        self._create_interfaces()
        if self.p('publish_robot_description'):
            self.description_pub.publish(String(data=self.robot.urdf_text))
        self.get_logger().info(
            f"configured: backend {self.p('backend')}, {self.robot.na} joints, "
            f"{self.p('control_rate'):g} Hz, {'lockstep' if self.lockstep else 'free-running'}")
        return TransitionCallbackReturn.SUCCESS

    def _make_plant(self, make_plant):
        """The backend.

        A servo bring-up that fails is retried (``configure_attempts``) from a freshly opened port:
        a reply that came late on a busy bus is then gone.
        """
        from rotation_control.errors import ServoError
        attempts = self.p('configure_attempts') if self.p('backend') == 'dynamixel' else 1
        for attempt in range(1, attempts + 1):
            try:
                return make_plant(self.robot, self.p('backend'), self.dt, self.p('servo_config'),
                                  self.p('port'), self.p('baudrate'), self.p('operating_mode'),
                                  perturb=self.p('perturb'))
            except ServoError as exc:
                if attempt == attempts:
                    raise
                self.counts['configure_retries'] += 1
                self.get_logger().warning(f'servo bring-up attempt {attempt} of {attempts} '
                                          f'failed, retrying: {exc}')
                time.sleep(0.2)

    def _create_interfaces(self):
        def pub(msg_type, topic, profile):
            return self.create_publisher(msg_type, topic, profile,
                                         event_callbacks=qos.quiet_publisher())
        self.joint_pub = pub(JointState, '/joint_states', qos.STATE)
        self.applied_pub = pub(JointState, '~/applied_command', qos.STATE)
        self.description_pub = pub(String, '/robot_description', qos.LATCHED)
        from diagnostic_msgs.msg import DiagnosticArray
        self.diag_pub = pub(DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS)
        if self.plant.simulated:
            from nav_msgs.msg import Odometry
            from sensor_msgs.msg import Imu
            self.clock_pub = pub(Clock, '/clock', qos.CLOCK)
            self.imu_pub = pub(Imu, '/imu/data', qos.STATE)
            if self.p('publish_ground_truth'):
                self.truth_pub = pub(Odometry, '/ground_truth/odom', qos.STATE)
                self.contacts_pub = pub(String, '/ground_truth/contacts', qos.STATE)
        self.create_subscription(JointState, '/joint_commands', self._on_command, qos.STATE,
                                 callback_group=self.group,
                                 event_callbacks=qos.quiet_subscription())
        self.create_subscription(JointState, '/joint_command_gains', self._on_gains, qos.LATCHED,
                                 callback_group=self.group)

    def on_activate(self, state):
        """Servo bus: torque on from the present positions. Then start ticking."""
        if not self.plant.simulated:
            try:
                self.plant.activate()
            except RotationControlError as exc:
                self.get_logger().error(f'activate failed: {exc}')
                return TransitionCallbackReturn.FAILURE
            self.get_logger().info('servo bus: torque on from the present positions')
        self.loop_error = ''
        self.active = True
        self.reading = None
        self.tick = 0
        self.seen_command = False
        self.armed = self.plant.simulated
        self._in_time = 0
        self.wall_start = self.sim_start = None
        self._diag_timer = self.create_timer(self.p('diagnostics_period'),
                                             self.publish_diagnostics, callback_group=self.group)
        waiting = [n.strip() for n in self.p('start_after').split(',') if n.strip()]
        if waiting:   # e.g. the recorder: ticks published before it subscribed would be lost
            deadline = time.monotonic() + self.p('start_timeout')
            self._start_timer = self.create_timer(
                0.02, lambda: self._start_when_subscribed(waiting, deadline),
                callback_group=self.group)
        else:
            self._start_ticking()
        self.get_logger().info('active')
        return TransitionCallbackReturn.SUCCESS

    def _start_when_subscribed(self, names, deadline):
        """Start ticking once every node in `names` subscribes to /joint_states (or at deadline)."""
        subscribed = {info.node_name for info in self.get_subscriptions_info_by_topic('/joint_states')}
        missing = [n for n in names if n not in subscribed]
        if missing and time.monotonic() < deadline:
            return
        self.destroy_timer(self._start_timer)
        self._start_timer = None
        if missing:
            self.get_logger().warning(f"start_after: {', '.join(missing)} did not subscribe to "
                                      f"/joint_states within {self.p('start_timeout')} s; starting")
        if self.active:
            self._start_ticking()

    def _start_ticking(self):
        """Lockstep: publish the first tick and watch for commands; else start the loop."""
        if self.lockstep:
            self._publish_tick()
            self._timeout_timer = self.create_timer(self.p('command_timeout'), self._on_timeout,
                                                    callback_group=self.group)
        else:
            self._latest = None
            self._thread = threading.Thread(target=self._free_run, daemon=True)
            self._thread.start()

    def on_deactivate(self, state):
        """Stop ticking; the robot is left on the safe command (servo bus: torque off)."""
        self._stop()
        if self.plant is not None and not self.plant.simulated:
            self.plant.deactivate()
        return TransitionCallbackReturn.SUCCESS

    def on_cleanup(self, state):
        """Release the backend (close the port)."""
        self._release()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state):
        """Stop and release."""
        self._stop()
        self._release()
        return TransitionCallbackReturn.SUCCESS

    def safe_damping(self):
        """d [N m s/rad] of the safe command: the parameter, or the robot's when it is -1."""
        damping = self.p('safe_damping')
        return self._robot_damping if damping < 0 else damping

    def close(self):
        """Process exit: stop, write statistics, release (idempotent)."""
        self._stop()
        self._write_stats()
        self._release()

    def _stop(self):
        if not self.active:
            return
        self.active = False
        if self._thread is not None:
            self._thread.join(timeout=2.0)
            self._thread = None
        for timer in (self._timeout_timer, self._diag_timer, self._start_timer):
            if timer is not None:
                self.destroy_timer(timer)
        self._timeout_timer = self._diag_timer = self._start_timer = None
        if self.plant is not None and not self.plant.simulated and self.reading is not None:
            self.plant.tick(safe_torque(self.reading.v, self.safe_damping(),
                                        self.robot.effort_limit))

    def _release(self):
        if self.plant is not None:
            self.plant.close()
            self.plant = None

    # -- commands ------------------------------------------------------------------------------
    def _on_command(self, msg):
        if not self.active or self.reading is None:
            return
        received = time.perf_counter()
        try:
            cmd = parse_command(msg, self.robot.joint_names, cv.stamp_ns(msg.header.stamp))
            if self.lockstep:
                check_tick(cmd, self.reading.stamp_ns)
        except CommandRejected as exc:
            self.counts[f'rejected_{exc.reason}'] += 1
            self.get_logger().warning(f'rejected command ({exc.reason}): {exc}',
                                      throttle_duration_sec=1.0)
            return
        self.counts['valid_commands'] += 1
        if not self.seen_command:
            self.seen_command = True
            self.wall_start, self.sim_start = time.perf_counter(), self.reading.stamp_ns
        if self.lockstep:
            self.latency.append(received - self._published_at)
            self._step(cmd.tau, 'controller')
        else:
            with self._lock:
                self._latest = cmd
                self._command_arrived.notify_all()

    def _on_gains(self, msg):
        try:
            gains = parse_gains(msg, self.robot.joint_names)
        except CommandRejected as exc:
            self.counts[f'rejected_gains_{exc.reason}'] += 1
            self.get_logger().warning(f'rejected gains ({exc.reason}): {exc}; keeping '
                                      f"{'the last ones' if self.gains else 'none'}")
            return
        self.counts['gains_received'] += 1
        with self._lock:
            self.gains = gains
        self.get_logger().info(f'position-loop gains received: kp {min(gains[0]):g}..'
                               f'{max(gains[0]):g} N m/rad, kd {min(gains[1]):g}..'
                               f'{max(gains[1]):g} N m s/rad')

    def _on_timeout(self):
        if not self.seen_command:
            self._publish_tick()  # still connecting: offer the same tick again
            return
        self.counts['timeouts'] += 1
        self._step(self._safe(), 'safe')

    def _safe(self):
        return safe_torque(self.reading.v, self.safe_damping(), self.robot.effort_limit)

    def _note_source(self, source, stale_ticks):
        if source == self.source:
            return
        previous, self.source = self.source, source
        if source == 'safe':
            self.counts['fallbacks'] += 1
            self.counts['last_fallback_ticks'] = stale_ticks
            self.get_logger().warning(
                f't = {self.reading.stamp_ns * 1e-9:.4f} s: no valid command for this tick '
                f'(after {stale_ticks} tick(s) without one); applying the safe command '
                f"(joint damping {self.safe_damping():g} N m s/rad)")
        elif previous == 'safe':
            self.counts['resumes'] += 1
            self.get_logger().info(f't = {self.reading.stamp_ns * 1e-9:.4f} s: commands are back; '
                                   'resuming the controller')
        self.publish_diagnostics()

    # -- lockstep ------------------------------------------------------------------------------
    def _step(self, tau, source):
        if self.wall_start is not None:
            self.step_walls.append(time.perf_counter() - self.wall_start)
        self._note_source(source, 1)
        self._apply(tau, source)
        self._publish_tick()
        self._timeout_timer.reset()

    def _apply(self, tau, source):
        self.counts[f'ticks_{source}'] += 1
        qos.publish_if_heard(self.applied_pub, lambda: cv.joint_state(
            self.reading.stamp_ns, self.robot.joint_names, (), (), tau))
        if self.plant.simulated:
            self.plant.step(tau)
        self.tick += 1

    def _publish_tick(self):
        """Publish the tick: what the estimator waits for first, then the rest."""
        r = self.reading = self.plant.reading(contacts=False)
        ns = r.stamp_ns
        frame, base = self.p('odom_frame'), self.p('base_frame')
        self._published_at = time.perf_counter()
        if self.p('publish_ground_truth'):
            self.truth_pub.publish(cv.odometry(ns, r.base_q, r.base_v, frame, base))
        self.joint_pub.publish(cv.joint_state(ns, self.robot.joint_names, r.q, r.v, r.tau))
        self.clock_pub.publish(Clock(clock=cv.stamp(ns)))
        imu_frame = self.p('imu_frame')
        qos.publish_if_heard(self.imu_pub, lambda: cv.imu(ns, *r.imu, frame_id=imu_frame))
        if self.p('publish_ground_truth'):
            def contacts():  # computed only for a subscriber (the state is still the tick's)
                c = self.plant.contact_forces()
                return cv.contact_forces(ns, c.names, c.forces, frame)
            qos.publish_if_heard(self.contacts_pub, contacts)


def _autostart(node):
    """Configure and activate unless ``autostart`` is false; 1 when a transition failed."""
    if not node.p('autostart'):
        return 0
    if node.trigger_configure() != TransitionCallbackReturn.SUCCESS:
        return 1    # on_configure logged the one line saying why
    if node.trigger_activate() != TransitionCallbackReturn.SUCCESS:
        node.get_logger().error('autostart: activate failed; exiting')
        return 1
    return 0


def main(args=None):
    """Entry point of the ``hardware_interface`` executable."""
    import sys
    from rotation_control.nodes.node_spin import run_node
    sys.exit(run_node(HardwareInterface, args, after_create=_autostart, subscriptions_first=True))


if __name__ == '__main__':
    main()
