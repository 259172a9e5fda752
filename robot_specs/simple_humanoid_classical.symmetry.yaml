schema_version: 1
generator: morphoid 0.1.0
document_sha256: a1a6d1a073252e7eed438d380c137757d1825a2cb1a5aec292fa276996b9e15e
robot:
  name: simple_humanoid_classical
  source: example-robot-data:simple_humanoid_description/urdf/simple_humanoid_classical.urdf
  sha256: 44b58d575fecbdfe5ee1d1dc041b0bc24e1a75dc2a14244cc4ea11f07798cf48
  base: floating
  length_scale: 0.90275259623
  mass: 130.8
joints:
- {name: LLEG_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: LLEG_HIP_R, type: revolute, nq: 1, nv: 1}
- {name: LLEG_HIP_P, type: revolute, nq: 1, nv: 1}
- {name: LLEG_KNEE, type: revolute, nq: 1, nv: 1}
- {name: LLEG_ANKLE_P, type: revolute, nq: 1, nv: 1}
- {name: LLEG_ANKLE_R, type: revolute, nq: 1, nv: 1}
- {name: RLEG_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: RLEG_HIP_R, type: revolute, nq: 1, nv: 1}
- {name: RLEG_HIP_P, type: revolute, nq: 1, nv: 1}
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
  instances: [LLEG_HIP_Y, RLEG_HIP_Y]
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
  reason: 'maps the joint limits outside their ranges: LLEG_HIP_Y by 1.92 (100% of its range), RARM_SHOULDER_P
    by 2.36 (100% of its range), RLEG_HIP_Y by 1.92 (100% of its range) (+7 more); limit residual 1 >
    0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0175
    momentum_linear: 0.35
    momentum_angular: 0.0519
    composite_inertia: 0.0596
    gravity_torque: 0.0863
    com: 0.0689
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
    contribution: 0.757
  - source_link: LARM_LINK1
    image_link: LARM_LINK1
    quantity: CoM
    source_value: '[-0.1, 0.21, 0] m'
    image_value: '[0.1, 0.21, 0] m'
    relative: 0.859867
    scaled: 0.221545
    scale: L
    test: momentum_linear
    contribution: 0.0818
  - source_link: LLEG_LINK1
    image_link: LLEG_LINK1
    quantity: CoM
    source_value: '[0, -0.1, 0] m'
    image_value: '[0, 0.1, 0] m'
    relative: 2.0
    scaled: 0.221545
    scale: L
  - source_link: LLEG_LINK3
    image_link: LLEG_LINK3
    quantity: CoM
    source_value: '[0, -0.04, 0] m'
    image_value: '[0, 0.04, 0] m'
    relative: 2.0
    scaled: 0.0886179
    scale: L
  - source_link: RLEG_LINK1
    image_link: RLEG_LINK1
    quantity: CoM
    source_value: '[0, 0.1, 0] m'
    image_value: '[0, -0.1, 0] m'
    relative: 2.0
    scaled: 0.221545
    scale: L
  - source_link: RLEG_LINK3
    image_link: RLEG_LINK3
    quantity: CoM
    source_value: '[0, 0.04, 0] m'
    image_value: '[0, -0.04, 0] m'
    relative: 2.0
    scaled: 0.0886179
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LLEG_HIP_P by 1.57 (150% of its range), WAIST_P
    by 3.14 (124% of its range), WAIST_R by 3.14 (124% of its range) (+8 more); limit residual 1.5 > 0.1;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.055
    momentum_linear: 0.0711
    momentum_angular: 0.0254
    composite_inertia: 0.0158
    gravity_torque: 0.0181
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
    contribution: 0.406
  - source_link: LLEG_LINK5
    image_link: RLEG_LINK5
    quantity: CoM
    source_value: '[0.15, 0, 0] m'
    image_value: '[-0.15, 0, 0] m'
    relative: 2.0
    scaled: 0.332317
    scale: L
  - source_link: RLEG_LINK5
    image_link: LLEG_LINK5
    quantity: CoM
    source_value: '[0.15, 0, 0] m'
    image_value: '[-0.15, 0, 0] m'
    relative: 2.0
    scaled: 0.332317
    scale: L
  - source_link: l_ankle
    image_link: r_ankle
    quantity: CoM
    source_value: '[-0.28, 0, -0.2] m'
    image_value: '[0.28, 0, -0.2] m'
    relative: 1.62747
    scaled: 0.620325
    scale: L
  - source_link: r_ankle
    image_link: l_ankle
    quantity: CoM
    source_value: '[-0.28, 0, -0.2] m'
    image_value: '[0.28, 0, -0.2] m'
    relative: 1.62747
    scaled: 0.620325
    scale: L
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LLEG_HIP_P by 1.57 (150% of its range), WAIST_P
    by 3.14 (124% of its range), WAIST_R by 3.14 (124% of its range) (+13 more); limit residual 1.5 >
    0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0175
    momentum_linear: 0.35
    momentum_angular: 0.0512
    composite_inertia: 0.062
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
    contribution: 0.759
  - source_link: LARM_LINK1
    image_link: LARM_LINK1
    quantity: CoM
    source_value: '[-0.1, 0.21, 0] m'
    image_value: '[0.1, 0.21, 0] m'
    relative: 0.859867
    scaled: 0.221545
    scale: L
    test: momentum_linear
    contribution: 0.0866
  - source_link: WAIST_LINK1
    image_link: WAIST_LINK1
    quantity: CoM
    source_value: '[0, 0, 0.1] m'
    image_value: '[0, 0, -0.1] m'
    relative: 2.0
    scaled: 0.221545
    scale: L
artifacts:
  representations: {file: simple_humanoid_classical.symmetry.npz, sha256: ec8363d8e1e98626753059e277ac8befefd8e8855c6632cf9e26b2d3b46378bf}
