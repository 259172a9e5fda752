schema_version: 1
generator: morphoid 0.1.0
document_sha256: 18c789e535c2769b6d95d6e53d213eeb54c1d110c0525eb978ec4aba7cc17ca0
robot:
  name: so100
  source: example-robot-data:so_arm_description/urdf/so100.urdf
  sha256: aac37d11b14194d72bf5cc8d0880377f3b37ea52fe896f29d8640c7aa9ece3a5
  base: fixed
  length_scale: 0.245235576622
  mass: 1.6089654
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
- links: [base]
  mass: 1.0
  principal_moments: [0.01, 0.01, 0.01]
- links: [shoulder]
  mass: 0.119226
  principal_moments: [3.13712e-05, 5.89975e-05, 5.94278e-05]
- links: [upper_arm]
  mass: 0.162409
  principal_moments: [7.01522e-05, 0.000167164, 0.000213312]
- links: [lower_arm]
  mass: 0.147968
  principal_moments: [4.84242e-05, 0.000107748, 0.000138803]
- links: [wrist]
  mass: 0.0661321
  principal_moments: [1.94704e-05, 2.39041e-05, 3.45403e-05]
- links: [gripper]
  mass: 0.0929859
  principal_moments: [2.72961e-05, 4.64098e-05, 5.03136e-05]
- links: [jaw]
  mass: 0.0202444
  principal_moments: [2.99548e-06, 8.99651e-06, 1.11265e-05]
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
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      shoulder: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      upper_arm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lower_arm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      jaw: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- tol: 0.0845
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_yz]
  keeps_gravity: true
  broken_by: wrist CoM (s_yz)
rejected:
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift through [0.0, -0.0758, -0.119] m; nearest
    joint of the same type is shoulder_lift, its line through [0.0, -0.0758, 0.119] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift through [0.0, -0.0758, -0.119] m; nearest
    joint of the same type is shoulder_lift, its line through [0.0, -0.0758, 0.119] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0845 > tol 0.07
  residuals:
    mass_matrix_js: 0.0845
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000832
    com: 0.0149
    parameters: 0.47
  diagnosis:
  - source_link: wrist
    image_link: wrist
    quantity: CoM
    source_value: '[0.008527, -0.03523, -2.346e-05] m'
    image_value: '[-0.008527, -0.03523, -2.346e-05] m'
    relative: 0.470493
    scaled: 0.0695375
    scale: L
    test: mass_matrix_js
    contribution: 0.602
  - source_link: lower_arm
    image_link: lower_arm
    quantity: CoM
    source_value: '[0.003396, 0.001378, 0.0768] m'
    image_value: '[-0.003396, 0.001378, 0.0768] m'
    relative: 0.0883372
    scaled: 0.0276961
    scale: L
    test: mass_matrix_js
    contribution: 0.233
artifacts:
  representations: {file: so100.symmetry.npz, sha256: 314630efc5927f31a86d2cf6c7765eab3e7d7c7c0fedc2d641b00d970abb734b}
