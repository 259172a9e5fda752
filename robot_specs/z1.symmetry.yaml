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
  tol: 0.02
  samples: 128
  kinematic_only: false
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
  label: C2
  order: 2
  point_group: C2
  generators: [r180_z]
  cayley: [[0, 1], [1, 0]]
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
      link01: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link02: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link03: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link04: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link05: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link06: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripperMover: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6]
      sign: [1, 1, 1, 1, 1, 1, 1]
      offset: [3.141592653589793, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: false
    limit_mismatch: 0.6000000000000001
    residuals:
      com: 0.00553
      inertia: 0.00085
      mass_matrix_js: 0.0
      mass_matrix: 0.0
      potential: 0.0
      parameters: 0.266
    diagnosis:
    - source_link: world
      image_link: world
      quantity: CoM
      source_value: '[0.00335, 0.0001362, 0.02496] m'
      image_value: '[-0.00335, -0.0001362, 0.02496] m'
      relative: 0.2662636960816344
    link_residuals:
      world: [0.0, 0.266044, 0.010813, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0268169, 0.00256014, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      link01: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link02: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link03: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link04: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link05: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link06: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripperMover: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
rejected:
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: inertia residual 0.0509 > tol 0.02
  residuals:
    com: 0.0171
    inertia: 0.0509
    mass_matrix_js: 0.00796
    mass_matrix: 0.00796
    potential: 0.00112
    parameters: 0.655
  diagnosis:
  - source_link: gripperMover
    image_link: gripperMover
    quantity: CoM
    source_value: '[0.01321, -0.004767, 0.003805] m'
    image_value: '[0.01321, 0.004767, 0.003805] m'
    relative: 0.6554075686284399
  - source_link: world
    image_link: world
    quantity: CoM
    source_value: '[0.00335, -0.0001362, 0.02496] m'
    image_value: '[-0.00335, -0.0001362, 0.02496] m'
    relative: 0.26604404594985054
  - source_link: link04
    image_link: link04
    quantity: CoM
    source_value: '[0.04367, -0.003647, -0.001702] m'
    image_value: '[0.04367, 0.003647, -0.001702] m'
    relative: 0.16634987222762654
  - source_link: link03
    image_link: link03
    quantity: CoM
    source_value: '[0.1061, 0.005418, 0.03476] m'
    image_value: '[0.1061, -0.005418, 0.03476] m'
    relative: 0.09694837396052423
  - source_link: link02
    image_link: link02
    quantity: rotational inertia
    source_value: ixy -0.0006236 kg m^2
    image_value: ixy 0.0006236 kg m^2
    relative: 0.0509107383846177
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: inertia residual 0.0509 > tol 0.02
  residuals:
    com: 0.0162
    inertia: 0.0509
    mass_matrix_js: 0.00796
    mass_matrix: 0.00796
    potential: 0.00112
    parameters: 0.655
  diagnosis:
  - source_link: gripperMover
    image_link: gripperMover
    quantity: CoM
    source_value: '[0.01321, -0.004767, 0.003805] m'
    image_value: '[0.01321, 0.004767, 0.003805] m'
    relative: 0.6554075686284401
  - source_link: link04
    image_link: link04
    quantity: CoM
    source_value: '[0.04367, -0.003647, -0.001702] m'
    image_value: '[0.04367, 0.003647, -0.001702] m'
    relative: 0.16634987222762665
  - source_link: link03
    image_link: link03
    quantity: CoM
    source_value: '[0.1061, 0.005418, 0.03476] m'
    image_value: '[0.1061, -0.005418, 0.03476] m'
    relative: 0.09694837396052411
  - source_link: link02
    image_link: link02
    quantity: rotational inertia
    source_value: ixy -0.0006236 kg m^2
    image_value: ixy 0.0006236 kg m^2
    relative: 0.050910738384617585
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of joint2 through [0.0, 0.0, -0.1035] m; nearest joint of
    the same type is joint2, its line through [0.0, 0.0, 0.1035] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: z1.symmetry.npz, sha256: f8140a4f56ef953d42ec353f9b6948085c46304d94b85381ed68b2943b7c9057}
