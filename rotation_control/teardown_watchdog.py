# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A bound on a process's DDS teardown that holds while a native call holds the GIL.

Not in the paper. Fast DDS (3.2-3.6) has an open deadlock between deleting an endpoint and a
remote participant's lease running out (eProsima/Fast-DDS#6502): the thread deleting a
DataWriter waits for the event thread's timer callback to finish, while that callback (the
removal of a peer that died without saying so, e.g. a SIGKILLed node) waits for a lock the
deleting thread holds. rclpy makes that call with the GIL held, so no Python thread, signal
handler or timeout can act again; SIGTERM and SIGKILL from the launcher were the only way out,
and the process's exit code was lost.

POSIX timers do that without any thread of ours: :func:`exit_after` creates two SIGEV_THREAD
timers (``timer_create``), whose expiry makes the C library call a function of one pointer-sized
argument on a thread of its own. The first calls ``warnx(why)`` (the reason, on stderr), the
second ``_exit(code)``; ``faulthandler`` prints every Python thread's stack before both. A node
arms it after its own closing (safe command, statistics, recordings), so what a hang cuts short
is only DDS's goodbye to its peers: they drop this participant when its lease runs out instead
of at once. Linux (glibc) only; elsewhere it does nothing but the stack dump.
"""
import ctypes
import faulthandler
import sys

CLOCK_MONOTONIC = 1
SIGEV_THREAD = 2
WARN_AHEAD = 0.1    # s: the reason is written this long before the exit
STACKS_AHEAD = 0.2  # s: the Python stacks this long before


class _SigEvent(ctypes.Structure):
    """``struct sigevent`` of Linux (64 bytes) with the SIGEV_THREAD members."""

    _fields_ = [('value', ctypes.c_void_p), ('signo', ctypes.c_int), ('notify', ctypes.c_int),
                ('function', ctypes.c_void_p), ('attributes', ctypes.c_void_p),
                ('_pad', ctypes.c_byte * 32)]


class _TimeSpec(ctypes.Structure):
    _fields_ = [('sec', ctypes.c_long), ('nsec', ctypes.c_long)]


class _ITimerSpec(ctypes.Structure):
    _fields_ = [('interval', _TimeSpec), ('value', _TimeSpec)]


class Watchdog:
    """An armed :func:`exit_after`; :meth:`cancel` disarms it."""

    def __init__(self, libc, timers, keep):
        self._libc, self._timers, self._keep = libc, timers, keep

    def cancel(self):
        """The process goes on: no exit, no message."""
        for timer in self._timers:
            self._libc.timer_delete(timer)
        self._timers = []
        faulthandler.cancel_dump_traceback_later()
        if self in _ARMED:
            _ARMED.remove(self)


_ARMED = []   # armed watchdogs: their message buffers live until they are cancelled or fire


def exit_after(seconds, code, why):
    """Exit the process with `code` in `seconds` [s] unless cancelled, whatever holds the GIL.

    Writes `why` to stderr a little before, and every Python thread's stack (faulthandler)
    before that. Returns a :class:`Watchdog`.
    """
    faulthandler.dump_traceback_later(max(seconds - STACKS_AHEAD, 0.01))
    if not sys.platform.startswith('linux'):
        return Watchdog(None, [], None)
    libc = ctypes.CDLL(None, use_errno=True)
    libc.timer_create.argtypes = [ctypes.c_int, ctypes.POINTER(_SigEvent),
                                  ctypes.POINTER(ctypes.c_void_p)]
    libc.timer_settime.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.POINTER(_ITimerSpec),
                                   ctypes.c_void_p]
    libc.timer_delete.argtypes = [ctypes.c_void_p]
    # No '%' in the message: warnx takes it as its format
    message = ctypes.create_string_buffer(why.replace('%', 'percent').encode())
    timers = []
    for function, argument, at in (
            (libc.warnx, ctypes.cast(message, ctypes.c_void_p).value, seconds - WARN_AHEAD),
            (libc._exit, code, seconds)):
        event = _SigEvent(value=argument, notify=SIGEV_THREAD,
                          function=ctypes.cast(function, ctypes.c_void_p).value)
        timer = ctypes.c_void_p()
        if libc.timer_create(CLOCK_MONOTONIC, ctypes.byref(event), ctypes.byref(timer)):
            print(f'teardown watchdog not armed: timer_create: '
                  f'{ctypes.get_errno()}', file=sys.stderr)
            break
        at = max(at, 0.001)
        spec = _ITimerSpec(value=_TimeSpec(int(at), int(at % 1 * 1e9)))
        libc.timer_settime(timer, 0, ctypes.byref(spec), None)
        timers.append(timer)
    watchdog = Watchdog(libc, timers, message)
    _ARMED.append(watchdog)
    return watchdog
