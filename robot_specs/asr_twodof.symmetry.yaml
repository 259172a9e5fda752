schema_version: 1
generator: morphoid 0.1.0
document_sha256: 106218080437461a2d1de9135b59067a8d0eef409b3ee807fc0e2748a1e08afa
robot:
  name: asr_twodof
  source: example-robot-data:asr_twodof_description/urdf/TwoDofs.urdf
  sha256: 316bee90aac526afdf82639d72e7841e333bb01bd8fc6d77baa1a98779742e3f
  base: fixed
  length_scale: 0.282708330263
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
  warnings: ['s_xz: the base''s joint frames fit the exact reflection through the xz-plane only to 1.6
      mrad (angles written to a few digits, such as rpy="1.57"); morphoid uses the exact isometry, and
      its residuals say how far the robot is from it']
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
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1]
      sign: [-1, -1]
      offset: [0.0, -0.0015926535897929917]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.000253607
    limit_violations:
    - {joint: J2, amount: 0.00159265}
    residuals:
      mass_matrix_js: 0.00105
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 0.0
      com: 0.000738
      parameters: 0.00159
    diagnosis: []
    link_residuals:
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Link1: [0.0, 0.000680073, 5.4156e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00159265, 0.0, 0.0,
        0.0, 0.0]
      Link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00159265, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.00105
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
  elements: [e, s_xy, r180_x, s_xz]
  keeps_gravity: false
  broken_by: Link1 CoM (s_xy)
rejected:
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
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 1.27 > tol 0.07
  residuals:
    mass_matrix_js: 0.00105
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
    source_value: '[0.0001354, 0.085, -0.18] m'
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
  representations: {file: asr_twodof.symmetry.npz, sha256: 7ba9d73a6684ea5650d8a296670d1dda5e517c5c11d1e6243e38b4ed09b531f4}
