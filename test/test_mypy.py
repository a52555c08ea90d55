# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""mypy over the typed public core API: the packages and settings of setup.cfg's ``[mypy]``."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_mypy_finds_no_error():
    done = subprocess.run([sys.executable, '-m', 'mypy', '--no-incremental'], cwd=ROOT,
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout + done.stderr
    assert 'Success: no issues found' in done.stdout, done.stdout
