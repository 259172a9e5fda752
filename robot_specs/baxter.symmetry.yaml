schema_version: 1
generator: morphoid 0.1.0
document_sha256: 459081be5c96b1c6482a560efd54fde5e0f982b1d4706a131b478e34b0f8d9c9
robot:
  name: baxter
  source: example-robot-data:baxter_description/urdf/baxter.urdf
  sha256: 90f0d999242caadb1499dfb5f1f1b1525927a825cefe23f00f450860957ddc73
  base: fixed
  length_scale: 1.39318645621
  mass: 137.33261044
joints:
- {name: head_pan, type: revolute, nq: 1, nv: 1}
- {name: left_s0, type: revolute, nq: 1, nv: 1}
- {name: left_s1, type: revolute, nq: 1, nv: 1}
- {name: left_e0, type: revolute, nq: 1, nv: 1}
- {name: left_e1, type: revolute, nq: 1, nv: 1}
- {name: left_w0, type: revolute, nq: 1, nv: 1}
- {name: left_w1, type: revolute, nq: 1, nv: 1}
- {name: left_w2, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_l_finger_joint, type: prismatic, nq: 1, nv: 1}
- {name: l_gripper_r_finger_joint, type: prismatic, nq: 1, nv: 1}
- {name: right_s0, type: revolute, nq: 1, nv: 1}
- {name: right_s1, type: revolute, nq: 1, nv: 1}
- {name: right_e0, type: revolute, nq: 1, nv: 1}
- {name: right_e1, type: revolute, nq: 1, nv: 1}
- {name: right_w0, type: revolute, nq: 1, nv: 1}
- {name: right_w1, type: revolute, nq: 1, nv: 1}
- {name: right_w2, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_l_finger_joint, type: prismatic, nq: 1, nv: 1}
- {name: r_gripper_r_finger_joint, type: prismatic, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['joint "l_gripper_r_finger_joint": mimics joint "l_gripper_l_finger_joint"; morphoid treats
      mimic joints as independent joints (pinocchio''s default), so the symmetries found hold for the
      unconstrained model', 'joint "r_gripper_r_finger_joint": mimics joint "r_gripper_l_finger_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model']
branches:
- label: b1
  dof: 1
  instances: [head_pan]
- label: b2
  dof: 9
  instances: [left_s0, right_s0]
body_classes:
- links: [base]
  mass: 96.20113244
  principal_moments: [5.4728, 7.20434, 7.7498]
- links: [head]
  mass: 0.988238
  principal_moments: [0.00610934, 0.00926262, 0.0116462]
- links: [left_upper_shoulder, right_upper_shoulder]
  mass: 5.70044
  principal_moments: [0.0331351, 0.0377511, 0.0498344]
- links: [left_lower_shoulder, right_lower_shoulder]
  mass: 3.22708
  principal_moments: [0.0112938, 0.0212329, 0.0278993]
- links: [left_upper_elbow, right_upper_elbow]
  mass: 4.31272
  principal_moments: [0.011409, 0.0273625, 0.0287695]
- links: [left_lower_elbow, right_lower_elbow]
  mass: 2.07216
  principal_moments: [0.00685707, 0.00950034, 0.01321]
- links: [left_upper_forearm, right_upper_forearm]
  mass: 2.24675
  principal_moments: [0.00371155, 0.0165513, 0.0169162]
- links: [left_lower_forearm, right_lower_forearm]
  mass: 1.60979
  principal_moments: [0.00379383, 0.00552689, 0.00708828]
- links: [left_wrist, right_wrist]
  mass: 0.84268
  principal_moments: [0.000560131, 0.00285006, 0.00291837]
- links: [l_gripper_l_finger, l_gripper_r_finger, r_gripper_l_finger, r_gripper_r_finger]
  mass: 0.03
  principal_moments: [0.02, 0.0200867, 0.0200867]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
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
      head: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upper_shoulder: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_lower_shoulder: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_upper_elbow: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_lower_elbow: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upper_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_lower_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_wrist: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_l_finger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_gripper_r_finger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_upper_shoulder: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_lower_shoulder: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_upper_elbow: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_lower_elbow: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_upper_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_lower_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_wrist: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_l_finger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_gripper_r_finger: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    branch_permutations:
      b1: [0]
      b2: [0, 1]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 10, 11, 12, 13, 14, 15, 16, 18, 17, 1, 2, 3, 4, 5, 6, 7, 9, 8]
      sign: [-1, -1, 1, -1, 1, -1, 1, -1, -1, -1, -1, 1, -1, 1, -1, 1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0418
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 0.00176
      com: 0.00271
      parameters: 0.785
    diagnosis:
    - source_link: left_lower_forearm
      image_link: right_lower_forearm
      quantity: CoM
      source_value: '[0.06041, 0.00697, -0.006] m'
      image_value: '[0.06041, 0.00697, 0.006] m'
      relative: 0.19638
      scaled: 0.00861335
      scale: L
      test: mass_matrix_js
      contribution: 0.449
    - source_link: left_upper_forearm
      image_link: right_upper_forearm
      quantity: CoM
      source_value: '[-0.00168, -0.0046, 0.2431] m'
      image_value: '[-0.00168, 0.0046, 0.2431] m'
      relative: 0.0378353
      scaled: 0.00660357
      scale: L
      test: mass_matrix_js
      contribution: 0.322
    - source_link: left_lower_elbow
      image_link: right_lower_elbow
      quantity: CoM
      source_value: '[0.02611, 0.00159, 0.01117] m'
      image_value: '[0.02611, 0.00159, -0.01117] m'
      relative: 0.785418
      scaled: 0.0160352
      scale: L
      test: mass_matrix_js
      contribution: 0.102
    - source_link: right_lower_elbow
      image_link: left_lower_elbow
      quantity: CoM
      source_value: '[0.02611, 0.00159, 0.01117] m'
      image_value: '[0.02611, 0.00159, -0.01117] m'
      relative: 0.785418
      scaled: 0.0160352
      scale: L
    - source_link: head
      image_link: head
      quantity: rotational inertia
      source_value: iyz 0.001324 kg m^2
      image_value: iyz -0.001324 kg m^2
      relative: 0.545932
      scaled: 0.812701
      scale: its largest entry
    - source_link: right_lower_forearm
      image_link: left_lower_forearm
      quantity: CoM
      source_value: '[0.06041, 0.00697, -0.006] m'
      image_value: '[0.06041, 0.00697, 0.006] m'
      relative: 0.19638
      scaled: 0.00861335
      scale: L
    - source_link: left_lower_shoulder
      image_link: right_lower_shoulder
      quantity: rotational inertia
      source_value: ixz -0.002077 kg m^2
      image_value: ixz 0.002077 kg m^2
      relative: 0.160125
      scaled: 0.211505
      scale: its largest entry
    - source_link: right_lower_shoulder
      image_link: left_lower_shoulder
      quantity: rotational inertia
      source_value: ixz -0.002077 kg m^2
      image_value: ixz 0.002077 kg m^2
      relative: 0.160125
      scaled: 0.211505
      scale: its largest entry
    - source_link: left_hand_camera_link
      image_link: right_hand_camera_axis_link
      quantity: CoM
      source_value: '[0.03825, -0.012, 0.2449] m'
      image_value: '[0.03825, 0.012, 0.2449] m'
      relative: 0.0967197
      scaled: 0.0172267
      scale: L
    - source_link: right_hand_camera_link
      image_link: left_hand_camera_axis_link
      quantity: CoM
      source_value: '[0.03825, -0.012, 0.2449] m'
      image_value: '[0.03825, 0.012, 0.2449] m'
      relative: 0.0967197
      scaled: 0.0172267
      scale: L
    - source_link: left_upper_forearm
      image_link: right_upper_forearm
      quantity: rotational inertia
      source_value: iyz 0.0006473 kg m^2
      image_value: iyz -0.0006473 kg m^2
      relative: 0.0794586
      scaled: 0.113609
      scale: its largest entry
    - source_link: right_upper_forearm
      image_link: left_upper_forearm
      quantity: rotational inertia
      source_value: iyz 0.0006473 kg m^2
      image_value: iyz -0.0006473 kg m^2
      relative: 0.0794586
      scaled: 0.113609
      scale: its largest entry
    - source_link: left_upper_elbow
      image_link: right_upper_elbow
      quantity: rotational inertia
      source_value: iyz -0.001084 kg m^2
      image_value: iyz 0.001084 kg m^2
      relative: 0.07687
      scaled: 0.111643
      scale: its largest entry
    - source_link: right_upper_elbow
      image_link: left_upper_elbow
      quantity: rotational inertia
      source_value: iyz -0.001084 kg m^2
      image_value: iyz 0.001084 kg m^2
      relative: 0.07687
      scaled: 0.111643
      scale: its largest entry
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0460281, 0.0, 0.383278, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upper_shoulder: [0.0, 0.0, 0.00535172, 0.0, 0.0, 0.0, 0.0, 0.0036145, 0.0, 0.0220718, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      left_lower_shoulder: [0.0, 0.0, 0.0, 0.153988, 0.0, 0.0, 0.0, 0.0, 0.112763, 0.0102199, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      left_upper_elbow: [0.0, 0.0, 0.00933269, 0.0, 0.0, 0.0, 0.0, 0.0141711, 0.0, 0.0524755, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      left_lower_elbow: [0.0, 0.0, 0.0, 0.785418, 0.0, 0.0, 0.0, 0.0, 0.0844943, 0.0222729, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      left_upper_forearm: [0.0, 0.0, 0.0378353, 0.0, 0.0, 0.0, 0.0, 0.015365, 0.0, 0.054044, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      left_lower_forearm: [0.0, 0.0, 0.0, 0.19638, 0.0, 0.0, 0.0, 0.0, 0.0432854, 0.0314632, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      left_wrist: [0.0, 0.0251874, 0.0967197, 0.0541832, 0.0, 0.0, 0.0, 0.023947, 0.0, 0.0216372, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_l_finger: [0.0, 0.0, 1.19783e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_finger: [0.0, 0.0, 1.19782e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_upper_shoulder: [0.0, 0.0, 0.00535172, 0.0, 0.0, 0.0, 0.0, 0.0036145, 0.0, 0.0220718, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      right_lower_shoulder: [0.0, 0.0, 0.0, 0.153988, 0.0, 0.0, 0.0, 0.0, 0.112763, 0.0102199, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      right_upper_elbow: [0.0, 0.0, 0.00933269, 0.0, 0.0, 0.0, 0.0, 0.0141711, 0.0, 0.0524755, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      right_lower_elbow: [0.0, 0.0, 0.0, 0.785418, 0.0, 0.0, 0.0, 0.0, 0.0844943, 0.0222729, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      right_upper_forearm: [0.0, 0.0, 0.0378353, 0.0, 0.0, 0.0, 0.0, 0.015365, 0.0, 0.054044, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      right_lower_forearm: [0.0, 0.0, 0.0, 0.19638, 0.0, 0.0, 0.0, 0.0, 0.0432854, 0.0314632, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      right_wrist: [0.0, 0.0251874, 0.0967197, 0.0541832, 0.0, 0.0, 0.0, 0.023947, 0.0, 0.0216372, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_l_finger: [0.0, 0.0, 1.19783e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_finger: [0.0, 0.0, 1.19783e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [0]
      b2: [1, 0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0418
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: right_lower_forearm CoM (s_xz)
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_s1 through [0.1128, -0.3078, -0.4] m; nearest joint
    of the same type is right_s1, its line through [0.1128, -0.3078, 0.4] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_s1 through [0.1128, 0.3078, -0.4] m; nearest joint
    of the same type is left_s1, its line through [0.1128, 0.3078, 0.4] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: baxter.symmetry.npz, sha256: 960d317e938590b504bdf9504786a6f3de69e8327b6cd268adfbf28bceed07dd}
