# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Servo bring-up for :class:`~rotation_control.servo.driver.ServoDriver`.

Open the port, check every servo (model number, firmware, hardware errors), write its settings,
warn about a slow USB latency timer, and turn torque on from the present positions or off.

A mixin: it reads and writes the driver's state (``bus``, ``config``, ``joints``, counters).
"""
import glob
import logging
import os
import time

import numpy as np

from rotation_control.errors import ServoError
from rotation_control.servo.bus_io import BusIO, TransferError
from rotation_control.servo.command_encoding import encode_currents, encode_positions
from rotation_control.servo.control_table import (CURRENT_WRITE_BLOCK, POSITION_WRITE_BLOCK,
                                                  HardwareError, OperatingMode, block)

LOG = logging.getLogger('rotation_control.servo.driver')
USB_SERIAL_SYSFS = '/sys/bus/usb-serial/devices'


class BringUp:
    """The bring-up steps of the servo driver's lifecycle (see the driver's module doc)."""

    def _open(self):
        timeout_ms = self.settings.timeout * 1e3
        try:
            self.bus = BusIO(self.config.port, self.config.baudrate, timeout_ms)
        except TransferError as exc:
            raise ServoError(f'{exc}; is the adapter plugged in and the path right?') from exc

    def _check_servos(self):
        problems = []
        for joint in self.joints:
            if self.bus is None:
                return problems + [f'serial port {self.config.port} lost during bring-up']
            try:
                number, firmware = self._retrying(lambda: self.bus.ping(joint.id))
            except ServoError as exc:
                problems.append(f'servo {joint.id} ({joint.name}) does not answer: {exc}')
                continue
            self.firmware[joint.id] = firmware
            if number != joint.model.model_number:
                # A late reply to an earlier, retried transfer can pose as this one's answer:
                # drop what is buffered and read the Model Number item itself before judging.
                try:
                    self.bus.clear()
                    number = self._retrying(lambda: self.bus.read(joint.id, 'model_number'))
                except ServoError:
                    pass
            if number != joint.model.model_number:
                problems.append(f'servo {joint.id} ({joint.name}) is model number {number}, '
                                f'the config says {joint.model.name} '
                                f'({joint.model.model_number})')
            if firmware < joint.model.min_firmware:
                problems.append(f'servo {joint.id} ({joint.name}) runs firmware {firmware}, '
                                f'at least {joint.model.min_firmware} is needed')
        self.fast_read = not problems and all(
            self.firmware[j.id] >= j.model.fast_read_firmware for j in self.joints)
        return problems

    def _clear_hardware_errors_at_bring_up(self):
        """Reboot servos that report a hardware error; refuse bring-up if it stays."""
        for joint in self.joints:
            bits = self._retrying(lambda: self.bus.read(joint.id, 'hardware_error_status'))
            if not bits:
                continue
            self.counters['hardware_errors'] += 1
            self._retrying(lambda: self.bus.reboot(joint.id))
            self.counters['reboots'] += 1
            time.sleep(self.settings.timeout)
            bits = self._retrying(lambda: self.bus.read(joint.id, 'hardware_error_status'))
            if bits:
                self.bus.close()
                raise ServoError(f'servo {joint.id} ({joint.name}) reports {HardwareError(bits)!r}'
                                 ' even after a reboot; check load, temperature and supply')

    def _write_settings(self):
        """Torque off, then operating mode, current limit, return delay 0 (EEPROM)."""
        for joint in self.joints:
            for name, value in (('torque_enable', 0), ('return_delay_time', 0),
                                ('operating_mode', int(joint.mode)),
                                ('current_limit', joint.model.current_limit)):
                self._retrying(lambda: self.bus.write(joint.id, name, value))

    def _check_latency_timer(self):
        device = os.path.basename(os.path.realpath(self.config.port))
        for path in glob.glob(os.path.join(self.usb_sysfs, device, 'latency_timer')):
            try:
                latency = float(open(path).read().strip())
            except (OSError, ValueError):
                continue
            if latency > self.settings.latency_timer_max:
                message = (f'USB latency timer of {device} is {latency:g} ms (> '
                           f'{self.settings.latency_timer_max:g} ms): every reply waits that long;'
                           f' fix with: echo 1 | sudo tee {path}')
                self.warnings.append(message)
                LOG.warning(message)

    def _torque_on_from_present(self):
        self._gains_written = None        # a recovery may follow a reboot (gains back to default)
        reading, ticks = self._read_state()
        self.reading = reading
        if any(j.mode == OperatingMode.CURRENT_BASED_POSITION for j in self.joints):
            # position joints hold the present angle; any current-mode joint gets 0 current
            hold = encode_positions(np.zeros(len(self.joints)), reading.q, ticks, self.joints)
            self.bus.sync_write(*POSITION_WRITE_BLOCK, hold)
        else:
            self.bus.sync_write(*CURRENT_WRITE_BLOCK,
                                encode_currents(np.zeros(len(self.joints)), self.joints))
        self.bus.sync_write(*block('torque_enable'), {i: b'\x01' for i in self.ids})
        enabled = self._retrying(lambda: self.bus.sync_read(
            self.ids, *block('torque_enable'), self.fast_read))
        off = [i for i, b in enabled.items() if b[0] != 1]
        if off:
            raise ServoError(f'servos {off} refused torque on (hardware error shutdown?)')

    def _torque_off(self):
        self.bus.sync_write(*block('torque_enable'), {i: b'\x00' for i in self.ids})
