schema_version: 1
generator: morphoid 0.1.0
document_sha256: a7e0bb7252dda26036aa379fff37ecd07f15f73759ec7f6992a32b9aeb4d7c7f
robot:
  name: cassie
  source: mujoco_menagerie:agility_cassie/cassie.xml
  sha256: 4d0972b8cf498cb670774c15a475157689af173249f428f1ea5c55c29cd7b89e
  base: floating
  length_scale: 1.12580106002
  mass: 33.312
  format: mjcf
joints:
- {name: left-hip-roll, type: revolute, nq: 1, nv: 1}
- {name: left-hip-yaw, type: revolute, nq: 1, nv: 1}
- {name: left-hip-pitch, type: revolute, nq: 1, nv: 1}
- {name: left-achilles-rod, type: ball, nq: 4, nv: 3}
- {name: left-knee, type: revolute, nq: 1, nv: 1}
- {name: left-shin, type: revolute, nq: 1, nv: 1}
- {name: left-tarsus, type: revolute, nq: 1, nv: 1}
- {name: left-heel-spring, type: revolute, nq: 1, nv: 1}
- {name: left-foot-crank, type: revolute, nq: 1, nv: 1}
- {name: left-plantar-rod, type: revolute, nq: 1, nv: 1}
- {name: left-foot, type: revolute, nq: 1, nv: 1}
- {name: right-hip-roll, type: revolute, nq: 1, nv: 1}
- {name: right-hip-yaw, type: revolute, nq: 1, nv: 1}
- {name: right-hip-pitch, type: revolute, nq: 1, nv: 1}
- {name: right-achilles-rod, type: ball, nq: 4, nv: 3}
- {name: right-knee, type: revolute, nq: 1, nv: 1}
- {name: right-shin, type: revolute, nq: 1, nv: 1}
- {name: right-tarsus, type: revolute, nq: 1, nv: 1}
- {name: right-heel-spring, type: revolute, nq: 1, nv: 1}
- {name: right-foot-crank, type: revolute, nq: 1, nv: 1}
- {name: right-plantar-rod, type: revolute, nq: 1, nv: 1}
- {name: right-foot, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['equality connect (line 205): closes a kinematic loop between "left-plantar-rod" and "left-foot";
      morphoid analyses the kinematic tree with the loop cut, and checks that each symmetry maps the loop
      constraints onto each other', 'equality connect (line 206): closes a kinematic loop between "left-achilles-rod"
      and "left-heel-spring"; morphoid analyses the kinematic tree with the loop cut, and checks that
      each symmetry maps the loop constraints onto each other', 'equality connect (line 207): closes a
      kinematic loop between "right-plantar-rod" and "right-foot"; morphoid analyses the kinematic tree
      with the loop cut, and checks that each symmetry maps the loop constraints onto each other', 'equality
      connect (line 208): closes a kinematic loop between "right-achilles-rod" and "right-heel-spring";
      morphoid analyses the kinematic tree with the loop cut, and checks that each symmetry maps the loop
      constraints onto each other']
branches:
- label: b1
  dof: 11
  instances: [left-hip-roll, right-hip-roll]
body_classes:
- links: [cassie-pelvis]
  mass: 10.33
  principal_moments: [0.0492174, 0.0857691, 0.0863165]
- links: [left-hip-roll, right-hip-roll]
  mass: 1.82
  principal_moments: [0.0017221, 0.0037929, 0.00384401]
- links: [left-hip-yaw, right-hip-yaw]
  mass: 1.171
  principal_moments: [0.000842, 0.002443, 0.002803]
- links: [left-hip-pitch, right-hip-pitch]
  mass: 5.52
  principal_moments: [0.010894, 0.0297176, 0.0302574]
- links: [left-achilles-rod, right-achilles-rod]
  mass: 0.1567
  principal_moments: [3.754e-06, 0.004487, 0.004488]
- links: [left-knee, right-knee]
  mass: 0.9438
  principal_moments: [0.00111946, 0.00438017, 0.00516205]
- links: [left-shin, right-shin]
  mass: 0.577
  principal_moments: [0.000356291, 0.014707, 0.0147311]
- links: [left-tarsus, right-tarsus]
  mass: 0.782
  principal_moments: [0.000387958, 0.0135988, 0.0136746]
- links: [left-heel-spring, right-heel-spring]
  mass: 0.126
  principal_moments: [2.9323e-05, 0.000200702, 0.000222575]
- links: [left-foot-crank, right-foot-crank]
  mass: 0.1261
  principal_moments: [2.65149e-05, 4.9621e-05, 6.37881e-05]
- links: [left-plantar-rod, right-plantar-rod]
  mass: 0.1186
  principal_moments: [2.779e-06, 0.001774, 0.001775]
- links: [left-foot, right-foot]
  mass: 0.1498
  principal_moments: [5.27221e-05, 0.000289071, 0.000332627]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      ball:
        left-achilles-rod: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        right-achilles-rod: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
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
      cassie-pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-hip-roll: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-hip-yaw: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-hip-pitch: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-achilles-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-knee: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-shin: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-tarsus: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-heel-spring: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-foot-crank: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-plantar-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-hip-roll: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-hip-yaw: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-hip-pitch: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-achilles-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right-knee: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-shin: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-tarsus: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-heel-spring: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-foot-crank: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-plantar-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
      sign: [-1, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1, -1, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      ball:
        left-achilles-rod: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
        right-achilles-rod: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0
      momentum_linear: 0.000236
      momentum_angular: 0.000464
      composite_inertia: 0.00131
      gravity_torque: 0.00021
      com: 0.00021
      parameters: 0.0119
    diagnosis:
    - source_link: cassie-pelvis
      image_link: cassie-pelvis
      quantity: CoM
      source_value: '[0.05066, -0.000346, 0.02841] m'
      image_value: '[0.05066, 0.000346, 0.02841] m'
      relative: 0.0119139
      scaled: 0.000614673
      scale: L
      test: composite_inertia
      contribution: 0.496
    - source_link: cassie-pelvis
      image_link: cassie-pelvis
      quantity: rotational inertia
      source_value: iyz 0.000414 kg m^2
      image_value: iyz -0.000414 kg m^2
      relative: 0.00892521
      scaled: 0.0135813
      scale: its largest entry
      test: composite_inertia
      contribution: 0.442
    link_residuals:
      cassie-pelvis: [0.0, 0.0, 0.0119139, 0.0, 0.0, 0.0, 0.0, 0.000194423, 0.0, 0.00630808, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      left-hip-roll: [0.0, 0.0, 0.00680629, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left-hip-yaw: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-hip-pitch: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-achilles-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-knee: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-shin: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-tarsus: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-heel-spring: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-foot-crank: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-plantar-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left-foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-hip-roll: [0.0, 0.0, 0.00680629, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right-hip-yaw: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-hip-pitch: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-achilles-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right-knee: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-shin: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-tarsus: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-heel-spring: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-foot-crank: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-plantar-rod: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right-foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.00131
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: cassie-pelvis CoM (s_xz)
rejected:
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left-hip-yaw through [0.049, 0.135, 0.0] m; nearest joint
    of the same type is left-hip-yaw, its line through [-0.049, 0.135, 0.0] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left-hip-pitch through [-0.049, 0.135, 0.09] m; nearest
    joint of the same type is left-hip-pitch, its line through [-0.049, 0.135, -0.09] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left-hip-yaw through [0.049, 0.135, 0.0] m; nearest joint
    of the same type is left-hip-yaw, its line through [-0.049, 0.135, 0.0] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left-hip-pitch through [-0.049, -0.135, 0.09] m; nearest
    joint of the same type is right-hip-pitch, its line through [-0.049, -0.135, -0.09] m'
  residuals: {}
  diagnosis: []
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left-hip-yaw through [0.049, -0.135, 0.0] m; nearest
    joint of the same type is right-hip-yaw, its line through [-0.049, -0.135, 0.0] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left-hip-yaw through [0.049, -0.135, 0.0] m; nearest
    joint of the same type is right-hip-yaw, its line through [-0.049, -0.135, 0.0] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: cassie.symmetry.npz, sha256: 78e6319d9434d58a8e0f65d130f4be96a33490cd4c16999cde6ef7bb4488ae66}
