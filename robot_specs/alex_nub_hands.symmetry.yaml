schema_version: 1
generator: morphoid 0.1.0
robot:
  name: alex_nub_hands
  source: example-robot-data:alex_description/urdf/alex_nub_hands.urdf
  sha256: 32ed4eaa35fd6764e38a3a2a33b84ebeecd7f30fa410e5727d0b4ee78468f1b5
  base: fixed
  length_scale: 0.7159317689193573
  mass: 46.798
joints:
- {name: SpineYaw, type: revolute, nq: 1, nv: 1}
- {name: SpineRoll, type: revolute, nq: 1, nv: 1}
- {name: SpinePitch, type: revolute, nq: 1, nv: 1}
- {name: LeftShoulderPitch, type: revolute, nq: 1, nv: 1}
- {name: LeftShoulderRoll, type: revolute, nq: 1, nv: 1}
- {name: LeftShoulderYaw, type: revolute, nq: 1, nv: 1}
- {name: LeftElbowPitch, type: revolute, nq: 1, nv: 1}
- {name: LeftWristYaw, type: revolute, nq: 1, nv: 1}
- {name: LeftWristRoll, type: revolute, nq: 1, nv: 1}
- {name: LeftGripperYaw, type: revolute, nq: 1, nv: 1}
- {name: NeckYaw, type: revolute, nq: 1, nv: 1}
- {name: NeckPitch, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderPitch, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderRoll, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderYaw, type: revolute, nq: 1, nv: 1}
- {name: RightElbowPitch, type: revolute, nq: 1, nv: 1}
- {name: RightWristYaw, type: revolute, nq: 1, nv: 1}
- {name: RightWristRoll, type: revolute, nq: 1, nv: 1}
- {name: RightGripperYaw, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 19
  instances: [SpineYaw]
body_classes:
- links: [Pelvis]
  mass: 4.074
  principal_moments: [0.01001260239607575, 0.015378702960860614, 0.016222944643063626]
- links: [SpineYawLink]
  mass: 1.839
  principal_moments: [0.004789681943767764, 0.007162111980797522, 0.00760718507543471]
- links: [SpineRollLink]
  mass: 0.235
  principal_moments: [0.00014802898132273452, 0.0001876533155188447, 0.00019589670315842093]
- links: [Torso]
  mass: 17.574
  principal_moments: [0.15345802020297453, 0.15870076734416097, 0.24726173045286437]
- links: [LeftShoulderPitchLink, RightShoulderPitchLink]
  mass: 2.99
  principal_moments: [0.005026569297603343, 0.011118463325750927, 0.011889467376645733]
- links: [LeftShoulderRollLink, RightShoulderRollLink]
  mass: 0.972
  principal_moments: [0.0011266780085743883, 0.0025964226543925325, 0.0030206993370330824]
- links: [LeftShoulderYawLink]
  mass: 2.91
  principal_moments: [0.002936350755303602, 0.026558635989557555, 0.026891313255138875]
- links: [LeftElbowPitchLink]
  mass: 0.45
  principal_moments: [0.0004003291705504046, 0.0007184997207015404, 0.0007637711087480565]
- links: [LeftWristYawLink, RightWristYawLink]
  mass: 1.547
  principal_moments: [0.0015166907048181839, 0.003786140010013884, 0.004075369285167935]
- links: [LeftWristRollLink]
  mass: 0.909
  principal_moments: [0.00047133063920424525, 0.0004934306460988927, 0.0005164387146968626]
- links: [LeftGripperYawLink, RightGripperYawLink]
  mass: 0.351
  principal_moments: [0.0004263382471991593, 0.0006181009707913112, 0.0007092785830129489]
- links: [NeckYawLink]
  mass: 1.141
  principal_moments: [0.0009763300526939752, 0.007433139793453339, 0.007566696153852689]
- links: [Head]
  mass: 1.677
  principal_moments: [0.0044079231390487155, 0.007950637836617322, 0.008298791024333965]
- links: [RightShoulderYawLink]
  mass: 2.91
  principal_moments: [0.0029791433780065523, 0.024604825039679104, 0.024871531582314373]
- links: [RightElbowPitchLink]
  mass: 0.45
  principal_moments: [0.00033344785934373073, 0.0006469151273348183, 0.0006814370133214515]
- links: [RightWristRollLink]
  mass: 0.909
  principal_moments: [0.0005386314978599615, 0.0005593036615412819, 0.0006007648405987572]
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
      Pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      SpineYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      SpineRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Torso: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftShoulderPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      LeftShoulderRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      LeftShoulderYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      LeftElbowPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      LeftWristYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftWristRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftGripperYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      NeckYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Head: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightShoulderPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RightShoulderRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RightShoulderYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RightElbowPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RightWristYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightWristRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RightGripperYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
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
continuous_symmetry:
  group: SO(2)
  joint: SpineYaw
  axis: [0.0, 0.0, 1.0]
  keeps_gravity: true
  keeps_limits: false
  members: []
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: SpineYaw by 3.14; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.0
    parameters: 0.0
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of SpineRoll through [0.0, 0.0, -0.1573] m; nearest joint
    of the same type is SpineRoll, its line through [0.0, 0.0, 0.1573] m'
  residuals: {}
  diagnosis: []
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of SpineRoll through [0.0, 0.0, -0.1573] m; nearest joint
    of the same type is SpineRoll, its line through [0.0, 0.0, 0.1573] m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LeftGripperYaw by 3.14, RightGripperYaw by 3.14;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0261
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000436
    com: 0.000614
    parameters: 0.214
  diagnosis:
  - source_link: Head
    image_link: Head
    quantity: CoM
    source_value: '[0.03237, 0.003568, 0.007163] m'
    image_value: '[0.03237, -0.003568, 0.007163] m'
    relative: 0.214008267494344
    scaled: 0.00996743
    scale: L
  - source_link: LeftWristRollLink
    image_link: RightWristRollLink
    quantity: CoM
    source_value: '[4.053e-05, -0.01038, 0.0003553] m'
    image_value: '[-4.81e-05, -0.01214, 0.000196] m'
    relative: 0.17020735260134418
    scaled: 0.00247017
    scale: L
  - source_link: RightWristRollLink
    image_link: LeftWristRollLink
    quantity: CoM
    source_value: '[-4.81e-05, 0.01214, 0.000196] m'
    image_value: '[4.053e-05, 0.01038, 0.0003553] m'
    relative: 0.14561708981589544
    scaled: 0.00247017
    scale: L
  - source_link: RightElbowPitchLink
    image_link: LeftElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0003922 kg m^2
    image_value: izz 0.0004897 kg m^2
    relative: 0.1441225640489734
    scaled: 0.222918
    scale: its largest entry
  - source_link: LeftElbowPitchLink
    image_link: RightElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0004897 kg m^2
    image_value: izz 0.0003922 kg m^2
    relative: 0.12801913334347365
    scaled: 0.195182
    scale: its largest entry
  - source_link: NeckYawLink
    image_link: NeckYawLink
    quantity: rotational inertia
    source_value: iyz 0.0004369 kg m^2
    image_value: iyz -0.0004369 kg m^2
    relative: 0.1177550407079219
    scaled: 0.167779
    scale: its largest entry
  - source_link: RightShoulderYawLink
    image_link: LeftShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.0246 kg m^2
    image_value: iyy 0.02655 kg m^2
    relative: 0.10055921697615865
    scaled: 0.141973
    scale: its largest entry
  - source_link: LeftShoulderYawLink
    image_link: RightShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.02655 kg m^2
    image_value: iyy 0.0246 kg m^2
    relative: 0.09313916855741974
    scaled: 0.131832
    scale: its largest entry
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: SpineYaw by 3.14, LeftGripperYaw by 3.14, RightGripperYaw
    by 3.14; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0261
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000436
    com: 0.000614
    parameters: 0.214
  diagnosis:
  - source_link: Head
    image_link: Head
    quantity: CoM
    source_value: '[0.03237, 0.003568, 0.007163] m'
    image_value: '[0.03237, -0.003568, 0.007163] m'
    relative: 0.21400826749434412
    scaled: 0.00996743
    scale: L
  - source_link: LeftWristRollLink
    image_link: RightWristRollLink
    quantity: CoM
    source_value: '[4.053e-05, -0.01038, 0.0003553] m'
    image_value: '[-4.81e-05, -0.01214, 0.000196] m'
    relative: 0.1702073526013442
    scaled: 0.00247017
    scale: L
  - source_link: RightWristRollLink
    image_link: LeftWristRollLink
    quantity: CoM
    source_value: '[-4.81e-05, 0.01214, 0.000196] m'
    image_value: '[4.053e-05, 0.01038, 0.0003553] m'
    relative: 0.14561708981589544
    scaled: 0.00247017
    scale: L
  - source_link: RightElbowPitchLink
    image_link: LeftElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0003922 kg m^2
    image_value: izz 0.0004897 kg m^2
    relative: 0.14412256404897342
    scaled: 0.222918
    scale: its largest entry
  - source_link: LeftElbowPitchLink
    image_link: RightElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0004897 kg m^2
    image_value: izz 0.0003922 kg m^2
    relative: 0.12801913334347367
    scaled: 0.195182
    scale: its largest entry
  - source_link: NeckYawLink
    image_link: NeckYawLink
    quantity: rotational inertia
    source_value: iyz 0.0004369 kg m^2
    image_value: iyz -0.0004369 kg m^2
    relative: 0.1177550407079219
    scaled: 0.167779
    scale: its largest entry
  - source_link: RightShoulderYawLink
    image_link: LeftShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.0246 kg m^2
    image_value: iyy 0.02655 kg m^2
    relative: 0.10055921697615865
    scaled: 0.141973
    scale: its largest entry
  - source_link: LeftShoulderYawLink
    image_link: RightShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.02655 kg m^2
    image_value: iyy 0.0246 kg m^2
    relative: 0.09313916855741974
    scaled: 0.131832
    scale: its largest entry
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of SpineRoll through [0.0, 0.0, -0.1573] m; nearest joint
    of the same type is SpineRoll, its line through [0.0, 0.0, 0.1573] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of SpineRoll through [0.0, 0.0, -0.1573] m; nearest joint
    of the same type is SpineRoll, its line through [0.0, 0.0, 0.1573] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: alex_nub_hands.symmetry.npz, sha256: 87dbd66434ae92f4e12af78b441c84d4bda4e2e2cb6f4d3e68e9abda2977b1a3}
