# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench planner`: solve time per phase, penalty Gauss-Newton vs IPOPT.

The phases are those of the back flip's take-off plan (Fig. 3): Stage 3 (landing, solved first)
and Stage 1 (take-off, towards the ballistic ya). Each is solved by both solvers in the same run;
IPOPT's one-off build per problem structure is reported apart from its solve times. Wall and CPU
(process) times are both given: on a shared machine the wall time includes waiting.
"""
import time

import numpy as np

from rotation_control.benchmarks.timing import summarize
from rotation_control.planner.ballistic import integrate_flight
from rotation_control.planner.flight_spec import FlightSpec
from rotation_control.planner.gauss_newton import solve_gauss_newton
from rotation_control.planner.ipopt_solver import clear_cache, solve_ipopt
from rotation_control.planner.takeoff import (contact_stage, flight_schedule, reference_touchdown,
                                              rest_state)

NAME = 'planner'
HELP = 'flight planner: solve time per phase, Gauss-Newton (paper) vs IPOPT (exact derivatives)'
TARGET_S = 0.5   # s per phase for the fast solver


def add_arguments(parser):
    """Benchmark options."""
    parser.add_argument('--behavior', default='back_flip', help='entry of the planner config')
    parser.add_argument('--config', default='flight_planner.yaml', help='planner config')
    parser.add_argument('--repeat', type=int, default=5, help='IPOPT solves per phase')
    parser.add_argument('--gn-repeat', type=int, default=1, help='Gauss-Newton solves per phase')
    parser.add_argument('--steps', type=int, help='override the integration steps per stage')


def phase_problems(spec, body):
    """The landing and take-off problems as the take-off plan builds them (IPOPT for yb)."""
    support1 = np.asarray(spec.reference['landing_support'], dtype=float)
    y1 = rest_state(body, spec.end_pose, support1)
    landing = contact_stage(spec, body, 'landing', reference_touchdown(spec, body), y1,
                            float(spec.weights['estimate']), support1)
    yb = solve_ipopt(landing).start
    ya = integrate_flight(yb, spec.durations['flight'], flight_schedule(spec, body, yb[12:15]),
                          body.mass, known='landing').takeoff
    y0 = rest_state(body, spec.start_pose, np.zeros(3))
    takeoff = contact_stage(spec, body, 'takeoff', y0, ya, float(spec.weights['boundary']),
                            np.zeros(3))
    return {'landing': landing, 'takeoff': takeoff}


def _timed(solve, problem, repeat):
    wall, cpu, solution = [], [], None
    for _ in range(max(1, repeat)):
        c, t = time.process_time(), time.perf_counter()
        solution = solve(problem)
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return solution, wall, cpu


def _phase(problem, repeat, gn_repeat):
    clear_cache()
    t = time.perf_counter()
    build = solve_ipopt(problem).build_time
    first_call = time.perf_counter() - t
    ipopt, ip_wall, ip_cpu = _timed(solve_ipopt, problem, repeat)
    gn, gn_wall, gn_cpu = _timed(solve_gauss_newton, problem, gn_repeat)
    diff = np.abs(gn.states - ipopt.states).max(axis=0)
    return {
        'variables': problem.n_variables,
        'ipopt_build_s': build, 'ipopt_first_call_s': first_call,
        'ipopt_wall': summarize(ip_wall), 'ipopt_cpu': summarize(ip_cpu),
        'gauss_newton_wall': summarize(gn_wall), 'gauss_newton_cpu': summarize(gn_cpu),
        'speedup_wall': float(np.median(gn_wall) / np.median(ip_wall)),
        'speedup_cpu': float(np.median(gn_cpu) / np.median(ip_cpu)),
        'ipopt_iterations': ipopt.iterations, 'gauss_newton_iterations': gn.iterations,
        'cost_ipopt': ipopt.cost, 'cost_gauss_newton': gn.cost,
        'max_defect_ipopt': ipopt.max_defect, 'max_defect_gauss_newton': gn.max_defect,
        'max_com_difference_m': float(diff[:3].max()),
        'max_angular_momentum_difference': float(diff[9:12].max()),
        'ipopt_within_target_cpu': bool(np.median(ip_cpu) <= TARGET_S),
        'ipopt_within_target_wall': bool(np.median(ip_wall) <= TARGET_S),
    }


def run(args):
    """Solve each phase with both solvers; return the figures."""
    spec = FlightSpec.load(args.behavior, args.config)
    if args.steps:
        spec.steps = {stage: int(args.steps) for stage in spec.steps}
    problems = phase_problems(spec, spec.fallback_body())
    figures = {'behavior': spec.name, 'target_s_per_phase': TARGET_S,
               'paper': 'under one minute per phase (Xeon 5600, one thread)'}
    for name, problem in problems.items():
        figures[name] = _phase(problem, args.repeat, args.gn_repeat)
    return figures
