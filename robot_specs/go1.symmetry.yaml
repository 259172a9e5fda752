schema_version: 1
generator: morphoid 0.1.0
document_sha256: 7e6aa4ea9847733b5ed9e3f91e3156fb11f8af8a27ba0b2320a348aa866f406b
robot:
  name: go1
  source: example-robot-data:go1_description/urdf/go1.urdf
  sha256: 38454eb65ead5affc0ad3c838f1537da9b42919c518633cb8c375483cdbe87cc
  base: floating
  length_scale: 0.427028971501
  mass: 13.100529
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
  warnings: ['link "base": principal moments 0, 0, 3e-06 kg m^2 (an inertia about one axis only) violate
      the triangle inequality I1 + I2 >= I3 (0 < 3e-06), which every rigid body satisfies; the body is
      negligible (1e-06 kg is under 0.01% of the robot''s 13.1 kg; errors start at 5%), so morphoid keeps
      it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [FL_hip_joint, FR_hip_joint, RL_hip_joint, RR_hip_joint]
body_classes:
- links: [base]
  mass: 5.561081
  principal_moments: [0.0181511, 0.0680052, 0.0774351]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 0.68
  principal_moments: [0.000398719, 0.000468438, 0.000734064]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.009
  principal_moments: [0.000709268, 0.00460903, 0.00478717]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.195862
  principal_moments: [3.58428e-05, 0.00148468, 0.00149767]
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
      mass_matrix_js: 0.00659
      momentum_linear: 0.00391
      momentum_angular: 0.00416
      composite_inertia: 0.00243
      gravity_torque: 0.00396
      com: 0.00397
      parameters: 1.94
    diagnosis:
    - source_link: RL_calf
      image_link: RR_calf
      quantity: CoM
      source_value: '[0.006197, -0.08141, -0.1167] m'
      image_value: '[0.006197, -0.07859, -0.1167] m'
      relative: 0.0197725
      scaled: 0.0065944
      scale: L
      test: mass_matrix_js
      contribution: 0.185
    - source_link: FL_calf
      image_link: FR_calf
      quantity: CoM
      source_value: '[0.006197, -0.08141, -0.1167] m'
      image_value: '[0.006197, -0.07859, -0.1167] m'
      relative: 0.0197725
      scaled: 0.0065944
      scale: L
      test: mass_matrix_js
      contribution: 0.163
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.01592, 0.06659, -0.00617] m'
      image_value: '[-0.01592, -0.06659, -0.00617] m'
      relative: 1.93733
      scaled: 0.311876
      scale: L
    link_residuals:
      base: [0.0, 0.267801, 1.93733, 0.0, 0.0, 0.0, 0.0, 0.0191124, 0.0, 0.0191124, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0197725, 0.0, 0.0, 0.0, 0.0, 0.000330277, 0.0, 0.00268334, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0199959, 0.0, 0.0, 0.0, 0.0, 0.000330277, 0.0, 0.00268334, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0197725, 0.0, 0.0, 0.0, 0.0, 0.000330277, 0.0, 0.00268334, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0199959, 0.0, 0.0, 0.0, 0.0, 0.000330277, 0.0, 0.00268334, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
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
- tol: 0.00659
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: RR_calf CoM (s_xz)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (182% of its range), FR_hip_joint
    by 3.14 (182% of its range), RL_hip_joint by 3.14 (182% of its range) (+1 more); limit residual 1.82
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.679
    momentum_linear: 1.47
    momentum_angular: 1.19
    composite_inertia: 0.191
    gravity_torque: 0.0586
    com: 0.0613
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.003342, -0.06195, -0.03345] m'
    image_value: '[-0.003342, 0.06195, -0.03345] m'
    relative: 1.75783
    scaled: 0.290126
    scale: L
    test: momentum_linear
    contribution: 0.0678
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.003342, -0.06195, -0.03345] m'
    image_value: '[-0.003342, 0.06195, -0.03345] m'
    relative: 1.75783
    scaled: 0.290126
    scale: L
    test: momentum_linear
    contribution: 0.0678
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.003342, 0.06195, -0.03345] m'
    image_value: '[-0.003342, -0.06195, -0.03345] m'
    relative: 1.75783
    scaled: 0.290126
    scale: L
    test: momentum_linear
    contribution: 0.0671
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.003342, 0.06195, -0.03345] m'
    image_value: '[-0.003342, -0.06195, -0.03345] m'
    relative: 1.75783
    scaled: 0.290126
    scale: L
    test: momentum_linear
    contribution: 0.0671
  - source_link: FL_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.04765, 0] m'
    image_value: '[0, 0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: FR_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.04765, 0] m'
    image_value: '[0, -0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: RL_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.04765, 0] m'
    image_value: '[0, 0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: RR_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.04765, 0] m'
    image_value: '[0, -0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.006197, -0.08141, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 1.14321
    scaled: 0.381276
    scale: L
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.006197, -0.08141, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 1.14321
    scaled: 0.381276
    scale: L
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.006197, 0.07859, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 1.11613
    scaled: 0.368087
    scale: L
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.006197, 0.07859, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 1.11613
    scaled: 0.368087
    scale: L
  - source_link: camera_rearDown
    image_link: camera_rearDown
    quantity: CoM
    source_value: '[-0.0825, 0.0125, 0.04365] m'
    image_value: '[-0.0825, 0.0125, -0.04365] m'
    relative: 0.927056
    scaled: 0.204436
    scale: L
  - source_link: FL_hip
    image_link: FL_hip
    quantity: CoM
    source_value: '[0.1824, 0.008752, -0.000102] m'
    image_value: '[0.1824, -0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
  - source_link: FR_hip
    image_link: FR_hip
    quantity: CoM
    source_value: '[0.1824, -0.008752, -0.000102] m'
    image_value: '[0.1824, 0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
  - source_link: RL_hip
    image_link: RL_hip
    quantity: CoM
    source_value: '[-0.1824, 0.008752, -0.000102] m'
    image_value: '[-0.1824, -0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
  - source_link: RR_hip
    image_link: RR_hip
    quantity: CoM
    source_value: '[-0.1824, -0.008752, -0.000102] m'
    image_value: '[-0.1824, 0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (182% of its range), FR_hip_joint
    by 3.14 (182% of its range), RL_hip_joint by 3.14 (182% of its range) (+1 more); limit residual 1.82
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.679
    momentum_linear: 1.47
    momentum_angular: 1.19
    composite_inertia: 0.191
    gravity_torque: 0.0598
    com: 0.0619
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.003342, 0.06195, -0.03345] m'
    image_value: '[-0.003342, -0.06195, -0.03345] m'
    relative: 1.75783
    scaled: 0.290126
    scale: L
    test: momentum_linear
    contribution: 0.261
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.003342, 0.06195, -0.03345] m'
    image_value: '[-0.003342, -0.06195, -0.03345] m'
    relative: 1.75783
    scaled: 0.290126
    scale: L
    test: momentum_linear
    contribution: 0.261
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.006197, 0.08141, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 1.12344
    scaled: 0.374682
    scale: L
    test: momentum_linear
    contribution: 0.0585
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.006197, 0.08141, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 1.12344
    scaled: 0.374682
    scale: L
    test: momentum_linear
    contribution: 0.0585
  - source_link: FL_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.04765, 0] m'
    image_value: '[0, -0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: FR_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.04765, 0] m'
    image_value: '[0, 0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: RL_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.04765, 0] m'
    image_value: '[0, -0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: RR_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.04765, 0] m'
    image_value: '[0, 0.04765, 0] m'
    relative: 2.0
    scaled: 0.22317
    scale: L
  - source_link: imu_link
    image_link: imu_link
    quantity: CoM
    source_value: '[-0.01592, 0.06659, 0.00617] m'
    image_value: '[-0.01592, -0.06659, -0.00617] m'
    relative: 1.94563
    scaled: 0.313212
    scale: L
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.006197, -0.07859, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 1.13613
    scaled: 0.374682
    scale: L
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.006197, -0.07859, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 1.13613
    scaled: 0.374682
    scale: L
  - source_link: FL_hip
    image_link: FR_hip
    quantity: CoM
    source_value: '[0.1824, -0.008752, -0.000102] m'
    image_value: '[0.1824, 0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
  - source_link: FR_hip
    image_link: FL_hip
    quantity: CoM
    source_value: '[0.1824, 0.008752, -0.000102] m'
    image_value: '[0.1824, -0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
  - source_link: RL_hip
    image_link: RR_hip
    quantity: CoM
    source_value: '[-0.1824, -0.008752, -0.000102] m'
    image_value: '[-0.1824, 0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
  - source_link: RR_hip
    image_link: RL_hip
    quantity: CoM
    source_value: '[-0.1824, 0.008752, -0.000102] m'
    image_value: '[-0.1824, -0.008752, -0.000102] m'
    relative: 0.0958321
    scaled: 0.0409902
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (61% of its range), FR_thigh_joint
    by 3.14 (61% of its range), RL_thigh_joint by 3.14 (61% of its range) (+1 more); limit residual 0.606
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.00123
    momentum_angular: 0.082
    composite_inertia: 0.0241
    gravity_torque: 0.0415
    com: 0.0415
    parameters: 2.16
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.0223, 0.002, 0.0005] m'
    image_value: '[0.0223, 0.002, -0.0005] m'
    relative: 1.99201
    scaled: 0.104469
    scale: L
    test: momentum_angular
    contribution: 0.985
  - source_link: ultraSound_left
    image_link: camera_chin
    quantity: CoM
    source_value: '[0.0535, 0.0826, -0.00868] m'
    image_value: '[0.2522, 0.0125, -0.0436] m'
    relative: 2.16183
    scaled: 0.500146
    scale: L
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.58 (134% of its range), FR_calf_joint
    by 2.58 (134% of its range), RL_calf_joint by 2.58 (134% of its range) (+5 more); limit residual 1.34
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0612
    momentum_linear: 0.0992
    momentum_angular: 0.123
    composite_inertia: 0.0282
    gravity_torque: 0.0453
    com: 0.046
    parameters: 2.39
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.0223, 0.002, -0.0005] m'
    image_value: '[0.0223, 0.002, -0.0005] m'
    relative: 1.99151
    scaled: 0.104443
    scale: L
    test: momentum_angular
    contribution: 0.257
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006197, -0.07859, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 0.0880074
    scaled: 0.0290238
    scale: L
    test: momentum_angular
    contribution: 0.0959
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.003342, -0.06195, -0.03345] m'
    image_value: '[-0.003342, -0.06195, -0.03345] m'
    relative: 0.0948353
    scaled: 0.0156523
    scale: L
    test: momentum_angular
    contribution: 0.0871
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.003342, 0.06195, -0.03345] m'
    image_value: '[-0.003342, 0.06195, -0.03345] m'
    relative: 0.0948353
    scaled: 0.0156523
    scale: L
    test: momentum_angular
    contribution: 0.0745
  - source_link: ultraSound_left
    image_link: camera_face
    quantity: CoM
    source_value: '[0.0535, 0.0826, 0.00868] m'
    image_value: '[0.2785, 0.0125, 0.0167] m'
    relative: 2.38681
    scaled: 0.552196
    scale: L
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: RR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006197, -0.07859, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 0.0880074
    scaled: 0.0290238
    scale: L
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006197, 0.08141, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 0.0870244
    scaled: 0.0290238
    scale: L
  - source_link: RL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006197, 0.08141, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 0.0870244
    scaled: 0.0290238
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 2.58 (134% of its range), FR_calf_joint
    by 2.58 (134% of its range), RL_calf_joint by 2.58 (134% of its range) (+5 more); limit residual 1.34
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0617
    momentum_linear: 0.0993
    momentum_angular: 0.124
    composite_inertia: 0.0279
    gravity_torque: 0.0453
    com: 0.0462
    parameters: 2.39
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.0223, -0.002, -0.0005] m'
    image_value: '[0.0223, 0.002, -0.0005] m'
    relative: 1.9995
    scaled: 0.104862
    scale: L
    test: momentum_angular
    contribution: 0.263
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006197, 0.07859, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 0.0902504
    scaled: 0.0297635
    scale: L
    test: momentum_angular
    contribution: 0.0972
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[0.003342, 0.06195, -0.03345] m'
    image_value: '[-0.003342, 0.06195, -0.03345] m'
    relative: 0.0948353
    scaled: 0.0156523
    scale: L
    test: momentum_angular
    contribution: 0.0903
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[0.003342, -0.06195, -0.03345] m'
    image_value: '[-0.003342, -0.06195, -0.03345] m'
    relative: 0.0948353
    scaled: 0.0156523
    scale: L
    test: momentum_angular
    contribution: 0.0716
  - source_link: ultraSound_right
    image_link: camera_face
    quantity: CoM
    source_value: '[0.0535, 0.0826, 0.00868] m'
    image_value: '[0.2785, 0.0125, 0.0167] m'
    relative: 2.38681
    scaled: 0.552196
    scale: L
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.0002185 kg m^2
    image_value: ixz -0.0002185 kg m^2
    relative: 0.099704
    scaled: 0.142439
    scale: its largest entry
  - source_link: RR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006197, 0.07859, -0.1167] m'
    image_value: '[0.006197, 0.08141, -0.1167] m'
    relative: 0.0902504
    scaled: 0.0297635
    scale: L
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006197, -0.08141, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 0.0892424
    scaled: 0.0297635
    scale: L
  - source_link: RL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006197, -0.08141, -0.1167] m'
    image_value: '[0.006197, -0.07859, -0.1167] m'
    relative: 0.0892424
    scaled: 0.0297635
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (61% of its range), FR_thigh_joint
    by 3.14 (61% of its range), RL_thigh_joint by 3.14 (61% of its range) (+1 more); limit residual 0.606
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.00659
    momentum_linear: 0.0041
    momentum_angular: 0.0823
    composite_inertia: 0.0241
    gravity_torque: 0.0417
    com: 0.0417
    parameters: 2.16
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.0223, -0.002, 0.0005] m'
    image_value: '[0.0223, 0.002, -0.0005] m'
    relative: 2.0
    scaled: 0.104888
    scale: L
    test: momentum_angular
    contribution: 0.924
  - source_link: ultraSound_right
    image_link: camera_chin
    quantity: CoM
    source_value: '[0.0535, 0.0826, -0.00868] m'
    image_value: '[0.2522, 0.0125, -0.0436] m'
    relative: 2.16183
    scaled: 0.500146
    scale: L
artifacts:
  representations: {file: go1.symmetry.npz, sha256: e95ad1cdc4a07001fe729047e636c79aae354537eb7b26cc50c686ec9c068d2c}
