schema_version: 1
generator: morphoid 0.1.0
document_sha256: 604ac56890ec036c15db8d1b60dce5c838483a2e674d3b74f5a0ee288d198ada
robot:
  name: talos_full_box
  source: example-robot-data:talos_data/robots/talos_full_v2_box.urdf
  sha256: 4f9aed8911d260ce58aef29a4cc5f71db3a83ad03ea80ea8e43f014f93122f98
  base: floating
  length_scale: 1.04043374354
  mass: 93.335724
joints:
- {name: leg_left_1_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_2_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_3_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_4_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_5_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_left_6_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_1_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_2_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_3_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_4_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_5_joint, type: revolute, nq: 1, nv: 1}
- {name: leg_right_6_joint, type: revolute, nq: 1, nv: 1}
- {name: torso_1_joint, type: revolute, nq: 1, nv: 1}
- {name: torso_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_left_7_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_inner_double_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_fingertip_1_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_fingertip_2_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_inner_single_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_fingertip_3_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_left_motor_single_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_1_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_2_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_3_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_4_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_5_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_6_joint, type: revolute, nq: 1, nv: 1}
- {name: arm_right_7_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_inner_double_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_fingertip_1_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_fingertip_2_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_inner_single_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_fingertip_3_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_joint, type: revolute, nq: 1, nv: 1}
- {name: gripper_right_motor_single_joint, type: revolute, nq: 1, nv: 1}
- {name: head_1_joint, type: revolute, nq: 1, nv: 1}
- {name: head_2_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['6 joints (gripper_left_inner_double_joint, gripper_left_fingertip_1_joint, gripper_left_fingertip_2_joint,
      gripper_left_motor_single_joint, gripper_left_inner_single_joint, gripper_left_fingertip_3_joint):
      mimics joint "gripper_left_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', '6 joints (gripper_right_inner_double_joint,
      gripper_right_fingertip_1_joint, gripper_right_fingertip_2_joint, gripper_right_motor_single_joint,
      gripper_right_inner_single_joint, gripper_right_fingertip_3_joint): mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model']
branches:
- label: b1
  dof: 6
  instances: [leg_left_1_joint, leg_right_1_joint]
- label: b2
  dof: 32
  instances: [torso_1_joint]
body_classes:
- links: [base_link]
  mass: 15.36284
  principal_moments: [0.0841093, 0.200537, 0.23241]
- links: [leg_left_1_link, leg_right_1_link]
  mass: 1.845591
  principal_moments: [0.00372078, 0.00642969, 0.00849624]
- links: [leg_left_2_link, leg_right_2_link]
  mass: 1.490952
  principal_moments: [0.00189918, 0.00474343, 0.00497732]
- links: [leg_left_3_link, leg_right_3_link]
  mass: 6.239871
  principal_moments: [0.0256712, 0.140791, 0.153409]
- links: [leg_left_4_link, leg_right_4_link]
  mass: 3.759951
  principal_moments: [0.013621, 0.0359662, 0.0429266]
- links: [leg_left_5_link, leg_right_5_link]
  mass: 1.29096
  principal_moments: [0.00352112, 0.010046, 0.0118206]
- links: [leg_left_6_link, leg_right_6_link]
  mass: 1.607773
  principal_moments: [0.00378828, 0.00633561, 0.00755845]
- links: [torso_1_link]
  mass: 2.294658
  principal_moments: [0.00410256, 0.00622386, 0.00639091]
- links: [torso_2_link]
  mass: 16.98403
  principal_moments: [0.299991, 0.320913, 0.444971]
- links: [arm_left_1_link, arm_right_1_link]
  mass: 2.714567
  principal_moments: [0.00418528, 0.012374, 0.0135919]
- links: [arm_left_2_link, arm_right_2_link]
  mass: 2.425086
  principal_moments: [0.00368288, 0.0138001, 0.0140925]
- links: [arm_left_3_link, arm_right_3_link]
  mass: 2.208741
  principal_moments: [0.0036592, 0.00699198, 0.00735601]
- links: [arm_left_4_link, arm_right_4_link]
  mass: 0.877346
  principal_moments: [0.00103103, 0.00258973, 0.00285737]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 1.877923
  principal_moments: [0.002278, 0.003495, 0.004373]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 0.40931
  principal_moments: [0.000107, 0.000141, 0.000154]
- links: [arm_left_7_link, arm_right_7_link]
  mass: 1.041975
  principal_moments: [0.0010485, 0.00272305, 0.00272916]
- links: [gripper_left_inner_double_link, gripper_right_inner_double_link]
  mass: 0.087986
  principal_moments: [7.4e-05, 8.89999e-05, 0.000144]
- links: [gripper_left_fingertip_1_link, gripper_left_fingertip_2_link, gripper_left_fingertip_3_link,
    gripper_right_fingertip_1_link, gripper_right_fingertip_2_link, gripper_right_fingertip_3_link]
  mass: 0.026301
  principal_moments: [2.0e-06, 8.0e-06, 8.99999e-06]
- links: [gripper_left_inner_single_link, gripper_right_inner_single_link]
  mass: 0.047177
  principal_moments: [1.1e-05, 4.2e-05, 4.3e-05]
- links: [gripper_left_motor_double_link, gripper_right_motor_double_link]
  mass: 0.134356
  principal_moments: [8.0e-05, 0.000221, 0.000272]
- links: [gripper_left_motor_single_link, gripper_right_motor_single_link]
  mass: 0.107923
  principal_moments: [5.1e-05, 0.000142, 0.000171]
- links: [head_1_link]
  mass: 0.73746
  principal_moments: [0.00110971, 0.00202202, 0.0022809]
- links: [head_2_link]
  mass: 1.463954
  principal_moments: [0.00578449, 0.0109629, 0.0110858]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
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
      base_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_inner_double_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_fingertip_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_fingertip_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_inner_single_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_fingertip_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_motor_double_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_motor_single_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      arm_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_7_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_right_inner_double_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_fingertip_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_fingertip_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_inner_single_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_fingertip_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_motor_double_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_motor_single_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      head_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 12, 13, 28, 29, 30, 31, 32, 33, 34, 35, 37, 36, 38,
        39, 40, 41, 14, 15, 16, 17, 18, 19, 20, 21, 23, 22, 24, 25, 26, 27, 42, 43]
      sign: [-1, -1, 1, 1, 1, -1, -1, -1, 1, 1, 1, -1, -1, 1, -1, -1, -1, 1, -1, -1, 1, 1, 1, 1, 1, 1,
        1, 1, -1, -1, -1, 1, -1, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    limit_violations: []
    residuals:
      mass_matrix_js: 0.0318
      momentum_linear: 0.00476
      momentum_angular: 0.00336
      composite_inertia: 0.00163
      gravity_torque: 0.000622
      com: 0.000573
      parameters: 1.75
    diagnosis:
    - source_link: gripper_left_motor_single_link
      image_link: gripper_right_motor_single_link
      quantity: CoM
      source_value: '[-0.02524, -0.01123, -0.008158] m'
      image_value: '[0.02524, -0.01123, -0.008158] m'
      relative: 1.75241
      scaled: 0.0485125
      scale: L
      test: mass_matrix_js
      contribution: 0.108
    - source_link: gripper_left_motor_double_link
      image_link: gripper_right_motor_double_link
      quantity: CoM
      source_value: '[-0.01965, 0.01857, -0.012] m'
      image_value: '[0.01965, 0.01857, -0.012] m'
      relative: 1.32874
      scaled: 0.0377804
      scale: L
      test: mass_matrix_js
      contribution: 0.0612
    - source_link: gripper_right_motor_single_link
      image_link: gripper_left_motor_single_link
      quantity: CoM
      source_value: '[-0.02524, -0.01123, -0.008158] m'
      image_value: '[0.02524, -0.01123, -0.008158] m'
      relative: 1.75241
      scaled: 0.0485125
      scale: L
    - source_link: gripper_right_motor_double_link
      image_link: gripper_left_motor_double_link
      quantity: CoM
      source_value: '[-0.01965, 0.01857, -0.012] m'
      image_value: '[0.01965, 0.01857, -0.012] m'
      relative: 1.32874
      scaled: 0.0377804
      scale: L
    - source_link: gripper_left_inner_double_link
      image_link: gripper_right_inner_double_link
      quantity: CoM
      source_value: '[0.01328, 0.03685, -0.02315] m'
      image_value: '[-0.01328, 0.03685, -0.02315] m'
      relative: 0.583823
      scaled: 0.0255336
      scale: L
    - source_link: gripper_right_inner_double_link
      image_link: gripper_left_inner_double_link
      quantity: CoM
      source_value: '[0.01328, 0.03685, -0.02315] m'
      image_value: '[-0.01328, 0.03685, -0.02315] m'
      relative: 0.583823
      scaled: 0.0255336
      scale: L
    - source_link: head_1_link
      image_link: head_1_link
      quantity: CoM
      source_value: '[-0.001572, 0.001579, 0.02176] m'
      image_value: '[-0.001572, -0.001579, 0.02176] m'
      relative: 0.144406
      scaled: 0.00303564
      scale: L
    link_residuals:
      base_link: [0.0, 0.0, 0.0321304, 0.0, 0.0, 0.0, 0.0, 0.00146063, 0.0, 0.00547982, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      leg_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      leg_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_1_link: [0.0, 0.0, 0.00129751, 0.0, 0.0, 0.0, 0.0, 1.44761e-05, 0.0, 0.000299312, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      torso_2_link: [0.0, 0.0, 0.0129866, 0.0, 0.0, 0.0, 0.0, 0.00221173, 0.0, 0.000627807, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      arm_left_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_left_7_link: [0.0, 0.0336576, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00707876, 0.0203849, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_left_inner_double_link: [0.0, 0.583823, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00239165, 0.00324768,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_fingertip_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_fingertip_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_inner_single_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000429181, 0.000619175, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_fingertip_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_left_motor_double_link: [0.0, 1.32874, 0.0, 0.0, 0.0, 0.0, 0.0, 0.197812, 0.0985089, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_left_motor_single_link: [0.0, 1.75241, 0.0, 0.0, 0.0, 0.0, 0.0, 0.130566, 0.0616392, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_7_link: [0.0, 0.0336576, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00707876, 0.0203849, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_right_inner_double_link: [0.0, 0.583823, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00239165, 0.00324768,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_right_fingertip_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_fingertip_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_inner_single_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000429181, 0.000619175, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_right_fingertip_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      gripper_right_motor_double_link: [0.0, 1.32874, 0.0, 0.0, 0.0, 0.0, 0.0, 0.197812, 0.0985089, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      gripper_right_motor_single_link: [0.0, 1.75241, 0.0, 0.0, 0.0, 0.0, 0.0, 0.130566, 0.0616392, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_1_link: [0.0, 0.0, 0.144406, 0.0, 0.0, 0.0, 0.0, 0.00289394, 0.0, 0.0254793, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      head_2_link: [0.0, 0.0, 0.000736403, 0.0, 0.0, 0.0, 0.0, 0.00127738, 0.0, 0.00287816, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [1, 0]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.0318
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: gripper_right_motor_single_link CoM (s_xz)
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of leg_left_2_joint through [-0.02, -0.085, 0.271] m; nearest
    joint of the same type is leg_right_2_joint, its line through [-0.02, -0.085, -0.271] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of leg_left_2_joint through [-0.02, 0.085, 0.271] m; nearest
    joint of the same type is leg_left_2_joint, its line through [-0.02, 0.085, -0.271] m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: talos_full_box.symmetry.npz, sha256: 11129fd0b2a72c680b41205515153e74c7b2b39011309f76909973896751928a}
