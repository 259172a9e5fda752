schema_version: 1
generator: morphoid 0.1.0
document_sha256: 9ceef3c1244c865a72691920faf8b44a6432ecf1ac47cc87b2911d94e889840b
robot:
  name: alex_nub_hands
  source: example-robot-data:alex_description/urdf/alex_nub_hands.urdf
  sha256: 32ed4eaa35fd6764e38a3a2a33b84ebeecd7f30fa410e5727d0b4ee78468f1b5
  base: fixed
  length_scale: 0.715931768919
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
  principal_moments: [0.0100126, 0.0153787, 0.0162229]
- links: [SpineYawLink]
  mass: 1.839
  principal_moments: [0.00478968, 0.00716211, 0.00760719]
- links: [SpineRollLink]
  mass: 0.235
  principal_moments: [0.000148029, 0.000187653, 0.000195897]
- links: [Torso]
  mass: 17.574
  principal_moments: [0.153458, 0.158701, 0.247262]
- links: [LeftShoulderPitchLink, RightShoulderPitchLink]
  mass: 2.99
  principal_moments: [0.00502657, 0.0111185, 0.0118895]
- links: [LeftShoulderRollLink, RightShoulderRollLink]
  mass: 0.972
  principal_moments: [0.00112668, 0.00259642, 0.0030207]
- links: [LeftShoulderYawLink]
  mass: 2.91
  principal_moments: [0.00293635, 0.0265586, 0.0268913]
- links: [LeftElbowPitchLink]
  mass: 0.45
  principal_moments: [0.000400329, 0.0007185, 0.000763771]
- links: [LeftWristYawLink, RightWristYawLink]
  mass: 1.547
  principal_moments: [0.00151669, 0.00378614, 0.00407537]
- links: [LeftWristRollLink]
  mass: 0.909
  principal_moments: [0.000471331, 0.000493431, 0.000516439]
- links: [LeftGripperYawLink, RightGripperYawLink]
  mass: 0.351
  principal_moments: [0.000426338, 0.000618101, 0.000709279]
- links: [NeckYawLink]
  mass: 1.141
  principal_moments: [0.00097633, 0.00743314, 0.0075667]
- links: [Head]
  mass: 1.677
  principal_moments: [0.00440792, 0.00795064, 0.00829879]
- links: [RightShoulderYawLink]
  mass: 2.91
  principal_moments: [0.00297914, 0.0246048, 0.0248715]
- links: [RightElbowPitchLink]
  mass: 0.45
  principal_moments: [0.000333448, 0.000646915, 0.000681437]
- links: [RightWristRollLink]
  mass: 0.909
  principal_moments: [0.000538631, 0.000559304, 0.000600765]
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
  reason: 'maps the joint limits outside their ranges: SpineYaw by 3.14 (150% of its range); limit residual
    1.5 > 0.1; --ignore-limits keeps it'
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
  reason: 'maps the joint limits outside their ranges: LeftGripperYaw by 3.14 (60% of its range), RightGripperYaw
    by 3.14 (60% of its range); limit residual 0.6 > 0.1; --ignore-limits keeps it'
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
    relative: 0.214008
    scaled: 0.00996743
    scale: L
  - source_link: LeftWristRollLink
    image_link: RightWristRollLink
    quantity: CoM
    source_value: '[4.053e-05, -0.01038, 0.0003553] m'
    image_value: '[-4.81e-05, -0.01214, 0.000196] m'
    relative: 0.170207
    scaled: 0.00247017
    scale: L
  - source_link: RightWristRollLink
    image_link: LeftWristRollLink
    quantity: CoM
    source_value: '[-4.81e-05, 0.01214, 0.000196] m'
    image_value: '[4.053e-05, 0.01038, 0.0003553] m'
    relative: 0.145617
    scaled: 0.00247017
    scale: L
  - source_link: RightElbowPitchLink
    image_link: LeftElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0003922 kg m^2
    image_value: izz 0.0004897 kg m^2
    relative: 0.144123
    scaled: 0.222918
    scale: its largest entry
  - source_link: LeftElbowPitchLink
    image_link: RightElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0004897 kg m^2
    image_value: izz 0.0003922 kg m^2
    relative: 0.128019
    scaled: 0.195182
    scale: its largest entry
  - source_link: NeckYawLink
    image_link: NeckYawLink
    quantity: rotational inertia
    source_value: iyz 0.0004369 kg m^2
    image_value: iyz -0.0004369 kg m^2
    relative: 0.117755
    scaled: 0.167779
    scale: its largest entry
  - source_link: RightShoulderYawLink
    image_link: LeftShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.0246 kg m^2
    image_value: iyy 0.02655 kg m^2
    relative: 0.100559
    scaled: 0.141973
    scale: its largest entry
  - source_link: LeftShoulderYawLink
    image_link: RightShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.02655 kg m^2
    image_value: iyy 0.0246 kg m^2
    relative: 0.0931392
    scaled: 0.131832
    scale: its largest entry
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: SpineYaw by 3.14 (150% of its range), LeftGripperYaw
    by 3.14 (60% of its range), RightGripperYaw by 3.14 (60% of its range); limit residual 1.5 > 0.1;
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
    relative: 0.214008
    scaled: 0.00996743
    scale: L
  - source_link: LeftWristRollLink
    image_link: RightWristRollLink
    quantity: CoM
    source_value: '[4.053e-05, -0.01038, 0.0003553] m'
    image_value: '[-4.81e-05, -0.01214, 0.000196] m'
    relative: 0.170207
    scaled: 0.00247017
    scale: L
  - source_link: RightWristRollLink
    image_link: LeftWristRollLink
    quantity: CoM
    source_value: '[-4.81e-05, 0.01214, 0.000196] m'
    image_value: '[4.053e-05, 0.01038, 0.0003553] m'
    relative: 0.145617
    scaled: 0.00247017
    scale: L
  - source_link: RightElbowPitchLink
    image_link: LeftElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0003922 kg m^2
    image_value: izz 0.0004897 kg m^2
    relative: 0.144123
    scaled: 0.222918
    scale: its largest entry
  - source_link: LeftElbowPitchLink
    image_link: RightElbowPitchLink
    quantity: rotational inertia
    source_value: izz 0.0004897 kg m^2
    image_value: izz 0.0003922 kg m^2
    relative: 0.128019
    scaled: 0.195182
    scale: its largest entry
  - source_link: NeckYawLink
    image_link: NeckYawLink
    quantity: rotational inertia
    source_value: iyz 0.0004369 kg m^2
    image_value: iyz -0.0004369 kg m^2
    relative: 0.117755
    scaled: 0.167779
    scale: its largest entry
  - source_link: RightShoulderYawLink
    image_link: LeftShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.0246 kg m^2
    image_value: iyy 0.02655 kg m^2
    relative: 0.100559
    scaled: 0.141973
    scale: its largest entry
  - source_link: LeftShoulderYawLink
    image_link: RightShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.02655 kg m^2
    image_value: iyy 0.0246 kg m^2
    relative: 0.0931392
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
