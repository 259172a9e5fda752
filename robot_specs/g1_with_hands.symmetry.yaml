schema_version: 1
generator: morphoid 0.1.0
document_sha256: 1060fbc159b5cb2abcdf05cb3677e9b41b621455b3d4908455b43dca26b91363
robot:
  name: g1_with_hands
  source: example-robot-data:g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf
  sha256: d808f4791eee679840d30ab87ee5b599df73d869591a9f96e5768a7905acf985
  base: floating
  length_scale: 0.78276539667
  mass: 34.394234
joints:
- {name: left_hip_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hip_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hip_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: left_knee_joint, type: revolute, nq: 1, nv: 1}
- {name: left_ankle_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: left_ankle_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hip_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hip_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hip_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: right_knee_joint, type: revolute, nq: 1, nv: 1}
- {name: right_ankle_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: right_ankle_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: waist_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: waist_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: waist_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: left_shoulder_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: left_elbow_joint, type: revolute, nq: 1, nv: 1}
- {name: left_wrist_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: left_wrist_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: left_wrist_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hand_index_0_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hand_index_1_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hand_middle_0_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hand_middle_1_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hand_thumb_0_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hand_thumb_1_joint, type: revolute, nq: 1, nv: 1}
- {name: left_hand_thumb_2_joint, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: right_elbow_joint, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hand_index_0_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hand_index_1_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hand_middle_0_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hand_middle_1_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hand_thumb_0_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hand_thumb_1_joint, type: revolute, nq: 1, nv: 1}
- {name: right_hand_thumb_2_joint, type: revolute, nq: 1, nv: 1}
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
  instances: [left_hip_pitch_joint, right_hip_pitch_joint]
- label: b2
  dof: 31
  instances: [waist_yaw_joint]
body_classes:
- links: [pelvis]
  mass: 3.814
  principal_moments: [0.0079185, 0.00931478, 0.0105549]
- links: [left_hip_pitch_link, right_hip_pitch_link]
  mass: 1.35
  principal_moments: [0.00116212, 0.00153422, 0.00181517]
- links: [left_hip_roll_link, right_hip_roll_link]
  mass: 1.52
  principal_moments: [0.00148755, 0.00241169, 0.00254986]
- links: [left_hip_yaw_link, right_hip_yaw_link]
  mass: 1.702
  principal_moments: [0.00160139, 0.00717575, 0.00776166]
- links: [left_knee_link, right_knee_link]
  mass: 1.932
  principal_moments: [0.00146458, 0.0112778, 0.0113804]
- links: [left_ankle_pitch_link, right_ankle_pitch_link]
  mass: 0.074
  principal_moments: [6.9195e-06, 1.40805e-05, 1.89e-05]
- links: [left_ankle_roll_link, right_ankle_roll_link]
  mass: 0.608
  principal_moments: [0.000217621, 0.0016161, 0.00167218]
- links: [waist_yaw_link]
  mass: 0.214
  principal_moments: [0.000102205, 0.000107714, 0.000163531]
- links: [waist_roll_link]
  mass: 0.086
  principal_moments: [6.339e-06, 7.079e-06, 8.245e-06]
- links: [torso_link]
  mass: 7.817
  principal_moments: [0.0273733, 0.109773, 0.121795]
- links: [left_shoulder_pitch_link, right_shoulder_pitch_link]
  mass: 0.718
  principal_moments: [0.000406394, 0.000432842, 0.000465864]
- links: [left_shoulder_roll_link, right_shoulder_roll_link]
  mass: 0.643
  principal_moments: [0.000388977, 0.000618011, 0.000691311]
- links: [left_shoulder_yaw_link, right_shoulder_yaw_link]
  mass: 0.734
  principal_moments: [0.000400661, 0.00103217, 0.00106187]
- links: [left_elbow_link, right_elbow_link]
  mass: 0.6
  principal_moments: [0.000259353, 0.000421612, 0.000443035]
- links: [left_wrist_roll_link, right_wrist_roll_link]
  mass: 0.08544498
  principal_moments: [3.57798e-05, 4.96646e-05, 5.48211e-05]
- links: [left_wrist_pitch_link, right_wrist_pitch_link]
  mass: 0.48404956
  principal_moments: [0.000164648, 0.000429873, 0.000430353]
- links: [left_wrist_yaw_link, right_wrist_yaw_link]
  mass: 0.45741501
  principal_moments: [0.000323842, 0.000895419, 0.00105989]
- links: [left_hand_index_0_link, left_hand_middle_0_link, left_hand_thumb_1_link, right_hand_index_0_link,
    right_hand_middle_0_link, right_hand_thumb_1_link]
  mass: 0.0588507
  principal_moments: [5.9666e-06, 1.22902e-05, 1.28514e-05]
- links: [left_hand_index_1_link, left_hand_middle_1_link, left_hand_thumb_2_link, right_hand_index_1_link,
    right_hand_middle_1_link, right_hand_thumb_2_link]
  mass: 0.02030626
  principal_moments: [1.53495e-06, 3.86645e-06, 4.61314e-06]
- links: [left_hand_thumb_0_link, right_hand_thumb_0_link]
  mass: 0.08623657
  principal_moments: [1.43741e-05, 1.60058e-05, 1.6546e-05]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_ankle_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_ankle_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_ankle_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_ankle_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      waist_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      waist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_shoulder_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_wrist_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_wrist_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_index_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_index_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_middle_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_hand_middle_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_hand_thumb_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_thumb_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_thumb_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_shoulder_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_wrist_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_wrist_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hand_index_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_index_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_middle_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_middle_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_thumb_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_thumb_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_thumb_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 12, 13, 14, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38,
        39, 40, 41, 42, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28]
      sign: [1, -1, -1, 1, 1, -1, 1, -1, -1, 1, 1, -1, -1, -1, 1, 1, -1, -1, 1, -1, 1, -1, -1, -1, -1,
        -1, 1, -1, -1, 1, -1, -1, 1, -1, 1, -1, -1, -1, -1, -1, 1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000601
      momentum_linear: 0.00166
      momentum_angular: 0.000927
      composite_inertia: 0.000558
      gravity_torque: 0.000288
      com: 0.000204
      parameters: 0.0347
    diagnosis:
    - source_link: torso_link
      image_link: torso_link
      quantity: CoM
      source_value: '[0.000931, -0.000346, 0.1508] m'
      image_value: '[0.000931, 0.000346, 0.1508] m'
      relative: 0.00458815
      scaled: 0.000884045
      scale: L
      test: momentum_linear
      contribution: 0.974
    link_residuals:
      pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00558154, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_ankle_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_ankle_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_knee_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00558154, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_ankle_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_ankle_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      waist_yaw_link: [0.0, 0.0, 0.0253663, 0.0, 0.0, 0.0, 0.0, 0.0244742, 0.0, 0.00181995, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      waist_roll_link: [0.0, 0.0, 0.0058766, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      torso_link: [0.0, 0.0, 0.00458815, 0.0, 0.0, 0.0, 0.0, 0.000835064, 0.0, 0.0012172, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      left_shoulder_pitch_link: [0.0, 0.0, 4.78525e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.09802e-09,
        3.60931e-06, 1.25844e-05, 0.0, 0.0, 0.0]
      left_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.43238e-09, 4.54902e-05,
        1.30469e-05, 0.0, 0.0, 0.0]
      left_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_wrist_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_wrist_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_index_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_index_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_middle_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_hand_middle_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      left_hand_thumb_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_thumb_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hand_thumb_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_shoulder_pitch_link: [0.0, 0.0, 4.78548e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.0979e-09,
        3.60926e-06, 1.25843e-05, 0.0, 0.0, 0.0]
      right_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.43282e-09, 4.54923e-05,
        1.30475e-05, 0.0, 0.0, 0.0]
      right_shoulder_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_elbow_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_wrist_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_wrist_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_hand_index_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_index_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_middle_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_middle_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_thumb_0_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_thumb_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      right_hand_thumb_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [1, 0]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.00166
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: torso_link CoM (s_xz)
rejected:
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_hip_yaw_joint through [-0.0246, 0.1165, -0.1288]
    m; nearest joint of the same type is left_hip_yaw_joint, its line through [0.0142, 0.1165, -0.1357]
    m'
  residuals: {}
  diagnosis: []
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of left_hip_yaw_joint through [-0.0246, -0.1165, -0.1288]
    m; nearest joint of the same type is right_hip_yaw_joint, its line through [0.0142, -0.1165, -0.1357]
    m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: g1_with_hands.symmetry.npz, sha256: edc887726a8339459d61fa28765affb9822475dccd69cd6ce969a308060e1da5}
