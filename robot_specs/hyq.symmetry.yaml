schema_version: 1
generator: morphoid 0.1.0
document_sha256: 537e06ff2d68ac1d0802e0e04e9ce55c4f28b25ad9b2a3c4f50d2fe214ad3844
robot:
  name: hyq
  source: example-robot-data:hyq_description/robots/hyq_no_sensors.urdf
  sha256: 0846e80a596e0569f9b480f41cba97db299d6efcdd9406786df24dcf853fc5d5
  base: floating
  length_scale: 0.700594190477
  mass: 86.774005
joints:
- {name: lf_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: lf_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: lf_kfe_joint, type: revolute, nq: 1, nv: 1}
- {name: lh_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: lh_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: lh_kfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rf_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: rf_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rf_kfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rh_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: rh_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rh_kfe_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['5 links (base_link, lf_foot, rf_foot, lh_foot, rh_foot): principal moments 0, 0, 3e-06 kg
      m^2 (an inertia about one axis only) violate the triangle inequality I1 + I2 >= I3 (0 < 3e-06),
      which every rigid body satisfies; the body is negligible (1e-06 kg is under 0.01% of the robot''s
      86.8 kg; errors start at 5%), so morphoid keeps it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [lf_haa_joint, lh_haa_joint, rf_haa_joint, rh_haa_joint]
body_classes:
- links: [base_link]
  mass: 60.978001
  principal_moments: [1.56722, 8.50282, 9.20196]
- links: [lf_hipassembly, lh_hipassembly, rf_hipassembly, rh_hipassembly]
  mass: 2.93
  principal_moments: [0.00565384, 0.0507658, 0.0548604]
- links: [lf_upperleg, lh_upperleg, rf_upperleg, rh_upperleg]
  mass: 2.638
  principal_moments: [0.00329784, 0.0275716, 0.0281105]
- links: [lf_lowerleg, lh_lowerleg, rf_lowerleg, rh_lowerleg]
  mass: 0.881001
  principal_moments: [0.000470682, 0.0123311, 0.0125614]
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
      lf_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lf_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lf_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lh_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lh_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lh_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rf_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rf_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rf_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rh_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rh_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rh_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000824
      momentum_linear: 0.000156
      momentum_angular: 0.0555
      composite_inertia: 0.0133
      gravity_torque: 0.0431
      com: 0.0431
      parameters: 0.716
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0.056, -0.0215, 0.00358] m'
      image_value: '[0.056, 0.0215, 0.00358] m'
      relative: 0.715568
      scaled: 0.0613765
      scale: L
      test: momentum_angular
      contribution: 0.986
    link_residuals:
      base_link: [0.0, 0.0, 0.715568, 0.0, 0.0, 0.0, 0.0, 0.00449504, 0.0, 0.00070685, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      lf_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00106726, 0.0, 0.00133407, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      lf_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00506163, 0.00101233, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      lf_lowerleg: [0.0, 0.0, 0.0, 0.0015949, 0.0, 0.0, 0.0, 0.0, 0.0011359, 0.000158396, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      lh_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00106726, 0.0, 0.00133407, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      lh_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00506163, 0.00101233, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      lh_lowerleg: [0.0, 0.0, 0.0, 0.0015949, 0.0, 0.0, 0.0, 0.0, 0.0011359, 0.000158396, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      rf_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00106726, 0.0, 0.00133407, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      rf_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00506163, 0.00101233, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      rf_lowerleg: [0.0, 0.0, 0.0, 0.0015949, 0.0, 0.0, 0.0, 0.0, 0.0011359, 0.000158396, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      rh_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00106726, 0.0, 0.00133407, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      rh_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00506163, 0.00101233, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      rh_lowerleg: [0.0, 0.0, 0.0, 0.0015949, 0.0, 0.0, 0.0, 0.0, 0.0011359, 0.000158396, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0555
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: trunk CoM (s_xz)
- tol: 0.19
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, s_yz, s_xz, r180_z]
  keeps_gravity: true
  broken_by: trunk CoM (r180_z)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: lf_haa_joint by 2.36 (142% of its range), lh_haa_joint
    by 2.36 (142% of its range), rf_haa_joint by 2.36 (142% of its range) (+1 more); limit residual 1.42
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.000824
    momentum_linear: 0.000156
    momentum_angular: 0.0124
    composite_inertia: 0.0338
    gravity_torque: 0.00724
    com: 0.00724
    parameters: 0.645
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: rotational inertia
    source_value: ixz 0.2031 kg m^2
    image_value: ixz -0.2031 kg m^2
    relative: 0.0455209
    scaled: 0.0624983
    scale: its largest entry
    test: composite_inertia
    contribution: 0.899
  - source_link: trunk_imu
    image_link: trunk_imu
    quantity: CoM
    source_value: '[0.2902, 0.0001, -0.09882] m'
    image_value: '[0.2902, 0.0001, 0.09882] m'
    relative: 0.644702
    scaled: 0.282107
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: lf_haa_joint by 2.36 (142% of its range), lh_haa_joint
    by 2.36 (142% of its range), rf_haa_joint by 2.36 (142% of its range) (+1 more); limit residual 1.42
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 2.12e-05
    momentum_linear: 0.0
    momentum_angular: 0.188
    composite_inertia: 0.0303
    gravity_torque: 0.113
    com: 0.113
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.056, 0.0215, -0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 1.86761
    scaled: 0.160191
    scale: L
    test: momentum_angular
    contribution: 1.0
  - source_link: trunk_imu
    image_link: trunk_imu
    quantity: CoM
    source_value: '[-0.2902, 0.0001, -0.09882] m'
    image_value: '[0.2902, 0.0001, 0.09882] m'
    relative: 2.0
    scaled: 0.875155
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: lf_haa_joint by 2.36 (142% of its range), lh_haa_joint
    by 2.36 (142% of its range), rf_haa_joint by 2.36 (142% of its range) (+1 more); limit residual 1.42
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.059
    composite_inertia: 0.0357
    gravity_torque: 0.0437
    com: 0.0437
    parameters: 0.725
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.056, -0.0215, -0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 0.72542
    scaled: 0.0622215
    scale: L
    test: momentum_angular
    contribution: 1.0
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: lf_haa_joint by 2.36 (142% of its range), lh_haa_joint
    by 2.36 (142% of its range), rf_haa_joint by 2.36 (142% of its range) (+1 more); limit residual 1.42
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.000824
    momentum_linear: 0.000156
    momentum_angular: 0.192
    composite_inertia: 0.0317
    gravity_torque: 0.121
    com: 0.121
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.056, -0.0215, -0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 2.0
    scaled: 0.171546
    scale: L
    test: momentum_angular
    contribution: 0.996
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.186 > tol 0.07
  residuals:
    mass_matrix_js: 0.000824
    momentum_linear: 0.000156
    momentum_angular: 0.186
    composite_inertia: 0.0601
    gravity_torque: 0.112
    com: 0.112
    parameters: 1.89
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.056, 0.0215, 0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 1.8638
    scaled: 0.159864
    scale: L
    test: momentum_angular
    contribution: 0.996
  - source_link: trunk_imu
    image_link: trunk_imu
    quantity: CoM
    source_value: '[-0.2902, 0.0001, 0.09882] m'
    image_value: '[0.2902, 0.0001, 0.09882] m'
    relative: 1.89324
    scaled: 0.82844
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.19 > tol 0.07
  residuals:
    mass_matrix_js: 2.12e-05
    momentum_linear: 0.0
    momentum_angular: 0.19
    composite_inertia: 0.0611
    gravity_torque: 0.12
    com: 0.12
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.056, -0.0215, 0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 1.99645
    scaled: 0.171242
    scale: L
    test: momentum_angular
    contribution: 1.0
artifacts:
  representations: {file: hyq.symmetry.npz, sha256: f74491f3103980dfb8a39a1163a9b7b72d5759e2d756dd0ae00a4d2ad13b10d0}
