# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Bus faults end to end: the servo_bringup graph on the emulator with MuJoCo, one fault at a time.

One bring-up for the module (emulator with ``--physics mujoco`` and a ``--fault-file``, the real
graph with the real dynamixel-sdk, a probe recording every /diagnostics message); each test then
appends one fault to the fault file and checks, in a few seconds:

- /diagnostics shows ERROR with the driver in the safe state (published on entry, so a safe
  state shorter than the 1 s diagnostics period is seen too),
- torque goes off (the safe state; a hardware error's servo turns its own torque off),
- the driver recovers, and the status then says "recovered from: <cause>", not a stale failure,
- no process of the graph died.

At the end: nothing non-finite or beyond an effort limit reached the simulated robot and no servo
refused a write for a value out of its limits; SIGINT stops the graph with exit 0, and the
hardware node's statistics say how the run ended.
"""
import json
import signal
import sys
import time

import numpy as np
import pytest

from support.graph import Probe, Processes, log_text, next_domain, wait_for
from support.servo_bus import RATE, read_lines, servo_config, start_emulator

STARTUP = 120          # s: emulator and the graph's Python processes importing, on 2 busy cores
SETTLE = 2.0           # s of controlled standing before the first fault
FAULT_SERVO = 5
# arm_ticks:=5 (the graph's default is 60 in a row): at a load average of 20 on the 2 shared
# cores, 60 commands in time in a row never came within minutes (test_servo_bringup's fixture
# times out so on main too); the faults, not arming, are what this module tests.
PER_FAULT = 60         # s: generous bound for one fault's detection and recovery under load

FAULTS = {   # test id: (lines appended to the fault file, what the driver's safe state says)
    'drop': (['drop:30'], 'failed ticks in a row (missing_reply)'),
    'corrupt': (['corrupt:30'], 'failed ticks in a row'),
    'overload': ([f'overload@{FAULT_SERVO}'], 'OVERLOAD'),
    'overheating': ([f'overheating@{FAULT_SERVO}'], 'OVERHEATING'),
    'voltage': ([f'voltage@{FAULT_SERVO}'], 'INPUT_VOLTAGE'),
    'encoder': ([f'encoder@{FAULT_SERVO}'], 'MOTOR_ENCODER'),
    'electrical_shock': ([f'electrical_shock@{FAULT_SERVO}'], 'ELECTRICAL_SHOCK'),
    'persistent': ([f'overload@{FAULT_SERVO}:persistent'], 'OVERLOAD'),
    'vanish': (['vanish:1.0'], 'failed ticks in a row (port_lost)'),
}


def _topics():
    from diagnostic_msgs.msg import DiagnosticArray

    from rotation_control.nodes import qos
    return {'diag': (DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS)}


def _status(msg):
    s = msg.status[0]
    values = {kv.key: kv.value for kv in s.values}
    driver = json.loads(values['driver']) if 'driver' in values else {}
    return s.level, s.message, driver


@pytest.fixture(scope='module')
def graph(tmp_path_factory):
    """Emulator + servo_bringup (stand, current mode), standing SETTLE s; yields a handle."""
    tmp = tmp_path_factory.mktemp('fault_matrix')
    link, sim_stats, hw_stats = tmp / 'ttyDXL', tmp / 'emulator.jsonl', tmp / 'hardware.json'
    fault_file = tmp / 'faults.txt'
    fault_file.write_text('')
    servos = servo_config(tmp)
    domain = next_domain()
    procs = Processes(domain, tmp)
    probe = None
    try:
        emulator = start_emulator(procs, link, sim_stats, servos, STARTUP,
                                  '--fault-file', str(fault_file))
        probe = Probe(domain, _topics())
        launcher = procs.start('launch', [
            sys.executable, '-m', 'rotation_control.cli', 'launch', 'servo_bringup',
            f'port:={link}', 'baud:=4000000', f'servo_config:={servos}', 'behavior:=stand',
            'operating_mode:=current', f'control_rate:={RATE}',
            'composed:=true', 'arm_ticks:=5', 'stale_ticks:=30', f'stats_path:={hw_stats}'])

        def standing():
            assert launcher.poll() is None, log_text(launcher)[-3000:]
            sim = read_lines(sim_stats)
            controlled = [s for s in sim if any(s['tau'])]
            return controlled and controlled[-1]['t'] - controlled[0]['t'] >= SETTLE

        wait_for(standing, STARTUP + 30, period=0.25, what=f'{SETTLE} s of standing ({tmp})')
        handle = {'procs': procs, 'probe': probe, 'launcher': launcher, 'emulator': emulator,
                  'fault_file': fault_file, 'sim_stats': sim_stats, 'hw_stats': hw_stats,
                  'tmp': tmp}
        yield handle
    finally:
        if probe is not None:
            probe.close()
        procs.stop_all()


def _inject(graph, line):
    with open(graph['fault_file'], 'a') as f:
        f.write(line + '\n')
    wait_for(lambda: f'injected {line}' in log_text(graph['emulator']), 10,
             what=f'the emulator to inject {line}')


def _diag_after(graph, since):
    return [(t, *_status(m)) for t, m in graph['probe'].get('diag') if t >= since]


def test_no_fault_no_error(graph):
    """Before any injected fault: no CRC error, no missing reply, no failed tick; /diagnostics OK.

    As shipped the graph's tick path and the emulator run at SCHED_FIFO with the heap frozen, and
    the reply timeout covers twice the latency measured so (docs/design/servo_bus.md): then not
    one transfer may need a retry. Where SCHED_FIFO is refused (no CAP_SYS_NICE or rtprio limit)
    a reply can come after the timeout on a loaded machine: a retried transfer now and then is
    tolerated there (counted, not a warning: DriverSettings.warn_retries). The 10-minute figures
    under CPU hogs are in docs/measurements/bus_soak.md.
    """
    from diagnostic_msgs.msg import DiagnosticStatus

    from rotation_control.realtime_priority import fifo_permitted
    wait_for(lambda: graph['probe'].get('diag'), 10, what='/diagnostics')
    level, message, driver = _status(graph['probe'].latest('diag'))
    counters = driver['counters']
    print(f'before faults: {level!r} {message}; counters {counters}')
    assert not {k: v for k, v in counters.items()
                if k in ('crc_error', 'failed_ticks', 'safe_state_entries')}, counters
    if fifo_permitted(60):
        assert not counters.get('missing_reply') and not counters.get('retries'), counters
    else:
        assert counters.get('retries', 0) <= 3, counters
    assert level == DiagnosticStatus.OK, message


@pytest.mark.parametrize('kind', list(FAULTS))
def test_fault(graph, kind):
    """Inject one fault.

    ERROR on /diagnostics in the safe state (torque off), recovery with the cause named, no process
    died.
    """
    from diagnostic_msgs.msg import DiagnosticStatus
    lines, cause = FAULTS[kind]
    launcher = graph['launcher']
    start = time.monotonic()
    before = _status(graph['probe'].latest('diag'))[2]['counters']
    for line in lines:
        _inject(graph, line)

    def error_seen():
        assert launcher.poll() is None, log_text(launcher)[-3000:]
        return [d for d in _diag_after(graph, start)
                if d[1] == DiagnosticStatus.ERROR and d[3].get('state') == 'safe']

    errors = wait_for(error_seen, PER_FAULT, period=0.1, what=f'ERROR on /diagnostics ({kind})')
    t_error, _, message, driver = errors[0]
    print(f'{kind}: ERROR after {t_error - start:.2f} s: {message}')
    assert cause in message, message
    assert driver['counters'].get('safe_state_entries', 0) > before.get('safe_state_entries', 0)
    if kind == 'persistent':     # the fault stays: so does the safe state, through reboots
        time.sleep(2.0)
        level, message, driver = _status(graph['probe'].latest('diag'))
        print(f'persistent, 2 s later: {message}; reboots {driver["counters"].get("reboots")}')
        assert driver['state'] == 'safe' and level == DiagnosticStatus.ERROR
        _inject(graph, f'clear@{FAULT_SERVO}')

    def recovered():
        assert launcher.poll() is None, log_text(launcher)[-3000:]
        return [d for d in _diag_after(graph, t_error)
                if d[3].get('state') == 'active'
                and d[3]['counters'].get('recoveries', 0) > before.get('recoveries', 0)]

    back = wait_for(recovered, PER_FAULT, period=0.1, what=f'recovery from {kind}')
    t_back, level, message, driver = back[0]
    print(f'{kind}: recovered after {t_back - start:.2f} s: level {level!r}, {message}')
    assert level != DiagnosticStatus.ERROR
    assert 'reconnect failed' not in message and 'failed:' not in message
    assert 'recovered from' in message or level == DiagnosticStatus.OK, message
    # torque came back on: the simulated robot is being driven again
    n = len(read_lines(graph['sim_stats']))
    wait_for(lambda: len(read_lines(graph['sim_stats'])) > n + 5, 30,
             what='bus writes after the recovery')
    assert read_lines(graph['sim_stats'])[-1]['torque_on'] == 21


def test_nothing_out_of_limits_reached_the_bus(graph):
    """Through every fault.

    Every torque applied to the simulated robot finite and within the effort limits; no servo
    refused a write for a value beyond its limits (checked at exit in
    test_graph_recording_says_how_it_ended).
    """
    from rotation_control.model import RobotModel
    from rotation_control.servo import units
    from rotation_control.servo.config import load_bus_config
    robot = RobotModel.load()
    sim = read_lines(graph['sim_stats'])
    tau = np.array([s['tau'] for s in sim])            # robot.joint_names order
    assert np.all(np.isfinite(tau)) and tau.shape[1] == robot.na
    # one Goal Current count of quantisation: a torque clipped to the limit rounds to the
    # nearest count, up to half a count (about 0.002 N m) above the URDF effort
    count = {j.name: abs(units.current_to_torque(1, j.model)) for j in load_bus_config().joints}
    slack = np.array([count[n] for n in robot.joint_names])
    excess = np.abs(tau) - robot.effort_limit
    print(f'{len(sim)} steps; largest |tau| - effort limit {excess.max():+.4f} N m '
          f'(one current count: {slack.min():.4f}..{slack.max():.4f} N m)')
    assert np.all(excess <= slack)


def test_graph_recording_says_how_it_ended(graph):
    """SIGINT: the launcher exits 0 (every process cleanly).

    The hardware node's statistics file is whole and says interrupted: SIGINT; the emulator refused
    no out-of-limit write.
    """
    launcher, emulator = graph['launcher'], graph['emulator']
    launcher.send_signal(signal.SIGINT)
    code = launcher.wait(timeout=60)
    text = log_text(launcher)
    assert code == 0, text[-3000:]
    assert 'Traceback' not in text
    stats = json.loads(graph['hw_stats'].read_text())
    print(f"hardware stats: end_reason {stats['end_reason']}, {stats['ticks']} ticks, "
          f"{stats['sim_time']:.2f} s, wall {stats['wall_time']:.1f} s")
    assert stats['end_reason'] == 'interrupted: SIGINT'
    assert stats['ticks'] > 0 and stats['wall_time'] > 0
    emulator.send_signal(signal.SIGINT)
    emulator.wait(timeout=30)
    last = [line for line in log_text(emulator).splitlines() if 'writes refused' in line][-1]
    print(last)
    assert 'DATA_LIMIT' not in last and 'DATA_RANGE' not in last
