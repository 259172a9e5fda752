schema_version: 1
generator: morphoid 0.1.0
document_sha256: e0a4050572d3955dc85b90839dccf2bebb748a2842891a0ba01ed4f35027828a
robot:
  name: panda
  source: mujoco_menagerie:franka_emika_panda/panda.xml
  sha256: 8f636d2bb204f8df4b39206025d3d796b01d30ca7e90d77b42d5a097ab9e53ba
  base: fixed
  length_scale: 1.03674152999
  mass: 17.451901
  format: mjcf
joints:
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
- {name: joint3, type: revolute, nq: 1, nv: 1}
- {name: joint4, type: revolute, nq: 1, nv: 1}
- {name: joint5, type: revolute, nq: 1, nv: 1}
- {name: joint6, type: revolute, nq: 1, nv: 1}
- {name: joint7, type: revolute, nq: 1, nv: 1}
- {name: finger_joint1, type: prismatic, nq: 1, nv: 1}
- {name: finger_joint2, type: prismatic, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['equality joint (line 270): couples "finger_joint1" and "finger_joint2"; morphoid treats
      coupled joints as independent, as mimic joints in a URDF']
branches:
- label: b1
  dof: 9
  instances: [joint1]
body_classes:
- links: [link0]
  mass: 0.629769
  principal_moments: [0.00313051, 0.00387984, 0.00430465]
- links: [link1]
  mass: 4.970684
  principal_moments: [0.00852456, 0.703435, 0.707137]
- links: [link2]
  mass: 0.646926
  principal_moments: [0.00273425, 0.0283001, 0.0310326]
- links: [link3]
  mass: 3.228604
  principal_moments: [0.00124635, 0.0414793, 0.0415014]
- links: [link4]
  mass: 3.587895
  principal_moments: [0.0106201, 0.0281483, 0.0349596]
- links: [link5]
  mass: 1.225946
  principal_moments: [0.00803437, 0.0288531, 0.0367625]
- links: [link6]
  mass: 1.666555
  principal_moments: [0.00159787, 0.00431037, 0.00584276]
- links: [link7]
  mass: 1.465522
  principal_moments: [0.00648372, 0.0140234, 0.0165376]
- links: [left_finger, right_finger]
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
      link0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link7: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_finger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_finger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (54% of its range); limit residual
    0.542 > 0.1; --ignore-limits keeps it'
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
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, -0.0, -0.333] m; nearest joint of
    the same type is joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.333] m; nearest joint of
    the same type is joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14 (54% of its range), joint7 by 1.57
    (27% of its range); limit residual 0.542 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.11
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0124
    com: 0.0124
    parameters: 0.691
  diagnosis:
  - source_link: link5
    image_link: link5
    quantity: CoM
    source_value: '[-0.01195, -0.04106, 0.3456] m'
    image_value: '[-0.01195, 0.04106, 0.3456] m'
    relative: 0.23587
    scaled: 0.0792194
    scale: L
    test: mass_matrix_js
    contribution: 0.674
  - source_link: link6
    image_link: link6
    quantity: CoM
    source_value: '[0.06015, -0.01412, 0.01052] m'
    image_value: '[0.06015, -0.01412, -0.01052] m'
    relative: 0.33562
    scaled: 0.0202886
    scale: L
    test: mass_matrix_js
    contribution: 0.251
  - source_link: link3
    image_link: link3
    quantity: CoM
    source_value: '[0.02752, -0.03925, 0.2495] m'
    image_value: '[0.02752, 0.03925, 0.2495] m'
    relative: 0.308996
    scaled: 0.0757219
    scale: L
    test: mass_matrix_js
    contribution: 0.0937
  - source_link: link2
    image_link: link2
    quantity: rotational inertia
    source_value: ixz -0.01025 kg m^2
    image_value: ixz 0.01025 kg m^2
    relative: 0.690719
    scaled: 1.03419
    scale: its largest entry
  - source_link: link3
    image_link: link3
    quantity: rotational inertia
    source_value: iyz 0.0128 kg m^2
    image_value: iyz -0.0128 kg m^2
    relative: 0.658388
    scaled: 1.03755
    scale: its largest entry
  - source_link: link4
    image_link: link4
    quantity: rotational inertia
    source_value: iyz -0.008641 kg m^2
    image_value: iyz 0.008641 kg m^2
    relative: 0.536161
    scaled: 0.873111
    scale: its largest entry
  - source_link: link6
    image_link: link6
    quantity: rotational inertia
    source_value: ixz 0.001158 kg m^2
    image_value: ixz -0.001158 kg m^2
    relative: 0.459267
    scaled: 0.628451
    scale: its largest entry
  - source_link: link7
    image_link: link7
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
  reason: 'maps the joint limits outside their ranges: joint7 by 1.57 (27% of its range); limit residual
    0.271 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.11
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0124
    com: 0.0124
    parameters: 0.691
  diagnosis:
  - source_link: link5
    image_link: link5
    quantity: CoM
    source_value: '[-0.01195, -0.04106, 0.3456] m'
    image_value: '[-0.01195, 0.04106, 0.3456] m'
    relative: 0.23587
    scaled: 0.0792194
    scale: L
    test: mass_matrix_js
    contribution: 0.674
  - source_link: link6
    image_link: link6
    quantity: CoM
    source_value: '[0.06015, -0.01412, 0.01052] m'
    image_value: '[0.06015, -0.01412, -0.01052] m'
    relative: 0.33562
    scaled: 0.0202886
    scale: L
    test: mass_matrix_js
    contribution: 0.251
  - source_link: link3
    image_link: link3
    quantity: CoM
    source_value: '[0.02752, -0.03925, 0.2495] m'
    image_value: '[0.02752, 0.03925, 0.2495] m'
    relative: 0.308996
    scaled: 0.0757219
    scale: L
    test: mass_matrix_js
    contribution: 0.0937
  - source_link: link2
    image_link: link2
    quantity: rotational inertia
    source_value: ixz -0.01025 kg m^2
    image_value: ixz 0.01025 kg m^2
    relative: 0.690719
    scaled: 1.03419
    scale: its largest entry
  - source_link: link3
    image_link: link3
    quantity: rotational inertia
    source_value: iyz 0.0128 kg m^2
    image_value: iyz -0.0128 kg m^2
    relative: 0.658388
    scaled: 1.03755
    scale: its largest entry
  - source_link: link4
    image_link: link4
    quantity: rotational inertia
    source_value: iyz -0.008641 kg m^2
    image_value: iyz 0.008641 kg m^2
    relative: 0.536161
    scaled: 0.873111
    scale: its largest entry
  - source_link: link6
    image_link: link6
    quantity: rotational inertia
    source_value: ixz 0.001158 kg m^2
    image_value: ixz -0.001158 kg m^2
    relative: 0.459267
    scaled: 0.628451
    scale: its largest entry
  - source_link: link7
    image_link: link7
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
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, -0.0, -0.333] m; nearest joint of
    the same type is joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.333] m; nearest joint of
    the same type is joint2, its line through [0.0, -0.0, 0.333] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: panda.symmetry.npz, sha256: c68d2b81b05aab4da1e96ea6b70e95644e9e378bb72758730183def4d6848289}
