"""How a symmetry element g = (R, joint action) acts on configurations, velocities and matrices.

Joint space (spec convention): (g.q)_i = sign_i q[perm_i] + offset_i and (g.v)_i = sign_i v[perm_i].
A continuous joint is stored by pinocchio as (cos t, sin t); the action t -> s t + o is then the
2x2 block [[cos o, -s sin o], [sin o, s cos o]] applied to the (cos, sin) pair of the source joint.
A ball joint i carries a rotation B_i instead of a sign (``JointAction.balls``): its angular
velocity maps by B_i (a 3x3 block of rho), its rotation Q by B_i Q B_i^T, which on the quaternion
(x, y, z, w) is linear: the vector part turns by B_i, w stays (the 4x4 block diag(B_i, 1)).

Floating base (X_B -> X_g X_B X_g^-1 with X_g = (R, 0)): position p -> R p, orientation
R_B -> R R_B R^T, and in the base frame the linear velocity maps by R and the angular velocity,
a pseudo-vector, by det(R) R. The environment (gravity) is transformed with the robot.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from morphoid.robot.model import BALL, CONTINUOUS, Joint, JointInfo, Robot
from morphoid.symmetry.group import JointAction


def signed_permutation(action: JointAction) -> np.ndarray:
    """rho_TqQ(g): the (nv_js, nv_js) matrix with (rho v)_i = sign_i v[perm_i].

    A ball joint i (in ``action.balls``) has three velocity coordinates and the block B_i.
    """
    n = len(action.perm)
    if not action.balls:
        rho = np.zeros((n, n))
        rho[np.arange(n), action.perm] = action.sign
        return rho
    starts = np.cumsum([0] + [3 if i in action.balls else 1 for i in range(n)])
    rho = np.zeros((starts[-1], starts[-1]))
    for i in range(n):
        r, c = starts[i], starts[int(action.perm[i])]
        if i in action.balls:
            rho[r:r + 3, c:c + 3] = action.balls[i]
        else:
            rho[r, c] = action.sign[i]
    return rho


def joint_space_affine(joints: Sequence[Joint | JointInfo], action: JointAction) -> tuple[np.ndarray, np.ndarray]:
    """(A, b) with g.q_js = A q_js + b on pinocchio's joint-space coordinates (nq_js).

    ``joints`` in pinocchio order: a Robot's ``joints`` or a spec's ``RobotInfo.joints`` (only
    ``type`` and ``nq`` are read), so a spec loaded without its robot acts on q too.
    """
    starts = np.cumsum([0] + [int(j.nq) for j in joints])
    A, b = np.zeros((starts[-1], starts[-1])), np.zeros(starts[-1])
    for i, joint in enumerate(joints):
        src, s, o = int(action.perm[i]), float(action.sign[i]), float(action.offset[i])
        r, c = starts[i], starts[src]
        if joint.type == BALL:
            A[r:r + 3, c:c + 3], A[r + 3, c + 3] = action.balls[i], 1.0
        elif joint.type == CONTINUOUS:
            A[r:r + 2, c:c + 2] = [[np.cos(o), -s * np.sin(o)], [np.sin(o), s * np.cos(o)]]
        else:
            A[r, c], b[r] = s, o
    return A, b


def velocity_rep(robot: Robot, R: np.ndarray, action: JointAction) -> np.ndarray:
    """rho(g) on the full generalized velocity (nv): base twist in the base frame, then joints."""
    rho_js = signed_permutation(action)
    if not robot.floating_base:
        return rho_js
    n = len(rho_js)
    rho = np.zeros((6 + n, 6 + n))
    rho[:3, :3], rho[3:6, 3:6], rho[6:, 6:] = R, np.linalg.det(R) * R, rho_js
    return rho


def act_q(robot: Robot, R: np.ndarray, action: JointAction, q: np.ndarray) -> np.ndarray:
    """g.q on full configurations; ``q`` is (nq,) or (N, nq)."""
    q = np.asarray(q, dtype=float)
    single = q.ndim == 1
    q = np.atleast_2d(q)
    out = np.empty_like(q)
    start = robot.q_js_offset()
    A, b = joint_space_affine(robot.joints, action)
    out[:, start:] = q[:, start:] @ A.T + b
    if robot.floating_base:
        out[:, :3] = q[:, :3] @ R.T
        for n in range(len(q)):
            rot = pin.Quaternion(q[n, 6], *q[n, 3:6]).normalized().matrix()
            quat = pin.Quaternion(R @ rot @ R.T)
            out[n, 3:7] = [quat.x, quat.y, quat.z, quat.w]
    return out[0] if single else out

