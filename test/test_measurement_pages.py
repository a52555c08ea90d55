# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every page of docs/measurements/ says when, and with which command, its figures were made.

Each page names at least one `rotation-control` command that reproduces its figures, every such
command line parses with the real CLI parser (:func:`rotation_control.cli.build_parser`; launch
arguments and perturbation specs as the commands check them before they run; a spec's link and
joint names against RC-1 only, the robot of the repository), each page has a date line and a
commit that this repository has, and a page written by ``bench NAME --write-docs`` is exactly
what :mod:`rotation_control.benchmarks.measurements_writer` renders from the figures on it (no
hand edits, no drift from the writer's format).
"""
import json
import re
import subprocess
from pathlib import Path

import pytest

from rotation_control.benchmarks import measurements_writer as mw
from rotation_control.cli import build_parser
from support.cli_lines import command_lines, is_template, parse_error, unknown_options

ROOT = Path(__file__).resolve().parents[1]
PAGES = sorted((ROOT / 'docs' / 'measurements').glob('*.md'))
IDS = [p.name for p in PAGES]
DATE = re.compile(r'(?<!\d)20\d\d-[01]\d-[0-3]\d(?!\d)')
COMMIT = re.compile(r'`[0-9a-f]{7,40}`')
RC1 = (None, 'humanoid', 'humanoid.yaml')
WRITTEN = 'Written by rotation_control/benchmarks/measurements_writer.py'


@pytest.fixture(scope='module')
def parser():
    return build_parser()


def head(text):
    """A page's text before its second heading: where its date and commit belong."""
    return re.split(r'^## ', text, maxsplit=1, flags=re.M)[0]


def commands(text):
    """[(kind, line, words)] of the page's command lines that are meant to be run.

    An inline span naming a subcommand alone (`rotation-control sweep`) names it, it is not one.
    """
    return [c for c in command_lines(text) if c[0] == 'code' or len(c[2]) > 1]


def _default_robot(cache={}):
    from rotation_control.model import RobotModel
    if not cache:
        cache['humanoid'] = RobotModel.load()
    return cache['humanoid']


def problems(parser, text):
    """What is wrong with a page's command lines, as a list of messages (empty: nothing)."""
    out = []
    for _, line, words in commands(text):
        if is_template(words):          # a usage line: NAME, SIM, ... stand for values
            unknown = unknown_options(parser, words)
            if unknown:
                out.append(f'{line}: no such option {sorted(unknown)}')
            continue
        error = parse_error(parser, words)
        if error:
            out.append(f'{line}: {error}')
            continue
        args = parser.parse_args(words)
        try:
            if args.command == 'launch':      # graph arguments are checked before anything starts
                from rotation_control.cli.launch import parse_assignments
                from rotation_control.launch_graph import Graph
                Graph.load(args.graph).argument_values(parse_assignments(args.assignments))
            if getattr(args, 'perturb', None):
                from rotation_control.sim.perturbation_spec import PerturbationSpec
                spec = PerturbationSpec.parse(args.perturb)
                if getattr(args, 'robot', None) in RC1:     # the robot in the repository
                    spec.check(_default_robot())
        except Exception as exc:   # noqa: B902 (any refusal of the command is the finding)
            out.append(f'{line}: {exc}')
    return out


@pytest.mark.parametrize('page', PAGES, ids=IDS)
def test_every_page_names_a_reproducing_command(page):
    """Each page names at least one concrete `rotation-control` command (not only a template)."""
    concrete = [line for _, line, words in commands(page.read_text()) if not is_template(words)]
    assert concrete, f'{page.name} names no rotation-control command that reproduces its figures'


@pytest.mark.parametrize('page', PAGES, ids=IDS)
def test_every_command_line_parses(parser, page):
    """Every `rotation-control ...` line of the page is accepted by the CLI as it is today."""
    assert problems(parser, page.read_text()) == []


@pytest.mark.parametrize('page', PAGES, ids=IDS)
def test_every_page_has_a_date_and_a_commit(page):
    """Before its first section each page gives the date and the commit its figures come from."""
    text = head(page.read_text())
    assert DATE.search(text), f'{page.name}: no date (YYYY-MM-DD) before its first section'
    assert COMMIT.search(text), f'{page.name}: no `commit` (7-40 hex digits) before its first section'


def _git(*args):
    return subprocess.run(['git', '-C', str(ROOT), *args], capture_output=True, text=True,
                          timeout=30)


@pytest.mark.parametrize('page', PAGES, ids=IDS)
def test_the_commits_a_page_names_exist(page):
    """Every `commit` a page's head names is a commit of this repository (no typo, not rebased away)."""
    if _git('rev-parse', '--is-shallow-repository').stdout.strip() != 'false':
        pytest.skip('a shallow or no git checkout: older commits cannot be looked up here')
    missing = [sha for sha in re.findall(r'`([0-9a-f]{7,40})`', head(page.read_text()))
               if _git('cat-file', '-e', f'{sha}^{{commit}}').returncode != 0]
    assert missing == [], f'{page.name} names commits this repository does not have'


def parse_written_page(text):
    """The record a ``--write-docs`` page shows (its command, context and figures, as text)."""
    command = re.search(r'^```bash\n(.*?)\n```', text, re.S | re.M).group(1)
    rows = dict(re.findall(r'^\| ([^|`][^|]*?) \| (.*) \|$', head(text), re.M))
    nproc, cpu = rows['machine'].split(' × ', 1)
    commit = rows['git commit'].strip('`')
    packages = dict(p.split(' ', 1) for p in rows['packages'].split(', ')) if rows['packages'] else {}
    context = {
        'date': rows['date (UTC)'], 'nproc': int(nproc), 'cpu_model': cpu,
        'load_average': [float(x) for x in
                         rows['load average before the run (1, 5, 15 min)'].split(', ')],
        'niceness': int(rows['niceness']), 'python': rows['Python'], 'packages': packages,
        'git_commit': commit.replace(' (with uncommitted code changes)', ''),
        'git_dirty': commit.endswith(' (with uncommitted code changes)')}

    def value(text):
        try:
            return json.loads(text)
        except ValueError:
            return text
    figures = {key: value(v) for key, v in re.findall(r'^\| `([^`]+)` \| (.*) \|$', text, re.M)}
    name = re.match(r'# Measurements: `bench (\w+)`', text).group(1)
    return mw.make_record(name, command, figures, context)


WRITTEN_PAGES = [p for p in PAGES if WRITTEN in p.read_text()]


@pytest.mark.parametrize('page', WRITTEN_PAGES, ids=[p.name for p in WRITTEN_PAGES])
def test_a_written_page_is_what_the_writer_renders(page):
    """A page written by ``--write-docs`` is, byte for byte, what the writer renders from it.

    So nobody edited it by hand and the writer's format has not moved away from it; its command is
    the benchmark's own (``rotation-control bench NAME`` with the benchmark the page is named for).
    """
    text = page.read_text()
    record = parse_written_page(text)
    assert page.stem == record['benchmark']
    assert record['command'].startswith(f"rotation-control bench {record['benchmark']} ")
    assert mw.render(record) == text


def test_written_pages_exist():
    """The four benchmarks measured so far have pages written by the writer (the test above runs)."""
    assert {p.stem for p in WRITTEN_PAGES} >= {'bus', 'planner', 'sim', 'wbc'}


def test_the_checks_find_what_is_wrong(parser):
    """The checks above can fail: a bad option, a missing required one, a bad launch argument.

    And a bad perturbation spec, a page without date or commit, a page whose commands are only
    templates, and a hand edit of a written page.
    """
    page = '\n'.join([
        '# A page', '',
        '```bash',
        'nice -n 10 rotation-control bench wbc --duration 2 --no-such-option 3',
        'RC="rotation-control sweep stand --trials 2"',
        '$RC --perturb "{mass_scale: {amplitude: 0.1}}"       # --out missing',
        '```', '',
        '    rotation-control launch sim_roll no_such_argument:=1', '',
        'Run `rotation-control run stand --perturb "{no_such_entry: 1}"` or',
        '`rotation-control bench NAME ... --no-such-flag`; `rotation-control sweep` names one.', ''])
    found = problems(parser, page)
    assert len(found) == 5, found
    for line, what in zip(found, ('--no-such-option', '--out', 'no_such_argument',
                                  'no_such_entry', '--no-such-flag')):
        assert what in line, (line, what)
    assert problems(parser, page.replace(' --no-such-option 3', '')
                    .replace('--trials 2"', '--trials 2 --out /tmp/x"')
                    .replace('no_such_argument:=1', 'composed:=true')
                    .replace('no_such_entry: 1', 'mass_scale: {amplitude: 0.1}')
                    .replace(' --no-such-flag', ' --write-docs')) == []
    assert not DATE.search(head(page)) and not COMMIT.search(head(page))
    assert DATE.search(head('# P\n2026-12-17, commit `96de596`.\n## Figures\n2025-01-01'))
    assert not DATE.search(head('# P\n## Figures\n2025-01-01'))
    template = 'Run `rotation-control bench NAME ... --write-docs`.'
    assert [w for _, _, w in commands(template) if not is_template(w)] == []
    written = WRITTEN_PAGES[0].read_text()
    assert mw.render(parse_written_page(written)) == written
    typed = re.sub(r'^(\| `[^`]+` \| \d+\.\d+)( \|)$', r'\g<1>0\2', written, count=1, flags=re.M)
    assert typed != written and mw.render(parse_written_page(typed)) != typed   # a typed digit
    moved = written.replace('\n## Figures\n', '\n## Figures (by hand)\n')
    assert mw.render(parse_written_page(moved)) != moved                        # a format change
