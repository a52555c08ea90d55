# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers of the graph and node tests: a DDS domain per test, processes, a probe node.

Every process a test starts runs with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a ROS_DOMAIN_ID
of its own; Fast DDS shared-memory files left by processes that were killed are removed after.
"""
import itertools
import os
import re
import signal
import subprocess
import sys
import threading
import time
from collections import defaultdict

from rotation_control.nodes.dds_shm import remove_stale, snapshot

DOMAINS = list(range(1, 102)) + list(range(215, 233))
_counter = itertools.count()


def next_domain():
    """A domain id unique to this test in this run (pid and a counter; within 0..101, 215..232)."""
    return DOMAINS[(os.getpid() * 17 + next(_counter)) % len(DOMAINS)]


def stamp_of(msg):
    """Integer nanoseconds of a message's header stamp."""
    return msg.header.stamp.sec * 10 ** 9 + msg.header.stamp.nanosec


def ros_env(domain):
    """Environment for a child process on `domain`, loopback only."""
    env = dict(os.environ)
    env.update(ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               MUJOCO_GL='egl', PYTHONUNBUFFERED='1')
    env.pop('ROS_STATIC_PEERS', None)
    return env


class Processes:
    """Child processes of one test, stopped and their shm files cleaned at the end."""

    def __init__(self, domain, tmp_path):
        self.domain, self.tmp_path = domain, tmp_path
        self.shm_before = snapshot()
        self.procs = []

    def start(self, name, argv):
        """Start `argv` with output to tmp_path/name.log; returns the Popen (with .log_path)."""
        log_path = self.tmp_path / f'{name}.log'
        f = open(log_path, 'wb')
        proc = subprocess.Popen(argv, env=ros_env(self.domain), stdout=f, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
        proc.log_path, proc.log_file = log_path, f
        self.procs.append(proc)
        return proc

    def node(self, module, *ros_args, name=None):
        """Start ``python -m rotation_control.nodes.<module> --ros-args ...``."""
        return self.start(name or module, [sys.executable, '-m',
                                           f'rotation_control.nodes.{module}', '--ros-args',
                                           *ros_args])

    def stop_all(self):
        """SIGINT, then SIGKILL what is left; remove shm files of dead processes."""
        for proc in self.procs:
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
        deadline = time.monotonic() + 10
        for proc in self.procs:
            try:
                proc.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            proc.log_file.close()
        remove_stale(since=self.shm_before)


def log_text(proc):
    """The output of `proc` so far."""
    proc.log_file.flush()
    return proc.log_path.read_text(errors='replace')


def wait_for(predicate, timeout, period=0.05, what='condition'):
    """Poll `predicate` until true; raise AssertionError naming `what` after `timeout` [s]."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(period)
    raise AssertionError(f'timed out after {timeout} s waiting for {what}')


def launcher_pids(text):
    """{name: pid} from the launcher's '[launch] started NAME (pid N)' lines (last wins)."""
    return {m.group(1): int(m.group(2))
            for m in re.finditer(r'\[launch\] started (\S+) \(pid (\d+)\)', text)}


class Probe:
    """A node in its own rclpy context on `domain`, spun in a thread, recording messages.

    ``topics``: {key: (msg type, topic, qos)}; every message is kept as (wall time, msg).
    """

    def __init__(self, domain, topics, publishers=None):
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.node = rclpy.create_node(f'probe_{os.getpid()}_{next(_counter)}',
                                      context=self.context)
        self.messages = defaultdict(list)
        self.lock = threading.Lock()
        for key, (msg_type, topic, qos) in topics.items():
            self.node.create_subscription(msg_type, topic, self._recorder(key), _deep(qos))
        self.pubs = {key: self.node.create_publisher(t, topic, qos)
                     for key, (t, topic, qos) in (publishers or {}).items()}
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _recorder(self, key):
        def record(msg):
            with self.lock:
                self.messages[key].append((time.monotonic(), msg))
        return record

    def _spin(self):
        while self.context.ok() and not self._stop.is_set():
            try:
                self.executor.spin_once(timeout_sec=0.05)
            except Exception:  # context shut down under us
                return

    def get(self, key):
        """Copy of the (wall time, msg) list of `key`."""
        with self.lock:
            return list(self.messages[key])

    def latest(self, key):
        """The newest message of `key`, or None."""
        with self.lock:
            return self.messages[key][-1][1] if self.messages[key] else None

    def publish(self, key, msg):
        """Publish `msg` on the publisher `key`."""
        self.pubs[key].publish(msg)

    def close(self):
        """Stop spinning, then shut the context down.

        In that order: shutting the context down while the thread waits in the executor once hung
        rclpy's logging teardown for good.
        """
        self._stop.set()
        self.thread.join(timeout=2)
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        self.context.try_shutdown()


def _deep(qos):
    """`qos` with a reader history deep enough for a probe slower than the graph.

    A probe whose Python thread falls behind a fast lockstep graph still records every message;
    latched topics too (a depth-1 reader of /flight_plan/stage lost 'takeoff' to 'flight' on a
    loaded machine).
    """
    from rclpy.qos import QoSProfile
    return QoSProfile(history=qos.history, depth=max(qos.depth, 10000),
                      reliability=qos.reliability, durability=qos.durability)


def diagnostics_values(msg):
    """{key: value} of the first status of a DiagnosticArray ({} before the first one arrives)."""
    if msg is None or not msg.status:
        return {}
    return {kv.key: kv.value for kv in msg.status[0].values}
