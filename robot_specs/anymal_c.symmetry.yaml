schema_version: 1
generator: morphoid 0.1.0
document_sha256: 243a50d60620966047d91dd9b8a1f00dfd0070ae8337b6d319e7a86af3983f1c
robot:
  name: anymal_c
  source: example-robot-data:anymal_c_simple_description/urdf/anymal.urdf
  sha256: c45196fd362d03ced73a38763d05bcf89da6347da1b38bc32bb8c2339f72da76
  base: floating
  length_scale: 0.630219825876
  mass: 52.13485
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
  warnings: ['4 links (depth_camera_front_camera, depth_camera_rear_camera, depth_camera_left_camera,
      depth_camera_right_camera): principal moments 8.67232e-06, 0.000668801, 0.00137355 kg m^2 violate
      the triangle inequality I1 + I2 >= I3 (0.000677473 < 0.00137355), which every rigid body satisfies;
      the body is negligible (0.16043 kg is 0.31% of the robot''s 52.1 kg; errors start at 5%), so morphoid
      keeps it as written; recompute the inertia tensor', 'link "hatch": principal moments 0, 0, 0.003
      kg m^2 (an inertia about one axis only) violate the triangle inequality I1 + I2 >= I3 (0 < 0.003),
      which every rigid body satisfies; the body is negligible (0.142 kg is 0.27% of the robot''s 52.1
      kg; errors start at 5%), so morphoid keeps it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [LF_HAA, LH_HAA, RF_HAA, RH_HAA]
body_classes:
- links: [base]
  mass: 26.37317
  principal_moments: [0.214513, 1.78522, 1.83585]
- links: [LF_HIP, LH_HIP, RF_HIP, RH_HIP]
  mass: 2.781
  principal_moments: [0.00329081, 0.00491868, 0.00585729]
- links: [LF_THIGH, LH_THIGH, RF_THIGH, RH_THIGH]
  mass: 3.071
  principal_moments: [0.00418465, 0.0298943, 0.03025]
- links: [LF_SHANK, LH_SHANK, RF_SHANK, RH_SHANK]
  mass: 0.58842
  principal_moments: [0.00111927, 0.00923838, 0.0101637]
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
      mass_matrix_js: 0.000875
      momentum_linear: 0.000369
      momentum_angular: 0.0571
      composite_inertia: 0.0345
      gravity_torque: 0.0286
      com: 0.0286
      parameters: 1.97
    diagnosis:
    - source_link: lidar
      image_link: lidar
      quantity: CoM
      source_value: '[0.363, 0.012, 0.1342] m'
      image_value: '[-0.363, 0.012, 0.1342] m'
      relative: 1.87501
      scaled: 1.15198
      scale: L
      test: momentum_angular
      contribution: 0.981
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.2488, 0.00835, 0.04628] m'
      image_value: '[0.2488, 0.00835, 0.04628] m'
      relative: 1.9652
      scaled: 0.789566
      scale: L
    - source_link: LF_HFE
      image_link: LH_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: LF_KFE
      image_link: LH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: LH_HFE
      image_link: LF_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: LH_KFE
      image_link: LF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_HFE
      image_link: RH_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_KFE
      image_link: RH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_HFE
      image_link: RF_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_KFE
      image_link: RF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    link_residuals:
      base: [0.735669, 1.9652, 0.00877236, 0.0880301, 0.634517, 0.638743, 0.0629164, 0.666667, 0.666667,
        0.185107, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      mass_matrix_js: 0.000875
      momentum_linear: 0.000369
      momentum_angular: 0.00117
      composite_inertia: 0.00386
      gravity_torque: 0.000297
      com: 0.000298
      parameters: 1.33
    diagnosis:
    - source_link: base_inertia
      image_link: base_inertia
      quantity: rotational inertia
      source_value: ixy -0.00388 kg m^2
      image_value: ixy 0.00388 kg m^2
      relative: 0.0208653
      scaled: 0.0294632
      scale: its largest entry
      test: composite_inertia
      contribution: 0.949
    - source_link: hatch
      image_link: hatch
      quantity: rotational inertia
      source_value: ixy -0.001 kg m^2
      image_value: ixy 0.001 kg m^2
      relative: 1.33333
      scaled: 1.5566
      scale: its largest entry
    - source_link: LF_HFE
      image_link: RF_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: LF_KFE
      image_link: RF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: LH_HFE
      image_link: RH_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: LH_KFE
      image_link: RH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_HFE
      image_link: LF_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_KFE
      image_link: LF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_HFE
      image_link: LH_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_KFE
      image_link: LH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.112318
      scaled: 0.11991
      scale: its largest entry
    link_residuals:
      base: [0.0, 0.0427413, 0.133038, 0.000270681, 0.0, 0.0625606, 0.0625606, 0.666667, 0.185107, 0.666667,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      mass_matrix_js: 0.0
      momentum_linear: 0.0
      momentum_angular: 0.0571
      composite_inertia: 0.0339
      gravity_torque: 0.0286
      com: 0.0286
      parameters: 1.97
    diagnosis:
    - source_link: lidar
      image_link: lidar
      quantity: CoM
      source_value: '[0.363, -0.012, 0.1342] m'
      image_value: '[-0.363, 0.012, 0.1342] m'
      relative: 1.87603
      scaled: 1.15261
      scale: L
      test: momentum_angular
      contribution: 1.0
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.2488, -0.00835, 0.04628] m'
      image_value: '[0.2488, 0.00835, 0.04628] m'
      relative: 1.96631
      scaled: 0.79001
      scale: L
    link_residuals:
      base: [0.735669, 1.9652, 0.133038, 0.0880301, 0.634517, 0.638743, 0.0629164, 0.0, 0.666667, 0.666667,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      b1: [3, 2, 1, 0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.00386
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: base_inertia rotational inertia (s_xz)
- tol: 0.0571
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, s_yz, s_xz, r180_z]
  keeps_gravity: true
  broken_by: lidar CoM (r180_z)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.325
    momentum_linear: 0.109
    momentum_angular: 0.139
    composite_inertia: 0.0462
    gravity_torque: 0.019
    com: 0.02
    parameters: 2.0
  diagnosis:
  - source_link: LF_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.128
  - source_link: LH_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.111
  - source_link: RF_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.0959
  - source_link: RH_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.0951
  - source_link: battery
    image_link: battery
    quantity: CoM
    source_value: '[-0.00067, -0.00023, 0.03362] m'
    image_value: '[-0.00067, -0.00023, -0.03362] m'
    relative: 1.99956
    scaled: 0.106693
    scale: L
  - source_link: LF_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: LH_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: RF_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: RH_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: LF_KFE
    image_link: LF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
  - source_link: LH_KFE
    image_link: LH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
  - source_link: RF_KFE
    image_link: RF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
  - source_link: RH_KFE
    image_link: RH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.325
    momentum_linear: 0.108
    momentum_angular: 0.141
    composite_inertia: 0.0416
    gravity_torque: 0.038
    com: 0.0394
    parameters: 9.69
  diagnosis:
  - source_link: LF_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.258
  - source_link: RF_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.208
  - source_link: docking_hatch_cover
    image_link: lidar
    quantity: mass
    source_value: 0.065 kg
    image_value: 0.695 kg
    relative: 9.69231
    scaled: 9.69231
    scale: its mass
  - source_link: LH_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
  - source_link: RH_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
  - source_link: LF_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
  - source_link: LH_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
  - source_link: RF_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
  - source_link: RH_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.325
    momentum_linear: 0.108
    momentum_angular: 0.139
    composite_inertia: 0.046
    gravity_torque: 0.019
    com: 0.02
    parameters: 2.0
  diagnosis:
  - source_link: LF_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.218
  - source_link: LH_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.187
  - source_link: battery
    image_link: battery
    quantity: CoM
    source_value: '[-0.00067, 0.00023, 0.03362] m'
    image_value: '[-0.00067, -0.00023, -0.03362] m'
    relative: 1.9996
    scaled: 0.106695
    scale: L
  - source_link: RF_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
  - source_link: RH_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
  - source_link: LF_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
  - source_link: LH_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
  - source_link: RF_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: izz 0.001511 kg m^2
    image_value: izz 0.001664 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
  - source_link: RH_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: izz 0.001511 kg m^2
    image_value: izz 0.001664 kg m^2
    relative: 0.102533
    scaled: 0.109464
    scale: its largest entry
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.325
    momentum_linear: 0.109
    momentum_angular: 0.141
    composite_inertia: 0.0414
    gravity_torque: 0.038
    com: 0.0394
    parameters: 9.69
  diagnosis:
  - source_link: LH_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.241
  - source_link: LF_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.231
  - source_link: docking_hatch_cover
    image_link: lidar
    quantity: mass
    source_value: 0.065 kg
    image_value: 0.695 kg
    relative: 9.69231
    scaled: 9.69231
    scale: its mass
  - source_link: RF_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
  - source_link: RH_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.683562
    scaled: 0.309194
    scale: L
  - source_link: LF_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: LH_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: RF_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: RH_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.137009
    scaled: 0.146271
    scale: its largest entry
  - source_link: LF_KFE
    image_link: RH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
  - source_link: LH_KFE
    image_link: RF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
  - source_link: RF_KFE
    image_link: LH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
  - source_link: RH_KFE
    image_link: LF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.112318
    scaled: 0.11991
    scale: its largest entry
artifacts:
  representations: {file: anymal_c.symmetry.npz, sha256: 0ae30b78bdab9346f632a89140abc30b17810bea9c45c481b37c3f6f3a6c4f06}
