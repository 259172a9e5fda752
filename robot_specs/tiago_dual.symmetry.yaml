schema_version: 1
generator: morphoid 0.1.0
document_sha256: 0ceec1c8f2376923ee96e4bc9f1a95f3b2aebab72e293e597ffd3ec5ce7e7ebe
robot:
  name: tiago_dual
  source: example-robot-data:tiago_description/robots/tiago_dual.urdf
  sha256: 14a09a7a92a82d28b83c3e0599e274813621bf60b57f769b37e18c2ea3775fd9
  base: fixed
  length_scale: 1.40898809842
  mass: 98.0457188
joints:
- {name: caster_back_left_1_joint, type: continuous, nq: 2, nv: 1}
- {name: caster_back_left_2_joint, type: continuous, nq: 2, nv: 1}
- {name: caster_back_right_1_joint, type: continuous, nq: 2, nv: 1}
- {name: caster_back_right_2_joint, type: continuous, nq: 2, nv: 1}
- {name: caster_front_left_1_joint, type: continuous, nq: 2, nv: 1}
- {name: caster_front_left_2_joint, type: continuous, nq: 2, nv: 1}
- {name: caster_front_right_1_joint, type: continuous, nq: 2, nv: 1}
- {name: caster_front_right_2_joint, type: continuous, nq: 2, nv: 1}
- {name: suspension_left_joint, type: prismatic, nq: 1, nv: 1}
- {name: wheel_left_joint, type: continuous, nq: 2, nv: 1}
- {name: suspension_right_joint, type: prismatic, nq: 1, nv: 1}
- {name: wheel_right_joint, type: continuous, nq: 2, nv: 1}
- {name: torso_lift_joint, type: prismatic, nq: 1, nv: 1}
- {name: arm_left_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_7_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_index_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_little_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_little_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_little_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_little_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_little_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_little_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_little_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_middle_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_middle_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_middle_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_middle_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_middle_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_middle_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_middle_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_mrl_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_ring_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_ring_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_ring_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_ring_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_ring_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_ring_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_ring_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_thumb_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_thumb_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_thumb_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_thumb_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_thumb_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_left_thumb_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_7_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_index_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_little_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_little_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_little_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_little_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_little_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_little_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_little_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_middle_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_middle_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_middle_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_middle_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_middle_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_middle_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_middle_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_mrl_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_ring_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_ring_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_ring_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_ring_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_ring_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_ring_virtual_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_ring_flex_3_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_thumb_abd_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_thumb_virtual_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_thumb_flex_1_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_thumb_virtual_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_thumb_flex_2_joint, type: revolute, nq: 1, nv: 1}
- {name: hand_right_thumb_joint, type: revolute, nq: 1, nv: 1}
- {name: head_1_joint, type: revolute, nq: 1, nv: 1}
- {name: head_2_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['2 links (base_antenna_left_link, base_antenna_right_link): inertia is not positive semi-definite
      (principal moments -3.53486e-08, 3.50085e-08, 9.08701e-08 kg m^2); the body is negligible (1e-06
      kg is under 0.01% of the robot''s 98 kg; errors start at 5%), so morphoid keeps it as written; fix
      the inertia tensor, e.g. the signs of ixy, ixz, iyz']
branches:
- label: b1
  dof: 2
  instances: [caster_back_left_1_joint, caster_back_right_1_joint, caster_front_left_1_joint, caster_front_right_1_joint]
- label: b2
  dof: 2
  instances: [suspension_left_joint, suspension_right_joint]
- label: b3
  dof: 89
  instances: [torso_lift_joint]
body_classes:
- links: [base_footprint]
  mass: 42.558402
  principal_moments: [0.648977, 2.01773, 2.07845]
- links: [caster_back_left_1_link, caster_back_right_1_link, caster_front_left_1_link, caster_front_right_1_link]
  mass: 0.05144761
  principal_moments: [1.04548e-05, 1.30896e-05, 1.66556e-05]
- links: [caster_back_left_2_link, caster_back_right_2_link, caster_front_left_2_link, caster_front_right_2_link]
  mass: 0.08855784
  principal_moments: [1.075e-05, 1.075e-05, 1.541e-05]
- links: [suspension_left_link, suspension_right_link]
  mass: 10.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [wheel_left_link, wheel_right_link]
  mass: 1.82362
  principal_moments: [0.00499738, 0.00499747, 0.0083924]
- links: [torso_lift_link]
  mass: 9.594213
  principal_moments: [0.172571, 0.236545, 0.328778]
- links: [arm_left_1_link, arm_right_1_link]
  mass: 1.563428
  principal_moments: [0.00163708, 0.00605656, 0.00769365]
- links: [arm_left_2_link, arm_right_2_link]
  mass: 1.800397
  principal_moments: [0.00178367, 0.00432895, 0.00437039]
- links: [arm_left_3_link, arm_right_3_link]
  mass: 1.8
  principal_moments: [0.00264646, 0.0197147, 0.0199798]
- links: [arm_left_4_link, arm_right_4_link]
  mass: 1.432697
  principal_moments: [0.00177669, 0.00831328, 0.00906004]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 1.655819
  principal_moments: [0.00179127, 0.00564011, 0.00614362]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 0.370063
  principal_moments: [0.000169172, 0.000174828, 0.000215]
- links: [arm_left_7_link]
  mass: 0.934452
  principal_moments: [0.000468037, 0.00331481, 0.0035011]
- links: [hand_left_index_abd_link, hand_left_little_abd_link, hand_left_middle_abd_link, hand_left_ring_abd_link,
    hand_right_index_abd_link, hand_right_little_abd_link, hand_right_middle_abd_link, hand_right_ring_abd_link]
  mass: 0.018
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_left_index_virtual_1_link, hand_left_index_virtual_2_link, hand_left_index_virtual_3_link,
    hand_left_little_virtual_1_link, hand_left_little_virtual_2_link, hand_left_little_virtual_3_link,
    hand_left_middle_virtual_1_link, hand_left_middle_virtual_2_link, hand_left_middle_virtual_3_link,
    hand_left_ring_virtual_1_link, hand_left_ring_virtual_2_link, hand_left_ring_virtual_3_link, hand_left_thumb_virtual_1_link,
    hand_left_thumb_virtual_2_link, hand_right_index_virtual_1_link, hand_right_index_virtual_2_link,
    hand_right_index_virtual_3_link, hand_right_little_virtual_1_link, hand_right_little_virtual_2_link,
    hand_right_little_virtual_3_link, hand_right_middle_virtual_1_link, hand_right_middle_virtual_2_link,
    hand_right_middle_virtual_3_link, hand_right_ring_virtual_1_link, hand_right_ring_virtual_2_link,
    hand_right_ring_virtual_3_link, hand_right_thumb_virtual_1_link, hand_right_thumb_virtual_2_link]
  mass: 0.01
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_left_index_flex_1_link, hand_left_index_flex_2_link, hand_left_little_flex_1_link, hand_left_little_flex_2_link,
    hand_left_middle_flex_1_link, hand_left_middle_flex_2_link, hand_left_ring_flex_1_link, hand_left_ring_flex_2_link,
    hand_left_thumb_flex_1_link, hand_right_index_flex_1_link, hand_right_index_flex_2_link, hand_right_little_flex_1_link,
    hand_right_little_flex_2_link, hand_right_middle_flex_1_link, hand_right_middle_flex_2_link, hand_right_ring_flex_1_link,
    hand_right_ring_flex_2_link, hand_right_thumb_flex_1_link]
  mass: 0.009
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_left_index_flex_3_link, hand_left_little_flex_3_link, hand_left_middle_flex_3_link, hand_left_ring_flex_3_link,
    hand_left_thumb_flex_2_link, hand_right_index_flex_3_link, hand_right_little_flex_3_link, hand_right_middle_flex_3_link,
    hand_right_ring_flex_3_link, hand_right_thumb_flex_2_link]
  mass: 0.015
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_left_index_link, hand_left_mrl_link, hand_left_thumb_link, hand_right_index_link, hand_right_mrl_link,
    hand_right_thumb_link]
  mass: 0.05
  principal_moments: [0.001, 0.001, 0.001]
- links: [hand_left_thumb_abd_link, hand_right_thumb_abd_link]
  mass: 0.014
  principal_moments: [0.001, 0.001, 0.001]
- links: [arm_right_7_link]
  mass: 0.934452
  principal_moments: [0.000468045, 0.00385222, 0.00403843]
- links: [head_1_link]
  mass: 0.6222
  principal_moments: [0.000861083, 0.00121968, 0.00140223]
- links: [head_2_link]
  mass: 0.88593
  principal_moments: [0.00346427, 0.00435132, 0.00553152]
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
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
        49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72,
        73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96,
        97, 98, 99, 100]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      caster_back_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      caster_back_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      caster_back_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      caster_back_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      caster_front_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      caster_front_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      caster_front_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      caster_front_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      suspension_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      wheel_left_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      suspension_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      wheel_right_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hand_left_index_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_index_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_index_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_index_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_index_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_index_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_index_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_index_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_left_little_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_little_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_little_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_little_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_little_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_little_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_little_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_middle_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_middle_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_middle_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_middle_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_middle_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_middle_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_middle_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_mrl_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_left_ring_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_ring_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_ring_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_ring_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_ring_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_ring_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_ring_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_thumb_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_thumb_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_thumb_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_thumb_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_left_thumb_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_left_thumb_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      arm_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hand_right_index_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_index_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_index_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_index_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_index_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_index_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_index_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_index_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_right_little_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_little_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_little_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_little_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_little_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_little_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_little_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_middle_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_middle_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_middle_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_middle_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_middle_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_middle_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_middle_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_mrl_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      hand_right_ring_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_ring_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_ring_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_ring_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_ring_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_ring_virtual_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_ring_flex_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_thumb_abd_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      hand_right_thumb_virtual_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_thumb_flex_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_thumb_virtual_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_thumb_flex_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      hand_right_thumb_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      head_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
      b2: [0, 1]
      b3: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
rejected:
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of arm_left_2_joint through [-0.0364, 0.315, -0.6865] m;
    nearest joint of the same type is arm_left_2_joint, its line through [-0.0364, 0.315, 0.6865] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of arm_left_2_joint through [-0.0364, -0.315, -0.6865] m;
    nearest joint of the same type is arm_right_2_joint, its line through [-0.0364, -0.315, 0.6865] m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: hand_left_index_flex_1_joint by 0.227 (29% of its
    range), hand_left_index_virtual_1_joint by 0.227 (29% of its range), hand_left_little_flex_1_joint
    by 0.227 (29% of its range) (+18 more); limit residual 0.289 > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.004
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000158
    com: 0.000794
    parameters: 1.1
  diagnosis:
  - source_link: arm_left_7_link
    image_link: arm_right_7_link
    quantity: CoM
    source_value: '[-1e-05, 3e-06, 0.007774] m'
    image_value: '[1e-05, -3e-06, -0.007774] m'
    relative: 1.10349
    scaled: 0.0110349
    scale: L
  - source_link: arm_right_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[-1e-05, 3e-06, 0.007774] m'
    image_value: '[1e-05, -3e-06, -0.007774] m'
    relative: 1.10349
    scaled: 0.0110349
    scale: L
  - source_link: arm_left_1_link
    image_link: arm_right_1_link
    quantity: rotational inertia
    source_value: ixy 0.001773 kg m^2
    image_value: ixy -0.001773 kg m^2
    relative: 0.603698
    scaled: 0.893677
    scale: its largest entry
  - source_link: arm_right_1_link
    image_link: arm_left_1_link
    quantity: rotational inertia
    source_value: ixy -0.001773 kg m^2
    image_value: ixy 0.001773 kg m^2
    relative: 0.603698
    scaled: 0.893677
    scale: its largest entry
  - source_link: xtion_rgb_frame
    image_link: xtion_depth_frame
    quantity: CoM
    source_value: '[0.0908, 0.08, 0.022] m'
    image_value: '[0.0908, 0.08, -0.047] m'
    relative: 0.560982
    scaled: 0.0489713
    scale: L
  - source_link: arm_left_6_link
    image_link: arm_right_6_link
    quantity: CoM
    source_value: '[0.000153, 0.003122, -0.000183] m'
    image_value: '[-0.000153, -0.003122, 0.000183] m'
    relative: 0.444447
    scaled: 0.00444447
    scale: L
  - source_link: arm_right_6_link
    image_link: arm_left_6_link
    quantity: CoM
    source_value: '[0.000153, 0.003122, -0.000183] m'
    image_value: '[-0.000153, -0.003122, 0.000183] m'
    relative: 0.444447
    scaled: 0.00444447
    scale: L
  - source_link: hand_left_index_abd_link
    image_link: hand_right_index_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, 0.0014] m'
    image_value: '[-0.0018, 0, 0.007] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: hand_left_little_abd_link
    image_link: hand_right_little_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, 0.0014] m'
    image_value: '[-0.0018, 0, 0.007] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: hand_left_middle_abd_link
    image_link: hand_right_middle_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, 0.0014] m'
    image_value: '[-0.0018, 0, 0.007] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: hand_left_ring_abd_link
    image_link: hand_right_ring_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, 0.0014] m'
    image_value: '[-0.0018, 0, 0.007] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_index_abd_link
    image_link: hand_left_index_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, -0.007] m'
    image_value: '[-0.0018, 0, -0.0014] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_little_abd_link
    image_link: hand_left_little_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, -0.007] m'
    image_value: '[-0.0018, 0, -0.0014] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_middle_abd_link
    image_link: hand_left_middle_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, -0.007] m'
    image_value: '[-0.0018, 0, -0.0014] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_ring_abd_link
    image_link: hand_left_ring_abd_link
    quantity: CoM
    source_value: '[-0.0018, 0, -0.007] m'
    image_value: '[-0.0018, 0, -0.0014] m'
    relative: 0.397448
    scaled: 0.00397448
    scale: L
  - source_link: arm_left_4_link
    image_link: arm_right_4_link
    quantity: rotational inertia
    source_value: ixz 0.00115 kg m^2
    image_value: ixz -0.00115 kg m^2
    relative: 0.309496
    scaled: 0.442681
    scale: its largest entry
  - source_link: arm_right_4_link
    image_link: arm_left_4_link
    quantity: rotational inertia
    source_value: ixz -0.00115 kg m^2
    image_value: ixz 0.00115 kg m^2
    relative: 0.309496
    scaled: 0.442681
    scale: its largest entry
  - source_link: hand_left_index_flex_1_link
    image_link: hand_right_index_flex_1_link
    quantity: joint origin
    source_value: '[0, -0.01126, -0.0065] m'
    image_value: '[0.002923, -0.01097, -0.006334] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: hand_left_little_flex_1_link
    image_link: hand_right_little_flex_1_link
    quantity: joint origin
    source_value: '[0, -0.01126, 0.0065] m'
    image_value: '[0.002923, -0.01097, 0.006334] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: hand_left_middle_flex_1_link
    image_link: hand_right_middle_flex_1_link
    quantity: joint origin
    source_value: '[0, -0.013, 0] m'
    image_value: '[0.002923, -0.01267, 0] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: hand_left_ring_flex_1_link
    image_link: hand_right_ring_flex_1_link
    quantity: joint origin
    source_value: '[0, -0.01256, 0.003365] m'
    image_value: '[0.002923, -0.01224, 0.003278] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_index_flex_1_link
    image_link: hand_left_index_flex_1_link
    quantity: joint origin
    source_value: '[0, 0.01126, -0.0065] m'
    image_value: '[-0.002923, 0.01097, -0.006334] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_little_flex_1_link
    image_link: hand_left_little_flex_1_link
    quantity: joint origin
    source_value: '[0, 0.01126, 0.0065] m'
    image_value: '[-0.002923, 0.01097, 0.006334] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_middle_flex_1_link
    image_link: hand_left_middle_flex_1_link
    quantity: joint origin
    source_value: '[0, 0.013, 0] m'
    image_value: '[-0.002923, 0.01267, 0] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_ring_flex_1_link
    image_link: hand_left_ring_flex_1_link
    quantity: joint origin
    source_value: '[0, 0.01256, 0.003365] m'
    image_value: '[-0.002923, 0.01224, 0.003278] m'
    relative: 0.208807
    scaled: 0.00208807
    scale: L
  - source_link: arm_left_3_link
    image_link: arm_right_3_link
    quantity: rotational inertia
    source_value: ixz 0.001717 kg m^2
    image_value: ixz -0.001717 kg m^2
    relative: 0.172253
    scaled: 0.2436
    scale: its largest entry
  - source_link: arm_right_3_link
    image_link: arm_left_3_link
    quantity: rotational inertia
    source_value: ixz 0.001717 kg m^2
    image_value: ixz -0.001717 kg m^2
    relative: 0.172253
    scaled: 0.2436
    scale: its largest entry
  - source_link: hand_left_index_virtual_1_link
    image_link: hand_right_index_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_little_virtual_1_link
    image_link: hand_right_little_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_middle_virtual_1_link
    image_link: hand_right_middle_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_ring_virtual_1_link
    image_link: hand_right_ring_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_index_virtual_1_link
    image_link: hand_left_index_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_little_virtual_1_link
    image_link: hand_left_little_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_middle_virtual_1_link
    image_link: hand_left_middle_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_ring_virtual_1_link
    image_link: hand_left_ring_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, 0] m'
    image_value: '[0.0065, 0, 0] m'
    relative: 0.104404
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_thumb_flex_1_link
    image_link: hand_right_thumb_flex_1_link
    quantity: joint origin
    source_value: '[0, -0.005494, -0.01178] m'
    image_value: '[0.0005112, -0.00445, -0.0122] m'
    relative: 0.0877936
    scaled: 0.000877936
    scale: L
  - source_link: hand_right_thumb_flex_1_link
    image_link: hand_left_thumb_flex_1_link
    quantity: joint origin
    source_value: '[0, 0.005494, -0.01178] m'
    image_value: '[-0.0005112, 0.006489, -0.01125] m'
    relative: 0.0877936
    scaled: 0.000877936
    scale: L
artifacts:
  representations: {file: tiago_dual.symmetry.npz, sha256: ef7f68f6863106908e821ea1b0a3b1a00343128c4be8d8f3bd9409b2fc89f94c}
