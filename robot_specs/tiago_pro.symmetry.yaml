schema_version: 1
generator: morphoid 0.1.0
document_sha256: 349ea6a6a162f838e682d47f4891d3d4ace6d6f89d16cd13ba72099c7c7d086f
robot:
  name: tiago_pro
  source: example-robot-data:tiago_pro_description/robots/tiago_pro.urdf
  sha256: 69361d508b973ced8e74201564092d4b0adaa178b8e84b6e42b640fcea3ec0e3
  base: fixed
  length_scale: 1.12439857635
  mass: 61.4452746027
joints:
- {name: wheel_front_left_joint, type: continuous, nq: 2, nv: 1}
- {name: wheel_front_right_joint, type: continuous, nq: 2, nv: 1}
- {name: wheel_rear_left_joint, type: continuous, nq: 2, nv: 1}
- {name: wheel_rear_right_joint, type: continuous, nq: 2, nv: 1}
- {name: torso_lift_joint, type: prismatic, nq: 1, nv: 1}
- {name: arm_left_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_7_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_inner_finger_left_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_fingertip_left_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_inner_finger_right_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_fingertip_right_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_outer_finger_right_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_7_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_inner_finger_left_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_fingertip_left_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_inner_finger_right_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_fingertip_right_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_outer_finger_right_joint, type: revolute, nq: 1, nv: 1}
- {name: head_1_joint, type: revolute, nq: 1, nv: 1}
- {name: head_2_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['5 joints (gripper_left_inner_finger_left_joint, gripper_left_fingertip_left_joint, gripper_left_inner_finger_right_joint,
      gripper_left_outer_finger_right_joint, gripper_left_fingertip_right_joint): mimics joint "gripper_left_finger_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', '5 joints (gripper_right_inner_finger_left_joint, gripper_right_fingertip_left_joint,
      gripper_right_inner_finger_right_joint, gripper_right_outer_finger_right_joint, gripper_right_fingertip_right_joint):
      mimics joint "gripper_right_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model']
branches:
- label: b1
  dof: 1
  instances: [wheel_front_left_joint, wheel_front_right_joint, wheel_rear_left_joint, wheel_rear_right_joint]
- label: b2
  dof: 29
  instances: [torso_lift_joint]
body_classes:
- links: [base_footprint]
  mass: 40.8577323019
  principal_moments: [0.392503, 0.733308, 0.907515]
- links: [wheel_front_left_link, wheel_front_right_link, wheel_rear_left_link, wheel_rear_right_link]
  mass: 0.70767
  principal_moments: [0.00035492, 0.000355289, 0.000401311]
- links: [torso_lift_link]
  mass: 3.4380800576
  principal_moments: [0.0177848, 0.029863, 0.0301881]
- links: [arm_left_1_link, arm_left_3_link, arm_right_1_link, arm_right_3_link]
  mass: 1.1325
  principal_moments: [0.000938535, 0.00238017, 0.00255401]
- links: [arm_left_2_link, arm_left_4_link, arm_right_2_link, arm_right_4_link]
  mass: 1.0436
  principal_moments: [0.000828169, 0.00151951, 0.00163669]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 0.310763344921
  principal_moments: [0.000304017, 0.00140145, 0.00149799]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 1.34587360139
  principal_moments: [0.000997639, 0.00118982, 0.00126618]
- links: [arm_left_7_link, arm_right_7_link]
  mass: 0.475823020899
  principal_moments: [0.000373431, 0.000503908, 0.000576301]
- links: [gripper_left_outer_finger_left_link, gripper_left_outer_finger_right_link, gripper_right_outer_finger_left_link,
    gripper_right_outer_finger_right_link]
  mass: 0.0159887772378
  principal_moments: [4.38203e-07, 6.03691e-06, 6.14973e-06]
- links: [gripper_left_inner_finger_left_link, gripper_left_inner_finger_right_link, gripper_right_inner_finger_left_link,
    gripper_right_inner_finger_right_link]
  mass: 0.018619
  principal_moments: [2.5471e-07, 4.8806e-06, 4.9573e-06]
- links: [gripper_left_fingertip_left_link, gripper_left_fingertip_right_link, gripper_right_fingertip_left_link,
    gripper_right_fingertip_right_link]
  mass: 0.0335029606042
  principal_moments: [1.65117e-06, 2.84428e-06, 3.69751e-06]
- links: [head_1_link]
  mass: 0.15566
  principal_moments: [0.000315288, 0.000350222, 0.00053891]
- links: [head_2_link]
  mass: 0.921359357447
  principal_moments: [0.002808, 0.00528551, 0.00673606]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      wheel_front_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      wheel_front_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      wheel_rear_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      wheel_rear_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      torso_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_outer_finger_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_left_inner_finger_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_left_fingertip_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_inner_finger_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_left_fingertip_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_left_outer_finger_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      arm_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_right_outer_finger_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_right_inner_finger_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_right_fingertip_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_right_inner_finger_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_right_fingertip_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_right_outer_finger_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      head_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0793
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: arm_right_5_link CoM (s_xz)
rejected:
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of arm_left_1_joint through [-0.2614, 0.2306, 0.6405] m;
    nearest joint of the same type is arm_left_1_joint, its line through [0.2614, 0.2306, 0.6405] m'
  residuals: {}
  diagnosis: []
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of arm_left_1_joint through [-0.2614, -0.2306, 0.6405] m;
    nearest joint of the same type is arm_right_1_joint, its line through [0.2614, -0.2306, 0.6405] m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.0793 > tol 0.07
  residuals:
    mass_matrix_js: 0.0793
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.00318
    com: 0.00429
    parameters: 0.447
  diagnosis:
  - source_link: arm_left_5_link
    image_link: arm_right_5_link
    quantity: CoM
    source_value: '[9.892e-05, 0.02759, 0.238] m'
    image_value: '[1.105e-05, -0.02759, 0.238] m'
    relative: 0.230315
    scaled: 0.0490677
    scale: L
    test: mass_matrix_js
    contribution: 0.636
  - source_link: arm_left_6_link
    image_link: arm_right_6_link
    quantity: CoM
    source_value: '[0.03177, -0.006515, -0.001394] m'
    image_value: '[0.03177, -0.006515, 0.001394] m'
    relative: 0.0859129
    scaled: 0.00247993
    scale: L
    test: mass_matrix_js
    contribution: 0.206
  - source_link: arm_left_5_link
    image_link: arm_right_5_link
    quantity: rotational inertia
    source_value: iyz -0.0003277 kg m^2
    image_value: iyz 0.0003277 kg m^2
    relative: 0.446971
    scaled: 0.661392
    scale: its largest entry
  - source_link: arm_right_5_link
    image_link: arm_left_5_link
    quantity: rotational inertia
    source_value: iyz -0.0003277 kg m^2
    image_value: iyz 0.0003277 kg m^2
    relative: 0.446971
    scaled: 0.661392
    scale: its largest entry
  - source_link: arm_left_2_link
    image_link: arm_right_2_link
    quantity: rotational inertia
    source_value: iyz 0.0001584 kg m^2
    image_value: iyz -0.0001584 kg m^2
    relative: 0.188558
    scaled: 0.280338
    scale: its largest entry
  - source_link: arm_right_2_link
    image_link: arm_left_2_link
    quantity: rotational inertia
    source_value: iyz 0.0001584 kg m^2
    image_value: iyz -0.0001584 kg m^2
    relative: 0.188558
    scaled: 0.280338
    scale: its largest entry
  - source_link: arm_left_4_link
    image_link: arm_right_4_link
    quantity: rotational inertia
    source_value: iyz -0.0001584 kg m^2
    image_value: iyz 0.0001584 kg m^2
    relative: 0.188556
    scaled: 0.280335
    scale: its largest entry
  - source_link: arm_right_4_link
    image_link: arm_left_4_link
    quantity: rotational inertia
    source_value: iyz -0.0001584 kg m^2
    image_value: iyz 0.0001584 kg m^2
    relative: 0.188556
    scaled: 0.280335
    scale: its largest entry
  - source_link: head_2_link
    image_link: head_2_link
    quantity: rotational inertia
    source_value: ixz 0.0005501 kg m^2
    image_value: ixz -0.0005501 kg m^2
    relative: 0.184555
    scaled: 0.249425
    scale: its largest entry
  - source_link: arm_left_1_link
    image_link: arm_right_1_link
    quantity: CoM
    source_value: '[-0.004392, 0.01618, -0.08167] m'
    image_value: '[0.004392, 0.01618, -0.08167] m'
    relative: 0.105353
    scaled: 0.00781165
    scale: L
  - source_link: arm_right_1_link
    image_link: arm_left_1_link
    quantity: CoM
    source_value: '[-0.004392, 0.01618, -0.08167] m'
    image_value: '[0.004392, 0.01618, -0.08167] m'
    relative: 0.105353
    scaled: 0.00781165
    scale: L
  - source_link: arm_right_6_link
    image_link: arm_left_6_link
    quantity: CoM
    source_value: '[0.03177, -0.006515, -0.001394] m'
    image_value: '[0.03177, -0.006515, 0.001394] m'
    relative: 0.0859129
    scaled: 0.00247993
    scale: L
  - source_link: arm_left_7_link
    image_link: arm_right_7_link
    quantity: CoM
    source_value: '[0.00174, 0.00223, 0.0617] m'
    image_value: '[0.00174, -0.00223, 0.0617] m'
    relative: 0.0722117
    scaled: 0.00396669
    scale: L
  - source_link: arm_right_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[0.00174, 0.00223, 0.0617] m'
    image_value: '[0.00174, -0.00223, 0.0617] m'
    relative: 0.0722117
    scaled: 0.00396669
    scale: L
artifacts:
  representations: {file: tiago_pro.symmetry.npz, sha256: 7aa49fe9c5029c2218eafeb88677fe77ca1fa84f38e023a6655b7af99d9bb07e}
