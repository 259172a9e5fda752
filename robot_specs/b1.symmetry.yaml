schema_version: 1
generator: morphoid 0.1.0
document_sha256: 8d806486f84386c8c90a73f72a6a754e7b245fbdda85860203b7540250199a77
robot:
  name: b1
  source: example-robot-data:b1_description/urdf/b1.urdf
  sha256: 7bb88a0762cb8215dabd2fb67705bc52fc790f1745b1cc661d5cca20ba6b3738
  base: floating
  length_scale: 0.690612868477
  mass: 55.689001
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
      negligible (1e-06 kg is under 0.01% of the robot''s 55.7 kg; errors start at 5%), so morphoid keeps
      it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [FL_hip_joint, FR_hip_joint, RL_hip_joint, RR_hip_joint]
body_classes:
- links: [base]
  mass: 25.797001
  principal_moments: [0.187708, 0.787701, 0.820613]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 2.366
  principal_moments: [0.0045362, 0.00664332, 0.00980696]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 4.2
  principal_moments: [0.00814802, 0.0459334, 0.0487177]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.907
  principal_moments: [0.000406131, 0.0160695, 0.0162164]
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
      mass_matrix_js: 8.67e-06
      momentum_linear: 0.0
      momentum_angular: 0.00619
      composite_inertia: 0.00149
      gravity_torque: 0.00292
      com: 0.00292
      parameters: 0.461
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0.008987, -0.002243, 0.003013] m'
      image_value: '[0.008987, 0.002243, 0.003013] m'
      relative: 0.460556
      scaled: 0.00649568
      scale: L
      test: momentum_angular
      contribution: 0.999
    link_residuals:
      base: [0.0, 0.0, 0.460556, 0.0, 0.0, 0.0, 0.0, 0.0024955, 0.0, 0.0017348, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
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
- tol: 0.00619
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
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (209% of its range), FR_hip_joint
    by 3.14 (209% of its range), RL_hip_joint by 3.14 (209% of its range) (+1 more); limit residual 2.09
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.684
    momentum_linear: 1.42
    momentum_angular: 1.3
    composite_inertia: 0.196
    gravity_torque: 0.0563
    com: 0.0552
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: CoM
    source_value: '[-0.000235, -0.09805, -0.05417] m'
    image_value: '[-0.000235, 0.09805, -0.05417] m'
    relative: 1.75059
    scaled: 0.283939
    scale: L
    test: momentum_linear
    contribution: 0.0689
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.000235, 0.09805, -0.05417] m'
    image_value: '[-0.000235, -0.09805, -0.05417] m'
    relative: 1.75059
    scaled: 0.283939
    scale: L
    test: momentum_linear
    contribution: 0.0689
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: CoM
    source_value: '[-0.000235, -0.09805, -0.05417] m'
    image_value: '[-0.000235, 0.09805, -0.05417] m'
    relative: 1.75059
    scaled: 0.283939
    scale: L
    test: momentum_linear
    contribution: 0.0689
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.000235, 0.09805, -0.05417] m'
    image_value: '[-0.000235, -0.09805, -0.05417] m'
    relative: 1.75059
    scaled: 0.283939
    scale: L
    test: momentum_linear
    contribution: 0.0689
  - source_link: FL_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.07485, 0] m'
    image_value: '[0, 0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: FR_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.07485, 0] m'
    image_value: '[0, -0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: RL_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.07485, 0] m'
    image_value: '[0, 0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: RR_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.07485, 0] m'
    image_value: '[0, -0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1268, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.005237, 0.1268, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1268, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.005237, 0.1268, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.008987, 0.002243, -0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 0.61866
    scaled: 0.00872558
    scale: L
  - source_link: FL_hip
    image_link: FL_hip
    quantity: rotational inertia
    source_value: ixy 0.0002881 kg m^2
    image_value: ixy -0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
  - source_link: FR_hip
    image_link: FR_hip
    quantity: rotational inertia
    source_value: ixy -0.0002881 kg m^2
    image_value: ixy 0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
  - source_link: RL_hip
    image_link: RL_hip
    quantity: rotational inertia
    source_value: ixy -0.0002881 kg m^2
    image_value: ixy 0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
  - source_link: RR_hip
    image_link: RR_hip
    quantity: rotational inertia
    source_value: ixy 0.0002881 kg m^2
    image_value: ixy -0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_hip_joint by 3.14 (209% of its range), FR_hip_joint
    by 3.14 (209% of its range), RL_hip_joint by 3.14 (209% of its range) (+1 more); limit residual 2.09
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.684
    momentum_linear: 1.42
    momentum_angular: 1.3
    composite_inertia: 0.196
    gravity_torque: 0.0573
    com: 0.0555
    parameters: 2.0
  diagnosis:
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: CoM
    source_value: '[-0.000235, 0.09805, -0.05417] m'
    image_value: '[-0.000235, -0.09805, -0.05417] m'
    relative: 1.75059
    scaled: 0.283939
    scale: L
    test: momentum_linear
    contribution: 0.234
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: CoM
    source_value: '[-0.000235, 0.09805, -0.05417] m'
    image_value: '[-0.000235, -0.09805, -0.05417] m'
    relative: 1.75059
    scaled: 0.283939
    scale: L
    test: momentum_linear
    contribution: 0.234
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.005237, 0.1268, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
    test: momentum_linear
    contribution: 0.0597
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.005237, 0.1268, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
    test: momentum_linear
    contribution: 0.0597
  - source_link: FL_calf_rotor
    image_link: FR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.07485, 0] m'
    image_value: '[0, -0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: FR_calf_rotor
    image_link: FL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.07485, 0] m'
    image_value: '[0, 0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: RL_calf_rotor
    image_link: RR_calf_rotor
    quantity: CoM
    source_value: '[0, 0.07485, 0] m'
    image_value: '[0, -0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: RR_calf_rotor
    image_link: RL_calf_rotor
    quantity: CoM
    source_value: '[0, -0.07485, 0] m'
    image_value: '[0, 0.07485, 0] m'
    relative: 2.0
    scaled: 0.216764
    scale: L
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1268, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1268, -0.2028] m'
    relative: 1.05973
    scaled: 0.367065
    scale: L
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.008987, -0.002243, -0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 0.771267
    scaled: 0.0108779
    scale: L
  - source_link: FL_hip
    image_link: FR_hip
    quantity: rotational inertia
    source_value: ixy -0.0002881 kg m^2
    image_value: ixy 0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
  - source_link: FR_hip
    image_link: FL_hip
    quantity: rotational inertia
    source_value: ixy 0.0002881 kg m^2
    image_value: ixy -0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
  - source_link: RL_hip
    image_link: RR_hip
    quantity: rotational inertia
    source_value: ixy 0.0002881 kg m^2
    image_value: ixy -0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
  - source_link: RR_hip
    image_link: RL_hip
    quantity: rotational inertia
    source_value: ixy -0.0002881 kg m^2
    image_value: ixy 0.0002881 kg m^2
    relative: 0.0713446
    scaled: 0.0928524
    scale: its largest entry
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (70% of its range), FR_thigh_joint
    by 3.14 (70% of its range), RL_thigh_joint by 3.14 (70% of its range) (+1 more); limit residual 0.698
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0006
    momentum_angular: 0.0253
    composite_inertia: 0.00735
    gravity_torque: 0.0123
    com: 0.0123
    parameters: 1.95
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.008987, 0.002243, -0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 1.94625
    scaled: 0.0274499
    scale: L
    test: momentum_angular
    contribution: 0.974
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 3.08 (154% of its range), FR_calf_joint
    by 3.08 (154% of its range), RL_calf_joint by 3.08 (154% of its range) (+5 more); limit residual 1.54
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.039
    momentum_linear: 0.0197
    momentum_angular: 0.044
    composite_inertia: 0.0199
    gravity_torque: 0.0124
    com: 0.0125
    parameters: 1.85
  diagnosis:
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.0437852
    scaled: 0.0151662
    scale: L
    test: momentum_angular
    contribution: 0.19
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.008987, 0.002243, 0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 1.8453
    scaled: 0.0260262
    scale: L
    test: momentum_angular
    contribution: 0.189
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.0437852
    scaled: 0.0151662
    scale: L
    test: momentum_angular
    contribution: 0.119
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0983
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_calf_joint by 3.08 (154% of its range), FR_calf_joint
    by 3.08 (154% of its range), RL_calf_joint by 3.08 (154% of its range) (+5 more); limit residual 1.54
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.039
    momentum_linear: 0.0197
    momentum_angular: 0.044
    composite_inertia: 0.0201
    gravity_torque: 0.0128
    com: 0.0129
    parameters: 1.9
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.008987, -0.002243, 0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 1.90191
    scaled: 0.0268245
    scale: L
    test: momentum_angular
    contribution: 0.2
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.0437852
    scaled: 0.0151662
    scale: L
    test: momentum_angular
    contribution: 0.173
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.0437852
    scaled: 0.0151662
    scale: L
    test: momentum_angular
    contribution: 0.121
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
    test: momentum_angular
    contribution: 0.0888
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
  - source_link: RL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
  - source_link: RR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.101796
    scaled: 0.144265
    scale: its largest entry
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: FL_thigh_joint by 3.14 (70% of its range), FR_thigh_joint
    by 3.14 (70% of its range), RL_thigh_joint by 3.14 (70% of its range) (+1 more); limit residual 0.698
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 8.67e-06
    momentum_linear: 0.0006
    momentum_angular: 0.026
    composite_inertia: 0.00744
    gravity_torque: 0.0127
    com: 0.0127
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.008987, -0.002243, -0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 2.0
    scaled: 0.028208
    scale: L
    test: momentum_angular
    contribution: 0.974
artifacts:
  representations: {file: b1.symmetry.npz, sha256: e95ad1cdc4a07001fe729047e636c79aae354537eb7b26cc50c686ec9c068d2c}
