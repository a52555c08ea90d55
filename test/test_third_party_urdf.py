# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A third-party URDF works unedited: mesh URIs resolved, every collision shape collides.

The robot here is written the way third-party description packages are: meshes named by
``package://`` URIs and by paths relative to the URDF, collisions unnamed or all named alike,
cylinder and mesh shapes, the URDF in one folder, the package in another, the robot config in a
third. Nothing of it is a sphere or a box named after its link.
"""
import struct
import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest

from rotation_control.errors import ModelError
from rotation_control.model import RobotModel
from rotation_control.model.contact_geometry import support_points
from rotation_control.sim import make_backend
from support.graph import next_domain, ros_env

BODY = (0.30, 0.20, 0.10)    # full extents of the body mesh [m]
FOOT = (0.16, 0.08, 0.03)    # of the foot mesh (relative path)
CYLINDER = (0.03, 0.12)      # radius, length of the shin [m]


def box_triangles(size, centre=(0.0, 0.0, 0.0)):
    """The 12 triangles of a box, shape (12, 3, 3)."""
    h = np.asarray(size) / 2
    c = np.asarray(centre, dtype=float)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h + c
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
             (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    return corners[np.array(faces)]


def write_binary_stl(path, triangles):
    """A binary STL file (MuJoCo reads binary STL only)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, 'wb') as f:
        f.write(b'\0' * 80 + struct.pack('<I', len(triangles)))
        for tri in triangles:
            f.write(struct.pack('<12fH', 0, 0, 0, *tri.reshape(-1), 0))


URDF = """<?xml version="1.0"?>
<robot name="acme">
  <link name="body">
    <inertial><mass value="3.0"/>
      <inertia ixx="0.013" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.033"/></inertial>
    <collision>
      <geometry><mesh filename="package://acme_description/meshes/body.stl"/></geometry></collision>
  </link>
  <link name="shin">
    <inertial><origin xyz="0 0 -0.06"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0005"/></inertial>
    <collision name="collision"><origin xyz="0 0 -0.06"/>
      <geometry><cylinder radius="{r}" length="{l}"/></geometry></collision>
  </link>
  <link name="foot">
    <inertial><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0007"/></inertial>
    <collision name="collision"><geometry><mesh filename="../meshes/foot.stl"/></geometry></collision>
  </link>
  <joint name="knee" type="revolute"><parent link="body"/><child link="shin"/>
    <origin xyz="0 0 -0.05"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="20" velocity="5"/></joint>
  <joint name="ankle" type="revolute"><parent link="shin"/><child link="foot"/>
    <origin xyz="0 0 -0.135"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="20" velocity="5"/></joint>
</robot>
""".replace('{r}', str(CYLINDER[0])).replace('{l}', str(CYLINDER[1]))


@pytest.fixture
def acme(tmp_path):
    """(robot config mapping, config path) of the third-party robot laid out in tmp_path."""
    write_binary_stl(tmp_path / 'pkgs' / 'acme_description' / 'meshes' / 'body.stl',
                     box_triangles(BODY))
    write_binary_stl(tmp_path / 'vendor' / 'meshes' / 'foot.stl',
                     box_triangles(FOOT, centre=(0.02, 0.0, -FOOT[2] / 2)))
    (tmp_path / 'vendor' / 'urdf').mkdir(parents=True)
    (tmp_path / 'vendor' / 'urdf' / 'acme.urdf').write_text(URDF)
    (tmp_path / 'configs').mkdir()
    config = {'urdf': '../vendor/urdf/acme.urdf', 'root_link': 'body', 'friction': 0.8,
              'package_dirs': ['../pkgs'], 'feet': {'only': 'foot'},
              'poses': {'stand': {}}}
    return config, tmp_path / 'configs' / 'acme.yaml'


def write_config(config, path):
    import yaml
    path.write_text(yaml.safe_dump(config))
    return path


def test_meshes_and_relative_paths_resolve(acme, monkeypatch, tmp_path):
    """Relative mesh and URDF paths load from any working directory; every collision is a contact.

    The paths are package:// from package_dirs (relative to the config), a mesh path relative to
    the URDF and a urdf path relative to the config; every collision is a candidate contact, named
    by link and index when unnamed or named alike.
    """
    config, path = acme
    monkeypatch.chdir(tmp_path / 'vendor')    # neither the config's nor the URDF's folder
    robot = RobotModel.from_config(config, path)
    assert robot.contact_names == ('body_0', 'shin_0', 'foot_0')
    assert [c.kind for c in robot.contacts] == ['mesh', 'cylinder', 'mesh']
    assert robot.contact_index('foot') == 2                 # a link names its one geometry
    assert robot.foot_contacts == [2]
    # with every joint at 0 the foot's sole is the lowest point: body 0.05 below the base, knee
    # at -0.05, ankle 0.135 below it, sole FOOT[2] below the ankle
    q = robot.configuration(np.zeros(robot.na))
    assert robot.lowest_point(q)[2] == pytest.approx(-0.05 - 0.135 - FOOT[2], abs=1e-9)
    assert robot.height == pytest.approx(0.05 + 0.05 + 0.135 + FOOT[2], abs=1e-9)


def test_a_missing_package_names_where_it_looked(acme):
    config, path = acme
    config['package_dirs'] = []
    with pytest.raises(ModelError, match="package 'acme_description' was not found.*package_dirs"):
        RobotModel.from_config(config, path)


def test_support_points_of_a_mesh_hull():
    """A box's 8 corners are among the support points of its (dense) vertex cloud.

    Every support point is a vertex and none lies inside.
    """
    rng = np.random.default_rng(0)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-2, 2) for z in (-0.5, 0.5)])
    cloud = np.vstack([corners, rng.uniform([-1, -2, -0.5], [1, 2, 0.5], (500, 3))])
    points = support_points(cloud)
    for c in corners:
        assert np.min(np.linalg.norm(points - c, axis=1)) < 1e-12
    assert len(points) <= 26


@pytest.mark.parametrize('sim', ['mujoco', 'lcp'])
@pytest.mark.parametrize('listed', [None, ['foot']])
def test_lying_down_it_rests_on_every_shape(acme, sim, listed):
    """Laid on its side and dropped with zero torques, it comes to rest on its body mesh and shin.

    Laid on its side (base rolled 90 degrees) a little above the ground, it comes to rest on its
    body mesh and its shin cylinder in both simulators, at the heights the geometry gives, also
    when the config lists only the foot as a contact (the others collide all the same: no falling
    through the floor).
    """
    config, path = acme
    if listed is not None:
        config['contacts'] = listed
    robot = RobotModel.from_config(config, path)
    backend = make_backend(sim, robot, control_dt=1 / 60)
    rot = pin.utils.rpyToMatrix(np.pi / 2, 0.0, 0.0)
    q = robot.configuration(np.zeros(robot.na), base_quaternion_xyzw=pin.Quaternion(rot).coeffs())
    q[2] += 0.01 - robot.lowest_point(q)[2]
    backend.reset(q)
    for _ in range(90):
        backend.step(np.zeros(robot.na))
    state = backend.state()
    # body mesh: BODY[1] / 2 below the base when lying on its side; the cylinder the same plane
    # within its radius (shin axis at y = 0 of the body, radius 0.03 < 0.1)
    assert state.q[2] == pytest.approx(BODY[1] / 2, abs=0.004)
    assert robot.lowest_point(state.q)[2] > -0.004
    forces = backend.contact_forces().forces
    weight = robot.mass * 9.81
    assert forces[:, 2].sum() == pytest.approx(weight, rel=0.05)
    assert forces[robot.contact_index('body_0'), 2] > 0.5 * weight
    backend.close()


def test_a_mesh_mujoco_cannot_read_is_a_one_paragraph_error(acme, tmp_path):
    """An ASCII STL's MuJoCo compile error becomes the CLI's one-paragraph error, exit 2.

    Assimp, pinocchio's loader, reads it; MuJoCo reads binary STL only. The error comes before
    any work.
    """
    config, path = acme
    stl = tmp_path / 'pkgs' / 'acme_description' / 'meshes' / 'body.stl'
    lines = ['solid body']
    for tri in box_triangles(BODY):
        lines += ['facet normal 0 0 0', 'outer loop', *[f'vertex {x} {y} {z}' for x, y, z in tri],
                  'endloop', 'endfacet']
    stl.write_text('\n'.join(lines + ['endsolid body']) + '\n')
    RobotModel.from_config(config, path)     # pinocchio reads it
    write_config(config, path)
    done = subprocess.run([sys.executable, '-m', 'rotation_control.cli', 'run', 'stand',
                           '--robot', str(path), '--sim', 'mujoco', '--duration', '1'],
                          capture_output=True, text=True, timeout=180, env=ros_env(next_domain()),
                          cwd=tmp_path)
    assert done.returncode == 2, done.stderr
    assert 'Traceback' not in done.stderr
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1
    assert 'MuJoCo cannot compile' in lines[0] and 'body.stl' in lines[0]
