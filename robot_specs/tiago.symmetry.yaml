schema_version: 1
generator: morphoid 0.1.0
document_sha256: 60ef330071688cf4a0213578011c11f0e41cd05ba0e3993bc1ef6d5c33076b60
robot:
  name: tiago
  source: example-robot-data:tiago_description/robots/tiago.urdf
  sha256: 71f7582a95bc27425dee30aeda2f82bf5a93cb5caebc631c061a6f3d56388bfc
  base: fixed
  length_scale: 1.26236151495
  mass: 65.894067
joints:
- {name: torso_lift_joint, type: prismatic, nq: 1, nv: 1}
- {name: arm_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_7_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_index_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_little_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_little_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_little_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_little_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_little_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_little_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_little_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_middle_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_middle_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_middle_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_middle_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_middle_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_middle_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_middle_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_mrl_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_ring_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_ring_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_ring_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_ring_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_ring_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_ring_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_ring_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_thumb_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_thumb_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_thumb_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_thumb_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_thumb_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_thumb_joint, type: revolute, nq: 1, nv: 1}
- {name: head_1_joint, type: revolute, nq: 1, nv: 1}
- {name: head_2_joint, type: revolute, nq: 1, nv: 1}
- {name: wheel_left_joint, type: continuous, nq: 2, nv: 1}
- {name: wheel_right_joint, type: continuous, nq: 2, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['2 links (base_antenna_left_link, base_antenna_right_link): inertia is not positive semi-definite
      (principal moments -3.53486e-08, 3.50085e-08, 9.08701e-08 kg m^2); the body is negligible (1e-06
      kg is under 0.01% of the robot''s 65.9 kg; errors start at 5%), so morphoid keeps it as written;
      fix the inertia tensor, e.g. the signs of ixy, ixz, iyz']
branches:
- label: b1
  dof: 46
  instances: [torso_lift_joint]
- label: b2
  dof: 1
  instances: [wheel_left_joint, wheel_right_joint]
body_classes:
- links: [base_footprint]
  mass: 43.109482
  principal_moments: [0.671083, 2.04172, 2.11298]
- links: [torso_lift_link]
  mass: 6.93198
  principal_moments: [0.0893652, 0.244703, 0.250465]
- links: [arm_1_link]
  mass: 2.083078
  principal_moments: [0.0019849, 0.00853439, 0.0105193]
- links: [arm_2_link]
  mass: 1.792499
  principal_moments: [0.00163532, 0.00470242, 0.00483326]
- links: [arm_3_link]
  mass: 2.27586
  principal_moments: [0.00260385, 0.0181835, 0.0187167]
- links: [arm_4_link]
  mass: 1.892788
  principal_moments: [0.0022368, 0.0116587, 0.0124935]
- links: [arm_5_link]
  mass: 1.07424
  principal_moments: [0.000403523, 0.00160328, 0.0016802]
- links: [arm_6_link]
  mass: 0.28722
  principal_moments: [5.9e-05, 0.000106, 0.000126]
- links: [arm_7_link]
  mass: 0.75955
  principal_moments: [0.000419963, 0.00207504, 0.00223252]
- links: [hand_index_abd_link, hand_little_abd_link, hand_middle_abd_link, hand_ring_abd_link]
  mass: 0.018
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_index_virtual_1_link, hand_index_virtual_2_link, hand_index_virtual_3_link, hand_little_virtual_1_link,
    hand_little_virtual_2_link, hand_little_virtual_3_link, hand_middle_virtual_1_link, hand_middle_virtual_2_link,
    hand_middle_virtual_3_link, hand_ring_virtual_1_link, hand_ring_virtual_2_link, hand_ring_virtual_3_link,
    hand_thumb_virtual_1_link, hand_thumb_virtual_2_link]
  mass: 0.01
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_index_flex_1_link, hand_index_flex_2_link, hand_little_flex_1_link, hand_little_flex_2_link,
    hand_middle_flex_1_link, hand_middle_flex_2_link, hand_ring_flex_1_link, hand_ring_flex_2_link, hand_thumb_flex_1_link]
  mass: 0.009
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_index_flex_3_link, hand_little_flex_3_link, hand_middle_flex_3_link, hand_ring_flex_3_link,
    hand_thumb_flex_2_link]
  mass: 0.015
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_index_link, hand_mrl_link, hand_thumb_link]
  mass: 0.05
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_thumb_abd_link]
  mass: 0.014
  principal_moments: [0.001, 0.001, 0.001]
- links: [head_1_link]
  mass: 0.6222
  principal_moments: [0.000861083, 0.00121968, 0.00140223]
- links: [head_2_link]
  mass: 0.88593
  principal_moments: [0.00346427, 0.00435132, 0.00553152]
- links: [wheel_left_link, wheel_right_link]
  mass: 1.82362
  principal_moments: [0.00499738, 0.00499747, 0.0083924]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      base_footprint: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hand_index_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_index_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_index_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_index_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_index_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_index_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_index_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_index_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hand_little_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_little_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_little_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_little_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_little_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_little_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_little_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_middle_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_middle_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_middle_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_middle_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_middle_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_middle_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_middle_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_mrl_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hand_ring_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_ring_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_ring_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_ring_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_ring_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_ring_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_ring_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_thumb_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_thumb_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_thumb_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_thumb_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_thumb_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_thumb_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
      b2: [0, 1]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
rejected:
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of hand_thumb_abd_joint through [0.1215, 0.777, 0.7977]
    m; nearest joint of the same type is hand_thumb_abd_joint, its line through [0.0646, 0.805, 0.7977]
    m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: tiago.symmetry.npz, sha256: d0f02e92329e04f5e68a96a773328bcb1f6ec4bf170959754bd4b61e103549e6}
