# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A flight plan sampled at any time: the targets the ``flight_planner`` node publishes.

:meth:`~.takeoff.FlightPlan.timeline` holds the plan at its knots (take-off and landing: the
Eq. 10 knots; flight: the ballistic samples). :class:`PlanTimeline` interpolates within a stage,
never across a stage boundary: CM, momenta, angular velocity and Eq. 1's unwrapped excursion
linearly between knots, the excursion orientation R_phi geodesically between the knots'
rotations (from each stage's own rotation vectors, |phi| <= pi, so the interpolation is
well-defined across the wrap at pi). Times are from the plan's start [s]; world frame.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from rotation_control.planner import so3

if TYPE_CHECKING:
    from rotation_control.planner.takeoff import FlightPlan
from rotation_control.planner.centroidal_model import (ANGULAR, COM, EXCURSION, LINEAR,
                                                       angular_velocity)

STAGES = ('takeoff', 'flight', 'landing')
DONE = 'done'


@dataclass
class PlanSample:
    """The plan at time t [s] from its start; all vectors world frame, shape (3,).

    Attributes:
        stage: one of :data:`STAGES`, or :data:`DONE` after the plan's end (the final state).
        com [m], com_velocity [m/s] = L / m, linear_momentum L [kg m/s],
        angular_momentum H about the CM [kg m^2/s], angular_velocity omega = I^-1 H [rad/s],
        excursion: Eq. 1's unwrapped excursion [rad] (about -2 pi at the end of a back flip),
        excursion_rotation: R_phi, shape (3, 3).
    """

    t: float
    stage: str
    com: np.ndarray
    com_velocity: np.ndarray
    linear_momentum: np.ndarray
    angular_momentum: np.ndarray
    angular_velocity: np.ndarray
    excursion: np.ndarray
    excursion_rotation: np.ndarray


class PlanTimeline:
    """Samples of a :class:`~.takeoff.FlightPlan` at any time."""

    def __init__(self, plan: FlightPlan) -> None:
        t, y, _, stage = plan.timeline()
        self.mass = float(plan.takeoff.problem.mass)
        self.boundaries = tuple(float(b) for b in plan.boundaries)
        wrapped = np.vstack([plan.takeoff.states, plan.flight.states,
                             plan.landing.states])[:, EXCURSION]
        omega = angular_velocity(y.T, self.mass).T
        self._stages = []
        for code in (1, 2, 3):
            rows = stage == code
            self._stages.append((t[rows], y[rows], omega[rows],
                                 [so3.exp(w) for w in wrapped[rows]]))

    @property
    def duration(self) -> float:
        """End of the landing stage [s]."""
        return self.boundaries[-1]

    def stage_index(self, t: float) -> int:
        """0, 1, 2 for take-off, flight, landing at time t [s]; 3 after the end."""
        _, t1, t2, t3 = self.boundaries
        return 0 if t < t1 else 1 if t < t2 else 2 if t <= t3 else 3

    def stage_at(self, t: float) -> str:
        """Name of the stage at time t [s]: a name of :data:`STAGES` or :data:`DONE`."""
        index = self.stage_index(t)
        return STAGES[index] if index < len(STAGES) else DONE

    def knot_times(self) -> np.ndarray:
        """The plan's own sample times [s], increasing, each once."""
        return np.unique(np.concatenate([times for times, *_ in self._stages]))

    def sample(self, t: float) -> PlanSample:
        """:class:`PlanSample` at time t [s] (clamped to [0, duration], stage DONE after)."""
        t = float(t)
        stage = self.stage_at(t)
        tc = min(max(t, 0.0), self.duration)
        times, y, omega, rotations = self._stages[min(self.stage_index(tc), 2)]
        k = int(np.clip(np.searchsorted(times, tc, side='right') - 1, 0, len(times) - 2))
        span = times[k + 1] - times[k]
        s = float(np.clip((tc - times[k]) / span, 0.0, 1.0)) if span > 0 else 0.0
        yt = (1 - s) * y[k] + s * y[k + 1]
        Rk = rotations[k]
        R = Rk @ so3.exp(s * so3.log(Rk.T @ rotations[k + 1]))
        return PlanSample(t=t, stage=stage, com=yt[COM], com_velocity=yt[LINEAR] / self.mass,
                          linear_momentum=yt[LINEAR], angular_momentum=yt[ANGULAR],
                          angular_velocity=(1 - s) * omega[k] + s * omega[k + 1],
                          excursion=yt[EXCURSION], excursion_rotation=R)
