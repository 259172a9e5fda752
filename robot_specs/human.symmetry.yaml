schema_version: 1
generator: morphoid 0.1.0
robot:
  name: human
  source: example-robot-data:human_description/robots/human.urdf
  sha256: dd07967adaa5d4b4aee3e1537ccedca80cff996a2cda04090e0d88ca7c792c90
  base: floating
  length_scale: 1.0138471285159316
  mass: 74.712
joints:
- {name: left_hip_Z, type: revolute, nq: 1, nv: 1}
- {name: left_hip_X, type: revolute, nq: 1, nv: 1}
- {name: left_hip_Y, type: revolute, nq: 1, nv: 1}
- {name: left_knee_Z, type: revolute, nq: 1, nv: 1}
- {name: left_ankle_Z, type: revolute, nq: 1, nv: 1}
- {name: left_ankle_X, type: revolute, nq: 1, nv: 1}
- {name: middle_lumbar_Z, type: revolute, nq: 1, nv: 1}
- {name: middle_lumbar_X, type: revolute, nq: 1, nv: 1}
- {name: middle_thoracic_Z, type: revolute, nq: 1, nv: 1}
- {name: middle_thoracic_X, type: revolute, nq: 1, nv: 1}
- {name: middle_thoracic_Y, type: revolute, nq: 1, nv: 1}
- {name: left_clavicle_joint_X, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_Z, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_X, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_Y, type: revolute, nq: 1, nv: 1}
- {name: left_elbow_Z, type: revolute, nq: 1, nv: 1}
- {name: left_elbow_Y, type: revolute, nq: 1, nv: 1}
- {name: left_wrist_Z, type: revolute, nq: 1, nv: 1}
- {name: left_wrist_X, type: revolute, nq: 1, nv: 1}
- {name: middle_cervical_Z, type: revolute, nq: 1, nv: 1}
- {name: middle_cervical_X, type: revolute, nq: 1, nv: 1}
- {name: middle_cervical_Y, type: revolute, nq: 1, nv: 1}
- {name: right_clavicle_joint_X, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_Z, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_X, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_Y, type: revolute, nq: 1, nv: 1}
- {name: right_elbow_Z, type: revolute, nq: 1, nv: 1}
- {name: right_elbow_Y, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_Z, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_X, type: revolute, nq: 1, nv: 1}
- {name: right_hip_Z, type: revolute, nq: 1, nv: 1}
- {name: right_hip_X, type: revolute, nq: 1, nv: 1}
- {name: right_hip_Y, type: revolute, nq: 1, nv: 1}
- {name: right_knee_Z, type: revolute, nq: 1, nv: 1}
- {name: right_ankle_Z, type: revolute, nq: 1, nv: 1}
- {name: right_ankle_X, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 6
  instances: [left_hip_Z, right_hip_Z]
- label: b2
  dof: 24
  instances: [middle_lumbar_Z]
body_classes:
- links: [middle_pelvis]
  mass: 10.65
  principal_moments: [0.07917940765513932, 0.0874242504816128, 0.10146634186324788]
- links: [left_upperleg_virtual, left_upperleg_virtual_2, left_foot_virtual, middle_abdomen_virtual, middle_thorax_virtual,
    middle_thorax_virtual_2, left_upperarm_virtual, left_upperarm_virtual_2, left_lowerarm_virtual, left_hand_virtual,
    middle_head_virtual, middle_head_virtual_2, right_upperarm_virtual, right_upperarm_virtual_2, right_lowerarm_virtual,
    right_hand_virtual, right_upperleg_virtual, right_upperleg_virtual_2, right_foot_virtual]
  mass: 0.0
  principal_moments: [0.0, 0.0, 0.0]
- links: [left_upperleg, right_upperleg]
  mass: 9.22
  principal_moments: [0.03874657515825183, 0.15020674268559558, 0.16099668215615257]
- links: [left_lowerleg, right_lowerleg]
  mass: 3.6
  principal_moments: [0.006890928341716464, 0.05443350712342444, 0.05507556453485908]
- links: [left_foot, right_foot]
  mass: 0.9
  principal_moments: [0.0007251528869644175, 0.0036481416524609092, 0.0039267054605746764]
- links: [middle_abdomen]
  mass: 12.25
  principal_moments: [0.021170866280956987, 0.04757392675335503, 0.06109520696568797]
- links: [middle_thorax]
  mass: 11.97
  principal_moments: [0.026122930241569416, 0.058704875592705735, 0.07538219416572485]
- links: [left_clavicle, right_clavicle]
  mass: 0.156
  principal_moments: [2.9698470454419168e-05, 0.00024973459723158953, 0.00027943306668600843]
- links: [left_upperarm, right_upperarm]
  mass: 1.8
  principal_moments: [0.0026569936060786815, 0.013040981782421055, 0.014122024611500266]
- links: [left_lowerarm, right_lowerarm]
  mass: 1.28
  principal_moments: [0.0011993679663914471, 0.0077375757754176945, 0.00825305625819086]
- links: [left_hand, right_hand]
  mass: 0.45
  principal_moments: [0.0018586373783874381, 0.004804960387522473, 0.005776402234090087]
- links: [middle_head]
  mass: 5.03
  principal_moments: [0.01695696905433135, 0.02739082968709718, 0.030472201258571478]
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
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      middle_pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upperleg_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_upperleg_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_foot_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      middle_abdomen_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_abdomen: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      middle_thorax_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_thorax_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      middle_thorax: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_clavicle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_upperarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_upperarm_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_upperarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_lowerarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_lowerarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hand_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      middle_head_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_head_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      middle_head: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_clavicle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_upperarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_upperarm_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_upperarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_lowerarm_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_lowerarm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_hand_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_upperleg_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_upperleg_virtual_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_foot_virtual: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_foot: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: middle_thoracic_Y by 3.14, middle_cervical_Y by
    3.14, left_elbow_Y by 2.79 (+3 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.13
    momentum_linear: 0.0539
    momentum_angular: 0.0515
    composite_inertia: 0.0443
    gravity_torque: 0.0107
    com: 0.00929
    parameters: 0.693
  diagnosis:
  - source_link: middle_thorax
    image_link: middle_thorax
    quantity: rotational inertia
    source_value: ixy -0.02428 kg m^2
    image_value: ixy 0.02428 kg m^2
    relative: 0.6933730783270398
    scaled: 1.16901
    scale: its largest entry
  - source_link: left_clavicle
    image_link: left_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.47332934035368496
    scaled: 0.6868
    scale: its largest entry
  - source_link: right_clavicle
    image_link: right_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.47332934035368496
    scaled: 0.6868
    scale: its largest entry
  - source_link: left_hand
    image_link: left_hand
    quantity: rotational inertia
    source_value: iyz 0.0006 kg m^2
    image_value: iyz -0.0006 kg m^2
    relative: 0.2520112225915213
    scaled: 0.349568
    scale: its largest entry
  - source_link: right_hand
    image_link: right_hand
    quantity: rotational inertia
    source_value: iyz 0.0006 kg m^2
    image_value: iyz -0.0006 kg m^2
    relative: 0.2520112225915213
    scaled: 0.349568
    scale: its largest entry
  - source_link: left_upperarm_virtual
    image_link: left_upperarm_virtual
    quantity: joint origin
    source_value: '[0.008, -0.075, 0] m'
    image_value: '[-0.008, -0.075, 0] m'
    relative: 0.21212996278441149
    scaled: 0.0157815
    scale: L
  - source_link: right_upperarm_virtual
    image_link: right_upperarm_virtual
    quantity: joint origin
    source_value: '[0.008, -0.075, 0] m'
    image_value: '[-0.008, -0.075, 0] m'
    relative: 0.21212996278441149
    scaled: 0.0157815
    scale: L
  - source_link: left_lowerarm
    image_link: left_lowerarm
    quantity: rotational inertia
    source_value: iyz 0.00067 kg m^2
    image_value: iyz -0.00067 kg m^2
    relative: 0.1668741922992408
    scaled: 0.230112
    scale: its largest entry
  - source_link: right_lowerarm
    image_link: right_lowerarm
    quantity: rotational inertia
    source_value: iyz 0.00067 kg m^2
    image_value: iyz -0.00067 kg m^2
    relative: 0.1668741922992408
    scaled: 0.230112
    scale: its largest entry
  - source_link: left_upperleg
    image_link: right_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.1478524986774226
    scaled: 0.0276176
    scale: L
  - source_link: right_upperleg
    image_link: left_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.1478524986774226
    scaled: 0.0276176
    scale: L
  - source_link: left_foot
    image_link: right_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.13636081902044722
    scaled: 0.00986342
    scale: L
  - source_link: right_foot
    image_link: left_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.13636081902044722
    scaled: 0.00986342
    scale: L
  - source_link: left_upperarm
    image_link: left_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.11173572234462747
    scaled: 0.0138088
    scale: L
  - source_link: right_upperarm
    image_link: right_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.11173572234462747
    scaled: 0.0138088
    scale: L
- name: s_n[0.975,0.224,0]
  description: reflection through the plane with normal [0.975,0.224,0]
  R: [[-0.8995156235160033, -0.4368885934086808, 0.0], [-0.4368885934086808, 0.8995156235160034, 0.0],
    [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: middle_lumbar_X by 3.14, middle_thoracic_Y by 3.14,
    middle_cervical_Y by 3.14 (+11 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.13
    momentum_linear: 0.0539
    momentum_angular: 0.0632
    composite_inertia: 0.07
    gravity_torque: 0.0147
    com: 0.0144
    parameters: 1.21
  diagnosis:
  - source_link: middle_pelvis
    image_link: middle_pelvis
    quantity: CoM
    source_value: '[-0.01606, -0.03559, -0.001] m'
    image_value: '[0.03, -0.025, -0.001] m'
    relative: 1.2099597094522925
    scaled: 0.0466204
    scale: L
  - source_link: middle_thorax
    image_link: middle_thorax
    quantity: rotational inertia
    source_value: ixy -0.02428 kg m^2
    image_value: ixy 0.02428 kg m^2
    relative: 0.6933730783270396
    scaled: 1.16901
    scale: its largest entry
  - source_link: left_clavicle
    image_link: left_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.4733293403536848
    scaled: 0.6868
    scale: its largest entry
  - source_link: right_clavicle
    image_link: right_clavicle
    quantity: rotational inertia
    source_value: ixz 6.283e-05 kg m^2
    image_value: ixz -6.283e-05 kg m^2
    relative: 0.4733293403536848
    scaled: 0.6868
    scale: its largest entry
  - source_link: left_hand
    image_link: left_hand
    quantity: rotational inertia
    source_value: iyz 0.0006 kg m^2
    image_value: iyz -0.0006 kg m^2
    relative: 0.25201122259152126
    scaled: 0.349568
    scale: its largest entry
  - source_link: right_hand
    image_link: right_hand
    quantity: rotational inertia
    source_value: iyz 0.0006 kg m^2
    image_value: iyz -0.0006 kg m^2
    relative: 0.25201122259152126
    scaled: 0.349568
    scale: its largest entry
  - source_link: left_upperarm_virtual
    image_link: left_upperarm_virtual
    quantity: joint origin
    source_value: '[0.02557, -0.07096, 0] m'
    image_value: '[0.03996, -0.06397, -4.886e-17] m'
    relative: 0.21212996278441154
    scaled: 0.0157815
    scale: L
  - source_link: right_upperarm_virtual
    image_link: right_upperarm_virtual
    quantity: joint origin
    source_value: '[0.02557, -0.07096, 0] m'
    image_value: '[0.03996, -0.06397, 6.216e-17] m'
    relative: 0.21212996278441154
    scaled: 0.0157815
    scale: L
  - source_link: left_lowerarm
    image_link: left_lowerarm
    quantity: rotational inertia
    source_value: iyz 0.00067 kg m^2
    image_value: iyz -0.00067 kg m^2
    relative: 0.16687419229924075
    scaled: 0.230112
    scale: its largest entry
  - source_link: right_lowerarm
    image_link: right_lowerarm
    quantity: rotational inertia
    source_value: iyz 0.00067 kg m^2
    image_value: iyz -0.00067 kg m^2
    relative: 0.16687419229924075
    scaled: 0.230112
    scale: its largest entry
  - source_link: left_upperleg
    image_link: left_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.1478524986774226
    scaled: 0.0276176
    scale: L
  - source_link: right_upperleg
    image_link: right_upperleg
    quantity: CoM
    source_value: '[-0.018, -0.188, -0.014] m'
    image_value: '[-0.018, -0.188, 0.014] m'
    relative: 0.1478524986774226
    scaled: 0.0276176
    scale: L
  - source_link: right_foot
    image_link: right_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.13636081902044722
    scaled: 0.00986342
    scale: L
  - source_link: left_foot
    image_link: left_foot
    quantity: CoM
    source_value: '[0.068, -0.027, -0.005] m'
    image_value: '[0.068, -0.027, 0.005] m'
    relative: 0.13636081902044703
    scaled: 0.00986342
    scale: L
  - source_link: left_upperarm
    image_link: left_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.11173572234462724
    scaled: 0.0138088
    scale: L
  - source_link: right_upperarm
    image_link: right_upperarm
    quantity: CoM
    source_value: '[0.005, -0.125, 0.007] m'
    image_value: '[0.005, -0.125, -0.007] m'
    relative: 0.11173572234462724
    scaled: 0.0138088
    scale: L
- name: r180_[0.224,-0.975,0]
  description: rotation by 180 deg about [0.224,-0.975,0]
  R: [[-0.8995156235160033, -0.4368885934086808, 0.0], [-0.4368885934086808, 0.8995156235160034, 0.0],
    [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: middle_lumbar_X by 3.14, left_hip_Y by 2.62, right_hip_Y
    by 2.62 (+5 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0264
    composite_inertia: 0.0581
    gravity_torque: 0.00665
    com: 0.00665
    parameters: 1.21
  diagnosis:
  - source_link: middle_pelvis
    image_link: middle_pelvis
    quantity: CoM
    source_value: '[-0.01606, -0.03559, 0.001] m'
    image_value: '[0.03, -0.025, -0.001] m'
    relative: 1.211042414813332
    scaled: 0.0466621
    scale: L
    test: composite_inertia
    contribution: 0.966
artifacts:
  representations: {file: human.symmetry.npz, sha256: 4770fef53079ca1afa2b2a3dd2efc81fb986e4e25cfd091db73013ab6b470cea}
