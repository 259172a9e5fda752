schema_version: 1
generator: morphoid 0.1.0
robot:
  name: baxter
  source: example-robot-data:baxter_description/urdf/baxter.urdf
  sha256: 90f0d999242caadb1499dfb5f1f1b1525927a825cefe23f00f450860957ddc73
  base: fixed
  length_scale: 1.3931864562085163
  mass: 137.33261044000002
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
  mass: 96.20113244000001
  principal_moments: [5.472795640098379, 7.204340565020682, 7.749798858985912]
- links: [head]
  mass: 0.988238
  principal_moments: [0.006109344639069523, 0.009262619165390515, 0.011646156502684066]
- links: [left_upper_shoulder, right_upper_shoulder]
  mass: 5.70044
  principal_moments: [0.033135098491643644, 0.03775113773970846, 0.049834435718647874]
- links: [left_lower_shoulder, right_lower_shoulder]
  mass: 3.2270800000000004
  principal_moments: [0.01129376430830057, 0.021232862951506313, 0.02789926936530462]
- links: [left_upper_elbow, right_upper_elbow]
  mass: 4.31272
  principal_moments: [0.011408995533104144, 0.02736250947386493, 0.02876946585303092]
- links: [left_lower_elbow, right_lower_elbow]
  mass: 2.0721600000000002
  principal_moments: [0.006857065982335318, 0.009500344543945105, 0.013210037229341083]
- links: [left_upper_forearm, right_upper_forearm]
  mass: 2.24675
  principal_moments: [0.0037115461194154632, 0.01655125557549914, 0.01691622214931339]
- links: [left_lower_forearm, right_lower_forearm]
  mass: 1.60979
  principal_moments: [0.003793832796008904, 0.005526893583606043, 0.007088276680385052]
- links: [left_wrist, right_wrist]
  mass: 0.8426799999999999
  principal_moments: [0.0005601313138796747, 0.0028500553789630833, 0.0029183655842189003]
- links: [l_gripper_l_finger, l_gripper_r_finger, r_gripper_l_finger, r_gripper_r_finger]
  mass: 0.03
  principal_moments: [0.02, 0.020086659016666668, 0.020086659016666668]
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
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.6687884625595133e-11, -1.668796329184844e-11,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.668796329184585e-11, -1.6687884625597714e-11]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 8.010350650921106e-10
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
      relative: 0.19637990932548943
      scaled: 0.00861335
      scale: L
      test: mass_matrix_js
      contribution: 0.449
    - source_link: left_upper_forearm
      image_link: right_upper_forearm
      quantity: CoM
      source_value: '[-0.00168, -0.0046, 0.2431] m'
      image_value: '[-0.00168, 0.0046, 0.2431] m'
      relative: 0.037835276213435715
      scaled: 0.00660357
      scale: L
      test: mass_matrix_js
      contribution: 0.322
    - source_link: left_lower_elbow
      image_link: right_lower_elbow
      quantity: CoM
      source_value: '[0.02611, 0.00159, 0.01117] m'
      image_value: '[0.02611, 0.00159, -0.01117] m'
      relative: 0.7854184470001817
      scaled: 0.0160352
      scale: L
      test: mass_matrix_js
      contribution: 0.102
    - source_link: right_lower_elbow
      image_link: left_lower_elbow
      quantity: CoM
      source_value: '[0.02611, 0.00159, 0.01117] m'
      image_value: '[0.02611, 0.00159, -0.01117] m'
      relative: 0.7854184470001808
      scaled: 0.0160352
      scale: L
    - source_link: head
      image_link: head
      quantity: rotational inertia
      source_value: iyz 0.001324 kg m^2
      image_value: iyz -0.001324 kg m^2
      relative: 0.5459319023373773
      scaled: 0.812701
      scale: its largest entry
    - source_link: right_lower_forearm
      image_link: left_lower_forearm
      quantity: CoM
      source_value: '[0.06041, 0.00697, -0.006] m'
      image_value: '[0.06041, 0.00697, 0.006] m'
      relative: 0.19637990932548952
      scaled: 0.00861335
      scale: L
    - source_link: left_lower_shoulder
      image_link: right_lower_shoulder
      quantity: rotational inertia
      source_value: ixz -0.002077 kg m^2
      image_value: ixz 0.002077 kg m^2
      relative: 0.16012507464051312
      scaled: 0.211505
      scale: its largest entry
    - source_link: right_lower_shoulder
      image_link: left_lower_shoulder
      quantity: rotational inertia
      source_value: ixz -0.002077 kg m^2
      image_value: ixz 0.002077 kg m^2
      relative: 0.1601250746405131
      scaled: 0.211505
      scale: its largest entry
    - source_link: left_hand_camera_link
      image_link: right_hand_camera_axis_link
      quantity: CoM
      source_value: '[0.03825, -0.012, 0.2449] m'
      image_value: '[0.03825, 0.012, 0.2449] m'
      relative: 0.09671973730413304
      scaled: 0.0172267
      scale: L
    - source_link: right_hand_camera_link
      image_link: left_hand_camera_axis_link
      quantity: CoM
      source_value: '[0.03825, -0.012, 0.2449] m'
      image_value: '[0.03825, 0.012, 0.2449] m'
      relative: 0.09671973730413297
      scaled: 0.0172267
      scale: L
    - source_link: left_upper_forearm
      image_link: right_upper_forearm
      quantity: rotational inertia
      source_value: iyz 0.0006473 kg m^2
      image_value: iyz -0.0006473 kg m^2
      relative: 0.07945860586970635
      scaled: 0.113609
      scale: its largest entry
    - source_link: right_upper_forearm
      image_link: left_upper_forearm
      quantity: rotational inertia
      source_value: iyz 0.0006473 kg m^2
      image_value: iyz -0.0006473 kg m^2
      relative: 0.07945860586970635
      scaled: 0.113609
      scale: its largest entry
    - source_link: left_upper_elbow
      image_link: right_upper_elbow
      quantity: rotational inertia
      source_value: iyz -0.001084 kg m^2
      image_value: iyz 0.001084 kg m^2
      relative: 0.07686996040041445
      scaled: 0.111643
      scale: its largest entry
    - source_link: right_upper_elbow
      image_link: left_upper_elbow
      quantity: rotational inertia
      source_value: iyz -0.001084 kg m^2
      image_value: iyz 0.001084 kg m^2
      relative: 0.07686996040041437
      scaled: 0.111643
      scale: its largest entry
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0460281, 0.0, 0.383278, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upper_shoulder: [0.0, 0.0, 0.00535172, 0.0, 0.0, 0.0, 0.0, 0.0036145, 0.0, 0.0220718, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      left_lower_shoulder: [0.0, 0.0, 0.0, 0.153988, 0.0, 0.0, 0.0, 0.0, 0.112763, 0.0102199, 6.82411e-12,
        6.82408e-12, 0.0, 0.0, 0.0, 9.79328e-12]
      left_upper_elbow: [0.0, 0.0, 0.00933269, 0.0, 0.0, 0.0, 0.0, 0.0141711, 0.0, 0.0524755, 1.48111e-10,
        1.48107e-10, 0.0, 6.92491e-12, 6.92491e-12, 0.0]
      left_lower_elbow: [0.0, 3.84545e-12, 7.69183e-12, 0.785418, 0.0, 0.0, 0.0, 0.0, 0.0844943, 0.0222729,
        9.3806e-12, 9.38075e-12, 0.0, 6.92491e-12, 6.92491e-12, 1.95866e-11]
      left_upper_forearm: [0.0, 0.0, 0.0378353, 0.0, 0.0, 0.0, 1.05859e-12, 0.015365, 0.0, 0.054044, 8.57857e-11,
        8.57857e-11, 0.0, 1.38498e-11, 1.38498e-11, 0.0]
      left_lower_forearm: [0.0, 1.92283e-12, 2.88481e-12, 0.19638, 0.0, 0.0, 0.0, 0.0, 0.0432854, 0.0314632,
        1.43997e-11, 1.44e-11, 0.0, 1.38498e-11, 1.38498e-11, 2.93798e-11]
      left_wrist: [0.0, 0.0251874, 0.0967197, 0.0541832, 0.0, 0.0, 0.0, 0.023947, 0.0, 0.0216372, 6.262e-11,
        6.262e-11, 0.0, 2.07747e-11, 2.07747e-11, 0.0]
      l_gripper_l_finger: [0.0, 4.06644e-12, 1.19783e-09, 4.06778e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.07753e-11,
        2.07744e-11, 0.0, 2.07747e-11, 2.07747e-11, 2.93799e-11]
      l_gripper_r_finger: [0.0, 4.06644e-12, 1.19782e-09, 4.06802e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.07748e-11,
        2.07744e-11, 0.0, 2.07747e-11, 2.07747e-11, 2.93799e-11]
      right_upper_shoulder: [0.0, 0.0, 0.00535172, 0.0, 0.0, 0.0, 0.0, 0.0036145, 0.0, 0.0220718, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      right_lower_shoulder: [0.0, 0.0, 0.0, 0.153988, 0.0, 0.0, 0.0, 0.0, 0.112763, 0.0102199, 6.82411e-12,
        6.82408e-12, 0.0, 0.0, 0.0, 9.79328e-12]
      right_upper_elbow: [0.0, 0.0, 0.00933269, 0.0, 0.0, 0.0, 0.0, 0.0141711, 0.0, 0.0524755, 1.48111e-10,
        1.48107e-10, 0.0, 6.92491e-12, 6.92491e-12, 0.0]
      right_lower_elbow: [0.0, 3.8463e-12, 7.69183e-12, 0.785418, 0.0, 0.0, 0.0, 0.0, 0.0844943, 0.0222729,
        9.3806e-12, 9.38075e-12, 0.0, 6.92491e-12, 6.92491e-12, 1.95866e-11]
      right_upper_forearm: [0.0, 0.0, 0.0378353, 0.0, 0.0, 0.0, 1.0585e-12, 0.015365, 0.0, 0.054044, 8.57857e-11,
        8.57857e-11, 0.0, 1.38498e-11, 1.38498e-11, 0.0]
      right_lower_forearm: [0.0, 1.92362e-12, 2.88481e-12, 0.19638, 0.0, 0.0, 0.0, 0.0, 0.0432854, 0.0314632,
        1.43997e-11, 1.44e-11, 0.0, 1.38498e-11, 1.38498e-11, 2.93798e-11]
      right_wrist: [0.0, 0.0251874, 0.0967197, 0.0541832, 0.0, 0.0, 0.0, 0.023947, 0.0, 0.0216372, 6.262e-11,
        6.262e-11, 0.0, 2.07747e-11, 2.07747e-11, 0.0]
      r_gripper_l_finger: [0.0, 4.06644e-12, 1.19783e-09, 4.06729e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.07753e-11,
        2.07744e-11, 0.0, 2.07747e-11, 2.07747e-11, 2.93799e-11]
      r_gripper_r_finger: [0.0, 4.06644e-12, 1.19783e-09, 4.06766e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.07753e-11,
        2.07744e-11, 0.0, 2.07747e-11, 2.07747e-11, 2.93799e-11]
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
  representations: {file: baxter.symmetry.npz, sha256: ef3e42b632db849eb041dba0bb8bd0eaad9a9f89d64abaf6be4d721caa63e949}
