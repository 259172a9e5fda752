schema_version: 1
generator: morphoid 0.1.0
document_sha256: 4c362f66abfee4b393f4907436ad3bb1bdd58a8826ce3799addf485dc01b621d
robot:
  name: iris
  source: example-robot-data:iris_description/robots/iris_simple.urdf
  sha256: 23342acdb60426593db78f09948f8cfd864ba4af5137639dc8ecbb18179e94fe
  base: floating
  length_scale: 0.001
  mass: 1.535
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
- links: [iris__base_link]
  mass: 1.535
  principal_moments: [0.0300333, 0.0305759, 0.057553]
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
      iris__base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      parameters: 0.0835
    diagnosis:
    - source_link: iris__rotor_1
      image_link: iris__rotor_0
      quantity: CoM
      source_value: '[0.13, -0.2, 0.023] m'
      image_value: '[0.13, -0.22, 0.023] m'
      relative: 0.0834573
      scaled: 20.0
      scale: L
    link_residuals:
      iris__base_link: [0.0, 0.0, 0.0834573, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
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
      iris__base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      parameters: 0.0835
    diagnosis:
    - source_link: iris__rotor_1
      image_link: iris__rotor_2
      quantity: CoM
      source_value: '[0.13, 0.2, 0.023] m'
      image_value: '[0.13, 0.22, 0.023] m'
      relative: 0.0834573
      scaled: 20.0
      scale: L
    link_residuals:
      iris__base_link: [0.0, 0.0, 0.0834573, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    branch_permutations: {}
ladder:
- tol: 0.0
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, r180_z, s_xz, s_yz]
  keeps_gravity: true
  broken_by: ''
- tol: 0.599
  label: C2xC2xC2
  order: 8
  point_group: D2h
  elements: [e, r180_z, r180_x, r180_y, s_xz, s_yz, s_xy, i]
  keeps_gravity: false
  broken_by: iris__rotor_2 CoM (r180_x)
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.599
    com: 0.599
    parameters: 0.192
  diagnosis:
  - source_link: iris__rotor_0
    image_link: iris__rotor_2
    quantity: CoM
    source_value: '[0.13, 0.22, -0.023] m'
    image_value: '[0.13, 0.22, 0.023] m'
    relative: 0.179287
    scaled: 46.0
    scale: L
    test: com
    contribution: 1.0
  - source_link: iris__rotor_1
    image_link: iris__rotor_3
    quantity: CoM
    source_value: '[-0.13, -0.2, -0.023] m'
    image_value: '[-0.13, -0.2, 0.023] m'
    relative: 0.191952
    scaled: 46.0
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.599
    com: 0.599
    parameters: 0.209
  diagnosis:
  - source_link: iris__rotor_0
    image_link: iris__rotor_3
    quantity: CoM
    source_value: '[-0.13, -0.22, -0.023] m'
    image_value: '[-0.13, -0.2, 0.023] m'
    relative: 0.1955
    scaled: 50.1597
    scale: L
    test: com
    contribution: 1.0
  - source_link: iris__rotor_1
    image_link: iris__rotor_2
    quantity: CoM
    source_value: '[0.13, 0.2, -0.023] m'
    image_value: '[0.13, 0.22, 0.023] m'
    relative: 0.20931
    scaled: 50.1597
    scale: L
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.599
    com: 0.599
    parameters: 0.192
  diagnosis:
  - source_link: iris__rotor_0
    image_link: iris__rotor_0
    quantity: CoM
    source_value: '[0.13, -0.22, -0.023] m'
    image_value: '[0.13, -0.22, 0.023] m'
    relative: 0.179287
    scaled: 46.0
    scale: L
    test: com
    contribution: 1.0
  - source_link: iris__rotor_1
    image_link: iris__rotor_1
    quantity: CoM
    source_value: '[-0.13, 0.2, -0.023] m'
    image_value: '[-0.13, 0.2, 0.023] m'
    relative: 0.191952
    scaled: 46.0
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.599
    com: 0.599
    parameters: 0.209
  diagnosis:
  - source_link: iris__rotor_0
    image_link: iris__rotor_1
    quantity: CoM
    source_value: '[-0.13, 0.22, -0.023] m'
    image_value: '[-0.13, 0.2, 0.023] m'
    relative: 0.1955
    scaled: 50.1597
    scale: L
    test: com
    contribution: 1.0
  - source_link: iris__rotor_1
    image_link: iris__rotor_0
    quantity: CoM
    source_value: '[0.13, -0.2, -0.023] m'
    image_value: '[0.13, -0.22, 0.023] m'
    relative: 0.20931
    scaled: 50.1597
    scale: L
artifacts:
  representations: {file: iris.symmetry.npz, sha256: e0c00a60adf541adf3dd9e256bfd030da80f4fbfc098075e64885d80507cb954}
