# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The perturbation spec (issue 17).

Parsing and one-paragraph refusals, seeds, and the same perturbation applied by both simulators
(real MuJoCo and our LCP simulator), cross-checked against each other and against pinocchio.
"""
import json
import subprocess
import sys

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from rotation_control.indices import centroidal_state
from rotation_control.model import RobotModel
from rotation_control.sim.perturbation import Perturbation, PerturbedBackend
from rotation_control.sim.perturbation_spec import PerturbationError, PerturbationSpec
from rotation_control.sim.terrain import random_heightfield

SIMS = ('mujoco', 'lcp')
FULL = ('{joint_offsets: {amplitude: 0.02, seed: 1}, velocity_noise: {amplitude: 0.05}, '
        'pushes: {count: 2, impulse: [0.2, 0.4], time: [1, 15], seed: 7}, '
        'terrain: {heightfield: {amplitude: 0.005, wavelength: 0.2, seed: 3}}, '
        'friction: {range: [0.6, 1.4]}, mass_scale: {amplitude: 0.1, seed: 4}}')


# -- the spec -------------------------------------------------------------------------------------
@pytest.mark.parametrize('text, names', [
    ('{wind: 3}', ['wind', 'joint_offsets', 'mass_scale']),
    ('{joint_offsets: {amplitude: -0.1}}', ['joint_offsets.amplitude', '>= 0']),
    ('{velocity_noise: {amplitude: .nan}}', ['velocity_noise.amplitude', 'finite']),
    ('{velocity_noise: {amplitude: 0.1, seeds: 2}}', ['seeds', 'amplitude, seed']),
    ('{friction: -0.5}', ['friction', '> 0', 'range']),
    ('{friction: {range: [1.4, 0.6]}}', ['friction.range', 'low > high']),
    ('{mass_scale: {amplitude: 1.0}}', ['mass_scale.amplitude', '< 1']),
    ('{pushes: [{time: 1.0, impulse: [0, 1]}]}', ['pushes[0].impulse', '3 numbers']),
    ('{pushes: [{time: -1.0, impulse: [0, 1, 0]}]}', ['pushes[0].time', '>= 0']),
    ('{pushes: {count: 2, impulse: 0.3}}', ["missing key 'time'", 'count', 'seed']),
    ('{pushes: {count: 1.5, impulse: 0.3, time: 1}}', ['pushes.count', 'integer']),
    ('{terrain: {heightfield: {amplitude: 0.005}}}', ["missing key 'wavelength'"]),
    ('{terrain: {heightfield: {amplitude: 0.01, wavelength: 0.2}, slope: {angle: 0.1}}}',
     ['slope', 'heightfield']),
    ('{terrain: {lava: 1}}', ['lava', 'heightfield, boxes, slope']),
    ('{terrain: {boxes: [{center: [0, 0, 0], half_extents: [0.1, 0, 0.1]}]}}',
     ['half_extents', '> 0']),
    ('[1, 2]', ['must be a mapping', 'joint_offsets']),
    ('{friction: [0.8', ['not valid YAML']),
    ('no_such_spec.yaml', ['no such file', 'inline YAML']),
])
def test_a_bad_spec_is_refused_naming_the_key_and_the_choices(text, names):
    with pytest.raises(PerturbationError) as info:
        PerturbationSpec.parse(text)
    message = str(info.value)
    for name in names:
        assert name in message, message


@pytest.mark.parametrize('text, names', [
    ('{joint_offsets: {no_such_joint: 0.1}}', ["'no_such_joint'", 'l_knee']),
    ('{pushes: [{time: 1.0, link: no_such_link, impulse: [0, 0.3, 0]}]}',
     ["'no_such_link'", 'base_link']),
])
def test_joints_and_links_are_checked_against_the_robot(robot, text, names):
    with pytest.raises(PerturbationError) as info:
        Perturbation.realize(text, robot)
    for name in names:
        assert name in str(info.value)


def test_a_file_and_inline_yaml_give_the_same_spec(tmp_path):
    path = tmp_path / 'spec.yaml'
    path.write_text('joint_offsets:\n  amplitude: 0.02\n  seed: 1\nfriction: 0.8\n')
    assert PerturbationSpec.parse(str(path)).data == PerturbationSpec.parse(
        '{joint_offsets: {amplitude: 0.02, seed: 1}, friction: 0.8}').data
    assert not PerturbationSpec.parse('') and not PerturbationSpec.parse(None)


def test_each_trial_reseeds_every_random_entry():
    spec = PerturbationSpec.parse(FULL)
    assert spec.random_entries() == ['joint_offsets', 'velocity_noise', 'pushes',
                                     'terrain.heightfield', 'friction', 'mass_scale']
    for trial in (0, 3):
        seeds = spec.for_trial(trial, base_seed=10).seeds()
        # given seeds (1, 7, 3, 4) plus the trial; the others from the base seed
        assert seeds == {'joint_offsets': 1 + trial, 'velocity_noise': 10 + trial,
                         'pushes': 7 + trial, 'terrain.heightfield': 3 + trial,
                         'friction': 10 + trial, 'mass_scale': 4 + trial}
    # the resolved spec (seeds filled) is itself a valid spec that draws the same values
    resolved = spec.for_trial(2, 10)
    assert PerturbationSpec.parse(resolved.to_yaml()).data == resolved.data


def test_draws_repeat_per_seed_and_entries_are_independent(robot):
    a = Perturbation.realize(FULL, robot, seed=5)
    b = Perturbation.realize(FULL, robot, seed=5)
    c = Perturbation.realize(PerturbationSpec.parse(FULL).for_trial(1, 5), robot)
    assert a.meta(robot) == b.meta(robot)
    assert not np.allclose(a.joint_offsets, c.joint_offsets)
    assert a.friction_scale != c.friction_scale
    assert np.all(np.abs(a.joint_offsets) <= 0.02) and np.all(np.abs(a.velocity_noise) <= 0.05)
    assert 0.6 <= a.friction_scale <= 1.4
    assert all(0.9 <= f <= 1.1 for f in a.link_mass_scale.values())
    # two entries with the same seed draw from different streams: not proportional
    same = Perturbation.realize('{joint_offsets: {amplitude: 1, seed: 3}, '
                                'velocity_noise: {amplitude: 1, seed: 3}}', robot)
    assert abs(np.corrcoef(same.joint_offsets, same.velocity_noise)[0, 1]) < 0.9
    for push in a.pushes:   # random form: horizontal, magnitude and time within their ranges
        assert push.impulse[2] == 0 and 0.2 <= np.linalg.norm(push.impulse) <= 0.4
        assert 1 <= push.time <= 15 and push.link == robot.root_link


# -- applied in both simulators ------------------------------------------------------------------
def _airborne(robot, height=1.0):
    q = robot.standing_configuration()
    q[2] += height
    return q


@pytest.mark.parametrize('sim', SIMS)
def test_a_push_changes_the_momentum_by_its_impulse_in_its_control_period(robot, sim):
    """A push changes the flight's horizontal linear momentum by its impulse.

    In flight (no contact) with zero torques the horizontal linear momentum is constant
    except in the period containing the push's time, where it jumps by the impulse (to 1e-4 N s
    in MuJoCo, whose implicit joint damping does not conserve momentum exactly once the push
    sets the joints moving; to 1e-9 in our simulator, which restores it in flight).
    """
    impulse = np.array([0.3, -0.2, 0.0])
    h = 1 / 60
    spec = {'pushes': [{'time': 5.5 * h, 'link': 'torso', 'impulse': impulse.tolist()}]}
    backend = Perturbation.realize(spec, robot).make_backend(sim, robot, control_dt=h)
    assert isinstance(backend, PerturbedBackend)
    backend.reset(_airborne(robot))
    momentum = []
    for _ in range(9):
        s = backend.state()
        momentum.append(centroidal_state(robot, s.q, s.v).linear_momentum)
        backend.step(np.zeros(robot.na))
    jumps = np.diff(np.array(momentum)[:, :2], axis=0)
    tolerance = 1e-4 if sim == 'mujoco' else 1e-9
    assert np.allclose(jumps[5], impulse[:2], atol=tolerance), jumps
    assert np.allclose(np.delete(jumps, 5, axis=0), 0.0, atol=tolerance / 10), jumps


@pytest.mark.parametrize('sim', SIMS)
def test_initial_offsets_noise_and_seating_on_the_heightfield(robot, sim):
    from rotation_control.behaviors import make_behavior
    from rotation_control.sim.perturbation import _contact_points
    p = Perturbation.realize(FULL, robot, seed=2)
    backend = p.make_backend(sim, robot)
    q0, v0 = make_behavior('forward_roll', robot).initial_state()
    backend.reset(q0, v0)
    s = backend.state()
    expected = np.clip(q0[7:] + p.joint_offsets, robot.lower, robot.upper)
    assert np.allclose(s.q[7:], expected, atol=1e-12)
    assert np.allclose(s.v[6:], v0[6:] + p.velocity_noise, atol=1e-12)
    # the lowest contact point keeps its clearance (0 for the roll) above the uneven ground
    points = _contact_points(robot, s.q)
    ground = np.array([p.terrain.surface_height(x, y) for x, y in points[:, :2]])
    assert abs((points[:, 2] - ground).min()) < 1e-9
    assert abs(s.q[2] - q0[2]) < 2 * 0.005 + 0.02   # moved by the terrain and the offsets only


def test_both_simulators_see_the_same_heightfield(robot):
    """MuJoCo's height field against our bilinear surface.

    MuJoCo's is placed at its lowest point, elevations >= 0. Rays cast down in MuJoCo hit the same
    heights at the grid's nodes, and the heights span +-amplitude about z = 0.
    """
    terrain = random_heightfield(0.005, 0.2, seed=3, half_size=(0.5, 0.4))
    field_ = terrain.items[1]
    assert abs(np.abs(field_.heights).max() - 0.005) < 1e-12 and field_.heights.min() < -0.004
    from rotation_control.sim.mujoco_backend import MujocoBackend
    from rotation_control.sim.mujoco_scene import build_spec
    backend = MujocoBackend(robot, spec=build_spec(robot, terrain=terrain))
    backend.reset(_airborne(robot, 2.0))
    rng = np.random.default_rng(0)
    ny, nx = field_.heights.shape
    geomid = np.array([-1], dtype=np.int32)
    for _ in range(30):
        i, j = rng.integers(1, ny - 1), rng.integers(1, nx - 1)
        x, y = field_.center - field_.half_size + field_.spacing * [j, i]
        dist = mujoco.mj_ray(backend.model, backend.data, np.array([x, y, 0.5]),
                             np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid)
        assert abs((0.5 - dist) - field_.heights[i, j]) < 1e-6
        assert abs(terrain.surface_height(x, y) - field_.heights[i, j]) < 1e-12


@pytest.mark.parametrize('sim', SIMS)
def test_friction_scales_the_plants_coefficient_only(robot, sim):
    p = Perturbation.realize({'friction': 0.6}, robot)
    backend = p.make_backend(sim, robot)
    if sim == 'mujoco':
        assert np.allclose(backend.model.geom_friction[:, 0], 0.6 * robot.friction)
    else:
        assert backend.friction == pytest.approx(0.6 * robot.friction)
    assert robot.friction == 0.8   # the controller's model is nominal


def test_masses_and_inertias_scale_alike_in_both_plants_and_not_in_the_controller(
        tiny_robot_files):
    """A robot unlike the humanoid.

    Each link's mass and inertia tensor times its factor in the LCP plant (pinocchio) and in
    MuJoCo, whose total mass and CM agree; the nominal model keeps its masses.
    """
    _, config = tiny_robot_files
    config['poses']['stand'] = {}   # LcpBackend starts from a pose named stand
    robot = RobotModel.from_config(config)
    p = Perturbation.realize({'mass_scale': {'amplitude': 0.3, 'seed': 1}}, robot)
    factors = p.link_mass_scale
    assert set(factors) == {'trunk', 'leg'} and len(set(factors.values())) == 2
    plant = p.plant_robot(robot)
    assert robot.mass == pytest.approx(2.5)
    assert plant.mass == pytest.approx(2.0 * factors['trunk'] + 0.5 * factors['leg'])
    for name, link_mass in (('trunk', 2.0), ('leg', 0.5)):
        inertia = robot.model.inertias[robot.model.getJointId('hinge') if name == 'leg' else 1]
        scaled = plant.model.inertias[plant.model.getJointId('hinge') if name == 'leg' else 1]
        assert scaled.mass == pytest.approx(link_mass * factors[name])
        assert np.allclose(scaled.inertia, inertia.inertia * factors[name])
        assert np.allclose(scaled.lever, inertia.lever)
    mj = p.make_backend('mujoco', robot)
    assert mj.model.body_mass.sum() == pytest.approx(plant.mass)
    q = robot.configuration(np.array([0.4]), base_position=(0.1, 0.2, 1.0))
    mj.reset(q)
    root = mj.model.body('trunk').id
    assert np.allclose(mj.data.subtree_com[root], pin.centerOfMass(plant.model, plant.data, q),
                       atol=1e-9)
    lcp = p.make_backend('lcp', robot)
    assert lcp.inner.robot.mass == pytest.approx(plant.mass)


def test_an_empty_spec_leaves_the_plain_backend(robot):
    from rotation_control.sim.mujoco_backend import MujocoBackend
    backend = Perturbation.realize('', robot).make_backend('mujoco', robot)
    assert type(backend) is MujocoBackend


# -- the run command ----------------------------------------------------------------------------
def _cli(*args, **kwargs):
    return subprocess.run([sys.executable, '-m', 'rotation_control.cli', *args],
                          capture_output=True, text=True, timeout=300, **kwargs)


def test_run_records_the_resolved_spec_and_its_draws(tmp_path, robot):
    from rotation_control.runlog import load_run
    log_path = tmp_path / 'run.npz'
    spec = '{joint_offsets: {amplitude: 0.02}, pushes: {count: 1, impulse: 0.3, time: [0, 0.1]}}'
    done = _cli('run', 'hold', '--duration', '0.2', '--seed', '4', '--log', str(log_path),
                '--perturb', spec)
    assert done.returncode == 0, done.stderr
    log = load_run(log_path)
    meta = log['meta']['perturbation']
    assert meta['spec'] == {'joint_offsets': {'amplitude': 0.02, 'seed': 4},
                            'pushes': {'count': 1, 'impulse': 0.3, 'time': [0.0, 0.1],
                                       'seed': 4}}
    drawn = Perturbation.realize(meta['spec'], robot)
    assert meta == drawn.meta(robot)
    assert np.allclose(log['q'][0, 7:] - np.clip(
        robot.pose('crouch') + drawn.joint_offsets, robot.lower, robot.upper), 0, atol=1e-12)


@pytest.mark.parametrize('spec, names', [
    ('{joint_offsets: {amplitude: -1}}', ['joint_offsets.amplitude']),
    ('{pushes: [{time: 1, link: nowhere, impulse: [0, 1, 0]}]}', ["'nowhere'", 'links:']),
])
def test_run_refuses_a_bad_spec_before_it_starts(tmp_path, spec, names):
    log_path = tmp_path / 'run.npz'
    done = _cli('run', 'hold', '--duration', '0.2', '--log', str(log_path), '--perturb', spec)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1, done.stderr
    for name in names:
        assert name in done.stderr
    assert not log_path.exists()


# -- the graph ------------------------------------------------------------------------------------
def test_graph_passes_the_spec_as_text_and_refuses_a_bad_one():
    from rotation_control.errors import ConfigError
    from rotation_control.launch_graph import Graph
    graph = Graph.load('sim_roll')
    spec = '{friction: 0.7, joint_offsets: {waist_pitch: 0.05}}'
    (hardware,) = [s for s in graph.resolve({'perturb': spec})
                   if 'hardware_interface' in s.nodes]
    assert hardware.parameters['hardware_interface']['perturb'] == spec
    with pytest.raises(ConfigError, match='no_such_joint'):
        graph.resolve({'perturb': '{joint_offsets: {no_such_joint: 0.1}}'})
    done = _cli('launch', 'sim_roll', 'perturb:={mass_scale: {amplitude: 2}}')
    assert done.returncode == 2 and 'mass_scale.amplitude' in done.stderr, done.stderr


def test_hardware_plant_is_perturbed(robot):
    """The graph's simulated plant (nodes/plants.py) gets the same perturbed backend."""
    from rotation_control.nodes.plants import make_plant
    plant = make_plant(robot, 'lcp', 1 / 60, perturb='{joint_offsets: {waist_pitch: 0.05}}')
    q = robot.standing_configuration()
    plant.reset(q, np.zeros(robot.nv))
    reading = plant.reading()
    k = robot.joint_index('waist_pitch')
    assert reading.q[k] == pytest.approx(q[7 + k] + 0.05)
    assert json.dumps(plant.backend.perturbation.meta(robot))


# -- the forward roll's checks (roll_checks), on a log whose figures are known ---------------------
def _synthetic_roll(robot, omega, dt=1 / 60):
    """A log of a body turning about y at `omega` [rad/s] per tick, on its feet at the start."""
    n = len(omega)
    t = np.arange(n) * dt
    phi = np.zeros((n, 3))
    phi[1:, 1] = np.cumsum(omega[:-1]) * dt
    forces = np.zeros((n, len(robot.contacts), 3))
    feet = [robot.contact_index(link) for link in robot.feet.values()]
    weight = robot.mass * 9.81
    # on the feet for 0.5 s, then 0.5 s off, and again: a push-off every second
    on = (t % 1.0) < 0.5
    forces[on, feet[0], 2] = forces[on, feet[1], 2] = weight / 2
    back = robot.contact_index('back_upper')
    forces[(t % 1.0) > 0.7, back, 2] = 5.0
    q = np.tile(robot.standing_configuration(), (n, 1))
    return {'t': t, 'phi': phi, 'omega': np.column_stack([0 * omega, omega, 0 * omega]),
            'omega_target': np.tile([0.0, 2 * np.pi, 0.0], (n, 1)), 'contact_forces': forces,
            'q': q, 'tau': np.zeros((n, robot.na)), 'qp_ok': np.ones(n)}


def test_roll_checks_find_stalls_and_tumbles(robot):
    from rotation_control.roll_metrics import roll_checks
    n = 6 * 60
    even = np.full(n, 2 * np.pi)   # one revolution per second, one cycle per second
    checks = roll_checks(_synthetic_roll(robot, even), robot, n_cycles=4,
                         back_contacts=['back_upper'])
    assert all(c['passed'] for c in checks.values()), checks
    assert checks['cycles']['value'] >= 4 and checks['cycle_advance']['value'] < 1e-6
    assert checks['tumble']['value'] == pytest.approx(1.0)
    stalled = even.copy()
    stalled[150:150 + 24] = 0.1   # 0.4 s below a quarter of the target, after the first push-off
    stalled[200:210] = 3.0 * 2 * np.pi   # and a tumble at 3 x the target
    checks = roll_checks(_synthetic_roll(robot, stalled), robot, n_cycles=4,
                         back_contacts=['back_upper'])
    assert not checks['stall_s']['passed'] and checks['stall_s']['value'] == pytest.approx(0.4)
    assert not checks['tumble']['passed'] and checks['tumble']['value'] == pytest.approx(3.0)
    no_back = _synthetic_roll(robot, even)
    no_back['contact_forces'][:, robot.contact_index('back_upper')] = 0.0
    checks = roll_checks(no_back, robot, n_cycles=4, back_contacts=['back_upper'])
    assert not checks['back_contact']['passed'] and checks['back_contact']['value'] >= 4


def test_the_servo_bus_refuses_a_perturbation(robot):
    from rotation_control.errors import ConfigError
    from rotation_control.nodes.plants import make_plant
    with pytest.raises(ConfigError, match='simulated plant'):
        make_plant(robot, 'dynamixel', 1 / 60, perturb='{friction: 0.8}')
