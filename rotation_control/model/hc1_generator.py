# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""HC-1, the human-scale character: its URDF generated from a stature and a body mass.

The body data are in config/hc1_body.yaml, each section with its source:

* segment masses, CM positions and radii of gyration: de Leva (1996), "Adjustments to
  Zatsiorsky-Seluyanov's segment inertia parameters", J Biomech 29(9):1223-1230, Table 4, male;
  the segment lengths are de Leva's too, scaled so that the standing height is `height`;
* ankle height, shoulder height and breadths: Winter (2009), Fig. 4.1, as fractions of stature;
* joint ranges: AAOS (1965) average ranges (Greene & Heckman 1994), shoulder adduction Kapandji;
* torque limits: DeepMimic's humanoid3d (Peng et al. 2018); wrists and speed limits assumed.

Kinematics (all link frames parallel to the world at zero joint angles, the standing posture
with the arms hanging and the palms facing the thighs; REP-103, x forward, y left, z up):
pelvis (root, de Leva's lower trunk, frame at the mid-point of the hip joint centres) ->
lumbar (3 DOF, at the omphalion) -> abdomen (middle trunk) -> thoracic (3 DOF, at the xiphion)
-> thorax (upper trunk) -> neck (3 DOF, at C7) -> head; thorax -> shoulder (3 DOF) -> upper arm
-> elbow -> forearm -> wrist (2 DOF) -> hand; pelvis -> hip (3 DOF) -> thigh -> knee -> shin ->
ankle (2 DOF) -> foot. 33 revolute joints. A multi-DOF joint is a chain of revolute joints; the
links between them sit at the joint centre and carry 0.5 % of the distal segment's mass each
(MuJoCo refuses massless moving bodies), taken from the segment so that every segment's total is
the table's. Sign conventions follow RC-1 (positive knee flexion, negative hip and shoulder
flexion, positive trunk flexion, positive ankle plantarflexion, left-side positive abduction);
the right side's roll and yaw ranges are the left's mirrored.

Collision geometry (stated assumptions, as fractions of the height H): the head a sphere whose
top is the vertex; pelvis, abdomen and thorax boxes (front and back of the trunk); each limb a
pair of spheres at its ends (a capsule's two end caps: against flat ground a capsule's lowest
point is always on one of them), the hands and feet boxes. Every collision is named; the feet's
collisions are named after their links.

Run ``rotation-control generate-hc1 [--height M] [--mass KG] [--out PATH]``; the committed
urdf/hc1.urdf is the output for the defaults (test/test_hc1_model.py checks it is).
"""
import math
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from rotation_control.config_files import load_yaml

DEFAULT_HEIGHT = 1.75   # m
DEFAULT_MASS = 70.0     # kg
BODY_DATA = 'hc1_body.yaml'
LINK_FRACTION = 0.005   # mass of each link inside a multi-DOF joint, fraction of its segment's

Body = dict[str, Any]   # the parsed config/hc1_body.yaml
Shape = tuple[str, Iterable[float], Any, str]   # (kind, xyz, size, collision name)


def body_data(name: str = BODY_DATA) -> Body:
    """The parsed config/hc1_body.yaml."""
    return load_yaml(name)[0]


def _deg(x: float | str) -> float:
    return math.radians(float(x))


def joint_ranges(body: Body) -> dict[str, tuple[float, float]]:
    """Joint name suffix -> (lower, upper) [rad] of the LEFT side (and the midline joints)."""
    r = body['aaos_ranges_deg']
    cerv, tl, sh, el, wr, hip, kn, an = (r[k] for k in (
        'cervical', 'thoracolumbar', 'shoulder', 'elbow', 'wrist', 'hip', 'knee', 'ankle'))
    spine = {'pitch': (-_deg(tl['extension']) / 2, _deg(tl['flexion']) / 2),
             'roll': (-_deg(tl['lateral_bending']) / 2, _deg(tl['lateral_bending']) / 2),
             'yaw': (-_deg(tl['rotation']) / 2, _deg(tl['rotation']) / 2)}
    return {
        **{f'lumbar_{k}': v for k, v in spine.items()},
        **{f'thoracic_{k}': v for k, v in spine.items()},
        'neck_pitch': (-_deg(cerv['extension']), _deg(cerv['flexion'])),
        'neck_roll': (-_deg(cerv['lateral_bending']), _deg(cerv['lateral_bending'])),
        'neck_yaw': (-_deg(cerv['rotation']), _deg(cerv['rotation'])),
        'shoulder_pitch': (-_deg(sh['flexion']), _deg(sh['extension'])),
        'shoulder_roll': (-_deg(sh['adduction']), _deg(sh['abduction'])),
        'shoulder_yaw': (-_deg(sh['internal_rotation']), _deg(sh['external_rotation'])),
        'elbow': (-_deg(el['flexion']), _deg(el['extension'])),
        'wrist_flex': (-_deg(wr['flexion']), _deg(wr['extension'])),
        'wrist_dev': (-_deg(wr['radial_deviation']), _deg(wr['ulnar_deviation'])),
        'hip_pitch': (-_deg(hip['flexion']), _deg(hip['extension'])),
        'hip_roll': (-_deg(hip['adduction']), _deg(hip['abduction'])),
        'hip_yaw': (-_deg(hip['internal_rotation']), _deg(hip['external_rotation'])),
        'knee': (_deg(kn['extension']), _deg(kn['flexion'])),
        'ankle_pitch': (-_deg(an['dorsiflexion']), _deg(an['plantarflexion'])),
        'ankle_roll': (-_deg(an['inversion']), _deg(an['eversion'])),
    }


MIRRORED = ('roll', 'yaw', 'wrist_flex')   # axes x and z: the right side's range is mirrored
TORQUE_GROUP = {'lumbar': 'spine', 'thoracic': 'spine', 'neck': 'neck', 'shoulder': 'shoulder',
                'elbow': 'elbow', 'wrist': 'wrist', 'hip': 'hip', 'knee': 'knee', 'ankle': 'ankle'}
AXES = {'pitch': (0, 1, 0), 'roll': (1, 0, 0), 'yaw': (0, 0, 1), 'elbow': (0, 1, 0),
        'knee': (0, 1, 0), 'flex': (1, 0, 0), 'dev': (0, 1, 0)}


def joint_limit(body: Body, name: str) -> tuple[float, float]:
    """(lower, upper) [rad] of joint `name` (with its ``l_``/``r_`` prefix), as cited."""
    side, base = (name[0], name[2:]) if name[:2] in ('l_', 'r_') else ('', name)
    lower, upper = joint_ranges(body)[base]
    if side == 'r' and any(base.endswith(m) for m in MIRRORED):
        lower, upper = -upper, -lower
    return lower, upper


def joint_effort(body: Body, name: str) -> float:
    """Torque limit [N m] of joint `name` (DeepMimic's humanoid3d, config/hc1_body.yaml)."""
    base = name[2:] if name[:2] in ('l_', 'r_') else name
    return float(body['torque_limits_nm'][TORQUE_GROUP[base.split('_')[0]]])


class _Writer:
    """Accumulates URDF links and joints."""

    def __init__(self, body: Body, height: float, mass: float) -> None:
        self.body, self.H, self.M = body, height, mass
        self.parts: list[str] = []
        self.links: dict[str, str] = {}   # link -> segment name (for the tests' mass check)

    def inertial(self, mass: float, com: Iterable[float], diag: Sequence[float]) -> str:
        ixx, iyy, izz = diag
        return (f'    <inertial>\n      <origin xyz="{_v(com)}" rpy="0 0 0"/>\n'
                f'      <mass value="{mass:.6g}"/>\n'
                f'      <inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" '
                f'izz="{izz:.6g}"/>\n    </inertial>\n')

    def link(self, name: str, segment: str, mass: float, com: Iterable[float],
             diag: Sequence[float], shapes: Sequence[Shape] = (),
             visuals: Sequence[tuple[str, Iterable[float], Any]] = ()) -> None:
        self.links[name] = segment
        text = f'  <link name="{name}">\n' + self.inertial(mass, com, diag)
        for kind, xyz, size, cname in shapes:
            geom = _geometry(kind, size)
            text += (f'    <visual>\n      <origin xyz="{_v(xyz)}" rpy="0 0 0"/>\n'
                     f'      <geometry>{geom}</geometry>\n    </visual>\n'
                     f'    <collision name="{cname}">\n      <origin xyz="{_v(xyz)}" rpy="0 0 0"/>\n'
                     f'      <geometry>{geom}</geometry>\n    </collision>\n')
        for kind, xyz, size in visuals:
            text += (f'    <visual>\n      <origin xyz="{_v(xyz)}" rpy="0 0 0"/>\n'
                     f'      <geometry>{_geometry(kind, size)}</geometry>\n    </visual>\n')
        self.parts.append(text + '  </link>\n')

    def joint(self, name: str, parent: str, child: str, xyz: Iterable[float],
              axis: Iterable[float]) -> None:
        lower, upper = joint_limit(self.body, name)
        self.parts.append(
            f'  <joint name="{name}" type="revolute">\n'
            f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
            f'    <origin xyz="{_v(xyz)}" rpy="0 0 0"/>\n    <axis xyz="{_v(axis)}"/>\n'
            f'    <limit lower="{lower:.6f}" upper="{upper:.6f}" '
            f'effort="{joint_effort(self.body, name):g}" '
            f'velocity="{float(self.body["velocity_limit"]):g}"/>\n'
            f'    <dynamics damping="0" friction="0"/>\n  </joint>\n')

    def chain(self, parent: str, prefix: str, dofs: Sequence[str | None], xyz: Iterable[float],
              child: str, segment: str, segment_mass: float) -> float:
        """Joints `prefix_dof` for each dof in order from `parent` to `child`.

        At `xyz` in the parent; returns the mass the intermediate links took from `segment`.
        """
        link, taken = parent, 0.0
        for i, dof in enumerate(dofs):
            name = f'{prefix}_{dof}' if dof else prefix
            nxt = child if i == len(dofs) - 1 else f'{name}_link'
            self.joint(name, link, nxt, xyz if i == 0 else (0, 0, 0), AXES[dof or prefix.split('_')[-1]])
            if nxt != child:
                m = LINK_FRACTION * segment_mass
                r = 0.02 * self.H
                self.link(nxt, segment, m, (0, 0, 0), [0.4 * m * r * r] * 3)
                taken += m
            link = nxt
        return taken


def _geometry(kind: str, size: Any) -> str:
    if kind == 'sphere':
        return f'<sphere radius="{size:.6g}"/>'
    if kind == 'cylinder':
        return f'<cylinder radius="{size[0]:.6g}" length="{size[1]:.6g}"/>'
    return f'<box size="{_v(2 * np.asarray(size))}"/>'


def _v(x: Iterable[float]) -> str:
    return ' '.join(f'{float(c):.6g}' if abs(float(c)) > 1e-12 else '0' for c in x)


def segment_properties(body: Body, height: float, mass: float
                       ) -> tuple[dict[str, dict[str, Any]], float]:
    """Per de Leva segment.

    Length [m], mass [kg], CM fraction, radii of gyration [m] (sag, trans, long), with lengths
    scaled so that ankle height + shank + thigh + trunk + head = H.
    """
    table = body['de_leva_1996_male']['segments']
    ankle = body['winter_2009_fractions']['ankle_height'] * height
    stack_mm = sum(table[s]['length'] for s in ('shank', 'thigh', 'lower_trunk', 'middle_trunk',
                                                'upper_trunk', 'head'))
    scale = (height - ankle) / (stack_mm / 1000.0)
    out = {}
    for name, s in table.items():
        length = s['length'] / 1000.0 * scale
        out[name] = {'length': length, 'mass': s['mass'] / 100.0 * mass, 'com': s['com'] / 100.0,
                     'radii': np.array([s['r_sag'], s['r_trans'], s['r_long']]) / 100.0 * length}
    return out, ankle


def generate_urdf(height: float = DEFAULT_HEIGHT, mass: float = DEFAULT_MASS,
                  body: Body | None = None) -> str:
    """The URDF text of HC-1 for a standing `height` [m] and body `mass` [kg]."""
    return build(height, mass, body)[0]


def build(height: float = DEFAULT_HEIGHT, mass: float = DEFAULT_MASS,
          body: Body | None = None) -> tuple[str, dict[str, str]]:
    """(URDF text, {link: de Leva segment it belongs to}) of HC-1 (see :func:`generate_urdf`)."""
    body = body_data() if body is None else body
    H = float(height)
    seg, ankle = segment_properties(body, H, float(mass))
    w = _Writer(body, H, float(mass))
    win = body['winter_2009_fractions']
    L = {k: v['length'] for k, v in seg.items()}
    z_knee = ankle + L['shank']
    z_hip = z_knee + L['thigh']                     # pelvis frame (MIDH) height
    y_hip = 0.25 * win['hip_breadth'] * H            # assumption: half-way to the trochanter
    z_sjc = win['shoulder_height'] * H
    y_sjc = (win['biacromial_breadth'] / 2 - 0.023) * H   # assumption: 40 mm medial at 1.75 m

    def inertia(s: str, mass: float, axes: str = 'xyz') -> tuple[float, float, float]:
        """Principal moments of a link of `mass` with segment `s`'s radii of gyration."""
        r = seg[s]['radii']   # sag (x), trans (y), long: along z, or along x for the foot
        sag, trans, lng = (mass * r ** 2)
        return (lng, trans, sag) if axes == 'foot' else (sag, trans, lng)

    # -- trunk: pelvis (root), abdomen, thorax, head ------------------------------------------
    lt, mt, ut, hd = L['lower_trunk'], L['middle_trunk'], L['upper_trunk'], L['head']
    m_abd, m_thx, m_head = seg['middle_trunk']['mass'], seg['upper_trunk']['mass'], seg['head']['mass']
    w.link('pelvis', 'lower_trunk', seg['lower_trunk']['mass'],
           (0, 0, (1 - seg['lower_trunk']['com']) * lt),
           inertia('lower_trunk', seg['lower_trunk']['mass']),
           shapes=[('box', (0, 0, (lt - 0.05 * H) / 2), (0.06 * H, 0.095 * H, (lt + 0.05 * H) / 2),
                    'pelvis')])
    taken = w.chain('pelvis', 'lumbar', ('yaw', 'roll', 'pitch'), (0, 0, lt), 'abdomen',
                    'middle_trunk', m_abd)
    w.link('abdomen', 'middle_trunk', m_abd - taken, (0, 0, (1 - seg['middle_trunk']['com']) * mt),
           inertia('middle_trunk', m_abd - taken),
           shapes=[('box', (0, 0, mt / 2), (0.055 * H, 0.08 * H, mt / 2), 'abdomen')])
    taken = w.chain('abdomen', 'thoracic', ('yaw', 'roll', 'pitch'), (0, 0, mt), 'thorax',
                    'upper_trunk', m_thx)
    w.link('thorax', 'upper_trunk', m_thx - taken, (0, 0, (1 - seg['upper_trunk']['com']) * ut),
           inertia('upper_trunk', m_thx - taken),
           shapes=[('box', (0, 0, ut / 2), (0.065 * H, 0.09 * H, ut / 2), 'thorax')])
    taken = w.chain('thorax', 'neck', ('yaw', 'roll', 'pitch'), (0, 0, ut), 'head', 'head', m_head)
    r_head = 0.06 * H
    w.link('head', 'head', m_head - taken, (0, 0, (1 - seg['head']['com']) * hd),
           inertia('head', m_head - taken),
           shapes=[('sphere', (0, 0, hd - r_head), r_head, 'head')])

    # -- arms ------------------------------------------------------------------------------------
    z_cerv = z_hip + lt + mt + ut
    ua, fa, hand_len = L['upper_arm'], L['forearm'], win['hand_length'] * H
    for side, sign in (('l', 1.0), ('r', -1.0)):
        m_ua, m_fa, m_hand = (seg[s]['mass'] for s in ('upper_arm', 'forearm', 'hand'))
        taken = w.chain('thorax', f'{side}_shoulder', ('pitch', 'roll', 'yaw'),
                        (0, sign * y_sjc, z_sjc - (z_cerv - ut)), f'{side}_upper_arm', 'upper_arm', m_ua)
        r_sh, r_el = 0.03 * H, 0.022 * H
        w.link(f'{side}_upper_arm', 'upper_arm', m_ua - taken,
               (0, 0, -seg['upper_arm']['com'] * ua), inertia('upper_arm', m_ua - taken),
               shapes=[('sphere', (0, 0, 0), r_sh, f'{side}_shoulder'),
                       ('sphere', (0, 0, -ua), r_el, f'{side}_elbow')],
               visuals=[('cylinder', (0, 0, -ua / 2), (r_el, ua))])
        w.chain(f'{side}_upper_arm', f'{side}_elbow', (None,), (0, 0, -ua), f'{side}_forearm',
                'forearm', m_fa)
        r_fa = 0.02 * H
        w.link(f'{side}_forearm', 'forearm', m_fa, (0, 0, -seg['forearm']['com'] * fa),
               inertia('forearm', m_fa),
               shapes=[('sphere', (0, 0, -0.85 * fa), r_fa, f'{side}_forearm')],
               visuals=[('cylinder', (0, 0, -fa / 2), (r_fa, fa))])
        taken = w.chain(f'{side}_forearm', f'{side}_wrist', ('flex', 'dev'), (0, 0, -fa),
                        f'{side}_hand', 'hand', m_hand)
        w.link(f'{side}_hand', 'hand', m_hand - taken,
               (0, 0, -seg['hand']['com'] * L['hand']), inertia('hand', m_hand - taken),
               shapes=[('box', (0, 0, -hand_len / 2), (0.025 * H, 0.012 * H, hand_len / 2),
                        f'{side}_hand')])

    # -- legs ------------------------------------------------------------------------------------
    th, sh, ft = L['thigh'], L['shank'], L['foot']
    for side, sign in (('l', 1.0), ('r', -1.0)):
        m_th, m_sh, m_ft = (seg[s]['mass'] for s in ('thigh', 'shank', 'foot'))
        taken = w.chain('pelvis', f'{side}_hip', ('yaw', 'roll', 'pitch'), (0, sign * y_hip, 0),
                        f'{side}_thigh', 'thigh', m_th)
        r_th, r_kn = 0.04 * H, 0.03 * H
        w.link(f'{side}_thigh', 'thigh', m_th - taken, (0, 0, -seg['thigh']['com'] * th),
               inertia('thigh', m_th - taken),
               shapes=[('sphere', (0, 0, -0.35 * th), r_th, f'{side}_thigh'),
                       ('sphere', (0, 0, -th), r_kn, f'{side}_knee')],
               visuals=[('cylinder', (0, 0, -0.6 * th), (0.8 * r_th, 0.7 * th))])
        w.chain(f'{side}_thigh', f'{side}_knee', (None,), (0, 0, -th), f'{side}_shin', 'shank', m_sh)
        r_sh = 0.022 * H
        w.link(f'{side}_shin', 'shank', m_sh, (0, 0, -seg['shank']['com'] * sh), inertia('shank', m_sh),
               shapes=[('sphere', (0, 0, -0.75 * sh), r_sh, f'{side}_shin')],
               visuals=[('cylinder', (0, 0, -sh / 2), (r_sh, sh))])
        taken = w.chain(f'{side}_shin', f'{side}_ankle', ('pitch', 'roll'), (0, 0, -sh),
                        f'{side}_foot', 'foot', m_ft)
        heel = 0.2 * ft            # assumption: the ankle joint is a fifth of the foot behind
        w.link(f'{side}_foot', 'foot', m_ft - taken,
               (-heel + seg['foot']['com'] * ft, 0, -ankle / 2), inertia('foot', m_ft - taken, 'foot'),
               shapes=[('box', (ft / 2 - heel, 0, -ankle / 2),
                        (ft / 2, win['foot_breadth'] * H / 2, ankle / 2), f'{side}_foot')])

    header = (
        '<?xml version="1.0"?>\n'
        '<!-- HC-1, the human-scale character: GENERATED by rotation_control/model/hc1_generator.py\n'
        f'     for a height of {H:g} m and a mass of {float(mass):g} kg; do not edit.\n'
        '     Segment masses, CM positions and radii of gyration: de Leva (1996) J Biomech\n'
        '     29(9):1223-1230, Table 4 (male). Joint ranges: AAOS (1965) average ranges. Torque\n'
        '     limits: DeepMimic humanoid3d (Peng et al. 2018). Sources and assumptions:\n'
        '     config/hc1_body.yaml and the generator docstring. -->\n'
        '<robot name="hc1">\n')
    return header + ''.join(w.parts) + '</robot>\n', dict(w.links)
