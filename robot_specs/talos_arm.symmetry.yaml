schema_version: 1
generator: morphoid 0.1.0
document_sha256: ebce8b9bbcca8d68cd547d4986b4c1adeb91011bf669759650d861c190be0db1
robot:
  name: talos_arm
  source: example-robot-data:talos_data/robots/talos_left_arm.urdf
  sha256: b9c94fbc1db2d56b65abf963f5a4919b89fd5a2923e73c87e10f0dc98dfbc20d
  base: fixed
  length_scale: 0.647404923309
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
  warnings: ['6 joints (gripper_left_inner_double_joint, gripper_left_fingertip_1_joint, gripper_left_fingertip_2_joint,
      gripper_left_motor_single_joint, gripper_left_inner_single_joint, gripper_left_fingertip_3_joint):
      mimics joint "gripper_left_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model']
branches:
- label: b1
  dof: 7
  instances: [arm_left_2_joint]
body_classes:
- links: [arm_left_1_link]
  mass: 1.42896
  principal_moments: [0.00153901, 0.00568176, 0.00582523]
- links: [arm_left_2_link]
  mass: 1.67729
  principal_moments: [0.00273377, 0.00793621, 0.00814102]
- links: [arm_left_3_link]
  mass: 1.47029
  principal_moments: [0.00226525, 0.00418428, 0.00476548]
- links: [arm_left_4_link]
  mass: 1.10216
  principal_moments: [0.000955186, 0.00218209, 0.00261273]
- links: [arm_left_5_link]
  mass: 1.77792
  principal_moments: [0.00227842, 0.00349487, 0.00437271]
- links: [arm_left_6_link]
  mass: 0.30931
  principal_moments: [0.000107, 0.000141, 0.000154]
- links: [arm_left_7_link]
  mass: 1.523621
  principal_moments: [0.00204727, 0.00548791, 0.00601127]
- links: [gripper_left_motor_double_link]
  mass: 0.16889
  principal_moments: [0.00111337, 0.00120217, 0.00133245]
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
- name: r180_[0,0.946,0.324]
  description: rotation by 180 deg about [0,0.946,0.324]
  R: [[-1.0, 0.0, 0.0], [0.0, 0.7901903449, 0.6128615005], [0.0, 0.6128615005, -0.7901903449]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_3_joint by 3.14 (64% of its range), arm_left_2_joint
    by 0.921 (32% of its range); limit residual 0.643 > 0.1; --ignore-limits keeps it'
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
    relative: 1.02292
    scaled: 0.0957789
    scale: L
    test: com
    contribution: 0.624
  - source_link: arm_left_3_link
    image_link: arm_left_3_link
    quantity: joint origin
    source_value: '[-0.00493, 0, 0] m'
    image_value: '[0.00493, 0, 0] m'
    relative: 1.523
    scaled: 0.01523
    scale: L
- name: s_n[0,0.324,-0.946]
  description: reflection through the plane with normal [0,0.324,-0.946]
  R: [[1.0, 0.0, 0.0], [0.0, 0.7901903449, 0.6128615005], [0.0, 0.6128615005, -0.7901903449]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_5_joint by 3.14 (62% of its range), arm_left_2_joint
    by 0.921 (32% of its range); limit residual 0.621 > 0.1; --ignore-limits keeps it'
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
    relative: 1.49038
    scaled: 0.0701261
    scale: L
    test: mass_matrix_js
    contribution: 0.536
  - source_link: gripper_left_motor_single_link
    image_link: gripper_left_motor_single_link
    quantity: CoM
    source_value: '[-0.02589, -0.03309, -0.1289] m'
    image_value: '[0.02589, -0.03309, -0.1289] m'
    relative: 0.381997
    scaled: 0.0799809
    scale: L
    test: mass_matrix_js
    contribution: 0.252
  - source_link: arm_left_4_link
    image_link: arm_left_4_link
    quantity: CoM
    source_value: '[-0.00655, 0.02107, -0.02612] m'
    image_value: '[-0.00655, -0.02107, -0.02612] m'
    relative: 1.23245
    scaled: 0.0650906
    scale: L
  - source_link: arm_left_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[-0.007525, 0.001378, -0.02463] m'
    image_value: '[0.007525, 0.001378, -0.02463] m'
    relative: 0.583543
    scaled: 0.0232467
    scale: L
  - source_link: arm_left_3_link
    image_link: arm_left_3_link
    quantity: rotational inertia
    source_value: iyz 0.000609 kg m^2
    image_value: iyz -0.000609 kg m^2
    relative: 0.263735
    scaled: 0.409226
    scale: its largest entry
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_3_joint by 3.14 (64% of its range), arm_left_5_joint
    by 3.14 (62% of its range); limit residual 0.643 > 0.1; --ignore-limits keeps it'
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
    relative: 0.381997
    scaled: 0.0799809
    scale: L
    test: mass_matrix_js
    contribution: 0.391
  - source_link: arm_left_5_link
    image_link: arm_left_5_link
    quantity: CoM
    source_value: '[6e-05, 0.00326, -0.1847] m'
    image_value: '[-6e-05, 0.00326, -0.1847] m'
    relative: 0.000649707
    scaled: 0.000185355
    scale: L
    test: mass_matrix_js
    contribution: 0.102
  - source_link: arm_left_3_link
    image_link: arm_left_3_link
    quantity: joint origin
    source_value: '[-0.00493, 0, 0] m'
    image_value: '[0.00493, 0, 0] m'
    relative: 1.523
    scaled: 0.01523
    scale: L
  - source_link: gripper_left_motor_double_link
    image_link: gripper_left_motor_double_link
    quantity: CoM
    source_value: '[-0.0227, 0.01781, -0.00977] m'
    image_value: '[0.0227, 0.01781, -0.00977] m'
    relative: 1.49038
    scaled: 0.0701261
    scale: L
  - source_link: arm_left_4_link
    image_link: arm_left_4_link
    quantity: CoM
    source_value: '[-0.00655, 0.02107, -0.02612] m'
    image_value: '[-0.00655, -0.02107, -0.02612] m'
    relative: 1.23245
    scaled: 0.0650906
    scale: L
  - source_link: arm_left_2_link
    image_link: arm_left_2_link
    quantity: CoM
    source_value: '[-0.031, 0.00049, -0.05209] m'
    image_value: '[0.031, 0.00049, -0.05209] m'
    relative: 1.02279
    scaled: 0.095767
    scale: L
  - source_link: arm_left_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[-0.007525, 0.001378, -0.02463] m'
    image_value: '[0.007525, 0.001378, -0.02463] m'
    relative: 0.583543
    scaled: 0.0232467
    scale: L
artifacts:
  representations: {file: talos_arm.symmetry.npz, sha256: af3058a7c2f00789320c9a17cd57c7a7cf401609056f0bb17f8182e67961c0c1}
