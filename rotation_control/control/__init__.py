# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Whole-body QP control (Section V) and the ground contact supervisor (Section VI)."""
