# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""hardware_interface alone, with the test as its controller: lockstep, timeouts, bad commands.

A real node process on real DDS (loopback, a domain of its own); the test plays the controller.
"""
import math

import numpy as np
import pytest

from support.graph import (Probe, Processes, diagnostics_values, log_text, next_domain, stamp_of,
                           wait_for)

TIMEOUT = 0.4  # s, the node's command_timeout


@pytest.fixture(scope='module')
def hardware(tmp_path_factory):
    """(probe, process) of a lockstep MuJoCo hardware_interface holding `hold`'s pose."""
    from diagnostic_msgs.msg import DiagnosticArray
    from sensor_msgs.msg import JointState

    from rotation_control.nodes import qos
    domain = next_domain()
    procs = Processes(domain, tmp_path_factory.mktemp('hardware'))
    proc = procs.node('hardware_interface', '-p', f'command_timeout:={TIMEOUT}',
                      '-p', 'diagnostics_period:=0.2', '-p', 'safe_damping:=0.5')
    probe = Probe(domain, {
        'joints': (JointState, '/joint_states', qos.STATE),
        'applied': (JointState, '/hardware_interface/applied_command', qos.STATE),
        'diag': (DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS),
    }, publishers={'command': (JointState, '/joint_commands', qos.STATE)})
    try:
        wait_for(lambda: probe.latest('joints'), 60, what='/joint_states from hardware_interface')
        yield probe, proc
    finally:
        probe.close()
        procs.stop_all()


def command(msg, effort, names=None, stamp=None):
    """A JointState command for the tick of state `msg`."""
    from sensor_msgs.msg import JointState
    out = JointState()
    out.header.stamp = msg.header.stamp if stamp is None else stamp
    out.name = list(msg.name if names is None else names)
    out.effort = [float(x) for x in effort]
    return out


def answer(probe, effort_of=lambda m: np.zeros(len(m.name)), ticks=1):
    """Answer `ticks` ticks with valid commands; return the last state answered."""
    for _ in range(ticks):
        state = probe.latest('joints')
        probe.publish('command', command(state, effort_of(state)))
        wait_for(lambda: stamp_of(probe.latest('joints')) > stamp_of(state), 5,
                 what='the next tick after a valid command')
    return state


def applied_for(probe, stamp):
    for _, msg in reversed(probe.get('applied')):
        if stamp_of(msg) == stamp:
            return msg
    return None


def test_steps_only_when_the_tick_command_arrived(hardware):
    """Lockstep: each valid command advances simulated time by exactly one control period."""
    probe, _ = hardware
    state = answer(probe, ticks=3)
    after = probe.latest('joints')
    assert stamp_of(after) - stamp_of(state) == pytest.approx(1e9 / 60, abs=2)
    applied = applied_for(probe, stamp_of(state))
    assert applied is not None and np.allclose(applied.effort, 0.0)


def test_malformed_commands_are_rejected_counted_and_never_applied(hardware):
    """NaN, wrong joint count, unknown names, late stamps: rejected, counted, not applied."""
    probe, proc = hardware
    answer(probe)
    state = probe.latest('joints')
    tick = stamp_of(state)
    n = len(state.name)
    bad = [
        command(state, [math.nan] + [0.0] * (n - 1)),
        command(state, [0.1] * (n - 1), names=state.name[:-1]),
        command(state, [0.1] * n, names=['no_such_joint'] + list(state.name[1:])),
    ]
    late = command(state, [0.2] * n)
    late.header.stamp.nanosec = max(0, late.header.stamp.nanosec - 16_666_667)
    if late.header.stamp == state.header.stamp:
        late.header.stamp.sec -= 1
    for msg in bad + [late]:
        probe.publish('command', msg)
    # None of them may advance the tick; the timeout then applies the safe command instead.
    wait_for(lambda: stamp_of(probe.latest('joints')) > tick, 5 + TIMEOUT,
             what='the timeout to step the tick')
    applied = wait_for(lambda: applied_for(probe, tick), 2, what='the applied command')
    v = np.asarray(state.velocity)
    assert np.all(np.isfinite(applied.effort))
    np.testing.assert_allclose(applied.effort, np.clip(-0.5 * v, -10.6, 10.6), atol=1e-9)

    def counted():
        d = diagnostics_values(probe.latest('diag')) if probe.latest('diag') else {}
        keys = ('rejected_not_finite', 'rejected_wrong_count', 'rejected_unknown_names',
                'rejected_late')
        return d if all(int(d.get(k, 0)) >= 1 for k in keys) else None
    values = wait_for(counted, 5, what='rejection counters on /diagnostics')
    assert int(values['timeouts']) >= 1
    assert 'rejected command (not_finite)' in log_text(proc)


def test_timeout_falls_back_to_safe_command_and_resumes(hardware):
    """A missing command.

    Warning logged, safe command within one tick, WARN on /diagnostics, controller commands resume
    on the next valid command.
    """
    probe, proc = hardware
    answer(probe, effort_of=lambda m: np.full(len(m.name), 0.05), ticks=2)
    stalled = probe.latest('joints')
    wait_for(lambda: stamp_of(probe.latest('joints')) > stamp_of(stalled), 5 + TIMEOUT,
             what='a tick stepped by the timeout')
    applied = applied_for(probe, stamp_of(stalled))
    np.testing.assert_allclose(applied.effort, -0.5 * np.asarray(stalled.velocity), atol=1e-9)
    from diagnostic_msgs.msg import DiagnosticStatus
    warn = wait_for(lambda: next((m for _, m in reversed(probe.get('diag')) if m.status
                                  and m.status[0].level == DiagnosticStatus.WARN), None), 3,
                    what='a WARN status on /diagnostics')
    assert diagnostics_values(warn)['command_source'] == 'safe'
    assert 'applying the safe command' in log_text(proc)
    answer(probe, ticks=2)
    back = wait_for(lambda: diagnostics_values(probe.latest('diag')).get('command_source')
                    == 'controller' and probe.latest('diag'), 3, what='command_source controller')
    assert int(diagnostics_values(back)['resumes']) >= 1
    assert 'resuming the controller' in log_text(proc)


def test_free_running_loop_counts_deadlines_and_falls_back_on_stale_commands(tmp_path):
    """Free-running at 100 Hz: ticks at the rate with deadline accounting.

    The controller's commands apply while fresh and the safe command follows within 3 ticks when
    they stop.
    """
    import time

    from diagnostic_msgs.msg import DiagnosticArray
    from sensor_msgs.msg import JointState

    from rotation_control.nodes import qos
    domain = next_domain()
    procs = Processes(domain, tmp_path)
    proc = procs.node('hardware_interface', '-p', 'lockstep:=false', '-p', 'control_rate:=100.0',
                      '-p', 'diagnostics_period:=0.2', '-p', 'stale_ticks:=3',
                      '-p', 'realtime_priority:=50')  # a busy 2-core machine
    answering = {'on': True}
    probe = Probe(domain, {
        'joints': (JointState, '/joint_states', qos.STATE),
        'diag': (DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS),
    }, publishers={'command': (JointState, '/joint_commands', qos.STATE)})

    def controller(msg):  # answers each state as it arrives, like wbc_controller
        if answering['on']:
            probe.publish('command', command(msg, np.zeros(len(msg.name))))
    probe.node.create_subscription(JointState, '/joint_states', controller, qos.STATE)
    try:
        wait_for(lambda: probe.latest('joints'), 60, what='/joint_states')
        wait_for(lambda: diagnostics_values(probe.latest('diag')).get('command_source')
                 == 'controller', 10, what='controller commands applied')
        n0 = len(probe.get('joints'))
        time.sleep(1.0)
        # The loop's own schedule, from the stamps it put on its ticks (delivery is bursty on a
        # loaded machine, so the arrival rate says little).
        stamps = np.array([stamp_of(m) for _, m in probe.get('joints')[n0:]], dtype=float)
        rate = 1e9 / np.median(np.diff(stamps))
        assert rate == pytest.approx(100, rel=0.2)
        answering['on'] = False
        stopped = time.monotonic()
        safe = wait_for(lambda: next((m for t, m in probe.get('diag') if t > stopped and
                                      diagnostics_values(m).get('command_source') == 'safe'),
                                     None), 5, what='the safe command after commands stopped')
        values = diagnostics_values(safe)
        assert values['mode'] == 'free'
        assert int(values['last_fallback_ticks']) <= 3
        assert 0 <= float(values['deadline_miss_rate']) <= 1
        assert int(values['loop_ticks']) > 100
        print(f"free-running 100 Hz: {rate:.1f} Hz, deadline miss rate "
              f"{float(values['deadline_miss_rate']):.4f}")
        wait_for(lambda: 'applying the safe command' in log_text(proc), 10, what='the fallback in the log')
    finally:
        probe.close()
        procs.stop_all()


def _failed_start(tmp_path, *parameters):
    """Log of a hardware_interface started with `parameters` (name:=value).

    Which must exit non-zero (a launcher then takes the graph down).
    """
    procs = Processes(next_domain(), tmp_path)
    try:
        proc = procs.node('hardware_interface', *[a for p in parameters for a in ('-p', p)])
        assert proc.wait(timeout=60) != 0
        return log_text(proc)
    finally:
        procs.stop_all()


def test_dynamixel_backend_without_a_bus_fails_configure_with_a_clear_error(tmp_path):
    """backend dynamixel on a port that does not exist.

    Configure fails, the error names the port, and the process exits non-zero.
    """
    text = _failed_start(tmp_path, 'backend:=dynamixel',
                         'port:=/dev/rotation_control_no_such_port')
    assert 'configure failed' in text and '/dev/rotation_control_no_such_port' in text


def test_unknown_operating_mode_is_refused_naming_the_valid_ones(tmp_path):
    """`operating_mode:=position` (not a mode the driver runs).

    The node refuses to start and names the valid modes, before any port is opened.
    """
    text = _failed_start(tmp_path, 'backend:=dynamixel', 'operating_mode:=position')
    assert "operating_mode 'position'" in text, text[-2000:]
    assert 'current, current_based_position' in text


def test_integer_for_a_float_parameter_is_taken_as_a_float(tmp_path):
    """`-p control_rate:=50` (an integer where the default is 50.0) starts the nodes.

    The hardware ticks at 50 Hz, and estimator and supervisor given integers run the tick.
    """
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String

    from rotation_control.nodes import qos
    domain = next_domain()
    procs = Processes(domain, tmp_path)
    hardware = procs.node('hardware_interface', '-p', 'control_rate:=50', '-p',
                          'command_timeout:=1', '-p', 'safe_damping:=1', '-p',
                          'diagnostics_period:=1')
    others = [procs.node('state_estimator', '-p', 'ground_truth:=true', '-p', 'flight_accel:=2',
                         '-p', 'use_sim_time:=true'),
              procs.node('contact_supervisor', '-p', 'control_rate:=50', '-p', 'touch_height:=0',
                         '-p', 'use_sim_time:=true')]
    probe = Probe(domain, {'joints': (JointState, '/joint_states', qos.STATE),
                           'active': (String, '/active_contacts', qos.STATE)},
                  publishers={'command': (JointState, '/joint_commands', qos.STATE)})
    try:
        wait_for(lambda: probe.latest('joints'), 60, what='/joint_states')
        first = answer(probe, ticks=3)
        assert stamp_of(probe.latest('joints')) - stamp_of(first) == 20_000_000  # 1/50 s
        wait_for(lambda: probe.latest('active'), 60, what='/active_contacts from the supervisor')
        for proc in (hardware, *others):
            assert proc.poll() is None, log_text(proc)[-2000:]
    finally:
        probe.close()
        procs.stop_all()


def test_parameters_take_integers_for_floats_and_refuse_other_types():
    """Parameters.

    An integer override of a float parameter reads as a float, and so does an integer set later; a
    string or a bool is refused; other parameters keep their type.
    """
    import rclpy
    from rclpy.context import Context
    from rclpy.parameter import Parameter

    from rotation_control.nodes.node_spin import Parameters
    context = Context()
    rclpy.init(context=context, domain_id=next_domain())
    try:
        node = rclpy.create_node('parameters_test', context=context, parameter_overrides=[
            Parameter('rate', value=60), Parameter('ticks', value=3)])
        p = Parameters(node, {'rate': (30.0, 'a rate [Hz]'), 'ticks': (1, 'a count'),
                              'name': ('x', 'a name')})
        assert p('rate') == 60.0 and isinstance(p('rate'), float)
        assert p('ticks') == 3 and p('name') == 'x'
        assert node.set_parameters([Parameter('rate', value=120)])[0].successful
        assert p('rate') == 120.0 and isinstance(p('rate'), float)
        for bad in ('fast', True):
            assert not node.set_parameters([Parameter('rate', value=bad)])[0].successful
        assert p('rate') == 120.0
        node.destroy_node()
    finally:
        context.try_shutdown()
