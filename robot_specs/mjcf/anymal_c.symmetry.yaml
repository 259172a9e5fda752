schema_version: 1
generator: morphoid 0.1.0
document_sha256: 46a5973f7c62ac1da683bbeb0822c625b579d2243a168047e98a4a9d4a1adbbb
robot:
  name: anymal_c
  source: mujoco_menagerie:anybotics_anymal_c/anymal_c.xml
  sha256: 5b7c72770d904ea0fa6fc0ca3a40d5d94dee13ecfc889381dfb0d0c5c82832d3
  base: floating
  length_scale: 0.630219940814
  mass: 44.96518
  format: mjcf
joints:
- {name: LF_HAA, type: revolute, nq: 1, nv: 1}
- {name: LF_HFE, type: revolute, nq: 1, nv: 1}
- {name: LF_KFE, type: revolute, nq: 1, nv: 1}
- {name: RF_HAA, type: revolute, nq: 1, nv: 1}
- {name: RF_HFE, type: revolute, nq: 1, nv: 1}
- {name: RF_KFE, type: revolute, nq: 1, nv: 1}
- {name: LH_HAA, type: revolute, nq: 1, nv: 1}
- {name: LH_HFE, type: revolute, nq: 1, nv: 1}
- {name: LH_KFE, type: revolute, nq: 1, nv: 1}
- {name: RH_HAA, type: revolute, nq: 1, nv: 1}
- {name: RH_HFE, type: revolute, nq: 1, nv: 1}
- {name: RH_KFE, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 3
  instances: [LF_HAA, RF_HAA, LH_HAA, RH_HAA]
body_classes:
- links: [base]
  mass: 19.2035
  principal_moments: [0.217374, 0.624031, 0.639559]
- links: [LF_HIP, RF_HIP, LH_HIP, RH_HIP]
  mass: 2.781
  principal_moments: [0.00329081, 0.00491868, 0.00585729]
- links: [LF_THIGH, RF_THIGH, LH_THIGH, RH_THIGH]
  mass: 3.071
  principal_moments: [0.00418465, 0.0298943, 0.03025]
- links: [LF_SHANK, RF_SHANK, LH_SHANK, RH_SHANK]
  mass: 0.58842
  principal_moments: [0.00111927, 0.00923838, 0.0101637]
group:
  label: C2xC2
  order: 4
  point_group: C2v
  generators: [s_xz, s_yz]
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
      RF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [3, 4, 5, 0, 1, 2, 9, 10, 11, 6, 7, 8]
      sign: [-1, 1, 1, -1, 1, 1, -1, 1, 1, -1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000861
      momentum_linear: 0.00037
      momentum_angular: 0.00105
      composite_inertia: 0.00022
      gravity_torque: 3.97e-05
      com: 3.65e-05
      parameters: 0.0369
    diagnosis:
    - source_link: LH_HIP
      image_link: RH_HIP
      quantity: rotational inertia
      source_value: ixz -0.0001091 kg m^2
      image_value: ixz 0.0001071 kg m^2
      relative: 0.0368877
      scaled: 0.0536306
      scale: its largest entry
      test: momentum_angular
      contribution: 0.185
    - source_link: LH_THIGH
      image_link: RH_THIGH
      quantity: rotational inertia
      source_value: iyz -0.0001148 kg m^2
      image_value: iyz 9.445e-05 kg m^2
      relative: 0.00752068
      scaled: 0.0107475
      scale: its largest entry
      test: momentum_angular
      contribution: 0.175
    - source_link: LF_HIP
      image_link: RF_HIP
      quantity: rotational inertia
      source_value: ixz 0.0001071 kg m^2
      image_value: ixz -0.0001091 kg m^2
      relative: 0.0368984
      scaled: 0.0536476
      scale: its largest entry
      test: momentum_angular
      contribution: 0.0962
    - source_link: LF_THIGH
      image_link: RF_THIGH
      quantity: rotational inertia
      source_value: iyz -9.445e-05 kg m^2
      image_value: iyz 0.0001148 kg m^2
      relative: 0.00752069
      scaled: 0.0107475
      scale: its largest entry
      test: momentum_angular
      contribution: 0.0862
    link_residuals:
      base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 0.000287687, 0.0, 0.0, 8.65047e-07, 0.000217984, 0.000218309, 0.00256953, 0.0259633,
        2.2933e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75007e-09, 7.23687e-08, 0.00207528, 3.07937e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.000287605, 0.0, 0.0, 8.64797e-07, 0.000217921, 0.000218246, 0.00256878, 0.0259558,
        2.29263e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75006e-09, 7.23685e-08, 0.00207527, 3.07936e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.000287605, 0.0, 0.0, 8.64797e-07, 0.000217921, 0.000218246, 0.00256878, 0.0259558,
        2.29263e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75006e-09, 7.23685e-08, 0.00207527, 3.07936e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.000287687, 0.0, 0.0, 8.65047e-07, 0.000217984, 0.000218309, 0.00256953, 0.0259633,
        2.2933e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75007e-09, 7.23687e-08, 0.00207528, 3.07937e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0, 3, 2]
  - name: s_yz
    description: reflection through the yz-plane
    R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5]
      sign: [1, -1, -1, 1, -1, -1, 1, -1, -1, 1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.000861
      momentum_linear: 0.00037
      momentum_angular: 0.0059
      composite_inertia: 0.00278
      gravity_torque: 0.0034
      com: 0.00342
      parameters: 0.0995
    diagnosis:
    - source_link: base
      image_link: base
      quantity: CoM
      source_value: '[-0.0025, 0, 0.05021] m'
      image_value: '[0.0025, 0, 0.05021] m'
      relative: 0.0994643
      scaled: 0.00793374
      scale: L
      test: momentum_angular
      contribution: 0.813
    link_residuals:
      base: [0.0, 0.0994643, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 0.000287687, 0.0, 0.0, 8.65047e-07, 0.000217984, 0.000218309, 0.00256953, 0.0259633,
        2.2933e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75008e-09, 7.23687e-08, 0.00207528, 3.07937e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.000287605, 0.0, 0.0, 8.64797e-07, 0.000217921, 0.000218246, 0.00256878, 0.0259558,
        2.29263e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75006e-09, 7.23685e-08, 0.00207527, 3.07936e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.000287605, 0.0, 0.0, 8.64797e-07, 0.000217921, 0.000218246, 0.00256878, 0.0259558,
        2.29263e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75007e-09, 7.23685e-08, 0.00207527, 3.07936e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_HIP: [0.0, 0.000287687, 0.0, 0.0, 8.65047e-07, 0.000217984, 0.000218309, 0.00256953, 0.0259633,
        2.2933e-07, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RH_THIGH: [0.0, 0.0, 0.000343019, 0.0, 1.09189e-06, 5.75007e-09, 7.23687e-08, 0.00207528, 3.07937e-07,
        0.00489628, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      momentum_angular: 0.00604
      composite_inertia: 0.0027
      gravity_torque: 0.00339
      com: 0.00339
      parameters: 0.0995
    diagnosis:
    - source_link: base
      image_link: base
      quantity: CoM
      source_value: '[-0.0025, 0, 0.05021] m'
      image_value: '[0.0025, 0, 0.05021] m'
      relative: 0.0994643
      scaled: 0.00793374
      scale: L
      test: momentum_angular
      contribution: 1.0
    link_residuals:
      base: [0.0, 0.0994643, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RF_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_HIP: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_THIGH: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LH_SHANK: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
- tol: 0.00105
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: RH_HIP rotational inertia (s_xz)
- tol: 0.00604
  label: C2xC2
  order: 4
  point_group: C2v
  elements: [e, s_xz, s_yz, r180_z]
  keeps_gravity: true
  broken_by: base CoM (r180_z)
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.312
    momentum_linear: 0.108
    momentum_angular: 0.186
    composite_inertia: 0.0734
    gravity_torque: 0.0746
    com: 0.0764
    parameters: 2.0
  diagnosis:
  - source_link: RF_SHANK
    image_link: RF_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.168
  - source_link: LF_SHANK
    image_link: LF_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.143
  - source_link: LH_SHANK
    image_link: LH_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.115
  - source_link: RH_SHANK
    image_link: RH_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.106
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.0025, 0, -0.05021] m'
    image_value: '[0.0025, 0, 0.05021] m'
    relative: 1.99753
    scaled: 0.159332
    scale: L
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.312
    momentum_linear: 0.108
    momentum_angular: 0.187
    composite_inertia: 0.0733
    gravity_torque: 0.0746
    com: 0.0764
    parameters: 2.0
  diagnosis:
  - source_link: LF_SHANK
    image_link: RF_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.307
  - source_link: LH_SHANK
    image_link: RH_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.238
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[0.0025, 0, -0.05021] m'
    image_value: '[0.0025, 0, 0.05021] m'
    relative: 1.99753
    scaled: 0.159332
    scale: L
  - source_link: RF_SHANK
    image_link: LF_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
  - source_link: RH_SHANK
    image_link: LH_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.312
    momentum_linear: 0.108
    momentum_angular: 0.186
    composite_inertia: 0.0722
    gravity_torque: 0.0747
    com: 0.0765
    parameters: 2.0
  diagnosis:
  - source_link: RF_SHANK
    image_link: RH_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.244
  - source_link: LF_SHANK
    image_link: LH_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.231
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.0025, 0, -0.05021] m'
    image_value: '[0.0025, 0, 0.05021] m'
    relative: 2.0
    scaled: 0.159529
    scale: L
  - source_link: LH_SHANK
    image_link: LF_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
  - source_link: RH_SHANK
    image_link: RF_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LF_HAA by 0.23 (19% of its range), LH_HAA by 0.23
    (19% of its range), RF_HAA by 0.23 (19% of its range) (+1 more); limit residual 0.19 > 0.1; --ignore-limits
    keeps it'
  residuals:
    mass_matrix_js: 0.312
    momentum_linear: 0.108
    momentum_angular: 0.186
    composite_inertia: 0.0723
    gravity_torque: 0.0747
    com: 0.0765
    parameters: 2.0
  diagnosis:
  - source_link: LF_SHANK
    image_link: RH_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.273
  - source_link: RF_SHANK
    image_link: LH_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
    test: mass_matrix_js
    contribution: 0.26
  - source_link: base
    image_link: base
    quantity: CoM
    source_value: '[-0.0025, 0, -0.05021] m'
    image_value: '[0.0025, 0, 0.05021] m'
    relative: 2.0
    scaled: 0.159529
    scale: L
  - source_link: LH_SHANK
    image_link: RF_SHANK
    quantity: CoM
    source_value: '[0.1896, -0.06125, -0.08066] m'
    image_value: '[0.1896, 0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
  - source_link: RH_SHANK
    image_link: LF_SHANK
    quantity: CoM
    source_value: '[0.1896, 0.06125, -0.08066] m'
    image_value: '[0.1896, -0.06125, -0.08066] m'
    relative: 0.569976
    scaled: 0.194385
    scale: L
artifacts:
  representations: {file: anymal_c.symmetry.npz, sha256: 3b5a33e8a0426ca6494d02ff19db9f8164f2ecbe40186a3a2c9577db7373b567}
