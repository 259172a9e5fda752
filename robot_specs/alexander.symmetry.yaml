schema_version: 1
generator: morphoid 0.1.0
document_sha256: abe0119c3c7385d69fab0a8a06dd9581e820d1a03e6135366e484005bd290b64
robot:
  name: alexander
  source: example-robot-data:alexander_description/urdf/alexander_v1.lowerBodyOnly.urdf
  sha256: c4091adcece19c0772f575a5582ca5c4e1f6f78e4b9b90757063d74a7be2afe6
  base: floating
  length_scale: 0.942438177532
  mass: 49.0806974297
joints:
- {name: LEFT_HIP_X, type: revolute, nq: 1, nv: 1}
- {name: LEFT_HIP_Z, type: revolute, nq: 1, nv: 1}
- {name: LEFT_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: LEFT_KNEE_Y, type: revolute, nq: 1, nv: 1}
- {name: LEFT_ANKLE_Y, type: revolute, nq: 1, nv: 1}
- {name: LEFT_ANKLE_X, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_HIP_X, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_HIP_Z, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_KNEE_Y, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_ANKLE_Y, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_ANKLE_X, type: revolute, nq: 1, nv: 1}
- {name: SPINE_Z, type: revolute, nq: 1, nv: 1}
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
  instances: [LEFT_HIP_X, RIGHT_HIP_X]
- label: b2
  dof: 1
  instances: [SPINE_Z]
body_classes:
- links: [PELVIS_LINK]
  mass: 7.7
  principal_moments: [0.0277872, 0.041972, 0.0486439]
- links: [LEFT_HIP_X_LINK, RIGHT_HIP_X_LINK]
  mass: 1.933
  principal_moments: [0.00346328, 0.00438175, 0.00490891]
- links: [LEFT_HIP_Z_LINK, RIGHT_HIP_Z_LINK]
  mass: 0.777
  principal_moments: [0.0022791, 0.00334329, 0.00419114]
- links: [LEFT_THIGH, RIGHT_THIGH]
  mass: 8.2
  principal_moments: [0.0280336, 0.0993547, 0.10328]
- links: [LEFT_SHIN]
  mass: 7.4
  principal_moments: [0.020378, 0.119315, 0.123424]
- links: [LEFT_ANKLE_Y_LINK, RIGHT_ANKLE_Y_LINK]
  mass: 0.04972436486
  principal_moments: [7.03642e-06, 1.70786e-05, 1.82415e-05]
- links: [LEFT_FOOT, RIGHT_FOOT]
  mass: 1.264275635
  principal_moments: [0.0012479, 0.0037969, 0.00405047]
- links: [RIGHT_SHIN]
  mass: 7.4
  principal_moments: [0.020058, 0.11783, 0.121554]
- links: [TORSO_LINK]
  mass: 2.13269743
  principal_moments: [0.0160105, 0.034464, 0.0397395]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      PELVIS_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_HIP_X_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_HIP_Z_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_SHIN: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_ANKLE_Y_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_FOOT: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_HIP_X_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_HIP_Z_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_SHIN: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_ANKLE_Y_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RIGHT_FOOT: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      TORSO_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 12]
      sign: [-1, -1, 1, 1, 1, -1, -1, -1, 1, 1, 1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.00282
      momentum_linear: 0.000176
      momentum_angular: 0.00208
      composite_inertia: 0.000634
      gravity_torque: 4.17e-05
      com: 3.83e-05
      parameters: 0.0156
    diagnosis:
    - source_link: LEFT_SHIN
      image_link: RIGHT_SHIN
      quantity: rotational inertia
      source_value: iyy 0.1233 kg m^2
      image_value: iyy 0.1214 kg m^2
      relative: 0.0153521
      scaled: 0.0215266
      scale: its largest entry
      test: mass_matrix_js
      contribution: 0.375
    link_residuals:
      PELVIS_LINK: [0.0, 0.0, 0.00116903, 0.0, 0.0, 0.0, 0.0, 0.000266524, 0.0, 0.00104525, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      LEFT_HIP_X_LINK: [0.0, 6.91712e-05, 0.00130083, 2.67162e-05, 0.000139956, 0.00025264, 0.000246936,
        0.00265359, 9.59147e-05, 0.00084785, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_HIP_Z_LINK: [0.0, 3.19639e-05, 2.12097e-05, 5.07838e-06, 2.1778e-06, 2.52474e-05, 3.58216e-05,
        7.24467e-05, 1.8432e-05, 4.3472e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_THIGH: [0.0, 0.000499452, 0.00124597, 0.000505219, 0.00066182, 0.000410685, 0.000124046, 0.000858105,
        0.000357501, 0.000918389, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_SHIN: [0.0, 2.33179e-05, 0.000387651, 9.28303e-05, 0.00914144, 0.0109089, 0.00121172, 0.000200099,
        0.0031538, 0.00241629, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_ANKLE_Y_LINK: [0.0, 0.0, 1.12202e-05, 0.0, 0.0, 0.0, 0.0, 2.41797e-06, 0.0, 2.30228e-07, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      LEFT_FOOT: [0.0, 0.0, 7.50355e-05, 0.0, 0.0, 0.0, 0.0, 0.00366117, 0.0, 0.00238998, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RIGHT_HIP_X_LINK: [0.0, 6.92272e-05, 0.00130188, 2.67379e-05, 0.000139951, 0.000252631, 0.000246927,
        0.0026535, 9.59112e-05, 0.000847819, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_HIP_Z_LINK: [0.0, 3.19642e-05, 2.12099e-05, 5.07843e-06, 2.17787e-06, 2.52482e-05, 3.58227e-05,
        7.2449e-05, 1.84326e-05, 4.34734e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_THIGH: [0.0, 0.000499868, 0.00124701, 0.00050564, 0.00066136, 0.000410399, 0.00012396, 0.000857508,
        0.000357253, 0.000917751, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_SHIN: [0.0, 2.33174e-05, 0.000387642, 9.28281e-05, 0.00927003, 0.0110623, 0.00122877, 0.000202914,
        0.00319816, 0.00245028, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_ANKLE_Y_LINK: [0.0, 0.0, 1.12201e-05, 0.0, 0.0, 0.0, 0.0, 2.41797e-06, 0.0, 2.30228e-07, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      RIGHT_FOOT: [0.0, 0.0, 7.50355e-05, 0.0, 0.0, 0.0, 0.0, 0.00366117, 0.0, 0.00238998, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      TORSO_LINK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000177867, 0.0, 0.00267965, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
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
- tol: 0.00282
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: RIGHT_SHIN rotational inertia (s_xz)
rejected:
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of LEFT_HIP_Z through [0.102, -0.1595, -0.015] m; nearest
    joint of the same type is RIGHT_HIP_Z, its line through [-0.102, -0.1595, -0.015] m'
  residuals: {}
  diagnosis: []
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of LEFT_HIP_Z through [0.102, 0.1595, -0.015] m; nearest
    joint of the same type is LEFT_HIP_Z, its line through [-0.102, 0.1595, -0.015] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: alexander.symmetry.npz, sha256: 90deb5150244e511431c5886facbc0e8ebcecf258f08b068a8f83a2a7b1790e9}
