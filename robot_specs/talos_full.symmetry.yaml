schema_version: 1
generator: morphoid 0.1.0
robot:
  name: talos_full
  source: example-robot-data:talos_data/robots/talos_full_v2.urdf
  sha256: 324bbb822227358915ea22d469813834562eb7bd57dd556df90c4c9be5ea3361
  base: floating
  length_scale: 1.0404337435363404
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
  warnings: ['joint "gripper_left_inner_double_joint": mimics joint "gripper_left_joint"; morphoid treats
      mimic joints as independent joints (pinocchio''s default), so the symmetries found hold for the
      unconstrained model', 'joint "gripper_left_fingertip_1_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_fingertip_2_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_motor_single_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_inner_single_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_left_fingertip_3_joint": mimics joint "gripper_left_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_inner_double_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_fingertip_1_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_fingertip_2_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_motor_single_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_inner_single_joint": mimics joint "gripper_right_joint";
      morphoid treats mimic joints as independent joints (pinocchio''s default), so the symmetries found
      hold for the unconstrained model', 'joint "gripper_right_fingertip_3_joint": mimics joint "gripper_right_joint";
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
  principal_moments: [0.08410925958163973, 0.20053717950528052, 0.23241012771307984]
- links: [leg_left_1_link, leg_right_1_link]
  mass: 1.845591
  principal_moments: [0.0037207800103550236, 0.006429690016245799, 0.008496239953399175]
- links: [leg_left_2_link, leg_right_2_link]
  mass: 1.490952
  principal_moments: [0.001899180010342591, 0.0047434300364232245, 0.004977320013234184]
- links: [leg_left_3_link, leg_right_3_link]
  mass: 6.239871
  principal_moments: [0.025671240178095238, 0.14079148986504916, 0.15340865141685556]
- links: [leg_left_4_link, leg_right_4_link]
  mass: 3.759951
  principal_moments: [0.013620990084657569, 0.035966219936959226, 0.04292655016838321]
- links: [leg_left_5_link, leg_right_5_link]
  mass: 1.29096
  principal_moments: [0.003521120020137166, 0.010046040050944902, 0.011820629988917933]
- links: [leg_left_6_link, leg_right_6_link]
  mass: 1.6077730000000001
  principal_moments: [0.0037882832394507695, 0.006335614689902122, 0.007558445952163014]
- links: [torso_1_link]
  mass: 2.294658
  principal_moments: [0.004102560001140591, 0.006223860006732946, 0.006390910032126462]
- links: [torso_2_link]
  mass: 16.98403
  principal_moments: [0.2999909890617239, 0.320913491204507, 0.44497121547679513]
- links: [arm_left_1_link, arm_right_1_link]
  mass: 2.714567
  principal_moments: [0.004185280004683633, 0.012374019919922902, 0.013591869995393469]
- links: [arm_left_2_link, arm_right_2_link]
  mass: 2.425086
  principal_moments: [0.003682879980340944, 0.013800090135447808, 0.014092519884211249]
- links: [arm_left_3_link, arm_right_3_link]
  mass: 2.208741
  principal_moments: [0.0036592000259409244, 0.006991979994173922, 0.007356010009885155]
- links: [arm_left_4_link, arm_right_4_link]
  mass: 0.877346
  principal_moments: [0.0010310300033595787, 0.0025897299915822914, 0.00285736999505813]
- links: [arm_left_5_link, arm_right_5_link]
  mass: 1.877923
  principal_moments: [0.0022779999963834234, 0.0034950031578230337, 0.0043730040957935395]
- links: [arm_left_6_link, arm_right_6_link]
  mass: 0.40931
  principal_moments: [0.00010699995812877005, 0.00014099999441650015, 0.00015400001745472978]
- links: [arm_left_7_link, arm_right_7_link]
  mass: 1.041975
  principal_moments: [0.001048496881102418, 0.002723050640831928, 0.002729163599672322]
- links: [gripper_left_inner_double_link, gripper_right_inner_double_link]
  mass: 0.087986
  principal_moments: [7.400000825134508e-05, 8.899989325423767e-05, 0.00014400006849441725]
- links: [gripper_left_fingertip_1_link, gripper_left_fingertip_2_link, gripper_left_fingertip_3_link,
    gripper_right_fingertip_1_link, gripper_right_fingertip_2_link, gripper_right_fingertip_3_link]
  mass: 0.026301
  principal_moments: [1.9999955747964763e-06, 8.0e-06, 8.999994425203523e-06]
- links: [gripper_left_inner_single_link, gripper_right_inner_single_link]
  mass: 0.047177
  principal_moments: [1.0999998303886549e-05, 4.19999639214405e-05, 4.300001777467296e-05]
- links: [gripper_left_motor_double_link, gripper_right_motor_double_link]
  mass: 0.134356
  principal_moments: [7.99999511963013e-05, 0.00022100010547023279, 0.00027199999333346587]
- links: [gripper_left_motor_single_link, gripper_right_motor_single_link]
  mass: 0.107923
  principal_moments: [5.1000011998816985e-05, 0.0001420000700192355, 0.00017099987798194753]
- links: [head_1_link]
  mass: 0.73746
  principal_moments: [0.0011097100023635433, 0.0020220199798798356, 0.00228089998775662]
- links: [head_2_link]
  mass: 1.463954
  principal_moments: [0.0057844931653794965, 0.010962949781489926, 0.0110857788680299]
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
      relative: 1.752406247806563
      scaled: 0.0485125
      scale: L
      test: mass_matrix_js
      contribution: 0.108
    - source_link: gripper_left_motor_double_link
      image_link: gripper_right_motor_double_link
      quantity: CoM
      source_value: '[-0.01965, 0.01857, -0.012] m'
      image_value: '[0.01965, 0.01857, -0.012] m'
      relative: 1.3287383644801696
      scaled: 0.0377804
      scale: L
      test: mass_matrix_js
      contribution: 0.0612
    - source_link: gripper_right_motor_single_link
      image_link: gripper_left_motor_single_link
      quantity: CoM
      source_value: '[-0.02524, -0.01123, -0.008158] m'
      image_value: '[0.02524, -0.01123, -0.008158] m'
      relative: 1.7524062478065625
      scaled: 0.0485125
      scale: L
    - source_link: gripper_right_motor_double_link
      image_link: gripper_left_motor_double_link
      quantity: CoM
      source_value: '[-0.01965, 0.01857, -0.012] m'
      image_value: '[0.01965, 0.01857, -0.012] m'
      relative: 1.3287383644801687
      scaled: 0.0377804
      scale: L
    - source_link: gripper_right_inner_double_link
      image_link: gripper_left_inner_double_link
      quantity: CoM
      source_value: '[0.01328, 0.03685, -0.02315] m'
      image_value: '[-0.01328, 0.03685, -0.02315] m'
      relative: 0.5838230969592736
      scaled: 0.0255336
      scale: L
    - source_link: gripper_left_inner_double_link
      image_link: gripper_right_inner_double_link
      quantity: CoM
      source_value: '[0.01328, 0.03685, -0.02315] m'
      image_value: '[-0.01328, 0.03685, -0.02315] m'
      relative: 0.5838230969592733
      scaled: 0.0255336
      scale: L
    - source_link: head_1_link
      image_link: head_1_link
      quantity: CoM
      source_value: '[-0.001572, 0.001579, 0.02176] m'
      image_value: '[-0.001572, -0.001579, 0.02176] m'
      relative: 0.1444063322113569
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
      gripper_left_inner_double_link: [0.0, 0.583823, 2.85799e-12, 0.0, 0.0, 0.0, 0.0, 0.00239165, 0.00324768,
        0.0, 0.0, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_left_fingertip_1_link: [0.0, 1.39039e-12, 9.663e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        5.61756e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_left_fingertip_2_link: [0.0, 1.39039e-12, 9.663e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        5.6176e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_left_inner_single_link: [0.0, 8.3253e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000429181, 0.000619175,
        0.0, 0.0, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_left_fingertip_3_link: [0.0, 2.69212e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 5.85492e-12,
        0.0, 0.0, 0.0, 1.02069e-11, 0.0]
      gripper_left_motor_double_link: [0.0, 1.32874, 6.50521e-12, 0.0, 1.93724e-12, 1.93724e-12, 0.0,
        0.197812, 0.0985089, 0.0, 1.59753e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_left_motor_single_link: [0.0, 1.75241, 8.5815e-12, 0.0, 1.27865e-12, 1.27865e-12, 0.0, 0.130566,
        0.0616392, 0.0, 1.59753e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      arm_right_1_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_2_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_3_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_4_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_5_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_6_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm_right_7_link: [0.0, 0.0336576, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00707876, 0.0203849, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      gripper_right_inner_double_link: [0.0, 0.583823, 2.85952e-12, 0.0, 0.0, 0.0, 0.0, 0.00239165, 0.00324768,
        0.0, 0.0, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_right_fingertip_1_link: [0.0, 1.39039e-12, 9.663e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        5.6176e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_right_fingertip_2_link: [0.0, 1.39039e-12, 9.663e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        5.61756e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_right_inner_single_link: [0.0, 8.3253e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.000429181, 0.000619175,
        0.0, 0.0, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_right_fingertip_3_link: [0.0, 2.69212e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 5.85492e-12,
        0.0, 0.0, 0.0, 1.02069e-11, 0.0]
      gripper_right_motor_double_link: [0.0, 1.32874, 6.50756e-12, 0.0, 1.93724e-12, 1.93724e-12, 0.0,
        0.197812, 0.0985089, 0.0, 1.59753e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
      gripper_right_motor_single_link: [0.0, 1.75241, 8.5803e-12, 0.0, 1.27865e-12, 1.27865e-12, 0.0,
        0.130566, 0.0616392, 0.0, 1.59753e-12, 0.0, 0.0, 0.0, 9.79328e-12, 0.0]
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
  representations: {file: talos_full.symmetry.npz, sha256: 11129fd0b2a72c680b41205515153e74c7b2b39011309f76909973896751928a}
