schema_version: 1
generator: morphoid 0.1.0
robot:
  name: borinot
  source: example-robot-data:borinot_description/urdf/borinot_flying_arm_2.urdf
  sha256: 76aaa60d8a0981346249df3bb0a5dec5ee6b99d7c294440333ab32a69383e650
  base: floating
  length_scale: 0.3415941109797297
  mass: 2.9105384499999998
joints:
- {name: flying_arm_2__j_bl_link1, type: revolute, nq: 1, nv: 1}
- {name: flying_arm_2__j_link1_link2, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: []
branches:
- label: b1
  dof: 2
  instances: [flying_arm_2__j_bl_link1]
body_classes:
- links: [borinot__base_link]
  mass: 2.647
  principal_moments: [0.026854677520396303, 0.027246422051605018, 0.039807168462897884]
- links: [flying_arm_2__link1]
  mass: 0.14853845
  principal_moments: [2.460691438992489e-05, 0.00041106999999999987, 0.00041756308561007505]
- links: [flying_arm_2__link2]
  mass: 0.115
  principal_moments: [1.972000000000001e-05, 0.0001755399999999999, 0.00017938000000000006]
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
      borinot__base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_2__link1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      flying_arm_2__link2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
    branch_permutations:
      b1: [0]
rejected:
- name: r180_[0.787,0,-0.617]
  description: rotation by 180 deg about [0.787,0,-0.617]
  R: [[0.23820092789530145, -1.2663807122793053e-05, -0.9712158965901687], [-1.2663807122793067e-05, -0.9999999998704798,
      9.933194614798772e-06], [-0.9712158965901688, 9.933194614798762e-06, -0.2382009280248216]]
  stage: dynamics
  reason: inertia residual 0.312 > tol 0.02
  residuals:
    com: 0.141
    inertia: 0.312
    mass_matrix_js: 0.0
    mass_matrix: 0.0344
    potential: 0.0864
    parameters: 1.58
  diagnosis:
  - source_link: borinot__base_link
    image_link: borinot__base_link
    quantity: CoM
    source_value: '[-0.01962, -0.00244, -0.004812] m'
    image_value: '[0, 0.00244, 0.0202] m'
    relative: 1.5806036303070754
  - source_link: flying_arm_2__link2
    image_link: flying_arm_2__link2
    quantity: CoM
    source_value: '[3.249e-17, -0.1149, 0.08033] m'
    image_value: '[-7.804e-18, -0.1149, -0.08033] m'
    relative: 1.1459319724495727
  - source_link: flying_arm_2__link1
    image_link: flying_arm_2__link1
    quantity: CoM
    source_value: '[-1.377e-05, -0.07871, 0.04153] m'
    image_value: '[1.377e-05, -0.07871, -0.04153] m'
    relative: 0.9334304939699596
- name: s_n[0.617,0,0.787]
  description: reflection through the plane with normal [0.617,0,0.787]
  R: [[0.23820092800324089, 2.029013289645879e-06, -0.9712158966441387], [2.029013289887231e-06, 0.999999999994596,
      2.586784408239307e-06], [-0.9712158966441385, 2.5867844081647663e-06, -0.23820092799783674]]
  stage: dynamics
  reason: inertia residual 0.312 > tol 0.02
  residuals:
    com: 0.0887
    inertia: 0.312
    mass_matrix_js: 0.0
    mass_matrix: 0.0335
    potential: 0.0839
    parameters: 1.56
  diagnosis:
  - source_link: borinot__base_link
    image_link: borinot__base_link
    quantity: CoM
    source_value: '[-0.01962, 0.00244, -0.004812] m'
    image_value: '[0, 0.00244, 0.0202] m'
    relative: 1.5623020642724132
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.109 > tol 0.02
  residuals:
    com: 0.109
    inertia: 0.00239
    mass_matrix_js: 0.0
    mass_matrix: 0.00774
    potential: 0.0179
    parameters: 1.15
  diagnosis:
  - source_link: flying_arm_2__link2
    image_link: flying_arm_2__link2
    quantity: CoM
    source_value: '[1.18e-06, -0.1149, 0.08033] m'
    image_value: '[-4.079e-18, -0.1149, -0.08033] m'
    relative: 1.1459379933755316
  - source_link: flying_arm_2__link1
    image_link: flying_arm_2__link1
    quantity: CoM
    source_value: '[1.438e-05, -0.07871, 0.04154] m'
    image_value: '[1.377e-05, -0.07871, -0.04153] m'
    relative: 0.9334369375891344
  - source_link: borinot__base_link
    image_link: borinot__base_link
    quantity: CoM
    source_value: '[0, -0.00244, 0.0202] m'
    image_value: '[0, 0.00244, 0.0202] m'
    relative: 0.23984076919415823
artifacts:
  representations: {file: borinot.symmetry.npz, sha256: f9d77468f01e6777b6e94b96b82dc13b95942aadc270546d3cb15df434c907ef}
