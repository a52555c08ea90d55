# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Left/right joint symmetry (not in the paper).

Mirrored joint pairs, their signs, the objective's rows, and that weight 0 leaves it out.
"""
import numpy as np
import pinocchio as pin

from rotation_control.control.objectives.symmetry import (MIRROR, SymmetryObjective, mirror_pairs,
                                                          pair_differences)
from rotation_control.control.qp_variables import QpVariables
from rotation_control.control.wbc_controller import WholeBodyController, load_config


def mirrored_configuration(robot, rng):
    """A random configuration whose right side is the mirror image of its left.

    Unpaired joints (waist, neck) on the sagittal plane's own terms (pitch free, yaw zero), base
    upright.
    """
    il, ir, s = mirror_pairs(robot)
    theta = rng.uniform(robot.lower, robot.upper) * 0.5
    for i, j, sign in zip(il, ir, s):
        theta[j] = sign * theta[i]
    theta[robot.joint_index('neck_yaw')] = 0.0
    return robot.configuration(theta)


def test_pairs_are_every_l_r_joint_with_pitch_positive_and_roll_yaw_negative(robot):
    il, ir, s = mirror_pairs(robot)
    names = robot.joint_names
    pairs = {names[i]: (names[j], sign) for i, j, sign in zip(il, ir, s)}
    assert set(pairs) == {n for n in names if n.startswith('l_')}
    for left, (right, sign) in pairs.items():
        assert right == 'r_' + left[2:]
        expected = -1.0 if left.endswith(('_roll', '_yaw')) else 1.0
        assert sign == expected, (left, sign)


def test_a_mirrored_configuration_has_zero_differences_and_is_a_mirror_image(robot):
    """The signs are the geometry's.

    With theta_r = s theta_l every right body is the mirror image of its left twin (position
    reflected in y), and d = 0.
    """
    rng = np.random.default_rng(7)
    model, data = robot.model, robot.model.createData()
    pairs = mirror_pairs(robot)
    for _ in range(5):
        q = mirrored_configuration(robot, rng)
        d, d_dot = pair_differences(q, np.zeros(robot.nv), pairs)
        np.testing.assert_array_equal(d, 0.0)
        np.testing.assert_array_equal(d_dot, 0.0)
        pin.framesForwardKinematics(model, data, q)
        checked = 0
        for k, frame in enumerate(model.frames):
            if frame.name.startswith('l_') and model.existFrame('r_' + frame.name[2:]):
                right = data.oMf[model.getFrameId('r_' + frame.name[2:])]
                left = data.oMf[k]
                np.testing.assert_allclose(MIRROR @ left.translation, right.translation,
                                           atol=1e-12, err_msg=frame.name)
                np.testing.assert_allclose(MIRROR @ left.rotation @ MIRROR, right.rotation,
                                           atol=1e-12, err_msg=frame.name)
                checked += 1
        assert checked >= 2 * len(pairs[0])   # at least each pair's joint and link frames
        # a wrong sign on one pair breaks the image: flip the hip roll of the right leg
        bad = q.copy()
        k = 7 + robot.joint_index('r_hip_roll')
        bad[k] = -bad[k] if abs(bad[k]) > 1e-3 else 0.1
        d, _ = pair_differences(bad, np.zeros(robot.nv), pairs)
        assert np.abs(d).max() > 1e-3


def test_rows_vanish_on_a_mirror_symmetric_state_and_feed_back_an_asymmetric_one(robot):
    rng = np.random.default_rng(8)
    q = mirrored_configuration(robot, rng)
    v = np.zeros(robot.nv)
    il, ir, s = mirror_pairs(robot)
    v[6 + il] = rng.normal(size=il.size)
    v[6 + ir] = s * v[6 + il]                      # mirror-symmetric rates too
    M = pin.crba(robot.model, robot.model.createData(), q)

    class Ctx:
        pass
    ctx = Ctx()
    ctx.robot, ctx.q, ctx.v = robot, q, v
    ctx.joint_inertia = np.diag(M)[6:].copy()
    ctx.vars = QpVariables(robot.nv, robot.na, 0)
    objective = SymmetryObjective(kp=100.0, kd=20.0, weight=5.0)
    (term,) = objective.terms(ctx)
    assert term.cols == ctx.vars.a and term.w == 5.0
    np.testing.assert_allclose(term.b, 0.0, atol=1e-15)
    # mirror-symmetric accelerations leave no residual
    a = rng.normal(size=robot.nv)
    a[6 + ir] = s * a[6 + il]
    np.testing.assert_allclose(term.A @ a, 0.0, atol=1e-12)
    # an offset of the left hip roll: that pair's row asks for -kp d, scaled by its inertia
    q2 = q.copy()
    q2[7 + robot.joint_index('l_hip_roll')] += 1e-3
    ctx.q = q2
    (term,) = objective.terms(ctx)
    p = list(il).index(robot.joint_index('l_hip_roll'))
    scale = 0.5 * (ctx.joint_inertia[il[p]] + ctx.joint_inertia[ir[p]])
    expected = np.zeros(il.size)
    expected[p] = -100.0 * 1e-3 * scale
    np.testing.assert_allclose(term.b, expected, atol=1e-15)


def test_compiled_rows_match_the_numpy_pair_differences(robot):
    """On an arbitrary (asymmetric) state the compiled rows are I_p (-kp d - kd d_dot).

    With d and d_dot from pair_differences, and A holds +I_p, -s I_p on each
    pair's columns.
    """
    rng = np.random.default_rng(9)
    q = robot.standing_configuration()
    q[7:] = rng.uniform(robot.lower, robot.upper)
    v = rng.normal(size=robot.nv)

    class Ctx:
        pass
    ctx = Ctx()
    ctx.robot, ctx.q, ctx.v = robot, q, v
    ctx.joint_inertia = rng.uniform(0.01, 0.1, size=robot.na)
    objective = SymmetryObjective(kp=70.0, kd=15.0, weight=1.0)
    A, b = objective.rows(ctx)
    pairs = mirror_pairs(robot)
    il, ir, s = pairs
    d, d_dot = pair_differences(q, v, pairs)
    scale = 0.5 * (ctx.joint_inertia[il] + ctx.joint_inertia[ir])
    np.testing.assert_allclose(b, scale * (-70.0 * d - 15.0 * d_dot), rtol=1e-14, atol=1e-15)
    expected = np.zeros((il.size, robot.nv))
    expected[np.arange(il.size), 6 + il] = scale
    expected[np.arange(il.size), 6 + ir] = -s * scale
    np.testing.assert_array_equal(A, expected)


def test_weight_zero_leaves_the_objective_out(robot):
    """The default (config/wbc.yaml) keeps the paper's objectives only.

    A positive weight adds the objective, whose rows on the accelerations the compiled assembly
    takes as well.
    """
    off = WholeBodyController(robot, load_config())
    assert not any(isinstance(o, SymmetryObjective) for o in off.objectives)
    assert off.assembler.compiled
    on = WholeBodyController(robot, load_config({'symmetry': {'weight': 1.0}}))
    assert sum(isinstance(o, SymmetryObjective) for o in on.objectives) == 1
    assert on.assembler.compiled
