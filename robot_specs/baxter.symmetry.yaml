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
  tol: 0.02
  samples: 128
  kinematic_only: false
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    status: exact
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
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
rejected:
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0258 > tol 0.02
  residuals:
    com: 0.00374
    inertia: 0.00104
    mass_matrix_js: 0.0258
    mass_matrix: 0.0258
    potential: 0.00058
    parameters: 0.785
  diagnosis:
  - source_link: left_lower_elbow
    image_link: right_lower_elbow
    quantity: CoM
    source_value: '[0.02611, 0.00159, 0.01117] m'
    image_value: '[0.02611, 0.00159, -0.01117] m'
    relative: 0.7854184470001817
  - source_link: right_lower_elbow
    image_link: left_lower_elbow
    quantity: CoM
    source_value: '[0.02611, 0.00159, 0.01117] m'
    image_value: '[0.02611, 0.00159, -0.01117] m'
    relative: 0.7854184470001808
  - source_link: head
    image_link: head
    quantity: rotational inertia
    source_value: iyz 0.001324 kg m^2
    image_value: iyz -0.001324 kg m^2
    relative: 0.3166143235283184
  - source_link: right_lower_forearm
    image_link: left_lower_forearm
    quantity: CoM
    source_value: '[0.06041, 0.00697, -0.006] m'
    image_value: '[0.06041, 0.00697, 0.006] m'
    relative: 0.19637990932548952
  - source_link: left_lower_forearm
    image_link: right_lower_forearm
    quantity: CoM
    source_value: '[0.06041, 0.00697, -0.006] m'
    image_value: '[0.06041, 0.00697, 0.006] m'
    relative: 0.19637990932548943
  - source_link: left_lower_shoulder
    image_link: right_lower_shoulder
    quantity: rotational inertia
    source_value: ixz -0.002077 kg m^2
    image_value: ixz 0.002077 kg m^2
    relative: 0.16012507464051312
  - source_link: right_lower_shoulder
    image_link: left_lower_shoulder
    quantity: rotational inertia
    source_value: ixz -0.002077 kg m^2
    image_value: ixz 0.002077 kg m^2
    relative: 0.1601250746405131
  - source_link: left_hand_camera_link
    image_link: right_hand_camera_axis_link
    quantity: CoM
    source_value: '[0.03825, -0.012, 0.2449] m'
    image_value: '[0.03825, 0.012, 0.2449] m'
    relative: 0.09671973730413304
  - source_link: right_hand_camera_link
    image_link: left_hand_camera_axis_link
    quantity: CoM
    source_value: '[0.03825, -0.012, 0.2449] m'
    image_value: '[0.03825, 0.012, 0.2449] m'
    relative: 0.09671973730413297
  - source_link: left_upper_forearm
    image_link: right_upper_forearm
    quantity: rotational inertia
    source_value: iyz 0.0006473 kg m^2
    image_value: iyz -0.0006473 kg m^2
    relative: 0.07945860586970635
  - source_link: right_upper_forearm
    image_link: left_upper_forearm
    quantity: rotational inertia
    source_value: iyz 0.0006473 kg m^2
    image_value: iyz -0.0006473 kg m^2
    relative: 0.07945860586970635
  - source_link: left_upper_elbow
    image_link: right_upper_elbow
    quantity: rotational inertia
    source_value: iyz -0.001084 kg m^2
    image_value: iyz 0.001084 kg m^2
    relative: 0.07686996040041445
  - source_link: right_upper_elbow
    image_link: left_upper_elbow
    quantity: rotational inertia
    source_value: iyz -0.001084 kg m^2
    image_value: iyz 0.001084 kg m^2
    relative: 0.07686996040041437
  - source_link: left_upper_shoulder
    image_link: right_upper_shoulder
    quantity: rotational inertia
    source_value: iyz -0.0007809 kg m^2
    image_value: iyz 0.0007809 kg m^2
    relative: 0.03163008422851531
  - source_link: right_upper_shoulder
    image_link: left_upper_shoulder
    quantity: rotational inertia
    source_value: iyz -0.0007809 kg m^2
    image_value: iyz 0.0007809 kg m^2
    relative: 0.03163008422851531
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
  representations: {file: baxter.symmetry.npz, sha256: 158593a12ffe101899edd1f6040c73a0322d3414210c4520469c1871f6a91611}
