# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""One emulated X-series servo: its control table memory and the rules for reading and writing it.

The rules are the e-Manual's: read-only items refuse writes (Access Error), EEPROM items refuse
writes while torque is on, Goal Current beyond Current Limit is a Data Limit Error, a hardware
error in Shutdown(63) clears Torque Enable until a reboot, and every status packet carries the
alert bit (0x80) while Hardware Error Status(70) is non-zero.
"""
from rotation_control.servo.control_table import (DEFAULT_BAUD_INDEX, EEPROM_SIZE, ITEMS, TABLE,
                                                  TABLE_SIZE, HardwareError)
from rotation_control.servo.protocol import ALERT, StatusError, from_le, le

EMULATED_FIRMWARE = 46


class EmulatedServo:
    """Control table of one servo with ID `servo_id` of `model` (a ServoModel)."""

    def __init__(self, servo_id, model, firmware=EMULATED_FIRMWARE,
                 baud_index=DEFAULT_BAUD_INDEX):
        self.model = model
        self.firmware = firmware
        self.baud_index = baud_index
        self.persistent_error = HardwareError(0)
        self.reboots = 0
        self.memory = bytearray(TABLE_SIZE)
        self._factory(servo_id)

    def _factory(self, servo_id):
        for item in ITEMS:
            self.set(item.name, item.initial)
        self.set('model_number', self.model.model_number)
        self.set('firmware_version', self.firmware)
        self.set('id', servo_id)
        self.set('baud_rate', self.baud_index)
        self.set('current_limit', self.model.current_limit)
        self._eeprom = bytes(self.memory[:EEPROM_SIZE])

    @property
    def id(self):
        """Bus ID (ID(7))."""
        return self.memory[TABLE['id'].address]

    def get(self, name):
        """Value of control-table item `name` (signed items decoded)."""
        item = TABLE[name]
        raw = self.memory[item.address:item.address + item.size]
        return from_le(raw, signed=item.signed)

    def set(self, name, value):
        """Set item `name` bypassing access rules (the servo's own firmware, or a test)."""
        item = TABLE[name]
        self.memory[item.address:item.address + item.size] = le(int(value), item.size)

    @property
    def hardware_error(self):
        """Hardware Error Status(70) bits."""
        return HardwareError(self.memory[TABLE['hardware_error_status'].address])

    def status_error(self, error=StatusError.NONE):
        """ERR byte of a status packet: `error` plus the alert bit if a hardware error is set."""
        return int(error) | (ALERT if self.hardware_error else 0)

    def raise_hardware_error(self, bits, persistent=False):
        """Set Hardware Error Status bits; a bit in Shutdown(63) turns torque off.

        A `persistent` error comes back after a reboot (the fault is still there).
        """
        bits = HardwareError(bits)
        self.set('hardware_error_status', self.hardware_error | bits)
        if persistent:
            self.persistent_error |= bits
        if bits & self.get('shutdown'):
            self.set('torque_enable', 0)

    def clear_persistent_error(self):
        """The fault went away: the next reboot clears the hardware error."""
        self.persistent_error = HardwareError(0)

    def reboot(self):
        """Reboot: RAM back to initial values, EEPROM kept, hardware errors cleared."""
        eeprom = bytes(self.memory[:EEPROM_SIZE])
        servo_id = self.id
        for item in ITEMS:
            if not item.eeprom:
                self.set(item.name, item.initial)
        self.memory[:EEPROM_SIZE] = eeprom
        self.set('id', servo_id)
        self.reboots += 1
        if self.persistent_error:
            self.raise_hardware_error(self.persistent_error)

    def read(self, address, length):
        """Return (StatusError, bytes) for a Read of `length` bytes at `address`."""
        if length == 0 or address + length > TABLE_SIZE:
            return StatusError.ACCESS, b''
        return StatusError.NONE, bytes(self.memory[address:address + length])

    def write(self, address, data):
        """Apply a Write of `data` at `address`; return a StatusError (NONE if written)."""
        end = address + len(data)
        touched = [i for i in ITEMS if i.address < end and address < i.address + i.size]
        if not data or end > TABLE_SIZE or not touched:
            return StatusError.ACCESS
        for item in touched:
            if item.address < address or item.address + item.size > end:
                return StatusError.DATA_LENGTH
            if item.access != 'RW':
                return StatusError.ACCESS
            if item.eeprom and self.get('torque_enable'):
                return StatusError.ACCESS
        error = self._check_values(address, data, touched)
        if error:
            return error
        self.memory[address:end] = data
        return StatusError.NONE

    def _check_values(self, address, data, touched):
        for item in touched:
            raw = data[item.address - address:item.address - address + item.size]
            value = from_le(raw, signed=item.signed)
            if item.name == 'goal_current' and abs(value) > self.get('current_limit'):
                return StatusError.DATA_LIMIT
            if item.name == 'torque_enable':
                if value not in (0, 1):
                    return StatusError.DATA_RANGE
                if value and self.hardware_error & self.get('shutdown'):
                    return StatusError.RESULT_FAIL
            if item.name == 'operating_mode' and value not in (0, 1, 3, 4, 5, 16):
                return StatusError.DATA_RANGE
        return StatusError.NONE
