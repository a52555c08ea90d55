"""Layout of the QP's decision vector of Section V: x = (a, tau, gamma, lambda).

a: generalized accelerations (nv); tau: joint torques (na = nv - 6); gamma: the scalar pose blend of
Eq. 7; lambda: contact forces, 3 per contact point in that point's contact frame (tangent 1,
tangent 2, normal). The paper lists x = (a, tau, lambda, gamma); we put gamma before lambda so the
part of x that does not depend on the contacts, (a, tau, gamma), is a prefix of the same size in
both supervisor passes: its objective block is built once per tick and shared (see
:func:`rotation_control.control.wbc_problem.build_problem`). Only the order differs; the QP is the
same.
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
        """Size of the contact-independent prefix (a, tau, gamma)."""
        return self.nv + self.na + 1

    @property
    def a(self):
        return slice(0, self.nv)

    @property
    def tau(self):
        return slice(self.nv, self.nv + self.na)

    @property
    def gamma(self):
        return self.nv + self.na

    @property
    def lam(self):
        return slice(self.n_fixed, self.n)
