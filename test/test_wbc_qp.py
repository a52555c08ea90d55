# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The whole-body QP: constraint residuals on a recorded roll, a second solver, static stance, fallback."""
from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest

from rotation_control.behaviors import make_behavior
from rotation_control.control.qp_solver import (DaqpSolver, ProxQpSolver, QpSolversSolver,
                                                make_solver)
from rotation_control.control.targets import Targets
from rotation_control.control.wbc_controller import WholeBodyController
from rotation_control.errors import ConfigError
from rotation_control.indices import centroidal_state
from rotation_control.behavior_runner import Runner
from rotation_control.sim import make_backend

TOLERANCE = {'dynamics': 1e-6, 'inequalities': 1e-6, 'bounds': 1e-6}  # N, N m; N; bounds' units


def test_roll_qps_satisfy_their_constraints(roll_qps):
    """Dynamics (Eq. 2), friction pyramid and bounds hold at every solution of a recorded roll."""
    worst = {key: 0.0 for key in TOLERANCE}
    for problem, solution, out in roll_qps:
        assert out.ok, out.message
        for key, value in problem.residuals(solution.x).items():
            worst[key] = max(worst[key], value)
    print('\nworst residuals on the roll QPs:', worst)
    for key, limit in TOLERANCE.items():
        assert worst[key] <= limit, (key, worst[key])


def test_a_second_solver_finds_the_same_optimum(roll_qps):
    """quadprog (through qpsolvers) on the same QPs: same objective and torques."""
    other = QpSolversSolver('quadprog')
    worst_tau, worst_obj = 0.0, 0.0
    for problem, solution, _ in roll_qps[::6]:
        ref = other.solve(problem)
        assert ref.found
        tau = problem.vars.tau
        worst_tau = max(worst_tau, np.abs(ref.x[tau] - solution.x[tau]).max())
        f_ref, f = problem.objective(ref.x), problem.objective(solution.x)
        worst_obj = max(worst_obj, abs(f - f_ref) / max(1.0, abs(f_ref)))
    print(f'\nproxqp vs quadprog: max |dtau| {worst_tau:.2e} N m, max rel. objective gap {worst_obj:.2e}')
    assert worst_obj < 1e-4  # both solve to ~1e-6 absolute residuals
    assert worst_tau < 1e-2


def test_daqp_in_the_loop_finds_proxqps_optimum(roll_qps):
    """DAQP as the controller's solver (``solver: daqp``).

    Warm-started from the previous active set tick after tick, on the torque-free QPs ProxQP solved
    on the roll, it finds the same optimum (objective and torques) within the constraints, and the
    warm start saves active-set iterations.
    """
    warm = DaqpSolver()
    worst_tau, worst_obj, iterations = 0.0, 0.0, {'warm': 0, 'cold': 0}
    for problem, solution, out in roll_qps:
        qp = out.qp
        result = warm.solve(qp)
        assert result.found, result.status
        assert result.primal_residual < 1e-6
        iterations['warm'] += result.iterations
        iterations['cold'] += DaqpSolver().solve(qp).iterations
        x = qp.expand(result.x)
        assert max(problem.residuals(x).values()) < 1e-6
        tau = problem.vars.tau
        worst_tau = max(worst_tau, np.abs(x[tau] - solution.x[tau]).max())
        f, f_ref = problem.objective(x), problem.objective(solution.x)
        worst_obj = max(worst_obj, abs(f - f_ref) / max(1.0, abs(f_ref)))
    print(f'\ndaqp vs proxqp: max |dtau| {worst_tau:.2e} N m, rel. objective gap '
          f'{worst_obj:.2e}, active-set iterations {iterations}')
    assert worst_obj < 1e-6
    assert worst_tau < 1e-3
    assert iterations['warm'] < iterations['cold']


def test_daqp_reports_an_infeasible_qp_and_starts_afresh(roll_qps):
    """An infeasible QP (one effort row with l > u).

    Or one that needs more than the iteration cap, comes back not found, with DAQP's status and no
    solution, instead of raising; the next feasible one of that size solves from scratch.
    """
    qp = roll_qps[20][2].qp
    solver = DaqpSolver()
    assert solver.solve(qp).found
    l = qp.l.copy()
    l[-1] = qp.u[-1] + 1.0
    bad = solver.solve(replace(qp, l=l))
    assert not bad.found and bad.status == 'infeasible' and np.all(np.isnan(bad.x))
    assert solver.solve(qp).found
    capped = DaqpSolver(iter_limit=1).solve(qp)
    assert not capped.found and capped.status == 'iteration_limit'


def test_daqp_finds_the_optimum_from_any_warm_start(roll_qps):
    """DAQP repairs a poor initial active set itself.

    That is why DaqpSolver makes no cold second attempt: from 20 random ones, each marking a random
    share of the bounds and rows active, the same optimum as from scratch.
    """
    qp = roll_qps[20][2].qp
    reference = DaqpSolver().solve(qp)
    n, n_eq, n_in = qp.H.shape[0], qp.A.shape[0], qp.C.shape[0]
    rows = np.concatenate([np.arange(n), n + n_eq + np.arange(n_in)])
    rng = np.random.default_rng(0)
    for _ in range(20):
        solver = DaqpSolver()
        solver._active[(n, n_eq, n_in)] = rng.choice(rows, rng.integers(1, rows.size), False)
        result = solver.solve(qp)
        assert result.found, result.status
        np.testing.assert_allclose(result.x, reference.x, atol=1e-6)


def test_an_unknown_solver_is_refused_naming_the_choices():
    with pytest.raises(ConfigError, match="unknown QP solver 'osqp'.*valid choices: daqp, proxqp"):
        make_solver('osqp')


def test_the_qp_without_torques_has_the_full_qps_optimum(roll_qps):
    """Eliminating tau through Eq. 2's joint rows changes the QP's size, not its optimum.

    The full QP, x = (tau, a, gamma, lambda), solved by ProxQP, and the torque-free one solved by
    ProxQP and by quadprog: same objective (of the full QP), same torques.
    """
    from rotation_control.control.torque_elimination import eliminate_torques
    full_solver, reduced_solver, other = ProxQpSolver(), ProxQpSolver(), QpSolversSolver('quadprog')
    worst_tau, worst_obj = 0.0, 0.0
    for problem, _, _ in roll_qps[::3]:
        reduced = eliminate_torques(problem)
        assert reduced.H.shape[0] == problem.vars.n - problem.vars.na
        assert reduced.A.shape[0] == 6   # only the floating-base rows stay equalities
        full = full_solver.solve(problem)
        assert full.found, full.status
        for solver in (reduced_solver, other):
            solution = solver.solve(reduced)
            assert solution.found, solution.status
            x = reduced.expand(solution.x)
            np.testing.assert_allclose(reduced.reduce(x), solution.x)
            worst_tau = max(worst_tau, np.abs(x[:problem.vars.na] - full.x[:problem.vars.na]).max())
            f_full, f = problem.objective(full.x), problem.objective(x)
            worst_obj = max(worst_obj, abs(f - f_full) / max(1.0, abs(f_full)))
            assert max(problem.residuals(x).values()) < 1e-6
            assert max(reduced.residuals(solution.x).values()) < 1e-6   # effort rows included
    print(f'\nwithout vs with tau: max |dtau| {worst_tau:.2e} N m, rel. objective gap {worst_obj:.2e}')
    assert worst_obj < 1e-6
    assert worst_tau < 1e-3


def test_eliminating_torques_needs_the_joint_rows_of_eq_2(roll_qps):
    """A problem whose joint rows do not hold -I on tau is refused, not silently mis-reduced."""
    from dataclasses import replace

    from rotation_control.control.torque_elimination import eliminate_torques
    problem = roll_qps[10][0]
    A = problem.A.copy()
    A[6, 0] = -2.0
    with pytest.raises(ValueError, match='joint rows'):
        eliminate_torques(replace(problem, A=A))


def test_servo_targets_make_the_loop_average_the_qp_torques(robot, roll_qps):
    """On each tick of the roll.

    A servo loop kp (q* - q(s)) + kd (v* - v(s)) run along the planned motion q(s) = q + v s + a
    s^2/2 averages, over the step, to the QP's torque (Simpson's rule on 8 intervals, exact for
    this quadratic), wherever the target is inside the joint limits; the targets never leave them;
    a failed tick holds the present angles at rest.
    """
    gains = WholeBodyController(robot).servo_gains
    assert np.all(gains.kp > 0) and np.all(gains.kd > 0)
    inside = 0
    for problem, solution, out in roll_qps:
        ctx = problem.context
        h, q, v = ctx.dt, ctx.q[7:], ctx.v[6:]
        a = solution.x[ctx.vars.a][6:]
        s = np.linspace(0.0, h, 9)[:, None]
        loop = gains.kp * (out.position - (q + v * s + 0.5 * a * s ** 2)) + gains.kd * (
            out.velocity - (v + a * s))
        mean = h / 24 * (loop[0] + 4 * loop[1:-1:2].sum(0) + 2 * loop[2:-1:2].sum(0) + loop[-1])
        free = (out.position > robot.lower) & (out.position < robot.upper)
        np.testing.assert_allclose(mean[free] / h, out.tau[free], atol=1e-9)
        inside += free.sum()
        assert np.all(out.position >= robot.lower) and np.all(out.position <= robot.upper)
    assert inside > 0.95 * robot.na * len(roll_qps)


def test_servo_targets_without_stiffness_are_the_planned_angles(robot):
    """A joint with kp = 0 gets the angle the plan reaches after the step, q + h v + h^2 a / 2.

    A target past a limit is clipped and counted.
    """
    from rotation_control.control.servo_targets import ServoGains, torque_consistent_targets
    gains = ServoGains(kp=np.array([0.0, 20.0, 20.0]), kd=np.array([0.0, 0.5, 0.5]))
    q, v, a, tau = np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([2.0, 0.0, 0.0]), \
        np.array([5.0, 2.0, 40.0])
    position, velocity, clipped = torque_consistent_targets(q, v, a, tau, 0.1, gains,
                                                            np.full(3, -1.0), np.full(3, 1.0))
    np.testing.assert_allclose(position, [0.1 + 0.01, 0.1, 1.0])
    np.testing.assert_allclose(velocity, [1.1, 0.0, 0.0])
    assert clipped == 1


def test_servo_gains_config_errors_name_the_cause(robot):
    """Unknown joints and negative or non-finite gains are refused with the valid choices."""
    from rotation_control.control.servo_targets import ServoGains
    from rotation_control.errors import ConfigError
    with pytest.raises(ConfigError, match='l_knee'):
        ServoGains.from_config(robot, {'kp': 1.0, 'joints': {'l_kneee': {'kp': 2.0}}})
    with pytest.raises(ConfigError, match='non-negative'):
        ServoGains.from_config(robot, {'kp': -1.0})
    with pytest.raises(ConfigError, match='finite'):
        ServoGains.from_config(robot, {'kd': float('nan')})


def test_a_failed_tick_holds_the_present_angles_at_rest(robot):
    """A failed tick's targets: the present angles within the limits, at rest."""
    controller = WholeBodyController(robot, solver=ProxQpSolver(max_iter=0, warm_max_iter=0))
    q = robot.standing_configuration('stand')
    q[7] = robot.upper[0] + 0.3   # past a limit: held at the limit, never commanded beyond it
    q[8] = np.nan
    out = controller.compute(q, np.zeros(robot.nv), centroidal_state(robot, np.nan_to_num(q),
                                                                     np.zeros(robot.nv)),
                             np.eye(3), Targets(pose=robot.pose('stand')))
    assert not out.ok
    assert out.position[0] == robot.upper[0]
    assert np.isfinite(out.position[1]) and robot.lower[1] <= out.position[1] <= robot.upper[1]
    np.testing.assert_array_equal(out.position[2:], q[9:])
    np.testing.assert_array_equal(out.velocity, 0.0)


def test_supervisor_never_offers_the_head_and_keeps_only_loaded_contacts(robot, roll_qps):
    """Pass 2 uses only non-head contacts whose pass-1 force or torque cleared a threshold."""
    head = [k for k, c in enumerate(robot.contacts) if c.is_head]
    for problem, _, out in roll_qps:
        assert not set(out.active) & set(head)
        assert set(problem.context.points.geometry) <= set(out.active)


def test_supervisor_selection_matches_a_per_geometry_loop(robot):
    """The compiled inclusion test against a plain loop over geometries, points in any order."""
    from rotation_control.control.contact_points import ContactPoints
    from rotation_control.control.contact_supervisor import ContactSupervisor
    rng = np.random.default_rng(3)
    supervisor = ContactSupervisor(robot, force_threshold=1.0, torque_threshold=0.1)
    com = np.array([0.1, 0.0, 0.3])
    for trial in range(20):
        n = int(rng.integers(1, 30))
        geometry = rng.integers(0, len(robot.contacts), size=n)
        if trial % 2:
            geometry = np.sort(geometry)
        positions = rng.normal(scale=0.3, size=(n, 3))
        forces = rng.normal(scale=0.8, size=(n, 3)) * (rng.random((n, 1)) < 0.6)
        points = ContactPoints(geometry, positions, np.broadcast_to(np.eye(3), (n, 3, 3)),
                               np.zeros((n, 3, robot.nv)))
        expected = []
        for k in sorted(set(geometry.tolist())):
            mine = geometry == k
            force = forces[mine].sum(axis=0)
            torque = np.cross(positions[mine] - com, forces[mine]).sum(axis=0)
            if np.linalg.norm(force) > 1.0 or np.linalg.norm(torque) > 0.1:
                expected.append(k)
        assert supervisor.select(points, forces, com) == expected
    assert supervisor.select(points.subset([]), np.zeros((0, 3)), com) == []


def test_static_stance_torques_are_gravity_minus_contact_forces(robot):
    """Standing still: tau = S (g(q) - J^T lambda) and the contact forces sum to m g.

    Checked twice: the QP's own a, tau, lambda against pinocchio's RNEA (an algorithm the QP does
    not use), and the torques MuJoCo applies at rest against MuJoCo's gravity and contact forces.
    """
    import mujoco
    behavior = make_behavior('stand', robot)
    backend = make_backend('mujoco', robot)
    runner = Runner(robot, backend, behavior)
    runner.run(3.0)
    state = backend.state()
    assert np.abs(state.v).max() < 1e-2  # at rest
    out = behavior.controller.compute(state.q, state.v, centroidal_state(robot, state.q, state.v),
                                      runner.excursion.rotation,
                                      behavior.targets(state, None, runner.excursion))
    assert out.ok
    x, ctx = out.solutions[-1].x, out.problem.context
    a, lam = x[ctx.vars.a], x[ctx.vars.lam]
    J = ctx.points.stacked_jacobian()
    rnea = pin.rnea(robot.model, robot.data, state.q, state.v, a)
    rnea[6:] += robot.damping * state.v[6:]
    np.testing.assert_allclose(x[ctx.vars.tau], (rnea - J.T @ lam)[6:], atol=1e-6)
    np.testing.assert_allclose(rnea[:6], (J.T @ lam)[:6], atol=1e-6)  # the base is unactuated
    total = out.contact_forces.sum(0)
    assert total[2] == pytest.approx(robot.mass * 9.81, rel=0.02)
    assert {robot.contacts[k].name for k in out.active} == set(robot.feet.values())
    # MuJoCo at rest: actuator torques = gravity - generalized contact forces.
    backend.step(out.tau)
    m, d = backend.model, backend.data
    mujoco.mj_forward(m, d)
    idx = backend._qvel_idx
    static = d.qfrc_bias[idx] - d.qfrc_constraint[idx] - d.qfrc_passive[idx]
    np.testing.assert_allclose(d.qfrc_actuator[idx], static, atol=0.05)


def test_failed_solve_falls_back_to_damping_and_reports(robot):
    """A solve that cannot converge: joint damping within limits, the problem attached, no raise."""
    controller = WholeBodyController(robot, solver=ProxQpSolver(max_iter=0, warm_max_iter=0))
    q = robot.standing_configuration('stand')
    v = np.zeros(robot.nv)
    v[6:] = 0.3
    targets = Targets(com_velocity=np.array([1.0, 0, 0]), angular_velocity=np.array([0, 5.0, 0]),
                      pose=robot.pose('crouch'))
    out = controller.compute(q, v, centroidal_state(robot, q, v), np.eye(3), targets)
    assert not out.ok
    assert 'QP failed' in out.message and out.problem is not None
    assert np.all(np.isfinite(out.tau)) and np.all(np.abs(out.tau) <= robot.effort_limit)
    np.testing.assert_allclose(out.tau, -controller.config['fallback_damping'] * v[6:])
    assert controller.failures == 1


def test_non_finite_state_never_yields_a_non_finite_command(robot):
    """NaN in the state: fallback torques are finite and within limits."""
    controller = WholeBodyController(robot)
    q = robot.standing_configuration('stand')
    v = np.zeros(robot.nv)
    v[10] = np.nan
    out = controller.compute(q, v, centroidal_state(robot, q, np.zeros(robot.nv)), np.eye(3),
                             Targets(pose=robot.pose('stand')))
    assert not out.ok and 'non-finite state' in out.message
    assert np.all(np.isfinite(out.tau)) and np.all(np.abs(out.tau) <= robot.effort_limit)


def test_blend_value_stays_in_range(roll_qps):
    """0 <= gamma <= 1 (Eq. 7's constraint), to the solver's tolerance."""
    gammas = [out.gamma for _, _, out in roll_qps]
    assert min(gammas) >= -1e-6 and max(gammas) <= 1 + 1e-6


def test_contact_point_jacobians_match_finite_differences(robot):
    """Box corners are material points: J v equals the FD of their positions along q (+) v t."""
    from rotation_control.control.contact_points import ContactPointFinder
    rng = np.random.default_rng(0)
    finder = ContactPointFinder(robot)
    boxes = [k for k, c in enumerate(robot.contacts) if c.kind == 'box']
    q = robot.standing_configuration('crouch')
    v = rng.normal(size=robot.nv)
    h = 1e-7

    def points(qq):
        data = robot.model.createData()
        pin.computeAllTerms(robot.model, data, qq, v)
        return finder.find(qq, data, boxes, margin=10.0)

    p0 = points(q)
    p1 = points(pin.integrate(robot.model, q, v * h))
    fd = (p1.positions - p0.positions) / h
    np.testing.assert_allclose(np.einsum('pij,j->pi', p0.jacobians, v), fd, atol=1e-5)
    with pytest.raises(AssertionError):  # negative control: a Jacobian missing the lever arm
        lin = np.array([pin.getJointJacobian(robot.model, robot.data, robot.contacts[k].joint_id,
                                             pin.LOCAL_WORLD_ALIGNED)[:3] for k in p0.geometry])
        np.testing.assert_allclose(np.einsum('pij,j->pi', lin, v), fd, atol=1e-5)


def test_sphere_contact_jacobian_is_the_material_point(robot):
    """A sphere's contact point moves with the sphere: J v = v_centre + w x (p - centre)."""
    from rotation_control.control.contact_points import ContactPointFinder
    rng = np.random.default_rng(1)
    spheres = [k for k, c in enumerate(robot.contacts) if c.kind == 'sphere']
    q = robot.standing_configuration('crouch')
    v = rng.normal(size=robot.nv)
    data = robot.model.createData()
    pin.computeAllTerms(robot.model, data, q, v)
    pts = ContactPointFinder(robot).find(q, data, spheres, margin=10.0)
    pin.forwardKinematics(robot.model, data, q, v)
    for k, p, J in zip(pts.geometry, pts.positions, pts.jacobians):
        c = robot.contacts[k]
        frame = data.oMi[c.joint_id]
        centre = frame.act(c.placement.translation)
        twist = data.v[c.joint_id]
        w = frame.rotation @ twist.angular
        v_centre = frame.rotation @ (twist.linear + np.cross(twist.angular, c.placement.translation))
        np.testing.assert_allclose(J @ v, v_centre + np.cross(w, p - centre), atol=1e-9)


def test_split_passes_equal_the_combined_tick(robot, roll_qps):
    """first_pass + compute(active=...) (the graph's split) gives the in-process tick's torques."""
    _, _, out = roll_qps[40]
    ctx = out.problem.context
    controller = make_behavior('forward_roll', robot).controller
    args = (ctx.q, ctx.v, ctx.centroidal, ctx.excursion_rotation, ctx.targets)
    combined = controller.compute(*args)
    *_, active = controller.first_pass(*args)
    split = controller.compute(*args, active=active)
    assert combined.ok and split.ok and active == combined.active
    np.testing.assert_allclose(split.tau, combined.tau, atol=1e-5)


def _same_qp(a, b, rtol=1e-12):
    """Every matrix of two QpMatrices equal to rounding (infinite bounds where the other's are)."""
    for key in ('H', 'g', 'A', 'b', 'C', 'l', 'u', 'lb', 'ub'):
        x, y = getattr(a, key), getattr(b, key)
        assert x.shape == y.shape, key
        np.testing.assert_array_equal(np.isinf(x), np.isinf(y), err_msg=key)
        finite = np.isfinite(y)
        scale = max(1.0, float(np.abs(y[finite]).max(initial=0.0)))
        np.testing.assert_allclose(x[finite], y[finite], rtol=0, atol=rtol * scale, err_msg=key)


def test_compiled_assembly_equals_the_term_by_term_qp(robot, roll_qps):
    """The controller's compiled torque-free QP is the QP the objectives' terms give.

    The compiled one (control/torque_free_assembly) is the QP that the objectives' terms give,
    built term by term and by eliminating tau from the full QP, on every tick of a recorded roll,
    both passes; the roll's symmetry objective (rows on a, not in the paper) is part of the
    compiled assembly.
    """
    from rotation_control.control.objectives.symmetry import SymmetryObjective
    from qp_reference import build_torque_free_problem
    from rotation_control.control.torque_elimination import eliminate_torques
    from rotation_control.control.wbc_problem import build_problem
    controller = make_behavior('forward_roll', robot).controller
    assert controller.assembler.compiled
    assert any(isinstance(o, SymmetryObjective) for o in controller.objectives)
    checked = 0
    for _, _, out in roll_qps:
        qp = out.qp
        assert type(qp.context.fixed).__name__ == '_Targets'   # built by the kernel
        ctx = replace(qp.context, fixed=None)
        _same_qp(qp, build_torque_free_problem(ctx, qp.objectives))
        _same_qp(qp, eliminate_torques(build_problem(replace(ctx, fixed=None), qp.objectives)))
        np.testing.assert_array_equal(qp.T, eliminate_torques(qp.full).T)
        checked += 1
    assert checked == len(roll_qps)


def test_assembler_falls_back_to_the_terms_for_other_objectives(robot, roll_qps):
    """Per-joint pose weights are not the compiled kernel's.

    The term-by-term builder is used, and its QP still solves to the same optimum as the full one.
    """
    from rotation_control.control.wbc_controller import load_config
    cfg = load_config({'pose': {'weight': [1.0] * robot.na}})
    controller = WholeBodyController(robot, cfg)
    assert not controller.assembler.compiled
    assert make_behavior('forward_roll', robot).controller.assembler.compiled
    ctx = replace(roll_qps[30][2].qp.context, fixed=None)
    qp = controller.build(ctx)
    full = ProxQpSolver().solve(qp.full)
    reduced = controller.solve_problem(qp)
    assert full.found and reduced.found
    np.testing.assert_allclose(reduced.x[ctx.vars.tau], full.x[ctx.vars.tau], atol=1e-3)


def test_kernels_are_compiled_once_before_the_first_tick(robot):
    """The controller's numba kernels are specialized once, when it is made.

    Every numba kernel of the control tick has its one specialization loaded when the
    controller is made; a roll's ticks then add none (a new one would compile mid-run).
    """
    from rotation_control.control import (contact_points, contact_supervisor, servo_targets,
                                          torque_free_assembly, wbc_controller, wbc_problem)
    from rotation_control.control.objectives import symmetry
    from rotation_control.indices import centroidal
    from rotation_control.model import joint_tree
    kernels = [wbc_problem._acceleration_bounds, torque_free_assembly.assemble,
               contact_points.near_corners, contact_supervisor.geometry_wrenches,
               contact_supervisor.loaded_geometries, wbc_controller.dynamics_terms,
               centroidal.solve_3x3, joint_tree.joint_placements, symmetry._rows,
               servo_targets._targets]
    behavior = make_behavior('forward_roll', robot)
    before = {k.__name__: list(k.signatures) for k in kernels}
    assert all(before.values()), before
    runner = Runner(robot, make_backend('mujoco', robot), behavior)
    runner.reset()
    for _ in range(60):
        runner.tick()
    assert {k.__name__: list(k.signatures) for k in kernels} == before


def test_contact_points_are_the_geometry_corners_in_the_world(robot):
    """The compiled forward kinematics' contact points equal pinocchio's.

    Contact point positions from the compiled forward kinematics equal pinocchio's placements
    of every candidate corner (and a sphere's lowest point) near the ground.
    """
    from rotation_control.control.contact_points import ContactPointFinder
    rng = np.random.default_rng(4)
    finder = ContactPointFinder(robot)
    everything = list(range(len(robot.contacts)))
    for trial in range(5):
        q = robot.standing_configuration()
        q[:3] = rng.normal(scale=0.2, size=3)
        quaternion = rng.normal(size=4)
        q[3:7] = quaternion / np.linalg.norm(quaternion)
        q[7:] = rng.uniform(robot.lower, robot.upper)
        data = robot.model.createData()
        pin.computeAllTerms(robot.model, data, q, np.zeros(robot.nv))
        points = finder.find(q, data, everything, margin=10.0)
        expected = []
        for k, c in enumerate(robot.contacts):
            frame = data.oMi[c.joint_id] * c.placement
            for corner in c.corners_local():
                p = frame.act(corner)
                if c.kind == 'sphere':
                    p = p - [0.0, 0.0, c.size[0]]
                expected.append((k, p))
        assert points.count == len(expected)
        np.testing.assert_array_equal(points.geometry, [k for k, _ in expected])
        np.testing.assert_allclose(points.positions, [p for _, p in expected], atol=1e-12)


def test_joint_acceleration_bounds_land_the_step_on_the_limit_margin(robot, roll_qps):
    """With either bound.

    Q + H (v + h a) is at the limit margin (H the configured horizon, h by default), or the joint
    speed after the step v + h a at the actuator's speed limit (the no-load speed), whichever is
    tighter, unless the effort cannot reach it (then the bound is the effort's reach) or the joint
    is already outside (then it stays).
    """
    from rotation_control.control.wbc_problem import joint_acceleration_bounds
    limit = robot.actuators.speed_limit
    speed_bound_seen = 0
    for _, _, out in roll_qps[::5]:
        ctx = out.qp.context
        h, theta, rate = ctx.dt, ctx.q[7:], ctx.v[6:]
        horizon = ctx.joint_limit_horizon or h
        a_lo, a_hi = joint_acceleration_bounds(ctx)
        reach = robot.effort_limit / ctx.joint_inertia
        m = ctx.joint_limit_margin
        lo = np.minimum(robot.lower + m, theta)
        hi = np.maximum(robot.upper - m, theta)
        pos_lo = ((lo - theta) / horizon - rate) / h
        pos_hi = ((hi - theta) / horizon - rate) / h
        speed_lo, speed_hi = (-limit - rate) / h, (limit - rate) / h
        step_lo = theta + horizon * (rate + h * a_lo)
        step_hi = theta + horizon * (rate + h * a_hi)
        by_position = (pos_lo >= speed_lo) & (a_lo < reach)
        np.testing.assert_allclose(np.where(by_position, step_lo, lo), lo, atol=1e-12)
        np.testing.assert_allclose(np.where((pos_lo < speed_lo) & (a_lo < reach), rate + h * a_lo,
                                            -limit), -limit, atol=1e-9)
        free = (a_hi > -reach) & (a_hi > a_lo)
        np.testing.assert_allclose(np.where(free & (pos_hi <= speed_hi), step_hi, hi), hi,
                                   atol=1e-12)
        np.testing.assert_allclose(np.where(free & (pos_hi > speed_hi), rate + h * a_hi, limit),
                                   limit, atol=1e-9)
        assert np.all(a_hi >= a_lo)
        speed_bound_seen += int(np.sum((pos_lo < speed_lo) | (pos_hi > speed_hi)))
    assert speed_bound_seen > 0   # the speed limit is the tighter bound somewhere on the roll


def test_qp_torques_stay_within_the_envelope_at_the_present_speed(robot, roll_qps):
    """The controller's torque stays within the servos' torque-speed envelope.

    On every tick of a recorded roll the controller's torque lies within what each servo can
    give at the tick's joint speed (model/actuator.py), the QP's torque bounds are that envelope
    (within the command range), and the planned speed after the step is within the no-load
    speed (issue 16).
    """
    from rotation_control.control.actuator_limits import envelope_torque_bounds
    limit = robot.actuators.speed_limit
    at_edge = 0
    for _, solution, out in roll_qps:
        ctx = out.qp.context
        lower, upper = robot.actuators.bounds(ctx.v[6:])
        assert np.all(out.tau >= lower - 1e-9) and np.all(out.tau <= upper + 1e-9)
        lo, hi = envelope_torque_bounds(robot, ctx.v[6:])
        qp = out.qp     # the torque-free QP: its last na inequality rows are T y + t0 in [lo, hi]
        np.testing.assert_allclose(qp.l[-robot.na:] + qp.t0, lo, atol=1e-9)
        np.testing.assert_allclose(qp.u[-robot.na:] + qp.t0, hi, atol=1e-9)
        a = solution.x[ctx.vars.joint_a]
        assert np.all(np.abs(ctx.v[6:] + ctx.dt * a) <= limit + 1e-6)
        at_edge += int(np.sum((out.tau >= hi - 1e-3) | (out.tau <= lo + 1e-3)))
    print(f'\njoint-ticks with the torque at the envelope edge: {at_edge}')


def test_solve_3x3_matches_numpy():
    """The compiled 3x3 solve of the angular velocity (omega = Ic^-1 H) against np.linalg.solve."""
    from rotation_control.indices.centroidal import solve_3x3
    rng = np.random.default_rng(5)
    for _ in range(200):
        A = rng.normal(size=(3, 3))
        A = A @ A.T + 0.01 * np.eye(3)
        b = rng.normal(size=3)
        np.testing.assert_allclose(solve_3x3(A, b), np.linalg.solve(A, b), rtol=1e-9, atol=1e-12)


def test_compiled_assembly_takes_other_objectives_rows_on_the_accelerations(robot, roll_qps):
    """A new objective with rows on the accelerations alone stays on the compiled path.

    An objective beyond config/wbc.yaml's whose terms are rows on a alone stays on the
    compiled path, and its QP equals the term-by-term one; one with terms elsewhere falls back.
    """
    from qp_reference import build_torque_free_problem
    from rotation_control.control.objectives import Objective, term
    from rotation_control.control.torque_free_assembly import QpAssembler

    class JointAccelerationRows(Objective):   # no name: not registered for the controller
        uses_points = False

        def __init__(self, cols='a'):
            self.name, self.cols = 'test_rows', cols

        def terms(self, ctx):
            vs = ctx.vars
            if self.cols == 'tau':
                return [term(self.name, np.eye(vs.na), np.ones(vs.na), 2.0, vs.tau)]
            A = np.zeros((vs.na, vs.nv))
            A[:, 6:] = np.eye(vs.na)
            return [term(self.name, A, -5.0 * ctx.v[6:], np.linspace(1.0, 2.0, vs.na), vs.a)]

    base = roll_qps[0][2].qp.objectives
    for extra, compiled in ((JointAccelerationRows(), True), (JointAccelerationRows('tau'), False)):
        objectives = list(base) + [extra]
        assembler = QpAssembler(objectives)
        assert assembler.compiled
        for _, _, out in roll_qps[::15]:
            ctx = replace(out.qp.context, fixed=None)
            qp = assembler.build(ctx)
            assert (type(ctx.fixed).__name__ == '_Targets') == compiled
            _same_qp(qp, build_torque_free_problem(replace(ctx, fixed=None), objectives))


def test_a_new_objective_is_one_class_plus_a_config_section(robot, roll_qps):
    """An Objective subclass with a name is made by the controller from its config section alone.

    It comes in the config's order, is left out at weight 0, and (rows on the accelerations) is
    assembled by the compiled kernel to the term-by-term QP; the controller's default objectives
    are exactly the sections of config/wbc.yaml that name one.
    """
    from qp_reference import build_torque_free_problem
    from rotation_control.control import objectives as registry
    from rotation_control.control.objectives import Objective, make_objectives, term
    from rotation_control.control.torque_free_assembly import QpAssembler
    from rotation_control.control.wbc_controller import load_config

    class JointDamping(Objective):
        """q̈_joints = -kd v_joints on a (a test objective)."""

        name = 'test_joint_damping'

        def __init__(self, kd, weight):
            self.kd, self.weight = kd, weight

        def terms(self, ctx):
            vs = ctx.vars
            A = np.zeros((vs.na, vs.nv))
            A[:, 6:] = np.eye(vs.na)
            return [term(self.name, A, -self.kd * ctx.v[6:], self.weight, vs.a)]

    try:
        cfg = load_config()
        default = make_objectives(robot, cfg)
        names = [o.name for o in default]
        assert names == [k for k in cfg if k in registry.objective_classes()
                         and not (k == 'symmetry' and cfg[k]['weight'] == 0)]
        assert 'test_joint_damping' not in names
        off = make_objectives(robot, {**cfg, 'test_joint_damping': {'kd': 3.0, 'weight': 0.0}})
        assert [o.name for o in off] == names
        made = make_objectives(robot, {**cfg, 'test_joint_damping': {'kd': 3.0, 'weight': 2.0}})
        assert [o.name for o in made] == names + ['test_joint_damping']
        assembler = QpAssembler(made)
        assert assembler.compiled
        for _, _, out in roll_qps[::20]:
            ctx = replace(out.qp.context, fixed=None)
            qp = assembler.build(ctx)
            assert type(ctx.fixed).__name__ == '_Targets'   # built by the kernel
            _same_qp(qp, build_torque_free_problem(replace(ctx, fixed=None), made))
    finally:
        registry.REGISTRY.pop('test_joint_damping', None)
