schema_version: 1
generator: morphoid 0.1.0
document_sha256: b857373cbebb807c16a80d0f1aad70bca4d3b22886614aace7c04321b204cc52
robot:
  name: allegro_left_hand
  source: example-robot-data:allegro_hand_description/urdf/allegro_left_hand.urdf
  sha256: 842d0cc817f7130522daddc8ca4ef50168dddc79eb848af657cdc160511089ee
  base: fixed
  length_scale: 0.162087740865
  mass: 0.9549
joints:
- {name: joint_0.0, type: revolute, nq: 1, nv: 1}
- {name: joint_1.0, type: revolute, nq: 1, nv: 1}
- {name: joint_2.0, type: revolute, nq: 1, nv: 1}
- {name: joint_3.0, type: revolute, nq: 1, nv: 1}
- {name: joint_12.0, type: revolute, nq: 1, nv: 1}
- {name: joint_13.0, type: revolute, nq: 1, nv: 1}
- {name: joint_14.0, type: revolute, nq: 1, nv: 1}
- {name: joint_15.0, type: revolute, nq: 1, nv: 1}
- {name: joint_4.0, type: revolute, nq: 1, nv: 1}
- {name: joint_5.0, type: revolute, nq: 1, nv: 1}
- {name: joint_6.0, type: revolute, nq: 1, nv: 1}
- {name: joint_7.0, type: revolute, nq: 1, nv: 1}
- {name: joint_8.0, type: revolute, nq: 1, nv: 1}
- {name: joint_9.0, type: revolute, nq: 1, nv: 1}
- {name: joint_10.0, type: revolute, nq: 1, nv: 1}
- {name: joint_11.0, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['3 links (link_11.0, link_7.0, link_3.0): principal moments 2.30064e-06, 3.48527e-06, 7.2659e-06
      kg m^2 violate the triangle inequality I1 + I2 >= I3 (5.78591e-06 < 7.2659e-06), which every rigid
      body satisfies; the body is negligible (0.0096 kg is 1% of the robot''s 0.955 kg; errors start at
      5%), so morphoid keeps it as written; recompute the inertia tensor', 'link "link_15.0": principal
      moments 8.23673e-06, 2.78621e-05, 4.44951e-05 kg m^2 violate the triangle inequality I1 + I2 >=
      I3 (3.60988e-05 < 4.44951e-05), which every rigid body satisfies; the body is negligible (0.0388
      kg is 4.1% of the robot''s 0.955 kg; errors start at 5%), so morphoid keeps it as written; recompute
      the inertia tensor']
branches:
- label: b1
  dof: 4
  instances: [joint_0.0, joint_12.0, joint_4.0, joint_8.0]
body_classes:
- links: [palm_link]
  mass: 0.4154
  principal_moments: [0.0001, 0.0001, 0.0001]
- links: [link_0.0, link_4.0, link_8.0]
  mass: 0.0119
  principal_moments: [6.47677e-07, 1.01667e-06, 1.01667e-06]
- links: [link_1.0, link_5.0, link_9.0]
  mass: 0.065
  principal_moments: [1.82284e-05, 7.63254e-05, 9.45538e-05]
- links: [link_2.0, link_6.0, link_10.0]
  mass: 0.0355
  principal_moments: [1.01569e-05, 2.41977e-05, 3.43546e-05]
- links: [link_3.0, link_7.0, link_11.0]
  mass: 0.0264
  principal_moments: [4.80413e-06, 8.26996e-06, 1.15919e-05]
- links: [link_12.0]
  mass: 0.0176
  principal_moments: [1.10699e-05, 1.64363e-05, 2.75062e-05]
- links: [link_13.0]
  mass: 0.0119
  principal_moments: [2.92935e-06, 3.76201e-06, 6.69136e-06]
- links: [link_14.0]
  mass: 0.038
  principal_moments: [1.06853e-05, 4.10897e-05, 5.17751e-05]
- links: [link_15.0]
  mass: 0.0556
  principal_moments: [2.38491e-05, 4.04636e-05, 6.11397e-05]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      palm_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_0.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_1.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_2.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_3.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_12.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_13.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_14.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_15.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_4.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_5.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_6.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_7.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_8.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_9.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_10.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      link_11.0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
rejected: []
artifacts:
  representations: {file: allegro_left_hand.symmetry.npz, sha256: 59f456085b5350487762845b76f3d544a5d2665d45f46e554487ddc7fb57b0ae}
