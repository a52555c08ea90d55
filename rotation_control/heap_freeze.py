# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Python's cyclic garbage collector kept out of the servo bus's deadlines.

Not in the paper. A full (generation 2) collection walks every container object a process
holds: after start-up a node or the servo emulator holds about 40 000-55 000 (MuJoCo, pinocchio,
rclpy, the controller), and one collection took 21-35 ms on the 2-core development machine, all
of it with the GIL held. In the servo bus's reading thread that is a reply that arrives while the
SDK is not looking, counted as missing when the SDK looks again after its timeout; in the
emulator, a reply sent that much later. ``gc.freeze()`` moves every object that exists into a
permanent generation the collector skips, so later collections walk only what was made since
(0.3 ms). The objects of start-up live as long as the process; freezing them loses nothing but
the collection of cycles among them, which start-up does not leave behind in any number.
"""
import gc
import time


class HeapFreeze:
    """Freeze the heap now, and again at each of `settle` seconds later.

    The later freezes take in what the first ticks build once (compiled kernels, QP
    workspaces, message types). Call :meth:`poll` from a loop. `collect`: collect before the
    first freeze (only where no deadline runs yet: it holds the GIL for the whole collection).
    """

    def __init__(self, settle: tuple[float, ...] = (10.0, 30.0), collect: bool = False) -> None:
        if collect:
            gc.collect()
        gc.freeze()
        start = time.monotonic()
        self._again_at = sorted(start + s for s in settle)

    def poll(self) -> None:
        """Freeze again when the next of `settle` has passed (cheap: no collection)."""
        if self._again_at and time.monotonic() >= self._again_at[0]:
            gc.freeze()
            self._again_at.pop(0)
