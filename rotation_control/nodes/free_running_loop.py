# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The free-running control loop of the `hardware_interface` node (hardware, or ``lockstep: false``).

A fixed-rate loop with deadline accounting that applies the newest valid command, or the safe
command, each tick; on the servo bus it arms first (see the node's module doc).

A mixin of :class:`~rotation_control.nodes.hardware_interface.HardwareInterface`: it uses the
node's plant, parameters, publishers and counters.
"""
import collections
import time

import numpy as np

from rotation_control.nodes import conversions as cv


class FreeRunningLoop:
    """The loop thread's ticks of the hardware interface."""

    def _free_run(self):
        """Fixed-rate loop: tick k is due to finish by its start slot + one period.

        A tick that finishes later is a deadline miss, and the schedule restarts from its end (no
        burst).
        """
        period = self.dt
        self.tick_durations = collections.deque(maxlen=100000)
        self._set_realtime(self.p('realtime_priority'))
        if self.plant.simulated:
            self._publish_tick()
        slot = time.perf_counter()
        while self.active:
            time.sleep(max(0.0, slot - time.perf_counter()))
            start = time.perf_counter()
            try:
                self._free_tick(period, slot)
            except Exception as exc:    # a bug, not a bus fault (the driver never raises those)
                self.loop_error = f'{type(exc).__name__}: {exc}'
                self.get_logger().error(f'control loop stopped: {self.loop_error}')
                self.publish_diagnostics()
                raise
            end = time.perf_counter()
            self.tick_durations.append(end - start)
            self.counts['loop_ticks'] += 1
            slot += period
            if end > slot:
                self.counts['deadline_misses'] += 1
                slot = end

    def _set_realtime(self, priority):
        """Run the calling thread (the loop) under SCHED_FIFO at `priority`, if allowed."""
        from rotation_control.realtime_priority import set_fifo
        problem = set_fifo(priority)
        if problem:
            self.get_logger().warning(f'control loop: {problem}')
        elif priority > 0:
            self.get_logger().info(f'control loop at SCHED_FIFO priority {priority}')

    def _free_tick(self, period, slot):
        if self.plant.simulated:
            self._sim_tick(period)
        else:
            self._bus_tick(period, slot)

    def _choose(self, cmd, tick_ns, period):
        """(tau, position, velocity, source, age) for the tick of the reading stamped `tick_ns`.

        `cmd`: the newest valid command (None before the first); its `age` [ticks] counts from the
        reading it was computed for to `tick_ns` (0: for this very reading). A command up to
        ``stale_ticks - 1`` old is applied, else the safe command: damping torques, and for
        position loops the present angles at rest.
        """
        age = None if cmd is None or tick_ns is None else round(
            (tick_ns - cmd.stamp_ns) * 1e-9 / period)
        if age is not None and 0 <= age < self.p('stale_ticks'):
            return cmd.tau, cmd.position, cmd.velocity, 'controller', age
        tau = position = velocity = None
        if self.reading is not None:
            tau = self._safe()
            position = np.clip(self.reading.q, self.robot.lower, self.robot.upper)
            velocity = np.zeros(self.robot.na)
        return tau, position, velocity, 'safe', age

    def _note(self, source, age):
        if self.reading is not None and source != 'arming' and (
                self.seen_command or source == 'controller'):
            self._note_source(source, age if age is not None else 0)

    def _sim_tick(self, period):
        """A simulator, free-running: apply the newest valid command, step, publish the state."""
        with self._lock:
            cmd = self._latest
        tick_ns = None if self.reading is None else self.reading.stamp_ns
        tau, _, _, source, age = self._choose(cmd, tick_ns, period)
        self._note(source, age)
        self._apply(tau, source)
        self._publish_tick()

    def _bus_tick(self, period, slot):
        """The servo bus: read and publish, wait for the command for this reading, write.

        The command computed for this tick's reading is written if it arrives by ``write_at``
        (a fraction of the period after the tick's start slot); else the newest valid one. Until
        ``arm_ticks`` ticks in a row had a command in time (computed from their reading or the one
        before) the tick only reads (arming): the servos keep what torque-on left them.
        """
        self.plant.read()
        self.tick += 1
        self._watch_driver_state()
        self.reading = self.plant.reading()
        if self.reading is None:      # the bus failed: nothing to compute a command for
            self._in_time = 0
            self.counts['ticks_no_reading'] += 1
            return
        self._publish_servo_tick()
        stamp = self.reading.stamp_ns
        with self._command_arrived:
            self._command_arrived.wait_for(
                lambda: self._latest is not None and self._latest.stamp_ns >= stamp,
                timeout=max(0.0, slot + self.p('write_at') * period - time.perf_counter()))
            cmd, gains = self._latest, self.gains
        tau, position, velocity, source, age = self._choose(cmd, stamp, period)
        # in time: computed from this reading or the one before (the pipeline keeps up)
        self._in_time = self._in_time + 1 if source == 'controller' and age <= 1 else 0
        self.armed = self.armed or self._in_time >= self.p('arm_ticks')
        if not self.armed:
            tau = position = velocity = None   # arming: only read
            source = 'arming'
        self._note(source, age)
        self.counts[f'ticks_{source}'] += 1
        if source == 'controller':
            self.counts[f'command_age_{age}'] += 1
        self.plant.write(tau, position, velocity, gains)

    def _watch_driver_state(self):
        """On entering or leaving the driver's safe state, publish /diagnostics at once.

        The ERROR of a safe state is latched until published (one shorter than the diagnostics
        period still shows).
        """
        state = self.plant.driver.state.value
        previous, self._driver_state = getattr(self, '_driver_state', state), state
        if state == previous:
            return
        if state == 'safe':
            self.counts['driver_safe_entries'] += 1
            self._latched = ('error', f'servo bus: safe {self.plant.driver.last_error}')
        self.publish_diagnostics()

    def _publish_servo_tick(self):
        r = self.reading
        self._published_at = time.perf_counter()
        self.joint_pub.publish(cv.joint_state(r.stamp_ns, self.robot.joint_names, r.q, r.v, r.tau))
