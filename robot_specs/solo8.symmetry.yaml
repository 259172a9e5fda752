schema_version: 1
generator: morphoid 0.1.0
document_sha256: fe04e52731f762d7bf82e620809a4f678e78bb8d2f71c91d73a5787c53d6ed16
robot:
  name: solo8
  source: example-robot-data:solo_description/robots/solo.urdf
  sha256: 20d0ea671e0f49a9a1ea6ca171e44823201d0b1f8b50703ba3d3c5d9cadb4a98
  base: floating
  length_scale: 0.356874375736
  mass: 2.17784899
joints:
- {name: FL_HFE, type: revolute, nq: 1, nv: 1}
- {name: FL_KFE, type: revolute, nq: 1, nv: 1}
- {name: FR_HFE, type: revolute, nq: 1, nv: 1}
- {name: FR_KFE, type: revolute, nq: 1, nv: 1}
- {name: HL_HFE, type: revolute, nq: 1, nv: 1}
- {name: HL_KFE, type: revolute, nq: 1, nv: 1}
- {name: HR_HFE, type: revolute, nq: 1, nv: 1}
- {name: HR_KFE, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 2
  instances: [FL_HFE, FR_HFE, HL_HFE, HR_HFE]
body_classes:
- links: [base_link]
  mass: 1.43315091
  principal_moments: [0.00578574, 0.0193811, 0.0247612]
- links: [FL_UPPER_LEG, FR_UPPER_LEG, HL_UPPER_LEG, HR_UPPER_LEG]
  mass: 0.14853845
  principal_moments: [2.46069e-05, 0.00041107, 0.000417563]
- links: [FL_LOWER_LEG, FR_LOWER_LEG, HL_LOWER_LEG, HR_LOWER_LEG]
  mass: 0.03763607
  principal_moments: [2.62453e-06, 0.000148819, 0.000149205]
group:
  label: C2xC2xC2
  order: 8
  point_group: D2h
  generators: [s_xy, r180_x, r180_y]
  cayley: [[0, 1, 2, 3, 4, 5, 6, 7], [1, 0, 3, 2, 5, 4, 7, 6], [2, 3, 0, 1, 6, 7, 4, 5], [3, 2, 1, 0,
      7, 6, 5, 4], [4, 5, 6, 7, 0, 1, 2, 3], [5, 4, 7, 6, 1, 0, 3, 2], [6, 7, 4, 5, 2, 3, 0, 1], [7, 6,
      5, 4, 3, 2, 1, 0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6, 7]
      sign: [1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: s_xy
    description: reflection through the xy-plane
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6, 7]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1]
      offset: [3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793,
        0.0]
    status: approximate
    preserves_gravity: false
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.000263
      momentum_angular: 0.000334
      composite_inertia: 8.85e-05
      gravity_torque: 1.94e-05
      com: 2.0e-05
      parameters: 0.000188
    diagnosis:
    - source_link: HL_UPPER_LEG
      image_link: HL_UPPER_LEG
      quantity: CoM
      source_value: '[-1.377e-05, 0.124, -0.07871] m'
      image_value: '[1.377e-05, 0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.189
    - source_link: FL_UPPER_LEG
      image_link: FL_UPPER_LEG
      quantity: CoM
      source_value: '[-1.377e-05, 0.124, -0.07871] m'
      image_value: '[1.377e-05, 0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.181
    - source_link: HR_UPPER_LEG
      image_link: HR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.124, -0.07871] m'
      image_value: '[-1.377e-05, -0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.102
    - source_link: FR_UPPER_LEG
      image_link: FR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.124, -0.07871] m'
      image_value: '[-1.377e-05, -0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.0619
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: r180_x
    description: rotation by 180 deg about x
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [2, 3, 0, 1, 6, 7, 4, 5]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1]
      offset: [3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793,
        0.0]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [2, 3, 0, 1, 6, 7, 4, 5]
      sign: [1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.000263
      momentum_angular: 0.000334
      composite_inertia: 8.85e-05
      gravity_torque: 1.94e-05
      com: 2.0e-05
      parameters: 0.000188
    diagnosis:
    - source_link: HL_UPPER_LEG
      image_link: HR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.124, -0.07871] m'
      image_value: '[-1.377e-05, -0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.321
    - source_link: FL_UPPER_LEG
      image_link: FR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.124, -0.07871] m'
      image_value: '[-1.377e-05, -0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.252
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
  - name: r180_y
    description: rotation by 180 deg about y
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [4, 5, 6, 7, 0, 1, 2, 3]
      sign: [1, 1, 1, 1, 1, 1, 1, 1]
      offset: [3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793,
        0.0]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [4, 5, 6, 7, 0, 1, 2, 3]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.000263
      momentum_angular: 0.000334
      composite_inertia: 8.85e-05
      gravity_torque: 1.94e-05
      com: 2.0e-05
      parameters: 0.000188
    diagnosis:
    - source_link: FL_UPPER_LEG
      image_link: HL_UPPER_LEG
      quantity: CoM
      source_value: '[-1.377e-05, 0.124, -0.07871] m'
      image_value: '[1.377e-05, 0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.366
    - source_link: FR_UPPER_LEG
      image_link: HR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.124, -0.07871] m'
      image_value: '[-1.377e-05, -0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.163
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 4, 5, 2, 3, 0, 1]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
  - name: i
    description: inversion through the base origin
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [6, 7, 4, 5, 2, 3, 0, 1]
      sign: [1, 1, 1, 1, 1, 1, 1, 1]
      offset: [3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793, 0.0, 3.141592653589793,
        0.0]
    status: approximate
    preserves_gravity: false
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.000263
      momentum_angular: 0.000334
      composite_inertia: 8.85e-05
      gravity_torque: 1.94e-05
      com: 2.0e-05
      parameters: 0.000188
    diagnosis:
    - source_link: FL_UPPER_LEG
      image_link: HR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.124, -0.07871] m'
      image_value: '[-1.377e-05, -0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.332
    - source_link: FR_UPPER_LEG
      image_link: HL_UPPER_LEG
      quantity: CoM
      source_value: '[-1.377e-05, 0.124, -0.07871] m'
      image_value: '[1.377e-05, 0.124, -0.07871] m'
      relative: 0.000187557
      scaled: 7.717e-05
      scale: L
      test: momentum_angular
      contribution: 0.281
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000187557, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
ladder:
- tol: 0.0
  label: C2xC2
  order: 4
  point_group: D2
  elements: [e, r180_x, r180_y, r180_z]
  keeps_gravity: false
  broken_by: ''
- tol: 0.000334
  label: C2xC2xC2
  order: 8
  point_group: D2h
  elements: [e, s_xy, r180_x, s_xz, r180_y, s_yz, r180_z, i]
  keeps_gravity: false
  broken_by: HL_UPPER_LEG CoM (s_xy)
rejected: []
artifacts:
  representations: {file: solo8.symmetry.npz, sha256: 1b1b3be71b5e96c2bf2147421a7a19efc16229c83518d656c24d6c61ea2bebe3}
