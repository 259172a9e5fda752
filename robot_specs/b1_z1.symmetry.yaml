schema_version: 1
generator: morphoid 0.1.0
document_sha256: 508d7a9144f426e45f1abbcb3e2ede13485e8f44106cdd0232865efcb580503e
robot:
  name: b1_z1
  source: example-robot-data:b1_description/urdf/b1-z1.urdf
  sha256: 5e0f040a977cea41e83102a1144faf060ae9b112052529bba191d16d2db7c5c6
  base: floating
  length_scale: 0.690612868477
  mass: 60.90997083
joints:
- {name: FL_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: FL_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: FL_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: FR_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: RL_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_hip_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_thigh_joint, type: revolute, nq: 1, nv: 1}
- {name: RR_calf_joint, type: revolute, nq: 1, nv: 1}
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
- {name: joint3, type: revolute, nq: 1, nv: 1}
- {name: joint4, type: revolute, nq: 1, nv: 1}
- {name: joint5, type: revolute, nq: 1, nv: 1}
- {name: joint6, type: revolute, nq: 1, nv: 1}
- {name: jointGripper, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['link "base": principal moments 0, 0, 3e-06 kg m^2 (an inertia about one axis only) violate
      the triangle inequality I1 + I2 >= I3 (0 < 3e-06), which every rigid body satisfies; the body is
      negligible (1e-06 kg is under 0.01% of the robot''s 60.9 kg; errors start at 5%), so morphoid keeps
      it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [FL_hip_joint, FR_hip_joint, RL_hip_joint, RR_hip_joint]
- label: b2
  dof: 7
  instances: [joint1]
body_classes:
- links: [base]
  mass: 26.26947581
  principal_moments: [0.192107, 0.846924, 0.875946]
- links: [FL_hip, FR_hip, RL_hip, RR_hip]
  mass: 2.366
  principal_moments: [0.0045362, 0.00664332, 0.00980696]
- links: [FL_thigh, FR_thigh, RL_thigh, RR_thigh]
  mass: 4.2
  principal_moments: [0.00814802, 0.0459334, 0.0487177]
- links: [FL_calf, FR_calf, RL_calf, RR_calf]
  mass: 0.907
  principal_moments: [0.000406131, 0.0160695, 0.0162164]
- links: [link01]
  mass: 0.67332551
  principal_moments: [0.000719308, 0.000839362, 0.00128328]
- links: [link02]
  mass: 1.19132258
  principal_moments: [0.00100468, 0.0243113, 0.0246612]
- links: [link03]
  mass: 0.83940874
  principal_moments: [0.000558432, 0.00938711, 0.00954365]
- links: [link04]
  mass: 0.56404563
  principal_moments: [0.000302655, 0.00094053, 0.000981656]
- links: [link05]
  mass: 0.38938492
  principal_moments: [0.000167332, 0.000547317, 0.000558961]
- links: [link06]
  mass: 0.81479462
  principal_moments: [0.000563744, 0.00185041, 0.00186845]
- links: [gripperMover]
  mass: 0.27621302
  principal_moments: [0.000172378, 0.000270888, 0.000359044]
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
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link01: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link02: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link03: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link04: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link05: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link06: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripperMover: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [3, 4, 5, 0, 1, 2, 9, 10, 11, 6, 7, 8, 12, 13, 14, 15, 16, 17, 18]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1, 1, -1, -1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0296
      momentum_linear: 0.00261
      momentum_angular: 0.00656
      composite_inertia: 0.00161
      gravity_torque: 0.00272
      com: 0.00272
      parameters: 0.655
    diagnosis:
    - source_link: gripperMover
      image_link: gripperMover
      quantity: CoM
      source_value: '[0.01321, -0.004767, 0.003805] m'
      image_value: '[0.01321, 0.004767, 0.003805] m'
      relative: 0.655408
      scaled: 0.0138054
      scale: L
      test: mass_matrix_js
      contribution: 0.247
    - source_link: trunk
      image_link: trunk
      quantity: CoM
      source_value: '[0.008987, -0.002243, 0.003013] m'
      image_value: '[0.008987, 0.002243, 0.003013] m'
      relative: 0.460556
      scaled: 0.00649568
      scale: L
    - source_link: link04
      image_link: link04
      quantity: CoM
      source_value: '[0.04367, -0.003647, -0.001702] m'
      image_value: '[0.04367, 0.003647, -0.001702] m'
      relative: 0.16635
      scaled: 0.0105627
      scale: L
    - source_link: link03
      image_link: link03
      quantity: CoM
      source_value: '[0.1061, 0.005418, 0.03476] m'
      image_value: '[0.1061, -0.005418, 0.03476] m'
      relative: 0.0969484
      scaled: 0.0156908
      scale: L
    link_residuals:
      base: [0.0, 0.0, 0.460556, 0.0, 0.0, 0.0, 0.0, 0.0024955, 0.0, 0.00162143, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      FL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      FR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      FR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RL_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RL_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RR_hip: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_thigh: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RR_calf: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.87342e-06, 0.0, 4.32048e-05, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      link01: [0.0, 0.0, 0.0029356, 0.0, 0.0, 0.0, 0.0, 7.08493e-05, 0.0, 0.000590411, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      link02: [0.0, 0.0, 0.0435769, 0.0, 0.0, 0.0, 0.0, 0.0359991, 0.0, 0.000121232, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      link03: [0.0, 0.0, 0.0969484, 0.0, 0.0, 0.0, 0.0, 0.0129406, 0.0, 0.00198833, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      link04: [0.0, 0.0, 0.16635, 0.0, 0.0, 0.0, 0.0, 0.116745, 0.0, 0.00855841, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      link05: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000648573, 0.0, 0.000210786, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      link06: [0.0, 0.0, 0.0048448, 0.0, 0.0, 0.0, 0.0, 0.00582094, 0.0, 0.00338879, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      gripperMover: [0.0, 0.0, 0.655408, 0.0, 0.0, 0.0, 0.0, 0.0272887, 0.0, 0.00424815, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0296
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: gripperMover CoM (s_xz)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.35, 0.0, -0.1935] m; nearest joint
    of the same type is joint2, its line through [0.35, 0.0, 0.1935] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.35, 0.0, -0.1935] m; nearest joint
    of the same type is joint2, its line through [0.35, 0.0, 0.1935] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: b1_z1.symmetry.npz, sha256: b27646dea84b728038fe46631b7d68f2f23625fdb60472b9a60b6c97f406efb3}
