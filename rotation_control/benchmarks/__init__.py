# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmarks behind `rotation-control bench NAME`; one module per benchmark."""
