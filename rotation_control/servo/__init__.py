# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Dynamixel servo bus.

Protocol 2.0 framing, the X-series control table, unit conversions, an emulated bus on a
pseudo-terminal and the driver over dynamixel-sdk.

Pure Python with no ROS imports: a ROS node wraps
:class:`~rotation_control.servo.driver.ServoDriver` and publishes its :meth:`status` on
``/diagnostics``.
"""
