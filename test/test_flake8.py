# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""flake8 over the package, its tests, launch files and setup.py (ament_flake8's check, from PyPI).

The settings are the project's, in setup.cfg's ``[flake8]`` section.
"""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TREES = ['rotation_control', 'test', 'launch', 'setup.py']


def test_flake8_reports_nothing():
    done = subprocess.run([sys.executable, '-m', 'flake8', *TREES], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0 and not done.stdout, done.stdout + done.stderr
