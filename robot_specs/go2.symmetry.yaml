schema_version: 1
generator: morphoid 0.1.0
robot:
  name: go2
  source: example-robot-data:go2_description/urdf/go2.urdf
  sha256: 3fb769f452410513a29f1d3bc9751e96def8771fa40a268f5b646c537e0b25f0
  base: floating
  length_scale: 0.42461446366317235
  mass: 16.085000000000004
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
  mass: 7.277000000000002
  principal_moments: [0.025688300658202105, 0.10295398959021439, 0.11267196482810346]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 0.767
  principal_moments: [0.0005399722113588496, 0.0006582883948752607, 0.0009981526242241689]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.2409999999999999
  principal_moments: [0.0009417799990144606, 0.006003506400018487, 0.006151533517313224]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.194
  principal_moments: [4.339042139717379e-05, 0.0013945695425377732, 0.001415610996003197]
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
      momentum_angular: 0.0
      composite_inertia: 0.000529
      gravity_torque: 0.0
      com: 0.0
      parameters: 0.00241
    diagnosis:
    - source_link: base
      image_link: base
      quantity: rotational inertia
      source_value: ixy -0.0001217 kg m^2
      image_value: ixy 0.0001217 kg m^2
      relative: 0.0024131066757626133
      scaled: 0.00332002
      scale: its largest entry
      test: composite_inertia
      contribution: 1.0
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00165284, 0.0, 0.000423874, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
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
- tol: 0.000529
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: base rotational inertia (s_xz)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.72, FR_calf_joint by 2.72, RL_calf_joint
    by 2.72 (+5 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0589
    momentum_linear: 0.0919
    momentum_angular: 0.0804
    composite_inertia: 0.0233
    gravity_torque: 0.012
    com: 0.0127
    parameters: 0.493
  diagnosis:
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_linear
    contribution: 0.168
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_linear
    contribution: 0.131
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_linear
    contribution: 0.0999
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_linear
    contribution: 0.0909
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 0.49267185226913346
    scaled: 0.0252747
    scale: L
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.72, FR_calf_joint by 2.72, RL_calf_joint
    by 2.72 (+5 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0589
    momentum_linear: 0.0919
    momentum_angular: 0.0804
    composite_inertia: 0.0233
    gravity_torque: 0.012
    com: 0.0127
    parameters: 0.493
  diagnosis:
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_linear
    contribution: 0.29
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_linear
    contribution: 0.234
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 0.49267185226913346
    scaled: 0.0252747
    scale: L
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: FR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: RR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985445
    scaled: 0.146201
    scale: its largest entry
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: RL_thigh_joint by 2.09, RR_thigh_joint by 2.09,
    FL_thigh_joint by 2.09 (+1 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.00107
    momentum_angular: 0.078
    composite_inertia: 0.0216
    gravity_torque: 0.0442
    com: 0.0442
    parameters: 2.0
  diagnosis:
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 2.0
    scaled: 0.102603
    scale: L
    test: momentum_angular
    contribution: 0.987
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: RL_thigh_joint by 2.97, RR_thigh_joint by 2.97,
    FL_thigh_joint by 2.97 (+5 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0589
    momentum_linear: 0.0925
    momentum_angular: 0.119
    composite_inertia: 0.026
    gravity_torque: 0.047
    com: 0.0478
    parameters: 1.94
  diagnosis:
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, -0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 1.9383690169783723
    scaled: 0.0994408
    scale: L
    test: momentum_angular
    contribution: 0.295
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_angular
    contribution: 0.108
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_angular
    contribution: 0.0956
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0516
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: RL_thigh_joint by 2.97, RR_thigh_joint by 2.97,
    FL_thigh_joint by 2.97 (+5 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0589
    momentum_linear: 0.0925
    momentum_angular: 0.119
    composite_inertia: 0.0261
    gravity_torque: 0.047
    com: 0.0478
    parameters: 1.94
  diagnosis:
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, -0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 1.9383690169783723
    scaled: 0.0994408
    scale: L
    test: momentum_angular
    contribution: 0.295
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_angular
    contribution: 0.102
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 0.09319819450250404
    scaled: 0.017616
    scale: L
    test: momentum_angular
    contribution: 0.101
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0506
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.000289 kg m^2
    image_value: ixz -0.000289 kg m^2
    relative: 0.10183633914985456
    scaled: 0.146201
    scale: its largest entry
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
  - source_link: RR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 0.07357526653767903
    scaled: 0.0258117
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: RL_thigh_joint by 2.09, RR_thigh_joint by 2.09,
    FL_thigh_joint by 2.09 (+1 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.00107
    momentum_angular: 0.078
    composite_inertia: 0.0216
    gravity_torque: 0.0442
    com: 0.0442
    parameters: 2.0
  diagnosis:
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 2.0
    scaled: 0.102603
    scale: L
    test: momentum_angular
    contribution: 0.987
artifacts:
  representations: {file: go2.symmetry.npz, sha256: e95ad1cdc4a07001fe729047e636c79aae354537eb7b26cc50c686ec9c068d2c}
