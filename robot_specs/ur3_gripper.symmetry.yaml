schema_version: 1
generator: morphoid 0.1.0
document_sha256: fbfb65c80d8e64c86010bfbe12875c672009df67846b3f64e80a7da3f394827a
robot:
  name: ur3_gripper
  source: example-robot-data:ur_description/urdf/ur3_gripper.urdf
  sha256: ed726f227992641e0f24b4991e0b4edece4b769880c965cf0e8ac19437c5b45c
  base: fixed
  length_scale: 0.494422635757
  mass: 10.63
joints:
- {name: shoulder_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: shoulder_lift_joint, type: revolute, nq: 1, nv: 1}
- {name: elbow_joint, type: revolute, nq: 1, nv: 1}
- {name: wrist_1_joint, type: revolute, nq: 1, nv: 1}
- {name: wrist_2_joint, type: revolute, nq: 1, nv: 1}
- {name: wrist_3_joint, type: revolute, nq: 1, nv: 1}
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
  instances: [shoulder_pan_joint]
body_classes:
- links: [world]
  mass: 2.0
  principal_moments: [0.00305317, 0.00305317, 0.005625]
- links: [shoulder_link]
  mass: 2.0
  principal_moments: [0.005625, 0.00809316, 0.00809316]
- links: [upper_arm_link]
  mass: 3.42
  principal_moments: [0.00961875, 0.0217285, 0.0217285]
- links: [forearm_link]
  mass: 1.26
  principal_moments: [0.00354375, 0.00654681, 0.00654681]
- links: [wrist_1_link, wrist_2_link]
  mass: 0.8
  principal_moments: [0.002085, 0.002085, 0.00225]
- links: [wrist_3_link]
  mass: 0.35
  principal_moments: [0.000912187, 0.000912187, 0.000984375]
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
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      shoulder_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      upper_arm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      forearm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
  joint: shoulder_pan_joint
  axis: [0.0, 0.0, 1.0]
  keeps_gravity: true
  keeps_limits: false
  members: []
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: shoulder_pan_joint by 3.14 (50% of its range);
    limit residual 0.5 > 0.1; --ignore-limits keeps it'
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
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.1519] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.1519] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.1519] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.1519] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: shoulder_lift_joint by 3.14 (50% of its range),
    wrist_1_joint by 3.14 (50% of its range); limit residual 0.5 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 3.04e-09
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 1.54e-09
    com: 1.52e-09
    parameters: 7.18e-09
  diagnosis:
  - source_link: forearm_link
    image_link: forearm_link
    quantity: CoM
    source_value: '[0, 0.0273, 0.1066] m'
    image_value: '[0, 0.0273, 0.1066] m'
    relative: 3.47761e-09
    scaled: 7.74159e-10
    scale: L
    test: mass_matrix_js
    contribution: 0.166
  - source_link: upper_arm_link
    image_link: upper_arm_link
    quantity: CoM
    source_value: '[0, 0.1198, 0.1218] m'
    image_value: '[0, 0.1198, 0.1218] m'
    relative: 2.55955e-09
    scaled: 8.8452e-10
    scale: L
    test: mass_matrix_js
    contribution: 0.121
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: shoulder_lift_joint by 3.14 (50% of its range),
    shoulder_pan_joint by 3.14 (50% of its range), wrist_1_joint by 3.14 (50% of its range); limit residual
    0.5 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 3.04e-09
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 1.54e-09
    com: 1.52e-09
    parameters: 7.18e-09
  diagnosis:
  - source_link: forearm_link
    image_link: forearm_link
    quantity: CoM
    source_value: '[0, 0.0273, 0.1066] m'
    image_value: '[0, 0.0273, 0.1066] m'
    relative: 3.47761e-09
    scaled: 7.74159e-10
    scale: L
    test: mass_matrix_js
    contribution: 0.166
  - source_link: upper_arm_link
    image_link: upper_arm_link
    quantity: CoM
    source_value: '[0, 0.1198, 0.1218] m'
    image_value: '[0, 0.1198, 0.1218] m'
    relative: 2.55955e-09
    scaled: 8.8452e-10
    scale: L
    test: mass_matrix_js
    contribution: 0.121
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.1519] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.1519] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.1519] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.1519] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: ur3_gripper.symmetry.npz, sha256: a5d3ab55af482a956534e818fa9568c24643f922d917be28e521e787ea21af31}
