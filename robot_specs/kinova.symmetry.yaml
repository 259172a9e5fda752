schema_version: 1
generator: morphoid 0.1.0
robot:
  name: kinova
  source: example-robot-data:kinova_description/robots/kinova.urdf
  sha256: a9a0a8a1a21b82419b15293fca47b8a35c57e7200eaf1e39dadb6bfd7e44eabb
  base: fixed
  length_scale: 0.2755046460588278
  mass: 4.83784
joints:
- {name: j2s6s200_joint_1, type: continuous, nq: 2, nv: 1}
- {name: j2s6s200_joint_2, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_3, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_4, type: continuous, nq: 2, nv: 1}
- {name: j2s6s200_joint_5, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_6, type: continuous, nq: 2, nv: 1}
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
  instances: [j2s6s200_joint_1]
body_classes:
- links: [base]
  mass: 0.46784
  principal_moments: [0.000374272, 0.000951270861568, 0.000951270861568]
- links: [j2s6s200_link_1]
  mass: 0.7477
  principal_moments: [0.0005981599999999997, 0.00152031725204, 0.0015203172520400002]
- links: [j2s6s200_link_2]
  mass: 0.99
  principal_moments: [0.0007919999999999993, 0.010502207990999999, 0.010502207991]
- links: [j2s6s200_link_3]
  mass: 0.6763
  principal_moments: [0.000304335, 0.00142022431908, 0.00142022431908]
- links: [j2s6s200_link_4, j2s6s200_link_5]
  mass: 0.463
  principal_moments: [9.259999999999997e-05, 0.0004321316048, 0.00043213160480000005]
- links: [j2s6s200_link_6]
  mass: 1.03
  principal_moments: [0.0006020465870755484, 0.0007742145458816044, 0.0007950207948185758]
group:
  label: C2xC2
  order: 4
  point_group: C2v
  generators: [r180_z, s_xz]
  cayley: [[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      j2s6s200_link_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [1, 1, 1, 1, 1, 1]
      offset: [3.141592653589793, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      parameters: 2.35e-11
    diagnosis: []
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.35346e-11, 0.0, 0.0,
        0.0, 0.0]
      j2s6s200_link_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [-1, -1, -1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 3.141592653589793]
    status: exact
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 5.570992621007869e-13
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 0.0
      com: 1.76e-11
      parameters: 2.73e-11
    diagnosis: []
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.35346e-11, 0.0, 0.0,
        0.0, 0.0]
      j2s6s200_link_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.02069e-11,
        0.0]
      j2s6s200_link_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.79328e-12,
        0.0]
      j2s6s200_link_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.85432e-11, 0.0, 0.0,
        0.0, 0.0]
      j2s6s200_link_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.02069e-11,
        0.0]
      j2s6s200_link_6: [0.0, 2.49341e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 1.13518e-11, 1.5617e-11, 0.0, 0.0,
        1.55772e-11, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [-1, -1, -1, -1, -1, -1]
      offset: [3.141592653589793, 0.0, 0.0, 0.0, 0.0, 3.141592653589793]
    status: exact
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 5.570992621007869e-13
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 0.0
      com: 1.74e-11
      parameters: 2.73e-11
    diagnosis: []
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.02068e-11,
        0.0]
      j2s6s200_link_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.79315e-12,
        0.0]
      j2s6s200_link_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.8543e-11, 0.0, 0.0, 0.0,
        0.0]
      j2s6s200_link_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.02068e-11,
        0.0]
      j2s6s200_link_6: [0.0, 2.08851e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 1.13518e-11, 1.55973e-11, 0.0, 0.0,
        1.55772e-11, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
ladder:
- tol: 0.0
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, r180_z, s_xz, s_yz]
  keeps_gravity: true
  broken_by: ''
continuous_symmetry:
  group: SO(2)
  joint: j2s6s200_joint_1
  axis: [0.0, 0.0, 1.0]
  keeps_gravity: true
  keeps_limits: true
  members: [r180_z]
rejected:
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [-0.0, -0.0, -0.2755] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [-0.0, 0.0, 0.2755] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [0.0, 0.0, -0.2755] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [0.0, 0.0, 0.2755] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [0.0, -0.0, -0.2755] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [0.0, 0.0, 0.2755] m'
  residuals: {}
  diagnosis: []
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [-0.0, 0.0, -0.2755] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [-0.0, 0.0, 0.2755] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: kinova.symmetry.npz, sha256: a88ba1bb56aa5658c06076f9403e30b6732decc90d6f9a0796968504adf0d05e}
