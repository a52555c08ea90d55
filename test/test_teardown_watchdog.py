# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The bound on a node process's teardown, while a native call holds the GIL.

Real processes: the hang is a C call made with the GIL held (ctypes.PyDLL keeps it), as rclpy's
endpoint deletion is when Fast DDS deadlocks (eProsima/Fast-DDS#6502); a node process runs on
real DDS (loopback, a domain of its own).
"""
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from support.graph import next_domain, ros_env

HANG = 'import ctypes; ctypes.PyDLL(None).sleep(600)'   # a native call holding the GIL


def _python(code):
    return subprocess.run([sys.executable, '-c', textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=60, env=ros_env(next_domain()))


@pytest.mark.parametrize('code', [0, 3])
def test_exits_with_its_code_while_the_gil_is_held(code):
    """Armed, then a GIL-holding hang: the process exits with the code, says why, shows stacks."""
    done = _python(f"""
        from rotation_control.teardown_watchdog import exit_after
        exit_after(0.5, {code}, 'hung in the test')
        {HANG}
        """)
    assert done.returncode == code, done.stderr
    assert 'hung in the test' in done.stderr
    assert 'most recent call first' in done.stderr   # faulthandler's stacks
    assert '<string>' in done.stderr


def test_cancelled_watchdog_lets_the_process_go_on():
    """Cancelled: the process lives past the limit and exits with its own code, silently."""
    done = _python("""
        import sys, time
        from rotation_control.teardown_watchdog import exit_after
        exit_after(0.3, 0, 'should not appear').cancel()
        time.sleep(1.0)
        print('went on')
        sys.exit(5)
        """)
    assert done.returncode == 5, done.stderr
    assert 'went on' in done.stdout
    assert 'should not appear' not in done.stderr
    assert 'most recent call first' not in done.stderr


def test_percent_in_the_reason_is_not_a_format():
    """warnx takes the reason as its format: a '%' in it must not read stray arguments."""
    done = _python(f"""
        from rotation_control.teardown_watchdog import exit_after
        exit_after(0.3, 0, 'at 100% %s %n')
        {HANG}
        """)
    assert done.returncode == 0, done.stderr
    assert 'at 100percent percents percentn' in done.stderr


def test_node_process_whose_dds_teardown_hangs_exits_cleanly(tmp_path):
    """run_node: SIGINT, the node closes, DDS teardown hangs holding the GIL; exit 0, logged."""
    script = tmp_path / 'hanging_node.py'
    script.write_text(textwrap.dedent(f"""
        import sys
        from rclpy.node import Node
        from rotation_control.nodes.node_spin import run_node

        class Hanging(Node):
            def __init__(self):
                super().__init__('hanging')
                self.get_logger().info('up')

            def close(self):
                print('closed', flush=True)

            def destroy_node(self):
                {HANG}

        sys.exit(run_node(Hanging, ['hanging']))
        """))
    env = ros_env(next_domain())
    proc = subprocess.Popen([sys.executable, str(script)], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        lines = []
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            lines.append(line)
            if 'up' in line or not line:
                break
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=60)
        out = ''.join(lines) + proc.stdout.read()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert code == 0, out
    assert 'closed' in out
    assert 'hanging: DDS teardown unfinished after' in out
    assert 'eProsima/Fast-DDS#6502' in out
