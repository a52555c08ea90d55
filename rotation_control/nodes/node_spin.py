# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Spinning a node process: the ``main()`` every node shares, its spin loops, diagnostics helpers."""
import sys
import threading
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

LEVELS = {'ok': DiagnosticStatus.OK, 'warn': DiagnosticStatus.WARN,
          'error': DiagnosticStatus.ERROR, 'stale': DiagnosticStatus.STALE}


def run_node(factory, args=None, after_create=None, subscriptions_first=False):
    """Create the node of `factory()` and spin it until SIGINT, SIGTERM or shutdown.

    Return an exit code. `factory` may also be a list of factories: the nodes share one executor.

    rclpy's own signal handlers are off: SIGINT and SIGTERM set a flag the spin loop checks at
    least every 0.1 s (no exception thrown into a callback half-way), then each node is closed
    (``node.close()``: safe command, statistics) while its context is still valid, and
    destroyed. From then on the process exits with its code within TEARDOWN_LIMIT, even when DDS
    teardown hangs (:mod:`rotation_control.teardown_watchdog`). `after_create(node)` may return
    a non-zero code (a lifecycle autostart that failed), which ends the process with that code.

    `subscriptions_first`: serve the nodes' subscriptions from one reusable wait set
    (:class:`SubscriptionLoop`) and everything else (services, timers) through the executor
    every SERVICE_PERIOD. For nodes driven by per-tick messages only, this removes most of the
    executor's per-message overhead; several nodes so run also hand their messages over
    in-process (:class:`IntraProcess`, unless :func:`intra_process` says no). How nodes spin
    can be switched for comparison (:func:`executor_kind`).
    """
    import signal

    import rclpy
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    from rotation_control.errors import RotationControlError
    factories = factory if isinstance(factory, (list, tuple)) else [factory]
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, _interrupt)  # also where the parent left SIGINT ignored
    code = 0
    with rclpy.init(args=args if args is not None else sys.argv,
                    signal_handler_options=SignalHandlerOptions.NO):
        kind = executor_kind()
        if kind == 'events':
            from rclpy.experimental import EventsExecutor
            executor = EventsExecutor()
        else:
            executor = SingleThreadedExecutor()
        if kind != 'loop':
            subscriptions_first = False
        nodes = []
        try:
            for make in factories:
                nodes.append(make())
                executor.add_node(nodes[-1])
            if after_create is not None:
                code = after_create(nodes[0]) or 0
            loop = (SubscriptionLoop(nodes, intra_process=len(nodes) > 1 and intra_process())
                    if subscriptions_first else None)
            next_service = 0.0
            watch = StallWatch.from_environment()
            from rotation_control.heap_freeze import HeapFreeze
            from rotation_control.realtime_priority import promote_from_environment
            frozen = HeapFreeze()   # full collections would stall the ticks for tens of ms
            priority, problem = promote_from_environment()   # started: now the loop's class
            if priority:
                print(f'warning: {problem}' if problem else
                      f'every thread at SCHED_FIFO priority {priority}', file=sys.stderr,
                      flush=True)
            while code == 0 and rclpy.ok() and not STOP.is_set():
                watch.beat()
                frozen.poll()
                if loop is None:
                    executor.spin_once(timeout_sec=0.1)  # back in Python often for signals
                    continue
                loop.spin_once(timeout_sec=SERVICE_PERIOD)
                if time.monotonic() >= next_service:  # services, timers, anything else
                    executor.spin_once(timeout_sec=0.0)
                    next_service = time.monotonic() + SERVICE_PERIOD
            watch.stop()
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        except RotationControlError as exc:   # bad parameters or config: one line, no traceback
            print(f"{getattr(make, '__name__', 'node')}: error: {' '.join(str(exc).split())}",
                  file=sys.stderr, flush=True)
            code = 2
        except Exception:
            code = 1     # the traceback follows; a hung teardown exits with 1 too
            raise
        finally:
            for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
                signal.signal(sig, signal.SIG_IGN)
            for node in nodes:
                getattr(node, 'close', lambda: None)()
            # Ours is done (safe command, statistics, logs); DDS's part gets a bounded time.
            from rotation_control.teardown_watchdog import exit_after
            exit_after(TEARDOWN_LIMIT, code,
                       f'{_process_name(nodes)}: DDS teardown unfinished after '
                       f'{TEARDOWN_LIMIT:g} s (the Fast DDS deadlock of a peer that died '
                       f'unannounced, eProsima/Fast-DDS#6502; stacks above); exiting with code '
                       f'{code}')
            for node in nodes:
                executor.remove_node(node)
                node.destroy_node()
    return code


TEARDOWN_LIMIT = 4.0  # s from the end of the nodes' own closing to the process's exit, at most


def _process_name(nodes):
    return '+'.join(node.get_name() for node in nodes) or 'node process'


SERVICE_PERIOD = 0.05  # s, between executor passes for services and timers
DDS_POLL_PERIOD = 0.002  # s, longest time without a look at DDS while in-process messages flow


def intra_process():
    """Whether composed nodes hand messages over in-process (:class:`IntraProcess`).

    Yes unless ``ROTATION_CONTROL_INTRA_PROCESS`` is ``0`` (to compare, or to rule it out).
    """
    import os
    return os.environ.get('ROTATION_CONTROL_INTRA_PROCESS', '1') != '0'


EXECUTORS = ('loop', 'events', 'single')


def executor_kind():
    """How nodes are spun, from ``ROTATION_CONTROL_EXECUTOR`` (default ``loop``).

    ``loop`` is :class:`SubscriptionLoop` for the subscriptions of nodes run with
    ``subscriptions_first`` and a SingleThreadedExecutor for the rest; ``events`` rclpy's
    EventsExecutor (``rclpy.experimental``) for everything; ``single`` a SingleThreadedExecutor for
    everything. For comparing them (``rotation-control bench graph``).
    """
    import os
    kind = os.environ.get('ROTATION_CONTROL_EXECUTOR', '') or 'loop'
    if kind not in EXECUTORS:
        from rotation_control.errors import unknown_choice
        raise unknown_choice('ROTATION_CONTROL_EXECUTOR', kind, EXECUTORS)
    return kind


class SubscriptionLoop:
    """Wait on the subscriptions of `nodes` and run their callbacks, reusing one wait set.

    rclpy's executor rebuilds its wait set from every entity (services, events, guard
    conditions) on each wake; a node that only reacts to per-tick messages pays that for each
    message. Subscriptions (and publishers) created after construction are picked up within
    SERVICE_PERIOD.

    `intra_process` (nodes composed in one process): a message published on a volatile topic
    that only subscriptions of these nodes listen to is handed to them directly, in publish
    order, as the same message object, keeping the last ``depth`` per subscription as DDS
    would (see :class:`IntraProcess`); anything else goes through DDS as always.
    """

    def __init__(self, nodes, intra_process=False):
        self.nodes = nodes
        self.context = nodes[0].context
        self.local = IntraProcess() if intra_process else None
        self._build()

    def _count(self):
        return sum(len(n._subscriptions) + len(n._publishers) for n in self.nodes)

    def _build(self):
        from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
        self.subs = [s for n in self.nodes for s in n.subscriptions]
        self.by_pointer = {s.handle.pointer: s for s in self.subs}
        guards = 0
        if self.local is not None:
            self.local.build(self.nodes, self.context)
            guards = 1
        self.wait_set = _rclpy.WaitSet(len(self.subs), guards, 0, 0, 0, 0, self.context.handle)
        self._entities = self._count()
        self._next_check = time.monotonic() + SERVICE_PERIOD
        self._next_dds = 0.0

    def spin_once(self, timeout_sec):
        """Run the callbacks of the messages handed over in-process so far.

        Then wait up to `timeout_sec` [s] (not at all if more were handed over meanwhile) and run
        the callback of every subscription with a message.
        """
        now = time.monotonic()
        if now >= self._next_check:   # a subscription or publisher was added or removed?
            self._next_check = now + SERVICE_PERIOD
            if self._count() != self._entities:
                self._build()
        if self.local is not None and self.local.deliver():
            # More may be queued by now; a DDS wait costs about as much as a hop in-process
            # (tens of microseconds even when nothing is ready), so look at DDS only now and
            # then while messages keep coming in-process.
            if self.local.queue and now < self._next_dds:
                return
            timeout_sec = 0.0
        self._next_dds = now + DDS_POLL_PERIOD
        if not self.subs:                # nothing to wait on (a node with only timers)
            time.sleep(timeout_sec)
            return
        ws = self.wait_set
        ws.clear_entities()
        for sub in self.subs:
            ws.add_subscription(sub.handle)
        if self.local is not None:
            ws.add_guard_condition(self.local.guard)
        ws.wait(int(timeout_sec * 1e9))
        for pointer in ws.get_ready_entities('subscription'):
            sub = self.by_pointer.get(pointer)
            if sub is None:
                continue
            with sub.handle:
                info = sub.handle.take_message(sub.msg_type, sub.raw)
            if info is not None:
                sub.callback(info[0])


class IntraProcess:
    """Messages between nodes of one process without DDS, where nothing outside listens.

    Each volatile publisher of the nodes is wrapped: when every subscription matched on its
    topic is one of the nodes' own (``get_subscription_count()`` is the number of local
    subscriptions on that topic), ``publish(msg)`` queues `msg` for those subscriptions instead
    of serialising it through DDS, and :meth:`deliver` runs their callbacks from the spin loop,
    in publish order. With any subscriber elsewhere (a probe, a recorder, a node in another
    process) the message goes through DDS to everyone, local subscriptions included, as it
    always did. Latched (transient local) topics always go through DDS. Each subscription keeps
    at most its QoS depth of queued messages (the oldest are dropped, as KEEP_LAST does).
    Thread-safe: a publish from another thread (the free-running hardware loop) wakes the spin
    loop through a guard condition.
    """

    def __init__(self):
        import collections
        self.queue = collections.deque()   # [subscription, message] in publish order
        self.pending = collections.Counter()   # queued messages per subscription
        self.lock = threading.Lock()
        self.guard = None
        self.by_topic = {}
        self.loop_thread = threading.get_ident()

    def build(self, nodes, context):
        """Map topics to the nodes' subscriptions; wrap publishers not wrapped yet."""
        from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
        from rclpy.qos import DurabilityPolicy
        if self.guard is None:
            self.guard = _rclpy.GuardCondition(context.handle)
        by_topic = {}
        for node in nodes:
            for sub in node.subscriptions:
                if sub.qos_profile.durability != DurabilityPolicy.TRANSIENT_LOCAL:
                    by_topic.setdefault(sub.topic_name, []).append(sub)
        self.by_topic = by_topic
        for node in nodes:
            for pub in node.publishers:
                if (getattr(pub, '_intra_process', None) is None
                        and pub.qos_profile.durability != DurabilityPolicy.TRANSIENT_LOCAL):
                    pub._intra_process = pub.publish
                    pub.publish = self._publisher(pub, pub.publish, pub.topic_name)

    def _publisher(self, pub, through_dds, topic):
        from rotation_control.nodes import qos

        def publish(msg):
            subs = self.by_topic.get(topic)
            if not subs or qos.subscription_count(pub) > len(subs):
                return through_dds(msg)   # nobody here, or someone elsewhere: DDS as always
            with self.lock:
                for sub in subs:
                    self.queue.append([sub, msg])
                    self.pending[sub] += 1
                    if self.pending[sub] > sub.qos_profile.depth:
                        self._drop_oldest(sub)
            if threading.get_ident() != self.loop_thread:
                self.guard.trigger_guard_condition()
        publish.__doc__ = pub.publish.__doc__
        return publish

    def _drop_oldest(self, sub):
        for entry in self.queue:
            if entry[0] is sub and entry[1] is not None:
                entry[1] = None
                self.pending[sub] -= 1
                return

    def deliver(self):
        """Run the callbacks of the messages queued before this call; True if any ran."""
        with self.lock:
            n = len(self.queue)
        ran = False
        for _ in range(n):
            with self.lock:
                sub, msg = self.queue.popleft()
                if msg is not None:
                    self.pending[sub] -= 1
            if msg is not None:
                sub.callback(msg)
                ran = True
        return ran


STOP = threading.Event()


class StallWatch:
    """Reports where the spin loop is when one pass takes longer than `threshold` [s].

    A thread looks every threshold / 4; when the loop has not come round for `threshold`, it
    prints the spinning thread's stack to stderr once, and the stall's length when the loop is
    back. Off unless ``ROTATION_CONTROL_STALL_REPORT`` gives a threshold (e.g. ``0.15``): a tool
    for finding what holds a control process up, whose output goes to the node's log.
    """

    def __init__(self, threshold=None):
        self.threshold = threshold
        self.last = time.monotonic()
        self.ident = threading.get_ident()
        self._stop = threading.Event()
        self._reported = None
        if threshold:
            threading.Thread(target=self._watch, daemon=True, name='stall_watch').start()

    @classmethod
    def from_environment(cls):
        """A watchdog with the threshold [s] of ROTATION_CONTROL_STALL_REPORT (none if unset)."""
        import os
        value = os.environ.get('ROTATION_CONTROL_STALL_REPORT', '')
        try:
            return cls(float(value) if value else None)
        except ValueError:
            print(f'ROTATION_CONTROL_STALL_REPORT={value!r} is not a number of seconds; '
                  f'stall reports are off', file=sys.stderr)
            return cls(None)

    def beat(self):
        """The loop came round."""
        now = time.monotonic()
        if self._reported is not None:
            print(f'stall_watch: the spin loop was held up {now - self._reported:.3f} s',
                  file=sys.stderr, flush=True)
            self._reported = None
        self.last = now

    def stop(self):
        """Stop watching."""
        self._stop.set()

    def _watch(self):
        import traceback
        while not self._stop.wait(self.threshold / 4):
            last = self.last
            if self._reported is None and time.monotonic() - last > self.threshold:
                frame = sys._current_frames().get(self.ident)
                stack = ''.join(traceback.format_stack(frame)) if frame else '(no frame)'
                print(f'stall_watch: the spin loop has not come round for '
                      f'{time.monotonic() - last:.3f} s; it is in:\n{stack}',
                      file=sys.stderr, flush=True)
                self._reported = last


STOPPED_BY = []   # names of the signals that stopped the spin loop (for recordings' end_reason)


def _interrupt(signum, frame):
    import signal
    STOPPED_BY.append(signal.Signals(signum).name)
    STOP.set()


def end_reason(error=''):
    """``end_reason`` of a node's recording.

    One of 'error: ...', 'interrupted: SIGNAME' or 'completed'.
    """
    if error:
        return f'error: {error}'
    return f'interrupted: {STOPPED_BY[0]}' if STOPPED_BY else 'completed'


def diagnostic_array(stamp, name, hardware_id, level, message, values):
    """diagnostic_msgs/DiagnosticArray with one status; `values` a mapping shown as strings."""
    status = DiagnosticStatus(level=LEVELS[level], name=name, message=message,
                              hardware_id=hardware_id,
                              values=[KeyValue(key=str(k), value=_text(v))
                                      for k, v in values.items()])
    msg = DiagnosticArray(status=[status])
    msg.header.stamp = stamp
    return msg


def _text(value):
    if isinstance(value, float):
        return f'{value:.6g}'
    return str(value)


class Parameters:
    """The parameters of a node, declared from a table ``{name: (default, description)}``.

    A parameter whose default is a float also takes an integer (``-p control_rate:=60``, a
    params file's ``60``, ``ros2 param set ... 60``): it is declared with dynamic typing and
    always read as a float. Its value must then be a number (not a bool, not a string), which
    a set-parameters callback checks, since the static type check is off for it. Reading is a
    dictionary look-up: the values are cached and refreshed after every accepted change, so
    reading a parameter each tick costs nothing. `check(name, value)`, if given, refuses a
    change it returns a reason for.
    """

    def __init__(self, node, table, check=None):
        from rcl_interfaces.msg import ParameterDescriptor
        self.node = node
        self.check = check   # check(name, value) -> None or why the value is refused
        self.floats = {n for n, (default, _) in table.items() if isinstance(default, float)}
        node.add_on_set_parameters_callback(self._check_numbers)
        for name, (default, text) in table.items():
            node.declare_parameter(name, default, ParameterDescriptor(
                description=text, dynamic_typing=name in self.floats))
        self.values = {}
        for name in table:
            self.values[name] = self._typed(name, node.get_parameter(name).value)
        node.add_post_set_parameters_callback(self._refresh)

    def __call__(self, name):
        """Value of parameter `name` (a float parameter as a float)."""
        return self.values[name]

    def _typed(self, name, value):
        if name not in self.floats:
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            from rotation_control.errors import ConfigError
            raise ConfigError(f'parameter {name} must be a number, got {value!r}')
        return float(value)

    def _check_numbers(self, params):
        from rcl_interfaces.msg import SetParametersResult
        for param in params:
            if param.name in self.floats and (isinstance(param.value, bool)
                                              or not isinstance(param.value, (int, float))):
                return SetParametersResult(successful=False,
                                           reason=f'{param.name} must be a number, '
                                                  f'got {param.value!r}')
            problem = self.check and self.check(param.name, param.value)
            if problem:
                return SetParametersResult(successful=False, reason=problem)
        return SetParametersResult(successful=True)

    def _refresh(self, params):
        for param in params:
            if param.name in self.values:
                self.values[param.name] = self._typed(param.name, param.value)
