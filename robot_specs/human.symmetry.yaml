schema_version: 1
generator: morphoid 0.1.0
document_sha256: 54e4816647c9eb14de890ded6ed6ca33318418e235609b1285f8010eaed3df19
robot:
  name: human
  source: example-robot-data:human_description/robots/human.urdf
  sha256: dd07967adaa5d4b4aee3e1537ccedca80cff996a2cda04090e0d88ca7c792c90
  base: floating
  length_scale: 1.01384712852
  mass: 74.712
joints:
- {name: left_hip_Z, type: revolute, nq: 1, nv: 1}
- {name: left_hip_X, type: revolute, nq: 1, nv: 1}
- {name: left_hip_Y, type: revolute, nq: 1, nv: 1}
- {name: left_knee_Z, type: revolute, nq: 1, nv: 1}
- {name: left_ankle_Z, type: revolute, nq: 1, nv: 1}
- {name: left_ankle_X, type: revolute, nq: 1, nv: 1}
- {name: middle_lumbar_Z, type: revolute, nq: 1, nv: 1}
- {name: middle_lumbar_X, type: revolute, nq: 1, nv: 1}
- {name: middle_thoracic_Z, type: revolute, nq: 1, nv: 1}
- {name: middle_thoracic_X, type: revolute, nq: 1, nv: 1}
- {name: middle_thoracic_Y, type: revolute, nq: 1, nv: 1}
- {name: left_clavicle_joint_X, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_Z, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_X, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_Y, type: revolute, nq: 1, nv: 1}
- {name: left_elbow_Z, type: revolute, nq: 1, nv: 1}
- {name: left_elbow_Y, type: revolute, nq: 1, nv: 1}
- {name: left_wrist_Z, type: revolute, nq: 1, nv: 1}
- {name: left_wrist_X, type: revolute, nq: 1, nv: 1}
- {name: middle_cervical_Z, type: revolute, nq: 1, nv: 1}
- {name: middle_cervical_X, type: revolute, nq: 1, nv: 1}
- {name: middle_cervical_Y, type: revolute, nq: 1, nv: 1}
- {name: right_clavicle_joint_X, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_Z, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_X, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_Y, type: revolute, nq: 1, nv: 1}
- {name: right_elbow_Z, type: revolute, nq: 1, nv: 1}
- {name: right_elbow_Y, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_Z, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_X, type: revolute, nq: 1, nv: 1}
- {name: right_hip_Z, type: revolute, nq: 1, nv: 1}
- {name: right_hip_X, type: revolute, nq: 1, nv: 1}
- {name: right_hip_Y, type: revolute, nq: 1, nv: 1}
- {name: right_knee_Z, type: revolute, nq: 1, nv: 1}
- {name: right_ankle_Z, type: revolute, nq: 1, nv: 1}
- {name: right_ankle_X, type: revolute, nq: 1, nv: 1}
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
  instances: [left_hip_Z, right_hip_Z]
- label: b2
  dof: 24
  instances: [middle_lumbar_Z]
body_classes:
- links: [middle_pelvis]
  mass: 10.65
  principal_moments: [0.0791794, 0.0874243, 0.101466]
- links: [left_upperleg_virtual, left_upperleg_virtual_2, left_foot_virtual, middle_abdomen_virtual, middle_thorax_virtual,
    middle_thorax_virtual_2, left_upperarm_virtual, left_upperarm_virtual_2, left_lowerarm_virtual, left_hand_virtual,
    middle_head_virtual, middle_head_virtual_2, right_upperarm_virtual, right_upperarm_virtual_2, right_lowerarm_virtual,
    right_hand_virtual, right_upperleg_virtual, right_upperleg_virtual_2, right_foot_virtual]
  mass: 0.0
  principal_moments: [0.0, 0.0, 0.0]
- links: [left_upperleg, right_upperleg]
  mass: 9.22
  principal_moments: [0.0387466, 0.150207, 0.160997]
- links: [left_lowerleg, right_lowerleg]
  mass: 3.6
  principal_moments: [0.00689093, 0.0544335, 0.0550756]
- links: [left_foot, right_foot]
  mass: 0.9
  principal_moments: [0.000725153, 0.00364814, 0.00392671]
- links: [middle_abdomen]
  mass: 12.25
  principal_moments: [0.0211709, 0.0475739, 0.0610952]
- links: [middle_thorax]
  mass: 11.97
  principal_moments: [0.0261229, 0.0587049, 0.0753822]
- links: [left_clavicle, right_clavicle]
  mass: 0.156
  principal_moments: [2.96985e-05, 0.000249735, 0.000279433]
- links: [left_upperarm, right_upperarm]
  mass: 1.8
  principal_moments: [0.00265699, 0.013041, 0.014122]
- links: [left_lowerarm, right_lowerarm]
  mass: 1.28
  principal_moments: [0.00119937, 0.00773758, 0.00825306]
- links: [left_hand, right_hand]
  mass: 0.45
  principal_moments: [0.00185864, 0.00480496, 0.0057764]
- links: [middle_head]
  mass: 5.03
  principal_moments: [0.016957, 0.0273908, 0.0304722]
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
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      middle_pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upperleg_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_upperleg_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_foot_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      middle_abdomen_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_abdomen: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      middle_thorax_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_thorax_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      middle_thorax: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_clavicle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upperarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_upperarm_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_upperarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_lowerarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_lowerarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hand_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      middle_head_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_head_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_head: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_clavicle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_upperarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_upperarm_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_upperarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_lowerarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_lowerarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_hand_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_upperleg_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_upperleg_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_foot_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
rejected:
- name: s_n[0.975,0.224,0]
  description: reflection through the plane with normal [0.975,0.224,0]
  R: [[-0.8995156235, -0.4368885934, 0.0], [-0.4368885934, 0.8995156235, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: left_hip_X by 2.62 (100% of its range), right_hip_Y
    by 2.62 (100% of its range), middle_cervical_Y by 3.14 (100% of its range) (+13 more); limit residual
    1 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.205
    momentum_linear: 0.0559
    momentum_angular: 0.0705
    composite_inertia: 0.0739
    gravity_torque: 0.0154
    com: 0.0164
    parameters: 1.21
  diagnosis:
  - source_link: middle_pelvis
    image_link: middle_pelvis
    quantity: CoM
    source_value: '[-0.01606, -0.03559, -0.001] m'
    image_value: '[0.03, -0.025, -0.001] m'
    relative: 1.20996
    scaled: 0.0466204
    scale: L
  - source_link: middle_abdomen
    image_link: middle_abdomen
    quantity: rotational inertia
    source_value: ixy -0.01968 kg m^2
    image_value: ixy 0.01968 kg m^2
    relative: 0.693459
    scaled: 1.16924
    scale: its largest entry
  - source_link: middle_thorax
    image_link: middle_thorax
    quantity: rotational inertia
    source_value: ixy -0.02428 kg m^2
    image_value: ixy 0.02428 kg m^2
    relative: 0.693373
    scaled: 1.16901
    scale: its largest entry
  - source_link: left_clavicle
    image_link: left_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.473329
    scaled: 0.6868
    scale: its largest entry
  - source_link: right_clavicle
    image_link: right_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.473329
    scaled: 0.6868
    scale: its largest entry
  - source_link: left_hand
    image_link: left_hand
    quantity: rotational inertia
    source_value: ixy -0.00073 kg m^2
    image_value: ixy 0.00073 kg m^2
    relative: 0.294275
    scaled: 0.408193
    scale: its largest entry
  - source_link: right_hand
    image_link: right_hand
    quantity: rotational inertia
    source_value: ixy -0.00073 kg m^2
    image_value: ixy 0.00073 kg m^2
    relative: 0.294275
    scaled: 0.408193
    scale: its largest entry
  - source_link: left_upperarm_virtual
    image_link: left_upperarm_virtual
    quantity: joint origin
    source_value: '[0.02557, -0.07096, 0] m'
    image_value: '[0.03996, -0.06397, 0] m'
    relative: 0.21213
    scaled: 0.0157815
    scale: L
  - source_link: right_upperarm_virtual
    image_link: right_upperarm_virtual
    quantity: joint origin
    source_value: '[0.02557, -0.07096, 0] m'
    image_value: '[0.03996, -0.06397, 0] m'
    relative: 0.21213
    scaled: 0.0157815
    scale: L
  - source_link: left_upperleg
    image_link: left_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.147852
    scaled: 0.0276176
    scale: L
  - source_link: right_upperleg
    image_link: right_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.147852
    scaled: 0.0276176
    scale: L
  - source_link: left_foot
    image_link: left_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.136361
    scaled: 0.00986342
    scale: L
  - source_link: right_foot
    image_link: right_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.136361
    scaled: 0.00986342
    scale: L
  - source_link: left_upperarm
    image_link: left_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.111736
    scaled: 0.0138088
    scale: L
  - source_link: right_upperarm
    image_link: right_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.111736
    scaled: 0.0138088
    scale: L
- name: r180_[0.224,-0.975,0]
  description: rotation by 180 deg about [0.224,-0.975,0]
  R: [[-0.8995156235, -0.4368885934, 0.0], [-0.4368885934, 0.8995156235, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: middle_lumbar_X by 3.14 (200% of its range), left_hip_Y
    by 2.62 (100% of its range), right_hip_X by 2.62 (100% of its range) (+6 more); limit residual 2 >
    0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0264
    composite_inertia: 0.0581
    gravity_torque: 0.00665
    com: 0.00665
    parameters: 1.21
  diagnosis:
  - source_link: middle_pelvis
    image_link: middle_pelvis
    quantity: CoM
    source_value: '[-0.01606, -0.03559, 0.001] m'
    image_value: '[0.03, -0.025, -0.001] m'
    relative: 1.21104
    scaled: 0.0466621
    scale: L
    test: composite_inertia
    contribution: 0.966
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: middle_thoracic_Y by 3.14 (150% of its range),
    middle_cervical_Y by 3.14 (100% of its range), right_shoulder_Z by 3.14 (50% of its range) (+5 more);
    limit residual 1.5 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.205
    momentum_linear: 0.0523
    momentum_angular: 0.0573
    composite_inertia: 0.0462
    gravity_torque: 0.0106
    com: 0.00912
    parameters: 0.693
  diagnosis:
  - source_link: left_lowerarm
    image_link: left_lowerarm
    quantity: CoM
    source_value: '[-0.003, -0.12, 0.004] m'
    image_value: '[0.003, -0.12, 0.004] m'
    relative: 0.0499567
    scaled: 0.00591805
    scale: L
    test: mass_matrix_js
    contribution: 0.0882
  - source_link: middle_thorax
    image_link: middle_thorax
    quantity: rotational inertia
    source_value: ixy -0.02428 kg m^2
    image_value: ixy 0.02428 kg m^2
    relative: 0.693373
    scaled: 1.16901
    scale: its largest entry
  - source_link: left_clavicle
    image_link: left_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.473329
    scaled: 0.6868
    scale: its largest entry
  - source_link: right_clavicle
    image_link: right_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.473329
    scaled: 0.6868
    scale: its largest entry
  - source_link: left_hand
    image_link: left_hand
    quantity: rotational inertia
    source_value: ixy -0.00073 kg m^2
    image_value: ixy 0.00073 kg m^2
    relative: 0.294275
    scaled: 0.408193
    scale: its largest entry
  - source_link: right_hand
    image_link: right_hand
    quantity: rotational inertia
    source_value: ixy -0.00073 kg m^2
    image_value: ixy 0.00073 kg m^2
    relative: 0.294275
    scaled: 0.408193
    scale: its largest entry
  - source_link: left_upperarm_virtual
    image_link: left_upperarm_virtual
    quantity: joint origin
    source_value: '[0.008, -0.075, 0] m'
    image_value: '[-0.008, -0.075, 0] m'
    relative: 0.21213
    scaled: 0.0157815
    scale: L
  - source_link: right_upperarm_virtual
    image_link: right_upperarm_virtual
    quantity: joint origin
    source_value: '[0.008, -0.075, 0] m'
    image_value: '[-0.008, -0.075, 0] m'
    relative: 0.21213
    scaled: 0.0157815
    scale: L
  - source_link: left_upperleg
    image_link: right_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.147852
    scaled: 0.0276176
    scale: L
  - source_link: right_upperleg
    image_link: left_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.147852
    scaled: 0.0276176
    scale: L
  - source_link: left_foot
    image_link: right_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.136361
    scaled: 0.00986342
    scale: L
  - source_link: right_foot
    image_link: left_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.136361
    scaled: 0.00986342
    scale: L
  - source_link: left_upperarm
    image_link: left_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.111736
    scaled: 0.0138088
    scale: L
  - source_link: right_upperarm
    image_link: right_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.111736
    scaled: 0.0138088
    scale: L
artifacts:
  representations: {file: human.symmetry.npz, sha256: 4770fef53079ca1afa2b2a3dd2efc81fb986e4e25cfd091db73013ab6b470cea}
