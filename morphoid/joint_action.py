"""The joint-space action of a candidate isometry: a signed permutation with angle offsets.

For a candidate R, morphoid walks the kinematic tree from the base and pairs every source joint j
with an image joint i = phi(j) such that the robot at g.q0 is R applied to the robot at q0. On
joint coordinates the action is (the spec's convention)

    (g.q)_i = sign_i * q[perm_i] + offset_i,    (g.v)_i = sign_i * v[perm_i],   perm = phi^-1.

- Pairing: children are matched by subtree type and by position, R o_j against o_i, with an
  optimal assignment.
- Sign: rotation axes are pseudo-vectors, so a revolute joint turning by q about a_j appears,
  reflected, as a turn by det(R) q about R a_j: sign = det(R) * <R a_j, a_i>. Prismatic axes are
  plain vectors: sign = <R a_j, a_i>.
- Offset: when the mirrored joint frames differ by a turn about the joint axis (Solo's up/down
  reflection turns a hanging leg into a raised one), the image joint must sit at an angle theta for
  its child body to coincide with the mapped one. theta minimises the mismatch of the child's CoM,
  rotational inertia and child-joint origins (candidate angles from every feature pair, plus
  multiples of pi/2), and becomes offset_i.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .assignment import linear_sum_assignment
from .branches import subtree, subtree_signatures
from .geometry import Pose, pose, rotation_about
from .robot import CONTINUOUS, PRISMATIC, Robot

AXIS_TOL = 0.05  # 1 - |cos| allowed between mapped and image joint axes when pairing
PAIR_TOL = 0.05  # joint-origin pairing tolerance, fraction of the robot's length scale
NOISE_ANGLE = 1e-2  # [rad] a fitted offset this close to a multiple of pi/2 may be CAD noise
NOISE_DISPLACEMENT = 1e-3  # fraction of L, the same for prismatic offsets around 0
NOISE_COST = 2e-3  # ... if the right angle matches the child body within this much worse


@dataclass(frozen=True)
class JointAction:
    """Signed permutation with offsets on the joint space (velocity coordinates, nv_js)."""

    perm: np.ndarray  # (n,) int: image joint i takes source joint perm[i]
    sign: np.ndarray  # (n,) +-1
    offset: np.ndarray  # (n,) [rad] or [m]

    @property
    def joint_map(self) -> np.ndarray:
        """phi: source joint j goes to image joint joint_map[j]."""
        return np.argsort(self.perm)


@dataclass(frozen=True)
class KinematicMismatch:
    """Why no joint-space action realises R: which joint, which quantity, by how much."""

    quantity: str  # "joint origin" | "joint axis" | "branch structure"
    source: str  # joint name in the source
    image: str  # joint name of the best image candidate ("" if none)
    detail: str
    relative: float


def set_joint(robot: Robot, q: np.ndarray, index: int, value: float) -> None:
    """Write the angle (or displacement) ``value`` of joint ``index`` into the full vector q."""
    joint = robot.joints[index]
    if joint.type == CONTINUOUS:
        q[joint.idx_q], q[joint.idx_q + 1] = np.cos(value), np.sin(value)
    else:
        q[joint.idx_q] = value


def _wrap(angle: float) -> float:
    wrapped = (angle + np.pi) % (2 * np.pi) - np.pi
    return float(np.pi if np.isclose(wrapped, -np.pi, atol=1e-12) else wrapped)


def _snap_angle(angle: float, atol: float = 1e-7) -> float:
    nice = np.round(angle / (np.pi / 12)) * (np.pi / 12)
    return _wrap(float(nice) if abs(nice - angle) < atol else angle)


def _child_features(robot: Robot, p: Pose, j: int):
    """What joint j moves rigidly: its body's CoM, its child joints' origins and their axes."""
    kids = robot.children(j)
    points = [p.coms[j + 1]] + [p.origins[k + 1] for k in kids]
    axes = [p.axes[k + 1] for k in kids]
    return points, axes, kids


def _feature_cost(mapped, mapped_axes, image, image_axes, labels, L: float) -> float:
    """CoM distance plus optimally paired child-joint origins (/L) plus their axis mismatch."""
    cost = np.linalg.norm(mapped[0] - image[0]) / L
    for label in set(labels):
        idx = [k for k, lab in enumerate(labels) if lab == label]
        a = np.array([mapped[1 + k] for k in idx])
        b = np.array([image[1 + k] for k in idx])
        d = np.linalg.norm(a[:, None] - b[None], axis=2) / L
        rows, cols = linear_sum_assignment(d)
        for r, c in zip(rows, cols):
            u, w = mapped_axes[idx[r]], image_axes[idx[c]]
            cost += d[r, c] + min(np.linalg.norm(u - w), np.linalg.norm(u + w))
    return float(cost)


def _perp_angle(axis, a, b, floor) -> float | None:
    """Signed angle about ``axis`` turning the normal part of a onto that of b (None if tiny)."""
    a_perp, b_perp = a - axis * (a @ axis), b - axis * (b @ axis)
    if min(np.linalg.norm(a_perp), np.linalg.norm(b_perp)) <= floor:
        return None
    return float(np.arctan2(axis @ np.cross(a_perp, b_perp), a_perp @ b_perp))


def _best_offset(robot, R, p0, p_img, j, i, L) -> float:
    """Angle (or displacement) of image joint i that best matches the R-mapped child body of j."""
    joint = robot.joints[i]
    origin, axis = p_img.origins[i + 1], p_img.axes[i + 1]
    src_points, src_axes, src_kids = _child_features(robot, p0, j)
    img_points, img_axes, img_kids = _child_features(robot, p_img, i)
    if len(src_kids) != len(img_kids):
        return 0.0
    signatures = subtree_signatures(robot)
    labels = [signatures[k] for k in img_kids]
    mapped = [R @ x for x in src_points]
    mapped_axes = [R @ a for a in src_axes]
    mapped_inertia = R @ p0.inertias[j + 1] @ R.T

    if joint.type == PRISMATIC:
        trials = [0.0] + [float(axis @ (m - x)) for m, x in zip(mapped, img_points)]

        def moved(t):
            return [x + t * axis for x in img_points], img_axes, p_img.inertias[i + 1]
    else:
        trials = [0.0, np.pi / 2, np.pi, -np.pi / 2]
        for m in mapped:
            for x in img_points:
                angle = _perp_angle(axis, x - origin, m - origin, 1e-6 * L)
                if angle is not None:
                    trials.append(angle)
        for m in mapped_axes:
            for x in img_axes:
                for sgn in (1.0, -1.0):
                    angle = _perp_angle(axis, sgn * x, m, 1e-6)
                    if angle is not None:
                        trials.append(angle)

        def moved(t):
            rot = rotation_about(axis, t)
            pts = [origin + rot @ (x - origin) for x in img_points]
            return pts, [rot @ a for a in img_axes], rot @ p_img.inertias[i + 1] @ rot.T

    # Geometry decides; the inertia only breaks ties (bodies whose CoM and child joints lie on
    # the axis). Real URDFs get inertias wrong far more often than joint origins.
    inertia_scale = max(np.linalg.norm(mapped_inertia), 1e-12)
    scored = []
    for t in trials:
        pts, axes, inertia = moved(t)
        scored.append((_feature_cost(mapped, mapped_axes, pts, axes, labels, L),
                       float(np.linalg.norm(mapped_inertia - inertia) / inertia_scale)))
    best_geometry = min(c for c, _ in scored)
    tied = [k for k, (c, _) in enumerate(scored) if c <= best_geometry + 1e-4]
    if len({round(trials[k], 6) for k in tied}) > 1:
        # The child body cannot tell these angles apart (its CoM and child joints sit on the
        # axis): let the whole subtree below decide, deeper joints at their zero angle.
        deep = {k: _subtree_cost(robot, R, p0, p_img, j, i, trials[k], joint.type == PRISMATIC, L) for k in tied}
        best_deep = min(deep.values())
        tied = [k for k in tied if deep[k] <= best_deep + 1e-4]
    best_inertia = min(scored[k][1] for k in tied)
    # Among equally good angles prefer the first (simplest) trial: 0, then pi/2, pi, then fits.
    chosen = trials[next(k for k in tied if scored[k][1] <= best_inertia + 1e-6)]
    # A fit a hair away from a right angle (or from zero displacement) is CAD noise absorbed into
    # the offset (bolt's hips: 1.2e-4 rad): keep the right angle when it matches nearly as well,
    # and leave the noise to the residuals, where it is reported.
    step = 1.0 if joint.type == PRISMATIC else np.pi / 2
    nice = 0.0 if joint.type == PRISMATIC else float(np.round(chosen / step) * step)
    near = NOISE_DISPLACEMENT * L if joint.type == PRISMATIC else NOISE_ANGLE
    if nice != chosen and abs(chosen - nice) < near:
        pts, axes, _ = moved(nice)
        if _feature_cost(mapped, mapped_axes, pts, axes, labels, L) <= best_geometry + NOISE_COST:
            chosen = nice
    return float(chosen) if joint.type == PRISMATIC else _snap_angle(chosen)


def _subtree_cost(robot, R, p0, p_img, j, i, t, prismatic, L) -> float:
    """Mismatch of every joint origin and CoM below j (mapped by R) and below i (turned by t)."""
    signatures = subtree_signatures(robot)
    origin, axis = p_img.origins[i + 1], p_img.axes[i + 1]
    if prismatic:
        def move(x):
            return x + t * axis
    else:
        rot = rotation_about(axis, t)

        def move(x):
            return origin + rot @ (x - origin)
    cost = 0.0
    below_src, below_img = subtree(robot, j), subtree(robot, i)
    for label in {signatures[k] for k in below_src}:
        src = [k for k in below_src if signatures[k] == label]
        img = [k for k in below_img if signatures[k] == label]
        if len(src) != len(img):
            return np.inf
        a = np.array([np.concatenate([R @ p0.origins[k + 1], R @ p0.coms[k + 1]]) for k in src])
        b = np.array([np.concatenate([move(p_img.origins[k + 1]), move(p_img.coms[k + 1])]) for k in img])
        d = np.linalg.norm(a[:, None] - b[None], axis=2) / L
        rows, cols = linear_sum_assignment(d)
        cost += float(d[rows, cols].sum())
    return cost


def _pair(robot, R, p0, p_img, sources, images, L):
    """Optimal same-type assignment of source joints to image joints by mapped origin."""
    if len(sources) != len(images):
        return None, KinematicMismatch(
            "branch structure", robot.joints[sources[0]].name if sources else "",
            robot.joints[images[0]].name if images else "",
            f"{len(sources)} child joints map onto {len(images)}", 1.0,
        )
    if not sources:
        return {}, None
    signatures = subtree_signatures(robot)
    mapped = np.array([R @ p0.origins[j + 1] for j in sources])
    targets = np.array([p_img.origins[i + 1] for i in images])
    cost = np.linalg.norm(mapped[:, None] - targets[None], axis=2) / L
    same_type = np.array([[signatures[j] == signatures[i] for i in images] for j in sources])
    cost_typed = np.where(same_type, cost, 1e6)
    rows, cols = linear_sum_assignment(cost_typed)
    for r, c in zip(rows, cols):
        if cost_typed[r, c] > PAIR_TOL:
            j = sources[r]
            nearest = images[int(np.argmin(cost_typed[r]))]
            return None, KinematicMismatch(
                "joint origin", robot.joints[j].name, robot.joints[nearest].name,
                f"R maps the origin of {robot.joints[j].name} to {np.round(mapped[r], 4).tolist()} m; "
                f"nearest joint of the same type is {robot.joints[nearest].name} at "
                f"{np.round(p_img.origins[nearest + 1], 4).tolist()} m",
                float(cost[r].min()),
            )
    return {sources[r]: images[c] for r, c in zip(rows, cols)}, None


def derive_joint_action(robot: Robot, R: np.ndarray, p0: Pose, L: float):
    """Return (JointAction, None) realising R on the joint space, or (None, KinematicMismatch)."""
    n = robot.n_js
    det = float(np.sign(np.linalg.det(R)))
    phi = np.full(n, -1)
    sign, offset = np.zeros(n), np.zeros(n)
    q_img = robot.neutral()
    data = robot.model.createData()
    p_img = pose(robot, q_img, data)

    mapping, problem = _pair(robot, R, p0, p_img, robot.children(-1), robot.children(-1), L)
    if problem:
        return None, problem
    for j, i in mapping.items():
        phi[j] = i
    for j in range(n):  # topological order: every parent is mapped before its children
        i = int(phi[j])
        joint_j, joint_i = robot.joints[j], robot.joints[i]
        if joint_j.type != joint_i.type:
            # continuous (cos, sin) and bounded revolute coordinates cannot be swapped either
            return None, KinematicMismatch(
                "branch structure", joint_j.name, joint_i.name,
                f"{joint_j.type} joint {joint_j.name} maps onto {joint_i.type} joint {joint_i.name}; "
                f"give mirrored joints the same type", 1.0,
            )
        cosine = float((R @ p0.axes[j + 1]) @ p_img.axes[i + 1])
        if 1.0 - abs(cosine) > AXIS_TOL:
            return None, KinematicMismatch(
                "joint axis", joint_j.name, joint_i.name,
                f"R maps the axis of {joint_j.name} to {np.round(R @ p0.axes[j + 1], 3).tolist()}, "
                f"{joint_i.name} turns about {np.round(p_img.axes[i + 1], 3).tolist()}",
                1.0 - abs(cosine),
            )
        sign[i] = np.sign(cosine) * (1.0 if joint_i.type == PRISMATIC else det)
        offset[i] = _best_offset(robot, R, p0, p_img, j, i, L)
        if offset[i] != 0.0:
            set_joint(robot, q_img, i, offset[i])
            p_img = pose(robot, q_img, data)
        mapping, problem = _pair(robot, R, p0, p_img, robot.children(j), robot.children(i), L)
        if problem:
            return None, problem
        for k, k_img in mapping.items():
            phi[k] = k_img
    perm = np.argsort(phi)
    return JointAction(perm=perm, sign=sign, offset=offset), None
