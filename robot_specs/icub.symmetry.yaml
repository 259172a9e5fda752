schema_version: 1
generator: morphoid 0.1.0
robot:
  name: icub
  source: example-robot-data:icub_description/robots/icub.urdf
  sha256: 621ab7fabcaf7f2669ff4ab760f25a5794c60a51b9472a496f17c802f503640d
  base: floating
  length_scale: 0.583946652751895
  mass: 28.346871
joints:
- {name: l_hip_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_hip_roll, type: revolute, nq: 1, nv: 1}
- {name: l_hip_yaw, type: revolute, nq: 1, nv: 1}
- {name: l_knee, type: revolute, nq: 1, nv: 1}
- {name: l_ankle_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_ankle_roll, type: revolute, nq: 1, nv: 1}
- {name: r_hip_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_hip_roll, type: revolute, nq: 1, nv: 1}
- {name: r_hip_yaw, type: revolute, nq: 1, nv: 1}
- {name: r_knee, type: revolute, nq: 1, nv: 1}
- {name: r_ankle_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_ankle_roll, type: revolute, nq: 1, nv: 1}
- {name: torso_pitch, type: revolute, nq: 1, nv: 1}
- {name: torso_roll, type: revolute, nq: 1, nv: 1}
- {name: torso_yaw, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_roll, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_yaw, type: revolute, nq: 1, nv: 1}
- {name: l_elbow, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_prosup, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_pitch, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_yaw, type: revolute, nq: 1, nv: 1}
- {name: neck_pitch, type: revolute, nq: 1, nv: 1}
- {name: neck_roll, type: revolute, nq: 1, nv: 1}
- {name: neck_yaw, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_roll, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_yaw, type: revolute, nq: 1, nv: 1}
- {name: r_elbow, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_prosup, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_pitch, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_yaw, type: revolute, nq: 1, nv: 1}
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
  instances: [l_hip_pitch, r_hip_pitch]
- label: b2
  dof: 20
  instances: [torso_pitch]
body_classes:
- links: [base_link]
  mass: 4.720001
  principal_moments: [1.0000003333333286e-06, 1.00000033333333e-06, 1.9999996666666613e-06]
- links: [l_hip_1]
  mass: 0.754
  principal_moments: [0.00034642986959458524, 0.00047105452762061576, 0.0005103846027847997]
- links: [l_hip_2]
  mass: 0.526
  principal_moments: [0.0002936807829317327, 0.0005620211760471748, 0.0007380490410210951]
- links: [l_upper_leg]
  mass: 2.175
  principal_moments: [0.001422070621755479, 0.007553973558394672, 0.007591895819849879]
- links: [l_lower_leg]
  mass: 1.264
  principal_moments: [0.0009877547567914385, 0.004208824215627774, 0.0044605710275808135]
- links: [l_ankle_1]
  mass: 0.746
  principal_moments: [0.0003073910761307915, 0.0006381377680513914, 0.0006893581558178222]
- links: [l_ankle_2, r_ankle_2]
  mass: 0.861
  principal_moments: [0.0015196536227706516, 0.003594143370510034, 0.004566223124264019]
- links: [r_hip_1]
  mass: 0.754
  principal_moments: [0.0, 0.0, 0.0]
- links: [r_hip_2]
  mass: 0.526
  principal_moments: [-5.4210100000000033e-20, -5.421009999999999e-20, -1.3541694921472752e-35]
- links: [r_upper_leg]
  mass: 2.175
  principal_moments: [-1.8024248725622485e-22, 1.3452465257518244e-43, 4.076100242487263e-18]
- links: [r_lower_leg]
  mass: 1.264
  principal_moments: [-6.114881714629028e-21, 8.470329999999425e-22, 1.114877848714631e-18]
- links: [r_ankle_1]
  mass: 0.746
  principal_moments: [4.888015614554497e-21, 3.547495240898708e-20, 5.45047319764586e-20]
- links: [torso_1]
  mass: 0.1
  principal_moments: [0.00045176328869398613, 0.0011436367093224209, 0.001236000001983595]
- links: [torso_2]
  mass: 0.1
  principal_moments: [0.0005287603607546586, 0.001805036278525183, 0.002031003360720161]
- links: [chest]
  mass: 4.909999999999999
  principal_moments: [0.014121166169462296, 0.07609101077031846, 0.08175979668441466]
- links: [l_shoulder_1]
  mass: 0.189
  principal_moments: [9.330991856270473e-06, 5.442100179638108e-05, 5.486200634734851e-05]
- links: [l_shoulder_2, r_shoulder_2]
  mass: 0.179
  principal_moments: [6.900374354339808e-05, 0.00011319207427847195, 0.00013720518217813003]
- links: [l_shoulder_3, r_shoulder_3]
  mass: 0.884
  principal_moments: [0.00032852016381885784, 0.0007409282405754699, 0.0007582143856775599]
- links: [l_elbow_1, r_elbow_1]
  mass: 0.074
  principal_moments: [9.22312579034602e-06, 2.8307916947179378e-05, 3.00699572624746e-05]
- links: [l_forearm, r_forearm]
  mass: 0.525
  principal_moments: [0.00016384372696661453, 0.0006987608170123474, 0.000765426456021037]
- links: [l_wrist_1, neck_1, neck_2, r_wrist_1]
  mass: 0.1
  principal_moments: [0.0, 0.0, 0.0]
- links: [l_hand, r_hand]
  mass: 0.213
  principal_moments: [0.00015514203418095197, 0.00024750334507855817, 0.0003830276207404895]
- links: [head]
  mass: 1.33687
  principal_moments: [-2.407409999999998e-35, 1.332418066085015e-61, 2.4074099999999982e-35]
- links: [r_shoulder_1]
  mass: 0.189
  principal_moments: [2.419945170943886e-05, 0.0001132005438169014, 0.00012300000447365995]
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
      l_hip_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_hip_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_upper_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_lower_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_ankle_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_ankle_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_hip_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_hip_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_upper_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_lower_leg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_ankle_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_ankle_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      chest: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_elbow_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_wrist_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      neck_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      neck_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_shoulder_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_shoulder_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_shoulder_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_elbow_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_forearm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_wrist_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_hand: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: torso_yaw by 3.14, l_shoulder_pitch by 3.14, l_shoulder_yaw
    by 3.14 (+9 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.315
    momentum_linear: 0.0448
    momentum_angular: 0.0447
    composite_inertia: 0.0246
    gravity_torque: 0.0101
    com: 0.00762
    parameters: 96.0
  diagnosis:
  - source_link: l_upper_leg
    image_link: r_upper_leg
    quantity: rotational inertia
    source_value: ixx 0.007591 kg m^2
    image_value: ixx 4.673e-44 kg m^2
    relative: 1.0
    scaled: 1.42322
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.645
  - source_link: l_lower_leg
    image_link: r_lower_leg
    quantity: rotational inertia
    source_value: iyy 0.004451 kg m^2
    image_value: iyy -4.675e-35 kg m^2
    relative: 1.0
    scaled: 1.39574
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.543
  - source_link: r_upper_leg
    image_link: l_upper_leg
    quantity: rotational inertia
    source_value: ixx 1.403e-36 kg m^2
    image_value: ixx 0.007591 kg m^2
    relative: 95.96666447476446
    scaled: 95.9667
    scale: its largest entry
  - source_link: r_lower_leg
    image_link: l_lower_leg
    quantity: rotational inertia
    source_value: iyy 4.497e-27 kg m^2
    image_value: iyy 0.004451 kg m^2
    relative: 55.17757757236755
    scaled: 55.1776
    scale: its largest entry
  - source_link: r_ankle_1
    image_link: l_ankle_1
    quantity: rotational inertia
    source_value: iyy 5.421e-20 kg m^2
    image_value: iyy 0.0006878 kg m^2
    relative: 8.779604715746144
    scaled: 8.7796
    scale: its largest entry
  - source_link: r_hip_2
    image_link: l_hip_2
    quantity: rotational inertia
    source_value: iyy -5.421e-20 kg m^2
    image_value: iyy 0.000738 kg m^2
    relative: 8.643332657951579
    scaled: 8.64333
    scale: its largest entry
  - source_link: r_hip_1
    image_link: l_hip_1
    quantity: rotational inertia
    source_value: izz 0 kg m^2
    image_value: izz 0.0005103 kg m^2
    relative: 6.894242529161512
    scaled: 6.89424
    scale: its largest entry
  - source_link: chest
    image_link: chest
    quantity: joint origin
    source_value: '[0.0055, -1.46e-08, 4.041e-08] m'
    image_value: '[-0.0055, 1.46e-08, 4.041e-08] m'
    relative: 1.8837739771244995
    scaled: 0.0188377
    scale: L
  - source_link: l_hip_1
    image_link: r_hip_1
    quantity: rotational inertia
    source_value: izz 0.0005103 kg m^2
    image_value: izz 0 kg m^2
    relative: 1.0
    scaled: 1.52091
    scale: its largest entry
  - source_link: l_hip_2
    image_link: r_hip_2
    quantity: rotational inertia
    source_value: iyy 0.000738 kg m^2
    image_value: iyy -5.421e-20 kg m^2
    relative: 1.0
    scaled: 1.31841
    scale: its largest entry
  - source_link: l_ankle_1
    image_link: r_ankle_1
    quantity: rotational inertia
    source_value: iyy 0.0006878 kg m^2
    image_value: iyy 5.421e-20 kg m^2
    relative: 1.0
    scaled: 1.43712
    scale: its largest entry
  - source_link: r_shoulder_2
    image_link: r_shoulder_2
    quantity: CoM
    source_value: '[9.406e-05, 0.00627, -0.0166] m'
    image_value: '[-9.4e-05, -0.00627, -0.0166] m'
    relative: 0.7067478156490107
    scaled: 0.0214766
    scale: L
  - source_link: l_shoulder_2
    image_link: l_shoulder_2
    quantity: CoM
    source_value: '[-9.394e-05, 0.00627, 0.0166] m'
    image_value: '[9.4e-05, -0.00627, 0.0166] m'
    relative: 0.7067477162339914
    scaled: 0.0214766
    scale: L
  - source_link: r_shoulder_1
    image_link: r_shoulder_1
    quantity: rotational inertia
    source_value: iyz -4.22e-06 kg m^2
    image_value: iyz 4.22e-06 kg m^2
    relative: 0.07066751396217458
    scaled: 0.0970416
    scale: its largest entry
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: torso_yaw by 3.14, l_shoulder_pitch by 3.14, l_shoulder_yaw
    by 3.14 (+10 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0132
    momentum_linear: 0.0448
    momentum_angular: 0.0351
    composite_inertia: 0.0285
    gravity_torque: 0.0101
    com: 0.00762
    parameters: 1.88
  diagnosis:
  - source_link: chest
    image_link: chest
    quantity: joint origin
    source_value: '[0.0055, 1.46e-08, 4.041e-08] m'
    image_value: '[-0.0055, 1.46e-08, 4.041e-08] m'
    relative: 1.8837739771178672
    scaled: 0.0188377
    scale: L
  - source_link: l_shoulder_1
    image_link: r_shoulder_1
    quantity: rotational inertia
    source_value: ixx 5.442e-05 kg m^2
    image_value: ixx 0.000123 kg m^2
    relative: 0.8114955250312126
    scaled: 0.811496
    scale: its largest entry
  - source_link: l_shoulder_2
    image_link: r_shoulder_2
    quantity: CoM
    source_value: '[-9.393e-05, 0.00627, -0.0166] m'
    image_value: '[-9.4e-05, -0.00627, -0.0166] m'
    relative: 0.706668362541723
    scaled: 0.0214742
    scale: L
  - source_link: r_shoulder_2
    image_link: l_shoulder_2
    quantity: CoM
    source_value: '[9.405e-05, 0.00627, 0.0166] m'
    image_value: '[9.4e-05, -0.00627, 0.0166] m'
    relative: 0.7066683625382316
    scaled: 0.0214742
    scale: L
  - source_link: r_shoulder_1
    image_link: l_shoulder_1
    quantity: rotational inertia
    source_value: ixx 0.000123 kg m^2
    image_value: ixx 5.442e-05 kg m^2
    relative: 0.5408767501975992
    scaled: 0.742739
    scale: its largest entry
  - source_link: r_shoulder_3
    image_link: l_shoulder_3
    quantity: rotational inertia
    source_value: iyy 4.335e-05 kg m^2
    image_value: iyy 5.791e-05 kg m^2
    relative: 0.20221469807026812
    scaled: 0.202215
    scale: its largest entry
  - source_link: l_shoulder_3
    image_link: r_shoulder_3
    quantity: rotational inertia
    source_value: iyy 5.791e-05 kg m^2
    image_value: iyy 4.335e-05 kg m^2
    relative: 0.2022129667464934
    scaled: 0.202213
    scale: its largest entry
  - source_link: l_ankle_1
    image_link: l_ankle_1
    quantity: CoM
    source_value: '[-0.0054, -0.00163, 0.0172] m'
    image_value: '[-0.0054, 0.00163, 0.0172] m'
    relative: 0.18010836272212585
    scaled: 0.00558304
    scale: L
  - source_link: r_ankle_1
    image_link: r_ankle_1
    quantity: CoM
    source_value: '[-0.0054, -0.00163, -0.0172] m'
    image_value: '[-0.0054, 0.00163, -0.0172] m'
    relative: 0.1800995444881955
    scaled: 0.00558276
    scale: L
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: l_hip_pitch by 3.14, l_hip_yaw by 3.14, r_hip_pitch
    by 3.14 (+4 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.319
    momentum_linear: 3.7e-05
    momentum_angular: 0.0384
    composite_inertia: 0.0149
    gravity_torque: 6.18e-06
    com: 4.97e-06
    parameters: 96.0
  diagnosis:
  - source_link: l_upper_leg
    image_link: r_upper_leg
    quantity: rotational inertia
    source_value: ixx 0.007591 kg m^2
    image_value: ixx -2.004e-45 kg m^2
    relative: 1.0
    scaled: 1.42322
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.642
  - source_link: l_lower_leg
    image_link: r_lower_leg
    quantity: rotational inertia
    source_value: iyy 0.004451 kg m^2
    image_value: iyy -4.675e-35 kg m^2
    relative: 1.0
    scaled: 1.39574
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.539
  - source_link: l_ankle_1
    image_link: r_ankle_1
    quantity: rotational inertia
    source_value: iyy 0.0006878 kg m^2
    image_value: iyy 5.421e-20 kg m^2
    relative: 1.0
    scaled: 1.43712
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.388
  - source_link: r_upper_leg
    image_link: l_upper_leg
    quantity: rotational inertia
    source_value: ixx 8.82e-28 kg m^2
    image_value: ixx 0.007591 kg m^2
    relative: 95.96666447476447
    scaled: 95.9667
    scale: its largest entry
  - source_link: r_lower_leg
    image_link: l_lower_leg
    quantity: rotational inertia
    source_value: iyy -1.588e-24 kg m^2
    image_value: iyy 0.004451 kg m^2
    relative: 55.17757757236756
    scaled: 55.1776
    scale: its largest entry
  - source_link: r_ankle_1
    image_link: l_ankle_1
    quantity: rotational inertia
    source_value: iyy 5.421e-20 kg m^2
    image_value: iyy 0.0006878 kg m^2
    relative: 8.779604715746146
    scaled: 8.7796
    scale: its largest entry
  - source_link: r_hip_2
    image_link: l_hip_2
    quantity: rotational inertia
    source_value: iyy -5.421e-20 kg m^2
    image_value: iyy 0.000738 kg m^2
    relative: 8.643332657951579
    scaled: 8.64333
    scale: its largest entry
  - source_link: r_hip_1
    image_link: l_hip_1
    quantity: rotational inertia
    source_value: izz 0 kg m^2
    image_value: izz 0.0005103 kg m^2
    relative: 6.894242529161512
    scaled: 6.89424
    scale: its largest entry
  - source_link: l_hip_1
    image_link: r_hip_1
    quantity: rotational inertia
    source_value: izz 0.0005103 kg m^2
    image_value: izz 0 kg m^2
    relative: 1.0
    scaled: 1.52091
    scale: its largest entry
  - source_link: l_hip_2
    image_link: r_hip_2
    quantity: rotational inertia
    source_value: iyy 0.000738 kg m^2
    image_value: iyy -5.421e-20 kg m^2
    relative: 1.0
    scaled: 1.31841
    scale: its largest entry
  - source_link: l_shoulder_1
    image_link: r_shoulder_1
    quantity: rotational inertia
    source_value: ixx 5.442e-05 kg m^2
    image_value: ixx 0.000123 kg m^2
    relative: 0.8114673958823263
    scaled: 0.811467
    scale: its largest entry
  - source_link: r_shoulder_1
    image_link: l_shoulder_1
    quantity: rotational inertia
    source_value: ixx 0.000123 kg m^2
    image_value: ixx 5.442e-05 kg m^2
    relative: 0.5408581040989605
    scaled: 0.742714
    scale: its largest entry
  - source_link: l_shoulder_3
    image_link: r_shoulder_3
    quantity: rotational inertia
    source_value: iyy 5.791e-05 kg m^2
    image_value: iyy 4.335e-05 kg m^2
    relative: 0.20221367237341423
    scaled: 0.202214
    scale: its largest entry
  - source_link: r_shoulder_3
    image_link: l_shoulder_3
    quantity: rotational inertia
    source_value: iyy 4.335e-05 kg m^2
    image_value: iyy 5.791e-05 kg m^2
    relative: 0.20221367237341414
    scaled: 0.202214
    scale: its largest entry
  - source_link: chest
    image_link: chest
    quantity: rotational inertia
    source_value: iyz -0.004567 kg m^2
    image_value: iyz 0.004567 kg m^2
    relative: 0.11587050863034387
    scaled: 0.158602
    scale: its largest entry
artifacts:
  representations: {file: icub.symmetry.npz, sha256: 060d0de86de0fa16ffc4332550b6de371531d25b8d14d75bf705d03864bdfdc3}
