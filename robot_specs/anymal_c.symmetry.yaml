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
  tol: 0.02
  samples: 128
  kinematic_only: false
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
    residuals:
      com: 0.000415
      inertia: 0.0102
      mass_matrix_js: 0.000769
      mass_matrix: 0.000355
      potential: 0.000287
      parameters: 1.33
    diagnosis:
    - source_link: hatch
      image_link: hatch
      quantity: rotational inertia
      source_value: ixy -0.001 kg m^2
      image_value: ixy 0.001 kg m^2
      relative: 1.3333333333333333
    - source_link: LH_KFE
      image_link: RH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389502348
    - source_link: RH_KFE
      image_link: LH_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389502348
    - source_link: LH_HFE
      image_link: RH_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.11231758389502346
    - source_link: RH_HFE
      image_link: LH_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.11231758389502344
    - source_link: LF_KFE
      image_link: RF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389501692
    - source_link: RF_HFE
      image_link: LF_HFE
      quantity: rotational inertia
      source_value: ixz -0.0001084 kg m^2
      image_value: ixz 0.0001084 kg m^2
      relative: 0.11231758389501692
    - source_link: RF_KFE
      image_link: LF_KFE
      quantity: rotational inertia
      source_value: iyz -9.909e-05 kg m^2
      image_value: iyz 9.909e-05 kg m^2
      relative: 0.11231758389501692
    - source_link: LF_HFE
      image_link: RF_HFE
      quantity: rotational inertia
      source_value: ixz 0.0001084 kg m^2
      image_value: ixz -0.0001084 kg m^2
      relative: 0.11231758389501689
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
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.17 > tol 0.02
  residuals:
    com: 0.0455
    inertia: 0.0649
    mass_matrix_js: 0.17
    mass_matrix: 0.0155
    potential: 0.0162
    parameters: 2.0
  diagnosis:
  - source_link: battery
    image_link: battery
    quantity: CoM
    source_value: '[-0.00067, -0.00023, 0.03362] m'
    image_value: '[-0.00067, -0.00023, -0.03362] m'
    relative: 1.9995561965601891
  - source_link: LH_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277460948
  - source_link: RH_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277459868
  - source_link: LF_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277387555
  - source_link: RF_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277387555
  - source_link: LH_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.13700922269986274
  - source_link: RH_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.13700922269986268
  - source_link: RF_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.13700922269985658
  - source_link: LF_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.1370092226998563
  - source_link: LF_KFE
    image_link: LF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501692
  - source_link: RF_KFE
    image_link: RF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501692
  - source_link: LH_KFE
    image_link: LH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501686
  - source_link: RH_KFE
    image_link: RH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389501684
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: inertia residual 0.0649 > tol 0.02
  residuals:
    com: 0.0402
    inertia: 0.0649
    mass_matrix_js: 1.36e-11
    mass_matrix: 0.0208
    potential: 0.0285
    parameters: 1.97
  diagnosis:
  - source_link: imu_link
    image_link: imu_link
    quantity: CoM
    source_value: '[-0.2488, -0.00835, 0.04628] m'
    image_value: '[0.2488, 0.00835, 0.04628] m'
    relative: 1.9663089890733743
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.17 > tol 0.02
  residuals:
    com: 0.0607
    inertia: 0.002
    mass_matrix_js: 0.17
    mass_matrix: 0.0288
    potential: 0.0341
    parameters: 9.69
  diagnosis:
  - source_link: docking_hatch_cover
    image_link: lidar
    quantity: mass
    source_value: 0.065 kg
    image_value: 0.695 kg
    relative: 9.69230769230769
  - source_link: RF_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562127745413
  - source_link: LF_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277452378
  - source_link: RH_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277395043
  - source_link: LH_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277394371
  - source_link: RF_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.13700922269985966
  - source_link: LH_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: ixz 6.318e-05 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.1370092226998596
  - source_link: LF_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.13700922269985952
  - source_link: RH_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: ixz -6.318e-05 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.1370092226998595
  - source_link: LH_KFE
    image_link: RF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389619219
  - source_link: LF_KFE
    image_link: RH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389618555
  - source_link: RH_KFE
    image_link: LF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.1123175838938482
  - source_link: RF_KFE
    image_link: LH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389384157
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.17 > tol 0.02
  residuals:
    com: 0.0607
    inertia: 0.0102
    mass_matrix_js: 0.17
    mass_matrix: 0.0288
    potential: 0.034
    parameters: 9.69
  diagnosis:
  - source_link: docking_hatch_cover
    image_link: lidar
    quantity: mass
    source_value: 0.065 kg
    image_value: 0.695 kg
    relative: 9.69230769230769
  - source_link: LF_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562127745413
  - source_link: RF_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277452378
  - source_link: RH_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277395043
  - source_link: LH_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277394371
  - source_link: LF_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316378732
  - source_link: LH_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316378727
  - source_link: RF_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305315943806
  - source_link: RH_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305315943805
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: inertia residual 0.0657 > tol 0.02
  residuals:
    com: 0.0402
    inertia: 0.0657
    mass_matrix_js: 0.000769
    mass_matrix: 0.0208
    potential: 0.0285
    parameters: 1.97
  diagnosis:
  - source_link: imu_link
    image_link: imu_link
    quantity: CoM
    source_value: '[-0.2488, 0.00835, 0.04628] m'
    image_value: '[0.2488, 0.00835, 0.04628] m'
    relative: 1.9652025505651785
  - source_link: LF_KFE
    image_link: LH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389619219
  - source_link: LH_KFE
    image_link: LF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389619219
  - source_link: LF_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: ixz 0.0001084 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.11231758389619217
  - source_link: LH_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: ixz -0.0001084 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.11231758389619217
  - source_link: RF_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: ixz -0.0001084 kg m^2
    image_value: ixz 0.0001084 kg m^2
    relative: 0.1123175838938482
  - source_link: RF_KFE
    image_link: RH_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389384819
  - source_link: RH_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: ixz 0.0001084 kg m^2
    image_value: ixz -0.0001084 kg m^2
    relative: 0.11231758389384819
  - source_link: RH_KFE
    image_link: RF_KFE
    quantity: rotational inertia
    source_value: iyz -9.909e-05 kg m^2
    image_value: iyz 9.909e-05 kg m^2
    relative: 0.11231758389384819
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.17 > tol 0.02
  residuals:
    com: 0.0456
    inertia: 0.0657
    mass_matrix_js: 0.17
    mass_matrix: 0.0155
    potential: 0.0163
    parameters: 2.0
  diagnosis:
  - source_link: battery
    image_link: battery
    quantity: CoM
    source_value: '[-0.00067, 0.00023, 0.03362] m'
    image_value: '[-0.00067, -0.00023, -0.03362] m'
    relative: 1.9996029871792476
  - source_link: RH_FOOT
    image_link: LH_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.683562127746162
  - source_link: LH_FOOT
    image_link: RH_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277459195
  - source_link: LF_FOOT
    image_link: RF_FOOT
    quantity: CoM
    source_value: '[0.1877, -0.09743, -0.1912] m'
    image_value: '[0.1877, 0.09743, -0.1912] m'
    relative: 0.6835621277387555
  - source_link: RF_FOOT
    image_link: LF_FOOT
    quantity: CoM
    source_value: '[0.1877, 0.09743, -0.1912] m'
    image_value: '[0.1877, -0.09743, -0.1912] m'
    relative: 0.6835621277387555
  - source_link: RH_HFE
    image_link: LH_HFE
    quantity: rotational inertia
    source_value: izz 0.001511 kg m^2
    image_value: izz 0.001664 kg m^2
    relative: 0.10253305316161877
  - source_link: LH_HFE
    image_link: RH_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316161876
  - source_link: RF_HFE
    image_link: LF_HFE
    quantity: rotational inertia
    source_value: izz 0.001511 kg m^2
    image_value: izz 0.001664 kg m^2
    relative: 0.10253305316160662
  - source_link: LF_HFE
    image_link: RF_HFE
    quantity: rotational inertia
    source_value: iyy 0.001308 kg m^2
    image_value: iyy 0.001155 kg m^2
    relative: 0.10253305316160656
artifacts:
  representations: {file: anymal_c.symmetry.npz, sha256: cc537f7b20a3b99bec0a284d742c1ddfcef801ea3ec098e9f8d9ad6c4ea89fbf}
