# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Numba's ``njit`` where numba is installed, else the plain Python function (slower)."""
from collections.abc import Callable
from typing import Any, TypeVar, cast

try:
    from numba import njit as _numba_njit
    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - numba is in the core dependencies
    _numba_njit = None  # type: ignore[assignment]
    HAVE_NUMBA = False

# A compiled function is called as the Python function it compiles (same arguments and results)
_Function = TypeVar('_Function', bound=Callable[..., Any])


def njit(fn: _Function) -> _Function:
    """Compile `fn` in nopython mode with an on-disk cache, or return it unchanged."""
    if _numba_njit is None:
        return fn
    return cast(_Function, _numba_njit(cache=True, nogil=True)(fn))
