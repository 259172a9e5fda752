schema_version: 1
generator: morphoid 0.1.0
document_sha256: 6ac92daa26a8752baf4d9f6d52cbbb7bcd76b93438225e987cc7e1aba1bc4931
robot:
  name: pr2
  source: example-robot-data:pr2_description/urdf/pr2.urdf
  sha256: 904acbb0483704077304d03fdab6130e54b95cd44aedbb00085090a59795d110
  base: floating
  length_scale: 1.24808958005
  mass: 257.164323
joints:
- {name: torso_lift_joint, type: prismatic, nq: 1, nv: 1}
- {name: head_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: head_tilt_joint, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_lift_joint, type: revolute, nq: 1, nv: 1}
- {name: l_upper_arm_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: l_elbow_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: l_forearm_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: l_wrist_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: l_gripper_l_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_l_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_l_parallel_root_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_r_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_r_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_r_parallel_root_joint, type: revolute, nq: 1, nv: 1}
- {name: laser_tilt_mount_joint, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_lift_joint, type: revolute, nq: 1, nv: 1}
- {name: r_upper_arm_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: r_elbow_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: r_forearm_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: r_wrist_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: r_gripper_l_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_l_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_l_parallel_root_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_r_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_r_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_r_parallel_root_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['link "sensor_mount_link": principal moments 0.001, 0.001, 0.01 kg m^2 violate the triangle
      inequality I1 + I2 >= I3 (0.002 < 0.01), which every rigid body satisfies; the body is negligible
      (0.05 kg is 0.019% of the robot''s 257 kg; errors start at 5%), so morphoid keeps it as written;
      recompute the inertia tensor', 'link "double_stereo_link": principal moments 0.001, 0.001, 0.01
      kg m^2 violate the triangle inequality I1 + I2 >= I3 (0.002 < 0.01), which every rigid body satisfies;
      the body is negligible (0.1 kg is 0.039% of the robot''s 257 kg; errors start at 5%), so morphoid
      keeps it as written; recompute the inertia tensor', '5 joints (r_gripper_r_finger_joint, r_gripper_l_parallel_root_joint,
      r_gripper_r_parallel_root_joint, r_gripper_l_finger_tip_joint, r_gripper_r_finger_tip_joint): mimics
      joint "r_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', '5 joints (l_gripper_r_finger_joint,
      l_gripper_l_parallel_root_joint, l_gripper_r_parallel_root_joint, l_gripper_l_finger_tip_joint,
      l_gripper_r_finger_tip_joint): mimics joint "l_gripper_l_finger_joint"; morphoid treats mimic joints
      as independent joints (pinocchio''s default), so the symmetries found hold for the unconstrained
      model']
branches:
- label: b1
  dof: 30
  instances: [torso_lift_joint]
body_classes:
- links: [base_footprint]
  mass: 134.416208
  principal_moments: [4.80487, 7.57384, 8.32757]
- links: [torso_lift_link]
  mass: 36.249046
  principal_moments: [0.514705, 2.51052, 2.78326]
- links: [head_pan_link]
  mass: 1.611118
  principal_moments: [0.00477857, 0.00523378, 0.00865153]
- links: [head_tilt_link]
  mass: 2.169727
  principal_moments: [0.0410329, 0.0422997, 0.0538109]
- links: [l_shoulder_pan_link, r_shoulder_pan_link]
  mass: 25.799322
  principal_moments: [0.242033, 0.837701, 0.934201]
- links: [l_shoulder_lift_link, r_shoulder_lift_link]
  mass: 2.74988
  principal_moments: [0.0151681, 0.0207302, 0.0261874]
- links: [l_upper_arm_roll_link, r_upper_arm_roll_link]
  mass: 6.11769
  principal_moments: [0.0251091, 0.0894141, 0.0906036]
- links: [l_elbow_flex_link, r_elbow_flex_link]
  mass: 1.90327
  principal_moments: [0.00308977, 0.00396477, 0.00441852]
- links: [l_forearm_roll_link, r_forearm_roll_link]
  mass: 2.68968
  principal_moments: [0.0146342, 0.0295335, 0.0310634]
- links: [l_wrist_flex_link, r_wrist_flex_link]
  mass: 0.61402
  principal_moments: [0.000198244, 0.000643391, 0.000652771]
- links: [l_wrist_roll_link, r_wrist_roll_link]
  mass: 0.68107
  principal_moments: [0.0113518, 0.0120554, 0.012243]
- links: [l_gripper_l_finger_link, l_gripper_l_parallel_link, r_gripper_l_finger_link, r_gripper_l_parallel_link]
  mass: 0.17126
  principal_moments: [7.66239e-05, 0.000181336, 0.00019774]
- links: [l_gripper_l_finger_tip_link, l_gripper_r_finger_tip_link, r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link]
  mass: 0.04419
  principal_moments: [3.23624e-06, 1.50049e-05, 1.54177e-05]
- links: [l_gripper_r_finger_link, l_gripper_r_parallel_link, r_gripper_r_finger_link, r_gripper_r_parallel_link]
  mass: 0.17389
  principal_moments: [7.66847e-05, 0.00018134, 0.000198903]
- links: [laser_tilt_mount_link]
  mass: 0.051
  principal_moments: [1.54118e-05, 0.0002, 0.000204412]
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
        25, 26, 27, 28, 29]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      head_pan_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_tilt_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_pan_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_shoulder_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_upper_arm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_elbow_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_forearm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_wrist_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_l_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_l_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_l_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      laser_tilt_mount_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_shoulder_pan_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_shoulder_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_upper_arm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_elbow_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_forearm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_wrist_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_l_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_l_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_l_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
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
- tol: 0.335
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: r_shoulder_pan_link CoM (s_xz)
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of laser_tilt_mount_joint through [0.0489, 0.0, -1.0177]
    m; nearest joint of the same type is laser_tilt_mount_joint, its line through [0.0489, 0.0, 1.0177]
    m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of laser_tilt_mount_joint through [0.0489, 0.0, -1.0177]
    m; nearest joint of the same type is laser_tilt_mount_joint, its line through [0.0489, 0.0, 1.0177]
    m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.335 > tol 0.07
  residuals:
    mass_matrix_js: 0.00796
    momentum_linear: 0.0129
    momentum_angular: 0.335
    composite_inertia: 0.0259
    gravity_torque: 0.00834
    com: 0.00713
    parameters: 1.46
  diagnosis:
  - source_link: l_shoulder_pan_link
    image_link: r_shoulder_pan_link
    quantity: CoM
    source_value: '[-0.001201, -0.02451, 0.6924] m'
    image_value: '[-0.001201, 0.02451, 0.6924] m'
    relative: 0.070757
    scaled: 0.0392808
    scale: L
    test: momentum_angular
    contribution: 0.864
  - source_link: high_def_frame
    image_link: high_def_frame
    quantity: CoM
    source_value: '[0.0232, 0.109, 0.0995] m'
    image_value: '[0.0232, -0.109, 0.0995] m'
    relative: 1.4592
    scaled: 0.174667
    scale: L
  - source_link: l_shoulder_lift_link
    image_link: r_shoulder_lift_link
    quantity: CoM
    source_value: '[0.02195, 0.02664, -0.03127] m'
    image_value: '[0.02195, -0.02664, -0.03127] m'
    relative: 1.14394
    scaled: 0.0426892
    scale: L
  - source_link: r_shoulder_lift_link
    image_link: l_shoulder_lift_link
    quantity: CoM
    source_value: '[0.02195, 0.02664, -0.03127] m'
    image_value: '[0.02195, -0.02664, -0.03127] m'
    relative: 1.14394
    scaled: 0.0426892
    scale: L
  - source_link: imu_link
    image_link: imu_link
    quantity: CoM
    source_value: '[-0.02977, 0.1497, 0.9547] m'
    image_value: '[-0.02977, -0.1497, 0.9547] m'
    relative: 0.309682
    scaled: 0.239887
    scale: L
  - source_link: l_shoulder_pan_link
    image_link: r_shoulder_pan_link
    quantity: rotational inertia
    source_value: ixy 0.06087 kg m^2
    image_value: ixy -0.06087 kg m^2
    relative: 0.187412
    scaled: 0.273955
    scale: its largest entry
  - source_link: r_shoulder_pan_link
    image_link: l_shoulder_pan_link
    quantity: rotational inertia
    source_value: ixy 0.06087 kg m^2
    image_value: ixy -0.06087 kg m^2
    relative: 0.187412
    scaled: 0.273955
    scale: its largest entry
  - source_link: bl_caster_rotation_link
    image_link: br_caster_rotation_link
    quantity: rotational inertia
    source_value: ixy 0.0007117 kg m^2
    image_value: ixy -0.0007117 kg m^2
    relative: 0.0878136
    scaled: 0.132284
    scale: its largest entry
  - source_link: head_pan_link
    image_link: head_pan_link
    quantity: rotational inertia
    source_value: iyz 0.0003142 kg m^2
    image_value: iyz -0.0003142 kg m^2
    relative: 0.079947
    scaled: 0.079947
    scale: its largest entry
artifacts:
  representations: {file: pr2.symmetry.npz, sha256: 8cefd6a36e8cda8c23f561d7d8444bb6c8abf6c829dca1f8c64a05d990b16be1}
