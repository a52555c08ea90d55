# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The topics of a run a user would look at: one table for the graph's recorder and ``run --mcap``.

:data:`TOPICS` maps each topic to its message type and the QoS role a recording declares for it
(:data:`rotation_control.recording.mcap_writer.QOS`). The node graph publishes every topic but
:data:`DERIVED`, which the recorder (``nodes/recorder.py``) makes from the simulator's contact
forces, as an in-process run does; an in-process run
(:class:`rotation_control.recording.run_topics.RunTopics`) publishes those of
:data:`RUN_TOPICS`. Both add a ``/contact_forces/<geometry>`` of :data:`WRENCH_TYPE` per contact
geometry of the robot.
"""

TOPICS = {   # topic -> (type, QoS role)
    '/robot_description': ('std_msgs/msg/String', 'latched'),
    '/tf': ('tf2_msgs/msg/TFMessage', 'tf'),
    '/tf_static': ('tf2_msgs/msg/TFMessage', 'latched'),
    '/clock': ('rosgraph_msgs/msg/Clock', 'state'),
    '/joint_states': ('sensor_msgs/msg/JointState', 'state'),
    '/joint_commands': ('sensor_msgs/msg/JointState', 'state'),
    '/joint_command_gains': ('sensor_msgs/msg/JointState', 'latched'),
    '/imu/data': ('sensor_msgs/msg/Imu', 'state'),
    '/odom': ('nav_msgs/msg/Odometry', 'state'),
    '/ground_truth/odom': ('nav_msgs/msg/Odometry', 'state'),
    '/ground_truth/contacts': ('std_msgs/msg/String', 'state'),
    '/rotation_indices/excursion': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/rotation_indices/excursion_orientation': ('geometry_msgs/msg/QuaternionStamped', 'state'),
    '/rotation_indices/angular_momentum': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/rotation_indices/angular_velocity': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/rotation_indices/linear_momentum': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/rotation_indices/com': ('geometry_msgs/msg/PointStamped', 'state'),
    '/rotation_targets/excursion': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/rotation_targets/angular_momentum': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/rotation_targets/angular_velocity': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/rotation_targets/com_velocity': ('geometry_msgs/msg/Vector3Stamped', 'state'),
    '/active_contacts': ('std_msgs/msg/String', 'state'),
    '/contact_supervisor/decisions': ('diagnostic_msgs/msg/DiagnosticStatus', 'state'),
    '/wbc_controller/qp_status': ('diagnostic_msgs/msg/DiagnosticStatus', 'state'),
    '/behavior/phase': ('std_msgs/msg/String', 'latched'),
    '/behavior/reference_pose': ('sensor_msgs/msg/JointState', 'latched'),
    '/flight_plan/path': ('nav_msgs/msg/Path', 'latched'),
    '/flight_plan/centroidal_target': ('nav_msgs/msg/Odometry', 'state'),
    '/flight_plan/stage': ('std_msgs/msg/String', 'latched'),
    '/flight_plan/end_effector_targets': ('geometry_msgs/msg/PoseArray', 'latched'),
    '/diagnostics': ('diagnostic_msgs/msg/DiagnosticArray', 'diagnostics'),
    '/contact_markers': ('visualization_msgs/msg/MarkerArray', 'state'),
}
DERIVED = ('/contact_markers',)   # made from the contact forces, not published by the graph
RUN_TOPICS = (   # what an in-process run publishes, in the order its recording declares them
    '/robot_description', '/behavior/phase', '/tf_static', '/tf', '/clock', '/joint_states',
    '/odom', '/rotation_indices/excursion', '/rotation_indices/angular_momentum',
    '/rotation_indices/angular_velocity', '/rotation_indices/linear_momentum',
    '/rotation_indices/com', '/rotation_targets/excursion', '/rotation_targets/angular_momentum',
    '/rotation_targets/angular_velocity', '/rotation_targets/com_velocity', '/contact_markers',
    '/active_contacts', '/contact_supervisor/decisions', '/wbc_controller/qp_status',
    '/diagnostics')
WRENCH_TYPE = 'geometry_msgs/msg/WrenchStamped'   # of each /contact_forces/<geometry>
