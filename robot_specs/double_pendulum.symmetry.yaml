schema_version: 1
generator: morphoid 0.1.0
robot:
  name: double_pendulum
  source: example-robot-data:double_pendulum_description/urdf/double_pendulum.urdf
  sha256: da35e78442a786afa652d01768226cb8224b6ff324e694c56a5e752bc40946be
  base: fixed
  length_scale: 0.23710557195530013
  mass: 0.7010000000000001
joints:
- {name: joint1, type: revolute, nq: 1, nv: 1}
- {name: joint2, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: []
branches:
- label: b1
  dof: 2
  instances: [joint1]
body_classes:
- links: [base_link]
  mass: 0.10159
  principal_moments: [1.8041691090491592e-05, 1.8106972280767483e-05, 2.704833662874093e-05]
- links: [link1]
  mass: 0.26703
  principal_moments: [3.547914757598866e-05, 0.00038791000310733556, 0.0004092118493166759]
- links: [link2]
  mass: 0.33238
  principal_moments: [1.4552999260196677e-05, 0.0011665999999999998, 0.0011753000007398034]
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
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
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
    residuals:
      com: 1.13e-05
      inertia: 6.06e-05
      mass_matrix_js: 3.4e-09
      mass_matrix: 3.4e-09
      potential: 6.97e-06
      parameters: 0.000354
    diagnosis: []
    link_residuals:
      base_link: [0.0, 0.0, 1.79519e-11, 0.0, 0.0, 0.0, 0.0, 5.41175e-12, 0.0, 0.000250526, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      link1: [0.0, 0.0, 0.000111719, 0.0, 0.0, 0.0, 0.0, 4.48699e-06, 0.0, 0.000125469, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      link2: [0.0, 0.0, 3.73549e-09, 0.0, 0.0, 0.0, 0.0, 4.65445e-10, 0.0, 6.32409e-09, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.16 > tol 0.02
  residuals:
    com: 0.16
    inertia: 0.032
    mass_matrix_js: 3.4e-09
    mass_matrix: 3.4e-09
    potential: 6.97e-06
    parameters: 0.756
  diagnosis:
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.0147, -2.173e-06, 0.03601] m'
    image_value: '[0.0147, 2.173e-06, 0.03601] m'
    relative: 0.7557554125263112
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.02408, -1.937e-10, 0.1009] m'
    image_value: '[0.02408, 1.937e-10, 0.1009] m'
    relative: 0.46428945774644026
  - source_link: base_link
    image_link: base_link
    quantity: CoM
    source_value: '[-0.00303, -2.628e-13, 0.02912] m'
    image_value: '[0.00303, 2.628e-13, 0.02912] m'
    relative: 0.20698014501219528
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.16 > tol 0.02
  residuals:
    com: 0.16
    inertia: 0.032
    mass_matrix_js: 0.0
    mass_matrix: 0.0
    potential: 0.0
    parameters: 0.756
  diagnosis:
  - source_link: link1
    image_link: link1
    quantity: CoM
    source_value: '[-0.0147, 2.173e-06, 0.03601] m'
    image_value: '[0.0147, 2.173e-06, 0.03601] m'
    relative: 0.7557554042689703
  - source_link: link2
    image_link: link2
    quantity: CoM
    source_value: '[-0.02408, 1.937e-10, 0.1009] m'
    image_value: '[0.02408, 1.937e-10, 0.1009] m'
    relative: 0.46428945774644026
  - source_link: base_link
    image_link: base_link
    quantity: CoM
    source_value: '[-0.00303, 2.628e-13, 0.02912] m'
    image_value: '[0.00303, 2.628e-13, 0.02912] m'
    relative: 0.20698014501219528
artifacts:
  representations: {file: double_pendulum.symmetry.npz, sha256: 866012a18908b69ee7f7614959aa3ce66b03bdd3cc70b73efe10e0cf1c33fee3}
