# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Subscriptions shared by the supervisor and the controller: one tick's state and excursion."""
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from rotation_control.indices import centroidal_state
from rotation_control.nodes import conversions as cv
from rotation_control.nodes import qos
from rotation_control.nodes.behavior_steps import excursion_from
from rotation_control.nodes.stamp_sync import StampSync

TICK_TOPICS = {  # key: (type, topic)
    'joints': (JointState, '/joint_states'),
    'odom': (Odometry, '/odom'),
    'excursion': (Vector3Stamped, '/rotation_indices/excursion'),
    'excursion_orientation': (QuaternionStamped, '/rotation_indices/excursion_orientation'),
}


def subscribe_state(node, key, msg_type, topic, callback, **kwargs):
    """A per-tick subscription: STATE QoS, no QoS-event entities (see qos.quiet_subscription)."""
    return node.create_subscription(msg_type, topic, callback, qos.STATE,
                                    event_callbacks=qos.quiet_subscription(), **kwargs)


def subscribe_tick(node, on_tick, on_repeat, with_active=False, lazy_centroidal=False):
    """Subscribe `node` to the inputs of a tick.

    Call ``on_tick(ns, state, centroidal, excursion, active)`` once all arrived with the same stamp
    (active: names, or None).

    `lazy_centroidal`: the centroidal state is computed when first read (behaviors without a
    QP, which may not read it: ``hold``); otherwise before ``on_tick``, as the QP expects.
    """
    order = cv.JointOrder(node.robot.joint_names)

    def complete(ns, msgs):
        state = cv.sim_state(ns, msgs['odom'], msgs['joints'], order)
        centroidal = (LazyCentroidal(node.robot, state.q, state.v) if lazy_centroidal
                      else centroidal_state(node.robot, state.q, state.v))
        excursion = excursion_from(cv.vector(msgs['excursion']),
                                   cv.quaternion(msgs['excursion_orientation']))
        active = cv.parse_stamped_json(msgs['active'])[1]['active'] if with_active else None
        on_tick(ns, state, centroidal, excursion, active)

    keys = list(TICK_TOPICS) + (['active'] if with_active else [])
    sync = StampSync(keys, complete, on_repeat)
    for key, (msg_type, topic) in TICK_TOPICS.items():
        subscribe_state(node, key, msg_type, topic,
                        lambda m, k=key: sync.add(k, cv.stamp_ns(m.header.stamp), m))
    if with_active:
        subscribe_state(node, 'active', String, '/active_contacts',
                        lambda m: sync.add('active', cv.parse_stamped_json(m)[0], m))
    return sync


class LazyCentroidal:
    """``centroidal_state(robot, q, v)``, computed on the first read of any of its fields."""

    def __init__(self, robot, q, v):
        self._args = (robot, q, v)
        self._state = None

    def __getattr__(self, name):
        if name.startswith('_'):
            raise AttributeError(name)
        if self._state is None:
            self._state = centroidal_state(*self._args)
        return getattr(self._state, name)
