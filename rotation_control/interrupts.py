# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Signals that end a run as an exception, so the run's ``finally`` writes its log.

SIGTERM (a ``kill``, a job scheduler, a container stop) and SIGHUP (a closed terminal) end a
Python process without unwinding: nothing in ``finally`` runs. SIGINT is Python's
KeyboardInterrupt only where the parent left it at its default: a process started in the
background by a shell script inherits SIGINT ignored and cannot be interrupted at all.
:func:`interruptible` installs one handler for all three for the duration of a block; the first
signal raises :class:`Interrupted` (a KeyboardInterrupt naming the signal) in the main thread,
later ones are only counted, so the log being saved is not cut short by a second Ctrl-C.
Within :func:`deferred` (the log being written) a first signal waits until the block is done.
"""
import contextlib
import signal
import threading

SIGNALS = tuple(getattr(signal, name) for name in ('SIGINT', 'SIGTERM', 'SIGHUP')
                if hasattr(signal, name))


class Interrupted(KeyboardInterrupt):
    """A run ended by signal `signum` (its name in `signame`); exit code 128 + signum."""

    def __init__(self, signum):
        self.signum = int(signum)
        self.signame = signal.Signals(signum).name
        super().__init__(self.signame)

    @property
    def exit_code(self):
        """The shell's code for a process ended by this signal."""
        return 128 + self.signum


def end_reason(exc):
    """The ``end_reason`` of a run log for the exception `exc` that ended it (None: completed)."""
    if exc is None:
        return 'completed'
    if isinstance(exc, Interrupted):
        return f'interrupted: {exc.signame}'
    if isinstance(exc, KeyboardInterrupt):
        return 'interrupted: SIGINT'
    return f'error: {type(exc).__name__}: {exc}'


_DEFER = {'depth': 0, 'pending': None}


@contextlib.contextmanager
def deferred():
    """Within the block a signal caught by :func:`interruptible` raises only after it.

    For writing a log: a half-written file is worse than a slightly later exit.
    """
    _DEFER['depth'] += 1
    try:
        yield
    finally:
        _DEFER['depth'] -= 1
        pending, _DEFER['pending'] = _DEFER['pending'], None
        if pending is not None and _DEFER['depth'] == 0:
            raise Interrupted(pending)


@contextlib.contextmanager
def interruptible():
    """Within the block, SIGINT, SIGTERM and SIGHUP raise :class:`Interrupted` once.

    The handlers are set even where the parent left a signal ignored, and restored after. Only
    the main thread can set handlers; elsewhere the block runs unchanged.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    fired = []

    def handler(signum, frame):
        fired.append(signum)
        if len(fired) > 1:
            return
        if _DEFER['depth']:
            _DEFER['pending'] = signum
            return
        raise Interrupted(signum)

    previous = {}
    for sig in SIGNALS:
        previous[sig] = signal.signal(sig, handler)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, set(SIGNALS))
    try:
        yield fired
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old if old is not None else signal.SIG_DFL)
