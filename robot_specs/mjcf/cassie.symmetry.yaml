schema_version: 1
generator: morphoid 0.1.0
robot:
  name: cassie
  source: mujoco_menagerie:agility_cassie/cassie.xml
  sha256: 4d0972b8cf498cb670774c15a475157689af173249f428f1ea5c55c29cd7b89e
  base: floating
  length_scale: 1.1258010600229644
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
  principal_moments: [0.04921736971941926, 0.08576911192362281, 0.08631651835695792]
- links: [left-hip-roll, right-hip-roll]
  mass: 1.82
  principal_moments: [0.0017220970483183833, 0.003792896299051976, 0.003844006652629642]
- links: [left-hip-yaw, right-hip-yaw]
  mass: 1.171
  principal_moments: [0.0008419999617653008, 0.0024430000334149903, 0.002803000004819707]
- links: [left-hip-pitch, right-hip-pitch]
  mass: 5.52
  principal_moments: [0.010894046623387959, 0.029717600540735068, 0.03025735283587697]
- links: [left-achilles-rod, right-achilles-rod]
  mass: 0.1567
  principal_moments: [3.753999630197295e-06, 0.0044870000003119975, 0.004488000000057807]
- links: [left-knee, right-knee]
  mass: 0.9438
  principal_moments: [0.0011194620733786498, 0.004380167329918292, 0.00516204964190153]
- links: [left-shin, right-shin]
  mass: 0.577
  principal_moments: [0.00035629124644556904, 0.014707027313833528, 0.014731071439720897]
- links: [left-tarsus, right-tarsus]
  mass: 0.782
  principal_moments: [0.0003879580666828858, 0.013598802621111796, 0.01367461931220532]
- links: [left-heel-spring, right-heel-spring]
  mass: 0.126
  principal_moments: [2.932297212096681e-05, 0.00020070184760696637, 0.00022257518027206673]
- links: [left-foot-crank, right-foot-crank]
  mass: 0.1261
  principal_moments: [2.6514919073929775e-05, 4.962099250756168e-05, 6.37880884185085e-05]
- links: [left-plantar-rod, right-plantar-rod]
  mass: 0.1186
  principal_moments: [2.778999653836055e-06, 0.0017740000003091418, 0.0017750000000370213]
- links: [left-foot, right-foot]
  mass: 0.1498
  principal_moments: [5.272209064648015e-05, 0.00028907137778451093, 0.00033262653156900895]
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
      relative: 0.011913899473589314
      scaled: 0.000614673
      scale: L
      test: composite_inertia
      contribution: 0.496
    - source_link: cassie-pelvis
      image_link: cassie-pelvis
      quantity: rotational inertia
      source_value: iyz 0.000414 kg m^2
      image_value: iyz -0.000414 kg m^2
      relative: 0.008925212478113558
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
  reason: 'joint origin: R maps the centre of left-achilles-rod at [-0.049, 0.09, 0.09] m; nearest joint
    of the same type is left-achilles-rod, its centre at [-0.049, 0.18, 0.09] m'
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
  reason: 'joint origin: R maps the centre of left-achilles-rod at [-0.049, -0.09, 0.09] m; nearest joint
    of the same type is right-achilles-rod, its centre at [-0.049, -0.18, 0.09] m'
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
