# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Transfers on a Dynamixel bus through dynamixel-sdk, with failures raised as our exceptions.

The SDK reports failures as result codes (and lets pyserial exceptions through when the port
goes away); here each becomes a :class:`TransferError` whose `kind` is one of
'missing_reply' (timeout), 'crc_error' (corrupt reply), 'port_lost' (the serial device failed)
or 'tx_error' (could not send), or a :class:`ServoStatusError` when a servo answered with an
error number. :class:`Port` sets the reply timeout from the configuration instead of the SDK's
fixed 34 ms, and accepts baud rates outside the SDK's list (e.g. 4.5 Mbps) through pyserial.
"""
import select

import dynamixel_sdk as sdk
import termios

import serial

from rotation_control.errors import ServoError
from rotation_control.servo.control_table import TABLE
from rotation_control.servo.protocol import StatusError, from_le, le

POLL_WAIT = 0.0005           # [s] longest wait in one poll of the port
KINDS = ('missing_reply', 'crc_error', 'port_lost', 'tx_error')
_RESULT_KIND = {sdk.COMM_RX_TIMEOUT: 'missing_reply', sdk.COMM_RX_CORRUPT: 'crc_error',
                sdk.COMM_TX_FAIL: 'tx_error', sdk.COMM_TX_ERROR: 'tx_error',
                sdk.COMM_PORT_BUSY: 'tx_error', sdk.COMM_RX_FAIL: 'missing_reply',
                sdk.COMM_NOT_AVAILABLE: 'tx_error'}
SDK_BAUD_RATES = (9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000, 921600,
                  1000000, 1152000, 2000000, 2500000, 3000000, 3500000, 4000000)


class TransferError(ServoError):
    """A transfer failed; `kind` says how (one of :data:`KINDS`)."""

    def __init__(self, kind, message):
        super().__init__(message)
        self.kind = kind


class ServoStatusError(ServoError):
    """A servo answered with a non-zero error number (e.g. Access Error)."""


class Port(sdk.PortHandler):
    """PortHandler with a configurable reply timeout [ms] and any baud rate pyserial accepts."""

    def __init__(self, port_name, timeout_ms):
        super().__init__(port_name)
        self.timeout_ms = float(timeout_ms)

    def setPacketTimeout(self, packet_length):   # noqa: N802  (SDK method name)
        """Wait for the reply's bytes at the line rate plus the configured timeout."""
        self.packet_start_time = self.getCurrentTime()
        self.packet_timeout = self.tx_time_per_byte * packet_length + self.timeout_ms

    def readPort(self, length):                  # noqa: N802
        """Read up to `length` bytes, first waiting up to 0.5 ms for data to arrive.

        The SDK polls this in a loop until its timeout; waiting in select() instead of spinning
        returns as soon as bytes arrive and leaves the CPU to others (the emulator, the
        controller) meanwhile.
        """
        select.select([self.ser.fileno()], [], [], POLL_WAIT)
        return self.ser.read(length)

    def setBaudRate(self, baudrate):             # noqa: N802
        """The SDK's list of rates, or any other rate through pyserial (BOTHER on Linux)."""
        if baudrate in SDK_BAUD_RATES:
            return super().setBaudRate(baudrate)
        self.baudrate = baudrate
        return self.setupPort(baudrate)


def _check(result, what):
    if result != sdk.COMM_SUCCESS:
        kind = _RESULT_KIND.get(result, 'tx_error')
        raise TransferError(kind, f'{what}: {kind.replace("_", " ")} (SDK result {result})')


class BusIO:
    """One open port: ping, read, write, reboot and (fast) sync read/write of control items."""

    def __init__(self, path, baudrate, timeout_ms):
        self.path, self.baudrate = path, baudrate
        self.packets = sdk.PacketHandler(2.0)
        self.port = Port(path, timeout_ms)
        self._guard(self._open, f'open {path}')

    def _open(self):
        if not self.port.openPort() or not self.port.setBaudRate(self.baudrate):
            raise TransferError('port_lost', f'cannot open {self.path} at {self.baudrate} bit/s')

    def _guard(self, fn, what):
        """Run `fn`; a serial-device failure becomes TransferError('port_lost')."""
        try:
            return fn()
        except (serial.SerialException, OSError, termios.error, TypeError, AttributeError) as exc:
            self.port.is_using = False
            raise TransferError('port_lost', f'{what}: serial port {self.path} failed: {exc}') \
                from exc

    def close(self):
        """Close the port; errors of an already vanished device are ignored."""
        try:
            self.port.closePort()
        except (serial.SerialException, OSError, termios.error, AttributeError):
            pass

    def clear(self):
        """Drop whatever is left in the receive buffer (late replies after a failure).

        Returns how many bytes were dropped.
        """
        def drop():
            waiting = self.port.ser.in_waiting if self.port.ser is not None else 0
            self.port.clearPort()
            return waiting
        return self._guard(drop, 'clear port')

    def ping(self, servo_id):
        """Return (model number, firmware version) of `servo_id`."""
        model_number, result, _ = self._guard(
            lambda: self.packets.ping(self.port, servo_id), f'ping {servo_id}')
        _check(result, f'ping of servo {servo_id}')
        firmware = self.read(servo_id, 'firmware_version')
        return model_number, firmware

    def read(self, servo_id, name):
        """Value of control item `name` of one servo."""
        item = TABLE[name]
        data, result, error = self._guard(
            lambda: self.packets.readTxRx(self.port, servo_id, item.address, item.size),
            f'read {name} of servo {servo_id}')
        _check(result, f'read of {name} from servo {servo_id}')
        self._status(error, servo_id, f'read {name}')
        return from_le(data, signed=item.signed)

    def write(self, servo_id, name, value):
        """Write control item `name` of one servo and check its status reply."""
        item = TABLE[name]
        result, error = self._guard(
            lambda: self.packets.writeTxRx(self.port, servo_id, item.address, item.size,
                                           list(le(value, item.size))),
            f'write {name} of servo {servo_id}')
        _check(result, f'write of {name} to servo {servo_id}')
        self._status(error, servo_id, f'write {name}={value}')

    def _status(self, error, servo_id, what):
        number = error & 0x7F
        if number:
            try:
                name = StatusError(number).name
            except ValueError:
                name = str(number)
            raise ServoStatusError(f'servo {servo_id} refused {what}: {name} error')

    def reboot(self, servo_id):
        """Reboot one servo (clears a hardware-error shutdown)."""
        result, _ = self._guard(lambda: self.packets.reboot(self.port, servo_id),
                                f'reboot {servo_id}')
        _check(result, f'reboot of servo {servo_id}')

    def sync_read(self, ids, address, length, fast):
        """Return {id: bytes} of `length` bytes at `address` from every servo in `ids`."""
        group = sdk.GroupSyncRead(self.port, self.packets, address, length)
        for servo_id in ids:
            group.addParam(servo_id)
        result = self._guard(group.fastSyncRead if fast else group.txRxPacket,
                             f'{"fast " if fast else ""}sync read at {address}')
        waited = (f' after {self.port.getTimeSinceStart():.1f} ms'
                  if result != sdk.COMM_SUCCESS else '')
        _check(result, f'{"fast " if fast else ""}sync read of {length} bytes at {address}'
                       f'{waited}')
        return {servo_id: bytes(group.data_dict[servo_id]) for servo_id in ids}

    def sync_write(self, address, length, data):
        """Write `length` bytes at `address` of each servo: `data` is {id: bytes}."""
        group = sdk.GroupSyncWrite(self.port, self.packets, address, length)
        for servo_id, chunk in data.items():
            group.addParam(servo_id, list(chunk))
        result = self._guard(group.txPacket, f'sync write at {address}')
        _check(result, f'sync write of {length} bytes at {address}')
