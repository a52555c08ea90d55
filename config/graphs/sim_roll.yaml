# sim_roll: the humanoid in a simulator and the control graph stepping in lockstep with it.
# Read by launch/sim_roll.launch.py (ros2 launch) and by `rotation-control launch sim_roll`.
description: >-
  Simulated robot (hardware_interface owns /clock, lockstep), state estimator, contact
  supervisor, whole-body controller and behavior manager; every node on use_sim_time.
  flight_planner:=true adds the flight planner (its targets are published, not yet followed).

arguments:
  sim: {default: mujoco, choices: [mujoco, lcp], description: 'simulator: mujoco | lcp'}
  behavior: {default: hold, choices: [hold, stand, forward_roll], description: 'behavior: hold | stand | forward_roll'}
  robot: {default: humanoid, kind: robot_config, description: 'robot: a name (humanoid = RC-1, hc1 = HC-1) or the path of a robot config YAML'}
  control_rate: {default: 60.0, above: 0, max: 10000, description: 'control rate [Hz]'}
  lockstep: {default: true, description: 'step only when the tick''s command arrived'}
  command_timeout: {default: 0.25, above: 0, max: 60, description: 'lockstep wait for a command [s] (wall time)'}
  ground_truth: {default: true, description: 'estimator uses the simulator''s base state'}
  composed: {default: false, description: 'the whole graph (simulator included) in one process'}
  stats_path: {default: '', kind: path, description: 'hardware tick statistics (JSON) written at exit'}
  realtime_priority: {default: 0, min: 0, max: 99, description: 'free-running loop SCHED_FIFO priority (0: off)'}
  flight_planner: {default: false, description: 'also run the flight planner (targets only)'}
  flight_behavior: {default: back_flip, description: 'flight planner config entry'}
  perturb: {default: '', check: 'rotation_control.sim.perturbation_spec:check_argument',
            description: 'perturbation of the simulated plant: YAML file or inline YAML (docs/perturbations.md)'}
  publish_tf: {default: true, description: '/tf from the estimator (false: your robot_state_publisher)'}
  robot_description: {default: true, description: 'latch the URDF on /robot_description'}

nodes:                       # parameters of each node, wherever it runs
  hardware_interface:
    backend: ${sim}
    robot: ${robot}
    behavior: ${behavior}    # the simulator starts in the behavior's initial state
    control_rate: ${control_rate}         # Hz
    lockstep: ${lockstep}
    command_timeout: ${command_timeout}   # s
    stale_ticks: 3           # ticks a free-running command stays valid
    publish_ground_truth: true
    publish_robot_description: ${robot_description}
    stats_path: ${stats_path}
    realtime_priority: ${realtime_priority}   # free-running only; 0 = normal scheduling
    perturb: ${perturb}      # '' = none; the controller keeps the nominal model
    autostart: true          # configure + activate on start
  state_estimator:
    use_sim_time: true
    robot: ${robot}
    ground_truth: ${ground_truth}
    flight_accel: 2.0        # m/s^2, specific force below which the robot is in flight
    publish_tf: ${publish_tf}
  contact_supervisor:
    use_sim_time: true
    robot: ${robot}
    behavior: ${behavior}
    control_rate: ${control_rate}         # Hz
    sim: ${sim}              # the behavior's by_sim settings for this simulator
  wbc_controller:
    use_sim_time: true
    robot: ${robot}
    behavior: ${behavior}
    control_rate: ${control_rate}         # Hz
    sim: ${sim}
  behavior_manager:
    use_sim_time: true
    robot: ${robot}
    behavior: ${behavior}
  flight_planner:
    use_sim_time: true
    robot: ${robot}
    behavior: ${flight_behavior}
    planner_config: flight_planner.yaml
    solver: ''               # '' = the config's
    rate: ${control_rate}    # Hz, targets along the timeline

processes:
  - {name: hardware_interface, executable: hardware_interface, lifecycle: true, unless: composed}
  - {name: state_estimator, executable: state_estimator, unless: composed}
  - {name: contact_supervisor, executable: contact_supervisor, unless: composed}
  - {name: wbc_controller, executable: wbc_controller, unless: composed,
     respawn: true, respawn_delay: 1.0}   # the hardware holds the safe command meanwhile
  - {name: control, executable: rotation_control_nodes, if: composed,   # one process: a tick
     nodes: [hardware_interface, state_estimator, contact_supervisor,     # is callbacks in one
             wbc_controller, behavior_manager]}                           # thread (no respawn)
  - {name: behavior_manager, executable: behavior_manager, unless: composed}
  - {name: flight_planner, executable: flight_planner, if: flight_planner}
