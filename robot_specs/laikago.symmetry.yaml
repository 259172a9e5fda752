schema_version: 1
generator: morphoid 0.1.0
document_sha256: 6ed1655b60c514f1dcb1245c6c558dd6a945f04147d0949e05399a0aebca523c
robot:
  name: laikago
  source: example-robot-data:laikago_description/urdf/laikago.urdf
  sha256: e3744eecf629d996ed5bab109f84f7ceee7df59fb89b711716e99598eb7d6bca
  base: floating
  length_scale: 0.472612909267
  mass: 25.433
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
- links: [trunk]
  mass: 13.733
  principal_moments: [0.0733281, 0.250684, 0.254491]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 1.096
  principal_moments: [0.000800926, 0.000885646, 0.000983491]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.528
  principal_moments: [0.00177389, 0.00928096, 0.00992391]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.301
  principal_moments: [5.18431e-05, 0.00696904, 0.00698385]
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
      trunk: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      mass_matrix_js: 0.00148
      momentum_linear: 0.00123
      momentum_angular: 0.00126
      composite_inertia: 0.00069
      gravity_torque: 0.000154
      com: 0.000154
      parameters: 0.00592
    diagnosis:
    - source_link: FL_calf
      image_link: FR_calf
      quantity: CoM
      source_value: '[-0.002196, -0.03662, -0.1234] m'
      image_value: '[-0.002196, -0.03738, -0.1234] m'
      relative: 0.0059199
      scaled: 0.00161231
      scale: L
      test: mass_matrix_js
      contribution: 0.126
    - source_link: RL_calf
      image_link: RR_calf
      quantity: CoM
      source_value: '[-0.002196, -0.03662, -0.1234] m'
      image_value: '[-0.002196, -0.03738, -0.1234] m'
      relative: 0.0059199
      scaled: 0.00161231
      scale: L
      test: mass_matrix_js
      contribution: 0.0563
    link_residuals:
      trunk: [0.0, 0.0, 0.00324515, 0.0, 0.0, 0.0, 0.0, 0.00166386, 0.0, 0.000413534, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0059199, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.00590986, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0059199, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.00590986, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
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
- tol: 0.00148
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: FR_calf CoM (s_xz)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 2.97 (155% of its range), FR_hip_joint
    by 2.97 (155% of its range), RL_hip_joint by 2.97 (155% of its range) (+1 more); limit residual 1.55
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.343
    momentum_linear: 1.2
    momentum_angular: 0.882
    composite_inertia: 0.148
    gravity_torque: 0.0907
    com: 0.0946
    parameters: 1.99
  diagnosis:
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.000482, 0.05701, -0.032] m'
    image_value: '[-0.000482, -0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
    test: momentum_linear
    contribution: 0.0926
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.000482, 0.05701, -0.032] m'
    image_value: '[-0.000482, -0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
    test: momentum_linear
    contribution: 0.0926
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.000482, -0.05701, -0.032] m'
    image_value: '[-0.000482, 0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
    test: momentum_linear
    contribution: 0.0922
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.000482, -0.05701, -0.032] m'
    image_value: '[-0.000482, 0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
    test: momentum_linear
    contribution: 0.0922
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.002284, -4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 1.99181
    scaled: 0.106493
    scale: L
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.002196, 0.03738, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.579833
    scaled: 0.158189
    scale: L
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.002196, 0.03738, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.579833
    scaled: 0.158189
    scale: L
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.002196, -0.03662, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.568979
    scaled: 0.154964
    scale: L
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.002196, -0.03662, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.568979
    scaled: 0.154964
    scale: L
  - source_link: FL_hip
    image_link: FL_hip
    quantity: CoM
    source_value: '[0.2178, 0.008134, 0.000864] m'
    image_value: '[0.2178, -0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
  - source_link: FR_hip
    image_link: FR_hip
    quantity: CoM
    source_value: '[0.2178, -0.008134, 0.000864] m'
    image_value: '[0.2178, 0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
  - source_link: RL_hip
    image_link: RL_hip
    quantity: CoM
    source_value: '[-0.2178, 0.008134, 0.000864] m'
    image_value: '[-0.2178, -0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
  - source_link: RR_hip
    image_link: RR_hip
    quantity: CoM
    source_value: '[-0.2178, -0.008134, 0.000864] m'
    image_value: '[-0.2178, 0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 2.97 (155% of its range), FR_hip_joint
    by 2.97 (155% of its range), RL_hip_joint by 2.97 (155% of its range) (+1 more); limit residual 1.55
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.343
    momentum_linear: 1.2
    momentum_angular: 0.882
    composite_inertia: 0.148
    gravity_torque: 0.0907
    com: 0.0946
    parameters: 1.99
  diagnosis:
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.000482, 0.05701, -0.032] m'
    image_value: '[-0.000482, -0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
    test: momentum_linear
    contribution: 0.289
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.000482, 0.05701, -0.032] m'
    image_value: '[-0.000482, -0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
    test: momentum_linear
    contribution: 0.289
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.002284, 4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 1.99181
    scaled: 0.106493
    scale: L
  - source_link: FR_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.000482, -0.05701, -0.032] m'
    image_value: '[-0.000482, 0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
  - source_link: RR_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.000482, -0.05701, -0.032] m'
    image_value: '[-0.000482, 0.05701, -0.032] m'
    relative: 1.74405
    scaled: 0.241255
    scale: L
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.002196, 0.03662, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.574899
    scaled: 0.156576
    scale: L
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.002196, 0.03662, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.574899
    scaled: 0.156576
    scale: L
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.002196, -0.03738, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.573923
    scaled: 0.156576
    scale: L
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.002196, -0.03738, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.573923
    scaled: 0.156576
    scale: L
  - source_link: FL_hip
    image_link: FR_hip
    quantity: CoM
    source_value: '[0.2178, -0.008134, 0.000864] m'
    image_value: '[0.2178, 0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
  - source_link: FR_hip
    image_link: FL_hip
    quantity: CoM
    source_value: '[0.2178, 0.008134, 0.000864] m'
    image_value: '[0.2178, -0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
  - source_link: RL_hip
    image_link: RR_hip
    quantity: CoM
    source_value: '[-0.2178, -0.008134, 0.000864] m'
    image_value: '[-0.2178, 0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
  - source_link: RR_hip
    image_link: RL_hip
    quantity: CoM
    source_value: '[-0.2178, 0.008134, 0.000864] m'
    image_value: '[-0.2178, -0.008134, 0.000864] m'
    relative: 0.0746459
    scaled: 0.0344214
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (71% of its range), FR_thigh_joint
    by 3.14 (71% of its range), RL_thigh_joint by 3.14 (71% of its range) (+5 more); limit residual 0.706
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0127
    momentum_angular: 0.0873
    composite_inertia: 0.0304
    gravity_torque: 0.0583
    com: 0.0584
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.002284, -4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 2.0
    scaled: 0.106931
    scale: L
    test: momentum_angular
    contribution: 0.874
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.9 (134% of its range), FR_calf_joint
    by 2.9 (134% of its range), RL_calf_joint by 2.9 (134% of its range) (+5 more); limit residual 1.34
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0197
    momentum_linear: 0.0165
    momentum_angular: 0.0216
    composite_inertia: 0.00641
    gravity_torque: 0.00537
    com: 0.00564
    parameters: 0.181
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.002284, -4.1e-05, 0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 0.180779
    scaled: 0.00966542
    scale: L
    test: momentum_angular
    contribution: 0.121
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.0517359
    scaled: 0.0714924
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0977
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.0517359
    scaled: 0.0714924
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0729
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.9 (134% of its range), FR_calf_joint
    by 2.9 (134% of its range), RL_calf_joint by 2.9 (134% of its range) (+5 more); limit residual 1.34
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0199
    momentum_linear: 0.0165
    momentum_angular: 0.0216
    composite_inertia: 0.00633
    gravity_torque: 0.00538
    com: 0.00564
    parameters: 0.181
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.002284, 4.1e-05, 0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 0.180808
    scaled: 0.00966697
    scale: L
    test: momentum_angular
    contribution: 0.124
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.0517359
    scaled: 0.0714924
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0829
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.0517359
    scaled: 0.0714924
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0807
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (71% of its range), FR_thigh_joint
    by 3.14 (71% of its range), RL_thigh_joint by 3.14 (71% of its range) (+5 more); limit residual 0.706
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.00148
    momentum_linear: 0.0127
    momentum_angular: 0.0874
    composite_inertia: 0.0304
    gravity_torque: 0.0583
    com: 0.0584
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.002284, 4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 2.0
    scaled: 0.106931
    scale: L
    test: momentum_angular
    contribution: 0.874
artifacts:
  representations: {file: laikago.symmetry.npz, sha256: e95ad1cdc4a07001fe729047e636c79aae354537eb7b26cc50c686ec9c068d2c}
