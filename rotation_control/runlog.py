# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run logs: what a run did, tick by tick, in one .npz file.

Fields (N ticks, K candidate contacts): ``t`` (N) [s]; ``q`` (N, nq) and ``v`` (N, nv) in pinocchio
conventions at the start of each tick; ``tau`` (N, nv - 6) joint torques applied during the tick
[N m]; ``joint_names``; ``urdf`` (the URDF text); ``contact_names`` (K); ``contact_forces`` (N, K, 3)
world-frame force on each contact at the end of the tick [N], zero when not touching; ``meta``
(JSON: behavior, sim, control and physics timesteps, seed, ...). Rotation indices per tick:
``com`` (N, 3) [m], ``L`` (N, 3), ``H`` (N, 3) about the CM, ``omega`` (N, 3) [rad/s], ``phi``
(N, 3) the integrated excursion vector [rad]; further arrays may be added by behaviors.
"""
import json
import os
from pathlib import Path

import numpy as np

from rotation_control.errors import ConfigError

REQUIRED = ('t', 'q', 'v', 'tau', 'joint_names', 'urdf', 'contact_names', 'contact_forces', 'meta')


class RunRecorder:
    """Collects per-tick arrays; :meth:`save` writes them atomically (also after a failed run)."""

    def __init__(self, robot, meta):
        self.robot = robot
        self.meta = dict(meta)
        self.series = {}

    def append(self, **values):
        """Append one tick's values, e.g. ``append(t=..., q=..., tau=...)``."""
        converted = {key: np.array(value, dtype=float) for key, value in values.items()}
        for key, value in converted.items():
            self.series.setdefault(key, []).append(value)

    def __len__(self):
        """Whole ticks recorded: a tick cut short by a signal between two series is not one."""
        return min((len(values) for values in self.series.values()), default=0)

    def arrays(self):
        """The log as a dict of arrays (as written by :meth:`save`), whole ticks only."""
        n = len(self)
        out = {key: np.array(values[:n]) for key, values in self.series.items()}
        r = self.robot   # a run stopped before its first tick: empty series of the right shapes
        for key, shape in (('t', (0,)), ('q', (0, r.nq)), ('v', (0, r.nv)), ('tau', (0, r.na)),
                           ('contact_forces', (0, len(r.contact_names), 3))):
            out.setdefault(key, np.zeros(shape))
        out['joint_names'] = np.array(self.robot.joint_names)
        out['contact_names'] = np.array(self.robot.contact_names)
        out['urdf'] = np.array(self.robot.urdf_text)
        out['meta'] = np.array(json.dumps(self.meta))
        return out

    def save(self, path):
        """Write the log to `path` (.npz) via a temporary file, so a crash never leaves half a file."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + '.tmp.npz')
        np.savez_compressed(tmp, **self.arrays())
        os.replace(tmp, path)
        return path


def load_run(path):
    """Load a run log; returns a dict with ``meta`` decoded from JSON."""
    try:
        with np.load(path, allow_pickle=False) as f:
            data = {key: f[key] for key in f.files}
    except (OSError, ValueError) as exc:
        raise ConfigError(f'{path}: not a readable run log: {exc}') from exc
    missing = [k for k in REQUIRED if k not in data]
    if missing:
        raise ConfigError(f'{path}: run log lacks {", ".join(missing)}')
    data['meta'] = json.loads(str(data['meta']))
    return data
