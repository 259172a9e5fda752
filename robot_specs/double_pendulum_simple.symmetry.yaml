schema_version: 1
generator: morphoid 0.1.0
robot:
  name: double_pendulum_simple
  source: example-robot-data:double_pendulum_description/urdf/double_pendulum_simple.urdf
  sha256: 0abde3dc5cd1100df4ff49e3a71d4e8e6fa8a5f118df809f3d0324df769d2fa6
  base: fixed
  length_scale: 0.20348525745124635
  mass: 0.6000000000000001
joints:
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: []
branches:
- label: b1
  dof: 2
  instances: [joint1]
body_classes:
- links: [base_link]
  mass: 0.1
  principal_moments: [1.0, 1.0, 1.0]
- links: [link1]
  mass: 0.2
  principal_moments: [2.0833e-05, 0.000177083, 0.000177083]
- links: [link2]
  mass: 0.3
  principal_moments: [0.001015625, 0.001015625, 0.002]
group:
  label: C2xC2
  order: 4
  point_group: C2v
  generators: [r180_x, s_xz]
  cayley: [[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1]
      sign: [1, 1]
      offset: [0.0, 0.0]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: r180_x
    description: rotation by 180 deg about x
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [0, 1]
      sign: [1, 1]
      offset: [3.141592653589793, 0.0]
    status: exact
    preserves_gravity: false
    feasible_limits: false
    limit_mismatch: 3141592653.5897927
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
      parameters: 0.0
    diagnosis: []
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1]
      sign: [-1, -1]
      offset: [0.0, 0.0]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xy
    description: reflection through the xy-plane
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [0, 1]
      sign: [-1, -1]
      offset: [3.141592653589793, 0.0]
    status: exact
    preserves_gravity: false
    feasible_limits: false
    limit_mismatch: 3141592653.5897927
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
      parameters: 0.0
    diagnosis: []
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.297 > tol 0.02
  residuals:
    com: 0.297
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.0
    potential: 0.0
    parameters: 0.894
  diagnosis:
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, 0, 0.05] m'
    image_value: '[0.025, 0, 0.05] m'
    relative: 0.8944271909999159
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, 0, 0.1] m'
    image_value: '[0.0375, 0, 0.1] m'
    relative: 0.7022468831767834
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.297 > tol 0.02
  residuals:
    com: 0.297
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.0
    potential: 0.0
    parameters: 0.894
  diagnosis:
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, -6.123e-18, 0.05] m'
    image_value: '[0.025, -3.176e-35, 0.05] m'
    relative: 0.8944271909999159
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, -1.225e-17, 0.1] m'
    image_value: '[0.0375, -6.352e-35, 0.1] m'
    relative: 0.7022468831767834
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.297 > tol 0.02
  residuals:
    com: 0.297
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.0
    potential: 0.0
    parameters: 0.894
  diagnosis:
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, 0, 0.05] m'
    image_value: '[0.025, 0, 0.05] m'
    relative: 0.8944271909999159
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, 0, 0.1] m'
    image_value: '[0.0375, 0, 0.1] m'
    relative: 0.7022468831767834
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.297 > tol 0.02
  residuals:
    com: 0.297
    inertia: 0.0
    mass_matrix_js: 0.0
    mass_matrix: 0.0
    potential: 0.0
    parameters: 0.894
  diagnosis:
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, -6.123e-18, 0.05] m'
    image_value: '[0.025, -3.176e-35, 0.05] m'
    relative: 0.8944271909999159
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, -1.225e-17, 0.1] m'
    image_value: '[0.0375, -6.352e-35, 0.1] m'
    relative: 0.7022468831767834
artifacts:
  representations: {file: double_pendulum_simple.symmetry.npz, sha256: 8ac22479721c9c34aa57215a545b70a606f07c1571c82d9f95c0ead65c562d68}
