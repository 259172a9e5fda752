schema_version: 1
generator: morphoid 0.1.0
robot:
  name: a1
  source: example-robot-data:a1_description/urdf/a1.urdf
  sha256: 48ddf0c904a271358e6f0e6b74c25bf3c704575888182b24c367761c92f46d43
  base: floating
  length_scale: 0.4020262450937702
  mass: 13.741000000000001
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
  warnings: []
branches:
- label: b1
  dof: 3
  instances: [FL_hip_joint, FR_hip_joint, RL_hip_joint, RR_hip_joint]
body_classes:
- links: [base]
  mass: 6.001
  principal_moments: [0.015953130561191575, 0.037899865731704924, 0.04575443782141782]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 0.696
  principal_moments: [0.0004689829704920984, 0.0005529296825763602, 0.0008077523469315413]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.013
  principal_moments: [0.0013394365468567648, 0.005139360461926249, 0.005557394991216984]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.226
  principal_moments: [3.5483408034502235e-05, 0.003393933981431161, 0.003403441389465664]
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
      com: 0.0135
      inertia: 0.0021
      mass_matrix_js: 0.0
      mass_matrix: 0.00413
      potential: 0.00884
      parameters: 1.99
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0, -0.0041, -0.0005] m'
      image_value: '[0, 0.0041, -0.0005] m'
      relative: 1.985291755101052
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
    limit_mismatch: 0.6000000000000001
    residuals:
      com: 0.00164
      inertia: 0.0021
      mass_matrix_js: 0.0
      mass_matrix: 0.000493
      potential: 0.00105
      parameters: 0.242
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0, 0.0041, 0.0005] m'
      image_value: '[0, 0.0041, -0.0005] m'
      relative: 0.2421087506220795
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.242109, 0.0, 0.0, 0.0, 0.00119305, 0.0, 0.000896418, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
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
    limit_mismatch: 0.6000000000000001
    residuals:
      com: 0.0136
      inertia: 2.66e-05
      mass_matrix_js: 0.0
      mass_matrix: 0.00417
      potential: 0.00883
      parameters: 2.0
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0, -0.0041, 0.0005] m'
      image_value: '[0, 0.0041, -0.0005] m'
      relative: 2.0
    link_residuals:
      base: [0.0, 0.0, 1.98529, 0.242109, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.000349907, 0.0, 0.0, 0.0, 0.0, 0.00063017, 0.000858653, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0545 > tol 0.02
  residuals:
    com: 0.0107
    inertia: 0.0158
    mass_matrix_js: 0.0545
    mass_matrix: 0.00281
    potential: 0.00499
    parameters: 0.242
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, 0.0041, 0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 0.2421087506220795
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943774865712185
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943774865712185
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943774865712185
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943774865712185
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0545 > tol 0.02
  residuals:
    com: 0.0172
    inertia: 0.0158
    mass_matrix_js: 0.0545
    mass_matrix: 0.00536
    potential: 0.0106
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, -0.0041, 0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 2.0
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: FR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: RR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.12653693835170057
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943774865712185
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943774865712185
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.0943774865712185
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.0943774865712185
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0545 > tol 0.02
  residuals:
    com: 0.0106
    inertia: 0.0158
    mass_matrix_js: 0.0545
    mass_matrix: 0.00272
    potential: 0.00477
    parameters: 0.127
  diagnosis:
  - source_link: FL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: FR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: RL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: RR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: FL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.09437748657121829
  - source_link: FR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.09437748657121829
  - source_link: RL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.09437748657121829
  - source_link: RR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.09437748657121829
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0545 > tol 0.02
  residuals:
    com: 0.0172
    inertia: 0.0158
    mass_matrix_js: 0.0545
    mass_matrix: 0.00543
    potential: 0.011
    parameters: 1.99
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0, -0.0041, -0.0005] m'
    image_value: '[0, 0.0041, -0.0005] m'
    relative: 1.985291755101052
  - source_link: FL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: FR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: RL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: RR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0003439 kg m^2
    image_value: ixz 0.0003439 kg m^2
    relative: 0.1265369383517005
  - source_link: FL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.09437748657121829
  - source_link: FR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.09437748657121829
  - source_link: RL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[-0.006435, -0.0838, -0.1074] m'
    image_value: '[0.006435, -0.0838, -0.1074] m'
    relative: 0.09437748657121829
  - source_link: RR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[-0.006435, 0.0838, -0.1074] m'
    image_value: '[0.006435, 0.0838, -0.1074] m'
    relative: 0.09437748657121829
artifacts:
  representations: {file: a1.symmetry.npz, sha256: 27dc2ff573de0e74cbaf463e4eac0a90072b472af52d04fedff89801631c8b32}
