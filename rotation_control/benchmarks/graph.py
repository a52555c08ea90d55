# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench graph`: the node graph's timing with real processes and real DDS.

Three runs of sim_roll (MuJoCo, loopback DDS, a domain of its own), each measured by the
hardware node itself and written to its statistics file at exit:

* lockstep at 60 Hz, one process per node: the per-tick pipeline latency (state published by the
  hardware -> estimator -> supervisor -> controller -> command back at the hardware) and the
  real-time factor (simulated time over wall time, from the first command to shutdown; and over
  the first 10 s of simulated time alone, the forward roll's test window: a long run of the roll
  ends lying on the ground after about 15 s, where both supervisor passes solve every tick);
* the same composed in one process (``composed:=true``: hardware, estimator, supervisor,
  controller and behavior manager; per-tick messages handed over in-process);
* free-running at 200 Hz: the deadline-miss rate of the fixed-rate loop, and how often the
  controller's command was fresh enough to apply (else the safe command); with the whole graph
  (one process per node, and composed in one process), with the hardware node alone, and with
  the whole graph and the loop thread at SCHED_FIFO.

``ROTATION_CONTROL_EXECUTOR`` and ``ROTATION_CONTROL_INTRA_PROCESS`` (see
:mod:`rotation_control.nodes.node_spin`) reach the nodes, to compare executors; the figures name
the ones used.

Targets: lockstep >= 5x real time at 60 Hz; fewer than 0.5 % missed deadlines at 200 Hz.
"""
import json
import os
import tempfile
import time
from pathlib import Path

from rotation_control.benchmarks.timing import summarize

NAME = 'graph'
HELP = 'node graph: lockstep pipeline latency and real-time factor, 200 Hz deadline misses'
LOCKSTEP_TARGET = 5.0      # x real time
FIRST_SECONDS = 10.0       # s of simulated time: the forward roll's test window
MISS_RATE_TARGET = 0.005   # fraction of ticks
LOCKSTEP_RATE = 60.0       # Hz, the lockstep runs' control rate (the figures' lockstep_60hz*)


def add_arguments(parser):
    """Options of the benchmark."""
    parser.add_argument('--duration', type=float, default=8.0,
                        help='wall time measured per run, after start-up [s]')
    parser.add_argument('--behavior', default='hold', help='behavior the graph runs')
    parser.add_argument('--startup-timeout', type=float, default=120.0,
                        help='longest wait for a run to start ticking [s]')
    parser.add_argument('--realtime-priority', type=int, default=50,
                        help='SCHED_FIFO priority of the hardware loop in the last run')
    parser.add_argument('--domain', type=int, default=None,
                        help='ROS_DOMAIN_ID of the runs (default: from the process id)')


class _StageProbe:
    """Receive times of one tick's messages along the pipeline, on this process's clock."""

    TOPICS = (('joint_states', '/joint_states'), ('odom', '/odom'),
              ('active_contacts', '/active_contacts'), ('joint_commands', '/joint_commands'))

    def __init__(self, domain):
        import threading

        import rclpy
        from nav_msgs.msg import Odometry
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from sensor_msgs.msg import JointState
        from std_msgs.msg import String

        from rotation_control.nodes import qos
        from rotation_control.nodes.conversions import parse_stamped_json, stamp_ns
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.node = rclpy.create_node(f'bench_probe_{os.getpid()}', context=self.context)
        self.times = {key: {} for key, _ in self.TOPICS}
        types = {'joint_states': JointState, 'odom': Odometry, 'active_contacts': String,
                 'joint_commands': JointState}
        for key, topic in self.TOPICS:
            if key == 'active_contacts':
                def stamp_of(m):
                    return parse_stamped_json(m)[0]
            else:
                def stamp_of(m):
                    return stamp_ns(m.header.stamp)
            self.node.create_subscription(
                types[key], topic,
                lambda m, k=key, s=stamp_of: self.times[k].setdefault(s(m), time.perf_counter()),
                qos.STATE)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _spin(self):
        while self.context.ok() and not self._stop.is_set():
            try:
                self.executor.spin_once(timeout_sec=0.05)
            except Exception:  # the context was shut down
                return

    def close(self):
        """Stop; return the median time of each stage [ms] over ticks seen on every topic."""
        self._stop.set()   # stop spinning first: a shutdown under a waiting executor can hang
        self.thread.join(timeout=2)
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        self.context.try_shutdown()
        keys = [k for k, _ in self.TOPICS]
        common = set.intersection(*(set(self.times[k]) for k in keys))
        stages = {}
        for a, b in zip(keys, keys[1:]):
            d = [self.times[b][s] - self.times[a][s] for s in common]
            stages[f'{a}_to_{b}'] = summarize(d)
        stages['ticks_seen'] = len(common)
        return stages


def _run_graph(assignments, duration, startup_timeout, domain, only=None, probe=False):
    from rotation_control.graph_launcher import Launcher
    from rotation_control.launch_graph import Graph
    stats = Path(tempfile.mkdtemp(prefix='rotation_control_bench_')) / 'stats.json'
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               MUJOCO_GL=os.environ.get('MUJOCO_GL', 'egl'))
    lines = []
    specs = Graph.load('sim_roll').resolve({**assignments, 'stats_path': str(stats)})
    if only is not None:
        specs = [s for s in specs if s.name in only]
    launcher = Launcher(specs, env=env, log=lines.append, output=LineSink(lines))
    launcher.start()
    try:
        deadline = time.monotonic() + startup_timeout
        while not any('[hardware_interface]: active' in ln for ln in lines):
            if time.monotonic() > deadline or not launcher.poll():
                raise RuntimeError('the graph did not start:\n' + '\n'.join(lines[-30:]))
            time.sleep(0.1)
        stage_probe = _StageProbe(domain) if probe else None
        cpu0 = _cpu_seconds(launcher)
        time.sleep(duration)
        cpu1 = _cpu_seconds(launcher)
        stages = stage_probe.close() if stage_probe else None
    finally:
        codes = launcher.stop()
    figures = json.loads(stats.read_text())
    if stages is not None:
        figures['stages'] = stages
    figures['exit_codes'] = codes
    ticks = max(1, figures.get('loop_ticks') or figures.get('ticks', 0))
    figures['cpu_ms_per_tick'] = {name: round((cpu1[name] - cpu0[name]) * 1e3 / ticks, 3)
                                  for name in cpu1 if name in cpu0}
    return figures


def _cpu_seconds(launcher):
    """{process name: user + system CPU time [s]} from /proc (Linux)."""
    out = {}
    tick = os.sysconf('SC_CLK_TCK')
    for name, proc in dict(launcher.procs).items():
        try:
            fields = Path(f'/proc/{proc.pid}/stat').read_text().rsplit(')', 1)[1].split()
            out[name] = (int(fields[11]) + int(fields[12])) / tick
        except (OSError, IndexError, ValueError):
            pass
    return out


class LineSink:
    """File-like sink collecting the children's output lines."""

    def __init__(self, lines):
        self.lines = lines

    def write(self, text):
        """Keep each non-empty line written."""
        self.lines.extend(t for t in text.splitlines() if t)

    def flush(self):
        """Nothing buffered."""


def _lockstep_figures(stats, rate=LOCKSTEP_RATE):
    latency = [x * 1e-3 for x in stats.get('pipeline_latency_ms', [])]
    walls = stats.get('step_wall_s', [])
    ticks = int(FIRST_SECONDS * rate)
    first = (FIRST_SECONDS / (walls[ticks] - walls[0])) if len(walls) > ticks else None
    return {
        'real_time_factor': stats.get('real_time_factor', 0.0),
        f'real_time_factor_first_{FIRST_SECONDS:g}_s': first,
        'ticks': stats.get('ticks', 0),
        'safe_ticks': stats.get('ticks_safe', 0),
        'pipeline_latency': summarize(latency),
        'cpu_ms_per_tick': stats['cpu_ms_per_tick'],
        'clean_exit': all(c == 0 for c in stats['exit_codes'].values()),
        'exit_codes': stats['exit_codes'],
    }


def run(args):
    """Run the three graphs; return their figures and whether the targets are met."""
    domain = args.domain if args.domain is not None else 1 + os.getpid() % 100
    load_before = os.getloadavg()[0]   # the machine before our runs (they load it themselves)
    common = {'behavior': args.behavior, 'command_timeout': '0.25'}
    stepped = {**common, 'control_rate': f'{LOCKSTEP_RATE:g}'}
    separate = _run_graph(stepped, args.duration, args.startup_timeout, domain)
    composed = _run_graph({**stepped, 'composed': 'true'}, args.duration,
                          args.startup_timeout, domain)
    free = _run_graph({**common, 'control_rate': '200', 'lockstep': 'false'}, args.duration,
                      args.startup_timeout, domain)
    free_composed = _run_graph({**common, 'control_rate': '200', 'lockstep': 'false',
                                'composed': 'true'}, args.duration, args.startup_timeout, domain)
    staged = _run_graph(stepped, args.duration, args.startup_timeout, domain, probe=True)
    alone = _run_graph({**common, 'control_rate': '200', 'lockstep': 'false'}, args.duration,
                       args.startup_timeout, domain, only=('hardware_interface',))
    realtime = _run_graph({**common, 'control_rate': '200', 'lockstep': 'false',
                           'realtime_priority': str(args.realtime_priority)}, args.duration,
                          args.startup_timeout, domain)
    free_figures = _free_figures(free)
    free_composed_figures = _free_figures(free_composed)
    realtime_figures = _free_figures(realtime)
    alone_figures = _free_figures(alone)
    lockstep = _lockstep_figures(separate)
    lockstep_composed = _lockstep_figures(composed)
    best = max(lockstep['real_time_factor'], lockstep_composed['real_time_factor'])
    from rotation_control.nodes.node_spin import executor_kind, intra_process
    return {
        'behavior': args.behavior,
        'cpu_count': os.cpu_count(),
        'load_average_1min_before': load_before,
        'load_average_1min': os.getloadavg()[0],
        'executor': executor_kind(),
        'intra_process': intra_process(),
        'lockstep_60hz': lockstep,
        'lockstep_60hz_composed': lockstep_composed,
        'lockstep_60hz_stages_seen_by_a_probe': staged['stages'],
        'free_running_200hz': free_figures,
        'free_running_200hz_composed': free_composed_figures,
        'free_running_200hz_hardware_alone': alone_figures,
        f'free_running_200hz_sched_fifo_{args.realtime_priority}': realtime_figures,
        'targets': {
            'lockstep_real_time_factor': LOCKSTEP_TARGET,
            'lockstep_met': best >= LOCKSTEP_TARGET,
            f'lockstep_met_first_{FIRST_SECONDS:g}_s': max(
                (f[f'real_time_factor_first_{FIRST_SECONDS:g}_s'] or 0.0)
                for f in (lockstep, lockstep_composed)) >= LOCKSTEP_TARGET,
            'deadline_miss_rate': MISS_RATE_TARGET,
            'deadline_met': min(free_figures['deadline_miss_rate'],
                                free_composed_figures['deadline_miss_rate'],
                                realtime_figures['deadline_miss_rate']) < MISS_RATE_TARGET,
        },
    }


def _free_figures(free):
    loop_ticks = max(1, free.get('loop_ticks', 0))
    return {
        'rate_hz': 200.0,
        'loop_ticks': free.get('loop_ticks', 0),
        'deadline_misses': free.get('deadline_misses', 0),
        'deadline_miss_rate': free.get('deadline_misses', 0) / loop_ticks,
        'controller_ticks_fraction': free.get('ticks_controller', 0) / loop_ticks,
        'tick_duration': summarize([x * 1e-3 for x in free.get('tick_duration_ms', [])]),
        'cpu_ms_per_tick': free['cpu_ms_per_tick'],
        'clean_exit': all(c == 0 for c in free['exit_codes'].values()),
        'exit_codes': free['exit_codes'],
    }
