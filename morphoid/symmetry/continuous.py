"""The continuous symmetry of a fixed-base robot whose whole mechanism turns about its first joint.

When a fixed base carries exactly one moving joint, revolute or continuous, whose axis line
passes through the base origin, and every other joint descends from it, then turning the robot
by any angle theta about that axis is the joint-space action ``q_1 -> q_1 + theta`` (identity on
the other joints): the kinetic energy does not depend on q_1, and the base's own parameters enter
nothing. So G contains SO(2) about the axis; the discrete elements found (r180_z with offset pi
on the first joint) are members of it. Gravity is kept when the axis is vertical; a revolute
joint's range is kept only by a full turn.
"""

from __future__ import annotations

import numpy as np

from morphoid._numerics import wrap_angle
from morphoid.robot.model import CONTINUOUS, REVOLUTE, Robot
from morphoid.symmetry.group import ContinuousSymmetry

__all__ = ["ContinuousSymmetry", "continuous_symmetry"]

LINE_TOL = 1e-9  # [m per m of L]: distance of the axis line from the base origin
AXIS_TOL = 1e-9  # [-]: direction comparisons of unit vectors
OFFSET_TOL = 1e-9  # [rad]


def continuous_symmetry(robot: Robot, elements, L: float) -> ContinuousSymmetry | None:
    """The SO(2) of a fixed-base robot turning about its first joint, or None.

    ``elements`` are the discrete group's :class:`~morphoid.symmetry.elements.SymmetryElement` s; those that are
    proper rotations about the axis acting as a pure offset on the first joint are its members.
    """
    if robot.floating_base or not robot.joints:
        return None
    roots = [k for k, j in enumerate(robot.joints) if j.parent == -1]
    if len(roots) != 1:
        return None
    first = robot.joints[roots[0]]
    if first.type not in (REVOLUTE, CONTINUOUS):
        return None
    placement = robot.model.jointPlacements[first.pin_id]  # parent is the fixed base (universe)
    axis = placement.rotation @ np.asarray(first.axis_local, dtype=float)
    axis = axis / np.linalg.norm(axis)
    point = np.asarray(placement.translation, dtype=float)
    if np.linalg.norm(point - axis * (point @ axis)) > LINE_TOL * max(L, 1.0):
        return None
    if axis[np.argmax(np.abs(axis))] < 0:
        axis = -axis
    axis = np.where(np.abs(axis) < AXIS_TOL, 0.0, axis)  # CAD noise: [2e-13, 0, 1] is the z axis
    keeps_gravity = bool(np.linalg.norm(np.cross(axis, [0.0, 0.0, 1.0])) <= AXIS_TOL)
    keeps_limits = first.type == CONTINUOUS or (first.upper - first.lower) >= 2 * np.pi - OFFSET_TOL
    members = tuple(e.name for e in elements[1:] if _is_member(e, axis, roots[0]))
    x, y, z = (float(v) for v in axis)
    return ContinuousSymmetry("SO(2)", first.name, (x, y, z), keeps_gravity,
                              bool(keeps_limits), members)


def _is_member(element, axis: np.ndarray, first: int) -> bool:
    """A proper rotation about ``axis`` whose action only turns the first joint by its angle."""
    R = np.asarray(element.R, dtype=float)
    if np.linalg.det(R) < 0 or np.linalg.norm(R @ axis - axis) > AXIS_TOL:
        return False
    action = element.action
    n = len(action.perm)
    if list(action.perm) != list(range(n)) or np.any(np.asarray(action.sign) != 1):
        return False
    offsets = np.asarray(action.offset, dtype=float)
    if np.any(np.abs(np.delete(offsets, first)) > OFFSET_TOL):
        return False
    # The angle of R about the axis (right-handed) must be the offset, modulo a full turn.
    u = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    angle = np.arctan2(np.cross(u, R @ u) @ axis, u @ (R @ u))
    return bool(abs(wrap_angle(offsets[first] - angle)) <= 1e-6)
