# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Build the MuJoCo model of a robot from its URDF with MjSpec: free base, ground, torque motors.

The URDF is the same file pinocchio loads. MuJoCo's URDF importer fixes the root link to the
world, so the root is given a floating joint (MuJoCo's free joint) before import. Then:
armature and damping per joint from the robot model; one motor per joint with the actuator's
command range (URDF effort, or a Dynamixel's Current Limit) as its control range; contact only
between the robot and the environment (no self-collision, as in
the LCP simulator); every geom gets the robot config's friction coefficient.
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from rotation_control.errors import ModelError

if TYPE_CHECKING:
    from rotation_control.model import RobotModel
    from rotation_control.sim.terrain import Terrain

# mujoco's MjSpec and MjModel (the mujoco package ships no type information)
MjSpec = Any
MjModel = Any

FREE_JOINT = 'root_joint'


def _with_floating_root(urdf_text: str, root_link: str) -> str:
    world = ('<link name="world"/>'
             f'<joint name="{FREE_JOINT}" type="floating"><parent link="world"/>'
             f'<child link="{root_link}"/></joint>')
    # Keep every joint and fixed link as its own body; collision geometry only.
    # Mesh paths are absolute (model/mesh_paths.py): MuJoCo must not strip them to file names.
    mujoco_tag = ('<mujoco><compiler fusestatic="false" discardvisual="true" strippath="false"/>'
                  '</mujoco>')
    text, n = re.subn(r'(<robot\b[^>]*>)', r'\1' + mujoco_tag + world, urdf_text, count=1)
    if n != 1:
        raise ModelError('the URDF has no <robot> element')
    return text


def build_spec(robot: RobotModel, physics_dt: float = 0.002, ground: bool = True,
               terrain: Terrain | None = None) -> MjSpec:
    """Return an ``mujoco.MjSpec`` of `robot` on a ground plane.

    Args:
        robot: a :class:`rotation_control.model.RobotModel`.
        physics_dt: MuJoCo timestep [s].
        ground: add the ground plane z = 0.
        terrain: a :class:`rotation_control.sim.terrain.Terrain` to add instead of the ground.
    """
    text = _unique_collision_names(robot.resolved_urdf_text(robot.urdf_text), robot)
    try:
        spec = mujoco.MjSpec.from_string(_with_floating_root(text, robot.root_link))
    except ValueError as exc:
        raise ModelError(f'{robot.urdf_path}: MuJoCo cannot import the URDF: '
                         f'{_one_line(exc)}') from None
    _name_collision_geoms(spec, robot)
    # URDF visuals were dropped at import; keep our own visual assets (textures) from here on.
    spec.compiler.discardvisual = False
    spec.option.timestep = physics_dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    for joint in spec.joints:
        if joint.name in robot.joint_names:
            i = robot.joint_names.index(joint.name)
            joint.armature = float(robot.armature[i])
            joint.damping = np.array([robot.damping[i], 0.0, 0.0])  # linear viscous term
            # the importer limits a joint's actuator force to the URDF effort; a Dynamixel brakes
            # up to its Current Limit (the envelope itself is applied by the backend)
            limit = float(robot.actuators.command_limit[i])
            joint.actfrclimited = mujoco.mjtLimited.mjLIMITED_TRUE
            joint.actfrcrange = np.array([-limit, limit])
    # the motor's range is the command range; the torque-speed envelope is applied by the backend
    for name, effort in zip(robot.joint_names, robot.actuators.command_limit):
        act = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_motor()
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange = np.array([-effort, effort])
    for geom in spec.geoms:
        geom.contype, geom.conaffinity = 1, 0
        geom.friction = np.array([robot.friction, 0.005, 0.0001])
        geom.rgba = np.array([0.85, 0.55, 0.2, 1.0]) if 'head' not in geom.name else np.array(
            [0.3, 0.3, 0.35, 1.0])
    _add_visuals(spec, robot)
    if terrain is not None:
        from rotation_control.sim.terrain import add_to_mujoco_spec
        add_to_mujoco_spec(spec, terrain, robot.friction)
    elif ground:
        add_ground(spec, robot.friction)
    return spec


def _one_line(exc: BaseException) -> str:
    """An exception's message on one line (MuJoCo's span several)."""
    return ' '.join(str(exc).split())


def _unique_collision_names(urdf_text: str, robot: RobotModel) -> str:
    """The URDF text with each <collision> named as the robot model names it.

    MuJoCo warns on stderr about a repeated name and leaves that geom unnamed.
    """
    root = ET.fromstring(urdf_text)
    for link in root.findall('link'):
        for i, col in enumerate(link.findall('collision')):
            name = robot.collision_names.get((link.get('name'), i))
            if name is not None:
                col.set('name', name)
    return ET.tostring(root, encoding='unicode')


def _name_collision_geoms(spec: MjSpec, robot: RobotModel) -> None:
    """Give each link's geoms the robot model's collision names, in URDF order.

    MuJoCo leaves an unnamed <collision> unnamed and keeps a repeated name, which would not
    compile.
    """
    for body in spec.bodies:
        names = [n for (link, _), n in sorted(robot.collision_names.items()) if link == body.name]
        geoms = list(body.geoms)
        if not names and not geoms:
            continue
        if len(geoms) != len(names):
            raise ModelError(f"{robot.urdf_path}: link '{body.name}' has {len(names)} <collision> "
                             f'elements but MuJoCo imported {len(geoms)} geoms from it')
        for geom, name in zip(geoms, names):
            geom.name = name


def compile_spec(spec: MjSpec, robot: RobotModel) -> MjModel:
    """``spec.compile()``, with a MuJoCo compile error as a ModelError naming the URDF.

    Such errors are a mesh it cannot read or a degenerate inertia.
    """
    try:
        return spec.compile()
    except ValueError as exc:
        raise ModelError(f'{robot.urdf_path}: MuJoCo cannot compile the model: {_one_line(exc)}; '
                         'MuJoCo reads STL, OBJ and MSH meshes (not DAE) and needs every link '
                         'with mass to have a positive-definite inertia') from None


def add_ground(spec: MjSpec, friction: float, name: str = 'ground') -> None:
    """Add the plane z = 0 with a checker texture, colliding with the robot."""
    spec.add_texture(name='sky', type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, width=256, height=256,
                     rgb1=[0.55, 0.7, 0.85], rgb2=[0.1, 0.12, 0.18])
    spec.add_texture(name='grid', type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, width=300, height=300,
                     rgb1=[0.2, 0.3, 0.4], rgb2=[0.3, 0.4, 0.5])
    mat = spec.add_material(name='grid')
    textures = list(mat.textures)
    textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = 'grid'
    mat.textures = textures
    mat.texrepeat = [8, 8]
    spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05],
                            material='grid', contype=0, conaffinity=1,
                            friction=[friction, 0.005, 0.0001])


def _add_visuals(spec: MjSpec, robot: RobotModel) -> None:
    spec.visual.headlight.ambient = [0.4, 0.4, 0.4]
    spec.visual.headlight.diffuse = [0.6, 0.6, 0.6]
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    root = spec.body(robot.root_link)
    root.add_camera(name='track', mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
                    pos=[0.3, -1.2, 0.15], xyaxes=[1, 0.25, 0, -0.03, 0.12, 1])
    spec.worldbody.add_light(pos=[0, 0, 3], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
