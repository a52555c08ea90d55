# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Dynamixel Protocol 2.0 framing: CRC-16, byte stuffing, instruction and status packets.

A packet on the wire is ``FF FF FD 00 | ID | LEN_L LEN_H | INST | [ERR] PARAMS | CRC_L CRC_H``,
where LEN counts the instruction, the (stuffed) parameters and the CRC, and the CRC-16
(polynomial 0x8005, initial value 0, no reflection) covers every byte before it, stuffing
included. Stuffing inserts an extra 0xFD after any ``FF FF FD`` that appears from the instruction
byte on, so a header can only start a packet (ROBOTIS e-Manual, Protocol 2.0).
"""
import enum
from dataclasses import dataclass

from rotation_control.errors import ServoError

HEADER = b'\xff\xff\xfd\x00'
BROADCAST_ID = 0xFE
MAX_ID = 252
STATUS = 0x55
MIN_PACKET = 10          # header(4) + id + len(2) + inst + crc(2)
MAX_LENGTH = 1024        # largest LEN field accepted before a packet is called corrupt


class PacketError(ServoError):
    """A packet is malformed: bad header, length or CRC."""


class Instruction(enum.IntEnum):
    """Instruction codes of Protocol 2.0."""

    PING = 0x01
    READ = 0x02
    WRITE = 0x03
    REG_WRITE = 0x04
    ACTION = 0x05
    FACTORY_RESET = 0x06
    REBOOT = 0x08
    CLEAR = 0x10
    STATUS = 0x55
    SYNC_READ = 0x82
    SYNC_WRITE = 0x83
    FAST_SYNC_READ = 0x8A
    BULK_READ = 0x92
    BULK_WRITE = 0x93
    FAST_BULK_READ = 0x9A


class StatusError(enum.IntEnum):
    """Error numbers of the status packet's ERR byte (bits 0-6); bit 7 is the hardware alert."""

    NONE = 0x00
    RESULT_FAIL = 0x01
    INSTRUCTION = 0x02
    CRC = 0x03
    DATA_RANGE = 0x04
    DATA_LENGTH = 0x05
    DATA_LIMIT = 0x06
    ACCESS = 0x07


ALERT = 0x80


def _crc_table():
    table = []
    for i in range(256):
        crc = i << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x8005) if crc & 0x8000 else (crc << 1)
        table.append(crc & 0xFFFF)
    return tuple(table)


CRC_TABLE = _crc_table()


def crc16(data, crc=0):
    """Return the Protocol 2.0 CRC-16 of `data` (bytes), continuing from `crc`."""
    for byte in data:
        crc = ((crc << 8) ^ CRC_TABLE[((crc >> 8) ^ byte) & 0xFF]) & 0xFFFF
    return crc


def stuff(body):
    """Return `body` (instruction onward, no CRC) with 0xFD added after every ``FF FF FD``."""
    out = bytearray()
    for byte in body:
        out.append(byte)
        if byte == 0xFD and out[-3:-1] == b'\xff\xff' and len(out) >= 3:
            out.append(0xFD)
    return bytes(out)


def unstuff(body):
    """Inverse of :func:`stuff`: drop the 0xFD that follows each ``FF FF FD``."""
    out = bytearray()
    i = 0
    while i < len(body):
        out.append(body[i])
        if body[i] == 0xFD and out[-3:-1] == b'\xff\xff' and i + 1 < len(body) \
                and body[i + 1] == 0xFD:
            i += 1
        i += 1
    return bytes(out)


def frame(packet_id, body, stuffing=True):
    """Return the wire bytes of a packet with `body` = instruction byte and parameters."""
    if not 0 <= packet_id <= BROADCAST_ID or packet_id == 0xFD:
        raise PacketError(f'packet ID {packet_id} is out of range 0..{MAX_ID} or {BROADCAST_ID}')
    body = stuff(body) if stuffing else bytes(body)
    length = len(body) + 2
    head = HEADER + bytes([packet_id, length & 0xFF, length >> 8])
    crc = crc16(head + body)
    return head + body + bytes([crc & 0xFF, crc >> 8])


def instruction_packet(packet_id, instruction, params=b''):
    """Return the wire bytes of an instruction packet."""
    return frame(packet_id, bytes([int(instruction)]) + bytes(params))


def status_packet(packet_id, error=0, params=b''):
    """Return the wire bytes of a status packet with ERR byte `error`."""
    return frame(packet_id, bytes([STATUS, error]) + bytes(params))


def u16(value):
    """Little-endian 2 bytes of `value`."""
    return int(value & 0xFFFF).to_bytes(2, 'little')


def le(value, size):
    """Little-endian `size` bytes of the (possibly negative) integer `value`."""
    return int(value % (1 << (8 * size))).to_bytes(size, 'little')


def from_le(data, signed=False):
    """Integer of little-endian bytes."""
    return int.from_bytes(bytes(data), 'little', signed=signed)


@dataclass(frozen=True)
class Packet:
    """One decoded packet: `instruction` 0x55 for a status packet, which also has `error`.

    `params` are unstuffed; `raw` is the packet as it was on the wire.
    """

    packet_id: int
    instruction: int
    params: bytes
    raw: bytes
    error: int = 0

    @property
    def is_status(self):
        """True for a status (reply) packet."""
        return self.instruction == STATUS


def decode(raw, stuffing=True):
    """Decode one complete packet (wire bytes); raise :class:`PacketError` if it is corrupt."""
    raw = bytes(raw)
    if len(raw) < MIN_PACKET or raw[:4] != HEADER:
        raise PacketError(f'not a Protocol 2.0 packet: {raw[:8].hex(" ")}...')
    length = raw[5] | (raw[6] << 8)
    if length < 3 or len(raw) != length + 7:
        raise PacketError(f'length field {length} does not match the {len(raw)}-byte packet')
    crc = raw[-2] | (raw[-1] << 8)
    expected = crc16(raw[:-2])
    if crc != expected:
        raise PacketError(f'CRC mismatch: packet carries 0x{crc:04X}, bytes give 0x{expected:04X}')
    body = unstuff(raw[7:-2]) if stuffing else raw[7:-2]
    if body[0] == STATUS:
        if len(body) < 2:
            raise PacketError('status packet without an error byte')
        return Packet(raw[4], STATUS, body[2:], raw, body[1])
    return Packet(raw[4], body[0], body[1:], raw)


class StreamParser:
    """Find packets in a byte stream; corrupt ones are counted and reported, never returned.

    ``feed(data)`` returns ``(packets, errors)``: the packets completed by `data` and a
    :class:`PacketError` for each corrupt one (bad CRC, impossible length). After an error the
    parser resynchronises on the next header.
    """

    def __init__(self, max_length=MAX_LENGTH):
        self.buffer = bytearray()
        self.max_length = max_length
        self.corrupt = 0

    def feed(self, data):
        """Add `data`; return the packets and errors it completes."""
        self.buffer += data
        packets, errors = [], []
        while True:
            start = self.buffer.find(HEADER[:3])
            if start < 0:
                del self.buffer[:max(0, len(self.buffer) - 2)]
                return packets, errors
            del self.buffer[:start]
            if len(self.buffer) < 7:
                return packets, errors
            length = self.buffer[5] | (self.buffer[6] << 8)
            if self.buffer[3] != 0x00 or length < 3 or length > self.max_length:
                errors.append(PacketError(f'bad header or length {length}; resynchronising'))
                self.corrupt += 1
                del self.buffer[:3]
                continue
            if len(self.buffer) < length + 7:
                return packets, errors
            raw = bytes(self.buffer[:length + 7])
            try:
                packets.append(decode(raw))
                del self.buffer[:length + 7]
            except PacketError as exc:
                errors.append(exc)
                self.corrupt += 1
                del self.buffer[:3]
