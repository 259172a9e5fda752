schema_version: 1
generator: morphoid 0.1.0
robot:
  name: asr_twodof
  source: example-robot-data:asr_twodof_description/urdf/TwoDofs.urdf
  sha256: 316bee90aac526afdf82639d72e7841e333bb01bd8fc6d77baa1a98779742e3f
  base: fixed
  length_scale: 0.2827083302628347
  mass: 2.1
joints:
- {name: J1, type: revolute, nq: 1, nv: 1}
- {name: J2, type: revolute, nq: 1, nv: 1}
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
  instances: [J1]
body_classes:
- links: [world]
  mass: 1.0
  principal_moments: [0.1, 0.1, 0.1]
- links: [Link1, Link2]
  mass: 0.55
  principal_moments: [0.001, 0.001, 0.001]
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
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[0.9999987317, 0.0015926529, 0.0], [0.0015926529, -0.9999987317, 0.0], [0.0, 0.0, 1.0]]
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
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- tol: 1.27
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, r180_x, s_xz, s_xy]
  keeps_gravity: false
  broken_by: Link1 CoM (r180_x)
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[0.9999987317, 0.0015926529, 0.0], [0.0015926529, -0.9999987317, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 1.27 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 1.27
    parameters: 1.81
  diagnosis:
  - source_link: Link1
    image_link: Link1
    quantity: CoM
    source_value: '[0, 0.085, -0.18] m'
    image_value: '[0, 0.085, 0.18] m'
    relative: 1.8085
    scaled: 1.2734
    scale: L
    test: com
    contribution: 0.5
  - source_link: Link2
    image_link: Link2
    quantity: CoM
    source_value: '[0, 0.085, -0.18] m'
    image_value: '[0, 0.085, 0.18] m'
    relative: 1.8085
    scaled: 1.2734
    scale: L
    test: com
    contribution: 0.5
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 1.27 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 1.27
    parameters: 1.81
  diagnosis:
  - source_link: Link1
    image_link: Link1
    quantity: CoM
    source_value: '[0, 0.085, -0.18] m'
    image_value: '[0, 0.085, 0.18] m'
    relative: 1.8085
    scaled: 1.2734
    scale: L
    test: com
    contribution: 0.5
  - source_link: Link2
    image_link: Link2
    quantity: CoM
    source_value: '[0, 0.085, -0.18] m'
    image_value: '[0, 0.085, 0.18] m'
    relative: 1.8085
    scaled: 1.2734
    scale: L
    test: com
    contribution: 0.5
artifacts:
  representations: {file: asr_twodof.symmetry.npz, sha256: 8375d36cfc2f8e50284dba004e962b1e01d88c7f4db59a562d4fd6ee55ffe035}
