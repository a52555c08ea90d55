# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""HeapFreeze: what exists at a freeze is out of the collector's reach, what comes later is not."""
import gc
import weakref

from rotation_control.heap_freeze import HeapFreeze


class _Node:
    pass


def _cycle():
    """A garbage cycle (two objects referring to each other) and a weak reference to it."""
    a, b = _Node(), _Node()
    a.other, b.other = b, a
    return weakref.ref(a)


def test_a_frozen_cycle_is_skipped_and_a_later_one_collected():
    """A full collection walks only the objects made after the last freeze."""
    gc.collect()
    try:
        before = _cycle()
        frozen = HeapFreeze(settle=(0.0,))
        after = _cycle()
        gc.collect()
        assert before() is not None        # frozen: not walked, not freed
        assert after() is None             # made after the freeze: collected
        third = _cycle()
        frozen.poll()                      # settle 0 s has passed: the second freeze
        gc.collect()
        assert third() is not None
        assert gc.get_freeze_count() > 0
    finally:
        gc.unfreeze()
        gc.collect()
    assert before() is None and third() is None   # back in reach once unfrozen


def test_collect_first_frees_the_garbage_of_start_up_instead_of_freezing_it():
    """`collect=True` collects before freezing, so no cycle of start-up is kept forever."""
    gc.collect()
    try:
        garbage = _cycle()
        HeapFreeze(settle=(), collect=True)
        assert garbage() is None
    finally:
        gc.unfreeze()
