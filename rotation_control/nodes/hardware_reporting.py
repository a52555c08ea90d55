# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""What the `hardware_interface` node reports: counters, timing, /diagnostics, tick statistics.

Its counters and timing figures, its /diagnostics status, and the tick statistics file written at
shutdown.

A mixin of :class:`~rotation_control.nodes.hardware_interface.HardwareInterface`.
"""
import json
import time

import numpy as np

from rotation_control.nodes import conversions as cv
from rotation_control.nodes.node_spin import diagnostic_array


class HardwareReporting:
    """Figures, /diagnostics and the stats file of the hardware interface."""

    def figures(self):
        """Counters and timing figures as plain data (for /diagnostics and the stats file)."""
        out = {'backend': self.p('backend'), 'mode': 'lockstep' if self.lockstep else 'free',
               'ticks': self.tick, 'command_source': self.source}
        out.update(sorted(self.counts.items()))
        if self.seen_command and self.reading is not None:
            wall = time.perf_counter() - self.wall_start
            sim = (self.reading.stamp_ns - self.sim_start) * 1e-9
            out['real_time_factor'] = sim / max(wall, 1e-9)
        if self.latency:
            lat = np.asarray(self.latency) * 1e3
            out['pipeline_latency_median_ms'] = float(np.median(lat))
            out['pipeline_latency_p99_ms'] = float(np.percentile(lat, 99))
        if not self.lockstep and self.counts['loop_ticks']:
            out['deadline_miss_rate'] = self.counts['deadline_misses'] / self.counts['loop_ticks']
        if self.plant is not None and not self.plant.simulated:
            out['driver'] = json.dumps(self.plant.driver.status(), default=str)
        return out

    def publish_diagnostics(self):
        """One /diagnostics status: level WARN on the safe command, ERROR in a driver fault."""
        if self.robot is None:
            return
        figures = self.figures()
        level, message = 'ok', 'controller commands applied'
        if self.source == 'safe':
            level, message = 'warn', 'no valid command: safe command (joint damping) applied'
        elif self.source == 'none':
            message = ('waiting for the first command' if self.armed or not self.seen_command
                       else f"arming: {self._in_time}/{self.p('arm_ticks')} commands in time")
        if self.loop_error:
            level, message = 'error', f'control loop stopped: {self.loop_error}'
        elif self.plant is not None and not self.plant.simulated:
            status = self.plant.driver.status()
            if status['level'] != 'ok':
                level = status['level']
                message = f"servo bus: {status['state']} {status['last_error']}"
        latched, self._latched = getattr(self, '_latched', None), None
        if latched is not None and level != 'error':
            level, message = latched[0], f'{latched[1]} (latched; now: {message})'
        stamp = cv.stamp(self.reading.stamp_ns) if self.reading is not None else cv.stamp(0)
        self.diag_pub.publish(diagnostic_array(stamp, 'hardware_interface: commands',
                                               self.p('backend'), level, message, figures))

    def _write_stats(self):
        path = self.p('stats_path') if self.robot is not None else ''
        if not path:
            return
        figures = self.figures()
        driver = figures.pop('driver', None)
        if driver is not None:      # the bus errors, retries and safe states counted since start
            status = json.loads(driver)
            figures['driver_counters'] = status.get('counters', {})
            figures['driver_transfer_errors'] = status.get('transfer_errors', [])
        if self.latency:
            figures['pipeline_latency_ms'] = [round(x * 1e3, 4) for x in self.latency]
        if self.step_walls:
            figures['step_wall_s'] = [round(x, 6) for x in self.step_walls]
        durations = getattr(self, 'tick_durations', None)
        if durations:
            figures['tick_duration_ms'] = [round(x * 1e3, 4) for x in durations]
        from rotation_control.nodes.node_spin import end_reason
        figures['end_reason'] = end_reason(self.loop_error)
        figures['sim_time'] = self.tick * getattr(self, 'dt', 0.0)
        figures['wall_time'] = time.monotonic() - self._created
        import os
        tmp = f'{path}.tmp'      # written whole, then renamed: a reader never sees half a file
        with open(tmp, 'w') as f:
            json.dump(figures, f)
        os.replace(tmp, path)
