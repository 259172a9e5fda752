"""World-frame geometry of a robot at a configuration, from pinocchio's forward kinematics.

Index 0 of every array is the base body; index ``k + 1`` is the body of ``robot.joints[k]``.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from morphoid.robot.model import Robot


@dataclass(frozen=True)
class Pose:
    """Bodies and joints of a robot at one configuration, in the world frame."""

    masses: np.ndarray  # (nb,) [kg]
    coms: np.ndarray  # (nb, 3) [m]
    inertias: np.ndarray  # (nb, 3, 3) [kg m^2] about each body's CoM, world axes
    origins: np.ndarray  # (nb, 3) [m] joint origins (base: its frame origin)
    axes: np.ndarray  # (nb, 3) unit joint axes (base: zero)
    rotations: np.ndarray  # (nb, 3, 3) joint frame orientations


def body_ids(robot: Robot) -> list[int]:
    """Pinocchio joint ids of the bodies, base first."""
    return [robot.base_pin_id] + [j.pin_id for j in robot.joints]


def _body_constants(robot: Robot):
    """Masses, CoM levers and CoM inertias of the bodies in their joint frames (cached)."""
    cached = _CONSTANTS.get(robot)
    if cached is None:
        model = robot.model
        ids = body_ids(robot)
        masses = np.array([model.inertias[j].mass for j in ids])
        levers = np.array([model.inertias[j].lever for j in ids])
        local = np.array([model.inertias[j].inertia for j in ids])
        axes = np.array([np.zeros(3)] + [j.axis_local for j in robot.joints])
        cached = (ids, masses, levers, local, axes)
        _CONSTANTS[robot] = cached
    return cached


_CONSTANTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def pose(robot: Robot, q: np.ndarray, data: pin.Data | None = None) -> Pose:
    """Forward kinematics of every body at the full configuration ``q``."""
    model = robot.model
    data = data if data is not None else model.createData()
    pin.forwardKinematics(model, data, q)
    ids, masses, levers, local, axes_local = _body_constants(robot)
    H = np.array([data.oMi[j].homogeneous for j in ids])
    rotations, origins = H[:, :3, :3], H[:, :3, 3]
    coms = origins + np.einsum("kij,kj->ki", rotations, levers)
    inertias = rotations @ local @ rotations.transpose(0, 2, 1)
    axes = np.einsum("kij,kj->ki", rotations, axes_local)
    return Pose(masses, coms, inertias, origins, axes, rotations)


def joint_anchors(robot: Robot, p: Pose) -> np.ndarray:
    """(nb, 3) [m] a point on every joint's axis line that does not depend on where its origin is written.

    A 1-dof joint is a line: sliding its origin along its own axis and moving the child frame back
    describes the same robot, and real descriptions do this freely. The anchor of joint k is the
    point of its line closest to its parent's anchor; the base's (index 0) is its frame origin.
    Anchors are built from lines only, so an isometry R fixing the base origin maps anchors onto
    anchors, and turning a joint about its axis turns every anchor below it with the bodies.
    """
    # o + a (a . (parent - o)) on Python floats: the same products and sums, in numpy's order
    # (its 3-vector dot adds left to right), without an array operation per joint
    origins, axes = p.origins.tolist(), p.axes.tolist()
    anchors = [origins[0]]
    for k, joint in enumerate(robot.joints):
        (o0, o1, o2), (a0, a1, a2) = origins[k + 1], axes[k + 1]
        x0, x1, x2 = anchors[joint.parent + 1]
        t = a0 * (x0 - o0) + a1 * (x1 - o1) + a2 * (x2 - o2)
        anchors.append([o0 + a0 * t, o1 + a1 * t, o2 + a2 * t])
    return np.array(anchors, dtype=float).reshape(p.origins.shape)


def length_scale(robot: Robot, neutral_pose: Pose | None = None) -> float:
    """Characteristic size L [m]: the largest distance of a joint or CoM from the base origin."""
    p = neutral_pose if neutral_pose is not None else pose(robot, robot.neutral())
    extent = max(np.linalg.norm(p.coms, axis=1).max(), np.linalg.norm(p.origins, axis=1).max())
    return float(max(extent, 1e-3))


def rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix by ``angle`` [rad] about the unit ``axis`` (Rodrigues)."""
    return pin.AngleAxis(angle, np.asarray(axis, dtype=float)).matrix()
