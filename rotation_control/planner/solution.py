# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A solved phase: the decision vector, its readouts, and how well it meets Eq. 10."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from rotation_control.planner.centroidal_model import angular_velocity

if TYPE_CHECKING:
    from rotation_control.planner.trajectory_problem import TrajectoryProblem


@dataclass
class TrajectorySolution:
    """What a solver returns for a :class:`~.trajectory_problem.TrajectoryProblem`.

    Attributes:
        problem: the problem solved.
        x: decision vector.
        solver: name of the solver.
        converged: the solver's own success flag.
        iterations: outer x inner iterations (Gauss-Newton) or IPOPT iterations.
        solve_time: wall time [s] of the solve (excluding any one-off build, see ``build_time``).
        build_time: wall time [s] building the solver for this problem structure (0 if cached).
        info: solver-specific figures.
    """

    problem: TrajectoryProblem
    x: np.ndarray
    solver: str
    converged: bool
    iterations: int
    solve_time: float
    build_time: float = 0.0
    info: dict = field(default_factory=dict)

    @property
    def times(self) -> np.ndarray:
        """Knot times t_j [s], shape (m + 1,)."""
        return self.problem.times

    @property
    def states(self) -> np.ndarray:
        """Knot states y_j, shape (m + 1, 18)."""
        return self.problem.split(self.x)[0].T.copy()

    @property
    def start(self) -> np.ndarray:
        """y_0, shape (18,)."""
        return self.states[0]

    @property
    def end(self) -> np.ndarray:
        """y_m, shape (18,)."""
        return self.states[-1]

    def forces(self, t: np.ndarray | None = None) -> np.ndarray:
        """Contact forces [N], shape (K, n, 3), at times t (default: the knots)."""
        t = self.times if t is None else np.atleast_1d(t)
        f = self.problem.controls_at(self.x, t)[0]
        return f.T.reshape(len(t), self.problem.n_contacts, 3)

    def angular_velocity(self) -> np.ndarray:
        """omega = I^-1 H [rad/s] at the knots, shape (m + 1, 3)."""
        return angular_velocity(self.states.T, self.problem.mass).T

    @property
    def cost(self) -> float:
        """Objective 1/2 |r|^2 of Eq. 10."""
        r = self.problem.objective_residuals(self.x)
        return 0.5 * float(r @ r)

    @property
    def max_defect(self) -> float:
        """Largest dynamics residual |y_{j+1} - step(y_j)| (mixed units of y)."""
        return float(np.abs(self.problem.defects(self.x)).max())

    @property
    def max_violation(self) -> float:
        """Largest violation of g(x) <= 0 (friction [N], squared CM distance [m^2]), 0 if none."""
        g = self.problem.limits(self.x)
        return float(max(0.0, g.max())) if g.size else 0.0

    def summary(self) -> dict:
        """Figures of the solve as a plain dict."""
        return {'solver': self.solver, 'converged': bool(self.converged),
                'iterations': int(self.iterations), 'solve_time_s': float(self.solve_time),
                'build_time_s': float(self.build_time), 'cost': self.cost,
                'max_defect': self.max_defect, 'max_violation': self.max_violation}
