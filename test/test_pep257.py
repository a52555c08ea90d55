# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""pydocstyle under the Google convention (ament_pep257's check, from PyPI).

The settings are setup.cfg's ``[pydocstyle]`` section; the tests' own functions may go without a
docstring (D102, D103): their names say what they check.
"""
import configparser
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _pydocstyle(*args):
    done = subprocess.run([sys.executable, '-m', 'pydocstyle', *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)
    return done.returncode, done.stdout + done.stderr


def test_package_and_launch_docstrings_follow_the_convention():
    code, out = _pydocstyle('rotation_control', 'launch', 'setup.py')
    assert code == 0, out


def test_test_docstrings_follow_the_convention():
    config = configparser.ConfigParser()
    config.read(ROOT / 'setup.cfg')
    ignored = config['pydocstyle']['add_ignore']
    code, out = _pydocstyle(f'--add-ignore={ignored},D102,D103', 'test')
    assert code == 0, out
