"""MuJoCo's ``qpos``/``qvel``/``qfrc`` conventions and pinocchio's, for a robot read from MJCF.

Joint order: pinocchio reads an MJCF file's bodies depth first in document order, as MuJoCo does,
so the hinge and slide coordinates agree one for one. They differ on the free joint only:

- ``qpos[3:7]`` is the base quaternion ``w x y z``; pinocchio's ``q[3:7]`` is ``x y z w``;
- ``qvel[0:3]`` is the base origin's linear velocity in the world frame, ``qvel[3:6]`` the angular
  velocity in the base frame; pinocchio's ``v[0:6]`` is the base twist in the base frame, so
  ``v[0:3] = R^T qvel[0:3]`` (``R`` the base orientation) and ``v[3:6] = qvel[3:6]``;
- generalized forces are dual to velocities (``qfrc . qvel`` is the power): ``tau[0:3] = R^T
  qfrc[0:3]``.

A ball joint's quaternion is ``w x y z`` in qpos and ``x y z w`` in q, in full and in joint-space
vectors alike; its velocity is the angular velocity in the child frame in both.

The one module for these conventions (``QPOS_ORDERS`` names them), used two ways: ``decompose``
converts MuJoCo data to pinocchio's (:func:`from_mujoco`, velocities turned into the base frame),
while ``augment`` keeps the data as recorded and writes the representation in MuJoCo's coordinates
instead (:func:`mujoco_quaternions`: quaternions reordered; velocities need nothing there, as the
group turns the free joint's by R in either frame).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from morphoid.errors import UsageError
from morphoid.reps.representations import Representation
from morphoid.robot.model import Robot

__all__ = ["QPOS_ORDERS", "from_mujoco", "mujoco_quaternions", "to_mujoco", "trajectory_from_mujoco"]

QPOS_ORDERS = ("pinocchio", "mujoco")


def mujoco_quaternions(rep: Representation) -> Representation:
    """``rep`` with every quaternion written w x y z (MuJoCo's qpos) instead of x y z w.

    A quaternion is a run of coordinates named ``qx, qy, qz, qw`` (``quat``) or ``<joint>.qx``..
    ``<joint>.qw`` (a ball joint in ``Q_js``); with P the reordering, the matrices become
    P rho P^T and the offsets P b. MuJoCo's velocities need nothing: a ball joint's angular
    velocity is in its child frame in both, and the free joint's turns by R whether it is written
    in the world frame or in the base frame.
    """
    names, order, k = list(rep.coordinates), list(range(rep.dim)), 0
    while k + 4 <= len(names):
        run = names[k:k + 4]
        stem = run[0][:-2]
        if run == [f"{stem}q{c}" for c in "xyzw"] and (not stem or stem.endswith(".")):
            order[k:k + 4] = [k + 3, k, k + 1, k + 2]
            k += 4
        else:
            k += 1
    if order == list(range(rep.dim)):
        return rep
    return dataclasses.replace(rep, matrices=rep.matrices[:, order][:, :, order],
                               offsets=rep.offsets[:, order], periodic=rep.periodic[order],
                               coordinates=tuple(names[i] for i in order),
                               owners=tuple(rep.owners[i] for i in order))


def _rotations(quat_xyzw: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotation matrices of unit quaternions x y z w (normalized here)."""
    q = quat_xyzw / np.linalg.norm(quat_xyzw, axis=1, keepdims=True)
    x, y, z, w = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def _check(robot: Robot) -> None:
    if robot.source_format != "mjcf":
        raise UsageError(f"{robot.source}: data in MuJoCo's order needs the robot's MJCF file (MuJoCo's "
                         "joint order is the MJCF file's); load the robot from its .xml")


def from_mujoco(robot: Robot, q, v=None, tau=None):
    """(q, v, tau) in pinocchio's conventions from MuJoCo's (N x nq, N x nv; None passes through).

    Only full vectors of a floating-base robot change; joint-space ones are the same in both.
    """
    return _convert(robot, q, v, tau, to_pinocchio=True)


def to_mujoco(robot: Robot, q, v=None, tau=None):
    """The inverse of :func:`from_mujoco`."""
    return _convert(robot, q, v, tau, to_pinocchio=False)


def _convert(robot: Robot, q, v, tau, *, to_pinocchio: bool):
    _check(robot)
    q = np.array(q, dtype=float, ndmin=2)
    v = None if v is None else np.array(v, dtype=float, ndmin=2)
    tau = None if tau is None else np.array(tau, dtype=float, ndmin=2)
    model = robot.model
    _reorder_balls(robot, q, to_pinocchio)
    if not robot.floating_base:
        return q, v, tau
    q_full = q.shape[1] == model.nq
    base_rows = [x for x in (v, tau) if x is not None and x.shape[1] == model.nv]
    if base_rows and not q_full:
        raise UsageError("data in MuJoCo's order: the free joint's velocity or force is in MuJoCo's "
                         "world frame; give the full qpos (with the base quaternion) to convert it")
    if not q_full:
        return q, v, tau
    if to_pinocchio:
        q[:, 3:7] = q[:, [4, 5, 6, 3]]
    rot = _rotations(q[:, 3:7])
    for x in base_rows:  # world -> base frame (R^T), or back (R)
        x[:, 0:3] = np.einsum("nji,nj->ni" if to_pinocchio else "nij,nj->ni", rot, x[:, 0:3])
    if not to_pinocchio:
        q[:, 3:7] = q[:, [6, 3, 4, 5]]
    return q, v, tau


def _reorder_balls(robot: Robot, q: np.ndarray, to_pinocchio: bool) -> None:
    """Ball-joint quaternions w x y z -> x y z w (or back), in place, in full or joint-space q."""
    if q.shape[1] not in (robot.model.nq, robot.nq_js):
        return  # not a configuration of this robot: the reader says what fits
    shift = 0 if q.shape[1] == robot.model.nq else robot.q_js_offset()
    order = [1, 2, 3, 0] if to_pinocchio else [3, 0, 1, 2]
    for joint in robot.joints:
        if joint.type == "ball":
            at = joint.idx_q - shift + np.array(order)
            q[:, joint.idx_q - shift:joint.idx_q - shift + 4] = q[:, at]


def trajectory_from_mujoco(robot: Robot, trajectory):
    """A :class:`~morphoid.io.trajectory.Trajectory` read in MuJoCo's conventions, in pinocchio's."""
    q, v, tau = from_mujoco(robot, trajectory.q, trajectory.v, trajectory.tau)
    return dataclasses.replace(trajectory, q=q, v=v, tau=tau)
