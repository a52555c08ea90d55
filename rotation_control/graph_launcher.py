# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The launcher of ``rotation-control launch``: starts, watches and stops a resolved graph.

Not in the paper. It starts the processes :meth:`rotation_control.launch_graph.Graph.resolve`
gives, as ``ros2 launch`` starts the same graph file's (``launch/<name>.launch.py``): one
parameters file per process, its remappings, respawn, the SCHED_FIFO priority a process asks
for (in ``$ROTATION_CONTROL_REALTIME_PRIORITY``, applied by the process once started). It
forwards SIGINT (and SIGTERM) to every process for a clean shutdown, escalates to SIGTERM and
SIGKILL after timeouts, respawns the processes marked so, and exits non-zero when a process dies
on its own. Children run in their own session so a terminal's Ctrl-C reaches only the launcher,
and are killed if the launcher dies.
"""
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import yaml

from rotation_control.launch_graph import command_line
from rotation_control.realtime_priority import ENV as REALTIME_ENV


def _die_with_parent():
    """Child pre-exec: own session, and SIGTERM when the launcher dies (Linux)."""
    os.setsid()
    try:
        import ctypes
        ctypes.CDLL('libc.so.6', use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


class Launcher:
    """Start, watch and stop the processes of a resolved graph.

    Args:
        specs: ProcessSpecs (from :meth:`Graph.resolve`).
        env: environment of the children (default: this process's).
        log: callable(str) for the launcher's own lines (default: print to stdout).
        sigint_timeout: time after SIGINT before SIGTERM [s]; sigterm_timeout: then SIGKILL [s].
    """

    def __init__(self, specs, env=None, log=None, sigint_timeout=8.0, sigterm_timeout=3.0,
                 output=None):
        self.specs = specs
        self.env = dict(os.environ if env is None else env)
        self.log = log or (lambda line: print(line, flush=True))
        self.output = output or sys.stdout
        self.sigint_timeout, self.sigterm_timeout = sigint_timeout, sigterm_timeout
        self.tmp = tempfile.TemporaryDirectory(prefix='rotation_control_launch_')
        self.procs = {}  # name -> Popen
        self.exit_codes = {}
        self.died = []
        self.stopping = threading.Event()
        self._respawn_at = {}
        self._lock = threading.Lock()

    def _params_file(self, spec):
        path = Path(self.tmp.name) / f'{spec.name}.yaml'
        with open(path, 'w') as f:
            yaml.safe_dump(spec.params_document(), f, sort_keys=False)
        return path

    def start(self):
        """Start every process (skipping optional ones not installed)."""
        from rotation_control.nodes.dds_shm import snapshot
        self._shm_before = snapshot()
        for spec in self.specs:
            argv = command_line(spec, self._params_file(spec))
            if argv is None:
                self.log(f'[launch] skipping {spec.name}: package {spec.package} not installed')
                continue
            self._spawn(spec, argv)
        return self

    def _spawn(self, spec, argv):
        env = dict(self.env, ROTATION_CONTROL_NODE_PROCESS='1')   # quiet stop while importing
        env.pop(REALTIME_ENV, None)
        if spec.realtime_priority:   # the process promotes its threads once it has started
            env[REALTIME_ENV] = str(spec.realtime_priority)
        proc = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                preexec_fn=_die_with_parent)
        with self._lock:
            self.procs[spec.name] = proc
        spec._argv = argv
        threading.Thread(target=self._pump, args=(spec.name, proc), daemon=True).start()
        self.log(f'[launch] started {spec.name} (pid {proc.pid})')

    def _pump(self, name, proc):
        for raw in proc.stdout:
            line = raw.decode(errors='replace').rstrip('\n')
            try:
                self.output.write(f'[{name}] {line}\n')
                self.output.flush()
            except ValueError:  # output closed at exit
                return

    def poll(self):
        """Check the processes once: respawn or record deaths. Returns False once one died."""
        now = time.monotonic()
        for spec in self.specs:
            proc = self.procs.get(spec.name)
            if proc is None:
                if spec.name in self._respawn_at and now >= self._respawn_at[spec.name]:
                    del self._respawn_at[spec.name]
                    self.log(f'[launch] respawning {spec.name}')
                    self._spawn(spec, spec._argv)
                continue
            code = proc.poll()
            if code is None or self.stopping.is_set():
                continue
            with self._lock:
                del self.procs[spec.name]
            self.exit_codes[spec.name] = code
            if spec.respawn:
                self.log(f'[launch] {spec.name} exited (code {code}); respawning in '
                         f'{spec.respawn_delay:g} s')
                self._respawn_at[spec.name] = now + spec.respawn_delay
            else:
                self.log(f'[launch] {spec.name} died (exit code {code}); shutting down the graph')
                self.died.append(spec.name)
        return not self.died

    def stop(self, sig=signal.SIGINT):
        """Send `sig` to every process, escalate after the timeouts; return {name: code}."""
        self.stopping.set()
        with self._lock:
            procs = dict(self.procs)
        for name, proc in procs.items():
            if proc.poll() is None:
                proc.send_signal(sig)
        for timeout, escalate in ((self.sigint_timeout, signal.SIGTERM),
                                  (self.sigterm_timeout, signal.SIGKILL)):
            deadline = time.monotonic() + timeout
            while time.monotonic() < deadline and any(p.poll() is None for p in procs.values()):
                time.sleep(0.05)
            for name, proc in procs.items():
                if proc.poll() is None:
                    self.log(f'[launch] {name} did not exit; sending {escalate.name}')
                    proc.send_signal(escalate)
        for name, proc in procs.items():
            self.exit_codes[name] = proc.wait()
        self.tmp.cleanup()
        from rotation_control.nodes.dds_shm import remove_stale
        remove_stale(since=getattr(self, '_shm_before', None))  # left by killed processes
        return {n: self.exit_codes[n] for n in procs}

    def run(self):
        """Start, watch until SIGINT/SIGTERM or a death, stop; return the exit code."""
        interrupted = threading.Event()

        def handler(signum, frame):
            interrupted.set()

        old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            self.start()
            while not interrupted.is_set() and self.poll():
                interrupted.wait(0.1)
        finally:
            codes = self.stop()
            for s, h in old.items():
                signal.signal(s, h)
        unclean = {n: c for n, c in codes.items() if c != 0}
        if self.died:
            return 1
        if unclean:
            self.log(f'[launch] processes exited uncleanly: {unclean}')
            return 1
        self.log('[launch] every process exited cleanly')
        return 0
