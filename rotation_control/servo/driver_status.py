# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The servo driver's status for ``/diagnostics``.

Counters, the recent faults' window and the level (ok, warn, error) of
:class:`~rotation_control.servo.driver.ServoDriver`.

A mixin: it reads the driver's state (``state``, ``counters``, ``settings``, ``clock``).
"""
import collections
import enum

from rotation_control.servo.control_table import FAULT_NAMES


class State(enum.Enum):
    """Lifecycle state of the driver."""

    UNCONFIGURED = 'unconfigured'
    INACTIVE = 'inactive'
    ACTIVE = 'active'
    SAFE = 'safe'
    FINALIZED = 'finalized'


class DriverStatus:
    """Plain-data status and health level of the servo driver."""

    def status(self):
        """Plain-data status for /diagnostics.

        State, `level` ('ok', 'warn', 'error'; see :meth:`_level`), counters since start, the
        last `warn_window`'s faults, hardware errors by servo, the last error, the last 20
        retried transfers' errors (with how long the reply was waited for and how many of its
        bytes came after that), warnings.
        """
        return {
            'state': self.state.value,
            'level': self._level(),
            'port': self.config.port,
            'baudrate': self.config.baudrate,
            'fast_read': self.fast_read,
            'port_open': self.bus is not None,
            'counters': dict(self.counters),
            'hardware_errors': {i: [k for k, b in FAULT_NAMES.items() if bits & b]
                                for i, bits in self.hardware_errors.items()},
            'failed_ticks_in_row': self._failed_ticks,
            'recent_faults': self.recent_faults(),
            'last_error': self.last_error,
            'transfer_errors': list(self.transfer_errors),
            'warnings': list(self.warnings),
        }

    def _event(self, kind):
        now = self.clock()
        self._recent.append((now, kind))
        self._forget_before(now - self.settings.warn_window)   # bounded without status calls

    def _forget_before(self, horizon):
        while self._recent and self._recent[0][0] < horizon:
            self._recent.popleft()

    def recent_faults(self):
        """Failed ticks, refused commands and retried transfers of the last `warn_window` s, by kind."""
        self._forget_before(self.clock() - self.settings.warn_window)
        return dict(collections.Counter(kind for _, kind in self._recent))

    def _level(self):
        """The driver's level: 'error', 'warn' or 'ok'.

        'error' in the safe state; 'warn' with warnings, after a hardware error (until the driver
        is made again), for `warn_window` after a failed tick or a refused command, and while more
        than `warn_retries` retried transfers fall within that window; else 'ok'.

        A transfer that one retry recovered leaves the tick intact (it is counted): a bus that
        drops a reply now and then is healthy, one that does it every second is not.
        """
        if self.state == State.SAFE:
            return 'error'
        recent = self.recent_faults()
        if (self.warnings or self.counters['hardware_errors'] or self.counters['reboots']
                or recent.get('failed_tick') or recent.get('rejected')
                or recent.get('retry', 0) > self.settings.warn_retries):
            return 'warn'
        return 'ok'
