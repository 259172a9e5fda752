schema_version: 1
generator: morphoid 0.1.0
robot:
  name: ur5_gripper
  source: example-robot-data:ur_description/urdf/ur5_gripper.urdf
  sha256: 9b312a5e616ee115c975e6a86df70f97c6b3aa7446f551016c6093186c97bfd1
  base: fixed
  length_scale: 0.8293133379745987
  mass: 20.9939
joints:
- {name: shoulder_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: shoulder_lift_joint, type: revolute, nq: 1, nv: 1}
- {name: elbow_joint, type: revolute, nq: 1, nv: 1}
- {name: wrist_1_joint, type: revolute, nq: 1, nv: 1}
- {name: wrist_2_joint, type: revolute, nq: 1, nv: 1}
- {name: wrist_3_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: []
branches:
- label: b1
  dof: 6
  instances: [shoulder_pan_joint]
body_classes:
- links: [world]
  mass: 4.0
  principal_moments: [0.00443333156, 0.00443333156, 0.0072]
- links: [shoulder_link]
  mass: 3.7
  principal_moments: [0.00666, 0.010267495893, 0.010267495893]
- links: [upper_arm_link]
  mass: 8.393
  principal_moments: [0.0151074, 0.22689067591, 0.22689067591]
- links: [forearm_link]
  mass: 2.275
  principal_moments: [0.004095, 0.049443313556, 0.049443313556]
- links: [wrist_1_link, wrist_2_link]
  mass: 1.219
  principal_moments: [0.11117275553099999, 0.111172755531, 0.21942]
- links: [wrist_3_link]
  mass: 0.1879
  principal_moments: [0.0171364731454, 0.017136473145400004, 0.033822000000000005]
group:
  label: C2xC2
  order: 4
  point_group: C2v
  generators: [r180_z, s_yz]
  cayley: [[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      shoulder_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      upper_arm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      forearm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [1, 1, 1, 1, 1, 1]
      offset: [3.141592653589793, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: exact
    preserves_gravity: true
    feasible_limits: false
    limit_mismatch: 0.5000000005713333
    residuals:
      com: 0.0
      inertia: 0.0
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
      parameters: 0.0
    diagnosis: []
    link_residuals:
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      shoulder_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      upper_arm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      forearm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wrist_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [-1, -1, -1, -1, -1, -1]
      offset: [0.0, 3.141592653589793, 0.0, 3.141592653589793, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: false
    limit_mismatch: 0.5000000005713333
    residuals:
      com: 1.77e-09
      inertia: 3.42e-09
      mass_matrix_js: 2.85e-09
      mass_matrix: 2.85e-09
      potential: 1.21e-09
      parameters: 7.18e-09
    diagnosis: []
    link_residuals:
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      shoulder_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      upper_arm_link: [0.0, 3.22973e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.36673e-09, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      forearm_link: [0.0, 3.58233e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.32415e-09, 0.0, 0.0, 0.0, 3.58979e-09,
        0.0, 0.0, 0.0]
      wrist_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.87912e-09, 0.0, 0.0, 0.0, 3.58979e-09,
        0.0, 0.0, 0.0]
      wrist_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.87912e-09, 0.0, 0.0, 0.0, 0.0, 7.17959e-09,
        0.0, 0.0]
      wrist_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.87912e-09, 0.0, 7.17959e-09, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5]
      sign: [-1, -1, -1, -1, -1, -1]
      offset: [3.141592653589793, 3.141592653589793, 0.0, 3.141592653589793, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: false
    limit_mismatch: 0.5000000005713333
    residuals:
      com: 1.77e-09
      inertia: 3.42e-09
      mass_matrix_js: 2.85e-09
      mass_matrix: 2.85e-09
      potential: 1.21e-09
      parameters: 7.18e-09
    diagnosis: []
    link_residuals:
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      shoulder_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      upper_arm_link: [0.0, 3.22973e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.36673e-09, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      forearm_link: [0.0, 3.58233e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.32415e-09, 0.0, 0.0, 0.0, 3.58979e-09,
        0.0, 0.0, 0.0]
      wrist_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.87912e-09, 0.0, 0.0, 0.0, 3.58979e-09,
        0.0, 0.0, 0.0]
      wrist_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.87912e-09, 0.0, 0.0, 0.0, 0.0, 7.17959e-09,
        0.0, 0.0]
      wrist_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.87912e-09, 0.0, 7.17959e-09, 0.0, 0.0,
        0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
rejected:
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.0892] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.0892] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.0892] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.0892] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.0892] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.0892] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of shoulder_lift_joint through [0.0, 0.0, -0.0892] m; nearest
    joint of the same type is shoulder_lift_joint, its line through [0.0, 0.0, 0.0892] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: ur5_gripper.symmetry.npz, sha256: 93965e2c4fe9d49e421d900986f566bd1eefee70e70ca14be40436e9b224ee17}
