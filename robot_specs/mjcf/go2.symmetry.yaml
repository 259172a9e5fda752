schema_version: 1
generator: morphoid 0.1.0
document_sha256: 36e4b3682d31fd0257738a1f1822254948c00722be89862857ecd926b1612c3c
robot:
  name: go2
  source: mujoco_menagerie:unitree_go2/go2.xml
  sha256: fb884943f0c676ce41c5089658ebda3a9089d67382effee6ecea1b144734c3d8
  base: floating
  length_scale: 0.430671089122
  mass: 15.206408
  format: mjcf
joints:
- {name: FL_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: FL_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: FL_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_calf_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 3
  instances: [FL_hip_joint, FR_hip_joint, RL_hip_joint, RR_hip_joint]
body_classes:
- links: [base]
  mass: 6.921
  principal_moments: [0.0244531, 0.0980771, 0.107027]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 0.678
  principal_moments: [0.000479967, 0.000596003, 0.00088403]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.152
  principal_moments: [0.000878787, 0.00584149, 0.00594973]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.241352
  principal_moments: [5.31397e-05, 0.00146356, 0.0014901]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [3, 4, 5, 0, 1, 2, 9, 10, 11, 6, 7, 8]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.000563
      gravity_torque: 0.0
      com: 0.0
      parameters: 0.00241
    diagnosis:
    - source_link: base
      image_link: base
      quantity: rotational inertia
      source_value: ixy -0.0001217 kg m^2
      image_value: ixy 0.0001217 kg m^2
      relative: 0.0024131
      scaled: 0.00332001
      scale: its largest entry
      test: composite_inertia
      contribution: 1.0
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00165283, 0.0, 0.00042388, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.000563
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: base rotational inertia (s_xz)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+1 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.483
    momentum_linear: 1.59
    momentum_angular: 1.29
    composite_inertia: 0.256
    gravity_torque: 0.0949
    com: 0.103
    parameters: 1.82
  diagnosis:
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.0544
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.0544
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.0544
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.0544
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 0.492672
    scaled: 0.0249192
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+1 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.483
    momentum_linear: 1.59
    momentum_angular: 1.29
    composite_inertia: 0.256
    gravity_torque: 0.0949
    com: 0.103
    parameters: 1.82
  diagnosis:
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.233
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.233
  - source_link: FR_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
  - source_link: RR_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 0.492672
    scaled: 0.0249192
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 2.09 (41% of its range), FR_thigh_joint
    by 2.09 (41% of its range), RL_thigh_joint by 2.09 (41% of its range) (+1 more); limit residual 0.414
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.00104
    momentum_angular: 0.0837
    composite_inertia: 0.0264
    gravity_torque: 0.0461
    com: 0.0461
    parameters: 2.0
  diagnosis:
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 2.0
    scaled: 0.10116
    scale: L
    test: momentum_angular
    contribution: 0.988
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+5 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.483
    momentum_linear: 1.59
    momentum_angular: 1.29
    composite_inertia: 0.259
    gravity_torque: 0.1
    com: 0.102
    parameters: 1.94
  diagnosis:
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.233
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.233
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, -0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 1.93837
    scaled: 0.0980423
    scale: L
  - source_link: RL_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
  - source_link: RR_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+5 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.483
    momentum_linear: 1.59
    momentum_angular: 1.29
    composite_inertia: 0.259
    gravity_torque: 0.1
    com: 0.102
    parameters: 1.94
  diagnosis:
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.233
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
    test: momentum_linear
    contribution: 0.233
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, -0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 1.93837
    scaled: 0.0980423
    scale: L
  - source_link: RL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
  - source_link: RR_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.339935
    scale: L
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.006296, 0.09488, -0.1414] m'
    image_value: '[0.006296, -0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
  - source_link: RR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.006296, -0.09488, -0.1414] m'
    image_value: '[0.006296, 0.09488, -0.1414] m'
    relative: 1.11351
    scaled: 0.440605
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 2.09 (41% of its range), FR_thigh_joint
    by 2.09 (41% of its range), RL_thigh_joint by 2.09 (41% of its range) (+1 more); limit residual 0.414
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.00104
    momentum_angular: 0.0837
    composite_inertia: 0.0263
    gravity_torque: 0.0461
    com: 0.0461
    parameters: 2.0
  diagnosis:
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 2.0
    scaled: 0.10116
    scale: L
    test: momentum_angular
    contribution: 0.988
artifacts:
  representations: {file: go2.symmetry.npz, sha256: e95ad1cdc4a07001fe729047e636c79aae354537eb7b26cc50c686ec9c068d2c}
