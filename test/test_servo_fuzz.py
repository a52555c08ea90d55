# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Seeded fuzzing of the Protocol 2.0 layer and the servo emulator.

Thousands of packets per run, from a seeded generator: well-formed instruction packets of every
instruction (valid and invalid IDs, addresses, lengths), then mutated (bit flips, truncation,
insertion, splices of two packets, random bytes). They go through the same path as on the pty:
:class:`StreamParser` in random-sized chunks, then :meth:`ServoBus.handle`. Neither side may
raise anything but what it documents, and every reply the emulator sends must be a valid
Protocol 2.0 status packet (CRC, length, ID, ERR byte). The driver's side of the protocol
(decoding status packets) gets mutated status packets: it either decodes them or raises
PacketError.
"""
import random

import pytest

from rotation_control.servo.config import load_bus_config
from rotation_control.servo.control_table import TABLE_SIZE
from rotation_control.servo.emulator import ServoBus
from rotation_control.servo.protocol import (BROADCAST_ID, HEADER, MAX_ID, STATUS, Instruction,
                                             PacketError, StatusError, StreamParser, crc16,
                                             decode, instruction_packet, le, status_packet)

PACKETS = 4000
SEEDS = (1, 2, 3)
VALID_ERRORS = {int(e) for e in StatusError}


def _ids(rng, bus_ids):
    roll = rng.random()
    if roll < 0.6:
        return rng.choice(bus_ids)
    if roll < 0.75:
        return BROADCAST_ID
    return rng.randrange(0, MAX_ID + 1)


def _params(rng, instruction, bus_ids):
    """Parameters that are mostly well-formed for `instruction`, sometimes not at all."""
    if rng.random() < 0.15:
        return bytes(rng.randrange(256) for _ in range(rng.randrange(0, 40)))
    address = rng.randrange(0, TABLE_SIZE + 8)
    length = rng.choice((1, 2, 4, 6, 10, rng.randrange(0, 300)))
    ids = [rng.choice(bus_ids) for _ in range(rng.randrange(1, 6))]
    if instruction in (Instruction.READ,):
        return le(address, 2) + le(length, 2)
    if instruction == Instruction.WRITE:
        return le(address, 2) + bytes(rng.randrange(256) for _ in range(rng.randrange(1, 8)))
    if instruction in (Instruction.SYNC_READ, Instruction.FAST_SYNC_READ):
        return le(address, 2) + le(length, 2) + bytes(ids)
    if instruction == Instruction.SYNC_WRITE:
        n = rng.randrange(1, 5)
        return le(address, 2) + le(n, 2) + b''.join(
            bytes([i]) + bytes(rng.randrange(256) for _ in range(n)) for i in ids)
    if instruction in (Instruction.BULK_READ, Instruction.FAST_BULK_READ):
        return b''.join(bytes([i]) + le(rng.randrange(0, TABLE_SIZE), 2) + le(
            rng.randrange(1, 12), 2) for i in ids)
    if instruction == Instruction.BULK_WRITE:
        out = b''
        for i in ids:
            n = rng.randrange(1, 5)
            out += bytes([i]) + le(rng.randrange(0, TABLE_SIZE), 2) + le(n, 2) + bytes(
                rng.randrange(256) for _ in range(n))
        return out
    return bytes(rng.randrange(256) for _ in range(rng.randrange(0, 6)))


def _mutate(rng, wire):
    wire = bytearray(wire)
    kind = rng.randrange(6)
    if kind == 0:                             # bit flips
        for _ in range(rng.randrange(1, 4)):
            k = rng.randrange(len(wire))
            wire[k] ^= 1 << rng.randrange(8)
    elif kind == 1:                           # truncation
        del wire[rng.randrange(1, len(wire)):]
    elif kind == 2:                           # insertion (a header now and then)
        k = rng.randrange(len(wire) + 1)
        wire[k:k] = HEADER if rng.random() < 0.3 else bytes([rng.randrange(256)])
    elif kind == 3:                           # a length field that lies
        wire[5:7] = le(rng.randrange(0, 2000), 2)
        wire[-2:] = le(crc16(bytes(wire[:-2])), 2)    # with a CRC that agrees
    elif kind == 4:                           # random bytes
        wire = bytearray(rng.randrange(256) for _ in range(rng.randrange(1, 30)))
    return bytes(wire)


def _check_reply(reply):
    """The wire bytes of one reply are a valid status packet (or a valid Fast Read chain)."""
    if reply.chain:
        data = reply.data
        assert data[:4] == HEADER and data[4] == BROADCAST_ID and data[7] == STATUS
        assert (data[5] | data[6] << 8) == len(data) - 7
        assert crc16(data[:-2]) == (data[-2] | data[-1] << 8)
        return
    packet = decode(reply.data)
    assert packet.is_status
    assert 0 <= packet.packet_id <= MAX_ID
    assert packet.error & 0x7F in VALID_ERRORS
    assert packet.packet_id == reply.servo_id


@pytest.mark.parametrize('seed', SEEDS)
def test_random_and_mutated_packets_never_crash_the_emulator_and_replies_are_valid(seed):
    """PACKETS packets per seed through the parser and the emulated bus.

    No exception, every reply valid, and corrupt requests counted by the parser instead of reaching
    the bus.
    """
    rng = random.Random(seed)
    bus = ServoBus.from_config(load_bus_config('servos.yaml'))
    bus_ids = sorted(bus.servos)
    parser = StreamParser()
    instructions = list(Instruction)
    sent = replies = mutated = 0
    for _ in range(PACKETS):
        instruction = rng.choice(instructions + [0x00, 0x7F, 0xFF])
        wire = instruction_packet(_ids(rng, bus_ids), instruction,
                                  _params(rng, instruction, bus_ids))
        if rng.random() < 0.5:
            wire = _mutate(rng, wire)
            mutated += 1
        sent += 1
        while wire:                               # the pty delivers arbitrary chunks
            n = rng.randrange(1, len(wire) + 1)
            chunk, wire = wire[:n], wire[n:]
            packets, errors = parser.feed(chunk)
            assert all(isinstance(e, PacketError) for e in errors)
            for packet in packets:
                for reply in bus.handle(packet):
                    _check_reply(reply)
                    replies += 1
                bus.step_physics()
    print(f'seed {seed}: {sent} packets ({mutated} mutated), {bus.packets_received} reached the bus, '
          f'{parser.corrupt} corrupt ones dropped by the parser, {replies} replies, all valid')
    assert bus.packets_received > PACKETS // 3 and replies > PACKETS // 10 and parser.corrupt > 0


@pytest.mark.parametrize('seed', SEEDS)
def test_mutated_status_packets_decode_or_raise_packet_error(seed):
    """The driver's side.

    A mutated status packet either decodes to a status packet with the CRC it carries, or raises
    PacketError; nothing else.
    """
    rng = random.Random(100 + seed)
    decoded = refused = 0
    for _ in range(PACKETS):
        wire = status_packet(rng.randrange(0, MAX_ID + 1), rng.randrange(256),
                             bytes(rng.randrange(256) for _ in range(rng.randrange(0, 20))))
        wire = _mutate(rng, wire)
        try:
            packet = decode(wire)
        except PacketError:
            refused += 1
            continue
        decoded += 1
        assert crc16(wire[:-2]) == (wire[-2] | wire[-1] << 8)
        assert packet.raw == wire
    print(f'seed {seed}: {decoded} mutated status packets still valid, {refused} refused')
    assert refused > PACKETS // 3
