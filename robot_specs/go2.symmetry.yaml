schema_version: 1
generator: morphoid 0.1.0
document_sha256: 70cc7a2e6c0cad95a0a8d8764d70d334ae2947c3c33797c946226dee7953d84d
robot:
  name: go2
  source: example-robot-data:go2_description/urdf/go2.urdf
  sha256: 3fb769f452410513a29f1d3bc9751e96def8771fa40a268f5b646c537e0b25f0
  base: floating
  length_scale: 0.424614463663
  mass: 16.085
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
  mass: 7.277
  principal_moments: [0.0256883, 0.102954, 0.112672]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 0.767
  principal_moments: [0.000539972, 0.000658288, 0.000998153]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.241
  principal_moments: [0.00094178, 0.00600351, 0.00615153]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.194
  principal_moments: [4.33904e-05, 0.00139457, 0.00141561]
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
      relative: 0.00241311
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
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+1 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.689
    momentum_linear: 1.65
    momentum_angular: 1.32
    composite_inertia: 0.248
    gravity_torque: 0.0918
    com: 0.0992
    parameters: 2.0
  diagnosis:
  - source_link: FL_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: FR_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RL_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RR_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09452, -0.115] m'
    image_value: '[0.00548, 0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09452, -0.115] m'
    image_value: '[0.00548, 0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 0.492672
    scaled: 0.0252747
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+1 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.689
    momentum_linear: 1.65
    momentum_angular: 1.32
    composite_inertia: 0.248
    gravity_torque: 0.0918
    com: 0.0992
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.344783
    scale: L
    test: momentum_linear
    contribution: 0.243
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.344783
    scale: L
    test: momentum_linear
    contribution: 0.243
  - source_link: FL_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: FR_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RL_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RR_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09452, -0.115] m'
    image_value: '[0.00548, 0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09453, -0.115] m'
    image_value: '[0.00548, -0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09452, -0.115] m'
    image_value: '[0.00548, 0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.02111, 0, 0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 0.492672
    scaled: 0.0252747
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 2.09 (41% of its range), FR_thigh_joint
    by 2.09 (41% of its range), RL_thigh_joint by 2.09 (41% of its range) (+1 more); limit residual 0.414
    > 0.1; --ignore-limits keeps it'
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
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+5 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.689
    momentum_linear: 1.65
    momentum_angular: 1.31
    composite_inertia: 0.251
    gravity_torque: 0.0967
    com: 0.0983
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.344783
    scale: L
    test: momentum_linear
    contribution: 0.243
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.344783
    scale: L
    test: momentum_linear
    contribution: 0.243
  - source_link: FL_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: FR_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RL_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RR_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, -0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 1.93837
    scaled: 0.0994408
    scale: L
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09452, -0.115] m'
    image_value: '[0.00548, -0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09452, -0.115] m'
    image_value: '[0.00548, -0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (150% of its range), FR_hip_joint
    by 3.14 (150% of its range), RL_hip_joint by 3.14 (150% of its range) (+5 more); limit residual 1.5
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.689
    momentum_linear: 1.65
    momentum_angular: 1.31
    composite_inertia: 0.251
    gravity_torque: 0.0967
    com: 0.0983
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.00374, 0.0732, -0.0327] m'
    image_value: '[-0.00374, -0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.344783
    scale: L
    test: momentum_linear
    contribution: 0.243
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.00374, -0.0732, -0.0327] m'
    image_value: '[-0.00374, 0.0732, -0.0327] m'
    relative: 1.82409
    scaled: 0.344783
    scale: L
    test: momentum_linear
    contribution: 0.243
  - source_link: FL_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: FR_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RL_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.06315, 0] m'
    image_value: '[0, -0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: RR_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.06315, 0] m'
    image_value: '[0, 0.06315, 0] m'
    relative: 2.0
    scaled: 0.297446
    scale: L
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.02111, 0, -0.005366] m'
    image_value: '[0.02111, 0, -0.005366] m'
    relative: 1.93837
    scaled: 0.0994408
    scale: L
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09452, -0.115] m'
    image_value: '[0.00548, -0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.00548, 0.09452, -0.115] m'
    image_value: '[0.00548, -0.09452, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
  - source_link: RR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.00548, -0.09453, -0.115] m'
    image_value: '[0.00548, 0.09453, -0.115] m'
    relative: 1.26911
    scaled: 0.445227
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 2.09 (41% of its range), FR_thigh_joint
    by 2.09 (41% of its range), RL_thigh_joint by 2.09 (41% of its range) (+1 more); limit residual 0.414
    > 0.1; --ignore-limits keeps it'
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
