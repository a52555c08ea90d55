# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rotation indices of Section III-A: angular momentum H, angular velocity omega, excursion phi."""
from rotation_control.indices.centroidal import CentroidalState, centroidal_state, momentum_rate_affine
from rotation_control.indices.excursion import AngularExcursion, excursion_distance

__all__ = ['AngularExcursion', 'CentroidalState', 'centroidal_state', 'excursion_distance',
           'momentum_rate_affine']
