schema_version: 1
generator: morphoid 0.1.0
robot:
  name: talos
  source: example-robot-data:talos_data/robots/talos_reduced.urdf
  sha256: dd03ab48128523f7ffd93452ff9361e01dfd23c099540010e1ca200595bf13e9
  base: floating
  length_scale: 1.0412200141227699
  mass: 90.27219200000002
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
  warnings: ['joint "gripper_left_inner_double_joint": mimics joint "gripper_left_joint"; morphoid treats
      mimic joints as independent joints (pinocchio''s default), so the symmetries found hold for the
      unconstrained model', 'joint "gripper_left_fingertip_1_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_fingertip_2_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_motor_single_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_inner_single_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_fingertip_3_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_inner_double_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_fingertip_1_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_fingertip_2_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_motor_single_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_inner_single_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_fingertip_3_joint": mimics joint "gripper_right_joint";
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
  principal_moments: [0.03994019578515309, 0.06988603908612365, 0.08239076512872319]
- links: [leg_left_1_link, leg_right_1_link]
  mass: 1.88569
  principal_moments: [0.0026496564474110993, 0.004418110024903032, 0.00599623352768587]
- links: [leg_left_2_link, leg_right_2_link]
  mass: 2.37607
  principal_moments: [0.003338157333700606, 0.004044017257415552, 0.004226825408883841]
- links: [leg_left_3_link, leg_right_3_link]
  mass: 6.82734
  principal_moments: [0.024442803475951912, 0.11172521690010764, 0.12399697962394039]
- links: [leg_left_4_link, leg_right_4_link]
  mass: 3.63668
  principal_moments: [0.011642613679159829, 0.029431970689101927, 0.035316415631738235]
- links: [leg_left_5_link, leg_right_5_link]
  mass: 1.24433
  principal_moments: [0.0028603385538621237, 0.010078936315703392, 0.011981725130434485]
- links: [leg_left_6_link, leg_right_6_link]
  mass: 1.60457
  principal_moments: [0.0033634304215134523, 0.005743757996382393, 0.006698278440859171]
- links: [torso_1_link]
  mass: 3.02433
  principal_moments: [0.004291999394080185, 0.007477263372785632, 0.007613737233134182]
- links: [torso_2_link]
  mass: 17.56011
  principal_moments: [0.24806308625927312, 0.27989059025278357, 0.37545117081331825]
- links: [arm_left_1_link, arm_right_1_link]
  mass: 1.42896
  principal_moments: [0.0015390088351935943, 0.005681756570249018, 0.005825234594557387]
- links: [arm_left_2_link, arm_right_2_link]
  mass: 1.67729
  principal_moments: [0.002733770546620033, 0.007936208305703216, 0.008141021147676756]
- links: [arm_left_3_link, arm_right_3_link]
  mass: 1.47029
  principal_moments: [0.0022652455882669945, 0.004184278333131491, 0.004765476078601516]
- links: [arm_left_4_link, arm_right_4_link]
  mass: 1.10216
  principal_moments: [0.0009551859515012378, 0.002182087589206779, 0.002612726459291983]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 1.77792
  principal_moments: [0.00227842459007201, 0.0034948663157019755, 0.004372709094226014]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 0.30931
  principal_moments: [0.000107, 0.000141, 0.000154]
- links: [arm_left_7_link, arm_right_7_link]
  mass: 1.5236210000000001
  principal_moments: [0.0020472660122056647, 0.005487906999825987, 0.00601127004016449]
- links: [gripper_left_motor_double_link, gripper_right_motor_double_link]
  mass: 0.16889
  principal_moments: [0.0011133747699872232, 0.0012021739427477485, 0.0013324512872650285]
- links: [head_1_link]
  mass: 0.65988
  principal_moments: [0.0009090861314789653, 0.0010238284248945638, 0.001245085443626471]
- links: [head_2_link]
  mass: 1.42353
  principal_moments: [0.00446935882307494, 0.00708890448117033, 0.007348670732326827]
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
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
rejected:
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_5_joint by 3.14, arm_right_5_joint by
    3.14, gripper_left_joint by 2.09 (+1 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0569
    momentum_linear: 0.00413
    momentum_angular: 0.00679
    composite_inertia: 0.00452
    gravity_torque: 0.00242
    com: 0.00252
    parameters: 1.23
  diagnosis:
  - source_link: gripper_left_motor_single_link
    image_link: gripper_right_motor_single_link
    quantity: CoM
    source_value: '[-0.02589, -0.03309, -0.1289] m'
    image_value: '[-0.02589, 0.03309, -0.1289] m'
    relative: 0.4882304229283825
    scaled: 0.0635601
    scale: L
    test: mass_matrix_js
    contribution: 0.0987
  - source_link: arm_left_4_link
    image_link: arm_right_4_link
    quantity: CoM
    source_value: '[-0.00655, 0.02107, -0.02612] m'
    image_value: '[-0.00655, -0.02107, -0.02612] m'
    relative: 1.2324473254469128
    scaled: 0.0404718
    scale: L
  - source_link: arm_right_4_link
    image_link: arm_left_4_link
    quantity: CoM
    source_value: '[-0.00655, 0.02107, -0.02612] m'
    image_value: '[-0.00655, -0.02107, -0.02612] m'
    relative: 1.2324473254469128
    scaled: 0.0404718
    scale: L
  - source_link: gripper_left_motor_double_link
    image_link: gripper_right_motor_double_link
    quantity: CoM
    source_value: '[0.0227, 0.01781, 0.00977] m'
    image_value: '[0.0227, 0.01781, -0.00977] m'
    relative: 0.6414530071040458
    scaled: 0.0187664
    scale: L
  - source_link: gripper_right_motor_double_link
    image_link: gripper_left_motor_double_link
    quantity: CoM
    source_value: '[0.0227, 0.01781, 0.00977] m'
    image_value: '[0.0227, 0.01781, -0.00977] m'
    relative: 0.6414530071040456
    scaled: 0.0187664
    scale: L
  - source_link: arm_left_7_link
    image_link: arm_right_7_link
    quantity: CoM
    source_value: '[-0.007525, 0.001378, -0.02463] m'
    image_value: '[0.007525, 0.001378, -0.02463] m'
    relative: 0.5835431529949106
    scaled: 0.0144542
    scale: L
  - source_link: arm_right_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[-0.007525, 0.001378, -0.02463] m'
    image_value: '[0.007525, 0.001378, -0.02463] m'
    relative: 0.5835431529949106
    scaled: 0.0144542
    scale: L
  - source_link: arm_left_3_link
    image_link: arm_right_3_link
    quantity: rotational inertia
    source_value: iyz 0.000609 kg m^2
    image_value: iyz -0.000609 kg m^2
    relative: 0.26373492976465895
    scaled: 0.409226
    scale: its largest entry
  - source_link: arm_right_3_link
    image_link: arm_left_3_link
    quantity: rotational inertia
    source_value: iyz 0.000609 kg m^2
    image_value: iyz -0.000609 kg m^2
    relative: 0.26373492976465895
    scaled: 0.409226
    scale: its largest entry
  - source_link: arm_left_1_link
    image_link: arm_right_1_link
    quantity: rotational inertia
    source_value: ixy 0.000731 kg m^2
    image_value: ixy -0.000731 kg m^2
    relative: 0.25050024120364506
    scaled: 0.356327
    scale: its largest entry
  - source_link: arm_right_1_link
    image_link: arm_left_1_link
    quantity: rotational inertia
    source_value: ixy 0.000731 kg m^2
    image_value: ixy -0.000731 kg m^2
    relative: 0.25050024120364506
    scaled: 0.356327
    scale: its largest entry
  - source_link: base_link
    image_link: base_link
    quantity: CoM
    source_value: '[-0.08222, -0.00838, -0.07261] m'
    image_value: '[-0.08222, 0.00838, -0.07261] m'
    relative: 0.15234749027386993
    scaled: 0.0160965
    scale: L
  - source_link: head_1_link
    image_link: head_1_link
    quantity: CoM
    source_value: '[0.0012, -0.00145, 0.02165] m'
    image_value: '[0.0012, 0.00145, 0.02165] m'
    relative: 0.1334458638836639
    scaled: 0.00278519
    scale: L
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
  representations: {file: talos.symmetry.npz, sha256: 285afc7c90c521723dfda60609171c7fe273c5536c0638f9ee3eab708a77ce3d}
