# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`python -m rotation_control.cli` is the `rotation-control` command."""
import sys

from rotation_control.cli import main

sys.exit(main())
