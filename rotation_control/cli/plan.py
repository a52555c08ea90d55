# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control plan BEHAVIOR --out plan.npz`: plan a flight behavior for the humanoid.

Reads the robot (mass, pose inertias, feet) and config/flight_planner.yaml, runs the three-stage
take-off plan of Fig. 3, writes y(t), controls and stage boundaries to an .npz file, and prints
what the plan asks of the robot (take-off momenta, contact forces) next to what its actuators can
give at the stance pose (Jacobian-transpose estimate of leg force, and leg extension speed).
The robot-to-planner numbers are :mod:`rotation_control.planner.robot_body`'s, which the
``flight_planner`` node uses too.
"""
from pathlib import Path

import numpy as np

from rotation_control.cli.bench import print_figures

from rotation_control.planner.centroidal_model import FIELDS, LINEAR, angular_velocity
from rotation_control.planner.flight_spec import FlightSpec
from rotation_control.planner.robot_body import body_from_robot, plan_figures
from rotation_control.planner.solvers import SOLVERS
from rotation_control.planner.takeoff import plan_flight


def register(sub):
    """Add the `plan` subcommand."""
    parser = sub.add_parser('plan', help='plan a flight behavior (take-off, flight, landing)')
    parser.add_argument('behavior', help='entry of the planner config, e.g. back_flip')
    parser.add_argument('--out', type=Path, default=Path('output/plan.npz'), help='.npz to write')
    parser.add_argument('--config', default='flight_planner.yaml', help='planner config')
    parser.add_argument('--robot', default='humanoid', metavar='NAME|PATH',
                        help='robot: a name (humanoid = RC-1, hc1 = HC-1) or the path of a robot config YAML')
    parser.add_argument('--solver', choices=sorted(SOLVERS), help='override the config solver')
    parser.set_defaults(func=main)


def write_plan(path, plan, spec):
    """Save the plan's timeline, stage data and boundaries to an .npz file.

    ``com_velocity`` and ``angular_velocity`` along the timeline are the references Section VII
    feeds to the low-level controller.
    """
    t, y, forces, stage = plan.timeline()
    path.parent.mkdir(parents=True, exist_ok=True)
    stages = {}
    for name in ('takeoff', 'landing'):
        s = getattr(plan, name)
        _, Uf, Ue, Uv = s.problem.split(s.x)
        stages.update({f'{name}_times': s.times, f'{name}_states': s.states,
                       f'{name}_force_points': Uf.T, f'{name}_radii_rate_points': Ue.T,
                       f'{name}_rotation_rate_points': Uv.T,
                       f'{name}_contact_points': s.problem.contact_points})
    mass = plan.takeoff.problem.mass
    np.savez(path, t=t, y=y, forces=forces, stage=stage, boundaries=np.array(plan.boundaries),
             com_velocity=y[:, LINEAR] / mass, angular_velocity=angular_velocity(y.T, mass).T,
             y0=plan.y0, ya=plan.ya, yb=plan.yb, y1=plan.y1,
             state_fields=np.array([f'{k}[{s.start}:{s.stop}]' for k, s in FIELDS.items()]),
             flight_times=plan.flight.times, flight_states=plan.flight.states,
             behavior=spec.name, **stages)


def main(args):
    """Plan, write the .npz, print the figures."""
    from rotation_control.model.robot_model import RobotModel
    spec = FlightSpec.load(args.behavior, args.config)
    robot = RobotModel.load(args.robot)
    body = body_from_robot(robot, robot.pose_names)
    plan = plan_flight(spec, body, solver=args.solver)
    write_plan(args.out, plan, spec)
    figures = plan_figures(plan, robot, spec, body.mass)
    print(f'plan {spec.name}: stages at t = {[round(b, 3) for b in plan.boundaries]} s; '
          f'wrote {args.out.resolve()}')
    print_figures(figures, digits=4)
    return 0
