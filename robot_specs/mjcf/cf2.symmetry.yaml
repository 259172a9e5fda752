schema_version: 1
generator: morphoid 0.1.0
document_sha256: 812fe9ffde833864de42060bb1cc71fa5b18fc2891491e7eadb28660f2f71eca
robot:
  name: cf2
  source: mujoco_menagerie:bitcraze_crazyflie_2/cf2.xml
  sha256: c1260dd47cded49edd5c1c02226529a5452a73f70000515f83bf223814037933
  base: floating
  length_scale: 0.001
  mass: 0.027
  format: mjcf
joints: []
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches: []
body_classes:
- links: [cf2]
  mass: 0.027
  principal_moments: [2.3951e-05, 2.3951e-05, 3.2347e-05]
group:
  label: C2xC2xC2
  order: 8
  point_group: D2h
  generators: [r180_z, r180_x, s_xz]
  cayley: [[0, 1, 2, 3, 4, 5, 6, 7], [1, 0, 3, 2, 5, 4, 7, 6], [2, 3, 0, 1, 6, 7, 4, 5], [3, 2, 1, 0,
      7, 6, 5, 4], [4, 5, 6, 7, 0, 1, 2, 3], [5, 4, 7, 6, 1, 0, 3, 2], [6, 7, 4, 5, 2, 3, 0, 1], [7, 6,
      5, 4, 3, 2, 1, 0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
  - name: r180_x
    description: rotation by 180 deg about x
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
    status: exact
    preserves_gravity: false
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
  - name: r180_y
    description: rotation by 180 deg about y
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
    status: exact
    preserves_gravity: false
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
  - name: s_xy
    description: reflection through the xy-plane
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
    status: exact
    preserves_gravity: false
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
  - name: i
    description: inversion through the base origin
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: []
      sign: []
      offset: []
    status: exact
    preserves_gravity: false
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
      cf2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations: {}
ladder:
- tol: 0.0
  label: C2xC2xC2
  order: 8
  point_group: D2h
  elements: [e, r180_z, r180_x, r180_y, s_xz, s_yz, s_xy, i]
  keeps_gravity: false
  broken_by: ''
rejected: []
artifacts:
  representations: {file: cf2.symmetry.npz, sha256: dcf53831bfa8aef11d47ff1c7eff69f9b7d01c22ce12709b597560363e4c9448}
