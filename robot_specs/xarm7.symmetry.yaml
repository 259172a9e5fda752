schema_version: 1
generator: morphoid 0.1.0
document_sha256: 1472a8f3e551eccc03b8e9f01774cc32beee73a40bcd3223b971a8231adef233
robot:
  name: xarm7
  source: example-robot-data:xarm_description/urdf/xarm7.urdf
  sha256: fa967d080d05b53e2171499fc0a77dc7d51bf5d2992c0334eb0e886faa5a04a1
  base: fixed
  length_scale: 0.562455553799
  mass: 11.31706
joints:
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
- {name: joint3, type: revolute, nq: 1, nv: 1}
- {name: joint4, type: revolute, nq: 1, nv: 1}
- {name: joint5, type: revolute, nq: 1, nv: 1}
- {name: joint6, type: revolute, nq: 1, nv: 1}
- {name: joint7, type: revolute, nq: 1, nv: 1}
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
  mass: 0.88556
  principal_moments: [0.00167725, 0.00335282, 0.00382023]
- links: [link1]
  mass: 2.382
  principal_moments: [0.00293865, 0.00533384, 0.00569127]
- links: [link2]
  mass: 1.869
  principal_moments: [0.00201315, 0.00937717, 0.00959898]
- links: [link3]
  mass: 1.6383
  principal_moments: [0.00195868, 0.00294089, 0.00351721]
- links: [link4]
  mass: 1.7269
  principal_moments: [0.00186763, 0.00647948, 0.00657137]
- links: [link5]
  mass: 1.3203
  principal_moments: [0.0013489, 0.00499076, 0.00534729]
- links: [link6]
  mass: 1.325
  principal_moments: [0.00107273, 0.00221646, 0.00245421]
- links: [link7]
  mass: 0.17
  principal_moments: [5.85236e-05, 9.3e-05, 0.000132176]
group:
  label: C2
  order: 2
  point_group: C2
  generators: [r180_z]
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
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link7: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6]
      sign: [1, 1, 1, 1, 1, 1, 1]
      offset: [3.141592653589793, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link7: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
ladder:
- tol: 0.0
  label: C2
  order: 2
  point_group: C2
  elements: [e, r180_z]
  keeps_gravity: true
  broken_by: ''
- tol: 0.252
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, r180_z, s_yz, s_xz]
  keeps_gravity: true
  broken_by: link2 rotational inertia (s_yz)
continuous_symmetry:
  group: SO(2)
  joint: joint1
  axis: [0.0, 0.0, 1.0]
  keeps_gravity: true
  keeps_limits: true
  members: [r180_z]
rejected:
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.267] m; nearest joint of
    the same type is joint2, its line through [-0.0, -0.0, 0.267] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, -0.0, -0.267] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.267] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.267] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.267] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, -0.0, -0.267] m; nearest joint of
    the same type is joint2, its line through [-0.0, -0.0, 0.267] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.252 > tol 0.07
  residuals:
    mass_matrix_js: 0.252
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0227
    com: 0.0572
    parameters: 0.661
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: rotational inertia
    source_value: iyz 0.003172 kg m^2
    image_value: iyz -0.003172 kg m^2
    relative: 0.661091
    scaled: 0.934534
    scale: its largest entry
  - source_link: link4
    image_link: link4
    quantity: rotational inertia
    source_value: iyz 0.001762 kg m^2
    image_value: iyz -0.001762 kg m^2
    relative: 0.591875
    scaled: 0.946322
    scale: its largest entry
  - source_link: link6
    image_link: link6
    quantity: CoM
    source_value: '[0.06469, 0.03278, -0.02141] m'
    image_value: '[0.06469, 0.03278, 0.02141] m'
    relative: 0.566265
    scaled: 0.0761273
    scale: L
  - source_link: link1
    image_link: link1
    quantity: rotational inertia
    source_value: iyz 0.0008734 kg m^2
    image_value: iyz -0.0008734 kg m^2
    relative: 0.296415
    scaled: 0.434178
    scale: its largest entry
  - source_link: link3
    image_link: link3
    quantity: rotational inertia
    source_value: iyz -0.0003389 kg m^2
    image_value: iyz 0.0003389 kg m^2
    relative: 0.259942
    scaled: 0.416769
    scale: its largest entry
  - source_link: link5
    image_link: link5
    quantity: CoM
    source_value: '[-0.00032, -0.01604, 0.3165] m'
    image_value: '[-0.00032, 0.01604, 0.3165] m'
    relative: 0.101214
    scaled: 0.0570273
    scale: L
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.252 > tol 0.07
  residuals:
    mass_matrix_js: 0.252
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0227
    com: 0.0572
    parameters: 0.661
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: rotational inertia
    source_value: iyz 0.003172 kg m^2
    image_value: iyz -0.003172 kg m^2
    relative: 0.661091
    scaled: 0.934534
    scale: its largest entry
  - source_link: link4
    image_link: link4
    quantity: rotational inertia
    source_value: iyz 0.001762 kg m^2
    image_value: iyz -0.001762 kg m^2
    relative: 0.591875
    scaled: 0.946322
    scale: its largest entry
  - source_link: link6
    image_link: link6
    quantity: CoM
    source_value: '[0.06469, 0.03278, -0.02141] m'
    image_value: '[0.06469, 0.03278, 0.02141] m'
    relative: 0.566265
    scaled: 0.0761273
    scale: L
  - source_link: link1
    image_link: link1
    quantity: rotational inertia
    source_value: iyz 0.0008734 kg m^2
    image_value: iyz -0.0008734 kg m^2
    relative: 0.296415
    scaled: 0.434178
    scale: its largest entry
  - source_link: link3
    image_link: link3
    quantity: rotational inertia
    source_value: iyz -0.0003389 kg m^2
    image_value: iyz 0.0003389 kg m^2
    relative: 0.259942
    scaled: 0.416769
    scale: its largest entry
  - source_link: link5
    image_link: link5
    quantity: CoM
    source_value: '[-0.00032, -0.01604, 0.3165] m'
    image_value: '[-0.00032, 0.01604, 0.3165] m'
    relative: 0.101214
    scaled: 0.0570273
    scale: L
artifacts:
  representations: {file: xarm7.symmetry.npz, sha256: c16def0eb43b055b71947286d9cf5c434e8ddaecc6ea33ea712ea9030d01681d}
