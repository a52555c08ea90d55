# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Measurement pages: a benchmark's figures as docs/measurements/<bench>.md, written, not typed.

``rotation-control bench NAME ... --write-docs`` runs the benchmark and hands this module a
*record*: the figures the benchmark returned (what ``--json`` prints), the command line that
reproduces them (every option spelled out, defaults included, so a later change of a default does
not change what the page's command measures), and the machine and checkout they were measured
on (date, CPU model and count, load average before the run, niceness, git commit). The page is
rendered from the record alone, so the same record always gives the same page:

* :func:`machine_context` — where and when (read before the run: a benchmark loads the machine
  itself);
* :func:`command_line` — the reproducing command from a parsed ``bench`` sub-command;
* :func:`render` — the Markdown page (context table, the command, one row per figure);
* :func:`write_page` — ``<directory>/<benchmark>.md``, through a temporary file.

``python -m rotation_control.benchmarks.measurements_writer RECORD.json [DIR]`` renders a record
saved as JSON (``bench NAME --write-docs DIR --record RECORD.json`` saves it). Pure Python: no
ROS, no benchmark imports.
"""
import argparse
import datetime
import json
import os
import platform
import shlex
import subprocess
import sys
from pathlib import Path

DEFAULT_DIRECTORY = Path('docs/measurements')
#: the libraries whose version changes the figures (solvers, simulators, compilers, arrays)
PACKAGES = ('numpy', 'scipy', 'pin', 'proxsuite', 'daqp', 'mujoco', 'numba', 'casadi',
            'dynamixel-sdk')
#: options of the bench command that choose an output, not what is measured
OUTPUT_OPTIONS = ('json', 'write_docs', 'record', 'help')


def cpu_model():
    """The CPU's model name from /proc/cpuinfo (Linux), else what :mod:`platform` says."""
    try:
        for line in Path('/proc/cpuinfo').read_text().splitlines():
            if line.lower().startswith('model name'):
                return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or 'unknown'


def git_commit(root=None):
    """(commit, dirty) of the checkout at `root` (default: this package's).

    ('unknown', False) outside a git checkout. `dirty`: a tracked file other than documentation
    (docs/, *.md) differs from the commit, i.e. the code measured is not exactly the commit's.
    """
    root = Path(root) if root is not None else Path(__file__).resolve().parents[2]

    def git(*args):
        return subprocess.run(['git', '-C', str(root), *args], capture_output=True, text=True,
                              timeout=10, check=True).stdout.strip()
    try:
        commit = git('rev-parse', 'HEAD')
        dirty = bool(git('status', '--porcelain', '--untracked-files=no', '--', '.',
                         ':(exclude)docs', ':(exclude)*.md'))
    except (OSError, subprocess.SubprocessError):
        return 'unknown', False
    return commit, dirty


def package_versions(names=PACKAGES):
    """{distribution: version} of the installed `names` (missing ones left out)."""
    from importlib import metadata
    out = {}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            pass
    return out


def machine_context(root=None):
    """Where and when a measurement is made: a JSON-able dict.

    Keys: ``date`` (UTC, ISO 8601, seconds), ``nproc`` (CPUs this process may use), ``cpu_model``,
    ``load_average`` (1, 5, 15 min, before the run), ``niceness``, ``python``, ``packages``
    (versions of :data:`PACKAGES`), ``git_commit``, ``git_dirty``.
    """
    commit, dirty = git_commit(root)
    try:
        nproc = len(os.sched_getaffinity(0))
    except AttributeError:   # not Linux
        nproc = os.cpu_count()
    return {
        'date': datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds'),
        'nproc': nproc,
        'cpu_model': cpu_model(),
        'load_average': [round(x, 2) for x in os.getloadavg()],
        'niceness': os.nice(0),
        'python': platform.python_version(),
        'packages': package_versions(),
        'git_commit': commit,
        'git_dirty': dirty,
    }


def command_line(benchmark, parser, args, program='rotation-control'):
    """The command that reproduces `args` of ``bench BENCHMARK``.

    Every option of `parser` (the benchmark's sub-parser) with its value, defaults included; output
    options left out.
    """
    words = [program, 'bench', benchmark]
    for action in parser._actions:     # argparse has no public list of a parser's options
        if not action.option_strings or action.dest in OUTPUT_OPTIONS:
            continue
        value = getattr(args, action.dest, None)
        flag = max(action.option_strings, key=len)
        if action.nargs == 0:             # store_true / store_false
            if value != action.default:
                words.append(flag)
        elif value is None:
            continue
        elif isinstance(value, (list, tuple)):
            words += [flag, *map(str, value)]
        else:
            words += [flag, str(value)]
    return ' '.join(shlex.quote(w) for w in words)


def make_record(benchmark, command, figures, context):
    """The record a page is rendered from."""
    return {'benchmark': benchmark, 'command': command, 'context': context, 'figures': figures}


def flatten(figures, prefix=''):
    """[(dotted key, value)] of a nested dict, in its order; lists of numbers kept as lists."""
    rows = []
    for key, value in figures.items():
        name = f'{prefix}{key}'
        if isinstance(value, dict):
            rows += flatten(value, name + '.')
        else:
            rows.append((name, value))
    return rows


def format_value(value, digits=4):
    """A figure as text.

    Floats to `digits` significant digits (without an exponent between 1e-3 and 1e7), lists element
    by element, booleans and None as JSON, others as str.
    """
    if isinstance(value, bool) or value is None:
        return json.dumps(value)
    if isinstance(value, float):
        rounded = float(f'{value:.{digits}g}')
        if 1e-3 <= abs(rounded) < 1e7:            # plain digits: 11230, not 1.123e+04
            return f'{rounded:f}'.rstrip('0').rstrip('.')
        return f'{value:.{digits}g}'
    if isinstance(value, (list, tuple)):
        return '[' + ', '.join(format_value(v, digits) for v in value) + ']'
    return str(value)


def render(record):
    """The Markdown page of a record (see :func:`make_record`)."""
    c, name = record['context'], record['benchmark']
    load = ', '.join(f'{x:g}' for x in c['load_average'])
    commit = c['git_commit'] + (' (with uncommitted code changes)' if c.get('git_dirty') else '')
    lines = [
        f'# Measurements: `bench {name}`',
        '',
        '<!-- Written by rotation_control/benchmarks/measurements_writer.py from the benchmark\'s',
        '     figures; do not edit by hand. Run the command below to measure anew. -->',
        '',
        'Reproduce every figure on this page with:',
        '',
        '```bash',
        record['command'],
        '```',
        '',
        '(add `--write-docs` to rewrite this page with the new figures, `--json` to print them).',
        '',
        '| measured | |',
        '| --- | --- |',
        f"| date (UTC) | {c['date']} |",
        f"| machine | {c['nproc']} × {c['cpu_model']} |",
        f'| load average before the run (1, 5, 15 min) | {load} |',
        f"| niceness | {c.get('niceness', 0)} |",
        f"| Python | {c.get('python', '')} |",
        '| packages | ' + ', '.join(f'{k} {v}' for k, v in c.get('packages', {}).items()) + ' |',
        f'| git commit | `{commit}` |',
        '',
        '## Figures',
        '',
        'Times in ms unless the name says otherwise (`_s`: seconds); `median_ms`, `p99_ms`, '
        '`mean_ms`, `min_ms` over `n` samples.',
        '',
        '| figure | value |',
        '| --- | --- |',
    ]
    for key, value in flatten(record['figures']):
        lines.append(f'| `{key}` | {format_value(value)} |')
    return '\n'.join(lines) + '\n'


def write_page(record, directory=DEFAULT_DIRECTORY):
    """Write ``<directory>/<benchmark>.md`` (atomically); return its path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{record['benchmark']}.md"
    tmp = path.with_suffix('.md.tmp')
    tmp.write_text(render(record), encoding='utf-8')
    os.replace(tmp, path)
    return path


def main(argv=None):
    """Render a saved record: ``measurements_writer RECORD.json [DIR]``."""
    parser = argparse.ArgumentParser(
        prog='python -m rotation_control.benchmarks.measurements_writer',
        description='write docs/measurements/<bench>.md from a record saved by '
                    '`rotation-control bench NAME --record PATH`')
    parser.add_argument('record', type=Path, help='record JSON')
    parser.add_argument('directory', type=Path, nargs='?', default=DEFAULT_DIRECTORY)
    args = parser.parse_args(argv)
    try:
        record = json.loads(args.record.read_text())
        missing = {'benchmark', 'command', 'context', 'figures'} - set(record)
    except (OSError, ValueError) as exc:
        parser.exit(2, f'{parser.prog}: error: cannot read {args.record}: {exc}\n')
    if missing:
        parser.exit(2, f'{parser.prog}: error: {args.record} is not a measurement record '
                       f'(missing {", ".join(sorted(missing))}); save one with '
                       f'`rotation-control bench NAME --record PATH`\n')
    print(write_page(record, args.directory))
    return 0


if __name__ == '__main__':
    sys.exit(main())
