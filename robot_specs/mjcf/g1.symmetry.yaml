schema_version: 1
generator: morphoid 0.1.0
document_sha256: ec8d8f5f9062f144e4e9a10ea539f99cc76f0f8e4b415be4572cff6e37ac4d7f
robot:
  name: g1_29dof_rev_1_0
  source: mujoco_menagerie:unitree_g1/g1.xml
  sha256: a5a93bad95569046a9409acf016e2ae7851a013607cdec8123564fb270dc8c1d
  base: floating
  length_scale: 0.782765396507
  mass: 33.341142
  format: mjcf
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
- {name: right_shoulder_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: right_shoulder_yaw_joint, type: revolute, nq: 1, nv: 1}
- {name: right_elbow_joint, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_pitch_joint, type: revolute, nq: 1, nv: 1}
- {name: right_wrist_yaw_joint, type: revolute, nq: 1, nv: 1}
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
  dof: 17
  instances: [waist_yaw_joint]
body_classes:
- links: [pelvis]
  mass: 3.813
  principal_moments: [0.0079184, 0.0093089, 0.010549]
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
  mass: 7.818
  principal_moments: [0.0273735, 0.109825, 0.121847]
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
  mass: 0.085445
  principal_moments: [3.57798e-05, 4.96646e-05, 5.48211e-05]
- links: [left_wrist_pitch_link, right_wrist_pitch_link]
  mass: 0.48405
  principal_moments: [0.000164648, 0.000429873, 0.000430353]
- links: [left_wrist_yaw_link, right_wrist_yaw_link]
  mass: 0.254576
  principal_moments: [0.000147566, 0.000559993, 0.000646113]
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
        25, 26, 27, 28]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
    branch_permutations:
      b1: [0, 1]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 12, 13, 14, 22, 23, 24, 25, 26, 27, 28, 15, 16, 17,
        18, 19, 20, 21]
      sign: [1, -1, -1, 1, 1, -1, 1, -1, -1, 1, 1, -1, -1, -1, 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1,
        1, -1, 1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000752
      momentum_linear: 0.00168
      momentum_angular: 0.000965
      composite_inertia: 0.000554
      gravity_torque: 0.000296
      com: 0.00021
      parameters: 0.0347
    diagnosis:
    - source_link: torso_link
      image_link: torso_link
      quantity: CoM
      source_value: '[0.002032, -0.0003397, 0.1846] m'
      image_value: '[0.002032, 0.0003397, 0.1846] m'
      relative: 0.00368061
      scaled: 0.000867905
      scale: L
      test: momentum_linear
      contribution: 0.975
    link_residuals:
      pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_hip_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      left_hip_yaw_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      left_knee_link: [0.0, 0.0, 0.0, 0.0, 1.14533e-06, 1.1162e-06, 2.24686e-07, 4.50413e-06, 0.00558122,
        4.95552e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      right_knee_link: [0.0, 0.0, 0.0, 0.0, 1.14533e-06, 1.11619e-06, 2.24686e-07, 4.50412e-06, 0.00558121,
        4.95552e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      right_ankle_pitch_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      right_ankle_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      waist_yaw_link: [0.0, 0.0, 0.0253663, 0.0, 0.0, 0.0, 0.0, 0.0244725, 0.0, 0.00181992, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      waist_roll_link: [0.0, 0.0, 0.0058766, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      torso_link: [0.0, 0.0, 0.00368061, 0.0, 0.0, 0.0, 0.0, 0.000374122, 0.0, 0.000186493, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      left_shoulder_pitch_link: [0.0, 0.0, 4.78526e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.09801e-09,
        3.60928e-06, 1.25844e-05, 0.0, 0.0, 0.0]
      left_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.43239e-09, 4.54902e-05,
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
      right_shoulder_pitch_link: [0.0, 0.0, 4.78549e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.09789e-09,
        3.60924e-06, 1.25842e-05, 0.0, 0.0, 0.0]
      right_shoulder_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.43283e-09, 4.54924e-05,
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
- tol: 0.00168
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
  representations: {file: g1.symmetry.npz, sha256: 723702d58cd03352c61fad8706c1370d40a450930a74f51139291350af4257e7}
