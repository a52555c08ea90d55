# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Serve a :class:`~rotation_control.servo.emulator.ServoBus` on a pseudo-terminal.

The slave side's path is symlinked at `link` so a driver opens it like ``/dev/ttyUSB0``; pyserial
sets any baud rate on a pty (custom rates through ``BOTHER``). A thread reads instruction bytes
from the master side, parses them, and writes each servo's reply after its return delay; with
`pace=True` it also waits the time the bytes would take on a wire at the line's baud rate, so
timings measured through the emulator include the bus transfer time.

:meth:`vanish` closes the pty and removes the link (the driver's reads and writes fail as with an
unplugged USB adapter); :meth:`restore` opens a new pty at the same link.
"""
import array
import fcntl
import os
import pty
import select
import termios
import threading
import time
import tty
from pathlib import Path

from rotation_control.errors import ServoError
from rotation_control.servo.protocol import StreamParser

TCGETS2 = 0x802C542A        # Linux ioctl: struct termios2 with c_ispeed/c_ospeed
BITS_PER_BYTE = 10          # start bit, 8 data bits, stop bit


def line_baudrate(fd):
    """Baud rate [bit/s] the client configured on the tty `fd` (0 if unknown)."""
    speed = termios.tcgetattr(fd)[5]
    if speed == getattr(termios, 'BOTHER', 0o010000):
        buf = array.array('i', [0] * 64)
        try:
            fcntl.ioctl(fd, TCGETS2, buf)
            return int(buf[10])         # c_ospeed
        except OSError:
            return 0
    return _SPEEDS.get(speed, 0)


_SPEEDS = {getattr(termios, n): int(n[1:]) for n in dir(termios)
           if n.startswith('B') and n[1:].isdigit()}


def _spin_until(deadline):
    while True:
        left = deadline - time.perf_counter()
        if left <= 0:
            return
        if left > 2e-4:
            time.sleep(left - 1e-4)


class PtyLink:
    """A pty serving `bus`; the slave path is linked at `link` (if given).

    Use as a context manager or call :meth:`start` / :meth:`stop`.
    """

    def __init__(self, bus, link=None, pace=False):
        self.bus = bus
        self.link = Path(link) if link else None
        self.pace = pace
        self.master = self.slave = None
        self.parser = StreamParser()
        self.request_errors = []
        self.handler_errors = []      # exceptions of the bus (physics) while handling a packet
        self._stop = threading.Event()
        self._thread = None
        self._io = threading.Lock()
        self._busy = False
        self._wire_free_at = 0.0     # perf_counter time the paced wire is free again

    @property
    def path(self):
        """Path a client opens: the link if any, else the pty slave device."""
        return str(self.link) if self.link else os.ttyname(self.slave)

    def _open(self):
        master, slave = pty.openpty()
        tty.setraw(slave)
        self.master, self.slave = master, slave
        if self.link:
            tmp = self.link.with_name(self.link.name + '.tmp')
            if tmp.is_symlink() or tmp.exists():
                tmp.unlink()
            tmp.symlink_to(os.ttyname(slave))
            os.replace(tmp, self.link)

    def _close(self):
        with self._io:
            for fd in (self.master, self.slave):
                if fd is not None:
                    os.close(fd)
            self.master = self.slave = None
        if self.link and self.link.is_symlink():
            self.link.unlink()

    def start(self):
        """Open the pty and start serving."""
        if self.link and self.link.exists() and not self.link.is_symlink():
            raise ServoError(f'{self.link} exists and is not a symlink; choose another --link')
        self._open()
        self._stop.clear()
        self._thread = threading.Thread(target=self._serve, name='servo-emulator', daemon=True)
        self._thread.start()
        return self

    def stop(self):
        """Stop serving and remove the pty and link."""
        self._stop.set()
        if self._thread:
            self._thread.join(timeout=2.0)
        self._close()

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()

    def vanish(self):
        """Unplug: close the pty and remove the link; the bus state is kept."""
        self._close()

    def restore(self):
        """Plug back in: a new pty at the same link."""
        with self._io:
            self.parser = StreamParser()
            self._open()

    def settle(self, timeout=1.0):
        """Wait until every byte written to the pty so far has been handled."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self._io:
                master = self.master
                pending = master is not None and select.select([master], [], [], 0)[0]
            if not pending and not self._busy:
                return
            time.sleep(0.0005)

    def _serve(self):
        while not self._stop.is_set():
            master = self.master
            if master is None:
                time.sleep(0.002)
                continue
            try:
                ready, _, _ = select.select([master], [], [], 0.05)
                if not ready:
                    continue
                self._busy = True
                data = os.read(master, 4096)
            except (OSError, ValueError):   # closed under us (vanish) or client hung up
                self._busy = False
                time.sleep(0.002)
                continue
            t_end = time.perf_counter()
            packets, errors = self.parser.feed(data)
            self.request_errors += errors
            for packet in packets:
                t_end = self._answer(master, packet, t_end)
            self._busy = False

    def _answer(self, master, packet, t_received):
        """Send the replies to `packet`; return when the last byte would have left the wire."""
        try:
            line_baud = line_baudrate(self.slave)
        except (OSError, TypeError, termios.error):
            line_baud = 0
        baud = line_baud if self.pace else 0
        t = max(t_received, self._wire_free_at) if baud else t_received
        if baud:
            t += len(packet.raw) * BITS_PER_BYTE / baud
        try:
            replies = self.bus.handle(packet, line_baud)
        except Exception as exc:      # noqa: BLE001  e.g. the simulator failed: keep serving
            self.handler_errors.append(f'{type(exc).__name__}: {exc}')
            replies = []
        for reply in replies:
            t += reply.delay + (len(reply.data) * BITS_PER_BYTE / baud if baud else 0.0)
            _spin_until(t)
            try:
                with self._io:
                    if self.master == master:
                        os.write(master, reply.data)
            except OSError:
                break
        self._wire_free_at = t
        try:
            self.bus.step_physics()
        except Exception as exc:      # noqa: BLE001  the simulator failed: keep serving
            self.handler_errors.append(f'{type(exc).__name__}: {exc}')
        return t
