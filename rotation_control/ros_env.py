# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Process environment defaults: DDS stays on this machine unless the user opens it up.

Every process our commands start runs with ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` and a
``ROS_DOMAIN_ID`` unless those variables are already set; to talk to a robot on a network, set
``ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET`` (and the robot's domain) explicitly.
"""
import os

DEFAULT_DOMAIN_ID = '42'


def apply_local_defaults(environ=os.environ):
    """Set loopback-only DDS discovery, a domain id and offscreen EGL rendering where unset."""
    environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    environ.setdefault('ROS_DOMAIN_ID', DEFAULT_DOMAIN_ID)
    environ.setdefault('MUJOCO_GL', 'egl')
    return environ
