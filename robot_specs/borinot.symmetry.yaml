schema_version: 1
generator: morphoid 0.1.0
document_sha256: 6a4b8ff2420cabd3bf32231c16f1ad2932f96c34f9c7b02527428c360d959e23
robot:
  name: borinot
  source: example-robot-data:borinot_description/urdf/borinot_flying_arm_2.urdf
  sha256: 76aaa60d8a0981346249df3bb0a5dec5ee6b99d7c294440333ab32a69383e650
  base: floating
  length_scale: 0.34159411098
  mass: 2.91053845
joints:
- {name: flying_arm_2__j_bl_link1, type: revolute, nq: 1, nv: 1}
- {name: flying_arm_2__j_link1_link2, type: revolute, nq: 1, nv: 1}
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
  instances: [flying_arm_2__j_bl_link1]
body_classes:
- links: [borinot__base_link]
  mass: 2.647
  principal_moments: [0.0268547, 0.0272464, 0.0398072]
- links: [flying_arm_2__link1]
  mass: 0.14853845
  principal_moments: [2.46069e-05, 0.00041107, 0.000417563]
- links: [flying_arm_2__link2]
  mass: 0.115
  principal_moments: [1.972e-05, 0.00017554, 0.00017938]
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
      borinot__base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_2__link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_2__link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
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
- tol: 0.963
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: flying_arm_2__link2 CoM (s_xz)
rejected:
- name: r180_[0.787,0,-0.617]
  description: rotation by 180 deg about [0.787,0,-0.617]
  R: [[0.2382009279, -1.26638e-05, -0.9712158966], [-1.26638e-05, -0.9999999999, 9.9332e-06], [-0.9712158966,
      9.9332e-06, -0.238200928]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: flying_arm_2__j_bl_link1 by 1.81 (54% of its range);
    limit residual 0.542 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.000119
    momentum_angular: 0.966
    composite_inertia: 0.296
    gravity_torque: 0.0865
    com: 0.0865
    parameters: 1.58
  diagnosis:
  - source_link: flying_arm_2__link2
    image_link: flying_arm_2__link2
    quantity: CoM
    source_value: '[0, -0.1149, 0.08033] m'
    image_value: '[0, -0.1149, -0.08033] m'
    relative: 1.14593
    scaled: 0.470303
    scale: L
    test: momentum_angular
    contribution: 0.698
  - source_link: flying_arm_2__link1
    image_link: flying_arm_2__link1
    quantity: CoM
    source_value: '[-1.377e-05, -0.07871, 0.04153] m'
    image_value: '[1.377e-05, -0.07871, -0.04153] m'
    relative: 0.93343
    scaled: 0.243183
    scale: L
    test: momentum_angular
    contribution: 0.0961
  - source_link: borinot__base_link
    image_link: borinot__base_link
    quantity: CoM
    source_value: '[-0.01962, -0.00244, -0.004812] m'
    image_value: '[0, 0.00244, 0.0202] m'
    relative: 1.5806
    scaled: 0.0941476
    scale: L
- name: s_n[0.617,0,0.787]
  description: reflection through the plane with normal [0.617,0,0.787]
  R: [[0.238200928, 2.029e-06, -0.9712158966], [2.029e-06, 1.0, 2.5868e-06], [-0.9712158966, 2.5868e-06,
      -0.238200928]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: flying_arm_2__j_bl_link1 by 1.81 (54% of its range);
    limit residual 0.542 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.000119
    momentum_angular: 0.159
    composite_inertia: 0.289
    gravity_torque: 0.0846
    com: 0.0846
    parameters: 1.56
  diagnosis:
  - source_link: borinot__base_link
    image_link: borinot__base_link
    quantity: rotational inertia
    source_value: izz 0.02796 kg m^2
    image_value: izz 0.03981 kg m^2
    relative: 0.312484
    scaled: 0.441297
    scale: its largest entry
    test: composite_inertia
    contribution: 0.827
  - source_link: borinot__base_link
    image_link: borinot__base_link
    quantity: CoM
    source_value: '[-0.01962, 0.00244, -0.004812] m'
    image_value: '[0, 0.00244, 0.0202] m'
    relative: 1.5623
    scaled: 0.0930575
    scale: L
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.963 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 1.63e-05
    momentum_angular: 0.963
    composite_inertia: 0.155
    gravity_torque: 0.018
    com: 0.018
    parameters: 1.15
  diagnosis:
  - source_link: flying_arm_2__link2
    image_link: flying_arm_2__link2
    quantity: CoM
    source_value: '[1.18e-06, -0.1149, 0.08033] m'
    image_value: '[0, -0.1149, -0.08033] m'
    relative: 1.14594
    scaled: 0.470305
    scale: L
    test: momentum_angular
    contribution: 0.765
  - source_link: flying_arm_2__link1
    image_link: flying_arm_2__link1
    quantity: CoM
    source_value: '[1.438e-05, -0.07871, 0.04154] m'
    image_value: '[1.377e-05, -0.07871, -0.04153] m'
    relative: 0.933437
    scaled: 0.243184
    scale: L
    test: momentum_angular
    contribution: 0.0987
  - source_link: borinot__base_link
    image_link: borinot__base_link
    quantity: CoM
    source_value: '[0, -0.00244, 0.0202] m'
    image_value: '[0, 0.00244, 0.0202] m'
    relative: 0.239841
    scaled: 0.014286
    scale: L
artifacts:
  representations: {file: borinot.symmetry.npz, sha256: f9d77468f01e6777b6e94b96b82dc13b95942aadc270546d3cb15df434c907ef}
