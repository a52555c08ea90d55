"""`rotation-control bench wbc`: time per control tick of the whole-body controller on a roll.

A forward roll runs in MuJoCo; every tick is timed by stage — rotation indices, dynamics terms and
contact points (pinocchio), QP assembly, ProxSuite solves (two supervisor passes) — and the
pass-2 QPs are solved again by other solvers in the same process for comparison.

``proxqp_warm`` is each solve as the controller makes it inside the loop (the torque-free QP of
control/torque_elimination.py, including building it from the full one and expanding its
solution). The replays solve the same ticks' QPs back to back, warm-started, with nothing else
running in between (so caches stay warm): ``proxqp_warm_replay`` the torque-free QPs,
``proxqp_warm_replay_with_tau`` the full ones, x = (tau, gamma, a, lambda): their ratio is what
eliminating tau saves in the solver itself.
"""
import time

import numpy as np

from rotation_control.benchmarks.timing import summarize

NAME = 'wbc'
HELP = 'per-tick time of indices + both supervisor passes + torques, and per QP solve'


def add_arguments(parser):
    parser.add_argument('--behavior', default='forward_roll', help='behavior to time')
    parser.add_argument('--duration', type=float, default=4.0, help='simulated time [s]')
    parser.add_argument('--solvers', default='quadprog,daqp',
                        help='qpsolvers backends to compare on the same QPs (comma separated)')


def run(args):
    from rotation_control.behaviors import make_behavior
    from rotation_control.control.qp_solver import ProxQpSolver, ProxQpSparseSolver, QpSolversSolver
    from rotation_control.control.torque_elimination import eliminate_torques
    from rotation_control.control.wbc_problem import build_problem
    from rotation_control.indices import centroidal_state
    from rotation_control.model import RobotModel
    from rotation_control.runner import Runner
    from rotation_control.sim import make_backend

    robot = RobotModel.load()
    behavior = make_behavior(args.behavior, robot)
    backend = make_backend('mujoco', robot)
    runner = Runner(robot, backend, behavior)
    runner.reset()
    controller = behavior.controller
    stages = {'indices': [], 'context': [], 'build': [], 'solve': [], 'tick': []}
    problems = []
    solves = []   # every ProxQP solve actually made
    reused = 0    # ticks whose pass 2 was pass 1's QP
    n = int(args.duration / backend.control_dt)
    for _ in range(n):
        state = backend.state()
        t0 = time.perf_counter()
        indices = centroidal_state(robot, state.q, state.v)
        t1 = time.perf_counter()
        targets = behavior.targets(state, indices, runner.excursion)
        ctx = controller.context(state.q, state.v, indices, runner.excursion.rotation, targets)
        t2 = time.perf_counter()
        problem = build_problem(ctx, controller.objectives)
        t3 = time.perf_counter()
        first = controller.solve_problem(problem)
        t4 = time.perf_counter()
        forces = controller.point_forces_world(ctx, first.x)
        active = controller.supervisor.select(ctx.points, forces, indices.com)
        keep = ctx.points.subset(active)
        t5 = time.perf_counter()
        if keep.count == ctx.points.count:   # as the controller does: pass 2 is pass 1's QP
            ctx2, problem2, second = ctx, problem, first
            t6 = t7 = time.perf_counter()
            reused += 1
        else:
            ctx2 = ctx.with_points(keep)
            problem2 = build_problem(ctx2, controller.objectives)
            t6 = time.perf_counter()
            second = controller.solve_problem(problem2)
            t7 = time.perf_counter()
            solves.append(t7 - t6)
        solves.append(t4 - t3)
        tau = second.x[ctx2.vars.tau] if second.found else np.zeros(robot.na)
        stages['indices'].append(t1 - t0)
        stages['context'].append(t2 - t1 + t5 - t4)
        stages['build'].append(t3 - t2 + t6 - t5)
        stages['solve'].append(t4 - t3 + t7 - t6)
        stages['tick'].append(t7 - t0)
        problems.append(problem2)
        backend.step(np.clip(tau, -robot.effort_limit, robot.effort_limit))
        runner.excursion.step(indices.angular_velocity, backend.control_dt)
    figures = {'behavior': args.behavior, 'ticks': n,
               'tick': summarize(stages['tick']),
               'ticks_pass2_reused_pass1': reused,
               'where_the_time_goes_median_ms': {k: summarize(v)['median_ms']
                                                 for k, v in stages.items() if k != 'tick'}}
    # What the controller's solver got: the torque-free QPs (or the full ones, if configured so).
    solved = [eliminate_torques(p) for p in problems] if controller.eliminate_torques else problems
    solvers = {'proxqp_warm': None, 'proxqp_cold': ProxQpSolver(),
               'proxqp_sparse': ProxQpSparseSolver()}
    for name in filter(None, args.solvers.split(',')):
        solvers[name] = QpSolversSolver(name)
    per_solve = {'proxqp_warm': solves}
    for name, solver in solvers.items():
        if solver is None:
            continue
        times = []
        for problem in solved:
            if name == 'proxqp_cold':
                solver = ProxQpSolver()  # a fresh workspace: no warm start, allocation included
            t0 = time.perf_counter()
            solver.solve(problem)
            times.append(time.perf_counter() - t0)
        per_solve[name] = times
    # The same ticks replayed back to back by a fresh warm-started ProxQP: the QPs it solved,
    # and (when tau is eliminated) the full QPs with tau, under the same conditions.
    replays = {'proxqp_warm_replay': solved}
    if controller.eliminate_torques:
        replays['proxqp_warm_replay_with_tau'] = problems
    for name, qps in replays.items():
        warm, times = ProxQpSolver(), []
        for problem in qps:
            t0 = time.perf_counter()
            warm.solve(problem)
            times.append(time.perf_counter() - t0)
        per_solve[name] = times
    base = summarize(per_solve['proxqp_warm'])['median_ms']
    figures['qp_solve'] = {name: {**summarize(t), 'ratio_to_proxqp_warm':
                                  summarize(t)['median_ms'] / base}
                           for name, t in per_solve.items()}
    figures['qp_size_median'] = {'variables': int(np.median([p.H.shape[0] for p in solved])),
                                 'variables_with_tau': int(np.median([p.vars.n for p in problems])),
                                 'contact_points': int(np.median([p.vars.npoints for p in problems]))}
    figures['targets_ms'] = {'median_tick': 1.0, 'p99_tick': 2.5}
    return figures
