# Robot config for PAL Robotics' TALOS from the example-robot-data wheel (`pip install
# example-robot-data`; in setup.py's `test` and `robots` extras, pinned in constraints.txt): an
# example of bringing a third-party humanoid (docs/bring_your_own_humanoid.md). Its URDF is used
# as it is: the package:// meshes are found in the wheel (model/mesh_paths.py), every collision
# mesh collides (its convex hull's support points, model/contact_geometry.py), the feet are named
# by link. Every setting below is this robot's; config/wbc.yaml is the global one, unchanged.
urdf: package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf
root_link: base_link              # floating base (pinocchio JointModelFreeFlyer)
friction: 0.8                     # Coulomb coefficient of the ground contact, mu [-]
# No `contacts:` key: every <collision> of the URDF is a candidate contact.
head_links: [head_1_link, head_2_link, rgbd_link]
feet: {left: leg_left_6_link, right: leg_right_6_link}

# Armature [kg·m²]: the URDF has none; talos.srdf's rotor_params give every joint a rotor of
# 1e-5 kg·m² behind a gear ratio of 100, a reflected inertia of 1e-5 * 100² = 0.1 kg·m² (what
# pinocchio's loadRotorParameters makes of the SRDF). Damping: the URDF's (none: 0).
armature: {default: 0.1}

# Named poses by joint name [rad]; joints not named are 0. `stand` is talos.srdf's half_sitting.
poses:
  stand:
    arm_left_1_joint: 0.25847
    arm_left_2_joint: 0.173046
    arm_left_3_joint: -0.0002
    arm_left_4_joint: -0.525366
    arm_left_7_joint: 0.1
    arm_right_1_joint: -0.25847
    arm_right_2_joint: -0.173046
    arm_right_3_joint: 0.0002
    arm_right_4_joint: -0.525366
    arm_right_7_joint: 0.1
    leg_left_3_joint: -0.411354
    leg_left_4_joint: 0.859395
    leg_left_5_joint: -0.448041
    leg_left_6_joint: -0.001708
    leg_right_3_joint: -0.411354
    leg_right_4_joint: 0.859395
    leg_right_5_joint: -0.448041
    leg_right_6_joint: -0.001708
    torso_2_joint: 0.006761
push_link: torso_2_link           # the link `run stand --push` pushes
