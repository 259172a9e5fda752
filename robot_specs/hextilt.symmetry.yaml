schema_version: 1
generator: morphoid 0.1.0
document_sha256: 295fd5da9f2b3b7e3a2b0fb371fad9a384aa953c1bd27a24ab70844f2426cd51
robot:
  name: hextilt
  source: example-robot-data:hextilt_description/urdf/hextilt_flying_arm_5.urdf
  sha256: 3297d3f0de3a6f4fb49a3698fe591e74a0579bb1569325058906a971d7fa6ba4
  base: floating
  length_scale: 0.318640317399
  mass: 1.686413
joints:
- {name: flying_arm_5__j_base_link_link_1, type: revolute, nq: 1, nv: 1}
- {name: flying_arm_5__j_link_1_link_2, type: revolute, nq: 1, nv: 1}
- {name: flying_arm_5__j_link_2_link_3, type: revolute, nq: 1, nv: 1}
- {name: flying_arm_5__j_link_3_link_4, type: revolute, nq: 1, nv: 1}
- {name: flying_arm_5__j_link_4_link_5, type: revolute, nq: 1, nv: 1}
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
  instances: [flying_arm_5__j_base_link_link_1]
body_classes:
- links: [hextilt__base_link]
  mass: 1.29913
  principal_moments: [0.0020009, 0.0020139, 0.0030321]
- links: [flying_arm_5__link_1]
  mass: 0.12284
  principal_moments: [2.37874e-05, 0.00021635, 0.000236299]
- links: [flying_arm_5__link_2]
  mass: 0.11474
  principal_moments: [1.16368e-05, 4.77469e-05, 5.24473e-05]
- links: [flying_arm_5__link_3]
  mass: 0.068772
  principal_moments: [6.82502e-06, 7.10249e-06, 7.24929e-06]
- links: [flying_arm_5__link_4]
  mass: 0.05914
  principal_moments: [1.0444e-05, 2.2712e-05, 2.472e-05]
- links: [flying_arm_5__link_5]
  mass: 0.021791
  principal_moments: [7.9107e-06, 1.0818e-05, 1.5446e-05]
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
      perm: [0, 1, 2, 3, 4]
      sign: [1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0]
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
      hextilt__base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_5__link_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_5__link_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_5__link_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_5__link_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_5__link_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    branch_permutations:
      b1: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.148
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_yz]
  keeps_gravity: true
  broken_by: flying_arm_5__link_3 CoM (s_yz)
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of flying_arm_5__j_link_3_link_4 through [0.0, -0.0119,
    -0.2586] m; nearest joint of the same type is flying_arm_5__j_link_3_link_4, its line through [-0.0,
    0.0119, -0.2586] m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of flying_arm_5__j_link_3_link_4 through [-0.0, -0.0119,
    -0.2586] m; nearest joint of the same type is flying_arm_5__j_link_3_link_4, its line through [-0.0,
    0.0119, -0.2586] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.148 > tol 0.07
  residuals:
    mass_matrix_js: 0.148
    momentum_linear: 0.0214
    momentum_angular: 0.0802
    composite_inertia: 0.0956
    gravity_torque: 0.0217
    com: 0.0217
    parameters: 0.986
  diagnosis:
  - source_link: flying_arm_5__link_3
    image_link: flying_arm_5__link_3
    quantity: CoM
    source_value: '[0.0002082, 0.003122, -0.01197] m'
    image_value: '[0.0002083, -0.003122, -0.01197] m'
    relative: 0.504876
    scaled: 0.0195974
    scale: L
    test: mass_matrix_js
    contribution: 0.639
  - source_link: flying_arm_5__link_4
    image_link: flying_arm_5__link_4
    quantity: CoM
    source_value: '[0.02612, -2.182e-08, -0.001688] m'
    image_value: '[0.02613, 2.972e-09, 0.001688] m'
    relative: 0.128929
    scaled: 0.0105928
    scale: L
    test: mass_matrix_js
    contribution: 0.339
  - source_link: hextilt__base_link
    image_link: hextilt__base_link
    quantity: CoM
    source_value: '[0.005441, 0.003948, -0.008755] m'
    image_value: '[-0.005441, 0.003948, -0.008755] m'
    relative: 0.985844
    scaled: 0.0341526
    scale: L
  - source_link: flying_arm_5__link_5
    image_link: flying_arm_5__link_5
    quantity: joint origin
    source_value: '[-0.0002498, 1.231e-07, 0] m'
    image_value: '[0.0002498, 1.231e-07, 0] m'
    relative: 0.156811
    scaled: 0.00156811
    scale: L
artifacts:
  representations: {file: hextilt.symmetry.npz, sha256: 9cdb8d46ff16f227d0f539ab9b14099ef582f7fe91de73fccdb5dd0091629edc}
