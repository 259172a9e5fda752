schema_version: 1
generator: morphoid 0.1.0
document_sha256: f63a14ccf18773696803db8c676ba51c4920386bda03d21873904deeaae58d44
robot:
  name: panda_collision
  source: example-robot-data:panda_description/urdf/panda_collision.urdf
  sha256: 582aea6f0dda13e6dca083a9f6776efc31c4782ecadbc92c1c5a586647368808
  base: fixed
  length_scale: 1.03674152999
  mass: 17.451901
joints:
- {name: panda_joint1, type: revolute, nq: 1, nv: 1}
- {name: panda_joint2, type: revolute, nq: 1, nv: 1}
- {name: panda_joint3, type: revolute, nq: 1, nv: 1}
- {name: panda_joint4, type: revolute, nq: 1, nv: 1}
- {name: panda_joint5, type: revolute, nq: 1, nv: 1}
- {name: panda_joint6, type: revolute, nq: 1, nv: 1}
- {name: panda_joint7, type: revolute, nq: 1, nv: 1}
- {name: panda_finger_joint1, type: prismatic, nq: 1, nv: 1}
- {name: panda_finger_joint2, type: prismatic, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['joint "panda_finger_joint2": mimics joint "panda_finger_joint1"; morphoid treats mimic joints
      as independent joints (pinocchio''s default), so the symmetries found hold for the unconstrained
      model']
branches:
- label: b1
  dof: 9
  instances: [panda_joint1]
body_classes:
- links: [panda_link0]
  mass: 0.629769
  principal_moments: [0.00313051, 0.00387984, 0.00430465]
- links: [panda_link1]
  mass: 4.970684
  principal_moments: [0.00852456, 0.703435, 0.707137]
- links: [panda_link2]
  mass: 0.646926
  principal_moments: [0.00273425, 0.0283001, 0.0310326]
- links: [panda_link3]
  mass: 3.228604
  principal_moments: [0.00124635, 0.0414793, 0.0415014]
- links: [panda_link4]
  mass: 3.587895
  principal_moments: [0.0106201, 0.0281483, 0.0349596]
- links: [panda_link5]
  mass: 1.225946
  principal_moments: [0.00803437, 0.0288531, 0.0367625]
- links: [panda_link6]
  mass: 1.666555
  principal_moments: [0.00159787, 0.00431037, 0.00584276]
- links: [panda_link7]
  mass: 1.465522
  principal_moments: [0.00648372, 0.0140234, 0.0165376]
- links: [panda_leftfinger, panda_rightfinger]
  mass: 0.015
  principal_moments: [7.5e-07, 2.375e-06, 2.375e-06]
group:
  label: C1
  order: 1
  point_group: C1
  generators: []
  cayley: [[0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      panda_link0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_link3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_link4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_link5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_link6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_link7: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_leftfinger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      panda_rightfinger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
continuous_symmetry:
  group: SO(2)
  joint: panda_joint1
  axis: [0.0, 0.0, 1.0]
  keeps_gravity: true
  keeps_limits: false
  members: []
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: panda_joint1 by 3.14 (54% of its range); limit
    residual 0.542 > 0.1; --ignore-limits keeps it'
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
  reason: 'joint origin: R maps the axis line of panda_joint2 through [0.0, -0.0, -0.333] m; nearest joint
    of the same type is panda_joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of panda_joint2 through [0.0, 0.0, -0.333] m; nearest joint
    of the same type is panda_joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: panda_joint1 by 3.14 (54% of its range), panda_joint7
    by 1.57 (27% of its range); limit residual 0.542 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.182
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0124
    com: 0.0124
    parameters: 0.691
  diagnosis:
  - source_link: panda_link5
    image_link: panda_link5
    quantity: CoM
    source_value: '[-0.01195, -0.04106, 0.3456] m'
    image_value: '[-0.01195, 0.04106, 0.3456] m'
    relative: 0.23587
    scaled: 0.0792194
    scale: L
    test: mass_matrix_js
    contribution: 0.705
  - source_link: panda_link6
    image_link: panda_link6
    quantity: CoM
    source_value: '[0.06015, -0.01412, 0.01052] m'
    image_value: '[0.06015, -0.01412, -0.01052] m'
    relative: 0.33562
    scaled: 0.0202886
    scale: L
    test: mass_matrix_js
    contribution: 0.265
  - source_link: panda_link2
    image_link: panda_link2
    quantity: rotational inertia
    source_value: ixz -0.01025 kg m^2
    image_value: ixz 0.01025 kg m^2
    relative: 0.690719
    scaled: 1.03419
    scale: its largest entry
  - source_link: panda_link3
    image_link: panda_link3
    quantity: rotational inertia
    source_value: iyz 0.0128 kg m^2
    image_value: iyz -0.01281 kg m^2
    relative: 0.658388
    scaled: 1.03755
    scale: its largest entry
  - source_link: panda_link4
    image_link: panda_link4
    quantity: rotational inertia
    source_value: iyz -0.008641 kg m^2
    image_value: iyz 0.008641 kg m^2
    relative: 0.536161
    scaled: 0.873111
    scale: its largest entry
  - source_link: panda_link6
    image_link: panda_link6
    quantity: rotational inertia
    source_value: ixz 0.001158 kg m^2
    image_value: ixz -0.001158 kg m^2
    relative: 0.459267
    scaled: 0.628451
    scale: its largest entry
  - source_link: panda_link7
    image_link: panda_link7
    quantity: CoM
    source_value: '[-0.004252, 0.01052, 0.0616] m'
    image_value: '[0.01052, -0.004252, 0.0616] m'
    relative: 0.333475
    scaled: 0.0201463
    scale: L
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: panda_joint7 by 1.57 (27% of its range); limit
    residual 0.271 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.182
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0124
    com: 0.0124
    parameters: 0.691
  diagnosis:
  - source_link: panda_link5
    image_link: panda_link5
    quantity: CoM
    source_value: '[-0.01195, -0.04106, 0.3456] m'
    image_value: '[-0.01195, 0.04106, 0.3456] m'
    relative: 0.23587
    scaled: 0.0792194
    scale: L
    test: mass_matrix_js
    contribution: 0.705
  - source_link: panda_link6
    image_link: panda_link6
    quantity: CoM
    source_value: '[0.06015, -0.01412, 0.01052] m'
    image_value: '[0.06015, -0.01412, -0.01052] m'
    relative: 0.33562
    scaled: 0.0202886
    scale: L
    test: mass_matrix_js
    contribution: 0.265
  - source_link: panda_link2
    image_link: panda_link2
    quantity: rotational inertia
    source_value: ixz -0.01025 kg m^2
    image_value: ixz 0.01025 kg m^2
    relative: 0.690719
    scaled: 1.03419
    scale: its largest entry
  - source_link: panda_link3
    image_link: panda_link3
    quantity: rotational inertia
    source_value: iyz 0.01281 kg m^2
    image_value: iyz -0.01281 kg m^2
    relative: 0.658388
    scaled: 1.03755
    scale: its largest entry
  - source_link: panda_link4
    image_link: panda_link4
    quantity: rotational inertia
    source_value: iyz -0.008641 kg m^2
    image_value: iyz 0.008641 kg m^2
    relative: 0.536161
    scaled: 0.873111
    scale: its largest entry
  - source_link: panda_link6
    image_link: panda_link6
    quantity: rotational inertia
    source_value: ixz 0.001158 kg m^2
    image_value: ixz -0.001158 kg m^2
    relative: 0.459267
    scaled: 0.628451
    scale: its largest entry
  - source_link: panda_link7
    image_link: panda_link7
    quantity: CoM
    source_value: '[-0.004252, 0.01052, 0.0616] m'
    image_value: '[0.01052, -0.004252, 0.0616] m'
    relative: 0.333475
    scaled: 0.0201463
    scale: L
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of panda_joint2 through [0.0, -0.0, -0.333] m; nearest joint
    of the same type is panda_joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of panda_joint2 through [0.0, 0.0, -0.333] m; nearest joint
    of the same type is panda_joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: panda_collision.symmetry.npz, sha256: f0db67e60663221605002ecf2165dfe425770bc9e22005c450a6fa4ac9970ef2}
