schema_version: 1
generator: morphoid 0.1.0
document_sha256: 6b44f716c8bed04d81c76195abb13e66492da0f1665b57a94b5a66e9abf38c32
robot:
  name: so101
  source: example-robot-data:so_arm_description/urdf/so101.urdf
  sha256: 80dc2c1029838e94687580eab3c1308ce11a0af67fa383362d44564071bf8c34
  base: fixed
  length_scale: 0.429136842558
  mass: 0.632006001
joints:
- {name: shoulder_pan, type: revolute, nq: 1, nv: 1}
- {name: shoulder_lift, type: revolute, nq: 1, nv: 1}
- {name: elbow_flex, type: revolute, nq: 1, nv: 1}
- {name: wrist_flex, type: revolute, nq: 1, nv: 1}
- {name: wrist_roll, type: revolute, nq: 1, nv: 1}
- {name: gripper, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 6
  instances: [shoulder_pan]
body_classes:
- links: [base_link]
  mass: 0.147
  principal_moments: [0.000113233, 0.000131807, 0.000136127]
- links: [shoulder_link]
  mass: 0.100006
  principal_moments: [2.39552e-05, 8.10388e-05, 8.37836e-05]
- links: [upper_arm_link]
  mass: 0.103
  principal_moments: [3.72451e-05, 0.000142487, 0.000150873]
- links: [lower_arm_link]
  mass: 0.104
  principal_moments: [2.83125e-05, 0.000145304, 0.000160262]
- links: [wrist_link]
  mass: 0.079
  principal_moments: [1.89434e-05, 2.74474e-05, 3.68265e-05]
- links: [gripper_link]
  mass: 0.087000001
  principal_moments: [2.42839e-05, 3.77229e-05, 4.33735e-05]
- links: [moving_jaw_so101_v1_link]
  mass: 0.012
  principal_moments: [1.86523e-06, 5.29092e-06, 6.63582e-06]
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
      perm: [0, 1, 2, 3, 4, 5]
      sign: [1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      shoulder_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      upper_arm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lower_arm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      moving_jaw_so101_v1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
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
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift through [0.0692, -0.0, -0.1166] m; nearest
    joint of the same type is shoulder_lift, its line through [0.0692, 0.0, 0.1166] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift through [0.0692, 0.0, -0.1166] m; nearest
    joint of the same type is shoulder_lift, its line through [0.0692, 0.0, 0.1166] m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0755 > tol 0.07
  residuals:
    mass_matrix_js: 0.0755
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.00026
    com: 0.00757
    parameters: 0.494
  diagnosis:
  - source_link: wrist_link
    image_link: wrist_link
    quantity: CoM
    source_value: '[-0.0001034, -0.03861, -0.009838] m'
    image_value: '[-0.0001033, -0.03861, 0.009838] m'
    relative: 0.493774
    scaled: 0.0458499
    scale: L
    test: mass_matrix_js
    contribution: 0.897
  - source_link: gripper_link
    image_link: gripper_link
    quantity: joint origin
    source_value: '[1.782e-09, 0.0001781, -1.735e-07] m'
    image_value: '[1.782e-09, -0.0001781, -1.735e-07] m'
    relative: 0.0830205
    scaled: 0.000830205
    scale: L
artifacts:
  representations: {file: so101.symmetry.npz, sha256: 314630efc5927f31a86d2cf6c7765eab3e7d7c7c0fedc2d641b00d970abb734b}
