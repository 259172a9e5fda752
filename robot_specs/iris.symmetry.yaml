schema_version: 1
generator: morphoid 0.1.0
robot:
  name: iris
  source: example-robot-data:iris_description/robots/iris_simple.urdf
  sha256: 23342acdb60426593db78f09948f8cfd864ba4af5137639dc8ecbb18179e94fe
  base: floating
  length_scale: 0.001
  mass: 1.5349999999999995
joints: []
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: []
branches: []
body_classes:
- links: [iris__base_link]
  mass: 1.5349999999999995
  principal_moments: [0.030033342149837137, 0.030575858149837133, 0.057553016000000005]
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
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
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
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
      parameters: 0.0835
    diagnosis:
    - source_link: iris__rotor_1
      image_link: iris__rotor_0
      quantity: CoM
      source_value: '[0.13, -0.2, 0.023] m'
      image_value: '[0.13, -0.22, 0.023] m'
      relative: 0.0834573073542977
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
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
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
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
      parameters: 0.0835
    diagnosis:
    - source_link: iris__rotor_1
      image_link: iris__rotor_2
      quantity: CoM
      source_value: '[0.13, 0.2, 0.023] m'
      image_value: '[0.13, 0.22, 0.023] m'
      relative: 0.0834573073542977
    link_residuals:
      iris__base_link: [0.0, 0.0, 0.0834573, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    branch_permutations: {}
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.02
  residuals:
    com: 0.599
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.000692
    potential: 0.594
    parameters: 0.192
  diagnosis:
  - source_link: iris__rotor_1
    image_link: iris__rotor_3
    quantity: CoM
    source_value: '[-0.13, -0.2, -0.023] m'
    image_value: '[-0.13, -0.2, 0.023] m'
    relative: 0.1919518069148848
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.02
  residuals:
    com: 0.599
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.000692
    potential: 0.594
    parameters: 0.209
  diagnosis:
  - source_link: iris__rotor_1
    image_link: iris__rotor_2
    quantity: CoM
    source_value: '[0.13, 0.2, -0.023] m'
    image_value: '[0.13, 0.22, 0.023] m'
    relative: 0.2093098619958432
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.02
  residuals:
    com: 0.599
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.000692
    potential: 0.594
    parameters: 0.192
  diagnosis:
  - source_link: iris__rotor_1
    image_link: iris__rotor_1
    quantity: CoM
    source_value: '[-0.13, 0.2, -0.023] m'
    image_value: '[-0.13, 0.2, 0.023] m'
    relative: 0.1919518069148848
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.599 > tol 0.02
  residuals:
    com: 0.599
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.000692
    potential: 0.594
    parameters: 0.209
  diagnosis:
  - source_link: iris__rotor_1
    image_link: iris__rotor_0
    quantity: CoM
    source_value: '[0.13, -0.2, -0.023] m'
    image_value: '[0.13, -0.22, 0.023] m'
    relative: 0.2093098619958432
artifacts:
  representations: {file: iris.symmetry.npz, sha256: e0c00a60adf541adf3dd9e256bfd030da80f4fbfc098075e64885d80507cb954}
