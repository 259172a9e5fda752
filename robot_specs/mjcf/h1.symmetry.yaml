schema_version: 1
generator: morphoid 0.1.0
robot:
  name: h1
  source: mujoco_menagerie:unitree_h1/h1.xml
  sha256: 2a39649d2f9a9016d9bab321dd003979f5a1ca52f341490d35fbffd6d53d05a8
  base: floating
  length_scale: 1.0446544301078708
  mass: 51.437000000000005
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
  principal_moments: [0.008246190000000007, 0.04458210000000002, 0.04902110000000001]
- links: [left_hip_yaw_link, right_hip_yaw_link]
  mass: 2.244
  principal_moments: [0.00189201, 0.00296885, 0.003044940000000002]
- links: [left_hip_roll_link, right_hip_roll_link]
  mass: 2.232
  principal_moments: [0.00205492, 0.002253250000000001, 0.0024326400000000002]
- links: [left_hip_pitch_link, right_hip_pitch_link]
  mass: 4.152
  principal_moments: [0.00510909000000001, 0.08214570000000002, 0.08295030000000002]
- links: [left_knee_link, right_knee_link]
  mass: 1.721
  principal_moments: [0.0019428000000000006, 0.012310399999999999, 0.012523700000000006]
- links: [left_ankle_link, right_ankle_link]
  mass: 0.446
  principal_moments: [0.00021420199999999998, 0.0021896100000000003, 0.00220848]
- links: [torso_link]
  mass: 17.789
  principal_moments: [0.1278370000000001, 0.40962800000000005, 0.48731500000000005]
- links: [left_shoulder_pitch_link, right_shoulder_pitch_link]
  mass: 1.033
  principal_moments: [0.0008581980000000001, 0.0009871130000000002, 0.00129936]
- links: [left_shoulder_roll_link, right_shoulder_roll_link]
  mass: 0.793
  principal_moments: [0.0010033600000000002, 0.0015825599999999998, 0.0017038799999999994]
- links: [left_shoulder_yaw_link, right_shoulder_yaw_link]
  mass: 0.839
  principal_moments: [0.0006226870000000008, 0.0037036700000000005, 0.0040803800000000015]
- links: [left_elbow_link, right_elbow_link]
  mass: 0.669
  principal_moments: [0.00040830499999999965, 0.006005789999999998, 0.006018290000000001]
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
      relative: 0.02730649602353372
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
  reason: 'maps the joint limits outside their ranges: left_hip_yaw by 3.14, left_hip_roll by 3.14, left_hip_pitch
    by 3.14 (+8 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0897
    momentum_linear: 0.0581
    momentum_angular: 0.0712
    composite_inertia: 0.025
    gravity_torque: 0.005
    com: 0.00435
    parameters: 0.638
  diagnosis:
  - source_link: right_ankle_link
    image_link: right_ankle_link
    quantity: CoM
    source_value: '[0.06722, -0.1155, 0.04497] m'
    image_value: '[0.06722, -0.1155, -0.04497] m'
    relative: 0.6378340125043891
    scaled: 0.0860955
    scale: L
    test: mass_matrix_js
    contribution: 0.272
  - source_link: left_ankle_link
    image_link: left_ankle_link
    quantity: CoM
    source_value: '[0.06722, 0.1155, 0.04497] m'
    image_value: '[0.06722, 0.1155, -0.04497] m'
    relative: 0.6378340125043891
    scaled: 0.0860955
    scale: L
    test: mass_matrix_js
    contribution: 0.219
  - source_link: right_knee_link
    image_link: right_knee_link
    quantity: rotational inertia
    source_value: ixz -0.001086 kg m^2
    image_value: ixz 0.001086 kg m^2
    relative: 0.1742305829141178
    scaled: 0.246089
    scale: its largest entry
  - source_link: left_knee_link
    image_link: left_knee_link
    quantity: rotational inertia
    source_value: ixz -0.001086 kg m^2
    image_value: ixz 0.001086 kg m^2
    relative: 0.17423058291411778
    scaled: 0.246089
    scale: its largest entry
  - source_link: left_hip_pitch_link
    image_link: left_hip_pitch_link
    quantity: CoM
    source_value: '[-0.00746, 0.0919, -0.08193] m'
    image_value: '[0.00746, 0.0919, -0.08193] m'
    relative: 0.12096233577960626
    scaled: 0.0142822
    scale: L
  - source_link: right_hip_pitch_link
    image_link: right_hip_pitch_link
    quantity: CoM
    source_value: '[-0.00746, -0.0919, -0.08193] m'
    image_value: '[0.00746, -0.0919, -0.08193] m'
    relative: 0.12096233577960608
    scaled: 0.0142822
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: left_hip_yaw by 3.14, left_hip_roll by 3.14, left_hip_pitch
    by 3.14 (+8 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0897
    momentum_linear: 0.0505
    momentum_angular: 0.0681
    composite_inertia: 0.024
    gravity_torque: 0.00333
    com: 0.0031
    parameters: 0.638
  diagnosis:
  - source_link: left_ankle_link
    image_link: right_ankle_link
    quantity: CoM
    source_value: '[0.06722, -0.1155, 0.04497] m'
    image_value: '[0.06722, -0.1155, -0.04497] m'
    relative: 0.6378340125043891
    scaled: 0.0860955
    scale: L
    test: mass_matrix_js
    contribution: 0.846
  - source_link: right_ankle_link
    image_link: left_ankle_link
    quantity: CoM
    source_value: '[0.06722, 0.1155, 0.04497] m'
    image_value: '[0.06722, 0.1155, -0.04497] m'
    relative: 0.6378340125043891
    scaled: 0.0860955
    scale: L
  - source_link: left_knee_link
    image_link: right_knee_link
    quantity: rotational inertia
    source_value: ixz -0.001086 kg m^2
    image_value: ixz 0.001086 kg m^2
    relative: 0.17423058291411778
    scaled: 0.246089
    scale: its largest entry
  - source_link: right_knee_link
    image_link: left_knee_link
    quantity: rotational inertia
    source_value: ixz -0.001086 kg m^2
    image_value: ixz 0.001086 kg m^2
    relative: 0.17423058291411778
    scaled: 0.246089
    scale: its largest entry
  - source_link: right_hip_pitch_link
    image_link: left_hip_pitch_link
    quantity: CoM
    source_value: '[-0.00746, 0.0919, -0.08193] m'
    image_value: '[0.00746, 0.0919, -0.08193] m'
    relative: 0.12096233577960626
    scaled: 0.0142822
    scale: L
  - source_link: left_hip_pitch_link
    image_link: right_hip_pitch_link
    quantity: CoM
    source_value: '[-0.00746, -0.0919, -0.08193] m'
    image_value: '[0.00746, -0.0919, -0.08193] m'
    relative: 0.12096233577960608
    scaled: 0.0142822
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
