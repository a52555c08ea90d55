# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The ROS 2 messages of an in-process run, tick by tick, as the node graph names them.

`rotation-control run --mcap/--view` turns each tick of the run log into the messages a ROS 2
user expects (dicts of the messages' fields, for :class:`McapRecorder` or the live view):

| topic | type | when |
|---|---|---|
| ``/robot_description`` | std_msgs/String (latched) | once: the URDF |
| ``/behavior/phase`` | std_msgs/String (latched, JSON) | once: the behavior (as the graph's) |
| ``/tf_static`` | tf2_msgs/TFMessage (latched) | once: the URDF's fixed joints |
| ``/tf`` | tf2_msgs/TFMessage | every tick: odom -> root link, then each moving joint's links |
| ``/clock`` | rosgraph_msgs/Clock | every tick |
| ``/joint_states`` | sensor_msgs/JointState | every tick: q [rad], v [rad/s], applied tau [N m] |
| ``/odom`` | nav_msgs/Odometry | every tick: base pose in odom, twist in the base frame |
| ``/rotation_indices/{excursion,angular_momentum,angular_velocity,linear_momentum}``, ``/rotation_indices/com`` | geometry_msgs/Vector3Stamped, PointStamped | every tick: phi [rad], H [kg m^2/s], omega [rad/s], L [kg m/s], CM [m] |
| ``/rotation_targets/{excursion,angular_momentum,angular_velocity,com_velocity}`` | geometry_msgs/Vector3Stamped | every tick of a QP behavior |
| ``/contact_forces/<geometry>`` | geometry_msgs/WrenchStamped | each tick the geometry touches |
| ``/contact_markers`` | visualization_msgs/MarkerArray | every tick: one arrow per touching geometry |
| ``/active_contacts`` | std_msgs/String (JSON) | every tick of a QP behavior |
| ``/contact_supervisor/decisions`` | diagnostic_msgs/DiagnosticStatus | every tick of a QP behavior: kept, dropped, not offered, why (:func:`decisions_status`) |
| ``/wbc_controller/qp_status`` | diagnostic_msgs/DiagnosticStatus | every tick of a QP behavior |
| ``/diagnostics`` | diagnostic_msgs/DiagnosticArray | once per simulated second, and at the end |

Frames follow REP-105: ``odom`` is the world (z up), the base is the URDF's root link. A contact
wrench is in ``odom``: the simulator's world force f [N] on the geometry, acting at its lowest
point p, and the moment p x f about the odom origin [N m]. An arrow's length is the force over
the robot's weight times the robot's span in its first pose (so it scales with the robot).
"""  # noqa: E501 (a Markdown table: its rows cannot wrap)
import json
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

from rotation_control.model.link_transforms import LinkTransforms
from rotation_control.recording.topic_table import RUN_TOPICS, TOPICS, WRENCH_TYPE

INDICES = {'excursion': 'phi', 'angular_momentum': 'H', 'angular_velocity': 'omega',
           'linear_momentum': 'L'}
TARGETS = {'excursion': 'phi_target', 'angular_momentum': 'H_target',
           'angular_velocity': 'omega_target', 'com_velocity': 'com_velocity_target'}
OK, WARN, ERROR = 0, 1, 2   # diagnostic_msgs/DiagnosticStatus levels (bytes)


def stamp(t_ns):
    """builtin_interfaces/Time of `t_ns` [ns]."""
    return {'sec': int(t_ns // 1_000_000_000), 'nanosec': int(t_ns % 1_000_000_000)}


def header(t_ns, frame_id=''):
    """std_msgs/Header."""
    return {'stamp': stamp(t_ns), 'frame_id': frame_id}


def vector(x):
    """geometry_msgs/Vector3 (or Point) of a 3-vector."""
    return {'x': float(x[0]), 'y': float(x[1]), 'z': float(x[2])}


def quaternion(xyzw):
    """geometry_msgs/Quaternion of (x, y, z, w)."""
    return {'x': float(xyzw[0]), 'y': float(xyzw[1]), 'z': float(xyzw[2]), 'w': float(xyzw[3])}


def transform(t_ns, parent, child, translation, xyzw):
    """geometry_msgs/TransformStamped."""
    return {'header': header(t_ns, parent), 'child_frame_id': child,
            'transform': {'translation': vector(translation), 'rotation': quaternion(xyzw)}}


def fixed_joint_pairs(urdf_text):
    """(parent, child) links of the URDF's fixed joints (robot_state_publisher's /tf_static)."""
    root = ET.fromstring(urdf_text)
    return {(j.find('parent').get('link'), j.find('child').get('link'))
            for j in root.iter('joint') if j.get('type') == 'fixed'}


class RunTopics:
    """Messages of one run's ticks.

    Args:
        robot: the robot model.
        odom_frame: world frame id (REP-105).
        base_frame: frame of the floating base; default the URDF's root link, so the links of
            ``/robot_description`` hang off it.
        publish_tf: put ``/tf`` and ``/tf_static`` in the output (off when another
            robot_state_publisher provides them).
        publish_description: put ``/robot_description`` in the output.
    """

    def __init__(self, robot, odom_frame='odom', base_frame=None, publish_tf=True,
                 publish_description=True):
        self.robot = robot
        self.odom, self.base = odom_frame, base_frame or robot.root_link
        self.publish_tf, self.publish_description = publish_tf, publish_description
        self.links = LinkTransforms(robot)
        self.fixed = fixed_joint_pairs(robot.urdf_text)
        self.data = robot.model.createData()
        self._arrow_scale = None
        self._next_diagnostics = 0.0
        self._qp_failures = 0
        self._ticks = 0

    def contact_topic(self, name):
        """``/contact_forces/<geometry>`` (the name made a valid ROS topic token)."""
        token = ''.join(c if c.isalnum() or c == '_' else '_' for c in name)
        return f'/contact_forces/{token}'

    def topics(self):
        """{topic: (type, QoS role)} of everything this may publish."""
        out = {topic: TOPICS[topic] for topic in RUN_TOPICS}
        if not self.publish_tf:
            del out['/tf'], out['/tf_static']
        if not self.publish_description:
            del out['/robot_description']
        for name in self.robot.contact_names:
            out[self.contact_topic(name)] = (WRENCH_TYPE, 'state')
        return out

    def start(self, t_ns, behavior=None):
        """[(topic, message)] published once at the start.

        Description, static transforms, the behavior's name.
        """
        out = [('/behavior/phase', {'data': json.dumps(
            {'behavior': behavior, 'phase': behavior, 'targets': {}})})]
        if self.publish_description:
            out.append(('/robot_description', {'data': self.robot.urdf_text}))
        if self.publish_tf:
            q0 = pin.neutral(self.robot.model)
            static = [transform(t_ns, p, c, xyz, xyzw) for p, c, xyz, xyzw in self.links(q0)
                      if (p, c) in self.fixed]
            out.append(('/tf_static', {'transforms': static}))
        return out

    def tick(self, t, values, behavior_output=None, decisions=None):
        """[(topic, message)] of one tick.

        Args:
            t: the tick's time [s].
            values: the tick's run-log entries (``q``, ``v``, ``tau``, ``contact_forces``,
                ``com``, ``L``, ``H``, ``omega``, ``phi``, and a QP behavior's
                ``contact_active``, ``qp_ok``, ``gamma`` and targets).
            behavior_output: the controller's last output (``ControllerOutput``), if any, for
                the QP status's details.
            decisions: the supervisor's decisions of the tick
                (:class:`rotation_control.control.supervisor_decisions.Decisions`), if any.
        """
        t_ns = int(round(float(t) * 1e9))
        q, v = np.asarray(values['q'], float), np.asarray(values['v'], float)
        robot = self.robot
        out = [('/clock', {'clock': stamp(t_ns)}),
               ('/joint_states', {'header': header(t_ns), 'name': list(robot.joint_names),
                                  'position': q[7:].tolist(), 'velocity': v[6:].tolist(),
                                  'effort': np.asarray(values['tau'], float).tolist()})]
        if self.publish_tf:
            tfs = [transform(t_ns, self.odom, self.base, q[:3], q[3:7])]
            tfs += [transform(t_ns, p, c, xyz, xyzw) for p, c, xyz, xyzw in self.links(q)
                    if (p, c) not in self.fixed]
            out.append(('/tf', {'transforms': tfs}))
        out.append(('/odom', {
            'header': header(t_ns, self.odom), 'child_frame_id': self.base,
            'pose': {'pose': {'position': vector(q[:3]), 'orientation': quaternion(q[3:7])}},
            'twist': {'twist': {'linear': vector(v[:3]), 'angular': vector(v[3:6])}}}))
        for key, field in INDICES.items():
            out.append((f'/rotation_indices/{key}',
                        {'header': header(t_ns, self.odom), 'vector': vector(values[field])}))
        out.append(('/rotation_indices/com',
                    {'header': header(t_ns, self.odom), 'point': vector(values['com'])}))
        if all(field in values for field in TARGETS.values()):
            out += target_messages(t_ns, self.odom, values)
        out += self.contacts(t_ns, q, values['contact_forces'], values.get('contact_active'))
        out += self._controller(t_ns, values, behavior_output, decisions)
        return out

    # -- contacts --------------------------------------------------------------------------------
    def _contact_points(self, q):
        pin.forwardKinematics(self.robot.model, self.data, q)
        return np.array([c.lowest_point(self.data.oMi[c.joint_id]) for c in self.robot.contacts])

    def contacts(self, t_ns, q, forces, active=None):
        """[(topic, message)]: a WrenchStamped per touching geometry and the arrows.

        Args:
            t_ns: stamp [ns].
            q: configuration (pinocchio order), shape (nq,).
            forces: world force on each candidate geometry [N], shape (K, 3), zero if apart.
            active: 1 for the geometries the controller used (drawn red), shape (K,), or None.
        """
        forces = np.asarray(forces, float)
        points = self._contact_points(q)
        if self._arrow_scale is None:   # the robot's span per body weight [m/N]
            span = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
            weight = self.robot.mass * float(np.linalg.norm(self.robot.gravity))
            self._arrow_scale = span / weight
            self._span = span
        markers = [{'header': header(t_ns, self.odom), 'ns': 'contact_forces', 'id': 0,
                    'action': 3}]   # DELETEALL, then this tick's arrows
        out = []
        for k, name in enumerate(self.robot.contact_names):
            f = forces[k]
            if not np.any(f != 0.0):
                continue
            p = points[k]
            out.append((self.contact_topic(name), {
                'header': header(t_ns, self.odom),
                'wrench': {'force': vector(f), 'torque': vector(np.cross(p, f))}}))
            in_qp = active is not None and active[k] > 0.5
            markers.append({
                'header': header(t_ns, self.odom), 'ns': 'contact_forces', 'id': k + 1,
                'type': 0, 'action': 0,   # ARROW, ADD
                'pose': {'orientation': quaternion((0, 0, 0, 1))},
                'scale': vector(self._span * np.array([0.01, 0.02, 0.03])),  # shaft, head
                'color': ({'r': 0.9, 'g': 0.2, 'b': 0.1, 'a': 1.0} if in_qp
                          else {'r': 0.6, 'g': 0.6, 'b': 0.6, 'a': 0.8}),
                'points': [vector(p), vector(p + self._arrow_scale * f)],
                'frame_locked': False, 'text': name})
        out.append(('/contact_markers', {'markers': markers}))
        return out

    # -- controller ------------------------------------------------------------------------------
    def _controller(self, t_ns, values, output, decisions=None):
        out = []
        names = self.robot.contact_names
        self._ticks += 1
        if 'contact_active' in values:
            active = [names[k] for k, a in enumerate(values['contact_active']) if a > 0.5]
            candidates = [c.name for c in self.robot.contacts if not c.held_out]
            out.append(('/active_contacts', {'data': json.dumps(
                {'stamp_ns': t_ns, 'active': active, 'candidates': candidates})}))
        if decisions is not None:
            out.append(('/contact_supervisor/decisions', decisions_status(t_ns, decisions)))
        if 'qp_ok' in values:
            ok = bool(values['qp_ok'] > 0.5)
            self._qp_failures += 0 if ok else 1
            out.append(('/wbc_controller/qp_status',
                        qp_status(t_ns, ok, output, self._qp_failures, values['gamma'])))
        t = t_ns / 1e9
        if t >= self._next_diagnostics:
            self._next_diagnostics = np.floor(t) + 1.0
            out.append(('/diagnostics', self.diagnostics(t_ns)))
        return out

    def diagnostics(self, t_ns):
        """diagnostic_msgs/DiagnosticArray: the run's state (QP failures so far)."""
        level = OK if self._qp_failures == 0 else WARN
        return {'header': header(t_ns), 'status': [{
            'level': level, 'name': 'rotation_control: run',
            'message': 'ok' if level == OK else f'{self._qp_failures} failed QP ticks (damping)',
            'hardware_id': 'simulation',
            'values': [{'key': 'ticks', 'value': str(self._ticks)},
                       {'key': 'qp_failures', 'value': str(self._qp_failures)}]}]}


def target_messages(t_ns, frame_id, tracked):
    """[(topic, geometry_msgs/Vector3Stamped)] of one tick's tracked targets.

    The topics are ``/rotation_targets/{excursion,angular_momentum,angular_velocity,com_velocity}``.

    Args:
        t_ns: the tick's stamp [ns]; frame_id: the world frame (odom).
        tracked: ``phi_target`` [rad], ``H_target`` [kg m^2/s], ``omega_target`` [rad/s] and
            ``com_velocity_target`` [m/s], each shape (3,) (qp_behavior.tracked_targets).
    """
    return [(f'/rotation_targets/{key}', {'header': header(t_ns, frame_id),
                                          'vector': vector(tracked[field])})
            for key, field in TARGETS.items()]


def qp_status(t_ns, ok, output, failures, gamma=None):
    """diagnostic_msgs/DiagnosticStatus of one tick's QP.

    OK, or ERROR when it failed and joint damping was commanded. Values: the tick's stamp, ok,
    failures so far, gamma (Eq. 7) and each pass's solver status and iterations.

    Args:
        t_ns: the tick's stamp [ns]; ok: whether the QP gave the torques.
        output: the controller's ``ControllerOutput`` of the tick, or None.
        failures: failed ticks so far; gamma: the blend, default the output's.
    """
    if gamma is None:
        gamma = getattr(output, 'gamma', float('nan'))
    kv = {'stamp_ns': str(int(t_ns)), 'ok': str(bool(ok)).lower(), 'failures': str(int(failures)),
          'gamma': f'{float(gamma):.17g}'}
    for i, sol in enumerate(getattr(output, 'solutions', []) or []):
        kv[f'pass{i + 1}_status'] = str(sol.status)
        kv[f'pass{i + 1}_iterations'] = str(sol.iterations)
    message = 'ok' if ok else (getattr(output, 'message', '') or 'QP failed: joint damping')
    return {'level': OK if ok else ERROR, 'name': 'wbc_controller: qp', 'message': message,
            'hardware_id': '', 'values': [{'key': k, 'value': v} for k, v in kv.items()]}


def decisions_status(t_ns, decisions):
    """diagnostic_msgs/DiagnosticStatus of the supervisor's decisions of one tick.

    ``message`` is ``kept: a, b | dropped: c`` (it changes only when a set does, so a state
    transitions plot of it is the contact timeline); level OK, WARN when an offered geometry was
    dropped, ERROR when pass 1 failed. Values: ``stamp_ns``, ``pass1``, then per geometry
    ``<name>`` = ``kept|dropped|not offered: <reason>``, and for those offered to a solved pass 1
    ``<name>/force_N`` and ``<name>/torque_Nm`` (norms, about the CM).

    Args:
        t_ns: the tick's stamp [ns].
        decisions: a :class:`rotation_control.control.supervisor_decisions.Decisions`.
    """
    kept, dropped = decisions.named('kept'), decisions.named('dropped')
    failed = decisions.pass1 not in ('', 'solved')
    kv = [('stamp_ns', str(int(t_ns))), ('pass1', decisions.pass1)]
    if decisions.thresholds is not None:
        kv += [('force_threshold_N', f'{decisions.thresholds[0]:.17g}'),
               ('torque_threshold_Nm', f'{decisions.thresholds[1]:.17g}')]
    for name, what in decisions.decision.items():
        kv.append((name, f'{what}: {decisions.reason[name]}'))
        if name in decisions.force:
            kv.append((f'{name}/force_N', f'{decisions.force[name]:.17g}'))
            kv.append((f'{name}/torque_Nm', f'{decisions.torque[name]:.17g}'))
    return {'level': ERROR if failed else WARN if dropped else OK,
            'name': 'contact_supervisor: decisions',
            'message': f"kept: {', '.join(kept) or '-'} | dropped: {', '.join(dropped) or '-'}",
            'hardware_id': '', 'values': [{'key': k, 'value': v} for k, v in kv]}
