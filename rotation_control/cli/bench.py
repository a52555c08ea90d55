# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench NAME [--json] [--write-docs [DIR]] [--record PATH]`: benchmarks.

A benchmark module of :mod:`rotation_control.benchmarks` defines ``NAME``, ``HELP``,
``add_arguments(parser)`` and ``run(args)``; ``run`` returns a dict of figures (use
:func:`rotation_control.benchmarks.timing.summarize` for timings) which is printed as a table, or
as JSON with ``--json``. ``--write-docs`` also writes them as ``DIR/NAME.md`` (default
docs/measurements/) with the machine, load, commit and the command that reproduces them
(:mod:`rotation_control.benchmarks.measurements_writer`); ``--record`` saves that record as JSON.
"""
import importlib
import json
import pkgutil
import sys
from pathlib import Path

from rotation_control import benchmarks
from rotation_control.benchmarks import measurements_writer
from rotation_control.benchmarks.measurements_writer import DEFAULT_DIRECTORY


def _benchmark_modules():
    for info in sorted(pkgutil.iter_modules(benchmarks.__path__), key=lambda i: i.name):
        module = importlib.import_module(f'{benchmarks.__name__}.{info.name}')
        if hasattr(module, 'NAME') and hasattr(module, 'run'):
            yield module


def print_figures(figures, indent='', digits=6):
    """Print a nested dict of figures as an indented list (floats to `digits` significant)."""
    for key, value in figures.items():
        if isinstance(value, dict):
            print(f'{indent}{key}:')
            print_figures(value, indent + '  ', digits)
        elif isinstance(value, float):
            print(f'{indent}{key}: {value:.{digits}g}')
        else:
            print(f'{indent}{key}: {value}')


def register(sub):
    """Add `bench` and one sub-subcommand per benchmark module."""
    parser = sub.add_parser('bench', help='run a benchmark and print its figures')
    names = parser.add_subparsers(dest='benchmark', metavar='BENCHMARK', required=True)
    for module in _benchmark_modules():
        bench = names.add_parser(module.NAME, help=getattr(module, 'HELP', ''))
        bench.add_argument('--json', action='store_true', help='print the figures as JSON')
        bench.add_argument('--write-docs', nargs='?', const=str(DEFAULT_DIRECTORY), default=None,
                           metavar='DIR', help='also write the figures, the machine and the '
                           'reproducing command to DIR/%s.md (default DIR: %s)'
                           % (module.NAME, DEFAULT_DIRECTORY))
        bench.add_argument('--record', default=None, metavar='PATH',
                           help='also save that measurement record as JSON')
        if hasattr(module, 'add_arguments'):
            module.add_arguments(bench)
        bench.set_defaults(func=lambda args, m=module, p=bench: _run(m, args, p))


def _run(module, args, parser):
    documented = args.write_docs is not None or args.record is not None
    context = measurements_writer.machine_context() if documented else None  # before the run
    figures = module.run(args)
    if documented:
        record = measurements_writer.make_record(
            module.NAME, measurements_writer.command_line(module.NAME, parser, args), figures,
            context)
        if args.record is not None:
            Path(args.record).write_text(json.dumps(record, indent=2))
        if args.write_docs is not None:
            page = measurements_writer.write_page(record, args.write_docs)
            print(f'bench {module.NAME}: wrote {page}', file=sys.stderr)
    if args.json:
        print(json.dumps(figures, indent=2, sort_keys=False))
    else:
        print_figures(figures)
    return 0
