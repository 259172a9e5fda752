schema_version: 1
generator: morphoid 0.1.0
robot:
  name: tiago_dual
  source: example-robot-data:tiago_description/robots/tiago_dual.urdf
  sha256: 14a09a7a92a82d28b83c3e0599e274813621bf60b57f769b37e18c2ea3775fd9
  base: fixed
  length_scale: 1.4089880984213918
  mass: 98.04571880000002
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
  warnings: ['link "base_antenna_left_link": inertia is not positive semi-definite (principal moments
      -3.53486e-08, 3.50085e-08, 9.08701e-08 kg m^2); the body is negligible (1e-06 kg is under 0.01%
      of the robot''s 98 kg; errors start at 5%), so morphoid keeps it as written; fix the inertia tensor,
      e.g. the signs of ixy, ixz, iyz', 'link "base_antenna_right_link": inertia is not positive semi-definite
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
  mass: 42.55840200000001
  principal_moments: [0.6489774340335933, 2.0177313983403327, 2.0784455165100084]
- links: [caster_back_left_1_link, caster_back_right_1_link, caster_front_left_1_link, caster_front_right_1_link]
  mass: 0.05144761
  principal_moments: [1.0454767486230846e-05, 1.3089583985758287e-05, 1.6655648528010864e-05]
- links: [caster_back_left_2_link, caster_back_right_2_link, caster_front_left_2_link, caster_front_right_2_link]
  mass: 0.08855784
  principal_moments: [1.075e-05, 1.075e-05, 1.541e-05]
- links: [suspension_left_link, suspension_right_link]
  mass: 10.0
  principal_moments: [1.0, 1.0, 1.0]
- links: [wheel_left_link, wheel_right_link]
  mass: 1.82362
  principal_moments: [0.004997379304621882, 0.004997469735228869, 0.008392396920149243]
- links: [torso_lift_link]
  mass: 9.594213
  principal_moments: [0.17257149302043445, 0.23654508216660125, 0.3287784248129642]
- links: [arm_left_1_link, arm_right_1_link]
  mass: 1.563428
  principal_moments: [0.0016370843064637424, 0.006056562018907374, 0.007693646323841881]
- links: [arm_left_2_link, arm_right_2_link]
  mass: 1.800397
  principal_moments: [0.0017836667742237835, 0.004328947636283221, 0.004370385589492995]
- links: [arm_left_3_link, arm_right_3_link]
  mass: 1.8
  principal_moments: [0.002646455462378667, 0.019714702549334176, 0.019979841988287138]
- links: [arm_left_4_link, arm_right_4_link]
  mass: 1.432697
  principal_moments: [0.0017766863435551069, 0.008313276369429082, 0.009060037287015805]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 1.655819
  principal_moments: [0.0017912739009859277, 0.005640106795012781, 0.006143619304001292]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 0.370063
  principal_moments: [0.00016917157287525382, 0.00017482842712474627, 0.00021500000000000008]
- links: [arm_left_7_link]
  mass: 0.934452
  principal_moments: [0.0004680369854639088, 0.0033148093163810517, 0.0035010992355470035]
- links: [hand_left_index_abd_link, hand_left_little_abd_link, hand_left_middle_abd_link, hand_left_ring_abd_link,
    hand_right_index_abd_link, hand_right_little_abd_link, hand_right_middle_abd_link, hand_right_ring_abd_link]
  mass: 0.018
  principal_moments: [0.0009999999999999996, 0.001, 0.0010000000000000007]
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
  principal_moments: [0.001, 0.0010000000000000002, 0.0010000000000000009]
- links: [hand_left_index_flex_1_link, hand_left_index_flex_2_link, hand_left_little_flex_1_link, hand_left_little_flex_2_link,
    hand_left_middle_flex_1_link, hand_left_middle_flex_2_link, hand_left_ring_flex_1_link, hand_left_ring_flex_2_link,
    hand_left_thumb_flex_1_link, hand_right_index_flex_1_link, hand_right_index_flex_2_link, hand_right_little_flex_1_link,
    hand_right_little_flex_2_link, hand_right_middle_flex_1_link, hand_right_middle_flex_2_link, hand_right_ring_flex_1_link,
    hand_right_ring_flex_2_link, hand_right_thumb_flex_1_link]
  mass: 0.009
  principal_moments: [0.001, 0.0010000000000000002, 0.0010000000000000009]
- links: [hand_left_index_flex_3_link, hand_left_little_flex_3_link, hand_left_middle_flex_3_link, hand_left_ring_flex_3_link,
    hand_left_thumb_flex_2_link, hand_right_index_flex_3_link, hand_right_little_flex_3_link, hand_right_middle_flex_3_link,
    hand_right_ring_flex_3_link, hand_right_thumb_flex_2_link]
  mass: 0.015
  principal_moments: [0.001, 0.0010000000000000002, 0.0010000000000000009]
- links: [hand_left_index_link, hand_left_mrl_link, hand_left_thumb_link, hand_right_index_link, hand_right_mrl_link,
    hand_right_thumb_link]
  mass: 0.05
  principal_moments: [0.001, 0.001, 0.0010000000000000009]
- links: [hand_left_thumb_abd_link, hand_right_thumb_abd_link]
  mass: 0.014
  principal_moments: [0.001, 0.0010000000000000002, 0.0010000000000000007]
- links: [arm_right_7_link]
  mass: 0.934452
  principal_moments: [0.00046804527727338567, 0.003852215803745546, 0.0040384334707525135]
- links: [head_1_link]
  mass: 0.6222
  principal_moments: [0.000861082871694885, 0.001219682679539424, 0.0014022344487656902]
- links: [head_2_link]
  mass: 0.88593
  principal_moments: [0.0034642717630362983, 0.004351318341032407, 0.005531519379195365]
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
  reason: 'maps the joint limits outside their ranges: arm_left_5_joint by 3.14, arm_left_7_joint by 3.14,
    arm_right_5_joint by 3.14 (+37 more); --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.00362
    momentum_linear: 0.0
    momentum_angular: 0.0
    composite_inertia: 0.0
    gravity_torque: 0.000109
    com: 0.000773
    parameters: 2.0
  diagnosis:
  - source_link: wheel_left_link
    image_link: wheel_left_link
    quantity: CoM
    source_value: '[0, -8.699e-17, -0.2043] m'
    image_value: '[0, 3.724e-18, 0.2043] m'
    relative: 2.0
    scaled: 0.289953
    scale: L
  - source_link: wheel_right_link
    image_link: wheel_right_link
    quantity: CoM
    source_value: '[0, 8.699e-17, 0.2043] m'
    image_value: '[0, -3.724e-18, -0.2043] m'
    relative: 2.0
    scaled: 0.289953
    scale: L
  - source_link: arm_left_7_link
    image_link: arm_right_7_link
    quantity: CoM
    source_value: '[-1e-05, 3e-06, 0.007774] m'
    image_value: '[1e-05, -3e-06, -0.007774] m'
    relative: 1.10348795979961
    scaled: 0.0110349
    scale: L
  - source_link: arm_right_7_link
    image_link: arm_left_7_link
    quantity: CoM
    source_value: '[-1e-05, 3e-06, 0.007774] m'
    image_value: '[1e-05, -3e-06, -0.007774] m'
    relative: 1.1034879597996097
    scaled: 0.0110349
    scale: L
  - source_link: arm_left_1_link
    image_link: arm_right_1_link
    quantity: rotational inertia
    source_value: ixy 0.001773 kg m^2
    image_value: ixy -0.001773 kg m^2
    relative: 0.6036983208429887
    scaled: 0.893677
    scale: its largest entry
  - source_link: arm_right_1_link
    image_link: arm_left_1_link
    quantity: rotational inertia
    source_value: ixy -0.001773 kg m^2
    image_value: ixy 0.001773 kg m^2
    relative: 0.6036983208429887
    scaled: 0.893677
    scale: its largest entry
  - source_link: xtion_rgb_frame
    image_link: xtion_depth_frame
    quantity: CoM
    source_value: '[0.0908, 0.08, 0.022] m'
    image_value: '[0.0908, 0.08, -0.047] m'
    relative: 0.5609822841831562
    scaled: 0.0489713
    scale: L
  - source_link: hand_left_little_abd_link
    image_link: hand_right_little_abd_link
    quantity: CoM
    source_value: '[-0.0018, 3.742e-17, 0.0014] m'
    image_value: '[-0.0018, 3.525e-17, 0.007] m'
    relative: 0.39744835362868963
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_middle_abd_link
    image_link: hand_left_middle_abd_link
    quantity: CoM
    source_value: '[-0.0018, 3.584e-18, -0.007] m'
    image_value: '[-0.0018, 7.967e-19, -0.0014] m'
    relative: 0.3974483536286895
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_little_abd_link
    image_link: hand_left_little_abd_link
    quantity: CoM
    source_value: '[-0.0018, 3.976e-17, -0.007] m'
    image_value: '[-0.0018, 3.813e-17, -0.0014] m'
    relative: 0.397448353628689
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_ring_abd_link
    image_link: hand_left_ring_abd_link
    quantity: CoM
    source_value: '[-0.0018, 2.036e-17, -0.007] m'
    image_value: '[-0.0018, 1.764e-17, -0.0014] m'
    relative: 0.39744835362868897
    scaled: 0.00397448
    scale: L
  - source_link: hand_left_index_abd_link
    image_link: hand_right_index_abd_link
    quantity: CoM
    source_value: '[-0.0018, -3.839e-17, 0.0014] m'
    image_value: '[-0.0018, -4.175e-17, 0.007] m'
    relative: 0.39744835362868874
    scaled: 0.00397448
    scale: L
  - source_link: hand_left_middle_abd_link
    image_link: hand_right_middle_abd_link
    quantity: CoM
    source_value: '[-0.0018, -1.63e-19, 0.0014] m'
    image_value: '[-0.0018, -2.414e-18, 0.007] m'
    relative: 0.39744835362868874
    scaled: 0.00397448
    scale: L
  - source_link: hand_left_ring_abd_link
    image_link: hand_right_ring_abd_link
    quantity: CoM
    source_value: '[-0.0018, 1.684e-17, 0.0014] m'
    image_value: '[-0.0018, 1.5e-17, 0.007] m'
    relative: 0.39744835362868863
    scaled: 0.00397448
    scale: L
  - source_link: hand_right_index_abd_link
    image_link: hand_left_index_abd_link
    quantity: CoM
    source_value: '[-0.0018, -3.543e-17, -0.007] m'
    image_value: '[-0.0018, -3.706e-17, -0.0014] m'
    relative: 0.397448353628688
    scaled: 0.00397448
    scale: L
  - source_link: arm_left_4_link
    image_link: arm_right_4_link
    quantity: rotational inertia
    source_value: ixz 0.00115 kg m^2
    image_value: ixz -0.00115 kg m^2
    relative: 0.30949618635932724
    scaled: 0.442681
    scale: its largest entry
  - source_link: arm_right_4_link
    image_link: arm_left_4_link
    quantity: rotational inertia
    source_value: ixz -0.00115 kg m^2
    image_value: ixz 0.00115 kg m^2
    relative: 0.3094961863593272
    scaled: 0.442681
    scale: its largest entry
  - source_link: hand_left_middle_flex_1_link
    image_link: hand_right_middle_flex_1_link
    quantity: joint origin
    source_value: '[6.939e-18, -0.013, 0] m'
    image_value: '[0.002923, -0.01267, 0] m'
    relative: 0.2088072992420694
    scaled: 0.00208807
    scale: L
  - source_link: hand_left_index_flex_1_link
    image_link: hand_right_index_flex_1_link
    quantity: joint origin
    source_value: '[6.939e-18, -0.01126, -0.0065] m'
    image_value: '[0.002923, -0.01097, -0.006334] m'
    relative: 0.20880729924206828
    scaled: 0.00208807
    scale: L
  - source_link: hand_left_ring_flex_1_link
    image_link: hand_right_ring_flex_1_link
    quantity: joint origin
    source_value: '[6.939e-18, -0.01256, 0.003365] m'
    image_value: '[0.002923, -0.01224, 0.003278] m'
    relative: 0.20880729924206773
    scaled: 0.00208807
    scale: L
  - source_link: hand_left_little_flex_1_link
    image_link: hand_right_little_flex_1_link
    quantity: joint origin
    source_value: '[0, -0.01126, 0.0065] m'
    image_value: '[0.002923, -0.01097, 0.006334] m'
    relative: 0.20880729924206537
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_index_flex_1_link
    image_link: hand_left_index_flex_1_link
    quantity: joint origin
    source_value: '[6.939e-18, 0.01126, -0.0065] m'
    image_value: '[-0.002923, 0.01097, -0.006334] m'
    relative: 0.2088072992420511
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_middle_flex_1_link
    image_link: hand_left_middle_flex_1_link
    quantity: joint origin
    source_value: '[1.388e-17, 0.013, 0] m'
    image_value: '[-0.002923, 0.01267, 0] m'
    relative: 0.20880729924204983
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_little_flex_1_link
    image_link: hand_left_little_flex_1_link
    quantity: joint origin
    source_value: '[1.388e-17, 0.01126, 0.0065] m'
    image_value: '[-0.002923, 0.01097, 0.006334] m'
    relative: 0.20880729924204922
    scaled: 0.00208807
    scale: L
  - source_link: hand_right_ring_flex_1_link
    image_link: hand_left_ring_flex_1_link
    quantity: joint origin
    source_value: '[1.388e-17, 0.01256, 0.003365] m'
    image_value: '[-0.002923, 0.01224, 0.003278] m'
    relative: 0.20880729924204672
    scaled: 0.00208807
    scale: L
  - source_link: arm_left_3_link
    image_link: arm_right_3_link
    quantity: rotational inertia
    source_value: ixz 0.001717 kg m^2
    image_value: ixz -0.001717 kg m^2
    relative: 0.17225346655594087
    scaled: 0.2436
    scale: its largest entry
  - source_link: arm_right_3_link
    image_link: arm_left_3_link
    quantity: rotational inertia
    source_value: ixz 0.001717 kg m^2
    image_value: ixz -0.001717 kg m^2
    relative: 0.17225346655594082
    scaled: 0.2436
    scale: its largest entry
  - source_link: hand_left_middle_virtual_1_link
    image_link: hand_right_middle_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, 1.443e-18] m'
    image_value: '[0.0065, 4.013e-18, 4.943e-19] m'
    relative: 0.10440364962103499
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_ring_virtual_1_link
    image_link: hand_right_ring_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, 9.393e-18] m'
    image_value: '[0.0065, 1.867e-17, -1.986e-17] m'
    relative: 0.10440364962103219
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_index_virtual_1_link
    image_link: hand_right_index_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, 2.149e-17] m'
    image_value: '[0.0065, 1.044e-17, -2.183e-17] m'
    relative: 0.10440364962103196
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_little_virtual_1_link
    image_link: hand_right_little_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, 0.001462, -2.019e-17] m'
    image_value: '[0.0065, -2.407e-18, 1.171e-16] m'
    relative: 0.10440364962103144
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_middle_virtual_1_link
    image_link: hand_left_middle_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, -3.608e-19] m'
    image_value: '[0.0065, 2.759e-18, 5.129e-20] m'
    relative: 0.10440364962102515
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_index_virtual_1_link
    image_link: hand_left_index_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, -2.178e-17] m'
    image_value: '[0.0065, -7.424e-18, 2.064e-17] m'
    relative: 0.10440364962102507
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_little_virtual_1_link
    image_link: hand_left_little_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, -7.516e-17] m'
    image_value: '[0.0065, -3.743e-18, -2.099e-17] m'
    relative: 0.10440364962102365
    scaled: 0.00104404
    scale: L
  - source_link: hand_right_ring_virtual_1_link
    image_link: hand_left_ring_virtual_1_link
    quantity: CoM
    source_value: '[0.006334, -0.001462, -8.376e-18] m'
    image_value: '[0.0065, -1.157e-17, 2.069e-17] m'
    relative: 0.10440364962102237
    scaled: 0.00104404
    scale: L
  - source_link: hand_left_thumb_flex_1_link
    image_link: hand_right_thumb_flex_1_link
    quantity: joint origin
    source_value: '[-2.776e-17, -0.005494, -0.01178] m'
    image_value: '[0.0005112, -0.00445, -0.0122] m'
    relative: 0.08779364097848148
    scaled: 0.000877936
    scale: L
  - source_link: hand_right_thumb_flex_1_link
    image_link: hand_left_thumb_flex_1_link
    quantity: joint origin
    source_value: '[-8.327e-17, 0.005494, -0.01178] m'
    image_value: '[-0.0005112, 0.006489, -0.01125] m'
    relative: 0.08779364097847153
    scaled: 0.000877936
    scale: L
artifacts:
  representations: {file: tiago_dual.symmetry.npz, sha256: ef7f68f6863106908e821ea1b0a3b1a00343128c4be8d8f3bd9409b2fc89f94c}
