# Written from low_roll_keys.yaml by control/motion_phases.motion_from_keys (the command is there).
initial_pitch: 0.2723
periodic: true
keyframes:
- t: 0.0
  phase: 0.0
  com_height: 0.1334
  pose: {l_hip_pitch: -2.2, l_knee: 2.5, l_ankle_pitch: -0.6, r_hip_pitch: -2.2, r_knee: 2.5, r_ankle_pitch: -0.6, waist_pitch: 0.9,
    l_shoulder_pitch: -1.0, l_shoulder_roll: 0.2, l_elbow: -0.3, neck_pitch: 1.2, r_shoulder_pitch: -1.0, r_shoulder_roll: -0.2,
    r_elbow: -0.3}
- t: 0.0406
  phase: 0.1422
  com_height: 0.1434
  pose: {l_hip_pitch: -2.1, l_knee: 2.275, l_ankle_pitch: -0.45, r_hip_pitch: -2.1, r_knee: 2.275, r_ankle_pitch: -0.45, waist_pitch: 1.0,
    l_shoulder_pitch: -1.2, l_shoulder_roll: 0.2, l_elbow: -0.425, neck_pitch: 1.2125, r_shoulder_pitch: -1.2, r_shoulder_roll: -0.2,
    r_elbow: -0.425}
- t: 0.0806
  phase: 0.2821
  com_height: 0.1551
  pose: {l_hip_pitch: -2.0, l_knee: 2.05, l_ankle_pitch: -0.3, r_hip_pitch: -2.0, r_knee: 2.05, r_ankle_pitch: -0.3, waist_pitch: 1.1,
    l_shoulder_pitch: -1.4, l_shoulder_roll: 0.2, l_elbow: -0.55, neck_pitch: 1.225, r_shoulder_pitch: -1.4, r_shoulder_roll: -0.2,
    r_elbow: -0.55}
- t: 0.12
  phase: 0.4199
  com_height: 0.1648
  pose: {l_hip_pitch: -1.9, l_knee: 1.825, l_ankle_pitch: -0.15, r_hip_pitch: -1.9, r_knee: 1.825, r_ankle_pitch: -0.15, waist_pitch: 1.2,
    l_shoulder_pitch: -1.6, l_shoulder_roll: 0.2, l_elbow: -0.675, neck_pitch: 1.2375, r_shoulder_pitch: -1.6, r_shoulder_roll: -0.2,
    r_elbow: -0.675}
- t: 0.1588
  phase: 0.5559
  com_height: 0.1721
  pose: {l_hip_pitch: -1.8, l_knee: 1.6, r_hip_pitch: -1.8, r_knee: 1.6, waist_pitch: 1.3, l_shoulder_pitch: -1.8, l_shoulder_roll: 0.2,
    l_elbow: -0.8, neck_pitch: 1.25, r_shoulder_pitch: -1.8, r_shoulder_roll: -0.2, r_elbow: -0.8}
- t: 0.3225
  phase: 1.1287
  com_height: 0.2092
  pose: {l_hip_pitch: -1.85, l_knee: 1.75, l_ankle_pitch: -0.075, r_hip_pitch: -1.85, r_knee: 1.75, r_ankle_pitch: -0.075,
    waist_pitch: 1.325, l_shoulder_pitch: -1.95, l_shoulder_roll: 0.2, l_elbow: -1.05, neck_pitch: 1.25, r_shoulder_pitch: -1.95,
    r_shoulder_roll: -0.2, r_elbow: -1.05}
- t: 0.4861
  phase: 1.7013
  com_height: 0.2194
  pose: {l_hip_pitch: -1.9, l_knee: 1.9, l_ankle_pitch: -0.15, r_hip_pitch: -1.9, r_knee: 1.9, r_ankle_pitch: -0.15, waist_pitch: 1.35,
    l_shoulder_pitch: -2.1, l_shoulder_roll: 0.2, l_elbow: -1.3, neck_pitch: 1.25, r_shoulder_pitch: -2.1, r_shoulder_roll: -0.2,
    r_elbow: -1.3}
- t: 0.6499
  phase: 2.2745
  com_height: 0.1951
  pose: {l_hip_pitch: -1.95, l_knee: 2.05, l_ankle_pitch: -0.225, r_hip_pitch: -1.95, r_knee: 2.05, r_ankle_pitch: -0.225,
    waist_pitch: 1.375, l_shoulder_pitch: -2.25, l_shoulder_roll: 0.2, l_elbow: -1.55, neck_pitch: 1.25, r_shoulder_pitch: -2.25,
    r_shoulder_roll: -0.2, r_elbow: -1.55}
- t: 0.8142
  phase: 2.8497
  com_height: 0.1391
  pose: {l_hip_pitch: -2.0, l_knee: 2.2, l_ankle_pitch: -0.3, r_hip_pitch: -2.0, r_knee: 2.2, r_ankle_pitch: -0.3, waist_pitch: 1.4,
    l_shoulder_pitch: -2.4, l_shoulder_roll: 0.2, l_elbow: -1.8, neck_pitch: 1.25, r_shoulder_pitch: -2.4, r_shoulder_roll: -0.2,
    r_elbow: -1.8}
- t: 0.854
  phase: 2.9892
  com_height: 0.1354
  pose: {l_hip_pitch: -2.075, l_knee: 2.275, l_ankle_pitch: -0.35, r_hip_pitch: -2.075, r_knee: 2.275, r_ankle_pitch: -0.35,
    waist_pitch: 1.4, l_shoulder_pitch: -2.175, l_shoulder_roll: 0.2, l_elbow: -1.6, neck_pitch: 1.2375, r_shoulder_pitch: -2.175,
    r_shoulder_roll: -0.2, r_elbow: -1.6}
- t: 0.8945
  phase: 3.1308
  com_height: 0.1306
  pose: {l_hip_pitch: -2.15, l_knee: 2.35, l_ankle_pitch: -0.4, r_hip_pitch: -2.15, r_knee: 2.35, r_ankle_pitch: -0.4, waist_pitch: 1.4,
    l_shoulder_pitch: -1.95, l_shoulder_roll: 0.2, l_elbow: -1.4, neck_pitch: 1.225, r_shoulder_pitch: -1.95, r_shoulder_roll: -0.2,
    r_elbow: -1.4}
- t: 0.9352
  phase: 3.2734
  com_height: 0.1243
  pose: {l_hip_pitch: -2.225, l_knee: 2.425, l_ankle_pitch: -0.45, r_hip_pitch: -2.225, r_knee: 2.425, r_ankle_pitch: -0.45,
    waist_pitch: 1.4, l_shoulder_pitch: -1.725, l_shoulder_roll: 0.2, l_elbow: -1.2, neck_pitch: 1.2125, r_shoulder_pitch: -1.725,
    r_shoulder_roll: -0.2, r_elbow: -1.2}
- t: 0.9759
  phase: 3.4156
  com_height: 0.1162
  pose: {l_hip_pitch: -2.3, l_knee: 2.5, l_ankle_pitch: -0.5, r_hip_pitch: -2.3, r_knee: 2.5, r_ankle_pitch: -0.5, waist_pitch: 1.4,
    l_shoulder_pitch: -1.5, l_shoulder_roll: 0.2, l_elbow: -1.0, neck_pitch: 1.2, r_shoulder_pitch: -1.5, r_shoulder_roll: -0.2,
    r_elbow: -1.0}
- t: 1.0525
  phase: 3.6839
  com_height: 0.1123
  pose: {l_hip_pitch: -2.32, l_knee: 2.52, l_ankle_pitch: -0.625, r_hip_pitch: -2.32, r_knee: 2.52, r_ankle_pitch: -0.625,
    waist_pitch: 1.425, l_shoulder_pitch: -1.2, l_shoulder_roll: 0.2, l_elbow: -0.775, neck_pitch: 1.2, r_shoulder_pitch: -1.2,
    r_shoulder_roll: -0.2, r_elbow: -0.775}
- t: 1.1278
  phase: 3.9473
  com_height: 0.1027
  pose: {l_hip_pitch: -2.34, l_knee: 2.54, l_ankle_pitch: -0.75, r_hip_pitch: -2.34, r_knee: 2.54, r_ankle_pitch: -0.75, waist_pitch: 1.45,
    l_shoulder_pitch: -0.9, l_shoulder_roll: 0.2, l_elbow: -0.55, neck_pitch: 1.2, r_shoulder_pitch: -0.9, r_shoulder_roll: -0.2,
    r_elbow: -0.55}
- t: 1.2022
  phase: 4.2076
  com_height: 0.1087
  pose: {l_hip_pitch: -2.36, l_knee: 2.56, l_ankle_pitch: -0.875, r_hip_pitch: -2.36, r_knee: 2.56, r_ankle_pitch: -0.875,
    waist_pitch: 1.475, l_shoulder_pitch: -0.6, l_shoulder_roll: 0.2, l_elbow: -0.325, neck_pitch: 1.2, r_shoulder_pitch: -0.6,
    r_shoulder_roll: -0.2, r_elbow: -0.325}
- t: 1.2768
  phase: 4.4688
  com_height: 0.1139
  pose: {l_hip_pitch: -2.38, l_knee: 2.58, l_ankle_pitch: -1.0, r_hip_pitch: -2.38, r_knee: 2.58, r_ankle_pitch: -1.0, waist_pitch: 1.5,
    l_shoulder_pitch: -0.3, l_shoulder_roll: 0.2, l_elbow: -0.1, neck_pitch: 1.2, r_shoulder_pitch: -0.3, r_shoulder_roll: -0.2,
    r_elbow: -0.1}
- t: 1.3792
  phase: 4.8274
  com_height: 0.1302
  pose: {l_hip_pitch: -2.38, l_knee: 2.58, l_ankle_pitch: -1.0, r_hip_pitch: -2.38, r_knee: 2.58, r_ankle_pitch: -1.0, waist_pitch: 1.5,
    l_shoulder_pitch: -0.35, l_shoulder_roll: 0.2, l_elbow: -0.1, neck_pitch: 1.2, r_shoulder_pitch: -0.35, r_shoulder_roll: -0.2,
    r_elbow: -0.1}
- t: 1.4817
  phase: 5.186
  com_height: 0.1377
  pose: {l_hip_pitch: -2.38, l_knee: 2.58, l_ankle_pitch: -1.0, r_hip_pitch: -2.38, r_knee: 2.58, r_ankle_pitch: -1.0, waist_pitch: 1.5,
    l_shoulder_pitch: -0.4, l_shoulder_roll: 0.2, l_elbow: -0.1, neck_pitch: 1.2, r_shoulder_pitch: -0.4, r_shoulder_roll: -0.2,
    r_elbow: -0.1}
- t: 1.5842
  phase: 5.5447
  com_height: 0.1361
  pose: {l_hip_pitch: -2.38, l_knee: 2.58, l_ankle_pitch: -1.0, r_hip_pitch: -2.38, r_knee: 2.58, r_ankle_pitch: -1.0, waist_pitch: 1.5,
    l_shoulder_pitch: -0.45, l_shoulder_roll: 0.2, l_elbow: -0.1, neck_pitch: 1.2, r_shoulder_pitch: -0.45, r_shoulder_roll: -0.2,
    r_elbow: -0.1}
- t: 1.6867
  phase: 5.9034
  com_height: 0.1256
  pose: {l_hip_pitch: -2.38, l_knee: 2.58, l_ankle_pitch: -1.0, r_hip_pitch: -2.38, r_knee: 2.58, r_ankle_pitch: -1.0, waist_pitch: 1.5,
    l_shoulder_pitch: -0.5, l_shoulder_roll: 0.2, l_elbow: -0.1, neck_pitch: 1.2, r_shoulder_pitch: -0.5, r_shoulder_roll: -0.2,
    r_elbow: -0.1}
- t: 1.7123
  phase: 5.993
  com_height: 0.1398
  pose: {l_hip_pitch: -2.335, l_knee: 2.56, l_ankle_pitch: -0.9, r_hip_pitch: -2.335, r_knee: 2.56, r_ankle_pitch: -0.9, waist_pitch: 1.35,
    l_shoulder_pitch: -0.625, l_shoulder_roll: 0.2, l_elbow: -0.15, neck_pitch: 1.2, r_shoulder_pitch: -0.625, r_shoulder_roll: -0.2,
    r_elbow: -0.15}
- t: 1.7391
  phase: 6.0868
  com_height: 0.1459
  pose: {l_hip_pitch: -2.29, l_knee: 2.54, l_ankle_pitch: -0.8, r_hip_pitch: -2.29, r_knee: 2.54, r_ankle_pitch: -0.8, waist_pitch: 1.2,
    l_shoulder_pitch: -0.75, l_shoulder_roll: 0.2, l_elbow: -0.2, neck_pitch: 1.2, r_shoulder_pitch: -0.75, r_shoulder_roll: -0.2,
    r_elbow: -0.2}
- t: 1.7668
  phase: 6.1838
  com_height: 0.1436
  pose: {l_hip_pitch: -2.245, l_knee: 2.52, l_ankle_pitch: -0.7, r_hip_pitch: -2.245, r_knee: 2.52, r_ankle_pitch: -0.7, waist_pitch: 1.05,
    l_shoulder_pitch: -0.875, l_shoulder_roll: 0.2, l_elbow: -0.25, neck_pitch: 1.2, r_shoulder_pitch: -0.875, r_shoulder_roll: -0.2,
    r_elbow: -0.25}
- t: 1.7952
  phase: 6.2832
  com_height: 0.1334
  pose: {l_hip_pitch: -2.2, l_knee: 2.5, l_ankle_pitch: -0.6, r_hip_pitch: -2.2, r_knee: 2.5, r_ankle_pitch: -0.6, waist_pitch: 0.9,
    l_shoulder_pitch: -1.0, l_shoulder_roll: 0.2, l_elbow: -0.3, neck_pitch: 1.2, r_shoulder_pitch: -1.0, r_shoulder_roll: -0.2,
    r_elbow: -0.3}

