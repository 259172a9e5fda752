schema_version: 1
generator: morphoid 0.1.0
document_sha256: 653adbbd242af83708657aea54a13952792cef725e337940c3505f6814e86a2e
robot:
  name: icub_reduced
  source: example-robot-data:icub_description/robots/icub_reduced.urdf
  sha256: 8f9b21a2128ec0259e56c11f4f1e629f7707bf229ecbad9aeb9d05144b1864b4
  base: floating
  length_scale: 0.583946652752
  mass: 28.346871
joints:
- {name: l_hip_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_hip_roll, type: revolute, nq: 1, nv: 1}
- {name: l_hip_yaw, type: revolute, nq: 1, nv: 1}
- {name: l_knee, type: revolute, nq: 1, nv: 1}
- {name: l_ankle_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_ankle_roll, type: revolute, nq: 1, nv: 1}
- {name: r_hip_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_hip_roll, type: revolute, nq: 1, nv: 1}
- {name: r_hip_yaw, type: revolute, nq: 1, nv: 1}
- {name: r_knee, type: revolute, nq: 1, nv: 1}
- {name: r_ankle_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_ankle_roll, type: revolute, nq: 1, nv: 1}
- {name: torso_pitch, type: revolute, nq: 1, nv: 1}
- {name: torso_roll, type: revolute, nq: 1, nv: 1}
- {name: torso_yaw, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_roll, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_yaw, type: revolute, nq: 1, nv: 1}
- {name: l_elbow, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_prosup, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_yaw, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_roll, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_yaw, type: revolute, nq: 1, nv: 1}
- {name: r_elbow, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_prosup, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_yaw, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 6
  instances: [l_hip_pitch, r_hip_pitch]
- label: b2
  dof: 17
  instances: [torso_pitch]
body_classes:
- links: [base_link]
  mass: 4.720001
  principal_moments: [1.0e-06, 1.0e-06, 2.0e-06]
- links: [l_hip_1]
  mass: 0.754
  principal_moments: [0.00034643, 0.000471055, 0.000510385]
- links: [l_hip_2]
  mass: 0.526
  principal_moments: [0.000293681, 0.000562021, 0.000738049]
- links: [l_upper_leg]
  mass: 2.175
  principal_moments: [0.00142207, 0.00755397, 0.0075919]
- links: [l_lower_leg]
  mass: 1.264
  principal_moments: [0.000987755, 0.00420882, 0.00446057]
- links: [l_ankle_1]
  mass: 0.746
  principal_moments: [0.000307391, 0.000638138, 0.000689358]
- links: [l_ankle_2, r_ankle_2]
  mass: 0.861
  principal_moments: [0.00151965, 0.00359414, 0.00456622]
- links: [r_hip_1]
  mass: 0.754
  principal_moments: [0.0, 0.0, 0.0]
- links: [r_hip_2]
  mass: 0.526
  principal_moments: [0.0, 0.0, 0.0]
- links: [r_upper_leg]
  mass: 2.175
  principal_moments: [0.0, 0.0, 0.0]
- links: [r_lower_leg]
  mass: 1.264
  principal_moments: [0.0, 0.0, 0.0]
- links: [r_ankle_1]
  mass: 0.746
  principal_moments: [0.0, 0.0, 0.0]
- links: [torso_1]
  mass: 0.1
  principal_moments: [0.000451763, 0.00114364, 0.001236]
- links: [torso_2]
  mass: 0.1
  principal_moments: [0.00052876, 0.00180504, 0.002031]
- links: [chest]
  mass: 6.44687
  principal_moments: [0.0721331, 0.083665, 0.136043]
- links: [l_shoulder_1]
  mass: 0.189
  principal_moments: [9.33099e-06, 5.4421e-05, 5.4862e-05]
- links: [l_shoulder_2, r_shoulder_2]
  mass: 0.179
  principal_moments: [6.90037e-05, 0.000113192, 0.000137205]
- links: [l_shoulder_3, r_shoulder_3]
  mass: 0.884
  principal_moments: [0.00032852, 0.000740928, 0.000758214]
- links: [l_elbow_1, r_elbow_1]
  mass: 0.074
  principal_moments: [9.22313e-06, 2.83079e-05, 3.007e-05]
- links: [l_forearm, r_forearm]
  mass: 0.525
  principal_moments: [0.000163844, 0.000698761, 0.000765426]
- links: [l_wrist_1, r_wrist_1]
  mass: 0.1
  principal_moments: [0.0, 0.0, 0.0]
- links: [l_hand, r_hand]
  mass: 0.213
  principal_moments: [0.000155142, 0.000247503, 0.000383028]
- links: [r_shoulder_1]
  mass: 0.189
  principal_moments: [2.41995e-05, 0.000113201, 0.000123]
group:
  label: C1
  order: 1
  point_group: C1
  generators: []
  cayley: [[0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: exact
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 0.0
      com: 0.0
      parameters: 0.0
    diagnosis: []
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_hip_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_hip_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_upper_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_lower_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_ankle_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_ankle_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_hip_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_hip_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_upper_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_lower_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_ankle_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_ankle_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      chest: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_elbow_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_wrist_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_shoulder_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_shoulder_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_shoulder_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_elbow_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_wrist_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.334
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: r_upper_leg rotational inertia (s_xz)
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: torso_yaw by 3.14 (153% of its range), torso_pitch
    by 1.08 (58% of its range), l_hip_roll by 1.36 (57% of its range) (+3 more); limit residual 1.53 >
    0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.331
    momentum_linear: 0.044
    momentum_angular: 0.0399
    composite_inertia: 0.0249
    gravity_torque: 0.0101
    com: 0.00779
    parameters: 61.6
  diagnosis:
  - source_link: l_upper_leg
    image_link: r_upper_leg
    quantity: rotational inertia
    source_value: ixx 0.007591 kg m^2
    image_value: ixx 0 kg m^2
    relative: 1.0
    scaled: 1.42322
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.645
  - source_link: l_lower_leg
    image_link: r_lower_leg
    quantity: rotational inertia
    source_value: iyy 0.004451 kg m^2
    image_value: iyy 0 kg m^2
    relative: 1.0
    scaled: 1.39574
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.543
  - source_link: r_upper_leg
    image_link: l_upper_leg
    quantity: rotational inertia
    source_value: ixx 0 kg m^2
    image_value: ixx 0.007591 kg m^2
    relative: 61.6496
    scaled: 61.6496
    scale: its largest entry
  - source_link: r_lower_leg
    image_link: l_lower_leg
    quantity: rotational inertia
    source_value: iyy 0 kg m^2
    image_value: iyy 0.004451 kg m^2
    relative: 35.4464
    scaled: 35.4464
    scale: its largest entry
  - source_link: r_ankle_1
    image_link: l_ankle_1
    quantity: rotational inertia
    source_value: iyy 0 kg m^2
    image_value: iyy 0.0006878 kg m^2
    relative: 5.64008
    scaled: 5.64008
    scale: its largest entry
  - source_link: r_hip_2
    image_link: l_hip_2
    quantity: rotational inertia
    source_value: iyy 0 kg m^2
    image_value: iyy 0.000738 kg m^2
    relative: 5.55253
    scaled: 5.55253
    scale: its largest entry
  - source_link: r_hip_1
    image_link: l_hip_1
    quantity: rotational inertia
    source_value: izz 0 kg m^2
    image_value: izz 0.0005103 kg m^2
    relative: 4.42891
    scaled: 4.42891
    scale: its largest entry
  - source_link: chest
    image_link: chest
    quantity: joint origin
    source_value: '[0.0055, -1.46e-08, 4.041e-08] m'
    image_value: '[-0.0055, 1.46e-08, 4.041e-08] m'
    relative: 1.88377
    scaled: 0.0188377
    scale: L
  - source_link: l_ankle_1
    image_link: r_ankle_1
    quantity: rotational inertia
    source_value: iyy 0.0006878 kg m^2
    image_value: iyy 0 kg m^2
    relative: 1.0
    scaled: 1.43712
    scale: its largest entry
  - source_link: l_hip_1
    image_link: r_hip_1
    quantity: rotational inertia
    source_value: izz 0.0005103 kg m^2
    image_value: izz 0 kg m^2
    relative: 1.0
    scaled: 1.52091
    scale: its largest entry
  - source_link: l_hip_2
    image_link: r_hip_2
    quantity: rotational inertia
    source_value: iyy 0.000738 kg m^2
    image_value: iyy 0 kg m^2
    relative: 1.0
    scaled: 1.31841
    scale: its largest entry
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: torso_yaw by 3.14 (153% of its range), torso_pitch
    by 1.08 (58% of its range), l_hip_roll by 1.36 (57% of its range) (+3 more); limit residual 1.53 >
    0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0126
    momentum_linear: 0.044
    momentum_angular: 0.0308
    composite_inertia: 0.0261
    gravity_torque: 0.0101
    com: 0.00779
    parameters: 1.88
  diagnosis:
  - source_link: chest
    image_link: chest
    quantity: joint origin
    source_value: '[0.0055, 1.46e-08, 4.041e-08] m'
    image_value: '[-0.0055, 1.46e-08, 4.041e-08] m'
    relative: 1.88377
    scaled: 0.0188377
    scale: L
  - source_link: l_shoulder_1
    image_link: r_shoulder_1
    quantity: rotational inertia
    source_value: ixx 5.442e-05 kg m^2
    image_value: ixx 0.000123 kg m^2
    relative: 0.521292
    scaled: 0.521292
    scale: its largest entry
  - source_link: r_shoulder_1
    image_link: l_shoulder_1
    quantity: rotational inertia
    source_value: ixx 0.000123 kg m^2
    image_value: ixx 5.442e-05 kg m^2
    relative: 0.521292
    scaled: 0.521292
    scale: its largest entry
  - source_link: l_ankle_1
    image_link: l_ankle_1
    quantity: CoM
    source_value: '[-0.0054, -0.00163, 0.0172] m'
    image_value: '[-0.0054, 0.00163, 0.0172] m'
    relative: 0.180108
    scaled: 0.00558304
    scale: L
  - source_link: r_ankle_1
    image_link: r_ankle_1
    quantity: CoM
    source_value: '[-0.0054, -0.00163, -0.0172] m'
    image_value: '[-0.0054, 0.00163, -0.0172] m'
    relative: 0.180097
    scaled: 0.00558269
    scale: L
  - source_link: r_shoulder_3
    image_link: l_shoulder_3
    quantity: rotational inertia
    source_value: iyy 4.335e-05 kg m^2
    image_value: iyy 5.791e-05 kg m^2
    relative: 0.129904
    scaled: 0.129904
    scale: its largest entry
  - source_link: l_shoulder_3
    image_link: r_shoulder_3
    quantity: rotational inertia
    source_value: iyy 5.791e-05 kg m^2
    image_value: iyy 4.335e-05 kg m^2
    relative: 0.129903
    scaled: 0.129903
    scale: its largest entry
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.334 > tol 0.07
  residuals:
    mass_matrix_js: 0.334
    momentum_linear: 3.87e-05
    momentum_angular: 0.0379
    composite_inertia: 0.0129
    gravity_torque: 6.74e-06
    com: 5.35e-06
    parameters: 61.6
  diagnosis:
  - source_link: l_upper_leg
    image_link: r_upper_leg
    quantity: rotational inertia
    source_value: ixx 0.007591 kg m^2
    image_value: ixx 0 kg m^2
    relative: 1.0
    scaled: 1.42322
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.642
  - source_link: l_lower_leg
    image_link: r_lower_leg
    quantity: rotational inertia
    source_value: iyy 0.004451 kg m^2
    image_value: iyy 0 kg m^2
    relative: 1.0
    scaled: 1.39574
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.539
  - source_link: l_ankle_1
    image_link: r_ankle_1
    quantity: rotational inertia
    source_value: iyy 0.0006878 kg m^2
    image_value: iyy 0 kg m^2
    relative: 1.0
    scaled: 1.43712
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.388
  - source_link: r_upper_leg
    image_link: l_upper_leg
    quantity: rotational inertia
    source_value: ixx 0 kg m^2
    image_value: ixx 0.007591 kg m^2
    relative: 61.6496
    scaled: 61.6496
    scale: its largest entry
  - source_link: r_lower_leg
    image_link: l_lower_leg
    quantity: rotational inertia
    source_value: iyy 0 kg m^2
    image_value: iyy 0.004451 kg m^2
    relative: 35.4464
    scaled: 35.4464
    scale: its largest entry
  - source_link: r_ankle_1
    image_link: l_ankle_1
    quantity: rotational inertia
    source_value: iyy 0 kg m^2
    image_value: iyy 0.0006878 kg m^2
    relative: 5.64008
    scaled: 5.64008
    scale: its largest entry
  - source_link: r_hip_2
    image_link: l_hip_2
    quantity: rotational inertia
    source_value: iyy 0 kg m^2
    image_value: iyy 0.000738 kg m^2
    relative: 5.55253
    scaled: 5.55253
    scale: its largest entry
  - source_link: r_hip_1
    image_link: l_hip_1
    quantity: rotational inertia
    source_value: izz 0 kg m^2
    image_value: izz 0.0005103 kg m^2
    relative: 4.42891
    scaled: 4.42891
    scale: its largest entry
  - source_link: l_hip_1
    image_link: r_hip_1
    quantity: rotational inertia
    source_value: izz 0.0005103 kg m^2
    image_value: izz 0 kg m^2
    relative: 1.0
    scaled: 1.52091
    scale: its largest entry
  - source_link: l_hip_2
    image_link: r_hip_2
    quantity: rotational inertia
    source_value: iyy 0.000738 kg m^2
    image_value: iyy 0 kg m^2
    relative: 1.0
    scaled: 1.31841
    scale: its largest entry
  - source_link: l_shoulder_1
    image_link: r_shoulder_1
    quantity: rotational inertia
    source_value: ixx 5.442e-05 kg m^2
    image_value: ixx 0.000123 kg m^2
    relative: 0.521292
    scaled: 0.521292
    scale: its largest entry
  - source_link: r_shoulder_1
    image_link: l_shoulder_1
    quantity: rotational inertia
    source_value: ixx 0.000123 kg m^2
    image_value: ixx 5.442e-05 kg m^2
    relative: 0.521292
    scaled: 0.521292
    scale: its largest entry
  - source_link: l_shoulder_3
    image_link: r_shoulder_3
    quantity: rotational inertia
    source_value: iyy 5.791e-05 kg m^2
    image_value: iyy 4.335e-05 kg m^2
    relative: 0.129903
    scaled: 0.129903
    scale: its largest entry
  - source_link: r_shoulder_3
    image_link: l_shoulder_3
    quantity: rotational inertia
    source_value: iyy 4.335e-05 kg m^2
    image_value: iyy 5.791e-05 kg m^2
    relative: 0.129903
    scaled: 0.129903
    scale: its largest entry
  - source_link: chest
    image_link: chest
    quantity: rotational inertia
    source_value: iyz -0.004567 kg m^2
    image_value: iyz 0.004567 kg m^2
    relative: 0.115871
    scaled: 0.158602
    scale: its largest entry
artifacts:
  representations: {file: icub_reduced.symmetry.npz, sha256: 0348d09cbd4c43b9e682969fcb3ac5def90bede8a00fb088906b4440c49b0fab}
