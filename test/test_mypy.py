# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""mypy over the typed public core API: the packages and settings of setup.cfg's ``[mypy]``.

Every function of those packages must have complete annotations (``disallow_untyped_defs``,
``disallow_incomplete_defs``) and mypy checks every body (``check_untyped_defs``), so a missing
hint fails the suite. The self-test runs mypy with the same configuration on an untyped function
placed in one of the packages, so that check can fail.
"""
import configparser
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STRICT = ('disallow_untyped_defs', 'disallow_incomplete_defs', 'check_untyped_defs')


def _mypy(*args, cwd=ROOT):
    return subprocess.run([sys.executable, '-m', 'mypy', '--no-incremental', *args], cwd=cwd,
                          capture_output=True, text=True, timeout=900)


def _config():
    config = configparser.ConfigParser()
    config.read(ROOT / 'setup.cfg')
    return config


def _packages(config):
    """The dotted names of the packages setup.cfg's ``[mypy] files`` lists."""
    return [path.strip().replace('/', '.') for path in config['mypy']['files'].split(',')]


def test_mypy_finds_no_error():
    done = _mypy()
    assert done.returncode == 0, done.stdout + done.stderr
    assert 'Success: no issues found' in done.stdout, done.stdout


def test_every_checked_package_requires_complete_hints():
    config = _config()
    packages = _packages(config)
    assert 'rotation_control.sim' in packages and 'rotation_control.planner' in packages
    strict = set()
    for section in config.sections():
        if section.startswith('mypy-') and all(
                config.getboolean(section, option, fallback=False) for option in STRICT):
            strict.update(pattern.strip() for pattern in section[len('mypy-'):].split(','))
    missing = [package for package in packages if f'{package}.*' not in strict]
    assert not missing, f'setup.cfg: no [mypy-<package>.*] section sets {STRICT} for {missing}'


def test_an_untyped_function_in_a_checked_package_fails(tmp_path):
    parts = _packages(_config())[0].split('.')
    for depth in range(1, len(parts) + 1):
        folder = tmp_path.joinpath(*parts[:depth])
        folder.mkdir()
        (folder / '__init__.py').touch()
    probe = folder / 'probe.py'
    probe.write_text('def untyped(x):\n    return x, 1 + ""\n\n\n'
                     'def partly(x: int, y) -> int:\n    return x\n')
    done = _mypy('--config-file', str(ROOT / 'setup.cfg'), str(probe.relative_to(tmp_path)),
                 cwd=tmp_path)
    assert done.returncode == 1, done.stdout + done.stderr
    for error in ('probe.py:1: error: Function is missing a type annotation',
                  'probe.py:2: error: Unsupported operand types',   # its body is checked too
                  'probe.py:5: error: Function is missing a type annotation for one or more'):
        assert error in done.stdout, done.stdout
