# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Projected Gauss-Seidel (Eq. 8) against an exact enumeration solver on small LCPs."""
import numpy as np
import pinocchio as pin
import pytest

from rotation_control.sim.lcp import dynamics, pgs
from rotation_control.sim.lcp.contacts import RobotPoints
from rotation_control.sim.lcp.exact import enumerate_solutions
from rotation_control.model.joint_tree import JointTree
from rotation_control.sim.lcp.rows import contact_rows

H = 1 / 60


def _humanoid_problem(robot, names, seed, mu=0.6):
    """Contact rows of a few sphere contacts of the humanoid in a random pose, hitting ground."""
    rng = np.random.default_rng(seed)
    q = robot.configuration(rng.uniform(robot.lower, robot.upper) * 0.5)
    q[3:7] = pin.Quaternion(pin.exp3(rng.normal(size=3) * 0.5)).coeffs()
    data = robot.model.createData()
    pin.computeJointJacobians(robot.model, data, q)
    mass = pin.crba(robot.model, data, q)
    tree, points = JointTree.from_model(robot.model), RobotPoints.from_contacts(robot.contacts)
    world = points.world(*tree.placements(q))
    chosen = [int(np.flatnonzero(points.geom == robot.contact_index(n))[0]) for n in names]
    v = rng.normal(size=robot.nv) * 0.5
    v[:3] = [0.3, -0.2, -1.5]  # base moving down in its own frame: contacts are pressed
    damping = np.concatenate([np.zeros(6), robot.damping])
    chol = dynamics.factor(mass, damping, H)
    v_free = dynamics.free_velocity(chol, mass, v, np.zeros(robot.nv), H)
    normals = np.tile([0.0, 0.0, 1.0], (len(chosen), 1))
    jac, bias, lo, hi, normal_of, mu_row, _, _ = contact_rows(
        world[chosen], normals, np.zeros(len(chosen)), points.joint[chosen], data.J, tree.support,
        v_free, H, mu, 1.0)
    w_rows = dynamics.solve_rows(chol, jac)
    return jac, w_rows, bias, v_free, lo, hi, normal_of, mu_row


@pytest.mark.parametrize('names,seed', [(['head'], 0), (['l_hand', 'r_knee'], 1),
                                        (['l_hand', 'r_hand', 'pelvis_back'], 2),
                                        (['head', 'l_knee', 'r_hand'], 3)])
def test_pgs_matches_enumeration(robot, names, seed):
    """PGS impulses and post-step velocities equal the unique exact LCP solution within 1e-6."""
    jac, w_rows, bias, v_free, lo, hi, normal_of, mu = _humanoid_problem(robot, names, seed)
    A, q = jac @ w_rows.T, jac @ v_free + bias
    exact = enumerate_solutions(A, q, lo, hi, normal_of, mu)
    assert len(exact) == 1, f'{len(exact)} exact solutions'
    result = pgs.solve(jac, w_rows, bias, v_free, lo, hi, normal_of, mu, max_iterations=5000,
                       tolerance=1e-12)
    scale = np.abs(exact[0]).max()
    np.testing.assert_allclose(result.impulses, exact[0], atol=1e-6 * scale)
    np.testing.assert_allclose(jac @ (v_free + result.delta_v), A @ exact[0] + q - bias, atol=1e-6)
    assert result.converged and result.residual < 1e-8


def test_pgs_reports_iterations_and_residual(robot):
    """A single sweep leaves a residual that more sweeps remove; both are reported."""
    problem = _humanoid_problem(robot, ['head', 'l_knee', 'r_hand'], 3)
    one = pgs.solve(*problem, max_iterations=1, tolerance=0.0)
    many = pgs.solve(*problem, max_iterations=500, tolerance=1e-10)
    assert one.iterations == 1 and one.residual > 1e-4 and not one.converged
    assert 1 < many.iterations <= 500 and many.residual < 1e-8


def test_pgs_sliding_friction_sits_on_the_pyramid_bound(robot):
    """A contact pushed sideways hard slides: its friction impulse is mu times its normal one."""
    problem = _humanoid_problem(robot, ['head'], 0, mu=0.1)
    jac, w_rows, bias, v_free, lo, hi, normal_of, mu = problem
    result = pgs.solve(jac, w_rows, bias, v_free, lo, hi, normal_of, mu, max_iterations=2000,
                       tolerance=1e-12)
    lam = result.impulses
    assert lam[0] > 0
    assert np.isclose(abs(lam[1]), 0.1 * lam[0], rtol=1e-6)  # t1 is along the slip
    assert abs(lam[2]) <= 0.1 * lam[0] + 1e-12


def test_delassus_pieces_match_dense_linear_algebra(robot):
    """J M~^-1 by the Cholesky factor equals numpy's solve with M~ = M + h D; A is symmetric."""
    jac, w_rows, *_ = _humanoid_problem(robot, ['head', 'l_knee', 'r_hand'], 3)
    q = robot.configuration(np.zeros(robot.na))
    mass = pin.crba(robot.model, robot.model.createData(), q)
    mass = np.triu(mass) + np.triu(mass, 1).T
    damping = np.concatenate([np.zeros(6), robot.damping])
    chol = dynamics.factor(mass, damping, H)
    np.testing.assert_allclose(chol @ chol.T, mass + H * np.diag(damping), atol=1e-12)
    np.testing.assert_allclose(dynamics.solve_rows(chol, jac),
                               np.linalg.solve(mass + H * np.diag(damping), jac.T).T, atol=1e-9)
    A = jac @ w_rows.T
    np.testing.assert_allclose(A, A.T, atol=1e-9)
