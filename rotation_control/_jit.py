# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Numba's ``njit`` where numba is installed, else the plain Python function (slower)."""
try:
    from numba import njit as _numba_njit
    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - numba is in the core dependencies
    _numba_njit = None  # type: ignore[assignment]
    HAVE_NUMBA = False


def njit(fn):
    """Compile `fn` in nopython mode with an on-disk cache, or return it unchanged."""
    if _numba_njit is None:
        return fn
    return _numba_njit(cache=True, nogil=True)(fn)
