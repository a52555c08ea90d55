# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers the tests share (no tests here): graph processes, recordings, the servo bus."""
