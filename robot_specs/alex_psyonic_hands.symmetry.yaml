schema_version: 1
generator: morphoid 0.1.0
document_sha256: f218593ae608a9c5edc66674f3c56c406355d7ebdcec583cb6d4305bd074c06c
robot:
  name: alex_psyonic_hands
  source: example-robot-data:alex_description/urdf/alex_psyonic_hands.urdf
  sha256: 1fb8a4f8db2347af4f5260141bedfbfdd23309b7cbeed3e552f033553b69851b
  base: fixed
  length_scale: 0.715931768919
  mass: 47.71683788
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
- {name: Left_index_q1, type: revolute, nq: 1, nv: 1}
- {name: Left_index_q2, type: revolute, nq: 1, nv: 1}
- {name: Left_middle_q1, type: revolute, nq: 1, nv: 1}
- {name: Left_middle_q2, type: revolute, nq: 1, nv: 1}
- {name: Left_pinky_q1, type: revolute, nq: 1, nv: 1}
- {name: Left_pinky_q2, type: revolute, nq: 1, nv: 1}
- {name: Left_ring_q1, type: revolute, nq: 1, nv: 1}
- {name: Left_ring_q2, type: revolute, nq: 1, nv: 1}
- {name: Left_thumb_q1, type: revolute, nq: 1, nv: 1}
- {name: Left_thumb_q2, type: revolute, nq: 1, nv: 1}
- {name: NeckYaw, type: revolute, nq: 1, nv: 1}
- {name: NeckPitch, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderPitch, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderRoll, type: revolute, nq: 1, nv: 1}
- {name: RightShoulderYaw, type: revolute, nq: 1, nv: 1}
- {name: RightElbowPitch, type: revolute, nq: 1, nv: 1}
- {name: RightWristYaw, type: revolute, nq: 1, nv: 1}
- {name: RightWristRoll, type: revolute, nq: 1, nv: 1}
- {name: RightGripperYaw, type: revolute, nq: 1, nv: 1}
- {name: Right_index_q1, type: revolute, nq: 1, nv: 1}
- {name: Right_index_q2, type: revolute, nq: 1, nv: 1}
- {name: Right_middle_q1, type: revolute, nq: 1, nv: 1}
- {name: Right_middle_q2, type: revolute, nq: 1, nv: 1}
- {name: Right_pinky_q1, type: revolute, nq: 1, nv: 1}
- {name: Right_pinky_q2, type: revolute, nq: 1, nv: 1}
- {name: Right_ring_q1, type: revolute, nq: 1, nv: 1}
- {name: Right_ring_q2, type: revolute, nq: 1, nv: 1}
- {name: Right_thumb_q1, type: revolute, nq: 1, nv: 1}
- {name: Right_thumb_q2, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['3 links (LeftPsyonicAbilityBaseLink, RightPsyonicAbilityBaseLink, Right_thumb_base): principal
      moments 0.000266232, 0.00101148, 0.00140154 kg m^2 violate the triangle inequality I1 + I2 >= I3
      (0.00127772 < 0.00140154), which every rigid body satisfies; the body is negligible (0.2 kg is 0.42%
      of the robot''s 47.7 kg; errors start at 5%), so morphoid keeps it as written; recompute the inertia
      tensor', 'link "Left_thumb_base": principal moments 0.000266232, 0.00101148, 0.00140154 kg m^2 violate
      the triangle inequality I1 + I2 >= I3 (0.00127772 < 0.00140154), which every rigid body satisfies;
      the body is negligible (0.4 kg is 0.84% of the robot''s 47.7 kg; errors start at 5%), so morphoid
      keeps it as written; recompute the inertia tensor', '2 joints (Left_index_q2, Right_index_q2): <mimic>
      names joint "index_q1" which does not exist (did you mean "Left_index_q1" or "Right_index_q1" or
      "Left_index_q2"); pinocchio ignores the mimic, and so does morphoid; fix the mimic joint', '2 joints
      (Left_middle_q2, Right_middle_q2): <mimic> names joint "middle_q1" which does not exist (did you
      mean "Left_middle_q1" or "Right_middle_q1" or "Left_middle_q2"); pinocchio ignores the mimic, and
      so does morphoid; fix the mimic joint', '2 joints (Left_ring_q2, Right_ring_q2): <mimic> names joint
      "ring_q1" which does not exist (did you mean "Left_ring_q1" or "Right_ring_q1" or "Left_ring_q2");
      pinocchio ignores the mimic, and so does morphoid; fix the mimic joint', '2 joints (Left_pinky_q2,
      Right_pinky_q2): <mimic> names joint "pinky_q1" which does not exist (did you mean "Left_pinky_q1"
      or "Right_pinky_q1" or "Left_pinky_q2"); pinocchio ignores the mimic, and so does morphoid; fix
      the mimic joint']
branches:
- label: b1
  dof: 39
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
- links: [LeftGripperYawLink]
  mass: 0.851
  principal_moments: [0.000818901, 0.00289925, 0.00330701]
- links: [Left_index_L1, Left_middle_L1, Left_pinky_L1, Left_ring_L1, Right_index_L1, Right_middle_L1,
    Right_pinky_L1, Right_ring_L1]
  mass: 0.00635888
  principal_moments: [2.96432e-07, 3.69601e-06, 3.81765e-06]
- links: [Left_index_L2, Left_middle_L2, Left_pinky_L2, Left_ring_L2, Right_index_L2, Right_middle_L2,
    Right_pinky_L2, Right_ring_L2]
  mass: 0.00645
  principal_moments: [1.71391e-07, 2.63553e-06, 2.64645e-06]
- links: [Left_thumb_L1, Right_thumb_L1]
  mass: 0.00268342
  principal_moments: [1.14409e-07, 7.42718e-07, 8.14795e-07]
- links: [Left_thumb_L2, Right_thumb_L2]
  mass: 0.0055
  principal_moments: [2.87855e-06, 1.70892e-05, 1.80207e-05]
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
- links: [RightGripperYawLink]
  mass: 0.651
  principal_moments: [0.000894534, 0.00312267, 0.00360374]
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
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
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
      Left_index_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_index_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_middle_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_middle_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_pinky_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_pinky_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_ring_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_ring_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_thumb_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Left_thumb_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      Right_index_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_index_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_middle_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_middle_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_pinky_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_pinky_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_ring_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_ring_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_thumb_L1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      Right_thumb_L2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: SpineYaw by 3.14 (150% of its range); limit residual
    1.5 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.177
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0118
    com: 0.0112
    parameters: 1.0
  diagnosis:
  - source_link: Left_thumb_base
    image_link: RightPsyonicAbilityBaseLink
    quantity: mass
    source_value: 0.4 kg
    image_value: 0.2 kg
    relative: 0.5
    scaled: 0.5
    scale: its mass
    test: mass_matrix_js
    contribution: 0.068
  - source_link: LeftPsyonicAbilityBaseLink
    image_link: Right_thumb_base
    quantity: CoM
    source_value: '[0.02242, -0.000158, -0.05659] m'
    image_value: '[0.04638, 0.003596, -0.09092] m'
    relative: 0.690653
    scaled: 0.0587171
    scale: L
    test: mass_matrix_js
    contribution: 0.0616
  - source_link: RightPsyonicAbilityBaseLink
    image_link: Left_thumb_base
    quantity: mass
    source_value: 0.2 kg
    image_value: 0.4 kg
    relative: 1.0
    scaled: 1.0
    scale: its mass
  - source_link: Left_thumb_L2
    image_link: Right_thumb_L2
    quantity: CoM
    source_value: '[0.03002, 0.005595, -0.02204] m'
    image_value: '[0.03002, 0.005595, -0.03034] m'
    relative: 0.220402
    scaled: 0.0115945
    scale: L
  - source_link: Head
    image_link: Head
    quantity: CoM
    source_value: '[0.03237, 0.003568, 0.007163] m'
    image_value: '[0.03237, -0.003568, 0.007163] m'
    relative: 0.214008
    scaled: 0.00996743
    scale: L
  - source_link: Right_thumb_L2
    image_link: Left_thumb_L2
    quantity: CoM
    source_value: '[0.03002, 0.005595, 0.03034] m'
    image_value: '[0.03002, 0.005595, 0.02204] m'
    relative: 0.192818
    scaled: 0.0115945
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
  - source_link: Right_thumb_L1
    image_link: Left_thumb_L1
    quantity: CoM
    source_value: '[0.01461, -0.001891, -0.08334] m'
    image_value: '[0.01461, -0.001891, -0.08957] m'
    relative: 0.0736252
    scaled: 0.00870344
    scale: L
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
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.177 > tol 0.07
  residuals:
    mass_matrix_js: 0.177
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0118
    com: 0.0112
    parameters: 1.0
  diagnosis:
  - source_link: Left_thumb_base
    image_link: RightPsyonicAbilityBaseLink
    quantity: mass
    source_value: 0.4 kg
    image_value: 0.2 kg
    relative: 0.5
    scaled: 0.5
    scale: its mass
    test: mass_matrix_js
    contribution: 0.068
  - source_link: LeftPsyonicAbilityBaseLink
    image_link: Right_thumb_base
    quantity: CoM
    source_value: '[0.02242, -0.000158, -0.05659] m'
    image_value: '[0.04638, 0.003596, -0.09092] m'
    relative: 0.690653
    scaled: 0.0587171
    scale: L
    test: mass_matrix_js
    contribution: 0.0616
  - source_link: RightPsyonicAbilityBaseLink
    image_link: Left_thumb_base
    quantity: mass
    source_value: 0.2 kg
    image_value: 0.4 kg
    relative: 1.0
    scaled: 1.0
    scale: its mass
  - source_link: Left_thumb_L2
    image_link: Right_thumb_L2
    quantity: CoM
    source_value: '[0.03002, 0.005595, -0.02204] m'
    image_value: '[0.03002, 0.005595, -0.03034] m'
    relative: 0.220402
    scaled: 0.0115945
    scale: L
  - source_link: Head
    image_link: Head
    quantity: CoM
    source_value: '[0.03237, 0.003568, 0.007163] m'
    image_value: '[0.03237, -0.003568, 0.007163] m'
    relative: 0.214008
    scaled: 0.00996743
    scale: L
  - source_link: Right_thumb_L2
    image_link: Left_thumb_L2
    quantity: CoM
    source_value: '[0.03002, 0.005595, 0.03034] m'
    image_value: '[0.03002, 0.005595, 0.02204] m'
    relative: 0.192818
    scaled: 0.0115945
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
  - source_link: Right_thumb_L1
    image_link: Left_thumb_L1
    quantity: CoM
    source_value: '[0.01461, -0.001891, -0.08334] m'
    image_value: '[0.01461, -0.001891, -0.08957] m'
    relative: 0.0736252
    scaled: 0.00870344
    scale: L
artifacts:
  representations: {file: alex_psyonic_hands.symmetry.npz, sha256: 646559af128bbda601cc83e9a4e8afd9499cd753eb0cbdfd5b1dbec19c2dbd8c}
