# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench sim`: steps/s of the LCP simulator and MuJoCo on the same scenes.

Each scene runs the humanoid closed-loop at the control rate in both backends in the same
process; only ``backend.step`` is timed. Real-time factor = simulated time / wall time of the
steps; on a shared machine the mean is pulled by preemptions, so the factor at the median step
and the one from process CPU time (policy included) are reported too.
With ``--stability`` it also reports, per timestep, whether the zero-torque humanoid falling
over, tumbling and lying down stays stable in the LCP simulator (no blow-up, energy never rising
by more than 1 mJ in a step, penetration under 2 cm), and the largest stable timestep.
"""
import time

import numpy as np
from scipy.spatial.transform import Rotation

from rotation_control.benchmarks.timing import summarize
from rotation_control.sim.backend_interface import DEFAULT_CONTROL_RATE

NAME = 'sim'
HELP = 'steps/s and real-time factor of the LCP simulator and MuJoCo on the same scenes'
SCENES = ('hold_crouch', 'lying', 'tumble')
STABILITY_STEPS = (1 / 60, 1 / 30, 1 / 20, 1 / 15, 1 / 10, 1 / 8, 1 / 6, 1 / 5, 1 / 4)


def add_arguments(parser):
    """--steps, --scenes, --control-rate, --stability."""
    parser.add_argument('--steps', type=int, default=600, help='timed steps per scene and backend')
    parser.add_argument('--scenes', default=','.join(SCENES),
                        help=f'comma-separated: {", ".join(SCENES)}')
    parser.add_argument('--control-rate', type=float, default=DEFAULT_CONTROL_RATE,
                        help='control rate [Hz]')
    parser.add_argument('--robot', default='humanoid', metavar='NAME|PATH',
                        help='robot: a name (humanoid = RC-1, hc1 = HC-1) or a robot config path')
    parser.add_argument('--stability', action='store_true',
                        help='also scan timesteps for the largest stable one (LCP only)')


def scene_state(robot, scene):
    """Initial (q, v) and a torque policy tau(state) of a benchmark scene."""
    from rotation_control.behaviors.hold import HoldBehavior
    from rotation_control.config_files import load_yaml
    gains = load_yaml('behaviors.yaml')[0]['hold']   # the hold behavior's PD gains
    v = np.zeros(robot.nv)
    if scene == 'hold_crouch':  # PD-held crouch on both feet: 8 foot corners in contact
        hold = HoldBehavior(robot, {**gains, 'pose': 'crouch', 'clearance': 0.0})
        return robot.standing_configuration('crouch'), v, hold.command
    if scene == 'lying':  # on its back, PD on the stand pose: trunk, arms and legs on the ground
        hold = HoldBehavior(robot, {**gains, 'pose': 'stand'})
        quat = Rotation.from_euler('y', -90, degrees=True).as_quat()
        q = robot.configuration(robot.pose('stand'), base_quaternion_xyzw=quat)
        q[2] -= robot.lowest_point(q)[2]
        return q, v, hold.command
    if scene == 'tumble':  # thrown, spinning, zero torque: flight, impacts, rolling
        v[:6] = [0.5, 0.0, 0.0, 1.0, 4.0, 0.5]
        return robot.standing_configuration('crouch', 0.3), v, lambda state: np.zeros(robot.na)
    raise ValueError(f"unknown scene '{scene}'; scenes: {', '.join(SCENES)}")


def time_backend(backend, robot, scene, steps):
    """Run `steps` closed-loop steps of `scene`; time each ``step`` call."""
    q, v, policy = scene_state(robot, scene)
    backend.reset(q, v)
    backend.step(policy(backend.state()))  # warm up (compiled code, caches)
    backend.reset(q, v)
    durations, contacts, iterations = [], [], []
    cpu0 = time.process_time()
    for _ in range(steps):
        tau = policy(backend.state())
        t0 = time.perf_counter()
        backend.step(tau)
        durations.append(time.perf_counter() - t0)
        report = getattr(backend, 'last_report', None)
        if report is not None:
            contacts.append(report.contacts)
            iterations.append(report.iterations)
        else:
            contacts.append(int(backend.contact_forces().touching.sum()))
    cpu = time.process_time() - cpu0  # includes the policy; robust to being preempted
    total = float(np.sum(durations))
    out = {'steps_per_s': steps / total, 'real_time_factor': steps * backend.control_dt / total,
           'real_time_factor_at_median_step': backend.control_dt / float(np.median(durations)),
           'real_time_factor_cpu_time': steps * backend.control_dt / cpu,
           'step': summarize(durations), 'mean_contacts': float(np.mean(contacts))}
    if iterations:
        out['mean_pgs_iterations'] = float(np.mean(iterations))
        out['max_pgs_iterations'] = int(np.max(iterations))
    return out


def stability(robot, steps=STABILITY_STEPS, seconds=3.0):
    """Per timestep: stable or not in each zero-torque scenario; and the largest stable step."""
    from rotation_control.sim.lcp.lcp_backend import LcpBackend
    table, largest = {}, None
    for h in steps:
        row = {}
        for scene in ('falling_over', 'tumble', 'lying'):
            row[scene] = _stable(LcpBackend(robot, control_dt=h), robot, scene, seconds)
        table[f'{1 / h:.1f}_Hz'] = row
        if all(r['stable'] for r in row.values()):
            largest = h
    return {'by_rate': table, 'largest_stable_dt_s': largest}


def _stable(sim, robot, scene, seconds):
    if scene == 'falling_over':
        q, v = robot.standing_configuration('stand'), np.zeros(robot.nv)
        v[3] = 0.3
    else:
        q, v, _ = scene_state(robot, scene)
    sim.reset(q, v)
    energy, rise, depth = sim.mechanical_energy(), 0.0, 0.0
    try:
        for _ in range(int(round(seconds / sim.control_dt))):
            sim.step(np.zeros(robot.na))
            e = sim.mechanical_energy()
            rise, energy = max(rise, e - energy), e
            depth = max(depth, sim.penetration())
    except Exception as exc:  # a blow-up is a result here, not an error
        return {'stable': False, 'error': str(exc)}
    return {'stable': bool(rise < 1e-3 and depth < 0.02), 'max_energy_rise_J': rise,
            'max_penetration_m': depth}


def run(args):
    """Time both backends on each scene; optionally scan timesteps for stability."""
    from rotation_control.model import RobotModel
    from rotation_control.sim.lcp.lcp_backend import LcpBackend
    from rotation_control.sim.mujoco_backend import MujocoBackend
    robot = RobotModel.load(args.robot)
    dt = 1.0 / args.control_rate
    figures = {'control_dt_s': dt}
    for scene in [s.strip() for s in args.scenes.split(',') if s.strip()]:
        lcp = time_backend(LcpBackend(robot, control_dt=dt), robot, scene, args.steps)
        mujoco = time_backend(MujocoBackend(robot, control_dt=dt), robot, scene, args.steps)
        figures[scene] = {'lcp': lcp, 'mujoco': mujoco,
                          'lcp_speedup_over_mujoco': lcp['steps_per_s'] / mujoco['steps_per_s']}
    if args.stability:
        figures['stability'] = stability(robot)
    return figures
