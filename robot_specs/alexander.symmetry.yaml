schema_version: 1
generator: morphoid 0.1.0
robot:
  name: alexander
  source: example-robot-data:alexander_description/urdf/alexander_v1.lowerBodyOnly.urdf
  sha256: c4091adcece19c0772f575a5582ca5c4e1f6f78e4b9b90757063d74a7be2afe6
  base: floating
  length_scale: 0.9424381775318339
  mass: 49.08069742972
joints:
- {name: LEFT_HIP_X, type: revolute, nq: 1, nv: 1}
- {name: LEFT_HIP_Z, type: revolute, nq: 1, nv: 1}
- {name: LEFT_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: LEFT_KNEE_Y, type: revolute, nq: 1, nv: 1}
- {name: LEFT_ANKLE_Y, type: revolute, nq: 1, nv: 1}
- {name: LEFT_ANKLE_X, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_HIP_X, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_HIP_Z, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_HIP_Y, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_KNEE_Y, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_ANKLE_Y, type: revolute, nq: 1, nv: 1}
- {name: RIGHT_ANKLE_X, type: revolute, nq: 1, nv: 1}
- {name: SPINE_Z, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.02
  samples: 128
  kinematic_only: false
  warnings: []
branches:
- label: b1
  dof: 6
  instances: [LEFT_HIP_X, RIGHT_HIP_X]
- label: b2
  dof: 1
  instances: [SPINE_Z]
body_classes:
- links: [PELVIS_LINK]
  mass: 7.7
  principal_moments: [0.02778716660383687, 0.04197203539738255, 0.048643932578780594]
- links: [LEFT_HIP_X_LINK, RIGHT_HIP_X_LINK]
  mass: 1.933
  principal_moments: [0.0034632764455064255, 0.004381747100683366, 0.004908913882810209]
- links: [LEFT_HIP_Z_LINK, RIGHT_HIP_Z_LINK]
  mass: 0.777
  principal_moments: [0.002279103099830487, 0.003343293046327139, 0.0041911379628423754]
- links: [LEFT_THIGH, RIGHT_THIGH]
  mass: 8.2
  principal_moments: [0.028033620046533328, 0.0993546965301038, 0.1032796725633629]
- links: [LEFT_SHIN]
  mass: 7.4
  principal_moments: [0.020377980664615405, 0.11931519456120916, 0.12342409057417554]
- links: [LEFT_ANKLE_Y_LINK, RIGHT_ANKLE_Y_LINK]
  mass: 0.04972436486
  principal_moments: [7.036422095614909e-06, 1.7078598731127348e-05, 1.824148083325774e-05]
- links: [LEFT_FOOT, RIGHT_FOOT]
  mass: 1.264275635
  principal_moments: [0.0012478951792436546, 0.003796901673522954, 0.004050468556233388]
- links: [RIGHT_SHIN]
  mass: 7.4
  principal_moments: [0.020057975317024, 0.11783009852343512, 0.12155357163954086]
- links: [TORSO_LINK]
  mass: 2.13269743
  principal_moments: [0.016010460878089234, 0.034463961660965596, 0.03973948966094516]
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
      perm: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      PELVIS_LINK: 0.0
      LEFT_HIP_X_LINK: 0.0
      LEFT_HIP_Z_LINK: 0.0
      LEFT_THIGH: 0.0
      LEFT_SHIN: 0.0
      LEFT_ANKLE_Y_LINK: 0.0
      LEFT_FOOT: 0.0
      RIGHT_HIP_X_LINK: 0.0
      RIGHT_HIP_Z_LINK: 0.0
      RIGHT_THIGH: 0.0
      RIGHT_SHIN: 0.0
      RIGHT_ANKLE_Y_LINK: 0.0
      RIGHT_FOOT: 0.0
      TORSO_LINK: 0.0
    branch_permutations:
      b1: [0, 1]
      b2: [0]
  - name: s_xz
    description: reflection through the xz-plane
    R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    joint_space:
      perm: [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 12]
      sign: [-1, -1, 1, 1, 1, -1, -1, -1, 1, 1, 1, -1, -1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 9.872358065576847e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 9.872358065576847e-05,
        0.0]
    status: approximate
    preserves_gravity: true
    feasible_limits: false
    limit_mismatch: 0.00011312897135182438
    residuals:
      com: 0.000125
      inertia: 0.0154
      mass_matrix_js: 0.00164
      mass_matrix: 0.000131
      potential: 3.63e-05
      parameters: 0.0156
    diagnosis: []
    link_residuals:
      PELVIS_LINK: 0.00152551
      LEFT_HIP_X_LINK: 0.00396025
      LEFT_HIP_Z_LINK: 0.000129929
      LEFT_THIGH: 0.00200929
      LEFT_SHIN: 0.0153521
      LEFT_ANKLE_Y_LINK: 4.71118e-05
      LEFT_FOOT: 0.00617868
      RIGHT_HIP_X_LINK: 0.00396011
      RIGHT_HIP_Z_LINK: 0.000129933
      RIGHT_THIGH: 0.00200789
      RIGHT_SHIN: 0.0155681
      RIGHT_ANKLE_Y_LINK: 4.71118e-05
      RIGHT_FOOT: 0.00617868
      TORSO_LINK: 0.00379794
    branch_permutations:
      b1: [1, 0]
      b2: [0]
rejected: []
artifacts:
  representations: {file: alexander.symmetry.npz, sha256: 27629cb8867f65f4d12cb8199b3e989e950ceff1259af361b1dc88a6618ebce8}
