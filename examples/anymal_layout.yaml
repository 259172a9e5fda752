# The layout of the README (section RL training): Isaac Lab's ANYmal joint order and policy terms.
joint_order: [LF_HAA, LH_HAA, RF_HAA, RH_HAA, LF_HFE, LH_HFE, RF_HFE, RH_HFE, LF_KFE, LH_KFE, RF_KFE, RH_KFE]
default_joint_pos: {LF_HFE: 0.4, LH_HFE: -0.4, RF_HFE: 0.4, RH_HFE: -0.4,
                    LF_KFE: -0.8, LH_KFE: 0.8, RF_KFE: -0.8, RH_KFE: 0.8}   # joint_pos terms are q - default
groups:
  policy:
    - {term: base_lin_vel, rep: R3}
    - {term: base_ang_vel, rep: R3_pseudo}
    - {term: projected_gravity, rep: R3}
    - {term: velocity_commands, rep: planar_command}        # (vx, vy, wz)
    - {term: joint_pos, rep: Q_js}                          # in joint_order, relative to default_joint_pos
    - {term: joint_vel, rep: TqQ_js}
    - {term: actions, rep: TqQ_js}
    - {term: height_scan, rep: grid, shape: [11, 17], axes: [y, x]}
actions: {rep: TqQ_js}
