# Behaviors run by `rotation-control run BEHAVIOR` and the node graph.
hold:                 # joint PD holding a pose after release from it (the foundation demo)
  pose: crouch        # a pose of the robot config
  clearance: 0.01     # m, lowest point above the ground at release
  kp: 20.0            # N·m/rad
  kd: 0.4             # N·m·s/rad
stand:                # QP balance on both feet (Section V), feet the only contacts used
  pose: stand
  controller:         # overrides of config/wbc.yaml
    linear_momentum: {kp: [30.0, 30.0, 30.0], kd: [12.0, 12.0, 12.0]}
    angular_momentum: {kp: [30.0, 30.0, 30.0], kd: [12.0, 12.0, 12.0]}
forward_roll:         # Sections V-VIII-A: AV and CM velocity set once; style from the reference
  # The AV, CM velocity, window, CM weight and keyframe 1's phase were tuned together in MuJoCo
  # against test/test_forward_roll.py; the roll is sensitive to them (see README, forward roll).
  motion: forward_roll        # config/motions/forward_roll.yaml
  angular_velocity: 2.97      # rad/s about world y (forward)
  linear_velocity: 0.221      # m/s along world x
  blend_window: 0.12          # s, half-width of the blend-pose window
  selection: phase            # phase (locked to the excursion) or time (playback)
  controller:
    # The CM velocity is weighted about 3 forward (x) and sideways (y): at unit weight the stiff
    # blend torques win and the body stalls on hands and feet with the CM behind the hands; this
    # carries it over them. z is left to the blend (no target).
    linear_momentum: {kp: [0.0, 20.0, 0.0], kd: [12.0, 5.0, 0.0], weight: [3.23, 3.0, 1.0]}
    # The out-of-plane axes (x: roll, z: yaw) get a stiff excursion spring and a heavy weight: the
    # blend torques dwarf a unit-weight momentum term, and a sideways tip (from a foot landing
    # first, or one current count of asymmetry) grows through every cycle if it is not pulled
    # back. The roll axis keeps the paper's unit weight and no spring.
    angular_momentum: {kp: [100.0, 0.0, 100.0], kd: [20.0, 8.0, 20.0],
                       weight: [30.0, 1.0, 30.0]}
    # Blend gains per joint are the robot's: its config's behaviors.forward_roll.controller.blend
    # (config/humanoid.yaml, config/hc1.yaml); config/wbc.yaml's single gains elsewhere.
    # Section VI inclusion test at roll scale: a contact joins the control only when the naive
    # pass puts on it about a quarter of the body weight or more (or a torque about the CM);
    # lightly loaded feet in a hands-and-feet stance are left to the physics instead of being held
    # still by the zero-work condition, which otherwise stalls the roll there.
    # (RC-1: 14 N and 0.5 N·m, as fractions of m g and m g l: control/body_scale.py)
    supervisor: {force_threshold: {weight_fraction: 0.36405999708752007},
                 torque_threshold: {weight_height_fraction: 0.02293146870039809}}
    zero_work: {weight: 1000.0}
    # Not in the paper (control/objectives/symmetry.py): mirrored joint pairs pulled together. The
    # roll amplifies any left/right difference (MuJoCo's first step turns a 1e-5 rad hip-roll
    # offset into 1e-3 rad); with this term the pairs stay within 0.24 rad instead of 2.2 rad.
    # Weight and gains were chosen among 9 settings around them (README, forward roll): the roll
    # stays sensitive in the sagittal plane, so the setting matters as much as the others here.
    symmetry: {weight: 300.0, kp: 100.0, kd: 20.0}
    # The arms swing fast relative to the spinning trunk when the hands leave the ground: a
    # velocity damper brakes a joint this long ahead of its limit instead of in the last tick.
    joint_limits: {horizon: 0.1}
  # Success of a run (rotation_control.roll_metrics.roll_checks; `sweep`, the roll's tests): the
  # robot's config names its back contacts (behaviors.forward_roll.checks.back_contacts).
  checks: {}
  # What the LCP simulator's rigid contacts ask to differ (README, LCP simulator): MuJoCo's soft
  # contact lets the crouch's pitched soles sink into the contact margin (5 mm on RC-1), so the
  # controller holds each foot on all its corners; ours keeps the toes a few mm up, and with 5 mm
  # the QP held the heels only. 9 mm on RC-1 was found by a scan of 4-20 mm (README: the
  # neighbours fail).
  by_sim:
    lcp:
      controller: {contact_margin: {height_fraction: 0.015873015873015872}}   # RC-1: 9 mm
