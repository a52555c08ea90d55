# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""QP objectives of Section V: the contract every objective keeps, and how the controller makes them.

An objective is a :class:`Objective`: per tick it returns :class:`Term` s, each one
1/2 ||A x[cols] - b||^2_W with W = diag(w) (or w I for a scalar w) over the whole-body QP's
decision vector x = (tau, gamma, a, lambda) (see :mod:`rotation_control.control.qp_variables`).
A holds only the columns of x the term touches, which keeps assembly cheap.

The controller makes one objective of every class here whose :attr:`Objective.name` has a section
in config/wbc.yaml, in that file's order (:func:`make_objectives`); docs/design/objectives.md says
how to add one.
"""
from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

if TYPE_CHECKING:
    from rotation_control.control.wbc_problem import ControlContext
    from rotation_control.model import RobotModel


@dataclass(frozen=True)
class Term:
    """1/2 ||A x[cols] - b||^2_diag(w).

    A shape (r, len(cols)), b shape (r,), w shape (r,) or a float (the same weight on every row).

    ``cols`` is a slice or an index array of the decision vector.

    ``A is None`` stands for the identity on ``cols`` (a slice): a diagonal term, w per column.
    """

    name: str
    A: np.ndarray | None
    b: np.ndarray
    w: np.ndarray | float
    cols: slice | np.ndarray | None = None

    def dense(self, n: int) -> np.ndarray:
        """A as a full (r, n) matrix over the whole decision vector."""
        A = np.eye(self.b.size) if self.A is None else self.A
        out = np.zeros((A.shape[0], n))
        out[:, self.cols] = A
        return out


def term(name: str, A: np.ndarray | None, b: ArrayLike, weight: float | ArrayLike,
         cols: slice | np.ndarray | None = None) -> Term:
    """A :class:`Term` on columns `cols` of x, with a scalar or per-row weight."""
    w = float(weight) if np.isscalar(weight) else np.array(weight, float)  # type: ignore[arg-type]
    return Term(name, A, np.asarray(b, dtype=float), w, cols)


REGISTRY: dict[str, type[Objective]] = {}   # config/wbc.yaml section name -> Objective subclass

# (R (r, nv), b (r,), w scalar or (r,)) of :meth:`Objective.acceleration_rows`, or None
AccelerationRows = tuple[np.ndarray, np.ndarray, 'float | np.ndarray'] | None


class Objective:
    """One least-squares objective of the whole-body QP: what it returns per tick, and how.

    Per tick the controller calls :meth:`terms` with the tick's
    :class:`~rotation_control.control.wbc_problem.ControlContext` ``ctx`` (state, dynamics terms,
    the behavior's targets, contact points, and ``ctx.vars``, the slices of x). It returns a list
    of :class:`Term` (possibly empty: the behavior set no target for it): rows A (r, len(cols)),
    targets b (r,) and weights w (scalar or (r,)) on the QP variables ``cols`` of
    x = (tau, gamma, a, lambda). The QP minimizes the sum of 1/2 ||A x[cols] - b||^2_diag(w) over
    every objective, subject to Eq. 2, friction and the actuator envelope
    (:mod:`rotation_control.control.wbc_problem`). :meth:`terms` is the definition; every
    builder must give the QP it states (the tests check the compiled one against it).

    Class attributes:
        name: the objective's section in config/wbc.yaml (and a behavior's or robot's
            ``controller:`` overrides); its keys are the constructor's keyword arguments (see
            :meth:`from_config`).
        uses_points: True when the terms read ``ctx.points`` (the contact points): they are
            built for each supervisor pass. False: they touch only the contact-independent
            prefix (tau, gamma, a) of x and are built once per tick, shared by both passes.
        kernel_slot: how the compiled torque-free assembly
            (:mod:`rotation_control.control.torque_free_assembly`) takes the objective without
            calling :meth:`terms`. The kernel has one slot per form of term, and reads what each
            slot needs per tick from the objective:

            ``'acceleration_rows'`` (the default): contact-independent rows R a = b on the
            accelerations a alone, from :meth:`acceleration_rows` -> (R (r, nv), b (r,), w
            scalar or (r,)), or None when this tick's terms are not such rows (the tick is then
            built from the terms). A new objective of that form needs nothing else.
            ``'momentum'``: rows ``ctx.Ag[self.rows]`` a = ``target(ctx)`` (3,) (None: no
            target), weight ``self.weight`` per row (Eqs. 3, 4).
            ``'torque'``: tau = ``target(ctx)`` (na,), scalar weight (Eqs. 5, 6).
            ``'blend'``: (tau_a - tau_b) gamma - tau = -tau_b from ``target(ctx)`` ->
            (tau_a - tau_b, tau_b), scalar weight (Eq. 7).
            ``'zero_work'``: h J a = -J v on the contact points, scalar weight (Section V).
            ``'regularization'``: a, tau, gamma = 0 with ``self.weights`` (w_a, w_tau, w_gamma).
            ``'force_regularization'``: lambda = 0 with a scalar weight.
            ``None``: the kernel cannot take it; a controller with such an objective builds its
            QPs from the terms (:func:`~rotation_control.control.wbc_problem.build_problem`).

            The slots other than ``'acceleration_rows'`` each take at most one objective (the
            momentum slot one per ``rows``).
        weight: the objective's weight (scalar or per row), as in its config section.
    """

    name: str | None = None
    uses_points = False
    kernel_slot = 'acceleration_rows'
    weight: float | ArrayLike = 1.0

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls.name is not None and not cls.__name__.startswith('_'):
            REGISTRY[cls.name] = cls

    @classmethod
    def from_config(cls, robot: RobotModel, section: Mapping[str, Any]) -> Objective | None:
        """The objective of config section `section` (a mapping) for `robot`, or None.

        None leaves it out of the controller: an objective whose ``weight`` is zero everywhere
        adds nothing to the QP (e.g. the symmetry objective, off by default).
        """
        objective = cls(**section)
        if not np.any(np.asarray(objective.weight) != 0):
            return None
        return objective

    def terms(self, ctx: ControlContext) -> list[Term]:
        """This tick's terms: a list of :class:`Term` over x = (tau, gamma, a, lambda)."""
        raise NotImplementedError(f'{type(self).__name__} does not define terms(ctx)')

    def acceleration_rows(self, ctx: ControlContext) -> AccelerationRows:
        """This tick's terms as rows R a = b on the accelerations, or None.

        Returns (R, b, w): R shape (r, nv), b (r,), w scalar or (r,) (r may be 0), for the
        compiled assembly's ``'acceleration_rows'`` slot; None when a term is on other variables
        (or the identity).

        This default reads :meth:`terms`; an objective may compute the rows directly.
        """
        terms = self.terms(ctx)
        if any(t.cols != ctx.vars.a or t.A is None for t in terms):
            return None
        rows = [(t.A, t.b, t.w) for t in terms if t.A is not None]   # every term, as rows
        if len(rows) == 1:
            return rows[0]
        if not rows:
            return np.zeros((0, ctx.vars.nv)), np.zeros(0), 0.0
        # one weight for the stack: scale each term's rows by sqrt(w) (weights are >= 0)
        R = np.vstack([A * np.sqrt(w[:, None] if isinstance(w, np.ndarray) else w)
                       for A, _, w in rows])
        return R, np.concatenate([b * np.sqrt(w) for _, b, w in rows]), 1.0


def objective_classes() -> dict[str, type[Objective]]:
    """{config name: Objective subclass} of every objective module in this package."""
    for module in pkgutil.iter_modules(__path__):
        importlib.import_module(f'{__name__}.{module.name}')
    return dict(REGISTRY)


def make_objectives(robot: RobotModel, config: Mapping[str, Any]) -> list[Objective]:
    """The controller's objectives for `robot`, one per section of `config` naming an objective class.

    `config` is config/wbc.yaml merged with the overrides; the objectives come in the config's
    order, and those whose :meth:`Objective.from_config` leaves them out are not made.
    """
    classes = objective_classes()
    made = (classes[key].from_config(robot, section) for key, section in config.items()
            if key in classes)
    return [objective for objective in made if objective is not None]
