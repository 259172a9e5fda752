schema_version: 1
generator: morphoid 0.1.0
document_sha256: abfcd2e5c25370b7ab99b94d40ee5dd2222bfa7b07f75cb02dbdfbca316f4b74
robot:
  name: bolt
  source: example-robot-data:bolt_description/robots/bolt.urdf
  sha256: 81138e8bcd5b39c59c5d18861ad6d9dff87f194cade4a33ce82f7268f9b8f4a8
  base: floating
  length_scale: 0.375535133594
  mass: 1.25387789
joints:
- {name: FL_HAA, type: revolute, nq: 1, nv: 1}
- {name: FL_HFE, type: revolute, nq: 1, nv: 1}
- {name: FL_KFE, type: revolute, nq: 1, nv: 1}
- {name: FR_HAA, type: revolute, nq: 1, nv: 1}
- {name: FR_HFE, type: revolute, nq: 1, nv: 1}
- {name: FR_KFE, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['2 links (FL_FOOT, FR_FOOT): mass is 0 but its inertia is not zero; morphoid keeps the inertia
      as written, as pinocchio does; give the link its mass, or set the inertia to zero for a massless
      frame']
branches:
- label: b1
  dof: 3
  instances: [FL_HAA, FR_HAA]
body_classes:
- links: [base_link]
  mass: 0.61436936
  principal_moments: [0.00578574, 0.0193811, 0.0247612]
- links: [FL_SHOULDER, FR_SHOULDER]
  mass: 0.14004265
  principal_moments: [5.85997e-05, 0.000103321, 0.000140999]
- links: [FL_UPPER_LEG, FR_UPPER_LEG]
  mass: 0.14853845
  principal_moments: [2.46069e-05, 0.00041107, 0.000417563]
- links: [FL_LOWER_LEG, FR_LOWER_LEG]
  mass: 0.03117243
  principal_moments: [2.69825e-06, 0.00011544, 0.000116432]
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
      perm: [0, 1, 2, 3, 4, 5]
      sign: [1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
    branch_permutations:
      b1: [0, 1]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [3, 4, 5, 0, 1, 2]
      sign: [-1, 1, 1, -1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000239
      momentum_linear: 0.00024
      momentum_angular: 0.000215
      composite_inertia: 5.25e-05
      gravity_torque: 2.12e-05
      com: 1.77e-05
      parameters: 0.000434
    diagnosis:
    - source_link: FL_UPPER_LEG
      image_link: FR_UPPER_LEG
      quantity: CoM
      source_value: '[1.377e-05, -0.03386, -0.1187] m'
      image_value: '[-1.377e-05, -0.03386, -0.1187] m'
      relative: 0.000223102
      scaled: 7.33353e-05
      scale: L
      test: momentum_linear
      contribution: 0.943
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_SHOULDER: [1.04968e-05, 1.10676e-05, 9.9608e-05, 7.69917e-06, 5.42406e-05, 5.42406e-05, 5.42406e-05,
        0.0, 0.0, 5.42406e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_UPPER_LEG: [0.0, 0.000223102, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000306923, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FL_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_SHOULDER: [1.04967e-05, 1.10674e-05, 9.96063e-05, 7.69904e-06, 5.42414e-05, 5.42414e-05, 5.42414e-05,
        0.0, 0.0, 5.42414e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_UPPER_LEG: [0.0, 0.000223102, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000306923, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_LOWER_LEG: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.00024
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: FR_UPPER_LEG CoM (s_xz)
- tol: 0.092
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, s_yz, r180_z, s_xz]
  keeps_gravity: true
  broken_by: FL_SHOULDER CoM (s_yz)
- tol: 0.908
  label: C2xC2xC2
  order: 8
  point_group: D2h
  elements: [e, r180_y, s_xy, s_yz, r180_x, r180_z, s_xz, i]
  keeps_gravity: false
  broken_by: FR_LOWER_LEG CoM (s_xy)
rejected:
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.908 > tol 0.07
  residuals:
    mass_matrix_js: 0.908
    momentum_linear: 0.55
    momentum_angular: 0.729
    composite_inertia: 0.155
    gravity_torque: 0.0678
    com: 0.0571
    parameters: 1.7
  diagnosis:
  - source_link: FR_LOWER_LEG
    image_link: FR_LOWER_LEG
    quantity: CoM
    source_value: '[0, 0.06027, -0.1159] m'
    image_value: '[0, -0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
    test: mass_matrix_js
    contribution: 0.169
  - source_link: FR_UPPER_LEG
    image_link: FR_UPPER_LEG
    quantity: CoM
    source_value: '[1.377e-05, 0.03386, -0.1187] m'
    image_value: '[-1.377e-05, -0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
    test: mass_matrix_js
    contribution: 0.105
  - source_link: FL_LOWER_LEG
    image_link: FL_LOWER_LEG
    quantity: CoM
    source_value: '[0, -0.06027, -0.1159] m'
    image_value: '[0, 0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
    test: mass_matrix_js
    contribution: 0.0975
  - source_link: FL_UPPER_LEG
    image_link: FL_UPPER_LEG
    quantity: CoM
    source_value: '[-1.377e-05, -0.03386, -0.1187] m'
    image_value: '[1.377e-05, 0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
    test: mass_matrix_js
    contribution: 0.0888
  - source_link: FR_SHOULDER
    image_link: FR_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, -0.004471, -0.01096] m'
    image_value: '[0.01708, 0.004471, -0.01096] m'
    relative: 1.69935
    scaled: 0.0940404
    scale: L
  - source_link: FL_SHOULDER
    image_link: FL_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, 0.004469, -0.01096] m'
    image_value: '[0.01708, -0.004469, -0.01096] m'
    relative: 1.69934
    scaled: 0.0940388
    scale: L
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.908 > tol 0.07
  residuals:
    mass_matrix_js: 0.908
    momentum_linear: 0.55
    momentum_angular: 0.723
    composite_inertia: 0.148
    gravity_torque: 0.0648
    com: 0.0534
    parameters: 0.923
  diagnosis:
  - source_link: FR_LOWER_LEG
    image_link: FR_LOWER_LEG
    quantity: CoM
    source_value: '[0, 0.06027, -0.1159] m'
    image_value: '[0, -0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
    test: mass_matrix_js
    contribution: 0.169
  - source_link: FR_UPPER_LEG
    image_link: FR_UPPER_LEG
    quantity: CoM
    source_value: '[-1.377e-05, 0.03386, -0.1187] m'
    image_value: '[-1.377e-05, -0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
    test: mass_matrix_js
    contribution: 0.105
  - source_link: FL_LOWER_LEG
    image_link: FL_LOWER_LEG
    quantity: CoM
    source_value: '[0, -0.06027, -0.1159] m'
    image_value: '[0, 0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
    test: mass_matrix_js
    contribution: 0.0975
  - source_link: FL_UPPER_LEG
    image_link: FL_UPPER_LEG
    quantity: CoM
    source_value: '[1.377e-05, -0.03386, -0.1187] m'
    image_value: '[1.377e-05, 0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
    test: mass_matrix_js
    contribution: 0.0888
  - source_link: FR_SHOULDER
    image_link: FR_SHOULDER
    quantity: CoM
    source_value: '[0.01708, -0.004471, -0.01096] m'
    image_value: '[0.01708, 0.004471, -0.01096] m'
    relative: 0.430279
    scaled: 0.0238113
    scale: L
  - source_link: FL_SHOULDER
    image_link: FL_SHOULDER
    quantity: CoM
    source_value: '[0.01708, 0.004469, -0.01096] m'
    image_value: '[0.01708, -0.004469, -0.01096] m'
    relative: 0.430087
    scaled: 0.0238003
    scale: L
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.092 > tol 0.07
  residuals:
    mass_matrix_js: 0.000242
    momentum_linear: 0.00024
    momentum_angular: 0.092
    composite_inertia: 0.0241
    gravity_torque: 0.0203
    com: 0.0203
    parameters: 1.64
  diagnosis:
  - source_link: FL_SHOULDER
    image_link: FL_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, -0.004469, -0.01096] m'
    image_value: '[0.01708, -0.004469, -0.01096] m'
    relative: 1.64402
    scaled: 0.0909772
    scale: L
    test: momentum_angular
    contribution: 0.425
  - source_link: FR_SHOULDER
    image_link: FR_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, 0.004471, -0.01096] m'
    image_value: '[0.01708, 0.004471, -0.01096] m'
    relative: 1.64397
    scaled: 0.0909759
    scale: L
    test: momentum_angular
    contribution: 0.387
  - source_link: FL_SHOULDER
    image_link: FL_SHOULDER
    quantity: rotational inertia
    source_value: ixz -2.154e-05 kg m^2
    image_value: ixz 2.154e-05 kg m^2
    relative: 0.331237
    scaled: 0.441019
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0916
  - source_link: FR_SHOULDER
    image_link: FR_SHOULDER
    quantity: rotational inertia
    source_value: ixz -2.154e-05 kg m^2
    image_value: ixz 2.154e-05 kg m^2
    relative: 0.331241
    scaled: 0.440988
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0507
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.908 > tol 0.07
  residuals:
    mass_matrix_js: 0.908
    momentum_linear: 0.55
    momentum_angular: 0.723
    composite_inertia: 0.148
    gravity_torque: 0.0648
    com: 0.0534
    parameters: 0.923
  diagnosis:
  - source_link: FL_LOWER_LEG
    image_link: FR_LOWER_LEG
    quantity: CoM
    source_value: '[0, 0.06027, -0.1159] m'
    image_value: '[0, -0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
    test: mass_matrix_js
    contribution: 0.446
  - source_link: FL_UPPER_LEG
    image_link: FR_UPPER_LEG
    quantity: CoM
    source_value: '[1.377e-05, 0.03386, -0.1187] m'
    image_value: '[-1.377e-05, -0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
    test: mass_matrix_js
    contribution: 0.347
  - source_link: FR_LOWER_LEG
    image_link: FL_LOWER_LEG
    quantity: CoM
    source_value: '[0, -0.06027, -0.1159] m'
    image_value: '[0, 0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
  - source_link: FR_UPPER_LEG
    image_link: FL_UPPER_LEG
    quantity: CoM
    source_value: '[-1.377e-05, -0.03386, -0.1187] m'
    image_value: '[1.377e-05, 0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
  - source_link: FL_SHOULDER
    image_link: FR_SHOULDER
    quantity: CoM
    source_value: '[0.01708, -0.004469, -0.01096] m'
    image_value: '[0.01708, 0.004471, -0.01096] m'
    relative: 0.430187
    scaled: 0.0238058
    scale: L
  - source_link: FR_SHOULDER
    image_link: FL_SHOULDER
    quantity: CoM
    source_value: '[0.01708, 0.004471, -0.01096] m'
    image_value: '[0.01708, -0.004469, -0.01096] m'
    relative: 0.43018
    scaled: 0.0238058
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.092 > tol 0.07
  residuals:
    mass_matrix_js: 5.73e-06
    momentum_linear: 1.31e-05
    momentum_angular: 0.092
    composite_inertia: 0.0241
    gravity_torque: 0.0203
    com: 0.0203
    parameters: 1.64
  diagnosis:
  - source_link: FL_SHOULDER
    image_link: FR_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, 0.004469, -0.01096] m'
    image_value: '[0.01708, 0.004471, -0.01096] m'
    relative: 1.64401
    scaled: 0.0909765
    scale: L
    test: momentum_angular
    contribution: 0.792
  - source_link: FL_SHOULDER
    image_link: FR_SHOULDER
    quantity: rotational inertia
    source_value: ixz -2.154e-05 kg m^2
    image_value: ixz 2.154e-05 kg m^2
    relative: 0.331237
    scaled: 0.441019
    scale: its largest entry
    test: momentum_angular
    contribution: 0.148
  - source_link: FR_SHOULDER
    image_link: FL_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, -0.004471, -0.01096] m'
    image_value: '[0.01708, -0.004469, -0.01096] m'
    relative: 1.64398
    scaled: 0.0909765
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.908 > tol 0.07
  residuals:
    mass_matrix_js: 0.908
    momentum_linear: 0.55
    momentum_angular: 0.729
    composite_inertia: 0.155
    gravity_torque: 0.0678
    com: 0.0571
    parameters: 1.7
  diagnosis:
  - source_link: FL_LOWER_LEG
    image_link: FR_LOWER_LEG
    quantity: CoM
    source_value: '[0, 0.06027, -0.1159] m'
    image_value: '[0, -0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
    test: mass_matrix_js
    contribution: 0.446
  - source_link: FL_UPPER_LEG
    image_link: FR_UPPER_LEG
    quantity: CoM
    source_value: '[-1.377e-05, 0.03386, -0.1187] m'
    image_value: '[-1.377e-05, -0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
    test: mass_matrix_js
    contribution: 0.347
  - source_link: FL_SHOULDER
    image_link: FR_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, -0.004469, -0.01096] m'
    image_value: '[0.01708, 0.004471, -0.01096] m'
    relative: 1.69936
    scaled: 0.0940396
    scale: L
  - source_link: FR_SHOULDER
    image_link: FL_SHOULDER
    quantity: CoM
    source_value: '[-0.01708, 0.004471, -0.01096] m'
    image_value: '[0.01708, -0.004469, -0.01096] m'
    relative: 1.69933
    scaled: 0.0940396
    scale: L
  - source_link: FR_LOWER_LEG
    image_link: FL_LOWER_LEG
    quantity: CoM
    source_value: '[0, -0.06027, -0.1159] m'
    image_value: '[0, 0.06027, -0.1159] m'
    relative: 0.922578
    scaled: 0.320967
    scale: L
  - source_link: FR_UPPER_LEG
    image_link: FL_UPPER_LEG
    quantity: CoM
    source_value: '[1.377e-05, -0.03386, -0.1187] m'
    image_value: '[1.377e-05, 0.03386, -0.1187] m'
    relative: 0.548577
    scaled: 0.180322
    scale: L
artifacts:
  representations: {file: bolt.symmetry.npz, sha256: 29db9ec37e0bcda0d993090aa824c2a73f97584ac6ccc638e7e5dcc1fc826402}
