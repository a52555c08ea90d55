# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Bytes on the wire and time per control tick of a Dynamixel bus, from the packet formats.

A byte takes 10 bit times (start, 8 data, stop). Packet sizes (header 4, ID 1, length 2,
instruction 1, CRC 2, plus parameters; status packets add the error byte):
  Sync Read request 14 + N, each reply 11 + L; Fast Sync Read reply 8 + N (L + 4);
  Sync Write 14 + N (L + 1). Each replying servo first waits its return delay.
"""
from dataclasses import dataclass

from rotation_control.servo.control_table import (CURRENT_WRITE_BLOCK, POSITION_WRITE_BLOCK,
                                                  READ_BLOCK)

BITS_PER_BYTE = 10


def sync_read_request(n):
    """Bytes of a (Fast) Sync Read instruction for `n` servos."""
    return 14 + n


def status_reply(length):
    """Bytes of one status packet carrying `length` data bytes."""
    return 11 + length


def fast_sync_read_reply(n, length):
    """Bytes of the one combined Fast Sync Read reply of `n` servos, `length` bytes each."""
    return 8 + n * (length + 4)


def sync_write(n, length):
    """Bytes of a Sync Write of `length` bytes to each of `n` servos."""
    return 14 + n * (length + 1)


@dataclass(frozen=True)
class TickBytes:
    """Bytes sent and received in one tick, and the number of replies (each pays a delay)."""

    sent: int
    received: int
    replies: int

    def seconds(self, baudrate, return_delay=0.0):
        """Time [s] on the wire at `baudrate` [bit/s] with `return_delay` [s] per reply."""
        return (self.sent + self.received) * BITS_PER_BYTE / baudrate + self.replies * return_delay


def tick_bytes(n, fast=True, position_mode=False):
    """Bytes of one tick for `n` servos.

    One read of present current..position and one write (Goal Current, or Goal Current..Goal
    Position in current-based position mode).
    """
    length = READ_BLOCK[1]
    write = (POSITION_WRITE_BLOCK if position_mode else CURRENT_WRITE_BLOCK)[1]
    if fast:
        received, replies = fast_sync_read_reply(n, length), n
    else:
        received, replies = n * status_reply(length), n
    return TickBytes(sync_read_request(n) + sync_write(n, write), received, replies)
