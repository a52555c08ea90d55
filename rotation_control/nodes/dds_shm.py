# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Fast DDS shared-memory files in /dev/shm: find the ones no living process holds, remove them.

A Fast DDS participant keeps segments (``fastdds_<id>``) and ports (``fastdds_port<N>``), each with
an ``_el`` file it holds an exclusive ``flock`` on while alive, and a ``sem.<port>_mutex``. A
process that exits cleanly removes its files; one that is killed leaves them. Older releases name
them ``fastrtps_*`` and data-sharing uses ``fast_datasharing_*``.
"""
import fcntl
import os
from pathlib import Path

SHM = Path('/dev/shm')
PREFIXES = ('fastdds_', 'fastrtps_', 'fast_datasharing_')


def snapshot(root=SHM):
    """Names of the Fast DDS files in `root` now."""
    if not root.is_dir():
        return set()
    return {p.name for p in root.iterdir() if p.name.startswith(PREFIXES)
            or p.name.startswith(tuple('sem.' + x for x in PREFIXES))}


def _held(lock_file):
    try:
        fd = os.open(lock_file, os.O_RDWR)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return True
    else:
        fcntl.flock(fd, fcntl.LOCK_UN)
        return False
    finally:
        os.close(fd)


def remove_stale(since=None, root=SHM):
    """Remove Fast DDS files no living process holds.

    Only names not in `since` (a snapshot taken before our processes started) when given. Returns
    the names removed.

    A segment or port goes with its ``_el`` lock file once no process holds that lock; a port
    whose ``_el`` is already gone (its last listener exited) goes with its ``sem.*_mutex``.
    """
    removed = []
    new = snapshot(root) - set(since or ())
    for name in sorted(new):
        if name.startswith('sem.') or name.endswith('_el'):
            continue
        lock = root / f'{name}_el'
        if lock.exists() and _held(lock):
            continue
        if not lock.exists() and not name.startswith(tuple(p + 'port' for p in PREFIXES)):
            continue  # a segment without its lock file: not ours to judge
        for victim in (name, f'{name}_el', f'sem.{name}_mutex'):
            try:
                (root / victim).unlink()
                removed.append(victim)
            except FileNotFoundError:
                pass
    return removed
