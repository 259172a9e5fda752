schema_version: 1
generator: morphoid 0.1.0
robot:
  name: tiago_pro
  source: example-robot-data:tiago_pro_description/robots/tiago_pro.urdf
  sha256: 69361d508b973ced8e74201564092d4b0adaa178b8e84b6e42b640fcea3ec0e3
  base: fixed
  length_scale: 1.1243985763498732
  mass: 61.445274602709546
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
  warnings: ['joint "gripper_left_inner_finger_left_joint": mimics joint "gripper_left_finger_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_fingertip_left_joint": mimics joint "gripper_left_finger_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_inner_finger_right_joint": mimics joint
      "gripper_left_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s default),
      so the symmetries found hold for the unconstrained model', 'joint "gripper_left_outer_finger_right_joint":
      mimics joint "gripper_left_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "gripper_left_fingertip_right_joint":
      mimics joint "gripper_left_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "gripper_right_inner_finger_left_joint":
      mimics joint "gripper_right_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "gripper_right_fingertip_left_joint":
      mimics joint "gripper_right_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "gripper_right_inner_finger_right_joint":
      mimics joint "gripper_right_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "gripper_right_outer_finger_right_joint":
      mimics joint "gripper_right_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "gripper_right_fingertip_right_joint":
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
  mass: 40.857732301866754
  principal_moments: [0.39250299236529107, 0.7333078062035475, 0.907514885372009]
- links: [wheel_front_left_link, wheel_front_right_link, wheel_rear_left_link, wheel_rear_right_link]
  mass: 0.70767
  principal_moments: [0.00035491999999996525, 0.00035528910596987833, 0.00040131089403015654]
- links: [torso_lift_link]
  mass: 3.43808005760296
  principal_moments: [0.01778476929736331, 0.0298629792935919, 0.03018805730946182]
- links: [arm_left_1_link, arm_left_3_link, arm_right_1_link, arm_right_3_link]
  mass: 1.1325
  principal_moments: [0.0009385346856355863, 0.0023801689605820833, 0.0025540063537823326]
- links: [arm_left_2_link, arm_left_4_link, arm_right_2_link, arm_right_4_link]
  mass: 1.0436
  principal_moments: [0.0008281685604367812, 0.0015195113539308012, 0.0016366900856324223]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 0.310763344920608
  principal_moments: [0.0003040169839059712, 0.0014014508697400912, 0.0014979851376135402]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 1.34587360139295
  principal_moments: [0.0009976388352233038, 0.0011898218608522256, 0.0012661807668944754]
- links: [arm_left_7_link, arm_right_7_link]
  mass: 0.475823020899102
  principal_moments: [0.0003734307924191593, 0.0005039082843827772, 0.0005763005356537587]
- links: [gripper_left_outer_finger_left_link, gripper_left_outer_finger_right_link, gripper_right_outer_finger_left_link,
    gripper_right_outer_finger_right_link]
  mass: 0.0159887772377711
  principal_moments: [4.382025916531311e-07, 6.036910681407146e-06, 6.1497269318820325e-06]
- links: [gripper_left_inner_finger_left_link, gripper_left_inner_finger_right_link, gripper_right_inner_finger_left_link,
    gripper_right_inner_finger_right_link]
  mass: 0.018619
  principal_moments: [2.547100000000006e-07, 4.880600000000007e-06, 4.957300000000011e-06]
- links: [gripper_left_fingertip_left_link, gripper_left_fingertip_right_link, gripper_right_fingertip_left_link,
    gripper_right_fingertip_right_link]
  mass: 0.0335029606041878
  principal_moments: [1.6511728411542284e-06, 2.8442813574110766e-06, 3.6975060696088355e-06]
- links: [head_1_link]
  mass: 0.15566
  principal_moments: [0.00031528792774174414, 0.0003502219668580437, 0.0005389101054002119]
- links: [head_2_link]
  mass: 0.921359357446667
  principal_moments: [0.002807995857068001, 0.005285511196238868, 0.00673605787918452]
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
rejected:
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: arm_left_7_joint by 3.14, arm_right_7_joint by
    3.14; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0821
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.00323
    com: 0.00428
    parameters: 0.447
  diagnosis:
  - source_link: arm_left_5_link
    image_link: arm_right_5_link
    quantity: CoM
    source_value: '[9.892e-05, 0.02759, 0.238] m'
    image_value: '[1.105e-05, -0.02759, 0.238] m'
    relative: 0.23031480529798842
    scaled: 0.0490677
    scale: L
    test: mass_matrix_js
    contribution: 0.668
  - source_link: arm_left_6_link
    image_link: arm_right_6_link
    quantity: CoM
    source_value: '[0.03177, -0.006515, -0.001394] m'
    image_value: '[0.03177, -0.006515, 0.001394] m'
    relative: 0.08591288107407107
    scaled: 0.00247993
    scale: L
    test: mass_matrix_js
    contribution: 0.204
  - source_link: arm_left_5_link
    image_link: arm_right_5_link
    quantity: rotational inertia
    source_value: iyz -0.0003277 kg m^2
    image_value: iyz 0.0003277 kg m^2
    relative: 0.4469710392297655
    scaled: 0.661392
    scale: its largest entry
  - source_link: arm_right_5_link
    image_link: arm_left_5_link
    quantity: rotational inertia
    source_value: iyz -0.0003277 kg m^2
    image_value: iyz 0.0003277 kg m^2
    relative: 0.44697103922976533
    scaled: 0.661392
    scale: its largest entry
  - source_link: arm_left_2_link
    image_link: arm_right_2_link
    quantity: rotational inertia
    source_value: iyz 0.0001584 kg m^2
    image_value: iyz -0.0001584 kg m^2
    relative: 0.18855798675352672
    scaled: 0.280338
    scale: its largest entry
  - source_link: arm_right_2_link
    image_link: arm_left_2_link
    quantity: rotational inertia
    source_value: iyz 0.0001584 kg m^2
    image_value: iyz -0.0001584 kg m^2
    relative: 0.18855798675352667
    scaled: 0.280338
    scale: its largest entry
  - source_link: arm_left_4_link
    image_link: arm_right_4_link
    quantity: rotational inertia
    source_value: iyz -0.0001584 kg m^2
    image_value: iyz 0.0001584 kg m^2
    relative: 0.18855597079191713
    scaled: 0.280335
    scale: its largest entry
  - source_link: arm_right_4_link
    image_link: arm_left_4_link
    quantity: rotational inertia
    source_value: iyz -0.0001584 kg m^2
    image_value: iyz 0.0001584 kg m^2
    relative: 0.18855597079191702
    scaled: 0.280335
    scale: its largest entry
  - source_link: head_2_link
    image_link: head_2_link
    quantity: rotational inertia
    source_value: ixz 0.0005501 kg m^2
    image_value: ixz -0.0005501 kg m^2
    relative: 0.18455544173576355
    scaled: 0.249425
    scale: its largest entry
  - source_link: arm_left_1_link
    image_link: arm_right_1_link
    quantity: CoM
    source_value: '[-0.004392, 0.01618, -0.08167] m'
    image_value: '[0.004392, 0.01618, -0.08167] m'
    relative: 0.10535310832255357
    scaled: 0.00781165
    scale: L
  - source_link: arm_right_1_link
    image_link: arm_left_1_link
    quantity: CoM
    source_value: '[-0.004392, 0.01618, -0.08167] m'
    image_value: '[0.004392, 0.01618, -0.08167] m'
    relative: 0.10535276510864919
    scaled: 0.00781165
    scale: L
  - source_link: arm_right_6_link
    image_link: arm_left_6_link
    quantity: CoM
    source_value: '[0.03177, -0.006515, -0.001394] m'
    image_value: '[0.03177, -0.006515, 0.001394] m'
    relative: 0.08591288107407197
    scaled: 0.00247993
    scale: L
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
artifacts:
  representations: {file: tiago_pro.symmetry.npz, sha256: 7aa49fe9c5029c2218eafeb88677fe77ca1fa84f38e023a6655b7af99d9bb07e}
