schema_version: 1
generator: morphoid 0.1.0
document_sha256: c19417fcef4c0968a317783cbfeee73f300ae01b609dc738d896fbdc4268f560
robot:
  name: a1
  source: example-robot-data:a1_description/urdf/a1.urdf
  sha256: 48ddf0c904a271358e6f0e6b74c25bf3c704575888182b24c367761c92f46d43
  base: floating
  length_scale: 0.402026245094
  mass: 13.741
joints:
- {name: FL_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: FL_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: FL_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_calf_joint, type: revolute, nq: 1, nv: 1}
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
  instances: [FL_hip_joint, FR_hip_joint, RL_hip_joint, RR_hip_joint]
body_classes:
- links: [base]
  mass: 6.001
  principal_moments: [0.0159531, 0.0378999, 0.0457544]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 0.696
  principal_moments: [0.000468983, 0.00055293, 0.000807752]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.013
  principal_moments: [0.00133944, 0.00513936, 0.00555739]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.226
  principal_moments: [3.54834e-05, 0.00339393, 0.00340344]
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
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [3, 4, 5, 0, 1, 2, 9, 10, 11, 6, 7, 8]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0156
      composite_inertia: 0.00389
      gravity_torque: 0.00891
      com: 0.00891
      parameters: 1.99
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0, -0.0041, -0.0005] m'
      image_value: '[0, 0.0041, -0.0005] m'
      relative: 1.98529
      scaled: 0.0203967
      scale: L
      test: momentum_angular
      contribution: 1.0
    link_residuals:
      base: [0.0, 0.0, 1.98529, 0.0, 0.0, 0.0, 0.0, 0.00119305, 0.0, 0.000896418, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0156
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: trunk CoM (s_xz)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.67 (150% of its range), FR_calf_joint
    by 2.67 (150% of its range), RL_calf_joint by 2.67 (150% of its range) (+1 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0533
    momentum_linear: 0.0986
    momentum_angular: 0.0775
    composite_inertia: 0.0263
    gravity_torque: 0.00512
    com: 0.00563
    parameters: 0.242
  diagnosis:
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.003237, -0.06147, -0.02733] m'
    image_value: '[-0.003237, -0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.143
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[0.003237, -0.06147, -0.02733] m'
    image_value: '[-0.003237, -0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.142
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[0.003237, 0.06147, -0.02733] m'
    image_value: '[-0.003237, 0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.118
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.003237, 0.06147, -0.02733] m'
    image_value: '[-0.003237, 0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.0834
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, 0.0041, 0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 0.242109
    scaled: 0.0024874
    scale: L
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.67 (150% of its range), FR_calf_joint
    by 2.67 (150% of its range), RL_calf_joint by 2.67 (150% of its range) (+1 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0533
    momentum_linear: 0.0986
    momentum_angular: 0.0801
    composite_inertia: 0.0266
    gravity_torque: 0.0109
    com: 0.0112
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[0.003237, -0.06147, -0.02733] m'
    image_value: '[-0.003237, -0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.28
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.003237, -0.06147, -0.02733] m'
    image_value: '[-0.003237, -0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.244
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
    test: momentum_linear
    contribution: 0.12
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, -0.0041, 0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 2.0
    scaled: 0.0205478
    scale: L
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: FR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (60% of its range), FR_thigh_joint
    by 3.14 (60% of its range), RL_thigh_joint by 3.14 (60% of its range) (+1 more); limit residual 0.6
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.000404
    momentum_angular: 0.00145
    composite_inertia: 0.00089
    gravity_torque: 0.00106
    com: 0.00106
    parameters: 0.242
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, 0.0041, 0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 0.242109
    scaled: 0.0024874
    scale: L
    test: momentum_angular
    contribution: 0.778
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.67 (150% of its range), FR_calf_joint
    by 2.67 (150% of its range), RL_calf_joint by 2.67 (150% of its range) (+5 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0533
    momentum_linear: 0.0984
    momentum_angular: 0.0774
    composite_inertia: 0.0263
    gravity_torque: 0.00528
    com: 0.00543
    parameters: 0.127
  diagnosis:
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.003237, -0.06147, -0.02733] m'
    image_value: '[-0.003237, -0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.309
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.003237, 0.06147, -0.02733] m'
    image_value: '[-0.003237, 0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.211
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
    test: momentum_linear
    contribution: 0.112
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
    test: momentum_linear
    contribution: 0.1
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: RR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.67 (150% of its range), FR_calf_joint
    by 2.67 (150% of its range), RL_calf_joint by 2.67 (150% of its range) (+5 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0533
    momentum_linear: 0.0984
    momentum_angular: 0.08
    composite_inertia: 0.0266
    gravity_torque: 0.0111
    com: 0.0114
    parameters: 1.99
  diagnosis:
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.003237, -0.06147, -0.02733] m'
    image_value: '[-0.003237, -0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.282
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.003237, 0.06147, -0.02733] m'
    image_value: '[-0.003237, 0.06147, -0.02733] m'
    relative: 0.0961237
    scaled: 0.0161034
    scale: L
    test: momentum_linear
    contribution: 0.241
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
    test: momentum_linear
    contribution: 0.116
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, -0.0041, -0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 1.98529
    scaled: 0.0203967
    scale: L
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.126537
    scaled: 0.175926
    scale: its largest entry
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: RL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
  - source_link: RR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943775
    scaled: 0.0320128
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (60% of its range), FR_thigh_joint
    by 3.14 (60% of its range), RL_thigh_joint by 3.14 (60% of its range) (+1 more); limit residual 0.6
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.000404
    momentum_angular: 0.0156
    composite_inertia: 0.00386
    gravity_torque: 0.00897
    com: 0.00898
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, -0.0041, 0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 2.0
    scaled: 0.0205478
    scale: L
    test: momentum_angular
    contribution: 0.974
artifacts:
  representations: {file: a1.symmetry.npz, sha256: e95ad1cdc4a07001fe729047e636c79aae354537eb7b26cc50c686ec9c068d2c}
