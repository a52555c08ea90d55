# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Experiments that run the core in one process (push recovery, ...)."""
