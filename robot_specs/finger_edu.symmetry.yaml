schema_version: 1
generator: morphoid 0.1.0
document_sha256: f1102313376ad153633726366b419d9770c88d653189a646714eff6678efad7f
robot:
  name: finger_edu
  source: example-robot-data:finger_edu_description/robots/finger_edu.urdf
  sha256: b8fc8e7d59db30b765db6cf0723e6b056ce348e4b8acce8dac1de0113c8f6378
  base: fixed
  length_scale: 0.345140913251
  mass: 2.33778
joints:
- {name: finger_base_to_upper_joint, type: revolute, nq: 1, nv: 1}
- {name: finger_upper_to_middle_joint, type: revolute, nq: 1, nv: 1}
- {name: finger_middle_to_lower_joint, type: revolute, nq: 1, nv: 1}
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
  instances: [finger_base_to_upper_joint]
body_classes:
- links: [base_link]
  mass: 2.0
  principal_moments: [0.0117074, 0.294915, 0.298212]
- links: [finger_upper_link, finger_middle_link]
  mass: 0.14854
  principal_moments: [2.35312e-05, 0.00041, 0.000416469]
- links: [finger_lower_link]
  mass: 0.0407
  principal_moments: [1.72395e-07, 0.000158193, 0.000158198]
group:
  label: C1
  order: 1
  point_group: C1
  generators: []
  cayley: [[0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2]
      sign: [1, 1, 1]
      offset: [0.0, 0.0, 0.0]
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
      finger_upper_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      finger_middle_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      finger_lower_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- tol: 0.201
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_yz]
  keeps_gravity: true
  broken_by: finger_upper_link CoM (s_yz)
- tol: 1.09
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, r180_z, s_xz, s_yz]
  keeps_gravity: true
  broken_by: finger_lower_link CoM (r180_z)
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 1.09 > tol 0.07
  residuals:
    mass_matrix_js: 1.09
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.126
    com: 0.238
    parameters: 2.0
  diagnosis:
  - source_link: finger_lower_link
    image_link: finger_lower_link
    quantity: CoM
    source_value: '[0, 0.06045, -0.089] m'
    image_value: '[0, -0.06045, -0.089] m'
    relative: 1.12373
    scaled: 0.350292
    scale: L
    test: mass_matrix_js
    contribution: 0.254
  - source_link: finger_upper_link
    image_link: finger_upper_link
    quantity: CoM
    source_value: '[0.079, 0, 0] m'
    image_value: '[-0.079, 0, 0] m'
    relative: 2.0
    scaled: 0.457784
    scale: L
  - source_link: finger_middle_link
    image_link: finger_middle_link
    quantity: CoM
    source_value: '[0, 0.033, -0.079] m'
    image_value: '[0, -0.033, -0.079] m'
    relative: 0.770889
    scaled: 0.191226
    scale: L
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 1.09 > tol 0.07
  residuals:
    mass_matrix_js: 1.09
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.126
    com: 0.126
    parameters: 1.12
  diagnosis:
  - source_link: finger_lower_link
    image_link: finger_lower_link
    quantity: CoM
    source_value: '[0, 0.06045, -0.089] m'
    image_value: '[0, -0.06045, -0.089] m'
    relative: 1.12373
    scaled: 0.350292
    scale: L
    test: mass_matrix_js
    contribution: 0.254
  - source_link: finger_middle_link
    image_link: finger_middle_link
    quantity: CoM
    source_value: '[0, 0.033, -0.079] m'
    image_value: '[0, -0.033, -0.079] m'
    relative: 0.770889
    scaled: 0.191226
    scale: L
  - source_link: finger_upper_link
    image_link: finger_upper_link
    quantity: rotational inertia
    source_value: ixy -5e-05 kg m^2
    image_value: ixy 5e-05 kg m^2
    relative: 0.24179
    scaled: 0.34493
    scale: its largest entry
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.201 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.201
    parameters: 2.0
  diagnosis:
  - source_link: finger_upper_link
    image_link: finger_upper_link
    quantity: CoM
    source_value: '[0.079, 0, 0] m'
    image_value: '[-0.079, 0, 0] m'
    relative: 2.0
    scaled: 0.457784
    scale: L
    test: com
    contribution: 1.0
artifacts:
  representations: {file: finger_edu.symmetry.npz, sha256: 1819e6532809aa88edd54a5f152bf1e874f36b03a633da0b9db3ad90b49fe4af}
