# Robot config for the RC-1 humanoid: everything the core needs beyond the URDF.
# Other humanoids need only their own URDF and a file like this one; the core hard-codes no names.
urdf: humanoid.urdf               # a path, or a file name under urdf/
root_link: base_link              # floating base (pinocchio JointModelFreeFlyer)
servos: servos.yaml               # joint -> Dynamixel model (armature, damping); optional
friction: 0.8                     # Coulomb coefficient of the ground contact, mu [-]
# Actuator per joint (rotation_control/model/actuator.py, docs/actuation.md): auto = the
# Dynamixel torque-speed envelope where the servo config names a model, an ideal torque source
# (URDF effort and velocity limits) elsewhere; `joints: {NAME: dynamixel|ideal}` overrides.
actuators:
  supply_voltage: 12.0            # V, of the servos
  default: auto

# Candidate contact geometry: URDF <collision> elements by name (all of them here).
contacts: [pelvis, pelvis_back, chest, back_upper, back_lower, head,
           l_shoulder, l_upper_arm, l_lower_arm, l_hand, r_shoulder, r_upper_arm, r_lower_arm, r_hand,
           l_thigh, l_knee, l_shin, l_foot, r_thigh, r_knee, r_shin, r_foot]
# Links held out of control (Section VI): their contacts stay in the physics but the supervisor
# never offers them to the controller.
head_links: [head, neck]
feet: {left: l_foot, right: r_foot}

# This robot's settings of the whole-body controller: merged over config/wbc.yaml (a behavior's
# `controller:` section in behaviors.yaml is merged over these).
controller:
  servo_gains:                # position loop of the Dynamixels (current-based position mode;
    kp: 30.0                  #   control/servo_targets.py): stiffness [N·m/rad] and damping
    kd: 0.5                   #   [N·m·s/rad] of every joint; here the XM540-W270 joints differ
    joints:
      l_hip_pitch: {kp: 60.0, kd: 0.8}
      r_hip_pitch: {kp: 60.0, kd: 0.8}
      l_knee: {kp: 60.0, kd: 0.8}
      r_knee: {kp: 60.0, kd: 0.8}
      l_ankle_pitch: {kp: 60.0, kd: 0.8}
      r_ankle_pitch: {kp: 60.0, kd: 0.8}
      waist_pitch: {kp: 60.0, kd: 0.8}

# This robot's settings of single behaviors, merged over their sections of config/behaviors.yaml
# (a `controller:` section by section).
behaviors:
  forward_roll:
    # which contact geometry is the back, shoulders or pelvis (each cycle rolls over one of them)
    checks:
      back_contacts: [pelvis, pelvis_back, back_upper, back_lower, l_shoulder, r_shoulder]
    controller:
      # Blend gains per joint (Eq. 6 scales them by the joint's diagonal inertia, which on these
      # light, armature-dominated joints leaves the paper's single gain far too soft): the arms
      # act as struts that carry the whole body on the hands past inverted -- the only thing
      # keeping the tucked head off the ground there -- so they are stiffest; hip, knee and ankle
      # pitch push the hips up and over and hold the tuck; the waist holds the rounded back.
      # kd = 2 sqrt(kp).
      blend:
        kp: {default: 100.0, waist_pitch: 600.0,
             l_shoulder_pitch: 1000.0, r_shoulder_pitch: 1000.0, l_shoulder_roll: 1000.0,
             r_shoulder_roll: 1000.0, l_elbow: 1000.0, r_elbow: 1000.0,
             l_hip_pitch: 400.0, r_hip_pitch: 400.0, l_knee: 400.0, r_knee: 400.0,
             l_ankle_pitch: 400.0, r_ankle_pitch: 400.0}
        kd: {default: 20.0, waist_pitch: 49.0,
             l_shoulder_pitch: 63.2, r_shoulder_pitch: 63.2, l_shoulder_roll: 63.2,
             r_shoulder_roll: 63.2, l_elbow: 63.2, r_elbow: 63.2,
             l_hip_pitch: 40.0, r_hip_pitch: 40.0, l_knee: 40.0, r_knee: 40.0,
             l_ankle_pitch: 40.0, r_ankle_pitch: 40.0}

# Named poses by joint name [rad]; joints not named are 0. The base is placed by the caller.
poses:
  stand:
    waist_pitch: 0.05
    l_shoulder_roll: 0.15
    r_shoulder_roll: -0.15
    l_elbow: -0.3
    r_elbow: -0.3
    l_hip_pitch: -0.35
    r_hip_pitch: -0.35
    l_knee: 0.7
    r_knee: 0.7
    l_ankle_pitch: -0.35
    r_ankle_pitch: -0.35
  crouch:
    waist_pitch: 0.45
    neck_pitch: 0.6
    l_shoulder_pitch: -0.9
    r_shoulder_pitch: -0.9
    l_shoulder_roll: 0.15
    r_shoulder_roll: -0.15
    l_elbow: -0.4
    r_elbow: -0.4
    l_hip_pitch: -1.35
    r_hip_pitch: -1.35
    l_knee: 2.1
    r_knee: 2.1
    l_ankle_pitch: -0.75
    r_ankle_pitch: -0.75
push_link: torso                  # the link `run stand --push` pushes (default: the heaviest)
