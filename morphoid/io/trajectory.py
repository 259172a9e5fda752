"""Recorded trajectories: arrays ``q``, ``v``, ``tau``, ``t`` / ``dt`` checked against a robot.

Rows are samples. ``q`` is the full configuration (T, nq): base position, base quaternion
(x, y, z, w), then the joints in pinocchio order, or the joint positions alone (T, nq_js), a
continuous joint as (cos, sin). ``v`` and ``tau`` are (T, nv) or (T, nv_js). Angles in radians,
lengths in metres, ``t`` in seconds. Every problem is a :class:`~morphoid.io.arrays.DataError`
that names the file, the array and what was expected.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from morphoid.errors import DataError
from morphoid.io.arrays import finite_rows, joint_columns, load_arrays, require
from morphoid.io.rosbag import is_bag
from morphoid.robot.model import PRISMATIC, Robot

JOINT_NAMES = "joint_names"  # the NPZ array naming the file's joint columns, in order
QUATERNION_TOL = 1e-3  # |‖quat‖ - 1| beyond this: the columns are not a unit quaternion


@dataclass(frozen=True)
class TrajectoryKeys:
    """Array names in the file (``decompose --q NAME`` and the like)."""

    q: str = "q"
    v: str = "v"
    tau: str = "tau"
    t: str = "t"
    dt: str = "dt"


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A checked trajectory of N samples; ``*_full`` says whether the base columns are present.

    ``v`` is None only when it is derived later; ``dropped`` holds the indices of rows removed
    for NaN or inf (``--drop-nan``), ``notes`` what the reader assumed.
    """

    source: str
    q: np.ndarray
    q_full: bool
    v: np.ndarray
    v_full: bool
    tau: np.ndarray | None = None
    tau_full: bool = False
    t: np.ndarray | None = None
    dt: float | None = None
    dropped: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    notes: tuple[str, ...] = ()

    @property
    def samples(self) -> int:
        """N."""
        return len(self.q)


def read_trajectory(path: str | Path, robot: Robot, keys: TrajectoryKeys = TrajectoryKeys(),
                    required: tuple[str, ...] = (), drop_nan: bool = False, topic: str | None = None,
                    joint_names: Sequence[str] | None = None, base_topic: str | None = None) -> Trajectory:
    """Read an ``.npz`` (no pickles) or ``.csv`` trajectory, or a ROS bag, and check it against ``robot``.

    ``required`` lists the roles (``"v"``, ``"tau"``, ...) whose key the user named, so a missing
    one is an error rather than an absent optional array. A ROS bag (:func:`morphoid.io.rosbag.is_bag`)
    is read from its JointState ``topic`` (the only one when None), joints mapped by name, with the
    header stamps as ``t``; its joint-space columns make a joint-space trajectory, or, with the
    ``nav_msgs/Odometry`` ``base_topic`` of a floating-base robot, the full state.

    Joints by name: ``joint_names`` (else the file's ``joint_names`` array) is the order of the
    joint columns of q, v and tau in the file; CSV columns (or NPZ arrays) ``q_<joint>``,
    ``v_<joint>``, ``tau_<joint>``, one per joint of the robot, make q, v and tau in the robot's
    order. Either way :func:`~morphoid.io.arrays.joint_columns` maps them.
    """
    if is_bag(path):
        return bag_trajectory(path, robot, topic, drop_nan, base_topic)
    if topic is not None:
        raise DataError(f"{path}: topic={topic!r} is for ROS bags; this file is read as arrays")
    arrays = load_arrays(path)
    names = joint_names
    if names is None and JOINT_NAMES in arrays:
        names = [str(x) for x in np.asarray(arrays[JOINT_NAMES]).ravel()]
    found = {}
    for role in ("q", "v", "tau", "t", "dt"):
        key = getattr(keys, role)
        per_joint = [f"{key}_{j.name}" for j in robot.joints]
        if role in ("q", "v", "tau") and key not in arrays and all(k in arrays for k in per_joint):
            found[role] = np.column_stack([require(arrays, k, path, "") for k in per_joint])  # named columns
        elif role == "q" or role in required or key in arrays:
            found[role] = require(arrays, key, path, f"TrajectoryKeys({role}=NAME)")
    return trajectory_from_arrays(robot, **found, source=str(path), keys=keys, drop_nan=drop_nan,
                                  joint_names=names)


def trajectory_from_arrays(robot: Robot, q, v=None, tau=None, t=None, dt=None, *, source: str = "<arrays>",
                           keys: TrajectoryKeys = TrajectoryKeys(), drop_nan: bool = False,
                           joint_names: Sequence[str] | None = None) -> Trajectory:
    """Check shapes, lengths, NaN rows, quaternions and time stamps; derive v from q if needed.

    A continuous joint's position is its (cos, sin) pair or its plain angle (one column); which
    was read is noted. ``joint_names``: the order of the joint columns in q, v and tau, mapped
    onto the robot's by name (:func:`~morphoid.io.arrays.joint_columns`).
    """
    if q is None:
        raise DataError(f"{source}: no configurations '{keys.q}': the mass matrix M(q) needs them")
    notes = []
    q = np.asarray(q, dtype=float)
    order = None if joint_names is None else joint_columns(joint_names, [j.name for j in robot.joints], source)
    q, angles = _continuous_angles(robot, q, order)
    q, q_full = _columns(robot, q, keys.q, source, "q")
    continuous = [j.name for j in robot.joints if j.nq == 2]
    if continuous:
        notes.append(f"'{keys.q}': continuous joint{'s' * (len(continuous) > 1)} {', '.join(continuous)} read as "
                     + ("plain angles [rad], one column each" if angles else "(cos, sin) pairs"))
    if order is not None:
        notes.append(f"joint columns mapped by name onto the robot's order ({len(order)} joints)")
    n = len(q)
    given = {"q": q}
    v_full = tau_full = False
    if v is not None:
        v, v_full = _columns(robot, _reorder(robot, np.asarray(v, dtype=float), order, "v"), keys.v, source, "v")
        given["v"] = v
    if tau is not None:
        tau, tau_full = _columns(robot, _reorder(robot, np.asarray(tau, dtype=float), order, "v"), keys.tau, source,
                                 "v")
        given["tau"] = tau
    if t is not None:
        t = np.asarray(t, dtype=float)
        if t.ndim == 2 and t.shape[1] == 1:
            t = t[:, 0]
        if t.ndim != 1:
            raise DataError(f"{source}: '{keys.t}' has shape {t.shape}; expected (T,): one time stamp [s] per sample")
        given["t"] = t
    for role, x in given.items():
        if len(x) != n:
            raise DataError(f"{source}: '{getattr(keys, role)}' has {len(x)} samples but '{keys.q}' has {n}; "
                            "every array needs one row per sample")
    keep = np.ones(n, dtype=bool)
    for role, x in given.items():
        keep &= finite_rows(x, getattr(keys, role), source, drop_nan)
    dropped = np.flatnonzero(~keep)
    if len(dropped):
        first = ", ".join(str(r) for r in dropped[:5])
        notes.append(f"dropped {len(dropped)} row(s) with NaN or inf (first: {first})")
        q, v, tau, t = (None if x is None else x[keep] for x in (q, v, tau, t))
    if len(q) == 0:
        left = " left after dropping the rows with NaN or inf" if len(dropped) else ""
        raise DataError(f"{source}: no samples{left}")
    if q_full and robot.floating_base:
        _check_quaternions(q, keys.q, source)
    if t is not None and len(t) > 1 and np.any(np.diff(t) <= 0):
        bad = int(np.flatnonzero(np.diff(t) <= 0)[0]) + 1
        raise DataError(f"{source}: '{keys.t}' is not strictly increasing (row {bad}: {t[bad]:g} s after "
                        f"{t[bad - 1]:g} s); sort the samples or drop the repeated ones")
    dt = _time_step(dt, keys.dt, source)
    if t is not None and dt is not None:
        notes.append(f"both '{keys.t}' and '{keys.dt}' given: integrating over '{keys.t}'")
        dt = None
    if v is None:
        if t is None and dt is None:
            raise DataError(f"{source}: no velocities '{keys.v}' and no time stamps ('{keys.t}' or '{keys.dt}'); "
                            "the kinetic energy needs v: add it (TrajectoryKeys(v=NAME)), or time stamps to "
                            "derive v from q")
        if len(q) < 2:
            raise DataError(f"{source}: one sample, no '{keys.v}': deriving v from q needs at least two samples")
        angles = np.unwrap(joint_angles(robot, joint_positions(robot, q, q_full)), axis=0)
        v = np.gradient(angles, t if t is not None else dt, axis=0)
        v_full = False
        notes.append(f"no '{keys.v}': joint velocities derived from q by central differences"
                     + (" (base velocity unknown: joint-space kinetic energy only)" if robot.floating_base else ""))
    return Trajectory(source, q, q_full, v, v_full, tau, tau_full, t, dt, dropped, tuple(notes))


def full_configuration(robot: Robot, q: np.ndarray, is_full: bool) -> np.ndarray:
    """(n, nq) configurations: the base at the identity when only joints are given, unit quaternions."""
    if is_full:
        if not robot.floating_base:
            return q
        out = np.array(q, dtype=float)
        out[:, 3:7] /= np.linalg.norm(out[:, 3:7], axis=1, keepdims=True)
        return out
    out = np.tile(robot.neutral(), (len(q), 1))
    out[:, robot.q_js_offset():] = q
    return out


def joint_positions(robot: Robot, q: np.ndarray, is_full: bool) -> np.ndarray:
    """(n, nq_js): the joint coordinates of configurations given full or joint-space."""
    return q[:, robot.q_js_offset():] if is_full else q


def joint_angles(robot: Robot, q_js: np.ndarray) -> np.ndarray:
    """(n, nv_js): one coordinate per joint, a continuous joint's (cos, sin) as its angle [rad]."""
    out = np.empty((len(q_js), robot.n_js))
    start = 0
    for i, joint in enumerate(robot.joints):
        if joint.nq == 2:
            out[:, i] = np.arctan2(q_js[:, start + 1], q_js[:, start])
        else:
            out[:, i] = q_js[:, start]
        start += joint.nq
    return out


def periodic_joints(robot: Robot) -> np.ndarray:
    """Which joint coordinates are angles (compared modulo 2 pi)."""
    return np.array([j.type != PRISMATIC for j in robot.joints], dtype=bool)


def _columns(robot: Robot, x: np.ndarray, key: str, source: str, kind: str) -> tuple[np.ndarray, bool]:
    """``x`` as (T, columns) and whether it holds the base columns; else a DataError saying what fits."""
    m = robot.model
    full, joints = (m.nq, robot.nq_js) if kind == "q" else (m.nv, robot.n_js)
    if x.ndim == 1 and joints == 1:
        x = x[:, None]
    if x.ndim == 2 and x.shape[1] in (full, joints):
        return x, x.shape[1] == full
    n = robot.n_js
    continuous = any(j.nq == 2 for j in robot.joints)
    if kind == "q":
        base = "base position xyz, quaternion xyzw, then " if robot.floating_base else ""
        js = f"the {n} joint positions in pinocchio order" + (", continuous joints as (cos, sin)" if continuous else "")
        what = f"(T, {full}): {base}{js}"
        alone = f", or (T, {joints}): the joint positions alone" if robot.floating_base else ""
    else:
        base = "base twist (linear, angular, base frame), then " if robot.floating_base else ""
        what = f"(T, {full}): {base}one value per joint ({n}, pinocchio order)"
        alone = f", or (T, {joints}): the joints alone" if robot.floating_base else ""
    got = f"shape {x.shape}" if x.ndim != 2 else f"{x.shape[1]} columns"
    raise DataError(f"{source}: '{key}' has {got}; {robot.name} takes {what}{alone}")


def _check_quaternions(q: np.ndarray, key: str, source: str) -> None:
    norms = np.linalg.norm(q[:, 3:7], axis=1)
    bad = np.flatnonzero(np.abs(norms - 1.0) > QUATERNION_TOL)
    if len(bad):
        first = ", ".join(str(r) for r in bad[:5])
        raise DataError(f"{source}: '{key}' columns 3:7 (the base quaternion x, y, z, w) are not of unit norm in "
                        f"{len(bad)} row(s) (first: {first}; norm {norms[bad[0]]:.4g}); check the column order")


def _time_step(dt, key: str, source: str) -> float | None:
    if dt is None:
        return None
    values = np.asarray(dt, dtype=float).ravel()
    if values.size != 1 or not np.isfinite(values[0]) or values[0] <= 0:
        got = f"{values.size} values" if values.size != 1 else f"{values[0]:g}"
        raise DataError(f"{source}: '{key}' must be one positive time step [s] (a scalar; got {got}); "
                        "for uneven sampling give time stamps 't' instead")
    return float(values[0])


def bag_trajectory(path: str | Path, robot: Robot, topic: str | None = None, drop_nan: bool = False,
                   base_topic: str | None = None) -> Trajectory:
    """The trajectory of a ROS bag's JointState topic (see :mod:`morphoid.io.rosbag`).

    Joint space alone, or with ``base_topic`` (``nav_msgs/Odometry``, interpolated at the joint
    states' stamps) the full state ``q = (p, quat xyzw, q_js)``, ``v = (v_B, w_B, v_js)`` in the base
    frame; torques stay joint-space (a JointState has no base wrench).
    """
    from morphoid.io.rosbag import joint_space_arrays, read_base_states, read_joint_states

    states = read_joint_states(path, topic)
    joints = tuple((j.name, j.type, j.nq, j.nv) for j in robot.joints)
    arrays = joint_space_arrays(states, joints)
    if "q_js" not in arrays:
        raise DataError(f"{path}: topic {states.topic} carries no positions; decompose needs JointState.position")
    q, v = arrays["q_js"], arrays.get("v_js")
    note = f"read {states.samples} JointState messages of {states.topic}, joints mapped by name"
    if base_topic is not None:
        if not robot.floating_base:
            raise DataError(f"{path}: base_topic={base_topic!r} is for a floating-base robot; {robot.name} has a "
                            "fixed base")
        if v is None:
            raise DataError(f"{path}: topic {states.topic} carries no velocities; the full state needs them")
        base = read_base_states(path, base_topic, states.stamps)
        q = np.column_stack([base.position, base.quaternion, q])
        v = np.column_stack([base.linear, base.angular, v])
        note += f"; the floating base from {base_topic} (Odometry, interpolated at the joint states' stamps)"
    trajectory = trajectory_from_arrays(robot, q, v, arrays.get("tau"),
                                        t=states.t if states.samples > 1 else None, source=f"{path}:{states.topic}",
                                        drop_nan=drop_nan)
    return dataclasses.replace(trajectory, notes=(*trajectory.notes, note))



def _joint_widths(robot: Robot, kind: str, angles: bool = False) -> list[int]:
    if kind == "v":
        return [j.nv for j in robot.joints]
    return [1 if (angles and j.nq == 2) else j.nq for j in robot.joints]


def _reorder(robot: Robot, x: np.ndarray, order: np.ndarray | None, kind: str, angles: bool = False) -> np.ndarray:
    """The joint columns of ``x`` (the last ones) from the file's joint order into the robot's."""
    if order is None or x.ndim != 2:
        return x
    widths = _joint_widths(robot, kind, angles)
    if x.shape[1] < sum(widths):
        return x  # _columns says what fits
    head = x.shape[1] - sum(widths)
    file_widths = [widths[i] for i in np.argsort(order)]  # the robot's joint i is the file's order[i]-th
    file_starts = head + np.cumsum([0, *file_widths])
    blocks = [x[:, :head]] + [x[:, file_starts[k]:file_starts[k] + widths[i]] for i, k in enumerate(order)]
    return np.concatenate(blocks, axis=1)


def _continuous_angles(robot: Robot, q: np.ndarray, order: np.ndarray | None) -> tuple[np.ndarray, bool]:
    """``q`` with continuous joints as (cos, sin), whether they came as plain angles; joints reordered.

    Plain angles are read when the width fits one column per joint and not the (cos, sin) layout.
    """
    width = q.shape[1] if q.ndim == 2 else None
    head = robot.q_js_offset()
    one_per_joint = sum(_joint_widths(robot, "q", True))
    pairs = robot.nq_js
    angles = (width is not None and one_per_joint != pairs
              and width in (one_per_joint, head + one_per_joint) and width not in (pairs, head + pairs))
    q = _reorder(robot, q, order, "q", angles)
    if not angles:
        return q, False
    base = width - one_per_joint
    blocks, c = [q[:, :base]], base
    for joint in robot.joints:
        if joint.nq == 2:
            blocks += [np.cos(q[:, c:c + 1]), np.sin(q[:, c:c + 1])]
            c += 1
        else:
            blocks.append(q[:, c:c + joint.nq])
            c += joint.nq
    return np.concatenate(blocks, axis=1), True
