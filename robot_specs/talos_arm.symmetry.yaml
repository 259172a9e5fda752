schema_version: 1
generator: morphoid 0.1.0
robot:
  name: talos_arm
  source: example-robot-data:talos_data/robots/talos_left_arm.urdf
  sha256: b9c94fbc1db2d56b65abf963f5a4919b89fd5a2923e73c87e10f0dc98dfbc20d
  base: fixed
  length_scale: 0.6474049233092068
  mass: 9.458441
joints:
- {name: arm_left_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_7_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_joint, type: revolute, nq: 1, nv: 1}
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
      hold for the unconstrained model']
branches:
- label: b1
  dof: 7
  instances: [arm_left_2_joint]
body_classes:
- links: [arm_left_1_link]
  mass: 1.42896
  principal_moments: [0.0015390088351935943, 0.005681756570249018, 0.005825234594557387]
- links: [arm_left_2_link]
  mass: 1.67729
  principal_moments: [0.002733770546620033, 0.007936208305703216, 0.008141021147676756]
- links: [arm_left_3_link]
  mass: 1.47029
  principal_moments: [0.0022652455882669945, 0.004184278333131491, 0.004765476078601516]
- links: [arm_left_4_link]
  mass: 1.10216
  principal_moments: [0.0009551859515012378, 0.002182087589206779, 0.002612726459291983]
- links: [arm_left_5_link]
  mass: 1.77792
  principal_moments: [0.00227842459007201, 0.0034948663157019755, 0.004372709094226014]
- links: [arm_left_6_link]
  mass: 0.30931
  principal_moments: [0.000107, 0.000141, 0.000154]
- links: [arm_left_7_link]
  mass: 1.5236210000000001
  principal_moments: [0.0020472660122056647, 0.005487906999825987, 0.00601127004016449]
- links: [gripper_left_motor_double_link]
  mass: 0.16889
  principal_moments: [0.0011133747699872232, 0.0012021739427477485, 0.0013324512872650285]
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
      perm: [0, 1, 2, 3, 4, 5, 6]
      sign: [1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      arm_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_motor_double_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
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
rejected:
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_5_joint by 3.14, arm_left_3_joint by 3.14;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0926
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.00451
    com: 0.0352
    parameters: 1.52
  diagnosis:
  - source_link: gripper_left_motor_single_link
    image_link: gripper_left_motor_single_link
    quantity: CoM
    source_value: '[-0.02589, -0.03309, -0.1289] m'
    image_value: '[0.02589, -0.03309, -0.1289] m'
    relative: 0.38199714867525686
    scaled: 0.0799809
    scale: L
    test: mass_matrix_js
    contribution: 0.391
  - source_link: arm_left_5_link
    image_link: arm_left_5_link
    quantity: CoM
    source_value: '[6e-05, 0.00326, -0.1847] m'
    image_value: '[-6e-05, 0.00326, -0.1847] m'
    relative: 0.0006497065040269242
    scaled: 0.000185355
    scale: L
    test: mass_matrix_js
    contribution: 0.102
  - source_link: arm_left_3_link
    image_link: arm_left_3_link
    quantity: joint origin
    source_value: '[-0.00493, 0, 0] m'
    image_value: '[0.00493, 0, 0] m'
    relative: 1.5230035554256618
    scaled: 0.01523
    scale: L
  - source_link: gripper_left_motor_double_link
    image_link: gripper_left_motor_double_link
    quantity: CoM
    source_value: '[-0.0227, 0.01781, -0.00977] m'
    image_value: '[0.0227, 0.01781, -0.00977] m'
    relative: 1.4903769970585317
    scaled: 0.0701261
    scale: L
  - source_link: arm_left_4_link
    image_link: arm_left_4_link
    quantity: CoM
    source_value: '[-0.00655, 0.02107, -0.02612] m'
    image_value: '[-0.00655, -0.02107, -0.02612] m'
    relative: 1.2324473254469144
    scaled: 0.0650906
    scale: L
  - source_link: arm_left_2_link
    image_link: arm_left_2_link
    quantity: CoM
    source_value: '[-0.031, 0.00049, -0.05209] m'
    image_value: '[0.031, 0.00049, -0.05209] m'
    relative: 1.02278928494857
    scaled: 0.095767
    scale: L
  - source_link: arm_left_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[-0.007525, 0.001378, -0.02463] m'
    image_value: '[0.007525, 0.001378, -0.02463] m'
    relative: 0.5835431529949106
    scaled: 0.0232467
    scale: L
- name: r180_[0,0.946,0.324]
  description: rotation by 180 deg about [0,0.946,0.324]
  R: [[-1.0, 0.0, 0.0], [0.0, 0.7901903449206715, 0.612861500499216], [0.0, 0.612861500499216, -0.7901903449206713]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_3_joint by 3.14, arm_left_2_joint by 0.921;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000316
    com: 0.0321
    parameters: 1.52
  diagnosis:
  - source_link: arm_left_2_link
    image_link: arm_left_2_link
    quantity: CoM
    source_value: '[-0.031, -0.00049, -0.05209] m'
    image_value: '[0.031, 0.00049, -0.05209] m'
    relative: 1.0229170458073542
    scaled: 0.0957789
    scale: L
    test: com
    contribution: 0.624
  - source_link: arm_left_3_link
    image_link: arm_left_3_link
    quantity: joint origin
    source_value: '[-0.00493, 0, 0] m'
    image_value: '[0.00493, 0, 0] m'
    relative: 1.5230035554256618
    scaled: 0.01523
    scale: L
- name: s_n[0,0.324,-0.946]
  description: reflection through the plane with normal [0,0.324,-0.946]
  R: [[1.0, 0.0, 0.0], [0.0, 0.7901903449206715, 0.612861500499216], [0.0, 0.612861500499216, -0.7901903449206713]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_5_joint by 3.14, arm_left_2_joint by 0.921;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0926
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.00457
    com: 0.00358
    parameters: 1.49
  diagnosis:
  - source_link: gripper_left_motor_double_link
    image_link: gripper_left_motor_double_link
    quantity: CoM
    source_value: '[-0.0227, 0.01781, -0.00977] m'
    image_value: '[0.0227, 0.01781, -0.00977] m'
    relative: 1.4903769970585314
    scaled: 0.0701261
    scale: L
    test: mass_matrix_js
    contribution: 0.536
  - source_link: gripper_left_motor_single_link
    image_link: gripper_left_motor_single_link
    quantity: CoM
    source_value: '[-0.02589, -0.03309, -0.1289] m'
    image_value: '[0.02589, -0.03309, -0.1289] m'
    relative: 0.38199714867525686
    scaled: 0.0799809
    scale: L
    test: mass_matrix_js
    contribution: 0.252
  - source_link: arm_left_4_link
    image_link: arm_left_4_link
    quantity: CoM
    source_value: '[-0.00655, 0.02107, -0.02612] m'
    image_value: '[-0.00655, -0.02107, -0.02612] m'
    relative: 1.2324473254469146
    scaled: 0.0650906
    scale: L
  - source_link: arm_left_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[-0.007525, 0.001378, -0.02463] m'
    image_value: '[0.007525, 0.001378, -0.02463] m'
    relative: 0.5835431529949106
    scaled: 0.0232467
    scale: L
  - source_link: arm_left_3_link
    image_link: arm_left_3_link
    quantity: rotational inertia
    source_value: iyz 0.000609 kg m^2
    image_value: iyz -0.000609 kg m^2
    relative: 0.26373492976465884
    scaled: 0.409226
    scale: its largest entry
artifacts:
  representations: {file: talos_arm.symmetry.npz, sha256: af3058a7c2f00789320c9a17cd57c7a7cf401609056f0bb17f8182e67961c0c1}
