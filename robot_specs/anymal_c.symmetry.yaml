schema_version: 1
generator: morphoid 0.1.0
robot:
  name: anymal_c
  source: example-robot-data:anymal_c_simple_description/urdf/anymal.urdf
  sha256: c45196fd362d03ced73a38763d05bcf89da6347da1b38bc32bb8c2339f72da76
  base: floating
  length_scale: 0.6302198258761029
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
  warnings: ['link "depth_camera_front_camera": principal moments 8.67232e-06, 0.000668801, 0.00137355
      kg m^2 violate the triangle inequality I1 + I2 >= I3 (0.000677473 < 0.00137355), which every rigid
      body satisfies; the body is negligible (0.16043 kg is 0.31% of the robot''s 52.1 kg; errors start
      at 5%), so morphoid keeps it as written; recompute the inertia tensor', 'link "depth_camera_rear_camera":
      principal moments 8.67232e-06, 0.000668801, 0.00137355 kg m^2 violate the triangle inequality I1
      + I2 >= I3 (0.000677473 < 0.00137355), which every rigid body satisfies; the body is negligible
      (0.16043 kg is 0.31% of the robot''s 52.1 kg; errors start at 5%), so morphoid keeps it as written;
      recompute the inertia tensor', 'link "depth_camera_left_camera": principal moments 8.67232e-06,
      0.000668801, 0.00137355 kg m^2 violate the triangle inequality I1 + I2 >= I3 (0.000677473 < 0.00137355),
      which every rigid body satisfies; the body is negligible (0.16043 kg is 0.31% of the robot''s 52.1
      kg; errors start at 5%), so morphoid keeps it as written; recompute the inertia tensor', 'link "depth_camera_right_camera":
      principal moments 8.67232e-06, 0.000668801, 0.00137355 kg m^2 violate the triangle inequality I1
      + I2 >= I3 (0.000677473 < 0.00137355), which every rigid body satisfies; the body is negligible
      (0.16043 kg is 0.31% of the robot''s 52.1 kg; errors start at 5%), so morphoid keeps it as written;
      recompute the inertia tensor', 'link "hatch": principal moments -8.04932e-19, 7.53445e-20, 0.003
      kg m^2 violate the triangle inequality I1 + I2 >= I3 (-7.29587e-19 < 0.003), which every rigid body
      satisfies; the body is negligible (0.142 kg is 0.27% of the robot''s 52.1 kg; errors start at 5%),
      so morphoid keeps it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [LF_HAA, LH_HAA, RF_HAA, RH_HAA]
body_classes:
- links: [base]
  mass: 26.37317000000001
  principal_moments: [0.21451252716746355, 1.7852152715540828, 1.8358450827884174]
- links: [LF_HIP, LH_HIP, RF_HIP, RH_HIP]
  mass: 2.781
  principal_moments: [0.003290813421878169, 0.004918677075546263, 0.005857289071013482]
- links: [LF_THIGH, LH_THIGH, RF_THIGH, RH_THIGH]
  mass: 3.0709999999999997
  principal_moments: [0.004184654769969377, 0.029894289475626914, 0.030249983131844346]
- links: [LF_SHANK, LH_SHANK, RF_SHANK, RH_SHANK]
  mass: 0.5884199999999999
  principal_moments: [0.001119272616867996, 0.009238375559648989, 0.010163657162232595]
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
      mass_matrix_js: 1.74e-11
      momentum_linear: 9.03e-12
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
      relative: 1.8760317483855427
      scaled: 1.15261
      scale: L
      test: momentum_angular
      contribution: 1.0
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.2488, -0.00835, 0.04628] m'
      image_value: '[0.2488, 0.00835, 0.04628] m'
      relative: 1.9663089890733743
      scaled: 0.79001
      scale: L
    link_residuals:
      base: [0.735669, 1.9652, 0.133038, 0.0880301, 0.634517, 0.638743, 0.0629164, 0.0, 0.666667, 0.666667,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 1.6544e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 2.481e-12, 1.0667e-12, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_THIGH: [0.0, 4.26832e-11, 9.76562e-12, 0.0, 0.0, 0.0, 0.0, 2.68196e-12, 0.0, 0.0, 2.22153e-12,
        9.76548e-12, 0.0, 9.76557e-12, 0.0, 0.0]
      LF_SHANK: [0.0, 1.94295e-11, 9.76533e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.34294e-12, 0.0, 0.0,
        9.76557e-12, 0.0, 0.0]
      LH_HIP: [0.0, 1.76957e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 2.48779e-12, 1.07201e-12, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 4.14017e-11, 9.82125e-12, 0.0, 0.0, 0.0, 0.0, 2.69049e-12, 0.0, 0.0, 2.34094e-12,
        9.82091e-12, 0.0, 9.82099e-12, 0.0, 0.0]
      LH_SHANK: [0.0, 1.88462e-11, 9.82081e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.54979e-12, 0.0, 0.0,
        9.82099e-12, 0.0, 0.0]
      RF_HIP: [0.0, 1.76957e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 2.48779e-12, 1.07201e-12, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 4.14017e-11, 9.82125e-12, 0.0, 0.0, 0.0, 0.0, 2.69049e-12, 0.0, 0.0, 2.34094e-12,
        9.82091e-12, 0.0, 9.82099e-12, 0.0, 0.0]
      RF_SHANK: [0.0, 1.88462e-11, 9.82081e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.54979e-12, 0.0, 0.0,
        9.82099e-12, 0.0, 0.0]
      RH_HIP: [0.0, 1.6544e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 2.481e-12, 1.0667e-12, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_THIGH: [0.0, 4.26832e-11, 9.76562e-12, 0.0, 0.0, 0.0, 0.0, 2.68196e-12, 0.0, 0.0, 2.22153e-12,
        9.76548e-12, 0.0, 9.76557e-12, 0.0, 0.0]
      RH_SHANK: [0.0, 1.94295e-11, 9.76533e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.34294e-12, 0.0, 0.0,
        9.76557e-12, 0.0, 0.0]
    branch_permutations:
      b1: [3, 2, 1, 0]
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
      relative: 1.8750075038550167
      scaled: 1.15198
      scale: L
      test: momentum_angular
      contribution: 0.981
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.2488, 0.00835, 0.04628] m'
      image_value: '[0.2488, 0.00835, 0.04628] m'
      relative: 1.9652025505651785
      scaled: 0.789566
      scale: L
    - source_link: LF_KFE
      image_link: LH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389619219
      scaled: 0.11991
      scale: its largest entry
    - source_link: LH_KFE
      image_link: LF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389619219
      scaled: 0.11991
      scale: its largest entry
    - source_link: LF_HFE
      image_link: LH_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.11231758389619217
      scaled: 0.11991
      scale: its largest entry
    - source_link: LH_HFE
      image_link: LF_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.11231758389619217
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_HFE
      image_link: RH_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.1123175838938482
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_KFE
      image_link: RH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389384819
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_HFE
      image_link: RF_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.11231758389384819
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_KFE
      image_link: RF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389384819
      scaled: 0.11991
      scale: its largest entry
    link_residuals:
      base: [0.735669, 1.9652, 0.00877236, 0.0880301, 0.634517, 0.638743, 0.0629164, 0.666667, 0.666667,
        0.185107, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_THIGH: [0.0, 4.14017e-11, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 2.34094e-12,
        9.82091e-12, 0.0, 9.82099e-12, 0.0, 0.0]
      LF_SHANK: [0.0, 1.88462e-11, 9.82081e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.54979e-12, 0.0, 0.0,
        9.82099e-12, 0.0, 0.0]
      LH_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LH_THIGH: [0.0, 4.14017e-11, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 2.34094e-12,
        9.82091e-12, 0.0, 9.82099e-12, 0.0, 0.0]
      LH_SHANK: [0.0, 1.88462e-11, 9.82081e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.54979e-12, 0.0, 0.0,
        9.82099e-12, 0.0, 0.0]
      RF_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_THIGH: [0.0, 4.26832e-11, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 2.22153e-12,
        9.76548e-12, 0.0, 9.76557e-12, 0.0, 0.0]
      RF_SHANK: [0.0, 1.94295e-11, 9.76533e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.34294e-12, 0.0, 0.0,
        9.76557e-12, 0.0, 0.0]
      RH_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RH_THIGH: [0.0, 4.26832e-11, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 2.22153e-12,
        9.76548e-12, 0.0, 9.76557e-12, 0.0, 0.0]
      RH_SHANK: [0.0, 1.94295e-11, 9.76533e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.34294e-12, 0.0, 0.0,
        9.76557e-12, 0.0, 0.0]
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
      relative: 0.020865266583120625
      scaled: 0.0294632
      scale: its largest entry
      test: composite_inertia
      contribution: 0.949
    - source_link: hatch
      image_link: hatch
      quantity: rotational inertia
      source_value: ixy -0.001 kg m^2
      image_value: ixy 0.001 kg m^2
      relative: 1.3333333333333333
      scaled: 1.5566
      scale: its largest entry
    - source_link: LH_KFE
      image_link: RH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389502348
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_KFE
      image_link: LH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389502348
      scaled: 0.11991
      scale: its largest entry
    - source_link: LH_HFE
      image_link: RH_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.11231758389502346
      scaled: 0.11991
      scale: its largest entry
    - source_link: RH_HFE
      image_link: LH_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.11231758389502344
      scaled: 0.11991
      scale: its largest entry
    - source_link: LF_KFE
      image_link: RF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389501692
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_HFE
      image_link: LF_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.11231758389501692
      scaled: 0.11991
      scale: its largest entry
    - source_link: RF_KFE
      image_link: LF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389501692
      scaled: 0.11991
      scale: its largest entry
    - source_link: LF_HFE
      image_link: RF_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.11231758389501689
      scaled: 0.11991
      scale: its largest entry
    link_residuals:
      base: [0.0, 0.0427413, 0.133038, 0.000270681, 3.21823e-12, 0.0625606, 0.0625606, 0.666667, 0.185107,
        0.666667, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 1.19269e-12, 0.0,
        0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 1.28147e-12, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.00038838, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.000388531, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0075381, 0.079062, 0.0, 0.0, 1.19269e-12,
        0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 1.28147e-12, 0.00045272, 0.0, 0.0, 0.0, 0.0, 0.0330028, 0.0, 0.0722387, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      RH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [2, 3, 0, 1]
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
  elements: [e, r180_z, s_yz, s_xz]
  keeps_gravity: true
  broken_by: lidar CoM (r180_z)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23, LH_HAA by 0.23, RF_HAA by 0.23
    (+1 more); --ignore-limits keeps it'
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
    relative: 0.6835621277387555
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.128
  - source_link: LH_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277460948
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.111
  - source_link: RF_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277387555
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.0959
  - source_link: RH_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277459868
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.0951
  - source_link: battery
    image_link: battery
    quantity: CoM
    source_value: '[-0.00067, -0.00023, 0.03362] m'
    image_value: '[-0.00067, -0.00023, -0.03362] m'
    relative: 1.9995561965601891
    scaled: 0.106693
    scale: L
  - source_link: LH_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.13700922269986274
    scaled: 0.146271
    scale: its largest entry
  - source_link: RH_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.13700922269986268
    scaled: 0.146271
    scale: its largest entry
  - source_link: RF_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.13700922269985658
    scaled: 0.146271
    scale: its largest entry
  - source_link: LF_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.1370092226998563
    scaled: 0.146271
    scale: its largest entry
  - source_link: LF_KFE
    image_link: LF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501692
    scaled: 0.11991
    scale: its largest entry
  - source_link: RF_KFE
    image_link: RF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501692
    scaled: 0.11991
    scale: its largest entry
  - source_link: LH_KFE
    image_link: LH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501686
    scaled: 0.11991
    scale: its largest entry
  - source_link: RH_KFE
    image_link: RH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501684
    scaled: 0.11991
    scale: its largest entry
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23, LH_HAA by 0.23, RF_HAA by 0.23
    (+1 more); --ignore-limits keeps it'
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
    relative: 0.6835621277394371
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.241
  - source_link: LF_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277452378
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.231
  - source_link: docking_hatch_cover
    image_link: lidar
    quantity: mass
    source_value: 0.065 kg
    image_value: 0.695 kg
    relative: 9.69230769230769
    scaled: 9.69231
    scale: its mass
  - source_link: RF_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562127745413
    scaled: 0.309194
    scale: L
  - source_link: RH_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277395043
    scaled: 0.309194
    scale: L
  - source_link: RF_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.13700922269985966
    scaled: 0.146271
    scale: its largest entry
  - source_link: LH_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.1370092226998596
    scaled: 0.146271
    scale: its largest entry
  - source_link: LF_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.13700922269985952
    scaled: 0.146271
    scale: its largest entry
  - source_link: RH_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.1370092226998595
    scaled: 0.146271
    scale: its largest entry
  - source_link: LH_KFE
    image_link: RF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389619219
    scaled: 0.11991
    scale: its largest entry
  - source_link: LF_KFE
    image_link: RH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389618555
    scaled: 0.11991
    scale: its largest entry
  - source_link: RH_KFE
    image_link: LF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.1123175838938482
    scaled: 0.11991
    scale: its largest entry
  - source_link: RF_KFE
    image_link: LH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389384157
    scaled: 0.11991
    scale: its largest entry
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23, LH_HAA by 0.23, RF_HAA by 0.23
    (+1 more); --ignore-limits keeps it'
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
    relative: 0.683562127745413
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.258
  - source_link: RF_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277452378
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.208
  - source_link: docking_hatch_cover
    image_link: lidar
    quantity: mass
    source_value: 0.065 kg
    image_value: 0.695 kg
    relative: 9.69230769230769
    scaled: 9.69231
    scale: its mass
  - source_link: RH_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277395043
    scaled: 0.309194
    scale: L
  - source_link: LH_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277394371
    scaled: 0.309194
    scale: L
  - source_link: LF_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316378732
    scaled: 0.109464
    scale: its largest entry
  - source_link: LH_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316378727
    scaled: 0.109464
    scale: its largest entry
  - source_link: RF_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305315943806
    scaled: 0.109464
    scale: its largest entry
  - source_link: RH_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305315943805
    scaled: 0.109464
    scale: its largest entry
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23, LH_HAA by 0.23, RF_HAA by 0.23
    (+1 more); --ignore-limits keeps it'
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
    relative: 0.6835621277387555
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.218
  - source_link: LH_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277459195
    scaled: 0.309194
    scale: L
    test: mass_matrix_js
    contribution: 0.187
  - source_link: battery
    image_link: battery
    quantity: CoM
    source_value: '[-0.00067, 0.00023, 0.03362] m'
    image_value: '[-0.00067, -0.00023, -0.03362] m'
    relative: 1.9996029871792476
    scaled: 0.106695
    scale: L
  - source_link: RH_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562127746162
    scaled: 0.309194
    scale: L
  - source_link: RF_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277387555
    scaled: 0.309194
    scale: L
  - source_link: RH_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: izz 0.001511 kg m^2
    image_value: izz 0.001664 kg m^2
    relative: 0.10253305316161877
    scaled: 0.109464
    scale: its largest entry
  - source_link: LH_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316161876
    scaled: 0.109464
    scale: its largest entry
  - source_link: RF_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: izz 0.001511 kg m^2
    image_value: izz 0.001664 kg m^2
    relative: 0.10253305316160662
    scaled: 0.109464
    scale: its largest entry
  - source_link: LF_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316160656
    scaled: 0.109464
    scale: its largest entry
artifacts:
  representations: {file: anymal_c.symmetry.npz, sha256: 9d683e22918e045570968a942b8ee9e72727c06b20f8dcd6304dc6915167be6f}
