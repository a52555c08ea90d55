# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Recording and viewing runs as ROS 2 tools do.

MCAP files in rosbag2's layout, a live Foxglove view, and the topics (``/robot_description``,
``/tf``, indices, contacts) both carry.

No module here is needed by the control loop; ``mcap``, ``mcap-ros2-support`` and
``foxglove-sdk`` are imported only when a recording or a view is asked for.
"""
