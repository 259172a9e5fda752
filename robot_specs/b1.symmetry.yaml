schema_version: 1
generator: morphoid 0.1.0
robot:
  name: b1
  source: example-robot-data:b1_description/urdf/b1.urdf
  sha256: 7bb88a0762cb8215dabd2fb67705bc52fc790f1745b1cc661d5cca20ba6b3738
  base: floating
  length_scale: 0.6906128684773898
  mass: 55.689001000000005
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
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: ['link "base": principal moments -1.99283e-22, 8.51804e-23, 3e-06 kg m^2 violate the triangle
      inequality I1 + I2 >= I3 (-1.14103e-22 < 3e-06), which every rigid body satisfies; the body is negligible
      (1e-06 kg is under 0.01% of the robot''s 55.7 kg; errors start at 5%), so morphoid keeps it as written;
      recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [FL_hip_joint, FR_hip_joint, RL_hip_joint, RR_hip_joint]
body_classes:
- links: [base]
  mass: 25.79700100000001
  principal_moments: [0.18770823300386755, 0.7877013296146023, 0.8206131546236569]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 2.366
  principal_moments: [0.004536195023704268, 0.006643322768708157, 0.009806963589186403]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 4.2
  principal_moments: [0.008148019010447798, 0.0459333743376726, 0.04871770683880419]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.907
  principal_moments: [0.0004061306678647752, 0.01606951554170395, 0.016216356282631714]
group:
  label: C2xC2
  order: 4
  point_group: C2h
  generators: [s_xz, r180_y]
  cayley: [[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]]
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
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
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
    residuals:
      com: 0.00428
      inertia: 0.00345
      mass_matrix_js: 6.71e-06
      mass_matrix: 0.00232
      potential: 0.0029
      parameters: 0.461
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0.008987, -0.002243, 0.003013] m'
      image_value: '[0.008987, 0.002243, 0.003013] m'
      relative: 0.46055604718392784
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
  - name: r180_y
    description: rotation by 180 deg about y
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1]
      offset: [0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0,
        0.0, 3.141592653589793, 0.0]
    status: approximate
    preserves_gravity: false
    feasible_limits: false
    limit_mismatch: 0.6981317007977318
    residuals:
      com: 0.0181
      inertia: 0.00345
      mass_matrix_js: 0.0
      mass_matrix: 0.00982
      potential: 0.0123
      parameters: 1.95
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[-0.008987, 0.002243, -0.003013] m'
      image_value: '[0.008987, 0.002243, 0.003013] m'
      relative: 1.946249759769366
    link_residuals:
      base: [0.0, 1.8453, 0.0, 0.61866, 0.0, 0.0, 0.0, 0.0024955, 0.0, 0.0017348, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
  - name: i
    description: inversion through the base origin
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    joint_space:
      perm: [9, 10, 11, 6, 7, 8, 3, 4, 5, 0, 1, 2]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0, 0.0, 3.141592653589793, 0.0,
        0.0, 3.141592653589793, 0.0]
    status: approximate
    preserves_gravity: false
    feasible_limits: false
    limit_mismatch: 0.6981317007977318
    residuals:
      com: 0.0186
      inertia: 1.04e-05
      mass_matrix_js: 6.71e-06
      mass_matrix: 0.0101
      potential: 0.0126
      parameters: 2.0
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[-0.008987, -0.002243, -0.003013] m'
      image_value: '[0.008987, 0.002243, 0.003013] m'
      relative: 2.0
    link_residuals:
      base: [0.0, 1.8453, 0.460556, 0.61866, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.000670051, 0.0, 0.0, 0.0, 0.0, 0.000765453, 0.000317144, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: inertia residual 0.0686 > tol 0.02
  residuals:
    com: 0.00683
    inertia: 0.0686
    mass_matrix_js: 0.0418
    mass_matrix: 0.00403
    potential: 0.00435
    parameters: 0.619
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.008987, 0.002243, -0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 0.618660441446801
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855288
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855288
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855288
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855288
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: inertia residual 0.0687 > tol 0.02
  residuals:
    com: 0.00806
    inertia: 0.0687
    mass_matrix_js: 0.0418
    mass_matrix: 0.00469
    potential: 0.00539
    parameters: 0.771
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.008987, -0.002243, -0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 0.7712668892211275
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: FR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: RR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371945
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855288
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855288
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855288
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855288
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: inertia residual 0.0687 > tol 0.02
  residuals:
    com: 0.0176
    inertia: 0.0687
    mass_matrix_js: 0.0418
    mass_matrix: 0.00999
    potential: 0.0119
    parameters: 1.85
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.008987, 0.002243, 0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 1.8453041444681049
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: RL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: RR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855265
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855265
  - source_link: RL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855265
  - source_link: RR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855265
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: inertia residual 0.0686 > tol 0.02
  residuals:
    com: 0.0181
    inertia: 0.0686
    mass_matrix_js: 0.0418
    mass_matrix: 0.0103
    potential: 0.0125
    parameters: 1.9
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.008987, -0.002243, 0.003013] m'
    image_value: '[0.008987, 0.002243, 0.003013] m'
    relative: 1.9019093717075086
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: RL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: RR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz 0.002344 kg m^2
    image_value: ixz -0.002344 kg m^2
    relative: 0.10179614091371955
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855265
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855265
  - source_link: RL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.005237, -0.1267, -0.2028] m'
    image_value: '[0.005237, -0.1267, -0.2028] m'
    relative: 0.04378524680855265
  - source_link: RR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.005237, 0.1267, -0.2028] m'
    image_value: '[0.005237, 0.1267, -0.2028] m'
    relative: 0.04378524680855265
artifacts:
  representations: {file: b1.symmetry.npz, sha256: 27dc2ff573de0e74cbaf463e4eac0a90072b472af52d04fedff89801631c8b32}
