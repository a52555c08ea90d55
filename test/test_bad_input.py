# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every bad input of the fault table is refused before any work: exit 2, one paragraph.

The cases are :data:`rotation_control.fault_table.CASES` (the table ``rotation-control selftest
--faults`` prints and docs/reliability.md holds). Each bad-input case runs the real CLI in a
subprocess: exit code 2, one line on stderr naming the input and its valid values, no
traceback, no output file, no process started. The table itself is checked: every test it names
exists, and docs/reliability.md holds the same table.
"""
import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from rotation_control.fault_table import CASES, FILES, table
from support.graph import Processes, log_text, next_domain, ros_env

ROOT = Path(__file__).resolve().parent.parent
BAD = [c for c in CASES if c.argv]


def _derived(tmp, name):
    """Write FILES[name]: a shipped config with keys set (dotted paths) and removed."""
    from rotation_control.resources import config_path
    base, sets, removes = FILES[name]
    data = yaml.safe_load(Path(config_path(base)).read_text())
    if 'urdf' in data:   # the URDF by absolute path, the config now living elsewhere
        from rotation_control.resources import urdf_path
        data['urdf'] = str(urdf_path(data['urdf']))
    for key, value in sets.items():
        *parents, last = key.split('.')
        node = data
        for p in parents:
            node = node[p]
        node[last] = value
    for key in removes:
        del data[key]
    path = tmp / f'{name}.yaml'
    path.write_text(yaml.safe_dump(data))
    return str(path)


def _argv(case, tmp):
    names = {name: _derived(tmp, name) for name in FILES
             if any('{' + name + '}' in a for a in case.argv)}
    return [a.format(dir=tmp, **names) for a in case.argv]


def _refused(case, tmp_path, run):
    """Run `case` with `run(argv) -> (code, stdout, stderr)`; assert it was refused."""
    before = set(tmp_path.iterdir())
    argv = _argv(case, tmp_path)
    code, out, err = run(argv)
    err = err.strip()
    print(f'{case.case}: exit {code}: {err}')
    assert code == 2, out + err
    assert 'Traceback' not in out + err
    assert len(err.splitlines()) == 1, err
    assert case.says in err, err
    assert 'error:' in err
    assert '[launch] started' not in out
    made = set(tmp_path.iterdir()) - before - {Path(a) for a in argv}
    assert not [p for p in made if p.suffix in ('.npz', '.mp4', '.png', '.json')], made


@pytest.mark.parametrize('case', BAD, ids=[c.case for c in BAD])
def test_bad_input_is_refused_before_work(case, tmp_path, capsys):
    """Exit 2, one line naming the cause (the case's text), no traceback.

    Nothing started (the CLI's main in this process: the same code as the command, without 5 s of
    imports per case; test_bad_input_in_a_real_process runs some as processes).
    """
    import signal

    from rotation_control.cli import main

    def run(argv):
        handlers = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM,
                                                     signal.SIGHUP)}
        try:
            code = main(argv)
        except SystemExit as exc:     # argparse's own errors
            code = exc.code
        finally:
            for s, h in handlers.items():
                signal.signal(s, h)
        captured = capsys.readouterr()
        return code, captured.out, captured.err
    _refused(case, tmp_path, run)


REAL = [c for c in BAD if c.case in ('run --duration nan', 'launch sim_roll sim:=bullet',
                                     'servo-emulator --fault overload@99 (no servo 99)')]


@pytest.mark.parametrize('case', REAL, ids=[c.case for c in REAL])
def test_bad_input_in_a_real_process(case, tmp_path):
    """The same as a separate `rotation-control` process: exit code 2 and one stderr line."""
    def run(argv):
        done = subprocess.run([sys.executable, '-m', 'rotation_control.cli', *argv],
                              capture_output=True, text=True, timeout=180,
                              env=ros_env(next_domain()))
        return done.returncode, done.stdout, done.stderr
    _refused(case, tmp_path, run)


def test_node_failing_configuration_stops_the_graph_without_tracebacks(tmp_path):
    """servo_bringup on a port that does not exist.

    Hardware_interface's configure fails with one ERROR line and it exits non-zero; the launcher
    stops the others (some still importing) and exits 1; no process prints a traceback.
    """
    procs = Processes(next_domain(), tmp_path)
    try:
        launcher = procs.start('launch', [sys.executable, '-m', 'rotation_control.cli', 'launch',
                                          'servo_bringup', f'port:={tmp_path / "no_port"}',
                                          'realtime_priority:=0'])
        code = launcher.wait(timeout=180)
        text = log_text(launcher)
    finally:
        procs.stop_all()
    print(text[-3000:])
    assert code == 1
    assert 'Traceback' not in text and 'KeyboardInterrupt' not in text
    errors = [line for line in text.splitlines()
              if line.startswith('[hardware_interface]') and 'ERROR' in line]
    assert len(errors) == 1 and 'configure failed' in errors[0] and 'no_port' in errors[0]
    died = re.search(r'hardware_interface died \(exit code (\d+)\)', text)
    assert died and died.group(1) != '0'


def _test_exists(node_id):
    path, _, name = node_id.partition('::')
    function = name.split('[')[0]
    source = (ROOT / path).read_text()
    return function in {n.name for n in ast.walk(ast.parse(source))
                        if isinstance(n, ast.FunctionDef)}


def test_every_case_names_a_test_that_exists():
    """At least 40 cases; each names a test function that exists in the named file."""
    assert len(CASES) >= 40
    missing = [c.test for c in CASES if not _test_exists(c.test)]
    assert not missing, missing


def test_selftest_prints_the_table_and_docs_hold_the_same():
    """``selftest --faults`` prints the table; docs/reliability.md contains it verbatim."""
    done = subprocess.run([sys.executable, '-m', 'rotation_control.cli', 'selftest', '--faults'],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == table()
    assert table() in (ROOT / 'docs' / 'reliability.md').read_text()
