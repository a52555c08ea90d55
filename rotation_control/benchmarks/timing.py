# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Timing helpers shared by the benchmarks."""
import time

import numpy as np


def summarize(seconds):
    """Return median, p99, mean, min and count of a sequence of durations in [s], reported in [ms]."""
    a = np.asarray(seconds, dtype=float) * 1e3
    if a.size == 0:
        return {'n': 0}
    return {
        'median_ms': float(np.median(a)),
        'p99_ms': float(np.percentile(a, 99)),
        'mean_ms': float(a.mean()),
        'min_ms': float(a.min()),
        'n': int(a.size),
    }


def time_calls(fn, repeat):
    """Call `fn()` `repeat` times; return the list of durations in [s]."""
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out
