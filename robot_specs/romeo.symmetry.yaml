schema_version: 1
generator: morphoid 0.1.0
document_sha256: 2a9bb840aa08fb63b0180e5ae285335ec147e594c1161a78d207e29682e5f80a
robot:
  name: romeo
  source: example-robot-data:romeo_description/urdf/romeo.urdf
  sha256: e73a3bf1fd209be00d918a25d2385eaba1823e0b41dbb8768db9497c3d576fbf
  base: floating
  length_scale: 0.863470904779
  mass: 40.52937
joints:
- {name: LHipYaw, type: revolute, nq: 1, nv: 1}
- {name: LHipRoll, type: revolute, nq: 1, nv: 1}
- {name: LHipPitch, type: revolute, nq: 1, nv: 1}
- {name: LKneePitch, type: revolute, nq: 1, nv: 1}
- {name: LAnklePitch, type: revolute, nq: 1, nv: 1}
- {name: LAnkleRoll, type: revolute, nq: 1, nv: 1}
- {name: RHipYaw, type: revolute, nq: 1, nv: 1}
- {name: RHipRoll, type: revolute, nq: 1, nv: 1}
- {name: RHipPitch, type: revolute, nq: 1, nv: 1}
- {name: RKneePitch, type: revolute, nq: 1, nv: 1}
- {name: RAnklePitch, type: revolute, nq: 1, nv: 1}
- {name: RAnkleRoll, type: revolute, nq: 1, nv: 1}
- {name: TrunkYaw, type: revolute, nq: 1, nv: 1}
- {name: LShoulderPitch, type: revolute, nq: 1, nv: 1}
- {name: LShoulderYaw, type: revolute, nq: 1, nv: 1}
- {name: LElbowRoll, type: revolute, nq: 1, nv: 1}
- {name: LElbowYaw, type: revolute, nq: 1, nv: 1}
- {name: LWristRoll, type: revolute, nq: 1, nv: 1}
- {name: LWristYaw, type: revolute, nq: 1, nv: 1}
- {name: LWristPitch, type: revolute, nq: 1, nv: 1}
- {name: LFinger21, type: revolute, nq: 1, nv: 1}
- {name: LFinger22, type: revolute, nq: 1, nv: 1}
- {name: LFinger23, type: revolute, nq: 1, nv: 1}
- {name: LFinger31, type: revolute, nq: 1, nv: 1}
- {name: LFinger32, type: revolute, nq: 1, nv: 1}
- {name: LFinger33, type: revolute, nq: 1, nv: 1}
- {name: LHand, type: revolute, nq: 1, nv: 1}
- {name: LFinger12, type: revolute, nq: 1, nv: 1}
- {name: LFinger13, type: revolute, nq: 1, nv: 1}
- {name: LThumb1, type: revolute, nq: 1, nv: 1}
- {name: LThumb2, type: revolute, nq: 1, nv: 1}
- {name: LThumb3, type: revolute, nq: 1, nv: 1}
- {name: NeckYaw, type: revolute, nq: 1, nv: 1}
- {name: NeckPitch, type: revolute, nq: 1, nv: 1}
- {name: HeadPitch, type: revolute, nq: 1, nv: 1}
- {name: HeadRoll, type: revolute, nq: 1, nv: 1}
- {name: RShoulderPitch, type: revolute, nq: 1, nv: 1}
- {name: RShoulderYaw, type: revolute, nq: 1, nv: 1}
- {name: RElbowRoll, type: revolute, nq: 1, nv: 1}
- {name: RElbowYaw, type: revolute, nq: 1, nv: 1}
- {name: RWristRoll, type: revolute, nq: 1, nv: 1}
- {name: RWristYaw, type: revolute, nq: 1, nv: 1}
- {name: RWristPitch, type: revolute, nq: 1, nv: 1}
- {name: RFinger21, type: revolute, nq: 1, nv: 1}
- {name: RFinger22, type: revolute, nq: 1, nv: 1}
- {name: RFinger23, type: revolute, nq: 1, nv: 1}
- {name: RFinger31, type: revolute, nq: 1, nv: 1}
- {name: RFinger32, type: revolute, nq: 1, nv: 1}
- {name: RFinger33, type: revolute, nq: 1, nv: 1}
- {name: RHand, type: revolute, nq: 1, nv: 1}
- {name: RFinger12, type: revolute, nq: 1, nv: 1}
- {name: RFinger13, type: revolute, nq: 1, nv: 1}
- {name: RThumb1, type: revolute, nq: 1, nv: 1}
- {name: RThumb2, type: revolute, nq: 1, nv: 1}
- {name: RThumb3, type: revolute, nq: 1, nv: 1}
identification:
  tol: 0.07
  samples: 128
  kinematic_only: false
  ignore_limits: false
  keep_gravity: false
  warnings: ['11 joints (LFinger12, LFinger13, LFinger21, LFinger22, LFinger23, LFinger31, LFinger32,
      LFinger33, LThumb1, LThumb2, LThumb3): mimics joint "LHand"; morphoid treats mimic joints as independent
      joints (pinocchio''s default), so the symmetries found hold for the unconstrained model', '11 joints
      (RFinger12, RFinger13, RFinger21, RFinger22, RFinger23, RFinger31, RFinger32, RFinger33, RThumb1,
      RThumb2, RThumb3): mimics joint "RHand"; morphoid treats mimic joints as independent joints (pinocchio''s
      default), so the symmetries found hold for the unconstrained model', 'joint "LHand": moves no mass
      (link "LFinger11Link" and everything below it are massless, so joints "LFinger12", "LFinger13" below
      it move none either); as mimic joints or their leaders they form a kinematic-only mechanism, which
      morphoid keeps, with zero rows in the mass matrix', 'joint "RHand": moves no mass (link "RFinger11Link"
      and everything below it are massless, so joints "RFinger12", "RFinger13" below it move none either);
      as mimic joints or their leaders they form a kinematic-only mechanism, which morphoid keeps, with
      zero rows in the mass matrix', 'joint "LFinger21": moves no mass (link "LFinger21Link" and everything
      below it are massless, so joints "LFinger22", "LFinger23" below it move none either); as mimic joints
      or their leaders they form a kinematic-only mechanism, which morphoid keeps, with zero rows in the
      mass matrix', 'joint "LFinger31": moves no mass (link "LFinger31Link" and everything below it are
      massless, so joints "LFinger32", "LFinger33" below it move none either); as mimic joints or their
      leaders they form a kinematic-only mechanism, which morphoid keeps, with zero rows in the mass matrix',
    'joint "LThumb1": moves no mass (link "LThumb1Link" and everything below it are massless, so joints
      "LThumb2", "LThumb3" below it move none either); as mimic joints or their leaders they form a kinematic-only
      mechanism, which morphoid keeps, with zero rows in the mass matrix', 'joint "RFinger21": moves no
      mass (link "RFinger21Link" and everything below it are massless, so joints "RFinger22", "RFinger23"
      below it move none either); as mimic joints or their leaders they form a kinematic-only mechanism,
      which morphoid keeps, with zero rows in the mass matrix', 'joint "RFinger31": moves no mass (link
      "RFinger31Link" and everything below it are massless, so joints "RFinger32", "RFinger33" below it
      move none either); as mimic joints or their leaders they form a kinematic-only mechanism, which
      morphoid keeps, with zero rows in the mass matrix', 'joint "RThumb1": moves no mass (link "RThumb1Link"
      and everything below it are massless, so joints "RThumb2", "RThumb3" below it move none either);
      as mimic joints or their leaders they form a kinematic-only mechanism, which morphoid keeps, with
      zero rows in the mass matrix']
branches:
- label: b1
  dof: 6
  instances: [LHipYaw, RHipYaw]
- label: b2
  dof: 43
  instances: [TrunkYaw]
body_classes:
- links: [base_link]
  mass: 4.16277
  principal_moments: [0.0214372, 0.238167, 0.241916]
- links: [LHipYawLink, RHipYawLink]
  mass: 0.49477
  principal_moments: [0.000622773, 0.00303668, 0.00347998]
- links: [LHipRollLink, RHipRollLink]
  mass: 0.6607
  principal_moments: [0.000509559, 0.00089862, 0.000935392]
- links: [LHipPitchLink, RHipPitchLink]
  mass: 4.33935
  principal_moments: [0.0121687, 0.132895, 0.133977]
- links: [LKneePitchLink, RKneePitchLink]
  mass: 2.61063
  principal_moments: [0.00398482, 0.054913, 0.0549663]
- links: [LAnklePitchLink, RAnklePitchLink]
  mass: 0.5008
  principal_moments: [0.000281451, 0.000429952, 0.000527665]
- links: [l_ankle, r_ankle]
  mass: 1.07155
  principal_moments: [0.00350696, 0.0147353, 0.0162129]
- links: [torso]
  mass: 9.9216
  principal_moments: [0.109983, 0.126906, 0.1299]
- links: [LShoulderPitchLink, RShoulderPitchLink]
  mass: 0.69402
  principal_moments: [0.000570572, 0.00194066, 0.00201011]
- links: [LShoulderYawLink]
  mass: 0.57151
  principal_moments: [0.000676406, 0.00656723, 0.00664554]
- links: [LElbowRollLink, RElbowRollLink]
  mass: 0.39848
  principal_moments: [0.000178995, 0.00077956, 0.00080433]
- links: [LElbowYawLink]
  mass: 0.31265
  principal_moments: [0.000346109, 0.0021103, 0.00212662]
- links: [LWristRollLink, RWristRollLink]
  mass: 0.17563
  principal_moments: [6.69755e-05, 0.000840586, 0.000851197]
- links: [LWristYawLink, RWristYawLink]
  mass: 0.07595
  principal_moments: [1.45399e-05, 3.81789e-05, 3.91908e-05]
- links: [l_wrist, r_wrist]
  mass: 0.16569
  principal_moments: [0.000109923, 0.00107926, 0.00115684]
- links: [LFinger21Link, LFinger22Link, LFinger23Link, LFinger31Link, LFinger32Link, LFinger33Link, LFinger11Link,
    LFinger12Link, LFinger13Link, LThumb1Link, LThumb2Link, LThumb3Link, RFinger21Link, RFinger22Link,
    RFinger23Link, RFinger31Link, RFinger32Link, RFinger33Link, RFinger11Link, RFinger12Link, RFinger13Link,
    RThumb1Link, RThumb2Link, RThumb3Link]
  mass: 0.0
  principal_moments: [0.0, 0.0, 0.0]
- links: [NeckYawLink]
  mass: 0.51016
  principal_moments: [0.000187962, 0.00122159, 0.00124608]
- links: [NeckPitchLink]
  mass: 0.23875
  principal_moments: [0.000232803, 0.000818444, 0.000871981]
- links: [HeadPitchLink]
  mass: 0.13981
  principal_moments: [3.86121e-05, 5.4113e-05, 7.25465e-05]
- links: [HeadRollLink]
  mass: 1.41282
  principal_moments: [0.00728935, 0.0149698, 0.0173232]
- links: [RShoulderYawLink]
  mass: 0.57151
  principal_moments: [0.00240317, 0.00242075, 0.00482392]
- links: [RElbowYawLink]
  mass: 0.31265
  principal_moments: [0.000735454, 0.000871158, 0.00160661]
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
        49, 50, 51, 52, 53, 54]
      sign: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
        1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      offset: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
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
      LHipYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LHipRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LHipPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LKneePitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LAnklePitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_ankle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RHipYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RHipRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RHipPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RKneePitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RAnklePitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_ankle: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      torso: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LShoulderPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      LShoulderYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LElbowRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LElbowYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LWristRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LWristYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      l_wrist: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger21Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger22Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger23Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger31Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger32Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger33Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger11Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger12Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LFinger13Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LThumb1Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LThumb2Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      LThumb3Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      NeckYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      NeckPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HeadPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      HeadRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RShoulderPitchLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0]
      RShoulderYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RElbowRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RElbowYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RWristRollLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RWristYawLink: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      r_wrist: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger21Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger22Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger23Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger31Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger32Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger33Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger11Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger12Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RFinger13Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RThumb1Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RThumb2Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      RThumb3Link: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    branch_permutations:
      b1: [0, 1]
      b2: [0]
ladder:
- tol: 0.0
  label: C1
  order: 1
  point_group: C1
  elements: [e]
  keeps_gravity: true
  broken_by: ''
- tol: 0.151
  label: C2
  order: 2
  point_group: Cs
  elements: [e, s_xz]
  keeps_gravity: true
  broken_by: RElbowYawLink rotational inertia (s_xz)
rejected:
- name: s_yz
  description: reflection through the yz-plane
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LHipYaw by 3.14 (600% of its range), RHipYaw by
    3.14 (600% of its range), TrunkYaw by 3.14 (200% of its range) (+2 more); limit residual 6 > 0.1;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.155
    momentum_linear: 0.00519
    momentum_angular: 0.0115
    composite_inertia: 0.00788
    gravity_torque: 0.00242
    com: 0.00244
    parameters: 0.83
  diagnosis:
  - source_link: l_ankle
    image_link: l_ankle
    quantity: CoM
    source_value: '[0.07856, 0.00603, -0.04513] m'
    image_value: '[0.07856, -0.00603, -0.04513] m'
    relative: 0.132818
    scaled: 0.0139669
    scale: L
    test: mass_matrix_js
    contribution: 0.0837
  - source_link: r_ankle
    image_link: r_ankle
    quantity: CoM
    source_value: '[0.07856, -0.00603, -0.04513] m'
    image_value: '[0.07856, 0.00603, -0.04513] m'
    relative: 0.132818
    scaled: 0.0139669
    scale: L
    test: mass_matrix_js
    contribution: 0.0668
  - source_link: RShoulderYawLink
    image_link: LShoulderYawLink
    quantity: rotational inertia
    source_value: izz 0.002406 kg m^2
    image_value: izz 0.006644 kg m^2
    relative: 0.830079
    scaled: 1.0223
    scale: its largest entry
  - source_link: RElbowYawLink
    image_link: LElbowYawLink
    quantity: rotational inertia
    source_value: izz 0.0007355 kg m^2
    image_value: izz 0.002111 kg m^2
    relative: 0.79263
    scaled: 0.976821
    scale: its largest entry
  - source_link: LShoulderYawLink
    image_link: RShoulderYawLink
    quantity: rotational inertia
    source_value: izz 0.006644 kg m^2
    image_value: izz 0.002406 kg m^2
    relative: 0.523534
    scaled: 0.738099
    scale: its largest entry
  - source_link: LElbowYawLink
    image_link: RElbowYawLink
    quantity: rotational inertia
    source_value: izz 0.002111 kg m^2
    image_value: izz 0.0007355 kg m^2
    relative: 0.517757
    scaled: 0.739821
    scale: its largest entry
  - source_link: LAnklePitchLink
    image_link: LAnklePitchLink
    quantity: CoM
    source_value: '[0.00059, -0.00051, 0.00038] m'
    image_value: '[0.00059, 0.00051, 0.00038] m'
    relative: 0.118128
    scaled: 0.00118128
    scale: L
  - source_link: RAnklePitchLink
    image_link: RAnklePitchLink
    quantity: CoM
    source_value: '[0.00059, 0.00051, 0.00038] m'
    image_value: '[0.00059, -0.00051, 0.00038] m'
    relative: 0.118128
    scaled: 0.00118128
    scale: L
  - source_link: base_link
    image_link: base_link
    quantity: CoM
    source_value: '[-0.00932, 0, -0.2119] m'
    image_value: '[0.00932, 0, -0.2119] m'
    relative: 0.0878811
    scaled: 0.0215873
    scale: L
- name: r180_z
  description: rotation by 180 deg about z
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: limits
  reason: 'maps the joint limits outside their ranges: LHipYaw by 3.14 (600% of its range), RHipYaw by
    3.14 (600% of its range), TrunkYaw by 3.14 (200% of its range) (+2 more); limit residual 6 > 0.1;
    --ignore-limits keeps it'
  residuals:
    mass_matrix_js: 0.0416
    momentum_linear: 0.00519
    momentum_angular: 0.0103
    composite_inertia: 0.00721
    gravity_torque: 0.00242
    com: 0.00244
    parameters: 0.133
  diagnosis:
  - source_link: l_ankle
    image_link: r_ankle
    quantity: CoM
    source_value: '[0.07856, -0.00603, -0.04513] m'
    image_value: '[0.07856, 0.00603, -0.04513] m'
    relative: 0.132818
    scaled: 0.0139669
    scale: L
    test: mass_matrix_js
    contribution: 0.983
  - source_link: r_ankle
    image_link: l_ankle
    quantity: CoM
    source_value: '[0.07856, 0.00603, -0.04513] m'
    image_value: '[0.07856, -0.00603, -0.04513] m'
    relative: 0.132818
    scaled: 0.0139669
    scale: L
  - source_link: LAnklePitchLink
    image_link: RAnklePitchLink
    quantity: CoM
    source_value: '[0.00059, 0.00051, 0.00038] m'
    image_value: '[0.00059, -0.00051, 0.00038] m'
    relative: 0.118128
    scaled: 0.00118128
    scale: L
  - source_link: RAnklePitchLink
    image_link: LAnklePitchLink
    quantity: CoM
    source_value: '[0.00059, -0.00051, 0.00038] m'
    image_value: '[0.00059, 0.00051, 0.00038] m'
    relative: 0.118128
    scaled: 0.00118128
    scale: L
  - source_link: base_link
    image_link: base_link
    quantity: CoM
    source_value: '[-0.00932, 0, -0.2119] m'
    image_value: '[0.00932, 0, -0.2119] m'
    relative: 0.0878811
    scaled: 0.0215873
    scale: L
- name: r180_y
  description: rotation by 180 deg about y
  R: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of LHipRoll through [0.0, 0.096, 0.2] m; nearest joint of
    the same type is LHipRoll, its line through [0.0, 0.096, -0.2] m'
  residuals: {}
  diagnosis: []
- name: r180_x
  description: rotation by 180 deg about x
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of LHipRoll through [0.0, -0.096, 0.2] m; nearest joint
    of the same type is RHipRoll, its line through [0.0, -0.096, -0.2] m'
  residuals: {}
  diagnosis: []
- name: s_xy
  description: reflection through the xy-plane
  R: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of LHipRoll through [0.0, 0.096, 0.2] m; nearest joint of
    the same type is LHipRoll, its line through [0.0, 0.096, -0.2] m'
  residuals: {}
  diagnosis: []
- name: i
  description: inversion through the base origin
  R: [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
  stage: kinematics
  reason: 'joint origin: R maps the axis line of LHipRoll through [0.0, -0.096, 0.2] m; nearest joint
    of the same type is RHipRoll, its line through [0.0, -0.096, -0.2] m'
  residuals: {}
  diagnosis: []
- name: s_xz
  description: reflection through the xz-plane
  R: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
  stage: dynamics
  reason: mass_matrix_js residual 0.151 > tol 0.07
  residuals:
    mass_matrix_js: 0.151
    momentum_linear: 0.0
    momentum_angular: 0.00513
    composite_inertia: 0.00185
    gravity_torque: 0.0
    com: 0.0
    parameters: 0.83
  diagnosis:
  - source_link: LElbowYawLink
    image_link: RElbowYawLink
    quantity: rotational inertia
    source_value: izz 0.002111 kg m^2
    image_value: izz 0.0007355 kg m^2
    relative: 0.517757
    scaled: 0.739821
    scale: its largest entry
    test: mass_matrix_js
    contribution: 0.407
  - source_link: RShoulderYawLink
    image_link: LShoulderYawLink
    quantity: rotational inertia
    source_value: izz 0.002406 kg m^2
    image_value: izz 0.006644 kg m^2
    relative: 0.830079
    scaled: 1.0223
    scale: its largest entry
  - source_link: RElbowYawLink
    image_link: LElbowYawLink
    quantity: rotational inertia
    source_value: izz 0.0007355 kg m^2
    image_value: izz 0.002111 kg m^2
    relative: 0.79263
    scaled: 0.976821
    scale: its largest entry
  - source_link: LShoulderYawLink
    image_link: RShoulderYawLink
    quantity: rotational inertia
    source_value: izz 0.006644 kg m^2
    image_value: izz 0.002406 kg m^2
    relative: 0.523534
    scaled: 0.738099
    scale: its largest entry
artifacts:
  representations: {file: romeo.symmetry.npz, sha256: 622c8fde1ab16d02c9a3be689fd26519e281f4858272dc5ce4d0edcf341d2b97}
