# One cycle of a keyframed forward roll of RC-1 (hand-made, symmetric, cycles cleanly).
# t [s]; phase: whole-body excursion about the lateral (y) axis [rad] at that keyframe;
# pose: joint angles [rad] by name (others 0). Positive pitch tucks (chin, trunk, thighs forward).
# Style of the roll: hands overhead take the body from the feet past inverted (the tucked head
# stays clear of the ground only while the arms hold it up), then the elbows give so the upper
# back, not the head, meets the ground; a tight tuck rolls over the back and up onto the feet.
# The keyframe values were tuned in MuJoCo against the acceptance criteria of the roll
# (test/test_forward_roll.py); they are kept at full precision because the closed-loop roll
# is sensitive to them.
periodic: true
keyframes:
  - t: 0.0        # crouched on the feet, arms reaching forward and down
    phase: 0.0
    pose: &crouch {neck_pitch: 1.1, waist_pitch: 1.0, l_shoulder_pitch: -2.007955974957932,
           r_shoulder_pitch: -2.007955974957932, l_shoulder_roll: 0.2,
           r_shoulder_roll: -0.2, l_elbow: -0.3, r_elbow: -0.3, l_hip_pitch: -1.9,
           r_hip_pitch: -1.9, l_knee: 2.3, r_knee: 2.3, l_ankle_pitch: -0.5,
           r_ankle_pitch: -0.5}
  - t: 0.3        # legs push the hips up and over, arms overhead to take the body on the hands
    phase: 1.315
    pose: {neck_pitch: 1.2, waist_pitch: 1.2, l_shoulder_pitch: -2.7224001152215593,
           r_shoulder_pitch: -2.7224001152215593, l_shoulder_roll: 0.2,
           r_shoulder_roll: -0.2, l_elbow: -0.2, r_elbow: -0.2,
           l_hip_pitch: -1.2757922910285124, r_hip_pitch: -1.2757922910285124,
           l_knee: 1.5788522282958433, r_knee: 1.5788522282958433, l_ankle_pitch: 0.0,
           r_ankle_pitch: 0.0}
  - t: 0.6        # on the hands, past inverted; tight tuck, head tucked between the arms
    phase: 2.0
    pose: {neck_pitch: 1.2, waist_pitch: 1.3, l_shoulder_pitch: -2.7981387180068875,
           r_shoulder_pitch: -2.7981387180068875, l_shoulder_roll: 0.2,
           r_shoulder_roll: -0.2, l_elbow: -0.3, r_elbow: -0.3, l_hip_pitch: -2.1,
           r_hip_pitch: -2.1, l_knee: 2.4, r_knee: 2.4, l_ankle_pitch: -0.3,
           r_ankle_pitch: -0.3}
  - t: 0.85        # arms still overhead, elbows give to lower the upper back (not the head) to the ground
    phase: 2.8
    pose: {neck_pitch: 1.2, waist_pitch: 1.35, l_shoulder_pitch: -2.8981387180068876,
           r_shoulder_pitch: -2.8981387180068876, l_shoulder_roll: 0.2,
           r_shoulder_roll: -0.2, l_elbow: -0.43209668984911087,
           r_elbow: -0.43209668984911087, l_hip_pitch: -2.2, r_hip_pitch: -2.2,
           l_knee: 2.45, r_knee: 2.45, l_ankle_pitch: -0.4, r_ankle_pitch: -0.4}
  - t: 1.1        # rolling along the back, tight tuck, arms swing forward
    phase: 3.6
    pose: {neck_pitch: 1.2, waist_pitch: 1.4, l_shoulder_pitch: -1.8,
           r_shoulder_pitch: -1.8, l_shoulder_roll: 0.2, r_shoulder_roll: -0.2,
           l_elbow: -1.0, r_elbow: -1.0, l_hip_pitch: -2.25, r_hip_pitch: -2.25,
           l_knee: 2.45, r_knee: 2.45, l_ankle_pitch: -0.5, r_ankle_pitch: -0.5}
  - t: 1.4        # rolling up onto the feet, arms forward
    phase: 4.6
    pose: {neck_pitch: 1.0, waist_pitch: 1.2, l_shoulder_pitch: -2.3,
           r_shoulder_pitch: -2.3, l_shoulder_roll: 0.2, r_shoulder_roll: -0.2,
           l_elbow: -0.3, r_elbow: -0.3, l_hip_pitch: -2.2, r_hip_pitch: -2.2, l_knee: 2.45,
           r_knee: 2.45, l_ankle_pitch: -0.6, r_ankle_pitch: -0.6}
  - t: 1.8        # back on the feet: the first keyframe again
    phase: 6.2832
    pose: *crouch
