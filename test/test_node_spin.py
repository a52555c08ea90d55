# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The spin loop of composed nodes.

In-process hand-over where nothing outside listens, DDS otherwise. Nodes in this test process on
real DDS (loopback, a domain of its own).
"""
import time

import pytest

from support.graph import next_domain, wait_for


@pytest.fixture
def context():
    import rclpy
    from rclpy.context import Context
    ctx = Context()
    rclpy.init(context=ctx, domain_id=next_domain())
    yield ctx
    ctx.try_shutdown()


def _nodes(context):
    """(publisher node, its String publisher on /t, subscriber node, received list)."""
    import rclpy
    from std_msgs.msg import String

    from rotation_control.nodes import qos
    source = rclpy.create_node('source', context=context)
    pub = source.create_publisher(String, '/t', qos.STATE)
    sink = rclpy.create_node('sink', context=context)
    received = []
    sink.create_subscription(String, '/t', received.append, qos.STATE)
    return source, pub, sink, received


def test_in_process_hand_over_keeps_order_and_depth(context):
    """Published before the loop spins.

    The subscription gets the last `depth` (10) messages, in order, the very objects published,
    once each (no DDS copy).
    """
    from std_msgs.msg import String

    from rotation_control.nodes.node_spin import SubscriptionLoop
    source, pub, sink, received = _nodes(context)
    loop = SubscriptionLoop([source, sink], intra_process=True)
    wait_for(lambda: pub.get_subscription_count() == 1, 10, what='the local match')
    sent = [String(data=str(k)) for k in range(15)]
    for msg in sent:
        pub.publish(msg)
    deadline = time.monotonic() + 1.0
    while time.monotonic() < deadline:
        loop.spin_once(0.01)
    assert [m.data for m in received] == [str(k) for k in range(5, 15)]
    assert all(a is b for a, b in zip(received, sent[5:]))


def test_a_subscriber_elsewhere_gets_every_message_through_dds(context):
    """With a subscriber in another context (another participant) the messages go through DDS.

    Both subscriptions get each one exactly once.
    """
    import rclpy
    from rclpy.context import Context
    from std_msgs.msg import String

    from rotation_control.nodes import qos
    from rotation_control.nodes.node_spin import SubscriptionLoop
    source, pub, sink, received = _nodes(context)
    other = Context()
    rclpy.init(context=other, domain_id=context.get_domain_id())
    try:
        outside = rclpy.create_node('outside', context=other)
        seen = []
        outside.create_subscription(String, '/t', seen.append, qos.STATE)
        loop = SubscriptionLoop([source, sink], intra_process=True)
        outside_loop = SubscriptionLoop([outside])
        wait_for(lambda: pub.get_subscription_count() == 2, 20, what='both subscribers matched')
        for k in range(5):
            pub.publish(String(data=str(k)))
            deadline = time.monotonic() + 2.0
            while (len(received) <= k or len(seen) <= k) and time.monotonic() < deadline:
                loop.spin_once(0.01)
                outside_loop.spin_once(0.01)
        for _ in range(20):   # nothing more arrives (no second copy)
            loop.spin_once(0.01)
            outside_loop.spin_once(0.01)
        assert [m.data for m in received] == [str(k) for k in range(5)]
        assert [m.data for m in seen] == [str(k) for k in range(5)]
        outside.destroy_node()
    finally:
        other.try_shutdown()


def test_stall_watch_prints_where_the_loop_is_held_up(capsys):
    """StallWatch.

    A pass longer than the threshold is reported once with the spinning thread's stack (here this
    test's own function), then its length when the loop comes round; a loop that keeps coming round
    is never reported; a threshold that is not a number turns it off.
    """
    import os
    import time

    from rotation_control.nodes.node_spin import StallWatch
    watch = StallWatch(0.05)
    for _ in range(10):          # coming round every 10 ms: nothing to report
        watch.beat()
        time.sleep(0.01)
    assert 'stall_watch' not in capsys.readouterr().err
    watch.beat()
    time.sleep(0.25)             # held up
    watch.beat()
    watch.stop()
    err = capsys.readouterr().err
    assert err.count('has not come round') == 1
    assert 'test_stall_watch_prints_where_the_loop_is_held_up' in err and 'time.sleep(0.25)' in err
    held = float(err.split('held up ')[1].split(' s')[0])
    assert 0.2 < held < 1.0
    os.environ['ROTATION_CONTROL_STALL_REPORT'] = 'soon'
    try:
        assert StallWatch.from_environment().threshold is None
    finally:
        del os.environ['ROTATION_CONTROL_STALL_REPORT']
    assert 'not a number of seconds' in capsys.readouterr().err
