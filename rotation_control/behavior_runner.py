# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run a behavior on a backend at the control rate, recording a run log and optional video.

One tick: read the state; compute the rotation indices (Section III-A) and advance the excursion
(Eq. 1); ask the behavior for torques; step the backend one control period; record (the torque
asked for as ``tau_command``, the one the actuators gave as ``tau``). The log's meta gets the
feasibility report (rotation_control/feasibility.py).
"""
import json
import time

import numpy as np

from rotation_control.feasibility import report_from_log
from rotation_control.indices import AngularExcursion, centroidal_state
from rotation_control.runlog import RunRecorder


class Runner:
    """Closed loop of one behavior on one backend.

    Args:
        robot: the robot model.
        backend: a :class:`rotation_control.sim.backend_interface.SimBackend`.
        behavior: a behavior (see :mod:`rotation_control.behaviors`).
        meta: extra entries for the run log's ``meta``.
    """

    def __init__(self, robot, backend, behavior, meta=None):
        self.robot, self.backend, self.behavior = robot, backend, behavior
        self.meta = {'behavior': getattr(behavior, 'name', type(behavior).__name__),
                     'control_dt': backend.control_dt,
                     'physics_dt': getattr(backend, 'physics_dt', backend.control_dt)}
        self.meta.update(meta or {})
        self.recorder = RunRecorder(robot, self.meta)
        self.excursion = AngularExcursion()
        self.on_tick = []  # callables(runner, state) run after each recorded tick (video, pushes)

    def reset(self):
        """Put the backend in the behavior's initial state."""
        q, v = self.behavior.initial_state()
        self.backend.reset(q, v)
        self.excursion = AngularExcursion()

    def tick(self):
        """One control tick; returns the state it started from."""
        state = self.backend.state()
        indices = centroidal_state(self.robot, state.q, state.v)
        tau = self.behavior.command(state, indices, self.excursion)
        self.backend.step(tau)
        applied = getattr(self.backend, 'applied_torque', lambda: tau)()
        contacts = self.backend.contact_forces()
        extra = getattr(self.behavior, 'log_values', lambda: {})()
        self.recorder.append(t=state.t, q=state.q, v=state.v, tau=applied, tau_command=tau,
                             contact_forces=contacts.forces, com=indices.com,
                             L=indices.linear_momentum, H=indices.angular_momentum,
                             omega=indices.angular_velocity, phi=self.excursion.vector, **extra)
        self.excursion.step(indices.angular_velocity, self.backend.control_dt)
        for callback in self.on_tick:
            callback(self, state)
        return state

    def run(self, duration, log_path=None):
        """Reset, then tick for `duration` [s].

        The log is saved even if a tick raises or a signal interrupts (see
        :mod:`rotation_control.interrupts`), with ``meta`` saying how far it got: ``ticks``,
        ``sim_time`` [s], ``wall_time`` [s] and ``end_reason``.
        """
        from rotation_control.interrupts import deferred, end_reason
        n = int(round(duration / self.backend.control_dt))
        t0 = time.perf_counter()
        ended = None
        try:
            self.reset()
            for _ in range(n):
                self.tick()
        except BaseException as exc:
            ended = exc
            raise
        finally:
            with deferred():
                self.meta.update(wall_time=time.perf_counter() - t0, ticks=len(self.recorder),
                                 sim_time=len(self.recorder) * self.backend.control_dt,
                                 end_reason=end_reason(ended))
                if len(self.recorder):   # what the actuators were asked for against what they give
                    self.meta['feasibility'] = report_from_log(self.recorder.arrays(), self.robot)
                self.recorder.meta.update(self.meta)
                if log_path is not None:
                    self.recorder.save(log_path)
        return self.recorder.arrays()


def summary(log):
    """Plain figures of a run log: duration, CM travel, excursion, peak torque use."""
    meta = json.loads(str(log['meta'])) if not isinstance(log['meta'], dict) else log['meta']
    return {
        'behavior': meta.get('behavior'),
        'ticks': int(len(log['t'])),
        'duration_s': float(log['t'][-1] - log['t'][0]) if len(log['t']) else 0.0,
        'final_com_m': [round(float(x), 4) for x in log['com'][-1]],
        'final_excursion_rad': [round(float(x), 4) for x in log['phi'][-1]],
        'max_abs_tau_Nm': float(np.abs(log['tau']).max()),
        **({'feasibility': meta['feasibility']} if 'feasibility' in meta else {}),
    }
