# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The solvers for Eq. 10 by name, for configs and command lines."""
from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from numpy.typing import ArrayLike

from rotation_control.errors import unknown_choice

if TYPE_CHECKING:
    from rotation_control.planner.solution import TrajectorySolution
    from rotation_control.planner.trajectory_problem import TrajectoryProblem


def _ipopt(problem: TrajectoryProblem, x0: ArrayLike | None = None) -> TrajectorySolution:
    from rotation_control.planner.ipopt_solver import solve_ipopt
    return solve_ipopt(problem, x0)


def _gauss_newton(problem: TrajectoryProblem, x0: ArrayLike | None = None) -> TrajectorySolution:
    from rotation_control.planner.gauss_newton import solve_gauss_newton
    return solve_gauss_newton(problem, x0)


SOLVERS = {'ipopt': _ipopt, 'gauss_newton': _gauss_newton}


def get_solver(name: str) -> Callable[..., TrajectorySolution]:
    """Solve function `name`(problem, x0=None) -> TrajectorySolution; ConfigError if unknown."""
    if name not in SOLVERS:
        raise unknown_choice('trajectory solver', name, SOLVERS)
    return SOLVERS[name]
