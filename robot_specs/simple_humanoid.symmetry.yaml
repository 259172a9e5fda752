schema_version: 1
generator: morphoid 0.1.0
document_sha256: c04e5fd0b6eda2fd2a3721991c075910905fa2f02353c6f46b47e0200c235cf0
robot:
  name: simple_humanoid
  source: example-robot-data:simple_humanoid_description/urdf/simple_humanoid.urdf
  sha256: 45ea718c44a2f543a44fa6e9305551bfd9a3cc25442d2d93a6af7688724abda1
  base: floating
  length_scale: 0.90275259623
  mass: 130.8
joints:
- {name: LLEG_HIP_R, type: revolute, nq: 1, nv: 1}
- {name: LLEG_HIP_P, type: revolute, nq: 1, nv: 1}
- {name: LLEG_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: LLEG_KNEE, type: revolute, nq: 1, nv: 1}
- {name: LLEG_ANKLE_P, type: revolute, nq: 1, nv: 1}
- {name: LLEG_ANKLE_R, type: revolute, nq: 1, nv: 1}
- {name: RLEG_HIP_R, type: revolute, nq: 1, nv: 1}
- {name: RLEG_HIP_P, type: revolute, nq: 1, nv: 1}
- {name: RLEG_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: RLEG_KNEE, type: revolute, nq: 1, nv: 1}
- {name: RLEG_ANKLE_P, type: revolute, nq: 1, nv: 1}
- {name: RLEG_ANKLE_R, type: revolute, nq: 1, nv: 1}
- {name: WAIST_P, type: revolute, nq: 1, nv: 1}
- {name: WAIST_R, type: revolute, nq: 1, nv: 1}
- {name: CHEST, type: revolute, nq: 1, nv: 1}
- {name: LARM_SHOULDER_P, type: revolute, nq: 1, nv: 1}
- {name: LARM_SHOULDER_R, type: revolute, nq: 1, nv: 1}
- {name: LARM_SHOULDER_Y, type: revolute, nq: 1, nv: 1}
- {name: LARM_ELBOW, type: revolute, nq: 1, nv: 1}
- {name: LARM_WRIST_Y, type: revolute, nq: 1, nv: 1}
- {name: LARM_WRIST_P, type: revolute, nq: 1, nv: 1}
- {name: LARM_WRIST_R, type: revolute, nq: 1, nv: 1}
- {name: RARM_SHOULDER_P, type: revolute, nq: 1, nv: 1}
- {name: RARM_SHOULDER_R, type: revolute, nq: 1, nv: 1}
- {name: RARM_SHOULDER_Y, type: revolute, nq: 1, nv: 1}
- {name: RARM_ELBOW, type: revolute, nq: 1, nv: 1}
- {name: RARM_WRIST_Y, type: revolute, nq: 1, nv: 1}
- {name: RARM_WRIST_P, type: revolute, nq: 1, nv: 1}
- {name: RARM_WRIST_R, type: revolute, nq: 1, nv: 1}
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
  instances: [LLEG_HIP_R, RLEG_HIP_R]
- label: b2
  dof: 17
  instances: [WAIST_P]
body_classes:
- links: [base_link]
  mass: 27.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [LLEG_LINK1, LLEG_LINK5, RLEG_LINK1, RLEG_LINK5]
  mass: 2.5
  principal_moments: [1.0, 1.0, 1.0]
- links: [LLEG_LINK2, RLEG_LINK2]
  mass: 2.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [LLEG_LINK3, RLEG_LINK3]
  mass: 5.1
  principal_moments: [1.0, 1.0, 1.0]
- links: [LLEG_LINK4, RLEG_LINK4]
  mass: 7.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [l_ankle, r_ankle]
  mass: 1.9
  principal_moments: [1.0, 1.0, 1.0]
- links: [WAIST_LINK1]
  mass: 6.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [WAIST_LINK2]
  mass: 30.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [torso]
  mass: 13.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [LARM_LINK1, RARM_LINK1]
  mass: 3.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [LARM_LINK2, LARM_LINK4, RARM_LINK2, RARM_LINK4]
  mass: 0.6
  principal_moments: [1.0, 1.0, 1.0]
- links: [LARM_LINK3, RARM_LINK3]
  mass: 1.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [LARM_LINK5, LARM_LINK6, l_wrist, RARM_LINK5, RARM_LINK6, r_wrist]
  mass: 0.4
  principal_moments: [1.0, 1.0, 1.0]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LLEG_LINK1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LLEG_LINK2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LLEG_LINK3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LLEG_LINK4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LLEG_LINK5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_ankle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RLEG_LINK1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RLEG_LINK2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RLEG_LINK3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RLEG_LINK4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RLEG_LINK5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_ankle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      WAIST_LINK1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      WAIST_LINK2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LARM_LINK1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LARM_LINK2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LARM_LINK3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LARM_LINK4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LARM_LINK5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LARM_LINK6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_wrist: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RARM_LINK1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RARM_LINK2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RARM_LINK3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RARM_LINK4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RARM_LINK5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RARM_LINK6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_wrist: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LLEG_HIP_Y by 3.14 (300% of its range), RARM_SHOULDER_P
    by 2.36 (100% of its range), LLEG_HIP_P by 1.22 (64% of its range) (+7 more); limit residual 3 > 0.1;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0192
    momentum_linear: 0.337
    momentum_angular: 0.0547
    composite_inertia: 0.059
    gravity_torque: 0.081
    com: 0.0649
    parameters: 0.86
  diagnosis:
  - source_link: WAIST_LINK2
    image_link: WAIST_LINK2
    quantity: CoM
    source_value: '[-0.11, 0, 0.25] m'
    image_value: '[0.11, 0, 0.25] m'
    relative: 0.805477
    scaled: 0.243699
    scale: L
    test: momentum_linear
    contribution: 0.815
  - source_link: LARM_LINK1
    image_link: LARM_LINK1
    quantity: CoM
    source_value: '[-0.1, 0.21, 0] m'
    image_value: '[0.1, 0.21, 0] m'
    relative: 0.859867
    scaled: 0.221545
    scale: L
    test: momentum_linear
    contribution: 0.0847
  - source_link: LLEG_LINK3
    image_link: LLEG_LINK3
    quantity: CoM
    source_value: '[0, -0.04, -0.3535] m'
    image_value: '[0, 0.04, -0.3535] m'
    relative: 0.224873
    scaled: 0.0886179
    scale: L
  - source_link: RLEG_LINK3
    image_link: RLEG_LINK3
    quantity: CoM
    source_value: '[0, 0.04, -0.3535] m'
    image_value: '[0, -0.04, -0.3535] m'
    relative: 0.224873
    scaled: 0.0886179
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LLEG_HIP_Y by 3.32 (317% of its range), WAIST_P
    by 3.14 (124% of its range), WAIST_R by 3.14 (124% of its range) (+7 more); limit residual 3.17 >
    0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.00728
    momentum_linear: 0.0673
    momentum_angular: 0.0118
    composite_inertia: 0.0108
    gravity_torque: 0.0176
    com: 0.0154
    parameters: 2.0
  diagnosis:
  - source_link: WAIST_LINK1
    image_link: WAIST_LINK1
    quantity: CoM
    source_value: '[0, 0, 0.1] m'
    image_value: '[0, 0, -0.1] m'
    relative: 2.0
    scaled: 0.221545
    scale: L
    test: momentum_linear
    contribution: 0.44
  - source_link: LLEG_LINK3
    image_link: RLEG_LINK3
    quantity: CoM
    source_value: '[0, 0.04, -0.3535] m'
    image_value: '[0, -0.04, -0.3535] m'
    relative: 0.224873
    scaled: 0.0886179
    scale: L
    test: momentum_linear
    contribution: 0.173
  - source_link: RLEG_LINK3
    image_link: LLEG_LINK3
    quantity: CoM
    source_value: '[0, -0.04, -0.3535] m'
    image_value: '[0, 0.04, -0.3535] m'
    relative: 0.224873
    scaled: 0.0886179
    scale: L
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LLEG_HIP_Y by 1.57 (150% of its range), WAIST_P
    by 3.14 (124% of its range), WAIST_R by 3.14 (124% of its range) (+13 more); limit residual 1.5 >
    0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.018
    momentum_linear: 0.339
    momentum_angular: 0.0553
    composite_inertia: 0.0637
    gravity_torque: 0.0817
    com: 0.0619
    parameters: 2.0
  diagnosis:
  - source_link: WAIST_LINK2
    image_link: WAIST_LINK2
    quantity: CoM
    source_value: '[-0.11, 0, 0.25] m'
    image_value: '[0.11, 0, 0.25] m'
    relative: 0.805477
    scaled: 0.243699
    scale: L
    test: momentum_linear
    contribution: 0.764
  - source_link: LARM_LINK1
    image_link: LARM_LINK1
    quantity: CoM
    source_value: '[-0.1, 0.21, 0] m'
    image_value: '[0.1, 0.21, 0] m'
    relative: 0.859867
    scaled: 0.221545
    scale: L
    test: momentum_linear
    contribution: 0.0816
  - source_link: WAIST_LINK1
    image_link: WAIST_LINK1
    quantity: CoM
    source_value: '[0, 0, 0.1] m'
    image_value: '[0, 0, -0.1] m'
    relative: 2.0
    scaled: 0.221545
    scale: L
artifacts:
  representations: {file: simple_humanoid.symmetry.npz, sha256: 33457596eceda12611025e7c04561404648145bde0cc4f59ec505d26aa3c9384}
