schema_version: 1
generator: morphoid 0.1.0
robot:
  name: laikago
  source: example-robot-data:laikago_description/urdf/laikago.urdf
  sha256: e3744eecf629d996ed5bab109f84f7ceee7df59fb89b711716e99598eb7d6bca
  base: floating
  length_scale: 0.47261290926725413
  mass: 25.432999999999996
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
- links: [trunk]
  mass: 13.733
  principal_moments: [0.07332805212045246, 0.2506837455630218, 0.2544911403165258]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 1.096
  principal_moments: [0.0008009257272198829, 0.0008856455064008211, 0.0009834907663792956]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 1.528
  principal_moments: [0.00177388536837054, 0.009280960558823227, 0.009923907072806238]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.301
  principal_moments: [5.1843068848884254e-05, 0.0069690397521564055, 0.006983847753661952]
group:
  label: C2xC2
  order: 4
  point_group: C2v
  generators: [s_xz, s_yz]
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
      trunk: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      com: 0.000308
      inertia: 0.00242
      mass_matrix_js: 0.00123
      mass_matrix: 8.71e-05
      potential: 0.000147
      parameters: 0.00592
    diagnosis: []
    link_residuals:
      trunk: [0.0, 0.0, 0.00324515, 0.0, 0.0, 0.0, 0.0, 0.00166386, 0.0, 0.000413534, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0059199, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.00590986, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0059199, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.00590986, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.0, 0.001174, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5]
      sign: [1, -1, -1, 1, -1, -1, 1, -1, -1, 1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: false
    limit_mismatch: 1.3387096774204157
    residuals:
      com: 0.00735
      inertia: 0.0151
      mass_matrix_js: 0.0199
      mass_matrix: 0.00308
      potential: 0.00543
      parameters: 0.181
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[-0.002284, -4.1e-05, 0.02516] m'
      image_value: '[0.002284, -4.1e-05, 0.02516] m'
      relative: 0.18077865619027364
    - source_link: FL_thigh
      image_link: RL_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: FR_thigh
      image_link: RR_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: RL_thigh
      image_link: FL_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: RR_thigh
      image_link: FR_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: FL_calf
      image_link: RL_calf
      quantity: CoM
      source_value: '[0.002196, 0.03662, -0.1234] m'
      image_value: '[-0.002196, 0.03662, -0.1234] m'
      relative: 0.03412102527912229
    - source_link: RL_calf
      image_link: FL_calf
      quantity: CoM
      source_value: '[0.002196, 0.03662, -0.1234] m'
      image_value: '[-0.002196, 0.03662, -0.1234] m'
      relative: 0.03412102527912229
    - source_link: FR_calf
      image_link: RR_calf
      quantity: CoM
      source_value: '[0.002196, -0.03738, -0.1234] m'
      image_value: '[-0.002196, -0.03738, -0.1234] m'
      relative: 0.034063110229269784
    - source_link: RR_calf
      image_link: FR_calf
      quantity: CoM
      source_value: '[0.002196, -0.03738, -0.1234] m'
      image_value: '[-0.002196, -0.03738, -0.1234] m'
      relative: 0.034063110229269784
    link_residuals:
      trunk: [0.0, 0.180779, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00166386, 0.0105203, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_calf: [0.0, 0.034121, 0.0, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.000682051, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FR_calf: [0.0, 0.0340631, 0.0, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.000682051, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RL_calf: [0.0, 0.034121, 0.0, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.000682051, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RR_calf: [0.0, 0.0340631, 0.0, 0.0, 0.0, 0.0, 0.0, 5.41528e-05, 0.000682051, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [9, 10, 11, 6, 7, 8, 3, 4, 5, 0, 1, 2]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: false
    limit_mismatch: 1.3387096774204157
    residuals:
      com: 0.00736
      inertia: 0.0149
      mass_matrix_js: 0.0198
      mass_matrix: 0.00308
      potential: 0.00544
      parameters: 0.181
    diagnosis:
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[-0.002284, 4.1e-05, 0.02516] m'
      image_value: '[0.002284, -4.1e-05, 0.02516] m'
      relative: 0.18080778063742234
    - source_link: FL_thigh
      image_link: RR_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: FR_thigh
      image_link: RL_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: RL_thigh
      image_link: FR_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: RR_thigh
      image_link: FL_thigh
      quantity: rotational inertia
      source_value: ixz -0.0002504 kg m^2
      image_value: ixz 0.0002504 kg m^2
      relative: 0.051735870374965465
    - source_link: FL_calf
      image_link: RR_calf
      quantity: CoM
      source_value: '[0.002196, -0.03662, -0.1234] m'
      image_value: '[-0.002196, -0.03738, -0.1234] m'
      relative: 0.034630761430715494
    - source_link: RL_calf
      image_link: FR_calf
      quantity: CoM
      source_value: '[0.002196, -0.03662, -0.1234] m'
      image_value: '[-0.002196, -0.03738, -0.1234] m'
      relative: 0.034630761430715494
    - source_link: FR_calf
      image_link: RL_calf
      quantity: CoM
      source_value: '[0.002196, 0.03738, -0.1234] m'
      image_value: '[-0.002196, 0.03662, -0.1234] m'
      relative: 0.03457198118427557
    - source_link: RR_calf
      image_link: FL_calf
      quantity: CoM
      source_value: '[0.002196, 0.03738, -0.1234] m'
      image_value: '[-0.002196, 0.03662, -0.1234] m'
      relative: 0.03457198118427557
    link_residuals:
      trunk: [0.0, 0.180779, 0.00324515, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0105203, 0.000413534, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FL_calf: [0.0, 0.034121, 0.0059199, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000682051, 0.001174, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FR_calf: [0.0, 0.0340631, 0.00590986, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000682051, 0.001174, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RL_calf: [0.0, 0.034121, 0.0059199, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000682051, 0.001174, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0147453, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00151619, 0.0365514, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RR_calf: [0.0, 0.0340631, 0.00590986, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000682051, 0.001174, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.0783 > tol 0.02
  residuals:
    com: 0.0783
    inertia: 0.0149
    mass_matrix_js: 0.0199
    mass_matrix: 0.0319
    potential: 0.0579
    parameters: 1.99
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.002284, -4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 1.9918103691016797
  - source_link: FL_hip
    image_link: FL_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: FR_hip
    image_link: FR_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RL_hip
    image_link: RL_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RR_hip
    image_link: RR_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: FL_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: FR_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: RL_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: RR_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: FL_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.002196, 0.03662, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.03412102527912207
  - source_link: RL_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.002196, 0.03662, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.03412102527912207
  - source_link: FR_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.002196, -0.03738, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.03406311022926957
  - source_link: RR_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.002196, -0.03738, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.03406311022926957
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.0783 > tol 0.02
  residuals:
    com: 0.0783
    inertia: 0.0151
    mass_matrix_js: 0.0198
    mass_matrix: 0.032
    potential: 0.0579
    parameters: 1.99
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.002284, 4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 1.9918130126761493
  - source_link: FL_hip
    image_link: FR_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: FR_hip
    image_link: FL_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RL_hip
    image_link: RR_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RR_hip
    image_link: RL_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: FL_thigh
    image_link: FR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: FR_thigh
    image_link: FL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: RL_thigh
    image_link: RR_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: RR_thigh
    image_link: RL_thigh
    quantity: rotational inertia
    source_value: ixz -0.0002504 kg m^2
    image_value: ixz 0.0002504 kg m^2
    relative: 0.05173587037496557
  - source_link: FL_calf
    image_link: FR_calf
    quantity: CoM
    source_value: '[0.002196, -0.03662, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.034630761430715286
  - source_link: RL_calf
    image_link: RR_calf
    quantity: CoM
    source_value: '[0.002196, -0.03662, -0.1234] m'
    image_value: '[-0.002196, -0.03738, -0.1234] m'
    relative: 0.034630761430715286
  - source_link: FR_calf
    image_link: FL_calf
    quantity: CoM
    source_value: '[0.002196, 0.03738, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.03457198118427536
  - source_link: RR_calf
    image_link: RL_calf
    quantity: CoM
    source_value: '[0.002196, 0.03738, -0.1234] m'
    image_value: '[-0.002196, 0.03662, -0.1234] m'
    relative: 0.03457198118427536
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.0786 > tol 0.02
  residuals:
    com: 0.0786
    inertia: 0.00242
    mass_matrix_js: 0.0
    mass_matrix: 0.0318
    potential: 0.058
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.002284, -4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 1.999997367247
  - source_link: FL_hip
    image_link: RL_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: FR_hip
    image_link: RR_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RL_hip
    image_link: FL_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RR_hip
    image_link: FR_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.0786 > tol 0.02
  residuals:
    com: 0.0786
    inertia: 0.000286
    mass_matrix_js: 0.00123
    mass_matrix: 0.0318
    potential: 0.058
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.002284, 4.1e-05, -0.02516] m'
    image_value: '[0.002284, -4.1e-05, 0.02516] m'
    relative: 2.0
  - source_link: FL_hip
    image_link: RR_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: FR_hip
    image_link: RL_hip
    quantity: rotational inertia
    source_value: ixz -3.672e-05 kg m^2
    image_value: ixz 3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RL_hip
    image_link: FR_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
  - source_link: RR_hip
    image_link: FL_hip
    quantity: rotational inertia
    source_value: ixz 3.672e-05 kg m^2
    image_value: ixz -3.672e-05 kg m^2
    relative: 0.0673341987804757
artifacts:
  representations: {file: laikago.symmetry.npz, sha256: 154c811a2399bc45e88342ba1c758a48e7ce8d8588d88a6d9899846066eea2ce}
