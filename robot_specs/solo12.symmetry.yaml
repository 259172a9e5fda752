schema_version: 1
generator: morphoid 0.1.0
document_sha256: 798239314c559e493e471c306dc638ae315253593b867ea7752b00c12ce417ea
robot:
  name: solo12
  source: example-robot-data:solo_description/robots/solo12.urdf
  sha256: d200b04281c30544bb38fec2cc42c9284d45ff960c1380120b373abc5345aaa5
  base: floating
  length_scale: 0.358062012712
  mass: 2.50000279
joints:
- {name: FL_HAA, type: revolute, nq: 1, nv: 1}
- {name: FL_HFE, type: revolute, nq: 1, nv: 1}
- {name: FL_KFE, type: revolute, nq: 1, nv: 1}
- {name: FR_HAA, type: revolute, nq: 1, nv: 1}
- {name: FR_HFE, type: revolute, nq: 1, nv: 1}
- {name: FR_KFE, type: revolute, nq: 1, nv: 1}
- {name: HL_HAA, type: revolute, nq: 1, nv: 1}
- {name: HL_HFE, type: revolute, nq: 1, nv: 1}
- {name: HL_KFE, type: revolute, nq: 1, nv: 1}
- {name: HR_HAA, type: revolute, nq: 1, nv: 1}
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
  dof: 3
  instances: [FL_HAA, FR_HAA, HL_HAA, HR_HAA]
body_classes:
- links: [base_link]
  mass: 1.16115091
  principal_moments: [0.00578574, 0.0193811, 0.0247612]
- links: [FL_SHOULDER, FL_UPPER_LEG, FR_SHOULDER, FR_UPPER_LEG, HL_SHOULDER, HL_UPPER_LEG, HR_SHOULDER,
    HR_UPPER_LEG]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: s_xy
    description: reflection through the xy-plane
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1]
      offset: [0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0,
        0.0, 3.141592653589793, 0.0]
    status: approximate
    preserves_gravity: false
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000168
      momentum_linear: 0.000277
      momentum_angular: 0.000291
      composite_inertia: 7.09e-05
      gravity_torque: 1.56e-05
      com: 1.62e-05
      parameters: 0.000322
    diagnosis:
    - source_link: FR_UPPER_LEG
      image_link: FR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.03336, -0.07871] m'
      image_value: '[-1.377e-05, -0.03336, -0.07871] m'
      relative: 0.000322164
      scaled: 7.69141e-05
      scale: L
      test: momentum_angular
      contribution: 0.221
    - source_link: HL_UPPER_LEG
      image_link: HL_UPPER_LEG
      quantity: CoM
      source_value: '[-1.377e-05, 0.03336, -0.07871] m'
      image_value: '[1.377e-05, 0.03336, -0.07871] m'
      relative: 0.000322164
      scaled: 7.69141e-05
      scale: L
      test: momentum_angular
      contribution: 0.136
    - source_link: HR_UPPER_LEG
      image_link: HR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.03336, -0.07871] m'
      image_value: '[-1.377e-05, -0.03336, -0.07871] m'
      relative: 0.000322164
      scaled: 7.69141e-05
      scale: L
      test: momentum_angular
      contribution: 0.118
    - source_link: FL_UPPER_LEG
      image_link: FL_UPPER_LEG
      quantity: CoM
      source_value: '[-1.377e-05, 0.03336, -0.07871] m'
      image_value: '[1.377e-05, 0.03336, -0.07871] m'
      relative: 0.000322164
      scaled: 7.69141e-05
      scale: L
      test: momentum_angular
      contribution: 0.0677
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: r180_x
    description: rotation by 180 deg about x
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [3, 4, 5, 0, 1, 2, 9, 10, 11, 6, 7, 8]
      sign: [1, -1, -1, 1, -1, -1, 1, -1, -1, 1, -1, -1]
      offset: [0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0,
        0.0, 3.141592653589793, 0.0]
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
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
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
      mass_matrix_js: 0.000168
      momentum_linear: 0.000277
      momentum_angular: 0.000291
      composite_inertia: 7.09e-05
      gravity_torque: 1.56e-05
      com: 1.62e-05
      parameters: 0.000322
    diagnosis:
    - source_link: FL_UPPER_LEG
      image_link: FR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.03336, -0.07871] m'
      image_value: '[-1.377e-05, -0.03336, -0.07871] m'
      relative: 0.000322164
      scaled: 7.69141e-05
      scale: L
      test: momentum_angular
      contribution: 0.331
    - source_link: HL_UPPER_LEG
      image_link: HR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.03336, -0.07871] m'
      image_value: '[-1.377e-05, -0.03336, -0.07871] m'
      relative: 0.000322164
      scaled: 7.69141e-05
      scale: L
      test: momentum_angular
      contribution: 0.272
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
  - name: r180_y
    description: rotation by 180 deg about y
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1]
      offset: [0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0,
        0.0, 3.141592653589793, 0.0]
    status: approximate
    preserves_gravity: false
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0298
      composite_inertia: 0.00505
      gravity_torque: 0.0
      com: 0.0
      parameters: 0.225
    diagnosis:
    - source_link: FR_SHOULDER
      image_link: HR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.291
    - source_link: FL_SHOULDER
      image_link: HL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.29
    - source_link: HL_SHOULDER
      image_link: FL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    - source_link: HR_SHOULDER
      image_link: FR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5]
      sign: [1, -1, -1, 1, -1, -1, 1, -1, -1, 1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000168
      momentum_linear: 0.000277
      momentum_angular: 0.0298
      composite_inertia: 0.00505
      gravity_torque: 1.56e-05
      com: 1.62e-05
      parameters: 0.225
    diagnosis:
    - source_link: FL_SHOULDER
      image_link: HL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.291
    - source_link: FR_SHOULDER
      image_link: HR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.29
    - source_link: HL_SHOULDER
      image_link: FL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    - source_link: HR_SHOULDER
      image_link: FR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [9, 10, 11, 6, 7, 8, 3, 4, 5, 0, 1, 2]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0298
      composite_inertia: 0.00505
      gravity_torque: 0.0
      com: 0.0
      parameters: 0.225
    diagnosis:
    - source_link: FL_SHOULDER
      image_link: HR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.291
    - source_link: FR_SHOULDER
      image_link: HL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.29
    - source_link: HL_SHOULDER
      image_link: FR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    - source_link: HR_SHOULDER
      image_link: FL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
  - name: i
    description: inversion through the base origin
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [9, 10, 11, 6, 7, 8, 3, 4, 5, 0, 1, 2]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0,
        0.0, 3.141592653589793, 0.0]
    status: approximate
    preserves_gravity: false
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000168
      momentum_linear: 0.000277
      momentum_angular: 0.0298
      composite_inertia: 0.00505
      gravity_torque: 1.56e-05
      com: 1.62e-05
      parameters: 0.225
    diagnosis:
    - source_link: FR_SHOULDER
      image_link: HL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.291
    - source_link: FL_SHOULDER
      image_link: HR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
      test: momentum_angular
      contribution: 0.29
    - source_link: HL_SHOULDER
      image_link: FR_SHOULDER
      quantity: rotational inertia
      source_value: ixy 4.671e-05 kg m^2
      image_value: ixy -4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    - source_link: HR_SHOULDER
      image_link: FL_SHOULDER
      quantity: rotational inertia
      source_value: ixy -4.671e-05 kg m^2
      image_value: ixy 4.671e-05 kg m^2
      relative: 0.225274
      scaled: 0.320724
      scale: its largest entry
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HL_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_SHOULDER: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.159293, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HR_UPPER_LEG: [0.0, 0.000322164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      HR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
ladder:
- tol: 0.0
  label: C2
  order: 2
  point_group: C2
  elements: [e, r180_x]
  keeps_gravity: false
  broken_by: ''
- tol: 0.000291
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, s_xy, r180_x, s_xz]
  keeps_gravity: false
  broken_by: FR_UPPER_LEG CoM (s_xy)
- tol: 0.0298
  label: C2xC2xC2
  order: 8
  point_group: D2h
  elements: [e, s_xy, r180_x, s_xz, r180_y, s_yz, r180_z, i]
  keeps_gravity: false
  broken_by: HL_SHOULDER rotational inertia (s_yz)
rejected: []
artifacts:
  representations: {file: solo12.symmetry.npz, sha256: b50a9c15bc555cc8071eda53c7a4192efb87296e144065c5ef0b421b8b3481ea}
