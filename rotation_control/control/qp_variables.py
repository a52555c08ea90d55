# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Layout of the QP's decision vector of Section V: x = (tau, gamma, a, lambda).

tau: joint torques (na = nv - 6); gamma: the scalar pose blend of Eq. 7; a: generalized
accelerations (nv); lambda: contact forces, 3 per contact point in that point's contact frame (tangent 1,
tangent 2, normal). The paper lists x = (a, tau, lambda, gamma). Only the order differs; the QP is
the same:
- the part of x that does not depend on the contacts, (tau, gamma, a), is a prefix of the same
  size in both supervisor passes, so its objective block is built once per tick and shared (see
  :func:`rotation_control.control.wbc_problem.build_problem`);
- tau comes first so that the QP without it (see
  :mod:`rotation_control.control.torque_elimination`) is the contiguous rest of x, y = x[na:];
- gamma follows tau, so the blend objective's (tau, gamma) is one contiguous block too.
"""
from dataclasses import dataclass


@dataclass(frozen=True)
class QpVariables:
    """Slices of x for `nv` velocities, `na` torques and `npoints` contact points."""

    nv: int
    na: int
    npoints: int

    @property
    def n(self):
        """Size of x."""
        return self.nv + self.na + 1 + 3 * self.npoints

    @property
    def n_fixed(self):
        """Size of the contact-independent prefix (tau, gamma, a)."""
        return self.nv + self.na + 1

    @property
    def tau(self):
        """The joint torques tau, a slice of x."""
        return slice(0, self.na)

    @property
    def gamma(self):
        """Index of gamma, the blend variable, in x."""
        return self.na

    @property
    def tau_gamma(self):
        """tau and gamma together (the blend objective's columns)."""
        return slice(0, self.na + 1)

    @property
    def a(self):
        """The generalized accelerations a, a slice of x."""
        return slice(self.na + 1, self.na + 1 + self.nv)

    @property
    def joint_a(self):
        """The joints' accelerations (a without the floating base's six)."""
        return slice(self.na + 7, self.na + 1 + self.nv)

    @property
    def lam(self):
        """The contact forces lambda, a slice of x (after the fixed-size part)."""
        return slice(self.n_fixed, self.n)
