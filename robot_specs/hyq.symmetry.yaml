schema_version: 1
generator: morphoid 0.1.0
robot:
  name: hyq
  source: example-robot-data:hyq_description/robots/hyq_no_sensors.urdf
  sha256: 0846e80a596e0569f9b480f41cba97db299d6efcdd9406786df24dcf853fc5d5
  base: floating
  length_scale: 0.7005941904768913
  mass: 86.77400500000002
joints:
- {name: lf_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: lf_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: lf_kfe_joint, type: revolute, nq: 1, nv: 1}
- {name: lh_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: lh_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: lh_kfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rf_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: rf_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rf_kfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rh_haa_joint, type: revolute, nq: 1, nv: 1}
- {name: rh_hfe_joint, type: revolute, nq: 1, nv: 1}
- {name: rh_kfe_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: ['link "base_link": principal moments -1.99283e-22, 8.51804e-23, 3e-06 kg m^2 violate the
      triangle inequality I1 + I2 >= I3 (-1.14103e-22 < 3e-06), which every rigid body satisfies; the
      body is negligible (1e-06 kg is under 0.01% of the robot''s 86.8 kg; errors start at 5%), so morphoid
      keeps it as written; recompute the inertia tensor', 'link "lf_foot": principal moments -1.99283e-22,
      8.51804e-23, 3e-06 kg m^2 violate the triangle inequality I1 + I2 >= I3 (-1.14103e-22 < 3e-06),
      which every rigid body satisfies; the body is negligible (1e-06 kg is under 0.01% of the robot''s
      86.8 kg; errors start at 5%), so morphoid keeps it as written; recompute the inertia tensor', 'link
      "rf_foot": principal moments -1.99283e-22, 8.51804e-23, 3e-06 kg m^2 violate the triangle inequality
      I1 + I2 >= I3 (-1.14103e-22 < 3e-06), which every rigid body satisfies; the body is negligible (1e-06
      kg is under 0.01% of the robot''s 86.8 kg; errors start at 5%), so morphoid keeps it as written;
      recompute the inertia tensor', 'link "lh_foot": principal moments -1.99283e-22, 8.51804e-23, 3e-06
      kg m^2 violate the triangle inequality I1 + I2 >= I3 (-1.14103e-22 < 3e-06), which every rigid body
      satisfies; the body is negligible (1e-06 kg is under 0.01% of the robot''s 86.8 kg; errors start
      at 5%), so morphoid keeps it as written; recompute the inertia tensor', 'link "rh_foot": principal
      moments -1.99283e-22, 8.51804e-23, 3e-06 kg m^2 violate the triangle inequality I1 + I2 >= I3 (-1.14103e-22
      < 3e-06), which every rigid body satisfies; the body is negligible (1e-06 kg is under 0.01% of the
      robot''s 86.8 kg; errors start at 5%), so morphoid keeps it as written; recompute the inertia tensor']
branches:
- label: b1
  dof: 3
  instances: [lf_haa_joint, lh_haa_joint, rf_haa_joint, rh_haa_joint]
body_classes:
- links: [base_link]
  mass: 60.978001
  principal_moments: [1.567220121843695, 8.502821411448409, 9.201956016682608]
- links: [lf_hipassembly, lh_hipassembly, rf_hipassembly, rh_hipassembly]
  mass: 2.93
  principal_moments: [0.005653836313974763, 0.050765753410483755, 0.05486041027554147]
- links: [lf_upperleg, lh_upperleg, rf_upperleg, rh_upperleg]
  mass: 2.638
  principal_moments: [0.003297844351623358, 0.027571639698225483, 0.028110515950151144]
- links: [lf_lowerleg, lh_lowerleg, rf_lowerleg, rh_lowerleg]
  mass: 0.881001
  principal_moments: [0.00047068204150475644, 0.012331054019447495, 0.012561361267680477]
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lf_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lf_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lf_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lh_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lh_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      lh_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rf_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rf_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rf_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rh_hipassembly: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rh_upperleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rh_lowerleg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
rejected:
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.144 > tol 0.02
  residuals:
    com: 0.144
    inertia: 2.28e-05
    mass_matrix_js: 0.000904
    mass_matrix: 0.0968
    potential: 0.119
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.056, -0.0215, -0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 2.0
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.134 > tol 0.02
  residuals:
    com: 0.134
    inertia: 0.046
    mass_matrix_js: 0.000904
    mass_matrix: 0.0903
    potential: 0.112
    parameters: 1.89
  diagnosis:
  - source_link: trunk_imu
    image_link: trunk_imu
    quantity: CoM
    source_value: '[-0.2902, 0.0001, 0.09882] m'
    image_value: '[0.2902, 0.0001, 0.09882] m'
    relative: 1.8932401734321385
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.0522 > tol 0.02
  residuals:
    com: 0.0522
    inertia: 0.046
    mass_matrix_js: 1.21e-11
    mass_matrix: 0.0353
    potential: 0.0431
    parameters: 0.725
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.056, -0.0215, -0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 0.7254198181112123
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.144 > tol 0.02
  residuals:
    com: 0.144
    inertia: 0.0456
    mass_matrix_js: 1.29e-05
    mass_matrix: 0.0967
    potential: 0.12
    parameters: 2.0
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[-0.056, -0.0215, 0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 1.9964476443246448
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: inertia residual 0.0456 > tol 0.02
  residuals:
    com: 0.00863
    inertia: 0.0456
    mass_matrix_js: 0.000903
    mass_matrix: 0.00706
    potential: 0.0072
    parameters: 0.645
  diagnosis:
  - source_link: trunk_imu
    image_link: trunk_imu
    quantity: CoM
    source_value: '[0.2902, 0.0001, -0.09882] m'
    image_value: '[0.2902, 0.0001, 0.09882] m'
    relative: 0.6447024275492993
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: dynamics
  reason: com residual 0.134 > tol 0.02
  residuals:
    com: 0.134
    inertia: 0.00645
    mass_matrix_js: 1.29e-05
    mass_matrix: 0.0904
    potential: 0.112
    parameters: 2.0
  diagnosis:
  - source_link: trunk_imu
    image_link: trunk_imu
    quantity: CoM
    source_value: '[-0.2902, 0.0001, -0.09882] m'
    image_value: '[0.2902, 0.0001, 0.09882] m'
    relative: 1.9999998935963255
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: com residual 0.0514 > tol 0.02
  residuals:
    com: 0.0514
    inertia: 0.00645
    mass_matrix_js: 0.000903
    mass_matrix: 0.0346
    potential: 0.0428
    parameters: 0.716
  diagnosis:
  - source_link: trunk
    image_link: trunk
    quantity: CoM
    source_value: '[0.056, -0.0215, 0.00358] m'
    image_value: '[0.056, 0.0215, 0.00358] m'
    relative: 0.7155676830586527
artifacts:
  representations: {file: hyq.symmetry.npz, sha256: d0dea726dd8051eb66bf561ef76287b9ef890d039920a9f13e2527df1e9d0d55}
