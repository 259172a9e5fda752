schema_version: 1
generator: morphoid 0.1.0
document_sha256: c091d986b60c2b864ba6522f13b394028b1ee92a14915dc0e56df9419723aff6
robot:
  name: anymal
  source: example-robot-data:anymal_b_simple_description/robots/anymal.urdf
  sha256: 9f85de351af569eec3af82477535e0e4a483c9e03edd8095e342292f315316e2
  base: floating
  length_scale: 0.588368949178
  mass: 30.475397462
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
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['link "base": principal moments 0, 0, 3e-06 kg m^2 (an inertia about one axis only) violate
      the triangle inequality I1 + I2 >= I3 (0 < 3e-06), which every rigid body satisfies; the body is
      negligible (1e-06 kg is under 0.01% of the robot''s 30.5 kg; errors start at 5%), so morphoid keeps
      it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [LF_HAA, LH_HAA, RF_HAA, RH_HAA]
body_classes:
- links: [base]
  mass: 16.843508758
  principal_moments: [0.218479, 0.624257, 0.640634]
- links: [LF_HIP, LH_HIP, RF_HIP, RH_HIP]
  mass: 1.42462064
  principal_moments: [0.00197758, 0.00230249, 0.00243341]
- links: [LF_THIGH, LH_THIGH, RF_THIGH, RH_THIGH]
  mass: 1.634976467
  principal_moments: [0.00228302, 0.0120427, 0.0122697]
- links: [LF_SHANK, LH_SHANK, RF_SHANK, RH_SHANK]
  mass: 0.348375069
  principal_moments: [0.000675026, 0.00723783, 0.00777339]
group:
  label: C2xC2
  order: 4
  point_group: C2v
  generators: [s_yz, s_xz]
  cayley: [[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]]
  elements:
  - name: e
    description: identity
    R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [3, 4, 5, 0, 1, 2, 9, 10, 11, 6, 7, 8]
      sign: [1, -1, -1, 1, -1, -1, 1, -1, -1, 1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 2.97e-09
      momentum_linear: 0.0
      momentum_angular: 0.00784
      composite_inertia: 0.00359
      gravity_torque: 0.00346
      com: 0.00346
      parameters: 0.384
    diagnosis:
    - source_link: base_inertia
      image_link: base_inertia
      quantity: CoM
      source_value: '[0.001961, -0.001413, 0.05021] m'
      image_value: '[-0.001961, -0.001413, 0.05021] m'
      relative: 0.0780085
      scaled: 0.00666438
      scale: L
      test: momentum_angular
      contribution: 1.0
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.038, 0.06245, 0.1837] m'
      image_value: '[0.038, 0.06245, 0.1837] m'
      relative: 0.384399
      scaled: 0.129171
      scale: L
    link_residuals:
      base: [0.0, 0.384399, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00288974, 0.00496292, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_SHANK: [0.0, 5.88541e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 5.88541e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 5.88541e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_SHANK: [0.0, 5.88541e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 2.84e-09
      momentum_linear: 0.0
      momentum_angular: 0.00501
      composite_inertia: 0.00271
      gravity_torque: 0.0023
      com: 0.0023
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
    branch_permutations:
      b1: [2, 3, 0, 1]
  - name: r180_z
    description: rotation by 180 deg about z
    R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [9, 10, 11, 6, 7, 8, 3, 4, 5, 0, 1, 2]
      sign: [-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 3.81e-09
      momentum_linear: 1.15e-09
      momentum_angular: 0.00918
      composite_inertia: 0.00414
      gravity_torque: 0.00415
      com: 0.00415
      parameters: 0.739
    diagnosis:
    - source_link: base_inertia
      image_link: base_inertia
      quantity: CoM
      source_value: '[0.001961, 0.001413, 0.05021] m'
      image_value: '[-0.001961, -0.001413, 0.05021] m'
      relative: 0.0961623
      scaled: 0.00821529
      scale: L
      test: momentum_angular
      contribution: 1.0
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.038, -0.06245, 0.1837] m'
      image_value: '[0.038, 0.06245, 0.1837] m'
      relative: 0.73949
      scaled: 0.248493
      scale: L
    link_residuals:
      base: [0.0, 0.384399, 0.63173, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00496292, 0.00300294, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_SHANK: [0.0, 5.88541e-09, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 1.55251e-08, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 5.88541e-09, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 1.55251e-08, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 5.88541e-09, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 1.55251e-08, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_SHANK: [0.0, 5.88541e-09, 1.00038e-08, 0.0, 0.0, 0.0, 0.0, 0.0, 9.18441e-09, 1.55251e-08, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.00501
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: base_inertia CoM (s_xz)
- tol: 0.00918
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, s_yz, s_xz, r180_z]
  keeps_gravity: true
  broken_by: base_inertia CoM (r180_z)
- tol: 0.376
  label: C2xC2xC2
  order: 8
  point_group: D2h
  elements: [e, s_xy, r180_y, s_yz, r180_x, s_xz, r180_z, i]
  keeps_gravity: false
  broken_by: base_inertia CoM (s_xy)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.376 > tol 0.07
  residuals:
    mass_matrix_js: 0.285
    momentum_linear: 0.152
    momentum_angular: 0.376
    composite_inertia: 0.0951
    gravity_torque: 0.0994
    com: 0.102
    parameters: 2.0
  diagnosis:
  - source_link: base_inertia
    image_link: base_inertia
    quantity: CoM
    source_value: '[-0.001961, -0.001413, -0.05021] m'
    image_value: '[-0.001961, -0.001413, 0.05021] m'
    relative: 1.99769
    scaled: 0.170665
    scale: L
    test: momentum_angular
    contribution: 0.432
  - source_link: LH_ADAPTER
    image_link: LH_ADAPTER
    quantity: CoM
    source_value: '[0.1, 0.13, -0.2443] m'
    image_value: '[-0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.207
  - source_link: RH_ADAPTER
    image_link: RH_ADAPTER
    quantity: CoM
    source_value: '[0.1, -0.13, -0.2443] m'
    image_value: '[-0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.0879
  - source_link: RF_ADAPTER
    image_link: RF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, -0.13, -0.2443] m'
    image_value: '[0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.0736
  - source_link: LF_ADAPTER
    image_link: LF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, 0.13, -0.2443] m'
    image_value: '[0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.375 > tol 0.07
  residuals:
    mass_matrix_js: 0.285
    momentum_linear: 0.152
    momentum_angular: 0.375
    composite_inertia: 0.0951
    gravity_torque: 0.0997
    com: 0.102
    parameters: 2.0
  diagnosis:
  - source_link: base_inertia
    image_link: base_inertia
    quantity: CoM
    source_value: '[0.001961, -0.001413, -0.05021] m'
    image_value: '[-0.001961, -0.001413, 0.05021] m'
    relative: 1.99921
    scaled: 0.170796
    scale: L
    test: momentum_angular
    contribution: 0.43
  - source_link: LF_ADAPTER
    image_link: LH_ADAPTER
    quantity: CoM
    source_value: '[0.1, 0.13, -0.2443] m'
    image_value: '[-0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.235
  - source_link: RF_ADAPTER
    image_link: RH_ADAPTER
    quantity: CoM
    source_value: '[0.1, -0.13, -0.2443] m'
    image_value: '[-0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.151
  - source_link: LH_ADAPTER
    image_link: LF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, 0.13, -0.2443] m'
    image_value: '[0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
  - source_link: RH_ADAPTER
    image_link: RF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, -0.13, -0.2443] m'
    image_value: '[0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.374 > tol 0.07
  residuals:
    mass_matrix_js: 0.285
    momentum_linear: 0.152
    momentum_angular: 0.374
    composite_inertia: 0.095
    gravity_torque: 0.0999
    com: 0.102
    parameters: 2.0
  diagnosis:
  - source_link: base_inertia
    image_link: base_inertia
    quantity: CoM
    source_value: '[-0.001961, 0.001413, -0.05021] m'
    image_value: '[-0.001961, -0.001413, 0.05021] m'
    relative: 1.99848
    scaled: 0.170733
    scale: L
    test: momentum_angular
    contribution: 0.429
  - source_link: LH_ADAPTER
    image_link: RH_ADAPTER
    quantity: CoM
    source_value: '[0.1, -0.13, -0.2443] m'
    image_value: '[-0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.287
  - source_link: LF_ADAPTER
    image_link: RF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, -0.13, -0.2443] m'
    image_value: '[0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.0877
  - source_link: LH_THIGH
    image_link: RH_THIGH
    quantity: CoM
    source_value: '[-0.003898, -0.09523, -0.2146] m'
    image_value: '[0.003898, -0.09523, -0.2146] m'
    relative: 0.033203
    scaled: 0.0132501
    scale: L
    test: momentum_angular
    contribution: 0.0599
  - source_link: RF_ADAPTER
    image_link: LF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, 0.13, -0.2443] m'
    image_value: '[0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
  - source_link: RH_ADAPTER
    image_link: LH_ADAPTER
    quantity: CoM
    source_value: '[0.1, 0.13, -0.2443] m'
    image_value: '[-0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: momentum_angular residual 0.374 > tol 0.07
  residuals:
    mass_matrix_js: 0.285
    momentum_linear: 0.152
    momentum_angular: 0.374
    composite_inertia: 0.095
    gravity_torque: 0.1
    com: 0.102
    parameters: 2.0
  diagnosis:
  - source_link: base_inertia
    image_link: base_inertia
    quantity: CoM
    source_value: '[0.001961, 0.001413, -0.05021] m'
    image_value: '[-0.001961, -0.001413, 0.05021] m'
    relative: 2.0
    scaled: 0.170863
    scale: L
    test: momentum_angular
    contribution: 0.428
  - source_link: LH_ADAPTER
    image_link: RF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, -0.13, -0.2443] m'
    image_value: '[0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.279
  - source_link: LF_ADAPTER
    image_link: RH_ADAPTER
    quantity: CoM
    source_value: '[0.1, -0.13, -0.2443] m'
    image_value: '[-0.1, -0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
    test: momentum_angular
    contribution: 0.084
  - source_link: RF_ADAPTER
    image_link: LH_ADAPTER
    quantity: CoM
    source_value: '[0.1, 0.13, -0.2443] m'
    image_value: '[-0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
  - source_link: RH_ADAPTER
    image_link: LF_ADAPTER
    quantity: CoM
    source_value: '[-0.1, 0.13, -0.2443] m'
    image_value: '[0.1, 0.13, -0.2443] m'
    relative: 0.679609
    scaled: 0.339923
    scale: L
artifacts:
  representations: {file: anymal.symmetry.npz, sha256: 0ae30b78bdab9346f632a89140abc30b17810bea9c45c481b37c3f6f3a6c4f06}
