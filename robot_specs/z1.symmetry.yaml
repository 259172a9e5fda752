schema_version: 1
generator: morphoid 0.1.0
document_sha256: 9fa0dfb71d2e06d406792b4bdac520db5c99e475a38bbfa4768f1f7942c51e50
robot:
  name: z1
  source: example-robot-data:z1_description/urdf/z1.urdf
  sha256: 0bfc0429ed53210f3867be3d8b4402c3e13b69934392223782535c99d31a76b0
  base: fixed
  length_scale: 0.364982533829
  mass: 5.22096983
joints:
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
- {name: joint3, type: revolute, nq: 1, nv: 1}
- {name: joint4, type: revolute, nq: 1, nv: 1}
- {name: joint5, type: revolute, nq: 1, nv: 1}
- {name: joint6, type: revolute, nq: 1, nv: 1}
- {name: jointGripper, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 7
  instances: [joint1]
body_classes:
- links: [world]
  mass: 0.47247481
  principal_moments: [0.000378658, 0.000415207, 0.000531375]
- links: [link01]
  mass: 0.67332551
  principal_moments: [0.000719308, 0.000839362, 0.00128328]
- links: [link02]
  mass: 1.19132258
  principal_moments: [0.00100468, 0.0243113, 0.0246612]
- links: [link03]
  mass: 0.83940874
  principal_moments: [0.000558432, 0.00938711, 0.00954365]
- links: [link04]
  mass: 0.56404563
  principal_moments: [0.000302655, 0.00094053, 0.000981656]
- links: [link05]
  mass: 0.38938492
  principal_moments: [0.000167332, 0.000547317, 0.000558961]
- links: [link06]
  mass: 0.81479462
  principal_moments: [0.000563744, 0.00185041, 0.00186845]
- links: [gripperMover]
  mass: 0.27621302
  principal_moments: [0.000172378, 0.000270888, 0.000359044]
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
      perm: [0, 1, 2, 3, 4, 5, 6]
      sign: [1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link01: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link02: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link03: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link04: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link05: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link06: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripperMover: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6]
      sign: [-1, 1, 1, 1, -1, -1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0452
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 0.00243
      com: 0.00147
      parameters: 0.655
    diagnosis:
    - source_link: gripperMover
      image_link: gripperMover
      quantity: CoM
      source_value: '[0.01321, -0.004767, 0.003805] m'
      image_value: '[0.01321, 0.004767, 0.003805] m'
      relative: 0.655408
      scaled: 0.0261222
      scale: L
      test: mass_matrix_js
      contribution: 0.201
    - source_link: link04
      image_link: link04
      quantity: CoM
      source_value: '[0.04367, -0.003647, -0.001702] m'
      image_value: '[0.04367, 0.003647, -0.001702] m'
      relative: 0.16635
      scaled: 0.0199866
      scale: L
    - source_link: link03
      image_link: link03
      quantity: CoM
      source_value: '[0.1061, 0.005418, 0.03476] m'
      image_value: '[0.1061, -0.005418, 0.03476] m'
      relative: 0.0969484
      scaled: 0.0296899
      scale: L
    link_residuals:
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link01: [0.0, 0.0, 0.00617053, 0.0, 0.0, 0.0, 0.0, 7.08493e-05, 0.0, 0.000590411, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      link02: [0.0, 0.0, 0.0435769, 0.0, 0.0, 0.0, 0.0, 0.0359991, 0.0, 0.000121232, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      link03: [0.0, 0.0, 0.0969484, 0.0, 0.0, 0.0, 0.0, 0.0129406, 0.0, 0.00198833, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      link04: [0.0, 0.0, 0.16635, 0.0, 0.0, 0.0, 0.0, 0.116745, 0.0, 0.00855841, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      link05: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00100001, 0.0, 0.000325002, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      link06: [0.0, 0.0, 0.0048448, 0.0, 0.0, 0.0, 0.0, 0.00879877, 0.0, 0.00403779, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      gripperMover: [0.0, 0.0, 0.655408, 0.0, 0.0, 0.0, 0.0, 0.0698817, 0.0, 0.0108788, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0452
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: gripperMover CoM (s_xz)
continuous_symmetry:
  group: SO(2)
  joint: joint1
  axis: [0.0, 0.0, 1.0]
  keeps_gravity: true
  keeps_limits: false
  members: []
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (60% of its range); limit residual
    0.6 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.0
    parameters: 0.0
  diagnosis: []
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (60% of its range); limit residual
    0.6 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0452
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.00243
    com: 0.00147
    parameters: 0.655
  diagnosis:
  - source_link: gripperMover
    image_link: gripperMover
    quantity: CoM
    source_value: '[0.01321, -0.004767, 0.003805] m'
    image_value: '[0.01321, 0.004767, 0.003805] m'
    relative: 0.655408
    scaled: 0.0261222
    scale: L
    test: mass_matrix_js
    contribution: 0.201
  - source_link: link04
    image_link: link04
    quantity: CoM
    source_value: '[0.04367, -0.003647, -0.001702] m'
    image_value: '[0.04367, 0.003647, -0.001702] m'
    relative: 0.16635
    scaled: 0.0199866
    scale: L
  - source_link: link03
    image_link: link03
    quantity: CoM
    source_value: '[0.1061, 0.005418, 0.03476] m'
    image_value: '[0.1061, -0.005418, 0.03476] m'
    relative: 0.0969484
    scaled: 0.0296899
    scale: L
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: z1.symmetry.npz, sha256: b2aef4b720fa6205e248f953f7a34076fecead655f3c228442a43bbd8a12718e}
