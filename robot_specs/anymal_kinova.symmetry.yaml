schema_version: 1
generator: morphoid 0.1.0
document_sha256: 0d292b288778840abe8c6f1e2a0373bde585e496d620d1b6bd1a892f93f2c05f
robot:
  name: anymal_kinova
  source: example-robot-data:anymal_b_simple_description/robots/anymal-kinova.urdf
  sha256: 470cd048934c8789d786e1d44ce4d84a35c1a7ec886816fd0b81305d808feb56
  base: floating
  length_scale: 0.588368949178
  mass: 35.693337462
joints:
- {name: LF_HAA, type: revolute, nq: 1, nv: 1}
- {name: LF_HFE, type: revolute, nq: 1, nv: 1}
- {name: LF_KFE, type: revolute, nq: 1, nv: 1}
- {name: LH_HAA, type: revolute, nq: 1, nv: 1}
- {name: LH_HFE, type: revolute, nq: 1, nv: 1}
- {name: LH_KFE, type: revolute, nq: 1, nv: 1}
- {name: RF_HAA, type: revolute, nq: 1, nv: 1}
- {name: RF_HFE, type: revolute, nq: 1, nv: 1}
- {name: RF_KFE, type: revolute, nq: 1, nv: 1}
- {name: RH_HAA, type: revolute, nq: 1, nv: 1}
- {name: RH_HFE, type: revolute, nq: 1, nv: 1}
- {name: RH_KFE, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_1, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_2, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_3, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_4, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_5, type: revolute, nq: 1, nv: 1}
- {name: j2s6s200_joint_6, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['link "base": principal moments 0, 0, 3e-06 kg m^2 (an inertia about one axis only) violate
      the triangle inequality I1 + I2 >= I3 (0 < 3e-06), which every rigid body satisfies; the body is
      negligible (1e-06 kg is under 0.01% of the robot''s 35.7 kg; errors start at 5%), so morphoid keeps
      it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [LF_HAA, LH_HAA, RF_HAA, RH_HAA]
- label: b2
  dof: 6
  instances: [j2s6s200_joint_1]
body_classes:
- links: [base]
  mass: 17.690448758
  principal_moments: [0.226606, 0.701186, 0.725188]
- links: [LF_HIP, LH_HIP, RF_HIP, RH_HIP]
  mass: 1.42462064
  principal_moments: [0.00197758, 0.00230249, 0.00243341]
- links: [LF_THIGH, LH_THIGH, RF_THIGH, RH_THIGH]
  mass: 1.634976467
  principal_moments: [0.00228302, 0.0120427, 0.0122697]
- links: [LF_SHANK, LH_SHANK, RF_SHANK, RH_SHANK]
  mass: 0.348375069
  principal_moments: [0.000675026, 0.00723783, 0.00777339]
- links: [j2s6s200_link_1]
  mass: 0.7477
  principal_moments: [0.00059816, 0.00152032, 0.00152032]
- links: [j2s6s200_link_2]
  mass: 0.99
  principal_moments: [0.000792, 0.0105022, 0.0105022]
- links: [j2s6s200_link_3]
  mass: 0.6763
  principal_moments: [0.000304335, 0.00142022, 0.00142022]
- links: [j2s6s200_link_4, j2s6s200_link_5]
  mass: 0.463
  principal_moments: [9.26e-05, 0.000432132, 0.000432132]
- links: [j2s6s200_link_6]
  mass: 1.031
  principal_moments: [0.000611914, 0.000775813, 0.00080378]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      LF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 12, 13, 14, 15, 16, 17]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1, -1, -1, -1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 6.283185307179586, 6.283185307179586,
        0.0, 6.283185307179586, 3.141592653589793]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 2.27e-09
      momentum_linear: 0.0
      momentum_angular: 0.00357
      composite_inertia: 0.00255
      gravity_torque: 0.00196
      com: 0.00196
      parameters: 0.632
    diagnosis:
    - source_link: base_inertia
      image_link: base_inertia
      quantity: CoM
      source_value: '[-0.001961, 0.001413, 0.05021] m'
      image_value: '[-0.001961, -0.001413, 0.05021] m'
      relative: 0.0562304
      scaled: 0.00480385
      scale: L
      test: momentum_angular
      contribution: 1.0
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[0.038, -0.06245, 0.1837] m'
      image_value: '[0.038, 0.06245, 0.1837] m'
      relative: 0.63173
      scaled: 0.212282
      scale: L
    link_residuals:
      base: [0.0, 0.0, 0.63173, 0.0, 0.0, 0.0, 0.0, 0.00288974, 0.0, 0.00300294, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      LF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.55251e-08, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.55251e-08, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.55251e-08, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_SHANK: [0.0, 0.0, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.55251e-08, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      j2s6s200_link_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      j2s6s200_link_6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.00357
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: base_inertia CoM (s_xz)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [0.3142, 0.0, -0.335] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [0.3142, 0.0, 0.335] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of j2s6s200_joint_2 through [0.3142, -0.0, -0.335] m; nearest
    joint of the same type is j2s6s200_joint_2, its line through [0.3142, 0.0, 0.335] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: anymal_kinova.symmetry.npz, sha256: c73fcddafd8f02c9e962795341643049309a4537048d6d9605f3f0be8e27e488}
