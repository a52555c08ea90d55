# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""QP objectives of Section V: each is a small class returning terms (name, A, b, w).

A term stands for 1/2 ||A x[cols] - b||^2_W with W = diag(w) (or w I for a scalar w): A holds only
the columns of x the term touches (see :mod:`rotation_control.control.qp_variables`), which keeps
assembly cheap.

An objective whose terms read the contact points sets ``uses_points = True``; the others are built
once per tick and shared by both supervisor passes.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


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
