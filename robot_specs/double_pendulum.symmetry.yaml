schema_version: 1
generator: morphoid 0.1.0
document_sha256: 8b128727385c32d0b922140541ec35aea014d29ad5811c8ec19c645b7bab37d9
robot:
  name: double_pendulum
  source: example-robot-data:double_pendulum_description/urdf/double_pendulum.urdf
  sha256: da35e78442a786afa652d01768226cb8224b6ff324e694c56a5e752bc40946be
  base: fixed
  length_scale: 0.237105571955
  mass: 0.701
joints:
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 2
  instances: [joint1]
body_classes:
- links: [base_link]
  mass: 0.10159
  principal_moments: [1.80417e-05, 1.8107e-05, 2.70483e-05]
- links: [link1]
  mass: 0.26703
  principal_moments: [3.54791e-05, 0.00038791, 0.000409212]
- links: [link2]
  mass: 0.33238
  principal_moments: [1.4553e-05, 0.0011666, 0.0011753]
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
      perm: [0, 1]
      sign: [1, 1]
      offset: [0.0, 0.0]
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
      link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1]
      sign: [-1, -1]
      offset: [0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 3.52e-09
      momentum_linear: 0.0
      momentum_angular: 0.0
      composite_inertia: 0.0
      gravity_torque: 8.16e-06
      com: 8.17e-06
      parameters: 0.000178
    diagnosis:
    - source_link: link1
      image_link: link1
      quantity: CoM
      source_value: '[0.0147, -2.173e-06, 0.03601] m'
      image_value: '[0.0147, 2.173e-06, 0.03601] m'
      relative: 0.000111719
      scaled: 1.83269e-05
      scale: L
      test: com
      contribution: 1.0
    link_residuals:
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link1: [0.0, 0.0, 0.000111719, 0.0, 0.0, 0.0, 0.0, 4.48699e-06, 0.0, 0.000125469, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 3.73549e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 6.32409e-09, 0.0, 0.0, 0.0, 0.0, 0.0,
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
- tol: 8.17e-06
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: link1 CoM (s_xz)
- tol: 0.168
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, r180_z, s_xz, s_yz]
  keeps_gravity: true
  broken_by: link2 CoM (r180_z)
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.168 > tol 0.07
  residuals:
    mass_matrix_js: 3.52e-09
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 8.16e-06
    com: 0.168
    parameters: 0.756
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.02408, 0, 0.1009] m'
    image_value: '[0.02408, 0, 0.1009] m'
    relative: 0.464289
    scaled: 0.203087
    scale: L
    test: com
    contribution: 0.671
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.0147, -2.173e-06, 0.03601] m'
    image_value: '[0.0147, 2.173e-06, 0.03601] m'
    relative: 0.755755
    scaled: 0.123978
    scale: L
    test: com
    contribution: 0.329
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.168 > tol 0.07
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.168
    parameters: 0.756
  diagnosis:
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.02408, 0, 0.1009] m'
    image_value: '[0.02408, 0, 0.1009] m'
    relative: 0.464289
    scaled: 0.203087
    scale: L
    test: com
    contribution: 0.671
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.0147, 2.173e-06, 0.03601] m'
    image_value: '[0.0147, 2.173e-06, 0.03601] m'
    relative: 0.755755
    scaled: 0.123978
    scale: L
    test: com
    contribution: 0.329
artifacts:
  representations: {file: double_pendulum.symmetry.npz, sha256: 866012a18908b69ee7f7614959aa3ce66b03bdd3cc70b73efe10e0cf1c33fee3}
