# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A record of what the emulated servos did to the simulated robot: one JSON line per step.

:class:`RecordingPhysics` wraps a physics with ``snapshot()`` (a
:class:`rotation_control.servo.physics.SimulatorPhysics`): the state before the first bus write,
after every step, and at close (torque as the last writes left it), each with the number of
servos whose torque is on. Tests read the file to see
the simulated robot (CM height, base pose, which geometry touches the ground) that the driver
only sees through joint readings.
"""
import json
import time
from pathlib import Path


def read_records(path):
    """The records of `path` so far: none before it exists; a line being written is skipped."""
    path = Path(path)
    if not path.exists():
        return []
    out = []
    for line in path.read_text().splitlines():
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:   # the line being written
            pass
    return out


class RecordingPhysics:
    """`physics` with every step appended to the JSON-lines file at `path`.

    Args:
        physics: a physics with ``apply``, ``apply_law``, ``read`` and ``snapshot``.
        path: file to write (truncated at start).
        torque_on: callable returning how many servos have torque on (or None).
    """

    def __init__(self, physics, path, torque_on=lambda: None):
        self.physics = physics
        self.torque_on = torque_on
        self.steps = 0
        self._file = open(path, 'w', buffering=1)       # line-buffered: readable while running
        self._write()

    def __getattr__(self, name):
        return getattr(self.physics, name)

    def apply(self, joint_torques):
        """Step the physics (see the wrapped physics), then record the new state."""
        self.physics.apply(joint_torques)
        self.steps += 1
        self._write()

    def apply_law(self, law):
        """Step the physics with servos closing their own loop (see the wrapped physics).

        Then record the new state.
        """
        self.physics.apply_law(law)
        self.steps += 1
        self._write()

    def read(self):
        """The wrapped physics' joint readings."""
        return self.physics.read()

    def _write(self):
        line = {'step': self.steps, 'wall': round(time.monotonic(), 6),
                'torque_on': self.torque_on(), **self.physics.snapshot()}
        self._file.write(json.dumps(line) + '\n')

    def close(self):
        """Record the final state (torque as the bus left it), then close the file."""
        self._write()
        self._file.close()
