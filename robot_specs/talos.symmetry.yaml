schema_version: 1
generator: morphoid 0.1.0
document_sha256: 330f7af89f03bf6d82628df87b81a339f06699043239470b906afa5aa0be61f1
robot:
  name: talos
  source: example-robot-data:talos_data/robots/talos_reduced.urdf
  sha256: dd03ab48128523f7ffd93452ff9361e01dfd23c099540010e1ca200595bf13e9
  base: floating
  length_scale: 1.04122001412
  mass: 90.272192
joints:
- {name: leg_left_1_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_2_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_3_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_4_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_5_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_6_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_1_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_2_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_3_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_4_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_5_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_6_joint, type: revolute, nq: 1, nv: 1}
- {name: torso_1_joint, type: revolute, nq: 1, nv: 1}
- {name: torso_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_7_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_7_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_joint, type: revolute, nq: 1, nv: 1}
- {name: head_1_joint, type: revolute, nq: 1, nv: 1}
- {name: head_2_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['6 joints (gripper_left_inner_double_joint, gripper_left_fingertip_1_joint, gripper_left_fingertip_2_joint,
      gripper_left_motor_single_joint, gripper_left_inner_single_joint, gripper_left_fingertip_3_joint):
      mimics joint "gripper_left_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', '6 joints (gripper_right_inner_double_joint,
      gripper_right_fingertip_1_joint, gripper_right_fingertip_2_joint, gripper_right_motor_single_joint,
      gripper_right_inner_single_joint, gripper_right_fingertip_3_joint): mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model']
branches:
- label: b1
  dof: 6
  instances: [leg_left_1_joint, leg_right_1_joint]
- label: b2
  dof: 20
  instances: [torso_1_joint]
body_classes:
- links: [base_link]
  mass: 13.5381
  principal_moments: [0.0399402, 0.069886, 0.0823908]
- links: [leg_left_1_link, leg_right_1_link]
  mass: 1.88569
  principal_moments: [0.00264966, 0.00441811, 0.00599623]
- links: [leg_left_2_link, leg_right_2_link]
  mass: 2.37607
  principal_moments: [0.00333816, 0.00404402, 0.00422683]
- links: [leg_left_3_link, leg_right_3_link]
  mass: 6.82734
  principal_moments: [0.0244428, 0.111725, 0.123997]
- links: [leg_left_4_link, leg_right_4_link]
  mass: 3.63668
  principal_moments: [0.0116426, 0.029432, 0.0353164]
- links: [leg_left_5_link, leg_right_5_link]
  mass: 1.24433
  principal_moments: [0.00286034, 0.0100789, 0.0119817]
- links: [leg_left_6_link, leg_right_6_link]
  mass: 1.60457
  principal_moments: [0.00336343, 0.00574376, 0.00669828]
- links: [torso_1_link]
  mass: 3.02433
  principal_moments: [0.004292, 0.00747726, 0.00761374]
- links: [torso_2_link]
  mass: 17.56011
  principal_moments: [0.248063, 0.279891, 0.375451]
- links: [arm_left_1_link, arm_right_1_link]
  mass: 1.42896
  principal_moments: [0.00153901, 0.00568176, 0.00582523]
- links: [arm_left_2_link, arm_right_2_link]
  mass: 1.67729
  principal_moments: [0.00273377, 0.00793621, 0.00814102]
- links: [arm_left_3_link, arm_right_3_link]
  mass: 1.47029
  principal_moments: [0.00226525, 0.00418428, 0.00476548]
- links: [arm_left_4_link, arm_right_4_link]
  mass: 1.10216
  principal_moments: [0.000955186, 0.00218209, 0.00261273]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 1.77792
  principal_moments: [0.00227842, 0.00349487, 0.00437271]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 0.30931
  principal_moments: [0.000107, 0.000141, 0.000154]
- links: [arm_left_7_link, arm_right_7_link]
  mass: 1.523621
  principal_moments: [0.00204727, 0.00548791, 0.00601127]
- links: [gripper_left_motor_double_link, gripper_right_motor_double_link]
  mass: 0.16889
  principal_moments: [0.00111337, 0.00120217, 0.00133245]
- links: [head_1_link]
  mass: 0.65988
  principal_moments: [0.000909086, 0.00102383, 0.00124509]
- links: [head_2_link]
  mass: 1.42353
  principal_moments: [0.00446936, 0.0070889, 0.00734867]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      leg_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_motor_double_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      arm_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_right_motor_double_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      head_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 12, 13, 22, 23, 24, 25, 26, 27, 28, 29, 14, 15, 16,
        17, 18, 19, 20, 21, 30, 31]
      sign: [-1, -1, 1, 1, 1, -1, -1, -1, 1, 1, 1, -1, -1, 1, -1, -1, -1, 1, -1, -1, 1, 1, -1, -1, -1,
        1, -1, -1, 1, 1, 1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.061
      momentum_linear: 0.00553
      momentum_angular: 0.00906
      composite_inertia: 0.00549
      gravity_torque: 0.00259
      com: 0.00256
      parameters: 1.49
    diagnosis:
    - source_link: gripper_left_motor_double_link
      image_link: gripper_right_motor_double_link
      quantity: CoM
      source_value: '[-0.0227, 0.01781, -0.00977] m'
      image_value: '[0.0227, 0.01781, -0.00977] m'
      relative: 1.49038
      scaled: 0.0436027
      scale: L
      test: mass_matrix_js
      contribution: 0.454
    - source_link: gripper_right_motor_double_link
      image_link: gripper_left_motor_double_link
      quantity: CoM
      source_value: '[-0.0227, 0.01781, -0.00977] m'
      image_value: '[0.0227, 0.01781, -0.00977] m'
      relative: 1.49038
      scaled: 0.0436027
      scale: L
    - source_link: arm_left_4_link
      image_link: arm_right_4_link
      quantity: CoM
      source_value: '[-0.00655, 0.02107, -0.02612] m'
      image_value: '[-0.00655, -0.02107, -0.02612] m'
      relative: 1.23245
      scaled: 0.0404718
      scale: L
    - source_link: arm_right_4_link
      image_link: arm_left_4_link
      quantity: CoM
      source_value: '[-0.00655, 0.02107, -0.02612] m'
      image_value: '[-0.00655, -0.02107, -0.02612] m'
      relative: 1.23245
      scaled: 0.0404718
      scale: L
    - source_link: gripper_left_motor_single_link
      image_link: gripper_right_motor_single_link
      quantity: CoM
      source_value: '[0.02589, 0.03309, -0.1289] m'
      image_value: '[-0.02589, 0.03309, -0.1289] m'
      relative: 0.381997
      scaled: 0.0497301
      scale: L
    - source_link: gripper_right_motor_single_link
      image_link: gripper_left_motor_single_link
      quantity: CoM
      source_value: '[-0.02589, -0.03309, -0.1289] m'
      image_value: '[0.02589, -0.03309, -0.1289] m'
      relative: 0.381997
      scaled: 0.0497301
      scale: L
    - source_link: arm_left_6_link
      image_link: arm_right_6_link
      quantity: CoM
      source_value: '[2e-05, 0.00197, -0.00059] m'
      image_value: '[2e-05, -0.00197, -0.00059] m'
      relative: 0.378402
      scaled: 0.00378402
      scale: L
    - source_link: arm_right_6_link
      image_link: arm_left_6_link
      quantity: CoM
      source_value: '[2e-05, 0.00197, -0.00059] m'
      image_value: '[2e-05, -0.00197, -0.00059] m'
      relative: 0.378402
      scaled: 0.00378402
      scale: L
    - source_link: arm_left_3_link
      image_link: arm_right_3_link
      quantity: rotational inertia
      source_value: iyz 0.000609 kg m^2
      image_value: iyz -0.000609 kg m^2
      relative: 0.263735
      scaled: 0.409226
      scale: its largest entry
    - source_link: arm_right_3_link
      image_link: arm_left_3_link
      quantity: rotational inertia
      source_value: iyz 0.000609 kg m^2
      image_value: iyz -0.000609 kg m^2
      relative: 0.263735
      scaled: 0.409226
      scale: its largest entry
    - source_link: arm_left_1_link
      image_link: arm_right_1_link
      quantity: rotational inertia
      source_value: ixy 0.000731 kg m^2
      image_value: ixy -0.000731 kg m^2
      relative: 0.2505
      scaled: 0.356327
      scale: its largest entry
    - source_link: arm_right_1_link
      image_link: arm_left_1_link
      quantity: rotational inertia
      source_value: ixy 0.000731 kg m^2
      image_value: ixy -0.000731 kg m^2
      relative: 0.2505
      scaled: 0.356327
      scale: its largest entry
    - source_link: base_link
      image_link: base_link
      quantity: CoM
      source_value: '[-0.08222, -0.00838, -0.07261] m'
      image_value: '[-0.08222, 0.00838, -0.07261] m'
      relative: 0.152347
      scaled: 0.0160965
      scale: L
    - source_link: head_1_link
      image_link: head_1_link
      quantity: CoM
      source_value: '[0.0012, -0.00145, 0.02165] m'
      image_value: '[0.0012, 0.00145, 0.02165] m'
      relative: 0.133446
      scaled: 0.00278519
      scale: L
    link_residuals:
      base_link: [0.0, 0.0, 0.152347, 0.0, 0.0, 0.0, 0.0, 0.00203152, 0.0, 0.0230065, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      leg_left_1_link: [0.0, 0.0, 0.000808003, 0.0, 0.0, 0.0, 0.0, 0.00809574, 0.0, 0.0197334, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      leg_left_2_link: [0.0, 0.0, 0.0247081, 0.0, 0.0, 0.0, 0.0, 0.0335549, 0.0, 0.00920532, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      leg_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_6_link: [0.0, 0.0, 0.00592973, 0.0, 0.0, 0.0, 0.0, 0.00346008, 0.0, 0.00367633, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      leg_right_1_link: [0.0, 0.0, 0.000808003, 0.0, 0.0, 0.0, 0.0, 0.00809574, 0.0, 0.0197334, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      leg_right_2_link: [0.0, 0.0, 0.0247081, 0.0, 0.0, 0.0, 0.0, 0.0335549, 0.0, 0.00920532, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      leg_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_6_link: [0.0, 0.0, 0.00592973, 0.0, 0.0, 0.0, 0.0, 0.00346008, 0.0, 0.00367633, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      torso_1_link: [0.0, 0.0, 0.00033818, 0.0, 0.0, 0.0, 0.0, 0.00017388, 0.0, 0.00017388, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      torso_2_link: [0.0, 0.0, 0.00623297, 0.0, 0.0, 0.0, 0.0, 0.00241242, 0.0, 2.64271e-05, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      arm_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.176537, 0.0, 0.01449, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      arm_left_2_link: [0.0, 0.0, 0.0161667, 0.0, 0.0, 0.0, 0.0, 0.00239453, 0.0, 0.00513115, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      arm_left_3_link: [0.0, 0.0, 0.127771, 0.0, 0.0, 0.0, 0.0, 0.0454398, 0.0, 0.180868, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      arm_left_4_link: [0.0, 0.0, 1.23245, 0.0, 0.0, 0.0, 0.0, 0.0571337, 0.0, 0.222312, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      arm_left_5_link: [0.0, 0.0, 0.0353007, 0.0, 0.0, 0.0, 0.0, 0.00430202, 0.0, 0.0320997, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      arm_left_6_link: [0.0, 0.0, 0.378402, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      arm_left_7_link: [0.0, 0.381997, 0.10686, 0.0, 0.0, 0.0, 0.0, 0.0943501, 0.0943501, 0.045288, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_motor_double_link: [0.0, 1.49038, 0.0, 0.0, 0.0, 0.0, 0.0, 0.06629, 0.035986, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.176537, 0.0, 0.01449, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      arm_right_2_link: [0.0, 0.0, 0.0161667, 0.0, 0.0, 0.0, 0.0, 0.00239453, 0.0, 0.00513115, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      arm_right_3_link: [0.0, 0.0, 0.127771, 0.0, 0.0, 0.0, 0.0, 0.0454398, 0.0, 0.180868, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      arm_right_4_link: [0.0, 0.0, 1.23245, 0.0, 0.0, 0.0, 0.0, 0.0571337, 0.0, 0.222312, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      arm_right_5_link: [0.0, 0.0, 0.0353007, 0.0, 0.0, 0.0, 0.0, 0.00430202, 0.0, 0.0320997, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      arm_right_6_link: [0.0, 0.0, 0.378402, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      arm_right_7_link: [0.0, 0.381997, 0.10686, 0.0, 0.0, 0.0, 0.0, 0.0943501, 0.0943501, 0.045288, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_right_motor_double_link: [0.0, 1.49038, 0.0, 0.0, 0.0, 0.0, 0.0, 0.06629, 0.035986, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_1_link: [0.0, 0.0, 0.133446, 0.0, 0.0, 0.0, 0.0, 0.00432281, 0.0, 0.0443088, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.00535574, 0.0, 0.0, 0.0, 0.0, 0.00458767, 0.0, 0.0080743, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.061
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: gripper_right_motor_double_link CoM (s_xz)
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of leg_left_2_joint through [-0.02, -0.085, 0.271] m; nearest
    joint of the same type is leg_right_2_joint, its line through [-0.02, -0.085, -0.271] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of leg_left_2_joint through [-0.02, 0.085, 0.271] m; nearest
    joint of the same type is leg_left_2_joint, its line through [-0.02, 0.085, -0.271] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: talos.symmetry.npz, sha256: 76dcc4eb981ae35ea42810998be9fd0c7e7c84b3f24502f71f99e5ff53d68b45}
