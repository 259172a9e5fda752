schema_version: 1
generator: morphoid 0.1.0
document_sha256: c5ee187d4575fcaf3fe08daca6dcbaad0af730460a2b204510090b7b4c3f9511
robot:
  name: alex_sake_hands
  source: example-robot-data:alex_description/urdf/alex_sake_hands.urdf
  sha256: e1e16982e59730e993bd3c3b32cb49575e15025a3f0520d01947c7cfb17b4b5b
  base: fixed
  length_scale: 0.715931768919
  mass: 47.598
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
- {name: Left_GRIPPER_X1, type: revolute, nq: 1, nv: 1}
- {name: Left_GRIPPER_X2, type: revolute, nq: 1, nv: 1}
- {name: NeckYaw, type: revolute, nq: 1, nv: 1}
- {name: NeckPitch, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderPitch, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderRoll, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderYaw, type: revolute, nq: 1, nv: 1}
- {name: RightElbowPitch, type: revolute, nq: 1, nv: 1}
- {name: RightWristYaw, type: revolute, nq: 1, nv: 1}
- {name: RightWristRoll, type: revolute, nq: 1, nv: 1}
- {name: RightGripperYaw, type: revolute, nq: 1, nv: 1}
- {name: Right_GRIPPER_X1, type: revolute, nq: 1, nv: 1}
- {name: Right_GRIPPER_X2, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 23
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
  mass: 0.551
  principal_moments: [0.000335552, 0.00151472, 0.00170909]
- links: [LeftSakeBaseFingerLink1, LeftSakeBaseFingerLink2, RightSakeBaseFingerLink1, RightSakeBaseFingerLink2]
  mass: 0.1
  principal_moments: [0.0002, 0.0002676, 0.0002676]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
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
      LeftSakeBaseFingerLink1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LeftSakeBaseFingerLink2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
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
      RightSakeBaseFingerLink1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RightSakeBaseFingerLink2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 14, 15, 16, 17, 18, 19, 20, 22, 21, 12, 13, 3, 4, 5, 6, 7, 8, 9, 11, 10]
      sign: [-1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0132
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 0.000452
      com: 0.000623
      parameters: 0.214
    diagnosis:
    - source_link: LeftShoulderYawLink
      image_link: RightShoulderYawLink
      quantity: rotational inertia
      source_value: iyy 0.02655 kg m^2
      image_value: iyy 0.0246 kg m^2
      relative: 0.0931392
      scaled: 0.131832
      scale: its largest entry
      test: mass_matrix_js
      contribution: 0.125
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
    link_residuals:
      Pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      SpineYawLink: [0.0, 0.0, 0.0266187, 0.0, 0.0, 0.0, 0.0, 0.0362851, 0.0, 0.0203262, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      SpineRollLink: [0.0, 0.0, 0.0526035, 0.0, 0.0, 0.0, 0.0, 0.000349954, 0.0, 0.014499, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      Torso: [0.0, 0.0, 0.000735977, 0.0, 0.0, 0.0, 0.0, 0.000488258, 0.0, 0.00198343, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      LeftShoulderPitchLink: [0.0, 0.0, 0.0, 0.0, 0.00382705, 0.00353357, 0.00396206, 0.000933284, 0.000316964,
        0.000792411, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftShoulderRollLink: [0.0, 0.000629596, 0.000244134, 3.38204e-05, 0.000120788, 0.00038652, 0.000265733,
        0.000869671, 0.000314048, 0.000144945, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftShoulderYawLink: [0.0, 0.000626483, 0.0018583, 0.00228473, 0.0504624, 0.0515465, 0.00168032,
        0.000266424, 0.041644, 4.74816e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftElbowPitchLink: [0.0, 0.0175902, 0.0654489, 0.0205264, 0.0816086, 0.0282423, 0.086865, 0.0143439,
        0.00472189, 0.0215603, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftWristYawLink: [0.0, 0.000171413, 0.000332843, 4.7922e-05, 0.00111, 0.00123141, 0.000901878,
        0.000242813, 3.46876e-05, 0.000416251, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftWristRollLink: [0.0, 0.00853023, 0.1693, 0.0153338, 0.0893936, 0.0767733, 0.0879914, 0.000233709,
        0.0156585, 0.000467418, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LeftGripperYawLink: [0.0, 0.0, 0.0328579, 0.0, 0.0, 0.0, 0.0, 0.00965391, 0.0, 0.00241348, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      LeftSakeBaseFingerLink1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LeftSakeBaseFingerLink2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      NeckYawLink: [0.0, 0.0, 0.0332285, 0.0, 0.0, 0.0, 0.0, 0.014218, 0.0, 0.0820425, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      Head: [0.0, 0.0, 0.214008, 0.0, 0.0, 0.0, 0.0, 0.0320876, 0.0, 0.00691021, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RightShoulderPitchLink: [0.0, 0.0, 0.0, 0.0, 0.00385152, 0.00355616, 0.00398738, 0.00093925, 0.000318991,
        0.000797477, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightShoulderRollLink: [0.0, 0.000629754, 0.000244195, 3.38288e-05, 0.000120745, 0.000386383, 0.000265638,
        0.000869362, 0.000313936, 0.000144894, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightShoulderYawLink: [0.0, 0.000625062, 0.00185409, 0.00227954, 0.0544825, 0.055653, 0.00181418,
        0.000287649, 0.0449616, 5.12642e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightElbowPitchLink: [0.0, 0.0177461, 0.066029, 0.0207083, 0.0918741, 0.0317948, 0.0977917, 0.0161482,
        0.00531586, 0.0242724, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightWristYawLink: [0.0, 0.000171406, 0.000332829, 4.792e-05, 0.00111206, 0.00123369, 0.000903548,
        0.000243263, 3.47518e-05, 0.000417022, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightWristRollLink: [0.0, 0.00729785, 0.144841, 0.0131185, 0.0779209, 0.0669203, 0.0766986, 0.000203715,
        0.0136489, 0.000407429, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RightGripperYawLink: [0.0, 0.0, 0.0328579, 0.0, 0.0, 0.0, 0.0, 0.00965391, 0.0, 0.00241348, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      RightSakeBaseFingerLink1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RightSakeBaseFingerLink2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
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
- tol: 0.0132
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: RightShoulderYawLink rotational inertia (s_xz)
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
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: SpineYaw by 3.14 (150% of its range); limit residual
    1.5 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0132
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000452
    com: 0.000623
    parameters: 0.214
  diagnosis:
  - source_link: LeftShoulderYawLink
    image_link: RightShoulderYawLink
    quantity: rotational inertia
    source_value: iyy 0.02655 kg m^2
    image_value: iyy 0.0246 kg m^2
    relative: 0.0931392
    scaled: 0.131832
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.125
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
  representations: {file: alex_sake_hands.symmetry.npz, sha256: b458aade783d03ec460ce9d7c96ce10549a77a4fd8a0df1bae30e808f2fe10ce}
