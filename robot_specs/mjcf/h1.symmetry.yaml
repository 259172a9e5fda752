schema_version: 1
generator: morphoid 0.1.0
document_sha256: 3c636d5d8300b8e65736fbaced13b719fbd2c23eb21685ec6505201628453010
robot:
  name: h1
  source: mujoco_menagerie:unitree_h1/h1.xml
  sha256: 2a39649d2f9a9016d9bab321dd003979f5a1ca52f341490d35fbffd6d53d05a8
  base: floating
  length_scale: 1.04465443011
  mass: 51.437
  format: mjcf
joints:
- {name: left_hip_yaw, type: revolute, nq: 1, nv: 1}
- {name: left_hip_roll, type: revolute, nq: 1, nv: 1}
- {name: left_hip_pitch, type: revolute, nq: 1, nv: 1}
- {name: left_knee, type: revolute, nq: 1, nv: 1}
- {name: left_ankle, type: revolute, nq: 1, nv: 1}
- {name: right_hip_yaw, type: revolute, nq: 1, nv: 1}
- {name: right_hip_roll, type: revolute, nq: 1, nv: 1}
- {name: right_hip_pitch, type: revolute, nq: 1, nv: 1}
- {name: right_knee, type: revolute, nq: 1, nv: 1}
- {name: right_ankle, type: revolute, nq: 1, nv: 1}
- {name: torso, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_pitch, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_roll, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_yaw, type: revolute, nq: 1, nv: 1}
- {name: left_elbow, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_pitch, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_roll, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_yaw, type: revolute, nq: 1, nv: 1}
- {name: right_elbow, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 5
  instances: [left_hip_yaw, right_hip_yaw]
- label: b2
  dof: 9
  instances: [torso]
body_classes:
- links: [pelvis]
  mass: 5.39
  principal_moments: [0.00824619, 0.0445821, 0.0490211]
- links: [left_hip_yaw_link, right_hip_yaw_link]
  mass: 2.244
  principal_moments: [0.00189201, 0.00296885, 0.00304494]
- links: [left_hip_roll_link, right_hip_roll_link]
  mass: 2.232
  principal_moments: [0.00205492, 0.00225325, 0.00243264]
- links: [left_hip_pitch_link, right_hip_pitch_link]
  mass: 4.152
  principal_moments: [0.00510909, 0.0821457, 0.0829503]
- links: [left_knee_link, right_knee_link]
  mass: 1.721
  principal_moments: [0.0019428, 0.0123104, 0.0125237]
- links: [left_ankle_link, right_ankle_link]
  mass: 0.446
  principal_moments: [0.000214202, 0.00218961, 0.00220848]
- links: [torso_link]
  mass: 17.789
  principal_moments: [0.127837, 0.409628, 0.487315]
- links: [left_shoulder_pitch_link, right_shoulder_pitch_link]
  mass: 1.033
  principal_moments: [0.000858198, 0.000987113, 0.00129936]
- links: [left_shoulder_roll_link, right_shoulder_roll_link]
  mass: 0.793
  principal_moments: [0.00100336, 0.00158256, 0.00170388]
- links: [left_shoulder_yaw_link, right_shoulder_yaw_link]
  mass: 0.839
  principal_moments: [0.000622687, 0.00370367, 0.00408038]
- links: [left_elbow_link, right_elbow_link]
  mass: 0.669
  principal_moments: [0.000408305, 0.00600579, 0.00601829]
group:
  label: C2
  order: 2
  point_group: Cs
  generators: [s_xz]
  cayley: [[0, 1], [1, 0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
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
      pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_ankle_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_ankle_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_shoulder_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_shoulder_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [5, 6, 7, 8, 9, 0, 1, 2, 3, 4, 10, 15, 16, 17, 18, 11, 12, 13, 14]
      sign: [-1, -1, 1, 1, 1, -1, -1, 1, 1, 1, -1, 1, -1, -1, 1, 1, -1, -1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0341
      momentum_angular: 0.0129
      composite_inertia: 0.00458
      gravity_torque: 0.00261
      com: 0.00186
      parameters: 0.0273
    diagnosis:
    - source_link: torso_link
      image_link: torso_link
      quantity: CoM
      source_value: '[0.000489, -0.002797, 0.2048] m'
      image_value: '[0.000489, 0.002797, 0.2048] m'
      relative: 0.0273065
      scaled: 0.00535488
      scale: L
      test: momentum_linear
      contribution: 1.0
    link_residuals:
      pelvis: [0.0, 0.0, 0.00176911, 0.0, 0.0, 0.0, 0.0, 0.00260737, 0.0, 0.000119929, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      left_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_ankle_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_ankle_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_link: [0.0, 0.0, 0.0273065, 0.0, 0.0, 0.0, 0.0, 0.00165599, 0.0, 0.0022972, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      left_shoulder_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_shoulder_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0341
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: torso_link CoM (s_xz)
rejected:
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: left_hip_yaw by 3.14 (365% of its range), right_hip_yaw
    by 3.14 (365% of its range), torso by 3.14 (67% of its range); limit residual 3.65 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.503
    momentum_linear: 0.843
    momentum_angular: 0.475
    composite_inertia: 0.149
    gravity_torque: 0.0348
    com: 0.0202
    parameters: 1.64
  diagnosis:
  - source_link: right_hip_pitch_link
    image_link: right_hip_pitch_link
    quantity: CoM
    source_value: '[0.00746, 0.0919, -0.08193] m'
    image_value: '[0.00746, -0.0919, -0.08193] m'
    relative: 1.49014
    scaled: 0.175943
    scale: L
    test: momentum_linear
    contribution: 0.217
  - source_link: left_hip_pitch_link
    image_link: left_hip_pitch_link
    quantity: CoM
    source_value: '[0.00746, -0.0919, -0.08193] m'
    image_value: '[0.00746, 0.0919, -0.08193] m'
    relative: 1.49014
    scaled: 0.175943
    scale: L
    test: momentum_linear
    contribution: 0.216
  - source_link: right_knee_link
    image_link: right_knee_link
    quantity: CoM
    source_value: '[-0.00136, 0.1102, -0.1384] m'
    image_value: '[-0.00136, -0.1102, -0.1384] m'
    relative: 1.24604
    scaled: 0.211055
    scale: L
    test: momentum_linear
    contribution: 0.122
  - source_link: left_knee_link
    image_link: left_knee_link
    quantity: CoM
    source_value: '[-0.00136, -0.1102, -0.1384] m'
    image_value: '[-0.00136, 0.1102, -0.1384] m'
    relative: 1.24604
    scaled: 0.211055
    scale: L
    test: momentum_linear
    contribution: 0.122
  - source_link: left_ankle_link
    image_link: left_ankle_link
    quantity: CoM
    source_value: '[0.06722, -0.1155, -0.04497] m'
    image_value: '[0.06722, 0.1155, -0.04497] m'
    relative: 1.63834
    scaled: 0.221145
    scale: L
  - source_link: right_ankle_link
    image_link: right_ankle_link
    quantity: CoM
    source_value: '[0.06722, 0.1155, -0.04497] m'
    image_value: '[0.06722, -0.1155, -0.04497] m'
    relative: 1.63834
    scaled: 0.221145
    scale: L
  - source_link: left_hip_roll_link
    image_link: left_hip_roll_link
    quantity: CoM
    source_value: '[0.03367, 0.00319, -9e-05] m'
    image_value: '[0.03367, -0.00319, -9e-05] m'
    relative: 0.188652
    scaled: 0.00610728
    scale: L
  - source_link: right_hip_roll_link
    image_link: right_hip_roll_link
    quantity: CoM
    source_value: '[0.03367, -0.00319, -9e-05] m'
    image_value: '[0.03367, 0.00319, -9e-05] m'
    relative: 0.188652
    scaled: 0.00610728
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: left_hip_yaw by 3.14 (365% of its range), right_hip_yaw
    by 3.14 (365% of its range), torso by 3.14 (67% of its range); limit residual 3.65 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.503
    momentum_linear: 0.842
    momentum_angular: 0.475
    composite_inertia: 0.148
    gravity_torque: 0.0344
    com: 0.0204
    parameters: 1.64
  diagnosis:
  - source_link: left_hip_pitch_link
    image_link: right_hip_pitch_link
    quantity: CoM
    source_value: '[0.00746, 0.0919, -0.08193] m'
    image_value: '[0.00746, -0.0919, -0.08193] m'
    relative: 1.49014
    scaled: 0.175943
    scale: L
    test: momentum_linear
    contribution: 0.604
  - source_link: left_knee_link
    image_link: right_knee_link
    quantity: CoM
    source_value: '[-0.00136, 0.1102, -0.1384] m'
    image_value: '[-0.00136, -0.1102, -0.1384] m'
    relative: 1.24604
    scaled: 0.211055
    scale: L
    test: momentum_linear
    contribution: 0.283
  - source_link: left_ankle_link
    image_link: right_ankle_link
    quantity: CoM
    source_value: '[0.06722, 0.1155, -0.04497] m'
    image_value: '[0.06722, -0.1155, -0.04497] m'
    relative: 1.63834
    scaled: 0.221145
    scale: L
    test: momentum_linear
    contribution: 0.0721
  - source_link: right_ankle_link
    image_link: left_ankle_link
    quantity: CoM
    source_value: '[0.06722, -0.1155, -0.04497] m'
    image_value: '[0.06722, 0.1155, -0.04497] m'
    relative: 1.63834
    scaled: 0.221145
    scale: L
  - source_link: right_hip_pitch_link
    image_link: left_hip_pitch_link
    quantity: CoM
    source_value: '[0.00746, -0.0919, -0.08193] m'
    image_value: '[0.00746, 0.0919, -0.08193] m'
    relative: 1.49014
    scaled: 0.175943
    scale: L
  - source_link: right_knee_link
    image_link: left_knee_link
    quantity: CoM
    source_value: '[-0.00136, -0.1102, -0.1384] m'
    image_value: '[-0.00136, 0.1102, -0.1384] m'
    relative: 1.24604
    scaled: 0.211055
    scale: L
  - source_link: left_hip_roll_link
    image_link: right_hip_roll_link
    quantity: CoM
    source_value: '[0.03367, -0.00319, -9e-05] m'
    image_value: '[0.03367, 0.00319, -9e-05] m'
    relative: 0.188652
    scaled: 0.00610728
    scale: L
  - source_link: right_hip_roll_link
    image_link: left_hip_roll_link
    quantity: CoM
    source_value: '[0.03367, 0.00319, -9e-05] m'
    image_value: '[0.03367, -0.00319, -9e-05] m'
    relative: 0.188652
    scaled: 0.00610728
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_hip_roll through [0.0, 0.0875, 0.1742] m; nearest
    joint of the same type is left_hip_roll, its line through [0.0, 0.0875, -0.1742] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_hip_roll through [0.0, -0.0875, 0.1742] m; nearest
    joint of the same type is right_hip_roll, its line through [0.0, -0.0875, -0.1742] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_hip_roll through [0.0, 0.0875, 0.1742] m; nearest
    joint of the same type is left_hip_roll, its line through [0.0, 0.0875, -0.1742] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_hip_roll through [0.0, -0.0875, 0.1742] m; nearest
    joint of the same type is right_hip_roll, its line through [0.0, -0.0875, -0.1742] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: h1.symmetry.npz, sha256: 75f5fa6fa5b213bc79e365560b5ffdbe4bf59477e8ef064198dc182779c60a25}
