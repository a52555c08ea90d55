# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The documentation stays usable.

README within its size, every relative link resolves, and the ROS interface reference names every
parameter and graph argument the code declares.
"""
import importlib
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
README_LIMIT = 15_000   # bytes: the README is for users; design and measurements live in docs/
PAGES = [ROOT / 'README.md'] + sorted((ROOT / 'docs').rglob('*.md'))
LINK = re.compile(r'(?<!!)\[[^\]]*\]\(([^)\s]+)\)')     # [text](target), not images
FENCE = re.compile(r'^(```|~~~).*?^\1', re.S | re.M)


def links(page):
    """The link targets of a Markdown page, outside code blocks and inline code."""
    text = FENCE.sub('', page.read_text(encoding='utf-8'))
    text = re.sub(r'`[^`\n]*`', '', text)
    return LINK.findall(text)


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r'[^\w\- ]', '', heading.strip().lower())
    return text.replace(' ', '-')


def anchors(page):
    text = FENCE.sub('', page.read_text(encoding='utf-8'))
    return {slug(m.group(1)) for m in re.finditer(r'^#{1,6}\s+(.*)$', text, re.M)}


def test_readme_is_short():
    """README.md is for users and at most 15 KB."""
    size = (ROOT / 'README.md').stat().st_size
    assert size <= README_LIMIT, f'README.md is {size} bytes; move detail to docs/'


def test_the_link_checker_sees_links_and_broken_ones(tmp_path):
    """The checker below finds relative links, skips code.

    And tells a broken link from a good one (so its passing means something).
    """
    (tmp_path / 'there.md').write_text('# A heading, here\n')
    page = tmp_path / 'page.md'
    page.write_text('[ok](there.md#a-heading-here) [gone](missing.md) `[code](no.md)`\n'
                    '```\n[block](no.md)\n```\n[web](https://example.com) ![img](x.png)\n')
    assert links(page) == ['there.md#a-heading-here', 'missing.md', 'https://example.com']
    assert broken(page) == ['missing.md']


def broken(page):
    """Relative link targets of `page` that name no existing file (or no heading in it)."""
    out = []
    for target in links(page):
        if re.match(r'^[a-z][a-z0-9+.-]*:', target):   # http:, https:, mailto:
            continue
        path, _, anchor = target.partition('#')
        resolved = (page.parent / path).resolve() if path else page
        if not resolved.exists() or (anchor and resolved.suffix == '.md'
                                     and anchor not in anchors(resolved)):
            out.append(target)
    return out


@pytest.mark.parametrize('page', PAGES, ids=[str(p.relative_to(ROOT)) for p in PAGES])
def test_every_relative_link_resolves(page):
    """Every relative link of README.md and docs/ points to an existing file (and heading)."""
    assert broken(page) == []


NODES = ['hardware_interface', 'state_estimator', 'contact_supervisor', 'wbc_controller',
         'behavior_manager', 'flight_planner']


def _section(text, heading):
    start = text.index(heading)
    end = text.find('\n#', start + len(heading))
    return text[start:end if end >= 0 else len(text)]


@pytest.mark.parametrize('node', NODES)
def test_ros_interfaces_lists_every_parameter(node):
    """docs/ros_interfaces.md has a row, with its default, for every parameter the node declares."""
    module = importlib.import_module(f'rotation_control.nodes.{node}')
    section = _section((ROOT / 'docs' / 'ros_interfaces.md').read_text(), f'### {node}\n')
    documented = dict(re.findall(r'^\| `(\w+)` \| ([^|]+) \|', section, re.M))
    assert set(documented) == set(module.PARAMETERS)
    for name, (default, _) in module.PARAMETERS.items():
        shown = documented[name].strip().strip('`')
        if isinstance(default, bool):
            assert shown == str(default).lower(), name
        elif isinstance(default, str):
            assert shown == (default or "''"), name
        else:
            assert float(shown) == default, name


@pytest.mark.parametrize('graph', sorted(p.stem for p in (ROOT / 'config' / 'graphs').glob('*.yaml')))
def test_ros_interfaces_lists_every_graph_argument(graph):
    """docs/ros_interfaces.md has a row for every argument of every graph, with its default."""
    declared = yaml.safe_load((ROOT / 'config' / 'graphs' / f'{graph}.yaml').read_text())
    section = _section((ROOT / 'docs' / 'ros_interfaces.md').read_text(), f'### {graph} ')
    documented = dict(re.findall(r'^\| `(\w+)` \| ([^|]+) \|', section, re.M))
    assert set(documented) == set(declared['arguments'])
    for name, arg in declared['arguments'].items():
        shown, default = documented[name].strip(), arg.get('default')
        if isinstance(default, bool):
            assert shown == str(default).lower(), name
        elif isinstance(default, (int, float)):
            assert float(shown) == default, name
        else:
            assert shown == (default or "''"), name


def test_readme_commands_use_only_options_the_cli_has():
    """The README's command lines name only options their parsers have.

    Every `rotation-control SUBCOMMAND ... --option` line of the README's code blocks names an
    option that subcommand's parser has (for `bench NAME`, that benchmark's, or any of them;
    test/support/cli_lines.py, which docs/measurements' test shares).
    """
    from rotation_control.cli import build_parser
    from support.cli_lines import unknown_options
    parser = build_parser()
    text = (ROOT / 'README.md').read_text()
    lines = [ln.split('#')[0] for block in re.findall(r'^```bash\n(.*?)^```', text, re.S | re.M)
             for ln in block.splitlines() if ln.startswith('rotation-control ')]
    assert len(lines) >= 8
    for line in lines:
        unknown = unknown_options(parser, line.split()[1:])
        assert not unknown, (line, unknown)
