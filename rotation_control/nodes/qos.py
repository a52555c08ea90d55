# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""QoS profiles of the graph's topics, named by role.

* ``STATE``: per-tick state and commands, reliable, keep last 10. Lockstep depends on every tick's
  message arriving, so nothing on the control path is best effort (loopback or a wired robot).
* ``LATCHED``: published once, kept for late joiners (``/robot_description``, behavior phase).
* ``CLOCK``: ``/clock``, reliable keep last 1 (rclpy's time source subscribes best effort, which
  matches a reliable publisher).
* ``DIAGNOSTICS``: ``/diagnostics`` as ``diagnostic_updater`` publishes it (reliable, depth 10).
* ``TF``: ``/tf`` as tf2_ros' TransformBroadcaster publishes it (reliable, volatile, depth 100).
"""
import time

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

STATE = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                   reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
LATCHED = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
CLOCK = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                   reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
DIAGNOSTICS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.VOLATILE)
TF = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=100,
                reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def quiet_subscription():
    """Event callbacks for per-tick subscriptions.

    None. rclpy's defaults add two QoS-event entities per subscription to every wait, which costs
    latency on the control path; the profiles above are fixed, so incompatible-QoS events cannot
    happen between our nodes.
    """
    from rclpy.event_handler import SubscriptionEventCallbacks
    return SubscriptionEventCallbacks(use_default_callbacks=False)


def quiet_publisher():
    """Event callbacks for per-tick publishers: none (see :func:`quiet_subscription`)."""
    from rclpy.event_handler import PublisherEventCallbacks
    return PublisherEventCallbacks(use_default_callbacks=False)


COUNT_PERIOD = 0.05  # s, a publisher's subscriber count is asked of DDS at most this often


def subscription_count(publisher):
    """``publisher.get_subscription_count()``.

    Asked of DDS at most every COUNT_PERIOD (a call per message per tick adds up; a new subscriber
    is noticed within 50 ms, well within the time discovery takes anyway).
    """
    now = time.monotonic()
    cached = getattr(publisher, '_count_cache', None)
    if cached is None or now >= cached[1]:
        cached = (publisher.get_subscription_count(), now + COUNT_PERIOD)
        publisher._count_cache = cached
    return cached[0]


def publish_if_heard(publisher, make_message):
    """Publish ``make_message()`` only when someone subscribes.

    Observer topics (indices, contacts, the IMU in ground-truth runs) then cost nothing per tick.
    Returns the message or None.
    """
    if subscription_count(publisher) == 0:
        return None
    msg = make_message()
    publisher.publish(msg)
    return msg
