# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""docs/measurements pages are written from a benchmark's own figures.

With the command that reproduces them: a real (short) `bench bus` run, its page, and the page's
command run again.
"""
import json
import os
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from rotation_control.benchmarks import measurements_writer as mw

ROOT = Path(__file__).resolve().parents[1]


def cli(*args, cwd=ROOT):
    return subprocess.run([sys.executable, '-m', 'rotation_control.cli', *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, timeout=300,
                          env=dict(os.environ, MUJOCO_GL='egl'))


@pytest.fixture(scope='module')
def bus_run(tmp_path_factory):
    """`bench bus` on its computed (wire-time) figures only: a real benchmark, in a second."""
    out = tmp_path_factory.mktemp('measurements')
    record = out / 'bus.json'
    result = cli('bench', 'bus', '--no-measure', '--servos', 6, '--bauds', 1000000, 4000000,
                 '--json', '--write-docs', out, '--record', record)
    assert result.returncode == 0, result.stderr
    return out, json.loads(record.read_text()), json.loads(result.stdout)


def test_page_holds_the_figures_machine_commit_and_command(bus_run):
    """The page shows every figure of the JSON, the machine, load, commit and the command."""
    out, record, printed = bus_run
    assert record['figures'] == printed            # --json prints what the page was made from
    page = (out / 'bus.md').read_text()
    assert f"```bash\n{record['command']}\n```" in page
    assert record['command'].startswith('rotation-control bench bus ')
    commit = subprocess.run(['git', '-C', str(ROOT), 'rev-parse', 'HEAD'], capture_output=True,
                            text=True).stdout.strip()
    context = record['context']
    assert context['git_commit'] == commit and commit in page
    assert context['nproc'] >= 1 and f"{context['nproc']} × {context['cpu_model']}" in page
    assert len(context['load_average']) == 3 and context['date'] in page
    from importlib.metadata import version
    assert f"mujoco {version('mujoco')}" in page and f"proxsuite {version('proxsuite')}" in page
    for key, value in mw.flatten(printed):
        assert f'| `{key}` | {mw.format_value(value)} |' in page
    wire = printed['4000 kbps']['computed']['fast_sync_read+current']['tick_ms']
    assert f'| {mw.format_value(wire)} |' in page


def test_command_spells_out_every_option_and_reproduces_the_figures(bus_run, tmp_path):
    """The printed command names each option with its value and reproduces the figures.

    Defaults included, output options left out; running it gives the same figures (wire time is
    deterministic).
    """
    _, record, printed = bus_run
    words = shlex.split(record['command'])
    assert words[:3] == ['rotation-control', 'bench', 'bus']
    for option in ('--servos', '--repeat', '--bauds', '--config', '--no-measure'):
        assert option in words
    assert not {'--json', '--write-docs', '--record'} & set(words)
    again = cli(*words[1:], '--json')
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout) == printed


def test_a_saved_record_renders_the_same_page(bus_run, tmp_path):
    """`python -m ...measurements_writer RECORD.json DIR` writes the page the bench wrote."""
    out, _, _ = bus_run
    result = subprocess.run([sys.executable, '-m', 'rotation_control.benchmarks.measurements_writer',
                             str(out / 'bus.json'), str(tmp_path)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / 'bus.md').read_text() == (out / 'bus.md').read_text()


def test_a_file_that_is_not_a_record_is_refused(tmp_path):
    """Bad input: exit 2 and one line naming what is missing and how to make a record."""
    bad = tmp_path / 'figures.json'
    bad.write_text(json.dumps({'servos': 20}))
    result = subprocess.run([sys.executable, '-m', 'rotation_control.benchmarks.measurements_writer',
                             str(bad), str(tmp_path)], capture_output=True, text=True)
    assert result.returncode == 2
    assert 'missing benchmark, command, context, figures' in result.stderr
    assert '--record' in result.stderr
    assert not (tmp_path / 'servos.md').exists()


def test_render_formats_nested_figures():
    """Nested dicts become dotted keys; floats 4 significant digits; booleans as JSON."""
    record = mw.make_record('demo', 'rotation-control bench demo --steps 3',
                            {'tick': {'median_ms': 0.123456, 'n': 600}, 'met': True,
                             'loads': [0.5, 1.25]},
                            {'date': '2026-01-01T00:00:00+00:00', 'nproc': 2, 'cpu_model': 'X',
                             'load_average': [0.5, 0.4, 0.3], 'niceness': 10, 'python': '3.11',
                             'git_commit': 'abc', 'git_dirty': True})
    page = mw.render(record)
    assert '| `tick.median_ms` | 0.1235 |' in page and '| `tick.n` | 600 |' in page
    assert '| `met` | true |' in page and '| `loads` | [0.5, 1.25] |' in page
    assert [mw.format_value(x) for x in (11234.5, 0.5, 2.0, 1.5e-5, 3.2e9)] == [
        '11230', '0.5', '2', '1.5e-05', '3.2e+09']
    assert '`abc (with uncommitted code changes)`' in page and '| niceness | 10 |' in page
