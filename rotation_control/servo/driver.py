# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The servo-bus driver.

Bring-up as a lifecycle, one read and one write per control tick, and fault handling that keeps
running.

Lifecycle (the ROS lifecycle node maps its transitions onto these): :meth:`configure` opens the
port, pings every servo, checks model number and firmware, writes operating mode, current limit
and return delay 0, and warns about a slow USB latency timer; :meth:`activate` turns torque on
from the present positions (no jump); :meth:`deactivate` and :meth:`shutdown` turn it off.

Each :meth:`tick` does one (Fast) Sync Read of present current, velocity and position, every
`hardware_error_period` ticks one read of Hardware Error Status, and one Sync Write of the command
(in current-based position mode, first one of the position loop's gains whenever they change).
Failed transfers are counted by kind and retried up to `retries` times; `fault_ticks` failed
ticks in a row put the robot in the safe state (torque off, or hold). In the safe state the driver
keeps ticking: it reconnects a lost port, reboots servos after a hardware-error shutdown, and once
the bus has answered `fault_ticks` ticks in a row it brings the servos back up from their present
positions. :meth:`status` returns counters and state as plain data for ``/diagnostics``.
"""
import collections
import logging
import time
from dataclasses import dataclass

import numpy as np

from rotation_control.errors import ServoError
from rotation_control.servo import units
from rotation_control.servo.bring_up import USB_SERIAL_SYSFS, BringUp
from rotation_control.servo.bus_io import BusIO, TransferError
from rotation_control.servo.command_encoding import (CommandError, check_command, encode_currents,
                                                     encode_gains, encode_positions,
                                                     servo_goal_angles)
from rotation_control.servo.control_table import (CURRENT_WRITE_BLOCK, FAULT_NAMES,
                                                  GAINS_WRITE_BLOCK, POSITION_WRITE_BLOCK,
                                                  READ_BLOCK, HardwareError, OperatingMode, block,
                                                  within)
from rotation_control.servo.driver_status import DriverStatus, State
from rotation_control.servo.protocol import from_le

LOG = logging.getLogger(__name__)
# where each item lies in the per-tick read block
_CURRENT, _VELOCITY, _POSITION = (within(READ_BLOCK, name) for name in (
    'present_current', 'present_velocity', 'present_position'))


@dataclass(frozen=True)
class JointReading:
    """Joint state read in one tick.

    `q` [rad], `v` [rad/s], `tau` [N·m], shape (n,) each, in configuration order; `t` [s] on the
    driver's clock.
    """

    t: float
    q: np.ndarray
    v: np.ndarray
    tau: np.ndarray


@dataclass(frozen=True)
class TickResult:
    """Outcome of one tick.

    The reading (None if the bus failed), whether the command was written, and why not (`reason`: a
    CommandError reason, 'safe_state', 'bus', 'no_command' or 'no_reading'; 'pending' after a
    :meth:`ServoDriver.read` that a write may follow).
    """

    reading: JointReading
    written: bool
    reason: str = ''


class ServoDriver(BringUp, DriverStatus):
    """Drive the servos of `config` (a BusConfig) through dynamixel-sdk.

    Bring-up and torque on/off are :class:`~rotation_control.servo.bring_up.BringUp`'s, the
    /diagnostics status :class:`~rotation_control.servo.driver_status.DriverStatus`'s.

    `usb_sysfs` is where USB serial adapters expose ``latency_timer`` (a parameter for tests).
    """

    def __init__(self, config, usb_sysfs=USB_SERIAL_SYSFS, clock=time.monotonic):
        self.config = config
        self.settings = config.driver
        self.joints = config.joints
        self.ids = [j.id for j in self.joints]
        self.usb_sysfs = usb_sysfs
        self.clock = clock
        self.state = State.UNCONFIGURED
        self.counters = collections.Counter()
        self.bus = None
        self.fast_read = False
        self.firmware = {}
        self.hardware_errors = {}
        self.warnings = []
        self.last_error = ''
        self.reading = None
        self._failed_ticks = 0
        self._good_ticks = 0
        self._rejected_in_row = 0
        self._ticks = 0
        self._safe_pending = False
        self._safe_reason = ''
        self._was_active = False
        self._gains_written = None    # (kp, kd) last written to the Position P/D Gains
        self._recent = collections.deque()   # (clock time, 'failed_tick' | 'rejected' | 'retry')
        self.transfer_errors = collections.deque(maxlen=20)   # the last retried ones, as text
        self._pending_ticks = None    # {id: present ticks} of a read() not yet followed by write()

    # ----- lifecycle -------------------------------------------------------------------------
    def configure(self):
        """Open the port, check every servo and write its settings; state becomes INACTIVE."""
        self._require(State.UNCONFIGURED, action='configure')
        self._open()
        problems = self._check_servos()
        if problems:
            if self.bus is not None:
                self.bus.close()
            raise ServoError('servo bring-up failed on {} at {} bit/s:\n  {}'.format(
                self.config.port, self.config.baudrate, '\n  '.join(problems)))
        self._clear_hardware_errors_at_bring_up()
        self._write_settings()
        self._check_latency_timer()
        self.state = State.INACTIVE
        return self

    def activate(self):
        """Torque on, starting from the present positions; state becomes ACTIVE."""
        self._require(State.INACTIVE, action='activate')
        self._torque_on_from_present()
        self.state = State.ACTIVE
        self._was_active = True

    def deactivate(self):
        """Torque off; state becomes INACTIVE."""
        self._require(State.ACTIVE, State.SAFE, action='deactivate')
        self._torque_off()
        self.state = State.INACTIVE
        self._was_active = False

    def shutdown(self):
        """Torque off (best effort) and close the port; state becomes FINALIZED."""
        if self.bus is not None:
            try:
                self._torque_off()
            except ServoError as exc:
                self.last_error = str(exc)
            self.bus.close()
        self.state = State.FINALIZED

    def _require(self, *states, action):
        if self.state not in states:
            raise ServoError(f'cannot {action} the servo driver in state {self.state.value}; '
                             f'it must be {" or ".join(s.value for s in states)}')

    # ----- per tick --------------------------------------------------------------------------
    def tick(self, command=None):
        """One control period: :meth:`read`, then :meth:`write` `command`.

        `command`: a Command, or None to only read. Never raises on bus faults.
        """
        result = self.read()
        return self.write(command) if result.reason == 'pending' else result

    def read(self):
        """The first half of a tick: read the joints, check hardware errors now and then.

        Returns a TickResult: the reading with reason 'pending' (a :meth:`write` may follow, with
        the command computed for this reading), the reading with 'safe_state' (nothing is written
        in the safe state), or reading None when the bus failed. Never raises on bus faults.
        """
        self._require(State.ACTIVE, State.SAFE, action='tick')
        self._pending_ticks = None
        self._ticks += 1
        self.counters['ticks'] += 1
        if self.bus is None and not self._reconnect():
            return self._failed_tick('port_lost')
        try:
            self.reading, ticks = self._read_state()
            if self._ticks % self.settings.hardware_error_period == 0:
                self._check_hardware_errors()
        except TransferError as exc:
            return self._failed_tick(exc.kind)
        self._failed_ticks = 0
        self._good_ticks += 1
        if self.state == State.SAFE:
            self._recover()
            return TickResult(self.reading, False, 'safe_state')
        self._pending_ticks = ticks
        return TickResult(self.reading, False, 'pending')

    def write(self, command):
        """The second half of a tick: write `command` (or nothing for None) after :meth:`read`.

        Position goals are encoded against the angles that read found. Without a pending read (it
        failed, the safe state) nothing is written: reason 'no_reading'.
        """
        ticks, self._pending_ticks = self._pending_ticks, None
        if ticks is None:
            return TickResult(self.reading, False, 'no_reading')
        return self._write_command(command, ticks)

    def _read_state(self):
        """(JointReading, {id: present ticks}) from one (Fast) Sync Read, retried on failure."""
        address, length = READ_BLOCK
        data = self._retrying(lambda: self.bus.sync_read(self.ids, address, length,
                                                         self.fast_read))
        ticks = {i: from_le(d[_POSITION], signed=True) for i, d in data.items()}
        q, v, tau = (np.empty(len(self.joints)) for _ in range(3))
        for k, j in enumerate(self.joints):
            d = data[j.id]
            tau[k] = units.current_to_torque(from_le(d[_CURRENT], True), j.model, j.direction)
            v[k] = units.velocity_to_rad_s(from_le(d[_VELOCITY], True), j.direction)
            q[k] = units.ticks_to_rad(ticks[j.id], j.direction, j.offset)
        for a in (q, v, tau):
            a.setflags(write=False)
        return JointReading(self.clock(), q, v, tau), ticks

    def _retrying(self, transfer):
        for attempt in range(self.settings.retries + 1):
            try:
                return transfer()
            except TransferError as exc:
                self.counters[exc.kind] += 1
                self.last_error = str(exc)
                if exc.kind == 'port_lost' or attempt == self.settings.retries:
                    if exc.kind == 'port_lost':
                        self._drop_port()
                    raise
                self.counters['retries'] += 1
                self._event('retry')
                time.sleep(self.settings.timeout / 4)   # let late replies arrive, then drop them
                try:
                    late = self.bus.clear()
                    self.transfer_errors.append(f'{exc}; {late} bytes came later')
                except TransferError:
                    self._drop_port()
                    raise

    def _check_hardware_errors(self):
        address, length = block('hardware_error_status')
        data = self._retrying(lambda: self.bus.sync_read(self.ids, address, length,
                                                         self.fast_read))
        errors = {i: HardwareError(d[0]) for i, d in data.items() if d[0]}
        for servo_id, bits in errors.items():
            if self.hardware_errors.get(servo_id) != bits:
                self.counters['hardware_errors'] += 1
                for kind, bit in FAULT_NAMES.items():
                    if bits & bit:
                        self.counters[f'hardware_error.{kind}'] += 1
        self.hardware_errors = errors
        if errors and self.state == State.ACTIVE:
            self._enter_safe_state('hardware_error: ' + ', '.join(
                f'servo {i} {b!r}' for i, b in errors.items()))

    def _write_command(self, command, ticks):
        if command is None:
            return TickResult(self.reading, False, 'no_command')
        try:
            check_command(command, self.joints)
        except CommandError as exc:
            self.counters['rejected_commands'] += 1
            self._event('rejected')
            self.counters[f'rejected.{exc.reason}'] += 1
            self.last_error = str(exc)
            self._rejected_in_row += 1
            if self._rejected_in_row >= self.settings.fault_ticks:
                self._enter_safe_state(f'{self._rejected_in_row} bad commands in a row')
            return TickResult(self.reading, False, exc.reason)
        self._rejected_in_row = 0
        tau = np.asarray(command.tau, dtype=float)
        try:
            if any(j.mode == OperatingMode.CURRENT_BASED_POSITION for j in self.joints):
                if command.has_gains:
                    self._write_gains(command.kp, command.kd)
                payload = encode_positions(tau, servo_goal_angles(command), ticks, self.joints)
                self._retrying(lambda: self.bus.sync_write(*POSITION_WRITE_BLOCK, payload))
            else:
                payload = encode_currents(tau, self.joints)
                self._retrying(lambda: self.bus.sync_write(*CURRENT_WRITE_BLOCK, payload))
        except TransferError as exc:
            return self._failed_tick(exc.kind)
        self.counters['commands_written'] += 1
        return TickResult(self.reading, True)

    def _write_gains(self, kp, kd):
        """Position D, I (0) and P Gain of the current-based position joints.

        When they differ from those last written (RAM items: written with torque on, lost at a
        reboot).
        """
        written = self._gains_written
        if (written is not None and np.array_equal(written[0], kp)
                and np.array_equal(written[1], kd)):
            return
        position = [k for k, j in enumerate(self.joints)
                    if j.mode == OperatingMode.CURRENT_BASED_POSITION]
        payload = encode_gains([kp[k] for k in position], [kd[k] for k in position],
                               [self.joints[k] for k in position])
        self._retrying(lambda: self.bus.sync_write(*GAINS_WRITE_BLOCK, payload))
        self._gains_written = (np.array(kp, dtype=float), np.array(kd, dtype=float))
        self.counters['gain_writes'] += 1

    # ----- faults ----------------------------------------------------------------------------
    def _failed_tick(self, kind):
        self.counters['failed_ticks'] += 1
        self._event('failed_tick')
        self._failed_ticks += 1
        self._good_ticks = 0
        if self._failed_ticks >= self.settings.fault_ticks and self.state == State.ACTIVE:
            self._enter_safe_state(f'{self._failed_ticks} failed ticks in a row ({kind})')
        return TickResult(None, False, 'bus')

    def _enter_safe_state(self, why):
        LOG.error('servo bus: entering the safe state (%s): %s', self.settings.safe_state, why)
        self.counters['safe_state_entries'] += 1
        self.last_error = self._safe_reason = why
        self.state = State.SAFE
        self._good_ticks = 0
        self._safe_pending = True
        self._apply_safe_state()

    def _apply_safe_state(self):
        """Torque off, or hold the last positions in current-based position mode."""
        if self.bus is None:
            return
        try:
            self._torque_off()
            if self.settings.safe_state == 'hold' and self.reading is not None:
                self._hold(self.reading)
            self._safe_pending = False
        except ServoError as exc:
            self.last_error = f'safe state not applied yet: {exc}'

    def _hold(self, reading):
        mode = int(OperatingMode.CURRENT_BASED_POSITION)
        modes = {i: bytes([mode]) for i in self.ids}
        self.bus.sync_write(*block('operating_mode'), modes)
        ticks = {j.id: units.rad_to_ticks(q, j.direction, j.offset)
                 for j, q in zip(self.joints, reading.q)}
        hold_joints = [_as_position_joint(j) for j in self.joints]
        self.bus.sync_write(*POSITION_WRITE_BLOCK, encode_positions(
            np.zeros(len(self.joints)), reading.q, ticks, hold_joints))
        self.bus.sync_write(*block('torque_enable'), {i: b'\x01' for i in self.ids})

    def _drop_port(self):
        if self.bus is not None:
            self.bus.close()
        self.bus = None
        self.counters['port_lost_events'] += 1

    def _reconnect(self):
        if self._ticks % self.settings.reconnect_period != 0:
            return False
        self.counters['reconnect_attempts'] += 1
        try:
            self.bus = BusIO(self.config.port, self.config.baudrate, self.settings.timeout * 1e3)
            for servo_id in self.ids:
                self.bus.ping(servo_id)
        except ServoError as exc:
            if self.bus is not None:
                self.bus.close()
            self.bus = None
            self.last_error = f'reconnect failed: {exc}'
            return False
        self.counters['reconnects'] += 1
        self.last_error = 'port reopened; waiting for good ticks to recover'
        return True

    def _recover(self):
        """In the safe state with a working bus.

        Re-apply it, reboot faulted servos, and after `fault_ticks` good ticks bring the servos
        back up from their present positions.
        """
        if self._safe_pending:
            self._apply_safe_state()
            return
        if self.hardware_errors:
            self._reboot_faulted()
            return
        if self._good_ticks < self.settings.fault_ticks or not self._was_active:
            return
        try:
            self._write_settings()
            self._torque_on_from_present()
        except ServoError as exc:
            self.last_error = f'recovery failed: {exc}'
            self._good_ticks = 0
            return
        self.counters['recoveries'] += 1
        self.last_error = f'recovered from: {self._safe_reason}'   # not a stale failure text
        LOG.warning('servo bus: recovered, torque on from the present positions')
        self.state = State.ACTIVE

    def _reboot_faulted(self):
        if self._ticks % self.settings.reconnect_period != 0 and self.counters['reboots']:
            return
        for servo_id in list(self.hardware_errors):
            try:
                self.bus.reboot(servo_id)
                self.counters['reboots'] += 1
            except ServoError as exc:
                self.last_error = f'reboot of servo {servo_id} failed: {exc}'
        time.sleep(self.settings.timeout)
        try:
            self._check_hardware_errors()
        except TransferError:
            pass
        self._good_ticks = 0


def _as_position_joint(joint):
    from dataclasses import replace
    return replace(joint, mode=OperatingMode.CURRENT_BASED_POSITION)
