schema_version: 1
generator: morphoid 0.1.0
document_sha256: 39ae4341832b11bcad8d211f5a7035ab40dd782cd6ef3489ccfa185f17f10fd0
robot:
  name: double_pendulum_simple
  source: example-robot-data:double_pendulum_description/urdf/double_pendulum_simple.urdf
  sha256: 0abde3dc5cd1100df4ff49e3a71d4e8e6fa8a5f118df809f3d0324df769d2fa6
  base: fixed
  length_scale: 0.203485257451
  mass: 0.6
joints:
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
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
  principal_moments: [0.00101563, 0.00101563, 0.002]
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
      perm: [0, 1]
      sign: [1, 1]
      offset: [0.0, 0.0]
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
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
ladder:
- tol: 0.0
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: ''
- tol: 0.319
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, r180_z, s_xz, s_yz]
  keeps_gravity: true
  broken_by: link2 CoM (r180_z)
continuous_symmetry:
  group: SO(2)
  joint: joint1
  axis: [1.0, 0.0, 0.0]
  keeps_gravity: false
  keeps_limits: false
  members: []
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (its range is one value); limit
    residual 3.14e+03 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.0
    parameters: 0.0
  diagnosis: []
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (its range is one value); limit
    residual 3.14e+03 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.319
    parameters: 0.894
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, 0, 0.1] m'
    image_value: '[0.0375, 0, 0.1] m'
    relative: 0.702247
    scaled: 0.368577
    scale: L
    test: com
    contribution: 0.692
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, 0, 0.05] m'
    image_value: '[0.025, 0, 0.05] m'
    relative: 0.894427
    scaled: 0.245718
    scale: L
    test: com
    contribution: 0.308
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (its range is one value); limit
    residual 3.14e+03 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.0
    parameters: 0.0
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (its range is one value); limit
    residual 3.14e+03 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.319
    parameters: 0.894
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, 0, 0.1] m'
    image_value: '[0.0375, 0, 0.1] m'
    relative: 0.702247
    scaled: 0.368577
    scale: L
    test: com
    contribution: 0.692
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, 0, 0.05] m'
    image_value: '[0.025, 0, 0.05] m'
    relative: 0.894427
    scaled: 0.245718
    scale: L
    test: com
    contribution: 0.308
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.319 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.319
    parameters: 0.894
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, 0, 0.1] m'
    image_value: '[0.0375, 0, 0.1] m'
    relative: 0.702247
    scaled: 0.368577
    scale: L
    test: com
    contribution: 0.692
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, 0, 0.05] m'
    image_value: '[0.025, 0, 0.05] m'
    relative: 0.894427
    scaled: 0.245718
    scale: L
    test: com
    contribution: 0.308
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.319 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.319
    parameters: 0.894
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.0375, 0, 0.1] m'
    image_value: '[0.0375, 0, 0.1] m'
    relative: 0.702247
    scaled: 0.368577
    scale: L
    test: com
    contribution: 0.692
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.025, 0, 0.05] m'
    image_value: '[0.025, 0, 0.05] m'
    relative: 0.894427
    scaled: 0.245718
    scale: L
    test: com
    contribution: 0.308
artifacts:
  representations: {file: double_pendulum_simple.symmetry.npz, sha256: 866012a18908b69ee7f7614959aa3ce66b03bdd3cc70b73efe10e0cf1c33fee3}
