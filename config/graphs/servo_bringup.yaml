# servo_bringup: the real robot on its Dynamixel bus, free-running at the control rate.
# Read by launch/servo_bringup.launch.py (ros2 launch) and `rotation-control launch servo_bringup`.
description: >-
  hardware_interface on the servo bus (configure opens the port, activate turns torque on),
  estimator from leg kinematics with the lowest foot flat on the ground (the bus has no IMU),
  contact supervisor, controller, behavior manager.

arguments:
  port: {default: '', kind: path, description: 'serial port (empty = the one in the servo config)'}
  baud: {default: 0, choices: [0, 9600, 57600, 115200, 1000000, 2000000, 3000000, 4000000, 4500000], description: 'baud rate [bit/s] (0 = the one in the servo config)'}
  servo_config: {default: servos.yaml, kind: config, description: 'bus config (config/ name or path)'}
  operating_mode: {default: '', choices: ['', current, current_based_position], description: "every servo's mode: current | current_based_position ('' = the bus config's)"}
  behavior: {default: stand, choices: [hold, stand, forward_roll], description: 'behavior: hold | stand | forward_roll'}
  robot: {default: humanoid, kind: robot_config, description: 'robot: a name (humanoid = RC-1, hc1 = HC-1) or the path of a robot config YAML'}
  control_rate: {default: 200.0, above: 0, max: 10000, description: 'control rate [Hz]'}
  orientation_source: {default: flat_foot, choices: [flat_foot, imu], description: 'base orientation: flat_foot (no IMU) | imu'}
  realtime_priority: {default: 50, min: 0, max: 99, description: 'SCHED_FIFO priority of the hardware interface and the control process (0: off)'}
  stats_path: {default: '', kind: path, description: 'hardware tick statistics (JSON) written at exit'}
  arm_ticks: {default: 60, min: 1, description: 'ticks in a row with a command in time (from their reading or the one before) before torques are written'}
  stale_ticks: {default: 3, min: 1, description: 'ticks a command stays valid before the safe command'}
  composed: {default: true, description: 'estimator, supervisor, controller in one process'}

nodes:
  hardware_interface:
    backend: dynamixel
    robot: ${robot}
    servo_config: ${servo_config}
    port: ${port}
    baudrate: ${baud}        # bit/s
    operating_mode: ${operating_mode}   # '' = each joint's from the servo config
    configure_attempts: 2    # bring-ups tried before configure fails
    control_rate: ${control_rate}         # Hz
    stale_ticks: ${stale_ticks}  # ticks a command stays valid before the safe command
    arm_ticks: ${arm_ticks}  # ticks in a row with a command in time before the first is written
    realtime_priority: ${realtime_priority}  # SCHED_FIFO for the bus loop (CAP_SYS_NICE or rtprio)
    stats_path: ${stats_path}
    autostart: true
  state_estimator:
    robot: ${robot}
    ground_truth: false
    orientation_source: ${orientation_source}   # flat_foot: the servo bus has no IMU
    flight_accel: 2.0        # m/s^2 (imu only)
  contact_supervisor:
    robot: ${robot}
    behavior: ${behavior}
    control_rate: ${control_rate}
  wbc_controller:
    robot: ${robot}
    behavior: ${behavior}
    control_rate: ${control_rate}
  behavior_manager:
    robot: ${robot}
    behavior: ${behavior}

processes:
  # the tick's path at SCHED_FIFO, every thread, once started: a thread preempted while it holds
  # the GIL stalls the process's others, and a controller behind a CPU hog leaves the bus on
  # safe commands
  - {name: hardware_interface, executable: hardware_interface, lifecycle: true,
     realtime_priority: '${realtime_priority}'}
  - {name: state_estimator, executable: state_estimator, unless: composed,
     realtime_priority: '${realtime_priority}'}
  - {name: contact_supervisor, executable: contact_supervisor, unless: composed,
     realtime_priority: '${realtime_priority}'}
  - {name: wbc_controller, executable: wbc_controller, unless: composed,
     respawn: true, respawn_delay: 1.0, realtime_priority: '${realtime_priority}'}
  - {name: control, executable: rotation_control_nodes, if: composed,   # one process: a tick
     nodes: [state_estimator, contact_supervisor, wbc_controller],       # within one period
     respawn: true, respawn_delay: 1.0, realtime_priority: '${realtime_priority}'}
  - {name: behavior_manager, executable: behavior_manager}
