schema_version: 1
generator: morphoid 0.1.0
document_sha256: de800a76bf606faa8d35477f37489692d4cfc4788e2d560ac69cd97b60244a60
robot:
  name: kinova
  source: example-robot-data:kinova_description/robots/kinova.urdf
  sha256: a9a0a8a1a21b82419b15293fca47b8a35c57e7200eaf1e39dadb6bfd7e44eabb
  base: fixed
  length_scale: 0.275504646059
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
  principal_moments: [0.000374272, 0.000951271, 0.000951271]
- links: [j2s6s200_link_1]
  mass: 0.7477
  principal_moments: [0.00059816, 0.00152032, 0.00152032]
- links: [j2s6s200_link_2]
  mass: 0.99
  principal_moments: [0.000792, 0.0105022, 0.0105022]
- links: [j2s6s200_link_3]
  mass: 0.6763
  principal_moments: [0.000304335, 0.00142022, 0.00142022]
- links: [j2s6s200_link_4, j2s6s200_link_5]
  mass: 0.463
  principal_moments: [9.26e-05, 0.000432132, 0.000432132]
- links: [j2s6s200_link_6]
  mass: 1.03
  principal_moments: [0.000602047, 0.000774215, 0.000795021]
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
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [-1, -1, -1, -1, -1, -1]
      offset: [0.0, 6.283185307179586, 6.283185307179586, 0.0, 6.283185307179586, 3.141592653589793]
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
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [-1, -1, -1, -1, -1, -1]
      offset: [3.141592653589793, 6.283185307179586, 6.283185307179586, 0.0, 6.283185307179586, 3.141592653589793]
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
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [0.0, 0.0, -0.2755] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [0.0, 0.0, 0.2755] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [-0.0, -0.0, -0.2755] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [-0.0, 0.0, 0.2755] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: kinova.symmetry.npz, sha256: a88ba1bb56aa5658c06076f9403e30b6732decc90d6f9a0796968504adf0d05e}
