schema_version: 1
generator: morphoid 0.1.0
document_sha256: 23a8666df8c200e9be77e13a584b1cfa5c5eefa58fa34804c451c23ff9b8a8d8
robot:
  name: centauro
  source: example-robot-data:centauro_description/urdf/centauro.urdf
  sha256: f16aed127c510580f546ad254fefb2c36c83b12c86403738bb8cdc8d835ec421
  base: floating
  length_scale: 0.962485201186
  mass: 117.11808198
joints:
- {name: hip_yaw_1, type: revolute, nq: 1, nv: 1}
- {name: hip_pitch_1, type: revolute, nq: 1, nv: 1}
- {name: knee_pitch_1, type: revolute, nq: 1, nv: 1}
- {name: ankle_pitch_1, type: revolute, nq: 1, nv: 1}
- {name: ankle_yaw_1, type: revolute, nq: 1, nv: 1}
- {name: j_wheel_1, type: revolute, nq: 1, nv: 1}
- {name: hip_yaw_2, type: revolute, nq: 1, nv: 1}
- {name: hip_pitch_2, type: revolute, nq: 1, nv: 1}
- {name: knee_pitch_2, type: revolute, nq: 1, nv: 1}
- {name: ankle_pitch_2, type: revolute, nq: 1, nv: 1}
- {name: ankle_yaw_2, type: revolute, nq: 1, nv: 1}
- {name: j_wheel_2, type: revolute, nq: 1, nv: 1}
- {name: hip_yaw_3, type: revolute, nq: 1, nv: 1}
- {name: hip_pitch_3, type: revolute, nq: 1, nv: 1}
- {name: knee_pitch_3, type: revolute, nq: 1, nv: 1}
- {name: ankle_pitch_3, type: revolute, nq: 1, nv: 1}
- {name: ankle_yaw_3, type: revolute, nq: 1, nv: 1}
- {name: j_wheel_3, type: revolute, nq: 1, nv: 1}
- {name: hip_yaw_4, type: revolute, nq: 1, nv: 1}
- {name: hip_pitch_4, type: revolute, nq: 1, nv: 1}
- {name: knee_pitch_4, type: revolute, nq: 1, nv: 1}
- {name: ankle_pitch_4, type: revolute, nq: 1, nv: 1}
- {name: ankle_yaw_4, type: revolute, nq: 1, nv: 1}
- {name: j_wheel_4, type: revolute, nq: 1, nv: 1}
- {name: torso_yaw, type: revolute, nq: 1, nv: 1}
- {name: j_arm1_1, type: revolute, nq: 1, nv: 1}
- {name: j_arm1_2, type: revolute, nq: 1, nv: 1}
- {name: j_arm1_3, type: revolute, nq: 1, nv: 1}
- {name: j_arm1_4, type: revolute, nq: 1, nv: 1}
- {name: j_arm1_5, type: revolute, nq: 1, nv: 1}
- {name: j_arm1_6, type: revolute, nq: 1, nv: 1}
- {name: j_arm2_1, type: revolute, nq: 1, nv: 1}
- {name: j_arm2_2, type: revolute, nq: 1, nv: 1}
- {name: j_arm2_3, type: revolute, nq: 1, nv: 1}
- {name: j_arm2_4, type: revolute, nq: 1, nv: 1}
- {name: j_arm2_5, type: revolute, nq: 1, nv: 1}
- {name: j_arm2_6, type: revolute, nq: 1, nv: 1}
- {name: d435_head_joint, type: revolute, nq: 1, nv: 1}
- {name: velodyne_joint, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: []
branches:
- label: b1
  dof: 6
  instances: [hip_yaw_1, hip_yaw_2, hip_yaw_3, hip_yaw_4]
- label: b2
  dof: 15
  instances: [torso_yaw]
body_classes:
- links: [pelvis]
  mass: 27.148529
  principal_moments: [0.395487, 1.05258, 1.1234]
- links: [hip1_1, hip1_2, hip1_3, hip1_4]
  mass: 2.3349153
  principal_moments: [0.00262008, 0.00668482, 0.00685516]
- links: [hip2_1, hip2_2, hip2_3, hip2_4]
  mass: 3.4572118
  principal_moments: [0.00730749, 0.0490878, 0.0504699]
- links: [knee_1, knee_2, knee_3, knee_4]
  mass: 2.1199315
  principal_moments: [0.00425349, 0.0182996, 0.0184356]
- links: [ankle1_1, ankle1_2, ankle1_3, ankle1_4]
  mass: 1.4023368
  principal_moments: [0.00169743, 0.00492895, 0.00499928]
- links: [ankle2_1, ankle2_2, ankle2_3, ankle2_4]
  mass: 2.440929
  principal_moments: [0.0080567, 0.0142815, 0.0177116]
- links: [wheel_1, wheel_2, wheel_3, wheel_4]
  mass: 1.8569388
  principal_moments: [0.00863736, 0.00863736, 0.0163766]
- links: [torso_2]
  mass: 12.89251786
  principal_moments: [0.0272949, 0.0480334, 0.0642204]
- links: [arm1_1, arm2_1]
  mass: 1.9628675
  principal_moments: [0.00332613, 0.0054198, 0.00689332]
- links: [arm1_2, arm2_2]
  mass: 1.8595811
  principal_moments: [0.00327857, 0.0151279, 0.0156794]
- links: [arm1_3, arm2_3]
  mass: 1.6678109
  principal_moments: [0.0032086, 0.00688019, 0.00737031]
- links: [arm1_4, arm2_4]
  mass: 1.3157289
  principal_moments: [0.00142636, 0.0041202, 0.0043973]
- links: [arm1_5, arm2_5]
  mass: 1.4908547
  principal_moments: [0.00272262, 0.00776657, 0.00856963]
- links: [arm1_6, arm2_6]
  mass: 2.3963612
  principal_moments: [0.00420367, 0.00747232, 0.00772103]
- links: [d435_head_motor]
  mass: 0.90278686
  principal_moments: [0.00086765, 0.00432785, 0.00464125]
- links: [velodyne_motor]
  mass: 0.33878686
  principal_moments: [0.00014703, 0.000407676, 0.000508183]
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
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0]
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
      pelvis: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip1_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip2_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      knee_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle1_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle2_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip1_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip2_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      knee_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle1_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle2_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip1_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip2_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      knee_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle1_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle2_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip1_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      hip2_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      knee_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle1_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      ankle2_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      wheel_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm1_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm1_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm1_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm1_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm1_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm1_6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm2_1: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm2_2: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm2_3: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm2_4: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm2_5: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      arm2_6: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      d435_head_motor: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      velodyne_motor: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1, 2, 3]
      b2: [0]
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
  reason: 'joint origin: R maps the axis line of hip_pitch_1 through [0.25, 0.125, 0.1191] m; nearest
    joint of the same type is hip_pitch_1, its line through [0.25, 0.125, -0.1191] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of hip_pitch_1 through [0.25, -0.125, 0.1191] m; nearest
    joint of the same type is hip_pitch_2, its line through [0.25, -0.125, -0.1191] m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: velodyne_joint by 3.14 (143% of its range), ankle_pitch_4
    by 0.104 (2% of its range), ankle_yaw_3 by 0.0592 (1% of its range) (+23 more); limit residual 1.43
    > 0.1; --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.00251
    momentum_linear: 0.016
    momentum_angular: 0.0137
    composite_inertia: 0.00623
    gravity_torque: 0.00288
    com: 0.00261
    parameters: 1.28
  diagnosis:
  - source_link: torso_2
    image_link: torso_2
    quantity: CoM
    source_value: '[-0.0195, -0.004532, 0.3937] m'
    image_value: '[-0.0195, 0.004532, 0.3937] m'
    relative: 0.0229928
    scaled: 0.00941684
    scale: L
    test: momentum_linear
    contribution: 0.771
  - source_link: D435_head_camera_link
    image_link: D435_head_camera_link
    quantity: CoM
    source_value: '[0.03015, -0.02366, 0] m'
    image_value: '[0.03015, 0.02366, 0] m'
    relative: 1.23472
    scaled: 0.0491659
    scale: L
    test: momentum_linear
    contribution: 0.202
  - source_link: d435_head_motor
    image_link: d435_head_motor
    quantity: CoM
    source_value: '[0, -0.006161, 0] m'
    image_value: '[0, 0.006161, 0] m'
    relative: 1.28017
    scaled: 0.0128017
    scale: L
  - source_link: velodyne_motor
    image_link: velodyne_motor
    quantity: CoM
    source_value: '[0, -0.006161, 0] m'
    image_value: '[0, 0.006161, 0] m'
    relative: 1.28017
    scaled: 0.0128017
    scale: L
  - source_link: neck_1
    image_link: neck_1
    quantity: rotational inertia
    source_value: ixy 9.43e-05 kg m^2
    image_value: ixy -9.43e-05 kg m^2
    relative: 0.170042
    scaled: 0.170042
    scale: its largest entry
artifacts:
  representations: {file: centauro.symmetry.npz, sha256: 89e046670bd9c9b60da8bdecafa328953e3084cdb705ddc70216cca5b41347f7}
