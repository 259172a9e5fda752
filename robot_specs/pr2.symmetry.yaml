schema_version: 1
generator: morphoid 0.1.0
robot:
  name: pr2
  source: example-robot-data:pr2_description/urdf/pr2.urdf
  sha256: 904acbb0483704077304d03fdab6130e54b95cd44aedbb00085090a59795d110
  base: floating
  length_scale: 1.2480895800482432
  mass: 257.164323
joints:
- {name: torso_lift_joint, type: prismatic, nq: 1, nv: 1}
- {name: head_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: head_tilt_joint, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: l_shoulder_lift_joint, type: revolute, nq: 1, nv: 1}
- {name: l_upper_arm_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: l_elbow_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: l_forearm_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: l_wrist_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: l_wrist_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: l_gripper_l_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_l_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_l_parallel_root_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_r_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_r_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: l_gripper_r_parallel_root_joint, type: revolute, nq: 1, nv: 1}
- {name: laser_tilt_mount_joint, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_pan_joint, type: revolute, nq: 1, nv: 1}
- {name: r_shoulder_lift_joint, type: revolute, nq: 1, nv: 1}
- {name: r_upper_arm_roll_joint, type: revolute, nq: 1, nv: 1}
- {name: r_elbow_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: r_forearm_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: r_wrist_flex_joint, type: revolute, nq: 1, nv: 1}
- {name: r_wrist_roll_joint, type: continuous, nq: 2, nv: 1}
- {name: r_gripper_l_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_l_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_l_parallel_root_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_r_finger_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_r_finger_tip_joint, type: revolute, nq: 1, nv: 1}
- {name: r_gripper_r_parallel_root_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: ['link "sensor_mount_link": principal moments 0.001, 0.001, 0.01 kg m^2 violate the triangle
      inequality I1 + I2 >= I3 (0.002 < 0.01), which every rigid body satisfies; the body is negligible
      (0.05 kg is 0.019% of the robot''s 257 kg; errors start at 5%), so morphoid keeps it as written;
      recompute the inertia tensor', 'link "double_stereo_link": principal moments 0.001, 0.001, 0.01
      kg m^2 violate the triangle inequality I1 + I2 >= I3 (0.002 < 0.01), which every rigid body satisfies;
      the body is negligible (0.1 kg is 0.039% of the robot''s 257 kg; errors start at 5%), so morphoid
      keeps it as written; recompute the inertia tensor', 'joint "r_gripper_r_finger_joint": mimics joint
      "r_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s default),
      so the symmetries found hold for the unconstrained model', 'joint "r_gripper_l_parallel_root_joint":
      mimics joint "r_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "r_gripper_r_parallel_root_joint":
      mimics joint "r_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "r_gripper_l_finger_tip_joint":
      mimics joint "r_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "r_gripper_r_finger_tip_joint":
      mimics joint "r_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "l_gripper_r_finger_joint":
      mimics joint "l_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "l_gripper_l_parallel_root_joint":
      mimics joint "l_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "l_gripper_r_parallel_root_joint":
      mimics joint "l_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "l_gripper_l_finger_tip_joint":
      mimics joint "l_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "l_gripper_r_finger_tip_joint":
      mimics joint "l_gripper_l_finger_joint"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model']
branches:
- label: b1
  dof: 30
  instances: [torso_lift_joint]
body_classes:
- links: [base_footprint]
  mass: 134.416208
  principal_moments: [4.8048708094637815, 7.573842648363734, 8.32757098000049]
- links: [torso_lift_link]
  mass: 36.249046
  principal_moments: [0.5147046859028837, 2.5105208070927296, 2.783263312948926]
- links: [head_pan_link]
  mass: 1.611118
  principal_moments: [0.0047785669221017055, 0.005233784923973628, 0.008651534560924668]
- links: [head_tilt_link]
  mass: 2.169726999999999
  principal_moments: [0.04103285759619654, 0.04229966782071916, 0.053810941768250534]
- links: [l_shoulder_pan_link, r_shoulder_pan_link]
  mass: 25.799322
  principal_moments: [0.24203263939719777, 0.8377005252117528, 0.9342013435410497]
- links: [l_shoulder_lift_link, r_shoulder_lift_link]
  mass: 2.74988
  principal_moments: [0.01516808965268992, 0.020730163313329025, 0.026187368693981056]
- links: [l_upper_arm_roll_link, r_upper_arm_roll_link]
  mass: 6.11769
  principal_moments: [0.025109090290415713, 0.08941409148170174, 0.09060358164162337]
- links: [l_elbow_flex_link, r_elbow_flex_link]
  mass: 1.90327
  principal_moments: [0.0030897687844015113, 0.003964767656565599, 0.004418516239032889]
- links: [l_forearm_roll_link, r_forearm_roll_link]
  mass: 2.68968
  principal_moments: [0.014634180258052517, 0.02953350486265049, 0.03106335904983469]
- links: [l_wrist_flex_link, r_wrist_flex_link]
  mass: 0.61402
  principal_moments: [0.0001982441293697197, 0.0006433910668147349, 0.0006527714338155452]
- links: [l_wrist_roll_link, r_wrist_roll_link]
  mass: 0.68107
  principal_moments: [0.011351842771095445, 0.01205536485104034, 0.012243026703898673]
- links: [l_gripper_l_finger_link, l_gripper_l_parallel_link, r_gripper_l_finger_link, r_gripper_l_parallel_link]
  mass: 0.17126
  principal_moments: [7.662394460973054e-05, 0.00018133591439139263, 0.0001977396309988768]
- links: [l_gripper_l_finger_tip_link, l_gripper_r_finger_tip_link, r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link]
  mass: 0.04419
  principal_moments: [3.2362449620368517e-06, 1.5004895037963148e-05, 1.541768e-05]
- links: [l_gripper_r_finger_link, l_gripper_r_parallel_link, r_gripper_r_finger_link, r_gripper_r_parallel_link]
  mass: 0.17389
  principal_moments: [7.668467062228329e-05, 0.0001813400017181775, 0.00019890313765953918]
- links: [laser_tilt_mount_link]
  mass: 0.051000000000000004
  principal_moments: [1.5411764705882335e-05, 0.00019999999999999998, 0.0002044117647058824]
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
        25, 26, 27, 28, 29]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      base_footprint: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_pan_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      head_tilt_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_shoulder_pan_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_shoulder_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_upper_arm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_elbow_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_forearm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      l_wrist_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_l_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_l_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_l_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      laser_tilt_mount_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_shoulder_pan_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_shoulder_lift_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_upper_arm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_elbow_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_forearm_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_wrist_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_wrist_roll_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_l_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_l_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_l_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_finger_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_parallel_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
    branch_permutations:
      b1: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [0, 1, 2, 17, 18, 19, 20, 21, 22, 23, 27, 28, 29, 24, 25, 26, 16, 3, 4, 5, 6, 7, 8, 9, 13,
        14, 15, 10, 11, 12]
      sign: [1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, 1, 1, 1, 1, 1, 1, -1, 1, -1, 1, -1, 1, -1, 1, 1, 1,
        1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: true
    limit_mismatch: 0.0
    residuals:
      com: 0.0187
      inertia: 0.0196
      mass_matrix_js: 0.000218
      mass_matrix: 0.012
      potential: 0.00636
      parameters: 1.46
    diagnosis:
    - source_link: high_def_frame
      image_link: high_def_frame
      quantity: CoM
      source_value: '[0.0232, 0.109, 0.0995] m'
      image_value: '[0.0232, -0.109, 0.0995] m'
      relative: 1.4591984518848269
    - source_link: l_shoulder_lift_link
      image_link: r_shoulder_lift_link
      quantity: CoM
      source_value: '[0.02195, 0.02664, -0.03127] m'
      image_value: '[0.02195, -0.02664, -0.03127] m'
      relative: 1.1439417420317397
    - source_link: r_shoulder_lift_link
      image_link: l_shoulder_lift_link
      quantity: CoM
      source_value: '[0.02195, 0.02664, -0.03127] m'
      image_value: '[0.02195, -0.02664, -0.03127] m'
      relative: 1.1439417420317397
    - source_link: imu_link
      image_link: imu_link
      quantity: CoM
      source_value: '[-0.02977, 0.1497, 0.9547] m'
      image_value: '[-0.02977, -0.1497, 0.9547] m'
      relative: 0.3096816786096299
    - source_link: l_shoulder_pan_link
      image_link: r_shoulder_pan_link
      quantity: rotational inertia
      source_value: ixy 0.06087 kg m^2
      image_value: ixy -0.06087 kg m^2
      relative: 0.18741203811016452
    - source_link: r_shoulder_pan_link
      image_link: l_shoulder_pan_link
      quantity: rotational inertia
      source_value: ixy 0.06087 kg m^2
      image_value: ixy -0.06087 kg m^2
      relative: 0.18741203811016452
    - source_link: bl_caster_rotation_link
      image_link: br_caster_rotation_link
      quantity: rotational inertia
      source_value: ixy 0.0007117 kg m^2
      image_value: ixy -0.0007117 kg m^2
      relative: 0.08781356392615708
    - source_link: head_pan_link
      image_link: head_pan_link
      quantity: rotational inertia
      source_value: iyz 0.0003142 kg m^2
      image_value: iyz -0.0003142 kg m^2
      relative: 0.07994700357073088
    - source_link: l_elbow_flex_link
      image_link: r_elbow_flex_link
      quantity: CoM
      source_value: '[0.01014, -0.00032, -0.01211] m'
      image_value: '[0.01014, 0.00032, -0.01211] m'
      relative: 0.04051167660571029
    - source_link: r_elbow_flex_link
      image_link: l_elbow_flex_link
      quantity: CoM
      source_value: '[0.01014, -0.00032, -0.01211] m'
      image_value: '[0.01014, 0.00032, -0.01211] m'
      relative: 0.04051167660571029
    link_residuals:
      base_footprint: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0620924, 0.0, 0.00163985, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      torso_lift_link: [0.0, 0.0, 0.309682, 0.0, 0.0, 0.0, 0.0, 0.00226502, 0.0, 0.0156822, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      head_pan_link: [0.0, 0.0, 0.0180511, 0.0, 0.0, 0.0, 0.0, 0.0236427, 0.0, 0.0513496, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      head_tilt_link: [0.0, 0.0, 1.4592, 0.0, 0.0, 0.0, 0.0, 0.0478381, 0.0, 0.0231586, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      l_shoulder_pan_link: [0.0, 0.0, 0.070757, 0.0, 0.0, 0.0, 0.0, 0.0952572, 0.0, 0.0921287, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      l_shoulder_lift_link: [0.0, 0.0, 1.14394, 0.0, 0.0, 0.0, 0.0, 0.270814, 0.0, 0.0602065, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      l_upper_arm_roll_link: [0.0, 0.000326049, 0.0017234, 0.0017234, 0.000662773, 2.22761e-06, 0.000665001,
        0.00337517, 0.0122088, 0.00351466, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_elbow_flex_link: [0.0, 0.0, 0.0405117, 0.0, 0.0, 0.0, 0.0, 0.00664557, 0.0, 0.00648557, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      l_forearm_roll_link: [0.0, 0.0, 0.00180725, 0.0, 0.0, 0.0, 0.0, 0.00458788, 0.0, 0.00115295, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      l_wrist_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.71664e-05, 0.0, 3.7004e-05, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      l_wrist_roll_link: [0.0, 0.0, 0.0160017, 0.0, 0.0, 0.0, 0.0, 0.00258264, 0.0, 9.73167e-05, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_l_finger_link: [0.0102269, 0.00550596, 0.00150162, 0.0172687, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_l_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_l_parallel_link: [0.0102269, 0.00550596, 0.00150162, 0.0172687, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_r_finger_link: [0.0102269, 0.00553286, 0.00150896, 0.0173531, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_gripper_r_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      l_gripper_r_parallel_link: [0.0102269, 0.00553286, 0.00150896, 0.0173531, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      laser_tilt_mount_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      r_shoulder_pan_link: [0.0, 0.0, 0.070757, 0.0, 0.0, 0.0, 0.0, 0.0952572, 0.0, 0.0921287, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      r_shoulder_lift_link: [0.0, 0.0, 1.14394, 0.0, 0.0, 0.0, 0.0, 0.270814, 0.0, 0.0602065, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      r_upper_arm_roll_link: [0.0, 0.000326199, 0.00172419, 0.00172419, 0.000662246, 2.22584e-06, 0.000664472,
        0.00337248, 0.0121991, 0.00351186, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_elbow_flex_link: [0.0, 0.0, 0.0405117, 0.0, 0.0, 0.0, 0.0, 0.00664557, 0.0, 0.00648557, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0]
      r_forearm_roll_link: [0.0, 0.0, 0.00180725, 0.0, 0.0, 0.0, 0.0, 0.00458788, 0.0, 0.00115295, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      r_wrist_flex_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.71664e-05, 0.0, 3.7004e-05, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0]
      r_wrist_roll_link: [0.0, 0.0, 0.0160017, 0.0, 0.0, 0.0, 0.0, 0.00258264, 0.0, 9.73167e-05, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_l_finger_link: [0.0102269, 0.00550596, 0.00150162, 0.0172687, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_l_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_l_parallel_link: [0.0102269, 0.00550596, 0.00150162, 0.0172687, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_r_finger_link: [0.0102269, 0.00553286, 0.00150896, 0.0173531, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_gripper_r_finger_tip_link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
      r_gripper_r_parallel_link: [0.0102269, 0.00553286, 0.00150896, 0.0173531, 1.45336e-05, 0.000113633,
        1.25989e-06, 4.91976e-05, 0.000120234, 4.9035e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0]
rejected:
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of laser_tilt_mount_joint through [0.0489, 0.0, -1.0177]
    m; nearest joint of the same type is laser_tilt_mount_joint, its line through [0.0489, 0.0, 1.0177]
    m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of laser_tilt_mount_joint through [0.0489, 0.0, -1.0177]
    m; nearest joint of the same type is laser_tilt_mount_joint, its line through [0.0489, 0.0, 1.0177]
    m'
  residuals: {}
  diagnosis: []
artifacts:
  representations: {file: pr2.symmetry.npz, sha256: 4add4d6d2c1680ea8350eea4508608748b7e5634f3fe7787d84f9051f7204728}
