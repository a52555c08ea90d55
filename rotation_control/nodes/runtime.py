"""Running nodes: the ``main()`` shared by every node, diagnostics helpers."""
import sys
import threading
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

LEVELS = {'ok': DiagnosticStatus.OK, 'warn': DiagnosticStatus.WARN,
          'error': DiagnosticStatus.ERROR, 'stale': DiagnosticStatus.STALE}


def run_node(factory, args=None, after_create=None, subscriptions_first=False):
    """Create the node of `factory()` and spin it until SIGINT, SIGTERM or shutdown; return an
    exit code. `factory` may also be a list of factories: the nodes share one executor.

    rclpy's own signal handlers are off: SIGINT and SIGTERM set a flag the spin loop checks at
    least every 0.1 s (no exception thrown into a callback half-way), then each node is closed
    (``node.close()``: safe command, statistics) while its context is still valid, and
    destroyed. `after_create(node)` may return a non-zero code (a lifecycle autostart that
    failed), which ends the process with that code.

    `subscriptions_first`: serve the nodes' subscriptions from one reusable wait set
    (:class:`SubscriptionLoop`) and everything else (services, timers) through the executor
    every SERVICE_PERIOD. For nodes driven by per-tick messages only, this removes most of the
    executor's per-message overhead.
    """
    import signal

    import rclpy
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    factories = factory if isinstance(factory, (list, tuple)) else [factory]
    signal.signal(signal.SIGINT, _interrupt)  # also where the parent left SIGINT ignored
    signal.signal(signal.SIGTERM, _interrupt)
    code = 0
    with rclpy.init(args=args if args is not None else sys.argv,
                    signal_handler_options=SignalHandlerOptions.NO):
        executor = SingleThreadedExecutor()
        nodes = []
        try:
            for make in factories:
                nodes.append(make())
                executor.add_node(nodes[-1])
            if after_create is not None:
                code = after_create(nodes[0]) or 0
            loop = SubscriptionLoop(nodes) if subscriptions_first else None
            next_service = 0.0
            while code == 0 and rclpy.ok() and not STOP.is_set():
                if loop is None:
                    executor.spin_once(timeout_sec=0.1)  # back in Python often for signals
                    continue
                loop.spin_once(timeout_sec=SERVICE_PERIOD)
                if time.monotonic() >= next_service:  # services, timers, anything else
                    executor.spin_once(timeout_sec=0.0)
                    next_service = time.monotonic() + SERVICE_PERIOD
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        finally:
            signal.signal(signal.SIGINT, signal.SIG_IGN)
            signal.signal(signal.SIGTERM, signal.SIG_IGN)
            for node in nodes:
                getattr(node, 'close', lambda: None)()
                executor.remove_node(node)
                node.destroy_node()
    return code


SERVICE_PERIOD = 0.02  # s, between executor passes for services and timers


class SubscriptionLoop:
    """Wait on the subscriptions of `nodes` and run their callbacks, reusing one wait set.

    rclpy's executor rebuilds its wait set from every entity (services, events, guard
    conditions) on each wake; a node that only reacts to per-tick messages pays that for each
    message. Subscriptions created after construction are picked up on the next call.
    """

    def __init__(self, nodes):
        self.nodes = nodes
        self.context = nodes[0].context
        self._build()

    def _build(self):
        from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
        self.subs = [s for n in self.nodes for s in n.subscriptions]
        self.by_pointer = {s.handle.pointer: s for s in self.subs}
        self.wait_set = _rclpy.WaitSet(len(self.subs), 0, 0, 0, 0, 0, self.context.handle)

    def spin_once(self, timeout_sec):
        """Wait up to `timeout_sec` [s]; run the callback of every subscription with a message."""
        if sum(1 for n in self.nodes for _ in n.subscriptions) != len(self.subs):
            self._build()  # a subscription was added or removed
        if not self.subs:                # nothing to wait on (a node with only timers)
            time.sleep(timeout_sec)
            return
        ws = self.wait_set
        ws.clear_entities()
        for sub in self.subs:
            ws.add_subscription(sub.handle)
        ws.wait(int(timeout_sec * 1e9))
        for pointer in ws.get_ready_entities('subscription'):
            sub = self.by_pointer.get(pointer)
            if sub is None:
                continue
            with sub.handle:
                info = sub.handle.take_message(sub.msg_type, sub.raw)
            if info is not None:
                sub.callback(info[0])


STOP = threading.Event()


def _interrupt(signum, frame):
    STOP.set()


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
    reading a parameter each tick costs nothing.
    """

    def __init__(self, node, table):
        from rcl_interfaces.msg import ParameterDescriptor
        self.node = node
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
        return SetParametersResult(successful=True)

    def _refresh(self, params):
        for param in params:
            if param.name in self.values:
                self.values[param.name] = self._typed(param.name, param.value)
