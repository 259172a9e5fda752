schema_version: 1
generator: morphoid 0.1.0
robot:
  name: z1
  source: example-robot-data:z1_description/urdf/z1.urdf
  sha256: 0bfc0429ed53210f3867be3d8b4402c3e13b69934392223782535c99d31a76b0
  base: fixed
  length_scale: 0.3649825338286751
  mass: 5.2209698300000005
joints:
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
  warnings: []
branches:
- label: b1
  dof: 7
  instances: [joint1]
body_classes:
- links: [world]
  mass: 0.47247481
  principal_moments: [0.0003786577603646004, 0.000415206750495651, 0.0005313754891397485]
- links: [link01]
  mass: 0.67332551
  principal_moments: [0.0007193079115368317, 0.0008393617215586214, 0.001283280366904547]
- links: [link02]
  mass: 1.19132258
  principal_moments: [0.0010046826887863405, 0.02431125517369491, 0.024661152137518738]
- links: [link03]
  mass: 0.83940874
  principal_moments: [0.0005584319847385675, 0.009387114176283283, 0.00954365383897814]
- links: [link04]
  mass: 0.56404563
  principal_moments: [0.000302654756848166, 0.0009405295884601545, 0.0009816556546916797]
- links: [link05]
  mass: 0.38938492
  principal_moments: [0.00016733219779236638, 0.0005473169661462473, 0.0005589608360613863]
- links: [link06]
  mass: 0.81479462
  principal_moments: [0.0005637438140246148, 0.001850406780843349, 0.0018684538070926344]
- links: [gripperMover]
  mass: 0.27621302
  principal_moments: [0.00017237761845259838, 0.00027088818778116594, 0.00035904419376623574]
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
      perm: [0, 1, 2, 3, 4, 5, 6]
      sign: [1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      world: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link01: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link02: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link03: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link04: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link05: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link06: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripperMover: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint1 by 3.14; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0
    com: 0.0
    parameters: 0.0
  diagnosis: []
- name: s_n[1,0.0098,0]
  description: reflection through the plane with normal [1,0.0098,0]
  R: [[-0.9998078457337463, -0.01960284696786393, 0.0], [-0.01960284696786393, 0.9998078457337463, 0.0],
    [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint6 by 3.14, joint3 by 2.89, joint4 by 0.511
    (+1 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0493
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0147
    com: 0.0116
    parameters: 0.655
  diagnosis:
  - source_link: gripperMover
    image_link: gripperMover
    quantity: CoM
    source_value: '[0.01321, -0.004767, 0.003805] m'
    image_value: '[0.01321, 0.004767, 0.003805] m'
    relative: 0.6554075686284402
    scaled: 0.0261222
    scale: L
    test: mass_matrix_js
    contribution: 0.228
  - source_link: link03
    image_link: link03
    quantity: CoM
    source_value: '[0.1095, -0.005418, 0.02161] m'
    image_value: '[0.1061, -0.005418, 0.03476] m'
    relative: 0.12159727431529678
    scaled: 0.0372385
    scale: L
    test: mass_matrix_js
    contribution: 0.0783
  - source_link: link05
    image_link: link05
    quantity: CoM
    source_value: '[0.03122, 6.792e-18, -0.006463] m'
    image_value: '[0.03122, -3.766e-20, 0.006463] m'
    relative: 0.40550094961177197
    scaled: 0.0354163
    scale: L
  - source_link: link04
    image_link: link04
    quantity: rotational inertia
    source_value: ixz -4.091e-05 kg m^2
    image_value: ixz 4.091e-05 kg m^2
    relative: 0.08395598923671294
    scaled: 0.119426
    scale: its largest entry
- name: s_n[0.0098,-1,0]
  description: reflection through the plane with normal [0.0098,-1,0]
  R: [[0.9998078457337463, 0.01960284696786393, 0.0], [0.01960284696786393, -0.9998078457337463, 0.0],
    [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: joint6 by 3.14, joint1 by 3.12, joint3 by 2.89
    (+2 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0493
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.0147
    com: 0.0116
    parameters: 0.655
  diagnosis:
  - source_link: gripperMover
    image_link: gripperMover
    quantity: CoM
    source_value: '[0.01321, -0.004767, 0.003805] m'
    image_value: '[0.01321, 0.004767, 0.003805] m'
    relative: 0.65540756862844
    scaled: 0.0261222
    scale: L
    test: mass_matrix_js
    contribution: 0.228
  - source_link: link03
    image_link: link03
    quantity: CoM
    source_value: '[0.1095, -0.005418, 0.02161] m'
    image_value: '[0.1061, -0.005418, 0.03476] m'
    relative: 0.12159727431529682
    scaled: 0.0372385
    scale: L
    test: mass_matrix_js
    contribution: 0.0783
  - source_link: link05
    image_link: link05
    quantity: CoM
    source_value: '[0.03122, -3.183e-18, -0.006463] m'
    image_value: '[0.03122, -3.957e-20, 0.006463] m'
    relative: 0.40550094961177197
    scaled: 0.0354163
    scale: L
  - source_link: link04
    image_link: link04
    quantity: rotational inertia
    source_value: ixz -4.091e-05 kg m^2
    image_value: ixz 4.091e-05 kg m^2
    relative: 0.08395598923671294
    scaled: 0.119426
    scale: its largest entry
artifacts:
  representations: {file: z1.symmetry.npz, sha256: 3e61232b57c09d7f54da0b5eb8f90ee5cb060a71fcdac419c1e870bb41844658}
