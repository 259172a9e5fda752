schema_version: 1
generator: morphoid 0.1.0
document_sha256: 06c4e39e8deb39fcec485a9058bbf8c41e0f6a660b8e7f1734994527b62e605c
robot:
  name: tiago_no_hand
  source: example-robot-data:tiago_description/robots/tiago_no_hand.urdf
  sha256: 059d8c091664ea57e7a927ed7c82b808e1cd95b8efcb223af2baf1ae3aaa1e77
  base: fixed
  length_scale: 1.06296419539
  mass: 64.961867
joints:
- {name: torso_lift_joint, type: prismatic, nq: 1, nv: 1}
- {name: arm_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_7_joint, type: revolute, nq: 1, nv: 1}
- {name: head_1_joint, type: revolute, nq: 1, nv: 1}
- {name: head_2_joint, type: revolute, nq: 1, nv: 1}
- {name: wheel_left_joint, type: continuous, nq: 2, nv: 1}
- {name: wheel_right_joint, type: continuous, nq: 2, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['2 links (base_antenna_left_link, base_antenna_right_link): inertia is not positive semi-definite
      (principal moments -3.53486e-08, 3.50085e-08, 9.08701e-08 kg m^2); the body is negligible (1e-06
      kg is under 0.01% of the robot''s 65 kg; errors start at 5%), so morphoid keeps it as written; fix
      the inertia tensor, e.g. the signs of ixy, ixz, iyz']
branches:
- label: b1
  dof: 10
  instances: [torso_lift_joint]
- label: b2
  dof: 1
  instances: [wheel_left_joint, wheel_right_joint]
body_classes:
- links: [base_footprint]
  mass: 43.109482
  principal_moments: [0.671083, 2.04172, 2.11298]
- links: [torso_lift_link]
  mass: 6.93198
  principal_moments: [0.0893652, 0.244703, 0.250465]
- links: [arm_1_link]
  mass: 2.083078
  principal_moments: [0.0019849, 0.00853439, 0.0105193]
- links: [arm_2_link]
  mass: 1.792499
  principal_moments: [0.00163532, 0.00470242, 0.00483326]
- links: [arm_3_link]
  mass: 2.27586
  principal_moments: [0.00260385, 0.0181835, 0.0187167]
- links: [arm_4_link]
  mass: 1.892788
  principal_moments: [0.0022368, 0.0116587, 0.0124935]
- links: [arm_5_link]
  mass: 1.07424
  principal_moments: [0.000403523, 0.00160328, 0.0016802]
- links: [arm_6_link]
  mass: 0.28722
  principal_moments: [5.9e-05, 0.000106, 0.000126]
- links: [arm_7_link]
  mass: 0.35935
  principal_moments: [4.00248e-06, 8.44964e-05, 8.44989e-05]
- links: [head_1_link]
  mass: 0.6222
  principal_moments: [0.000861083, 0.00121968, 0.00140223]
- links: [head_2_link]
  mass: 0.88593
  principal_moments: [0.00346427, 0.00435132, 0.00553152]
- links: [wheel_left_link, wheel_right_link]
  mass: 1.82362
  principal_moments: [0.00499738, 0.00499747, 0.0083924]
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
      base_footprint: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
      b2: [0, 1]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
rejected:
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_3_joint by 1.96 (38% of its range), arm_1_joint
    by 0.393 (14% of its range); limit residual 0.385 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0886
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000391
    com: 0.0244
    parameters: 2.0
  diagnosis:
  - source_link: arm_3_link
    image_link: arm_3_link
    quantity: joint origin
    source_value: '[0.015, 0, 0] m'
    image_value: '[-0.015, 0, 0] m'
    relative: 2.0
    scaled: 0.028223
    scale: L
  - source_link: xtion_rgb_optical_frame
    image_link: xtion_depth_optical_frame
    quantity: CoM
    source_value: '[0.0908, 0.08, 0.022] m'
    image_value: '[0.0908, 0.08, -0.047] m'
    relative: 0.560982
    scaled: 0.0649128
    scale: L
  - source_link: arm_1_link
    image_link: arm_1_link
    quantity: rotational inertia
    source_value: ixy -0.002365 kg m^2
    image_value: ixy 0.002365 kg m^2
    relative: 0.50033
    scaled: 0.732774
    scale: its largest entry
  - source_link: arm_2_link
    image_link: arm_2_link
    quantity: CoM
    source_value: '[0.03526, 0.000327, 0.008011] m'
    image_value: '[0.03526, 0.000327, -0.008011] m'
    relative: 0.443038
    scaled: 0.0150729
    scale: L
  - source_link: arm_4_link
    image_link: arm_4_link
    quantity: rotational inertia
    source_value: ixz 0.001457 kg m^2
    image_value: ixz -0.001457 kg m^2
    relative: 0.242055
    scaled: 0.345962
    scale: its largest entry
artifacts:
  representations: {file: tiago_no_hand.symmetry.npz, sha256: c805b2a5d41380ab9d29a7b9c1a339f741053c39e1c4d5ba1469c0ba4894ebdb}
