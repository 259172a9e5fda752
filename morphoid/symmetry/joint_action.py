"""The joint-space action of a candidate isometry: a signed permutation with angle offsets.

For a candidate R, morphoid walks the kinematic tree from the base and pairs every source joint j
with an image joint i = phi(j) such that the robot at g.q0 is R applied to the robot at q0. On
joint coordinates the action is (the spec's convention)

    (g.q)_i = sign_i * q[perm_i] + offset_i,    (g.v)_i = sign_i * v[perm_i],   perm = phi^-1.

- Pairing: joints are lines. Children are matched by subtree type and by their axis lines
  (anchor, ``geometry.joint_anchors``, and direction up to sign), R l_j against l_i, with an
  optimal assignment; siblings on one line are paired by their subtrees.
- Sign: rotation axes are pseudo-vectors, so a revolute joint turning by q about a_j appears,
  reflected, as a turn by det(R) q about R a_j: sign = det(R) * <R a_j, a_i>. Prismatic axes are
  plain vectors: sign = <R a_j, a_i>.
- Offset: when the mirrored joint frames differ by a turn about the joint axis (Solo's up/down
  reflection turns a hanging leg into a raised one), the image joint must sit at an angle theta for
  its subtree to coincide with the mapped one. theta is chosen from kinematics only: the child
  joints' lines, then the deeper joints'. Where they leave it free (a foot, a rotor), theta maps
  the child frame's zero onto its image (``frame_offsets``, typically 0) and is marked free, never
  fitted to a CoM or an inertia: what remains is the verification's to report.
- Ball joints (MJCF ``type="ball"``, pinocchio's spherical joint) are points, not lines: paired
  by their origins only, and acted on by a rotation instead of a sign. With F_j and F_i the
  joint frames (world axes) of the source at q0 and of the image at g.q0, C = F_i^T R F_j is R
  written in those frames; a joint rotation Q_j appears as C Q_j C^T (proper even for an
  improper R: a reflection S maps a rotation Q onto S Q S^T), and the child-frame angular
  velocity, a pseudo-vector, as det(R) C w. Both use B = det(R) C, a proper rotation (conjugating
  by B or C is the same): (g.Q)_i = B_i Q[perm_i] B_i^T and (g.v)_i = B_i v[perm_i], kept in
  ``JointAction.balls`` (the joint's sign is 1 and its offset 0: the neutral rotation maps onto
  the neutral rotation, and the kinematics below the joint must agree there).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from morphoid._numerics import euclidean_norm, wrap_angle
from morphoid.algebra.assignment import linear_sum_assignment
from morphoid.robot.kinematics import Pose, joint_anchors, pose, rotation_about
from morphoid.robot.model import BALL, CONTINUOUS, PRISMATIC, Robot
from morphoid.symmetry.branches import subtree, subtree_signatures
from morphoid.symmetry.candidates import SNAP_ANGLE
from morphoid.symmetry.group import JointAction
from morphoid.symmetry.limits import fit_offset, range_leave

AXIS_TOL = 0.05  # 1 - |cos| allowed between mapped and image joint axes when pairing
PAIR_TOL = 0.05  # joint-line pairing tolerance, fraction of the robot's length scale
SIBLING_TOL = SNAP_ANGLE  # image joints whose anchors (/L) and axes agree this well are on one line
NOISE_ANGLE = 1e-2  # [rad] a fitted offset this close to a multiple of pi/2 may be CAD noise
NOISE_DISPLACEMENT = 1e-3  # fraction of L, the same for prismatic offsets around 0
NOISE_COST = 2e-3  # ... if the right angle matches the child body within this much worse


@dataclass(frozen=True)
class KinematicMismatch:
    """Why no joint-space action realises R: which joint, which quantity, by how much."""

    quantity: str  # "joint origin" | "joint axis" | "branch structure"
    source: str  # joint name in the source
    image: str  # joint name of the best image candidate ("" if none)
    detail: str
    relative: float


def set_joint(robot: Robot, q: np.ndarray, index: int, value: float) -> None:
    """Write the angle (or displacement) ``value`` of joint ``index`` into the full vector q.

    A ball joint is set to its neutral rotation (its offset is always 0).
    """
    joint = robot.joints[index]
    if joint.type == BALL:
        q[joint.idx_q:joint.idx_q + 4] = (0.0, 0.0, 0.0, 1.0)
    elif joint.type == CONTINUOUS:
        q[joint.idx_q], q[joint.idx_q + 1] = np.cos(value), np.sin(value)
    else:
        q[joint.idx_q] = value


_HALF_TURN_SNAP = 1e-12 + 1e-5 * np.pi  # numpy.isclose(w, -pi, atol=1e-12), on a scalar without numpy


def _wrap(angle: float) -> float:
    wrapped = float(wrap_angle(angle))
    return float(np.pi) if abs(wrapped + np.pi) <= _HALF_TURN_SNAP else wrapped


def _snap_angle(angle: float, atol: float = 1e-7) -> float:
    nice = np.round(angle / (np.pi / 12)) * (np.pi / 12)
    return _wrap(float(nice) if abs(nice - angle) < atol else angle)


def _child_features(robot: Robot, anchors: np.ndarray, p: Pose, j: int):
    """What fixes joint j's angle kinematically: the anchors and axes of its child joints."""
    kids = robot.children(j)
    return [anchors[k + 1] for k in kids], [p.axes[k + 1] for k in kids], kids


def _line_mismatch(u: np.ndarray, w: np.ndarray) -> float:
    """Distance between two unit directions taken up to sign (axes are lines)."""
    return float(min(euclidean_norm(u - w), euclidean_norm(u + w)))


def _line_mismatches(us, ws) -> np.ndarray:
    """:func:`_line_mismatch` of every direction of ``us`` (rows) against every one of ``ws``, at once.

    numpy's norm along the last axis of 3-vectors adds the squares in the order ``dot`` does, so
    the entries are the pairwise calls' to the bit (tests/test_assignment.py).
    """
    u, w = np.asarray(us, dtype=float)[:, None], np.asarray(ws, dtype=float)[None]
    return np.minimum(np.linalg.norm(u - w, axis=2), np.linalg.norm(u + w, axis=2))


def _joint_cost(mapped, mapped_axes, image, image_axes, labels, L: float) -> float:
    """Optimally paired child-joint anchors (/L) plus the mismatch of their axis lines."""
    cost = 0.0
    for label in set(labels):
        idx = [k for k, lab in enumerate(labels) if lab == label]
        if len(idx) == 1:  # one child of its kind, paired with itself: the 1 x 1 case below, entry for entry
            k = idx[0]
            cost += float(euclidean_norm(mapped[k] - image[k]) / L + _line_mismatch(mapped_axes[k], image_axes[k]))
            continue
        a = np.array([mapped[k] for k in idx])
        b = np.array([image[k] for k in idx])
        d = np.linalg.norm(a[:, None] - b[None], axis=2) / L
        d = d + _line_mismatches([mapped_axes[r] for r in idx], [image_axes[c] for c in idx])
        rows, cols = linear_sum_assignment(d)
        cost += float(d[rows, cols].sum())
    return cost


def _perp_angle(axis, a, b, floor) -> float | None:
    """Signed angle about ``axis`` turning the normal part of a onto that of b (None if tiny)."""
    a_perp, b_perp = a - axis * (a @ axis), b - axis * (b @ axis)
    if min(euclidean_norm(a_perp), euclidean_norm(b_perp)) <= floor:
        return None
    return float(np.arctan2(axis @ _cross(a_perp, b_perp), a_perp @ b_perp))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``numpy.cross`` of two 3-vectors, the same products and differences, without its dispatch."""
    (a0, a1, a2), (b0, b1, b2) = a.tolist(), b.tolist()
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


_SIGN_FLIPS = tuple((np.diag(d), float(np.prod(d))) for d in itertools.product((1.0, -1.0), repeat=3))
_GENERIC_ANGLES = (0.37, 1.91, -2.63)  # no symmetric feature sits at these angles by design
_GENERIC_SHIFTS = (0.037, -0.191)  # [fraction of L] the same for prismatic joints


def frame_offsets(R: np.ndarray, frame_src: np.ndarray, frame_img: np.ndarray, axis: np.ndarray) -> list[float]:
    """The angles about ``axis`` that turn the image child frame onto the R-mapped source frame."""
    return frame_fits(R, frame_src, frame_img, axis)[0]


FRAME_FIT_TOL = 2e-3  # a joint-frame fit worse than this (Frobenius) says the frames were written apart
_DISTINCT_MOMENTS = 1e-3  # principal moments closer than this (relative) leave the principal axes free


def principal_axes(inertia: np.ndarray) -> list[np.ndarray]:
    """The principal axes of a rotational inertia whose moment differs from the other two."""
    values, vectors = np.linalg.eigh(inertia)
    scale = max(float(values.max()), 1e-300)
    return [vectors[:, k] for k in range(3)
            if all(abs(values[k] - values[m]) > _DISTINCT_MOMENTS * scale for m in range(3) if m != k)]


def child_frame_offsets(R, p0: Pose, p_img: Pose, j: int, i: int, axis: np.ndarray) -> list[float]:
    """The angles of image joint i that map its child frame onto the R-mapped frame of j's child.

    The joint frames as written when they fit (two mirrored frames written alike); when no angle
    makes them agree (frames written independently: an MJCF body's CAD quaternion, a joint frame
    turned for convenience), the child bodies' principal axes, the frame their mass distribution
    defines in the world whatever the description's frames (unless two moments coincide).
    """
    frames, misfit = frame_fits(R, p0.rotations[j + 1], p_img.rotations[i + 1], axis)
    if misfit <= FRAME_FIT_TOL:
        return frames
    src, img = principal_axes(p0.inertias[j + 1]), principal_axes(p_img.inertias[i + 1])
    angles = []
    for d_src, d_img in zip(src, img):  # eigh orders both by moment: distinct axes pair up
        for sgn in (1.0, -1.0):
            t = _perp_angle(axis, d_img, sgn * (R @ d_src), 1e-3)
            if t is not None:
                angles.append(_snap_angle(t))
    if not angles:  # the body is symmetric about the joint axis: any angle moves it alike
        return [0.0, np.pi]
    # the angles every distinct axis agrees on (a line fits two angles a half turn apart)
    common = [t for t in dict.fromkeys(angles) if all(
        any(abs(_wrap(t - u)) < 1e-3 for u in angles[2 * k:2 * k + 2]) for k in range(len(angles) // 2))]
    return sorted(common or list(dict.fromkeys(angles)), key=lambda t: (round(abs(t), 9), -t))


def frame_fits(R: np.ndarray, frame_src: np.ndarray, frame_img: np.ndarray,
               axis: np.ndarray) -> tuple[list[float], float]:
    """The angles about ``axis`` that turn the image child frame onto the R-mapped source frame.

    R F_src is left-handed when R is a reflection; it is compared with the image frame F_img up to
    flipping frame axes (F_src S, S a diagonal of signs with det S = det R). For every S the best
    angle solves max_t tr(Rot(a, t) F_img (R F_src S)^T) in closed form. The exact fits are
    returned smallest first (two mirrored frames written alike give 0, then pi), with the best
    fit's residual (0 when the frames agree exactly at those angles).
    """
    skew = pin.skew(axis)
    normal = np.eye(3) - np.outer(axis, axis)
    fits = []
    mapped = R @ frame_src
    handedness = np.linalg.det(mapped)  # +-1: det(M) = det(R F_src) det(S) has its sign
    for S, det_S in _SIGN_FLIPS:
        if handedness * det_S < 0:
            continue
        M = mapped @ S
        N = frame_img @ M.T
        t = float(np.arctan2(np.trace(skew @ N), np.trace(normal @ N)))
        fits.append((float(euclidean_norm(rotation_about(axis, t) @ frame_img - M)), _snap_angle(t)))
    best = min(r for r, _ in fits)
    return sorted({t for r, t in fits if r <= best + 1e-6}, key=lambda t: (round(abs(t), 9), -t)), float(best)


def _offset_options(robot, R, p0, a0, p_img, a_img, j, i, L) -> list[tuple[float, bool]]:
    """Angles (or displacements) of image joint i that realise R on the child joints of j.

    The kinematic solutions, best first, each as (offset, free): ``free`` when nothing physical
    below i tells the solutions apart (its child joints sit on the axis, or there are none).
    Inertial parameters never produce an offset: a foot whose inertial is copied, not mirrored,
    would be rolled to absorb it. A continuum of solutions gives the offset that maps the child
    frame's zero onto its image (``frame_offsets``, typically 0); the mismatch left is the
    verification's to report.
    """
    joint = robot.joints[i]
    prismatic = joint.type == PRISMATIC
    anchor, axis = a_img[i + 1], p_img.axes[i + 1]
    src_points, src_axes, src_kids = _child_features(robot, a0, p0, j)
    img_points, img_axes, img_kids = _child_features(robot, a_img, p_img, i)
    if len(src_kids) != len(img_kids):
        return [(0.0, False)]
    signatures = subtree_signatures(robot)
    labels = [signatures[k] for k in img_kids]
    mapped = [R @ x for x in src_points]
    mapped_axes = [R @ a for a in src_axes]

    if prismatic:
        zero = float(axis @ (R @ p0.origins[j + 1] - p_img.origins[i + 1]))
        trials = [zero, 0.0] + [float(axis @ (m - x)) for m, x in zip(mapped, img_points)]
        generic = [zero + g * L for g in _GENERIC_SHIFTS]

        def moved(t):
            return [x + t * axis for x in img_points], img_axes
    else:
        frames = child_frame_offsets(R, p0, p_img, j, i, axis)
        zero = frames[0]
        trials = [zero, 0.0, np.pi / 2, np.pi, -np.pi / 2]
        for m in mapped:
            for x in img_points:
                angle = _perp_angle(axis, x - anchor, m - anchor, 1e-6 * L)
                if angle is not None:
                    trials.append(angle)
        for m in mapped_axes:
            for x in img_axes:
                for sgn in (1.0, -1.0):
                    angle = _perp_angle(axis, sgn * x, m, 1e-6)
                    if angle is not None:
                        trials.append(angle)
        generic = [zero + g for g in _GENERIC_ANGLES]

        def moved(t):
            rot = rotation_about(axis, t)
            return [anchor + rot @ (x - anchor) for x in img_points], [rot @ a for a in img_axes]

    def cost(t):
        pts, axes = moved(t)
        return _joint_cost(mapped, mapped_axes, pts, axes, labels, L)

    scored = [cost(t) for t in trials]
    best = min(scored)
    if all(cost(t) <= best + 1e-4 for t in generic):
        # A continuum: nothing below i fixes the angle. The frame decides, up to the axis flip a
        # mirror leaves open (0 or pi for frames written alike); the child body ranks those.
        # A half turn more is the same frame with the axis flipped the other way: it joins the
        # class when the child body lands as well (a body symmetric about the axis), and the
        # choice between them is then the limits' (``_Walk.branch``).
        if prismatic:
            return [(_finish(zero, prismatic), True)]
        turned = frames + [_snap_angle(t + np.pi) for t in frames]
        firsts: dict[float, float] = {}
        for t in turned:  # equal angles once, each as first computed (a rounded key, not a rounded angle)
            firsts.setdefault(round(t, 12), t)
        angles = list(firsts.values())
        keys = _child_keys(R, p0, p_img, j, i, anchor, axis, L, angles)
        best_key = min(keys.values())
        in_class = [t for t in angles if t in frames or keys[t] == best_key]
        in_class = [t for t in in_class if keys[t] == best_key] or in_class
        return [(t, True) for t in sorted(in_class, key=lambda t: keys[t])]
    tied = [k for k, c in enumerate(scored) if c <= best + 1e-4]
    unique: dict[float, int] = {}
    for k in tied:
        unique.setdefault(round(trials[k] if prismatic else _wrap(trials[k]), 6), k)
    tied = list(unique.values())
    free = False
    if len(tied) > 1:
        # Several kinematic solutions (a UR arm's mirror may turn the shoulder pan or not at
        # first sight: the axis lines below agree either way). They are all tried, in this order
        # (derive_joint_action backtracks when one fails deeper down). The mass distribution only
        # orders them, it never creates one: the subtree below (deeper joints at zero), the child
        # body's CoM, the child's inertia, then closeness to the frame's zero.
        mapped_com, mapped_inertia = R @ p0.coms[j + 1], R @ p0.inertias[j + 1] @ R.T
        inertia_scale = max(euclidean_norm(mapped_inertia), 1e-12)

        def turn(t):
            return np.eye(3) if prismatic else rotation_about(axis, t)

        def child_com(t):
            c = p_img.coms[i + 1] + t * axis if prismatic else anchor + turn(t) @ (p_img.coms[i + 1] - anchor)
            return float(euclidean_norm(mapped_com - c) / L)

        def child_inertia(t):
            rot = turn(t)
            return float(euclidean_norm(mapped_inertia - rot @ p_img.inertias[i + 1] @ rot.T) / inertia_scale)

        def deep(t):
            return _subtree_cost(robot, R, p0, a0, p_img, a_img, j, i, t, prismatic, L)

        keys = {k: tuple(round(m(trials[k]) / 1e-4) for m in (deep, child_com, child_inertia)) for k in tied}
        free = len(set(keys.values())) == 1
        tied.sort(key=lambda k: (keys[k], _distance(trials[k], zero, prismatic)))
    else:
        tied.sort(key=lambda k: _distance(trials[k], zero, prismatic))
    options = []
    for k in tied:
        chosen = trials[k]
        # A fit a hair away from a right angle (or from zero displacement) is CAD noise absorbed
        # into the offset (bolt's hips: 1.2e-4 rad): keep the right angle when it matches nearly
        # as well, and leave the noise to the residuals, where it is reported.
        step = 1.0 if prismatic else np.pi / 2
        nice = 0.0 if prismatic else float(np.round(chosen / step) * step)
        near = NOISE_DISPLACEMENT * L if prismatic else NOISE_ANGLE
        if nice != chosen and abs(chosen - nice) < near and cost(nice) <= best + NOISE_COST:
            chosen = nice
        options.append((_finish(chosen, prismatic), free))
    return options


def _child_keys(R, p0, p_img, j, i, anchor, axis, L, angles) -> dict[float, tuple[int, int]]:
    """How well the child body lands at each of ``angles``: (CoM / L, inertia, relative) in 1e-4."""
    com, inertia = R @ p0.coms[j + 1], R @ p0.inertias[j + 1] @ R.T
    scale = max(euclidean_norm(inertia), 1e-12)

    def key(t):
        rot = rotation_about(axis, t)
        c = anchor + rot @ (p_img.coms[i + 1] - anchor)
        return (round(float(euclidean_norm(com - c) / L) / 1e-4),
                round(float(euclidean_norm(inertia - rot @ p_img.inertias[i + 1] @ rot.T) / scale) / 1e-4))

    return {t: key(t) for t in angles}


def _distance(a: float, b: float, prismatic: bool) -> float:
    return abs(a - b) if prismatic else abs(_wrap(a - b))


def _finish(value: float, prismatic: bool) -> float:
    return float(value) if prismatic else _snap_angle(value)


def _subtree_cost(robot, R, p0, a0, p_img, a_img, j, i, t, prismatic, L) -> float:
    """Mismatch of every joint anchor, axis and CoM below j (mapped by R) and below i (turned by t)."""
    signatures = subtree_signatures(robot)
    anchor, axis = a_img[i + 1], p_img.axes[i + 1]
    rot = np.eye(3) if prismatic else rotation_about(axis, t)

    def move(x):
        return x + t * axis if prismatic else anchor + rot @ (x - anchor)

    cost = 0.0
    below_src, below_img = subtree(robot, j), subtree(robot, i)
    for label in {signatures[k] for k in below_src}:
        src = [k for k in below_src if signatures[k] == label]
        img = [k for k in below_img if signatures[k] == label]
        if len(src) != len(img):
            return np.inf
        a = np.array([np.concatenate([R @ a0[k + 1], R @ p0.coms[k + 1]]) for k in src])
        b = np.array([np.concatenate([move(a_img[k + 1]), move(p_img.coms[k + 1])]) for k in img])
        d = np.linalg.norm(a[:, None] - b[None], axis=2) / L
        d = d + _line_mismatches([R @ p0.axes[k + 1] for k in src], [rot @ p_img.axes[m + 1] for m in img])
        rows, cols = linear_sum_assignment(d)
        cost += float(d[rows, cols].sum())
    return cost


def _cylindrical(points: np.ndarray, anchor: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """(h, r) of points about the line (anchor, axis): unchanged by any turn about that line."""
    rel = points - anchor
    h = rel @ axis
    r = np.linalg.norm(rel - np.outer(h, axis), axis=1)
    return np.column_stack([h, r])


def _sibling_cost(robot, R, p0, a0, p_img, a_img, j, i, L) -> float:
    """How well the subtree of source j, mapped by R, matches that of image i, whatever i's angle.

    Every body CoM and joint anchor below is compared by its height along and distance from i's
    axis line (invariant under the unknown offset of i), deeper joints at their zero angle; the
    axes of deeper joints by their angle with that line. Siblings on one line differ only here.
    """
    signatures = subtree_signatures(robot)
    anchor, axis = a_img[i + 1], p_img.axes[i + 1]
    below_src, below_img = subtree(robot, j), subtree(robot, i)
    cost = 0.0
    for label in {signatures[k] for k in below_src}:
        src = [k for k in below_src if signatures[k] == label]
        img = [k for k in below_img if signatures[k] == label]
        if len(src) != len(img):
            return np.inf
        feats = []
        for pose_, anchors, ks, T in ((p0, a0, src, R), (p_img, a_img, img, np.eye(3))):
            coms = _cylindrical(np.array([T @ pose_.coms[k + 1] for k in ks]), anchor, axis)
            lines = _cylindrical(np.array([T @ anchors[k + 1] for k in ks]), anchor, axis)
            tilt = np.array([[abs(axis @ (T @ pose_.axes[k + 1]))] for k in ks])
            feats.append(np.hstack([coms / L, lines / L, tilt]))
        d = np.linalg.norm(feats[0][:, None] - feats[1][None], axis=2)
        rows, cols = linear_sum_assignment(d)
        cost += float(d[rows, cols].sum())
    return cost


def _pair(robot, R, p0, a0, p_img, a_img, sources, images, L):
    """Optimal same-type assignment of source joints to image joints by their mapped axis lines.

    Joints are matched by anchor (the point of the axis line, ``geometry.joint_anchors``) and axis
    direction up to sign. Siblings whose lines coincide (two shoulder chains starting at one point
    with one axis, two wheels on one axle) are then paired by their subtrees.
    """
    if len(sources) != len(images):
        return None, KinematicMismatch(
            "branch structure", robot.joints[sources[0]].name if sources else "",
            robot.joints[images[0]].name if images else "",
            f"{len(sources)} child joints map onto {len(images)}", 1.0,
        )
    if not sources:
        return {}, None
    signatures = subtree_signatures(robot)
    mapped = np.array([R @ a0[j + 1] for j in sources])
    targets = np.array([a_img[i + 1] for i in images])
    cost = np.linalg.norm(mapped[:, None] - targets[None], axis=2) / L
    turn = _line_mismatches([R @ p0.axes[j + 1] for j in sources], [p_img.axes[i + 1] for i in images])
    same_type = np.array([[signatures[j] == signatures[i] for i in images] for j in sources])
    cost_typed = np.where(same_type, cost + turn, 1e6)
    rows, cols = linear_sum_assignment(cost_typed)
    for r, c in zip(rows, cols):
        if not same_type[r, c] or cost[r, c] > PAIR_TOL:
            j = sources[r]
            nearest = images[int(np.argmin(np.where(same_type[r], cost[r], 1e6)))]
            # a ball joint is a point, every other joint a line (module docstring)
            line, at = ("centre", "at") if robot.joints[j].type == BALL else ("axis line", "through")
            return None, KinematicMismatch(
                "joint origin", robot.joints[j].name, robot.joints[nearest].name,
                f"R maps the {line} of {robot.joints[j].name} {at} {np.round(mapped[r], 4).tolist()} m; "
                f"nearest joint of the same type is {robot.joints[nearest].name}, its {line.split()[-1]} {at} "
                f"{np.round(a_img[nearest + 1], 4).tolist()} m",
                float(cost[r].min()),
            )
    assignment = dict(zip(rows.tolist(), cols.tolist()))
    # Images on one line (same type, anchors and axes within SIBLING_TOL) are interchangeable for
    # the line cost; re-pair the sources assigned to them by their subtrees.
    groups: list[list[int]] = []
    for c in range(len(images)):
        for members in groups:
            m = members[0]
            if (signatures[images[c]] == signatures[images[m]]
                    and euclidean_norm(targets[c] - targets[m]) <= SIBLING_TOL * L
                    and _line_mismatch(p_img.axes[images[c] + 1], p_img.axes[images[m] + 1]) <= SIBLING_TOL):
                members.append(c)
                break
        else:
            groups.append([c])
    inverse = {c: r for r, c in assignment.items()}
    for members in groups:
        if len(members) < 2:
            continue
        rs = [inverse[c] for c in members]
        d = np.array([[_sibling_cost(robot, R, p0, a0, p_img, a_img, sources[r], images[c], L)
                       for c in members] for r in rs])
        d = np.where(np.isfinite(d), d, 1e6)
        for a, b in enumerate(_sibling_assignment(robot, R, p0, p_img, [sources[r] for r in rs],
                                                  [images[c] for c in members], d)):
            assignment[rs[a]] = members[b]
    return {sources[r]: images[c] for r, c in assignment.items()}, None


MAX_SIBLINGS = 6  # siblings on one line whose tied pairings are all compared (6! = 720)


def _sibling_assignment(robot, R, p0, p_img, sources, images, d) -> list[int]:
    """Pair siblings on one line (``d``: their subtree costs), returning image column per source.

    The subtrees decide (two fingers on one rail whose bodies differ, two wheels at the axle's
    ends). Where they tie (fingers whose CoMs sit on the rail at one point), every tied pairing
    moves the same bodies, and the one keeping the joints' ranges wins (signs from the axes,
    offsets 0), then the one pairing fewer joints with themselves (more, for R = I): a finger
    paired with itself maps its stroke onto negative displacements, its sibling moving the other
    way does not; a wheel paired with itself needs a half turn its sibling does not.
    """
    rows, cols = linear_sum_assignment(d)
    best = float(d[rows, cols].sum())
    n = len(sources)
    if n > MAX_SIBLINGS:
        return [int(c) for _, c in sorted(zip(rows, cols))]
    det = float(np.sign(np.linalg.det(R)))
    identity = bool(np.allclose(R, np.eye(3)))  # the identity pairs every joint with itself

    def sign(j, i):
        s = float(np.sign((R @ p0.axes[j + 1]) @ p_img.axes[i + 1]) or 1.0)
        return s if robot.joints[i].type == PRISMATIC else det * s

    tied = []
    for perm in itertools.permutations(range(n)):
        cost = float(sum(d[a, perm[a]] for a in range(n)))
        if cost <= best + 1e-9:
            j_i = [(sources[a], images[perm[a]]) for a in range(n)]
            leave = sum(range_leave(robot.joints[j], robot.joints[i], sign(j, i), 0.0) for j, i in j_i)
            selves = sum(j == i for j, i in j_i)
            tied.append(((round(leave, 9), -selves if identity else selves, cost), list(perm)))
    return min(tied)[1] if tied else [int(c) for _, c in sorted(zip(rows, cols))]


def _orthonormal(B: np.ndarray) -> np.ndarray:
    """The nearest rotation to B, entries within 1e-12 of -1, 0, 1 set to them (as R's are)."""
    u, _, vt = np.linalg.svd(B)
    B = u @ vt
    nearest = np.round(B)
    return np.where(np.abs(B - nearest) < 1e-12, nearest, B) + 0.0


@dataclass(frozen=True)
class JointMapAlternative:
    """One kinematic solution at a tie: an image joint's offset, its subtree derived.

    What ranks the alternatives (``key``, smaller first): how far the image of the subtree's
    limit box leaves it (summed over its joints, [rad | m], to 1e-3, the limit margin's scale),
    then the CoM placement of its bodies (/L, the dynamics' proxy at this stage; equal to 1e-9
    for solutions moving the same masses), then the number of non-zero offsets, then the number
    of sign flips.
    """

    offset: float
    limits_leave: float
    placement: float
    offsets: int
    flips: int

    @property
    def key(self) -> tuple:
        """What ranks the alternatives, smaller first (the class docstring)."""
        return (round(self.limits_leave, 3), round(self.placement, 9), self.offsets, self.flips)

    def describe(self) -> str:
        """The offset and what it gives, in words."""
        limits = "keeps the limits" if self.limits_leave < 1e-3 else f"limits leave by {self.limits_leave:.3g}"
        return (f"offset {self.offset:.4g} ({limits}, bodies placed to {self.placement:.2g} L, "
                f"{self.offsets} non-zero offsets, {self.flips} sign flips)")


@dataclass(frozen=True)
class JointMapChoice:
    """Where the kinematics left a choice: the image joint and its alternatives, chosen first."""

    joint: str
    alternatives: tuple[JointMapAlternative, ...]

    def describe(self) -> str:
        """Why this alternative, in words."""
        chosen, *others = self.alternatives
        return (f"{self.joint}: {chosen.describe()} over " + "; ".join(o.describe() for o in others))


@dataclass(frozen=True)
class JointMapDerivation:
    """The joint-space action realising R (or why none does), and the choices made on the way."""

    action: JointAction | None
    mismatch: KinematicMismatch | None
    choices: tuple[JointMapChoice, ...] = ()


MAX_TRIALS = 256  # subtree derivations one candidate may try before giving up on alternatives


def derive_joint_action(robot: Robot, R: np.ndarray, p0: Pose, L: float):
    """Return (JointAction, None) realising R on the joint space, or (None, KinematicMismatch)."""
    derivation = derive_joint_map(robot, R, p0, L)
    return derivation.action, derivation.mismatch


def derive_joint_map(robot: Robot, R: np.ndarray, p0: Pose, L: float) -> JointMapDerivation:
    """The joint-space action realising R, chosen among the kinematically equivalent ones.

    The tree is walked from the base; where a joint has several kinematic solutions for its
    offset (the class: an offset pi on a joint with the sign changes it implies below, a chain
    end's free half turn), each is derived with its whole subtree (depth first); those whose
    subtree does not map are dropped, and the others are ranked (:class:`JointMapAlternative`):
    the limit box kept, then the bodies placed best, then fewer offsets, then fewer sign flips.
    Every offset of a bounded revolute joint is stored as the representative modulo 2 pi that
    keeps its range (``limits.fit_offset``).
    """
    n = robot.n_js
    state = _Walk(robot, R, p0, L)
    mapping, problem = _pair(robot, R, p0, state.a0, state.p_img, state.a_img,
                             robot.children(-1), robot.children(-1), L)
    if problem:
        return JointMapDerivation(None, problem)
    for j, i in mapping.items():
        problem = state.branch(j, i)
        if problem:
            return JointMapDerivation(None, problem)
    phi = state.phi
    assert (phi >= 0).all() and len(set(phi.tolist())) == n
    perm = np.argsort(phi)
    offset = np.array([fit_offset(robot.joints[int(perm[i])], robot.joints[i], state.sign[i], state.offset[i])
                       for i in range(n)])
    action = JointAction(perm=perm, sign=state.sign, offset=offset, free=state.free,
                         balls=dict(sorted(state.balls.items())))
    return JointMapDerivation(action, None, tuple(JointMapChoice(name, alts) for name, alts in state.choices))


class _Walk:
    """The image configuration g.q0 being built joint by joint, with the pairing phi."""

    def __init__(self, robot: Robot, R: np.ndarray, p0: Pose, L: float):
        n = robot.n_js
        self.robot, self.R, self.p0, self.L = robot, R, p0, L
        self.det = float(np.sign(np.linalg.det(R)))
        self.phi = np.full(n, -1)
        self.sign, self.offset, self.free = np.zeros(n), np.zeros(n), np.zeros(n, dtype=bool)
        self.balls: dict[int, np.ndarray] = {}
        self.q_img = robot.neutral()
        self.data = robot.model.createData()
        self.a0 = joint_anchors(robot, p0)
        self.trials = 0
        # (image joint name, its ranked alternatives) wherever the kinematics left a choice
        self.choices: list[tuple[str, tuple[JointMapAlternative, ...]]] = []
        self._refresh()

    def _refresh(self) -> None:
        self.p_img = pose(self.robot, self.q_img, self.data)
        self.a_img = joint_anchors(self.robot, self.p_img)

    def _reset(self, j: int, i: int) -> None:
        """Forget everything derived below the pair (j, i), joint i back at zero."""
        robot = self.robot
        for k in subtree(robot, j):
            self.phi[k] = -1 if k != j else self.phi[k]
        below = subtree(robot, i)
        names = {robot.joints[k].name for k in below if k != i}  # i's own choice is being made
        self.choices = [c for c in self.choices if c[0] not in names]
        for k in below:
            set_joint(robot, self.q_img, k, 0.0)
            self.offset[k], self.free[k] = 0.0, False
            self.balls.pop(k, None)
        self._refresh()

    def branch(self, j: int, i: int, explore: bool = True) -> KinematicMismatch | None:
        """Map the subtree of source joint j onto that of image joint i."""
        robot, R, p0, L = self.robot, self.R, self.p0, self.L
        self.phi[j] = i
        joint_j, joint_i = robot.joints[j], robot.joints[i]
        if joint_j.type != joint_i.type:
            # continuous (cos, sin) and bounded revolute coordinates cannot be swapped either
            return KinematicMismatch(
                "branch structure", joint_j.name, joint_i.name,
                f"{joint_j.type} joint {joint_j.name} maps onto {joint_i.type} joint {joint_i.name}; "
                f"give mirrored joints the same type", 1.0,
            )
        if joint_i.type == BALL:
            return self._ball(j, i, explore)
        cosine = float((R @ p0.axes[j + 1]) @ self.p_img.axes[i + 1])
        if 1.0 - abs(cosine) > AXIS_TOL:
            return KinematicMismatch(
                "joint axis", joint_j.name, joint_i.name,
                f"R maps the axis of {joint_j.name} to {np.round(R @ p0.axes[j + 1], 3).tolist()}, "
                f"{joint_i.name} turns about {np.round(self.p_img.axes[i + 1], 3).tolist()}",
                1.0 - abs(cosine),
            )
        self.sign[i] = np.sign(cosine) * (1.0 if joint_i.type == PRISMATIC else self.det)
        options = _offset_options(robot, R, p0, self.a0, self.p_img, self.a_img, j, i, L)
        # A tie taken without exploring (below) takes the option keeping its own range first.
        options = [options[k] for k in sorted(
            range(len(options)), key=lambda k: round(range_leave(joint_j, joint_i, self.sign[i], options[k][0]), 9))]
        dirty = False
        if len(options) > 1 and explore:
            # Several kinematic solutions (an offset pi on a joint with sign changes below it, a
            # chain end's free turn): each is derived with its subtree (deeper ties taking their
            # first solution that maps) and the class is ranked (``JointMapAlternative``): the
            # subtree's limit box kept, then its bodies placed best, then fewer offsets, then fewer
            # sign flips. The winner is derived in full. Mass ranks solutions, it never moves one.
            ranked = []
            for attempt, option in enumerate(options):
                if self._try(j, i, option, attempt > 0, explore=False) is None:
                    ranked.append((self._choice(j, option[0]), attempt))
            if ranked:
                ranked.sort(key=lambda c: (c[0].key, c[1]))
                options = [options[ranked[0][1]]]
                if len(ranked) > 1:
                    self.choices.append((joint_i.name, tuple(c for c, _ in ranked)))
            dirty = True
        first_problem = None
        for attempt, option in enumerate(options):
            if attempt and self.trials >= MAX_TRIALS:
                break
            problem = self._try(j, i, option, dirty or attempt > 0, explore)
            if problem is None:
                return None
            first_problem = first_problem or problem
        return first_problem

    def _ball(self, j: int, i: int, explore: bool) -> KinematicMismatch | None:
        """Map ball joint j onto ball joint i: B = det(R) F_i^T R F_j (module docstring)."""
        F_j, F_i = self.p0.rotations[j + 1], self.p_img.rotations[i + 1]
        self.sign[i], self.offset[i], self.free[i] = 1.0, 0.0, False
        self.balls[i] = _orthonormal(self.det * F_i.T @ self.R @ F_j)
        return self._children(j, i, explore)

    def _try(self, j: int, i: int, option: tuple[float, bool], reset: bool, explore: bool):
        """Set image joint i to ``option`` and derive the subtree below it."""
        if reset:
            self._reset(j, i)
        self.trials += 1
        value, free = option
        self.offset[i], self.free[i] = value, free
        if value != 0.0:
            set_joint(self.robot, self.q_img, i, value)
            self._refresh()
        return self._children(j, i, explore)

    def _choice(self, j: int, offset: float) -> JointMapAlternative:
        """The ranking of the solution now derived below source joint j (its image's offset given)."""
        below = subtree(self.robot, j)
        images = [int(self.phi[k]) for k in below]
        leave = sum(range_leave(self.robot.joints[k], self.robot.joints[i], self.sign[i], self.offset[i])
                    for k, i in zip(below, images))
        return JointMapAlternative(offset=float(offset), limits_leave=float(leave), placement=self._placement(j),
                       offsets=int(sum(abs(self.offset[i]) > 1e-12 for i in images)),
                       flips=int(sum(self.sign[i] < 0 for i in images)))

    def _placement(self, j: int) -> float:
        """How far the bodies of j's subtree land from their images: sum of CoM distances / L."""
        below = subtree(self.robot, j)
        src = np.array([self.R @ self.p0.coms[k + 1] for k in below])
        img = np.array([self.p_img.coms[self.phi[k] + 1] for k in below])
        return float(np.linalg.norm(src - img, axis=1).sum() / self.L)

    def _children(self, j: int, i: int, explore: bool) -> KinematicMismatch | None:
        robot = self.robot
        mapping, problem = _pair(robot, self.R, self.p0, self.a0, self.p_img, self.a_img,
                                 robot.children(j), robot.children(i), self.L)
        if problem:
            return problem
        for k, k_img in mapping.items():
            problem = self.branch(k, k_img, explore)
            if problem:
                return problem
        return None
