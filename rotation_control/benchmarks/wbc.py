# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench wbc`: time per control tick of the whole-body controller on a roll.

A forward roll runs in MuJoCo. A tick is what the controller does per control period: the
rotation indices, the behavior's targets and ``WholeBodyController.compute`` (both supervisor
passes and the torque output). The controller times its own stages (``controller.timing``):
context (pinocchio's dynamics terms and the contact points), build (QP assembly), solve
(ProxSuite), select (the supervisor's inclusion test) and output. The pass-2 QPs are solved
again by other solvers in the same process for comparison.

``proxqp_warm`` is each solve as the controller makes it inside the loop (ProxQP on the
torque-free QP of control/torque_elimination.py, and expanding its solution to x); with
``--loop-solver daqp`` the loop's solver is DAQP (control/qp_solver.py's DaqpSolver, warm-started
with the previous active set) and that entry is ``daqp_warm``. Ratios are to the in-loop entry.
The replays
solve the same ticks' QPs back to back, warm-started, with nothing else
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
    """Add this benchmark's options to `parser`."""
    parser.add_argument('--behavior', default='forward_roll', help='behavior to time')
    parser.add_argument('--robot', default='humanoid', metavar='NAME|PATH',
                        help='robot: a name (humanoid = RC-1, hc1 = HC-1) or the path of a robot config YAML')
    parser.add_argument('--duration', type=float, default=4.0, help='simulated time [s]')
    parser.add_argument('--solvers', default='quadprog,daqp',
                        help='qpsolvers backends to compare on the same QPs (comma separated)')
    parser.add_argument('--loop-solver', default='', choices=('', 'proxqp', 'daqp'),
                        help="the controller's own QP solver in the loop ('' = config/wbc.yaml's)")


def run(args):
    """Time the behavior with each QP solver; return the figures."""
    from rotation_control.behaviors import make_behavior
    from rotation_control.control.qp_solver import (ProxQpSolver, ProxQpSparseSolver,
                                                    QpSolversSolver, make_solver)
    from rotation_control.indices import centroidal_state
    from rotation_control.model import RobotModel
    from rotation_control.behavior_runner import Runner
    from rotation_control.sim import make_backend

    robot = RobotModel.load(args.robot)
    behavior = make_behavior(args.behavior, robot, sim='mujoco')
    backend = make_backend('mujoco', robot)
    runner = Runner(robot, backend, behavior)
    runner.reset()
    controller = behavior.controller
    if args.loop_solver:
        controller.solver = make_solver(args.loop_solver, controller.config)
    in_loop = f'{controller.solver.name}_warm'
    stage_names = ('indices', 'targets', 'context', 'build', 'solve', 'select', 'output')
    stages = {name: [] for name in stage_names + ('tick',)}
    problems = []
    solves = []   # every ProxQP solve actually made, as the controller made it
    reused = 0    # ticks whose pass 2 was pass 1's QP
    n = int(args.duration / backend.control_dt)
    for _ in range(n):
        state = backend.state()
        controller.timing = timing = {}
        t0 = time.perf_counter()
        indices = centroidal_state(robot, state.q, state.v)
        t1 = time.perf_counter()
        targets = behavior.targets(state, indices, runner.excursion)
        t2 = time.perf_counter()
        out = controller.compute(state.q, state.v, indices, runner.excursion.rotation, targets)
        t3 = time.perf_counter()
        timing.update(indices=t1 - t0, targets=t2 - t1)
        for name in stage_names:
            stages[name].append(timing.get(name, 0.0))
        stages['tick'].append(t3 - t0)
        solves += timing.get('solves', [])
        reused += len(out.solutions) == 2 and out.solutions[0] is out.solutions[1]
        problems.append(out.qp)
        backend.step(out.tau)
        runner.excursion.step(indices.angular_velocity, backend.control_dt)
    controller.timing = None
    figures = {'behavior': args.behavior, 'loop_solver': controller.solver.name, 'ticks': n,
               'tick': summarize(stages['tick']),
               'ticks_pass2_reused_pass1': reused,
               'where_the_time_goes_median_ms': {k: summarize(v)['median_ms']
                                                 for k, v in stages.items() if k != 'tick'}}
    # What the controller's solver got: the torque-free QPs (or the full ones, if configured so).
    solved = [p for p in problems if p is not None]
    solvers = {'proxqp_cold': ProxQpSolver(controller.config),
               'proxqp_sparse': ProxQpSparseSolver()}
    for name in filter(None, args.solvers.split(',')):
        solvers[name] = QpSolversSolver(name)
    per_solve = {in_loop: solves}
    for name, solver in solvers.items():
        times = []
        for problem in solved:
            if name == 'proxqp_cold':
                # a fresh workspace: no warm start, allocation included
                solver = ProxQpSolver(controller.config)
            t0 = time.perf_counter()
            solver.solve(problem)
            times.append(time.perf_counter() - t0)
        per_solve[name] = times
    # The same ticks replayed back to back by a fresh warm-started ProxQP: the QPs it solved,
    # and (when tau is eliminated) the full QPs with tau, under the same conditions.
    replays = {'proxqp_warm_replay': solved}
    if controller.eliminate_torques:
        replays['proxqp_warm_replay_with_tau'] = [p.full for p in solved]
    for name, qps in replays.items():
        warm, times = ProxQpSolver(controller.config), []
        for problem in qps:
            t0 = time.perf_counter()
            warm.solve(problem)
            times.append(time.perf_counter() - t0)
        per_solve[name] = times
    base = summarize(per_solve[in_loop])['median_ms']
    figures['qp_solve'] = {name: {**summarize(t), 'ratio_to_in_loop':
                                  summarize(t)['median_ms'] / base}
                           for name, t in per_solve.items()}
    figures['qp_size_median'] = {'variables': int(np.median([p.H.shape[0] for p in solved])),
                                 'variables_with_tau': int(np.median([p.vars.n for p in solved])),
                                 'contact_points': int(np.median([p.vars.npoints for p in solved]))}
    figures['targets_ms'] = {'median_tick': 1.0, 'p99_tick': 2.5}
    return figures
