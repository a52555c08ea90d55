# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The LCP simulator's compiled kinematics and contact Jacobians against pinocchio."""
import numpy as np
import pinocchio as pin

from rotation_control.sim.lcp.contacts import RobotPoints, TerrainArrays
from rotation_control.model.joint_tree import JointTree, pinocchio_placements
from rotation_control.sim.lcp.rows import contact_rows
from rotation_control.sim.terrain import Box, Plane, Terrain


def _random_state(robot, seed):
    rng = np.random.default_rng(seed)
    q = pin.randomConfiguration(robot.model, -np.ones(robot.nq), np.ones(robot.nq))
    q[7:] = rng.uniform(robot.lower, robot.upper)
    return q, rng.normal(size=robot.nv)


def test_joint_placements_match_pinocchio(robot):
    """Compiled forward kinematics equals pinocchio's forwardKinematics on random states."""
    tree = JointTree.from_model(robot.model)
    for seed in range(5):
        q, _ = _random_state(robot, seed)
        rot, pos = tree.placements(q)
        rot_ref, pos_ref = pinocchio_placements(robot.model, robot.model.createData(), q)
        np.testing.assert_allclose(rot, rot_ref, atol=1e-12)
        np.testing.assert_allclose(pos, pos_ref, atol=1e-12)


def _point_rows(robot, q, v):
    """Normal-direction rows (world x, y, z as normals) of every box corner and sphere centre."""
    data = robot.model.createData()
    pin.computeJointJacobians(robot.model, data, q)
    tree, points = JointTree.from_model(robot.model), RobotPoints.from_contacts(robot.contacts)
    world = points.world(*tree.placements(q))
    rows = []
    for axis in np.eye(3):
        normal = np.tile(axis, (len(world), 1))
        jac = contact_rows(world, normal, np.zeros(len(world)), points.joint, data.J, tree.support,
                           v, 1 / 60, 0.8, 1.0)[0]
        rows.append(jac[::3])
    return world, points, tree, np.stack(rows, axis=1)  # (P, 3, nv)


def test_contact_jacobian_matches_finite_differences(robot):
    """J_p v equals the finite-difference velocity of each contact point (1e-7 on the manifold)."""
    q, v = _random_state(robot, 7)
    world, points, tree, jac = _point_rows(robot, q, v)
    eps = 1e-7
    moved = points.world(*tree.placements(pin.integrate(robot.model, q, eps * v)))
    fd = (moved - world) / eps
    np.testing.assert_allclose(np.einsum('pkn,n->pk', jac, v), fd, atol=1e-5)


def test_finite_difference_check_catches_a_wrong_jacobian(robot):
    """The same check fails when the angular part of the Jacobian is dropped."""
    q, v = _random_state(robot, 8)
    world, points, tree, jac = _point_rows(robot, q, v)
    eps = 1e-7
    fd = (points.world(*tree.placements(pin.integrate(robot.model, q, eps * v))) - world) / eps
    wrong = np.einsum('pkn,n->pk', jac, np.concatenate([v[:3], np.zeros(robot.nv - 3)]))
    assert np.abs(wrong - fd).max() > 1e-2


def test_box_and_plane_gaps():
    """Gaps and normals of points against a plane and a solid box are the signed distances."""
    terrain = Terrain((Plane(), Box(center=[1.0, 0, 0.1], half_extents=[0.2, 0.2, 0.1])))
    arrays = TerrainArrays.from_terrain(terrain)
    points = np.array([[0.0, 0.0, 0.05], [1.0, 0.0, 0.25], [1.0, 0.0, 0.19], [1.3, 0.0, 0.1]])
    item, pidx, pos, normal, phi = arrays.detect(points, np.array([0.02, 0.0, 0.0, 0.0]), 1.0)
    got = {(int(i), int(k)): (float(p), tuple(np.round(n, 9)))
           for i, k, p, n in zip(item, pidx, phi, normal)}
    assert np.isclose(got[(0, 0)][0], 0.03) and got[(0, 0)][1] == (0, 0, 1)
    assert np.isclose(got[(1, 1)][0], 0.05) and got[(1, 1)][1] == (0, 0, 1)
    assert np.isclose(got[(1, 2)][0], -0.01) and got[(1, 2)][1] == (0, 0, 1)   # inside, top face
    assert np.isclose(got[(1, 3)][0], 0.1) and got[(1, 3)][1] == (1, 0, 0)
