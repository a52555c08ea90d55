# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Match the messages of one tick across topics by their exact stamp."""


class StampSync:
    """Collects one message per topic key; calls ``on_complete(stamp_ns, msgs)`` once per stamp.

    Older stamps still incomplete are dropped when a newer stamp completes. A complete stamp seen
    again (the hardware re-publishes a tick while it waits for its first command) calls
    ``on_repeat(stamp_ns)`` instead, so a node re-sends its cached output without recomputing.

    Args:
        keys: topic keys that make a tick complete.
        on_complete: callable(stamp_ns, dict key -> message).
        on_repeat: callable(stamp_ns) or None.
        max_pending: stamps kept waiting at most.
    """

    def __init__(self, keys, on_complete, on_repeat=None, max_pending=20):
        self.keys = frozenset(keys)
        self.on_complete, self.on_repeat = on_complete, on_repeat
        self.max_pending = int(max_pending)
        self.pending = {}
        self.last_complete = None
        self.dropped = 0
        self._repeats = {}

    def add(self, key, stamp_ns, msg):
        """Add the message of topic `key` stamped `stamp_ns` [ns]."""
        if self.last_complete is not None and stamp_ns <= self.last_complete:
            if stamp_ns == self.last_complete and self.on_repeat is not None:
                self._repeats.setdefault(stamp_ns, set()).add(key)
                if self._repeats[stamp_ns] >= self.keys:
                    self._repeats.clear()
                    self.on_repeat(stamp_ns)
            return
        slot = self.pending.setdefault(stamp_ns, {})
        slot[key] = msg
        if len(slot) == len(self.keys):
            for old in [s for s in self.pending if s < stamp_ns]:
                del self.pending[old]
                self.dropped += 1
            del self.pending[stamp_ns]
            self.last_complete = stamp_ns
            self._repeats = {}
            self.on_complete(stamp_ns, slot)
        elif len(self.pending) > self.max_pending:
            del self.pending[min(self.pending)]
            self.dropped += 1

    def reset(self):
        """Forget everything (a new run: time went backwards)."""
        self.pending.clear()
        self.last_complete = None
        self._repeats = {}
