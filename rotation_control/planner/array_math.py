# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Elementwise math on numpy arrays or casadi SX matrices, so one model serves both solvers.

The planner's model (Eq. 9) is written on *rows*: a 3-vector over K time points is three arrays of
shape (K,) (numpy) or (1, K) (casadi). Numpy rows may carry a trailing batch axis, shape (K, P):
P perturbed copies of the problem evaluated at once (the forward-difference Jacobian). Only
+, -, *, / and the functions of a backend are used, so
the same code evaluates numbers for the Gauss-Newton solver and builds expressions with exact
derivatives for IPOPT.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Union

import numpy as np

# A numpy array or a casadi expression: which one is the backend's choice (numpy arrays and casadi
# matrices share no type, and casadi has no type information).
Array = Any


class NumpyBackend:
    """Numbers: vectorized numpy."""

    name = 'numpy'
    sin: Callable[[Array], Array] = staticmethod(np.sin)
    cos: Callable[[Array], Array] = staticmethod(np.cos)
    sqrt: Callable[[Array], Array] = staticmethod(np.sqrt)

    @staticmethod
    def where(condition: Array, a: Array, b: Array) -> Array:
        """Elementwise `a` where `condition`, else `b`.

        A function rather than numpy's overloaded ``np.where``, whose stubs differ between numpy
        releases (mypy refused the assignment with numpy 2.3's).
        """
        return np.where(condition, a, b)

    @staticmethod
    def stack(rows: Sequence[Array]) -> np.ndarray:
        """Stack rows of shape (K[, P]) into shape (n, K[, P])."""
        return np.stack(np.broadcast_arrays(*rows))

    @staticmethod
    def matmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Control points (dim, p[, P]) times a basis (p, K): values (dim, K[, P])."""
        if a.ndim == 3:
            return np.einsum('dpb,pk->dkb', a, b)
        return a @ b

    @staticmethod
    def columns(segment: Array, dim: int, count: int) -> np.ndarray:
        """Matrix (dim, count[, P]) whose columns are the points of a point-major segment."""
        segment = np.asarray(segment)
        return np.swapaxes(segment.reshape(count, dim, *segment.shape[1:]), 0, 1)

    @staticmethod
    def flat(matrix: Array) -> np.ndarray:
        """Column-by-column vector (dim count[, P]) of a matrix (inverse of :meth:`columns`)."""
        matrix = np.asarray(matrix)
        return np.swapaxes(matrix, 0, 1).reshape(-1, *matrix.shape[2:])

    @staticmethod
    def concat_rows(rows: Sequence[Array]) -> np.ndarray:
        """One vector from rows of shape (K[, P])."""
        return np.concatenate(rows, axis=0)

    @staticmethod
    def concat(parts: Sequence[Array]) -> np.ndarray:
        """One vector from several."""
        return np.concatenate(parts)


class CasadiBackend:
    """Symbols: casadi expressions (imported lazily: only the fast solver needs casadi)."""

    name = 'casadi'

    def __init__(self) -> None:
        import casadi
        self.ca: Any = casadi
        self.sin, self.cos, self.sqrt = casadi.sin, casadi.cos, casadi.sqrt

    def where(self, condition: Array, a: Array, b: Array) -> Array:
        """Elementwise choice; the branch not taken contributes neither value nor derivative."""
        return self.ca.if_else(condition, a, b)

    def stack(self, rows: Sequence[Array]) -> Array:
        """Stack rows of shape (1, K) into shape (n, K)."""
        return self.ca.vertcat(*rows)

    def matmul(self, a: Array, b: Array) -> Array:
        """Matrix product."""
        return self.ca.mtimes(a, b)

    def columns(self, segment: Array, dim: int, count: int) -> Array:
        """Matrix, shape (dim, count), whose columns are the points of a point-major segment."""
        return self.ca.reshape(segment, dim, count)

    def flat(self, matrix: Array) -> Array:
        """Column-by-column vector of a matrix (inverse of :meth:`columns`)."""
        return self.ca.vec(matrix)

    def concat(self, parts: Sequence[Array]) -> Array:
        """One vector from several."""
        return self.ca.vertcat(*parts)

    def concat_rows(self, rows: Sequence[Array]) -> Array:
        """One vector from rows of shape (1, K)."""
        return self.ca.vertcat(*[self.ca.vec(r) for r in rows])


NUMPY = NumpyBackend()
Ops = Union[NumpyBackend, CasadiBackend]   # the backend a model function computes with
Rows = Sequence[Array]                     # a 3-vector as three rows
