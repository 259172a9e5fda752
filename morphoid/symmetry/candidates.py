"""Candidate isometries from the base body: the paper's G_B (eq. candidates_morphological_symmetries).

Every candidate is an orthogonal R in O(3) acting about the **origin of the base frame** (the
documented center: morphoid's isometries fix the base frame's origin, so a floating base transforms
by conjugation X_g X_B X_g^-1 with no translation). R must map the base's labelled features onto
themselves:

- the *anchors* of the joints attaching each kinematic branch to the base, labelled by branch type
  (a front-left hip may only go to another hip of the same type). A joint is a line, so its anchor
  is the point of its axis closest to the base origin (``geometry.joint_anchors``), with the axis
  direction up to sign: a joint origin written anywhere along its own axis gives the same anchor;
- the base's centre of mass and its rotational inertia, R I_B R^T = I_B.

Anchor geometry, not the inertia, fixes the discrete rotations: a base whose principal moments are
degenerate (I_xx = I_yy) has infinitely many inertia-preserving rotations, but a three-legged base
has only the ones carrying legs onto legs, C3. When the anchors and joint axes span a single line
(a serial arm's first joint on the base axis), the in-plane gauge is fixed by the first links.

Matching is deliberately loose (a fraction ``pair_tol`` of the robot's size, a relative
``inertia_tol`` on I_B): a real URDF is only approximately symmetric, and whether a candidate is
exact, approximate or broken is decided later by verification against the dynamics.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from morphoid._numerics import rank_key
from morphoid.algebra.assignment import linear_sum_assignment
from morphoid.errors import LimitError
from morphoid.robot.kinematics import Pose, joint_anchors
from morphoid.robot.model import BALL, Robot
from morphoid.symmetry.branches import subtree, subtree_signatures

PAIR_TOL = 0.05  # anchor matching tolerance, fraction of the robot's length scale L
# [rad] Descriptions write angles to 3-5 significant digits: rpy="1.57" is 0.8 mrad off pi/2,
# "3.14" 1.6 mrad off pi, "1.5708" 4e-6. An isometry fitted between two such frames is off the
# exact one by up to twice the rounding; within SNAP_ANGLE it is that exact isometry (docs/tolerance.md).
ROUNDING_ANGLE = 2e-3
SNAP_ANGLE = 2 * ROUNDING_ANGLE
NOTED_ROUNDING = 1e-4  # [rad] a fit this far off the exact isometry is worth a word: above CAD print noise
INERTIA_TOL = 0.10  # relative Frobenius tolerance on the base inertia for membership in G_B
_PARALLEL = 1e-3  # |sin| under which two directions count as parallel
MAX_IDENTICAL_BRANCHES = 16  # copies of one branch type on the base (see _check_identical_branches)


@dataclass(frozen=True)
class Feature:
    """A labelled vector of the base in the base frame: a point, or an unsigned line direction."""

    vector: np.ndarray
    label: str
    is_line: bool


@dataclass(frozen=True)
class Candidate:
    """An isometry R of the base with how well it preserves each base feature."""

    R: np.ndarray
    anchor_error: float  # worst anchor mismatch / L
    com_error: float  # |R c - c| / L
    inertia_error: float  # ||R I R^T - I||_F / ||I||_F
    in_base_group: bool  # member of G_B: all three within tolerance
    rounding: float = 0.0  # [rad] angle between R and the isometry the base's frames fit (snap)


def base_features(robot: Robot, p0: Pose, L: float) -> list[Feature]:
    """The anchors and branch axes of the base, labelled by branch type, plus the base CoM."""
    signatures = subtree_signatures(robot)
    _check_identical_branches(robot, signatures)
    labels = {sig: f"t{k}" for k, sig in enumerate(sorted(set(signatures)))}
    anchors = joint_anchors(robot, p0)
    features = []
    for j in robot.children(-1):
        label = labels[signatures[j]]
        if np.linalg.norm(anchors[j + 1]) > 1e-6 * L:
            features.append(Feature(anchors[j + 1], label, False))
        if robot.joints[j].type != BALL:  # a ball joint is a point: it has no axis
            features.append(Feature(p0.axes[j + 1], label + "/axis", True))
    if np.linalg.norm(p0.coms[0]) > 1e-3 * L and p0.masses[0] > 0:
        features.append(Feature(p0.coms[0], "com", False))
    return features


def _check_identical_branches(robot: Robot, signatures) -> None:
    """Refuse more than ``MAX_IDENTICAL_BRANCHES`` copies of one branch on the base.

    n identical legs on a ring have 2n to 4n candidate isometries, each paired, verified and
    multiplied with every other: the work grows like n^3 (16 legs take about 10 s), so the limit
    is checked before any enumeration.
    """
    counts: dict = {}
    for j in robot.children(-1):
        counts.setdefault(signatures[j], []).append(robot.joints[j].name)
    worst = max(counts.values(), key=len, default=[])
    if len(worst) > MAX_IDENTICAL_BRANCHES:
        raise LimitError(f"{robot.source}: the base carries {len(worst)} identical branches ({worst[0]}, "
                         f"{worst[1]}, ...), over morphoid's limit of {MAX_IDENTICAL_BRANCHES} (the search "
                         "grows like n^3); identify a model with fewer copies of the branch")


def _principal_axes(inertia: np.ndarray) -> list[Feature]:
    values, vectors = np.linalg.eigh(inertia)
    scale = max(values.max(), 1e-12)
    out = []
    for k in range(3):
        distinct = all(abs(values[k] - values[m]) > 0.05 * scale for m in range(3) if m != k)
        if distinct:
            out.append(Feature(vectors[:, k], f"principal{k}", True))
    return out


def _gauge_direction(robot: Robot, p0: Pose, axis: np.ndarray, L: float) -> np.ndarray:
    """A direction normal to ``axis`` fixed by the first links (rank-one anchor sets).

    Kinematics first: the first joint below the base whose anchor lies off the axis, or whose
    axis is not parallel to it (a UR arm's shoulder lift, a torso's spine roll); then the first
    bodies' CoMs; then the base's principal axes.
    """
    anchors = joint_anchors(robot, p0)
    for j in robot.children(-1):
        for k in subtree(robot, j)[1:]:
            rel = anchors[k + 1] - anchors[j + 1]
            for vector, floor in ((rel, 1e-6 * L), (p0.axes[k + 1], 1e-3)):
                perp = vector - axis * (vector @ axis)
                if np.linalg.norm(perp) > floor:
                    return perp / np.linalg.norm(perp)
    best, best_norm = None, 1e-6 * L
    for j in robot.children(-1):
        rel = p0.coms[j + 1] - anchors[j + 1]
        perp = rel - axis * (rel @ axis)
        if np.linalg.norm(perp) > best_norm:
            best, best_norm = perp, np.linalg.norm(perp)
    if best is None:
        for f in _principal_axes(p0.inertias[0]):
            perp = f.vector - axis * (f.vector @ axis)
            if np.linalg.norm(perp) > 0.5:
                best = perp
                break
    if best is None:
        e = np.eye(3)[int(np.argmin(np.abs(axis)))]
        best = e - axis * (e @ axis)
    return best / np.linalg.norm(best)


def _images(f: Feature, pool: list[Feature], tol: float) -> list[np.ndarray]:
    out = []
    for g in pool:
        if g.label == f.label and abs(np.linalg.norm(g.vector) - np.linalg.norm(f.vector)) <= tol:
            out.append(g.vector)
            if f.is_line:
                out.append(-g.vector)
    return out


def _frame(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    e1 = u / np.linalg.norm(u)
    w = v - e1 * (e1 @ v)
    e2 = w / np.linalg.norm(w)
    return np.column_stack([e1, e2, np.cross(e1, e2)])


def _generate(features: list[Feature], tol: float) -> list[np.ndarray]:
    """All R in O(3) mapping a non-parallel reference pair (u, v) onto same-label images."""
    # The base CoM is tested, never used to generate: it is short and noisy, so the angles it makes
    # with the anchors are unreliable.
    points = [f for f in features if not f.is_line and f.label != "com"]
    # rank_key: mirror-image anchors have equal lengths up to round-off; the first listed wins
    ordered = sorted(points, key=lambda f: -rank_key(np.linalg.norm(f.vector))) + [f for f in features if f.is_line]
    u = ordered[0]
    u_hat = u.vector / np.linalg.norm(u.vector)
    v = max(ordered[1:], key=lambda f: rank_key(np.linalg.norm(np.cross(u_hat, f.vector / np.linalg.norm(f.vector)))))
    source = _frame(u.vector, v.vector)
    cos_uv = u_hat @ v.vector / np.linalg.norm(v.vector)
    flip = np.diag([1.0, 1.0, -1.0])
    out = []
    for u2 in _images(u, features, tol):
        for v2 in _images(v, features, tol):
            if np.linalg.norm(np.cross(u2, v2)) < _PARALLEL * np.linalg.norm(u2) * np.linalg.norm(v2):
                continue
            if abs(u2 @ v2 / (np.linalg.norm(u2) * np.linalg.norm(v2)) - cos_uv) > 0.05:
                continue
            target = _frame(u2, v2)
            for handed in (np.eye(3), flip):
                out.append(target @ handed @ source.T)
    return out


def _match_error(R: np.ndarray, features: list[Feature], L: float) -> float:
    """Worst mismatch / L of the labelled points and line directions under R (optimal pairing)."""
    worst = 0.0
    for label in {f.label for f in features}:
        group = [f for f in features if f.label == label]
        src = np.array([R @ f.vector for f in group])
        dst = np.array([f.vector for f in group])
        cost = np.linalg.norm(src[:, None, :] - dst[None, :, :], axis=2)
        if group[0].is_line:
            cost = np.minimum(cost, np.linalg.norm(src[:, None, :] + dst[None, :, :], axis=2)) * L
        rows, cols = linear_sum_assignment(cost)
        worst = max(worst, float(cost[rows, cols].max()) / L)
    return worst


def _dedupe(rotations: list[np.ndarray]) -> list[np.ndarray]:
    unique: list[np.ndarray] = []
    for R in rotations:
        if all(np.abs(R - S).max() > 1e-3 for S in unique):
            unique.append(R)
    return unique


_NICE = (0.0, 0.5, -0.5, 1.0, -1.0, np.sqrt(3) / 2, -np.sqrt(3) / 2, np.sqrt(0.5), -np.sqrt(0.5))


def _polar(R: np.ndarray) -> np.ndarray:
    u, _, vt = np.linalg.svd(R)
    return u @ vt


def snap(R: np.ndarray, atol: float = 4e-3) -> np.ndarray:
    """Nearest orthogonal matrix, rounded to 0, ±1/2, ±sqrt(2)/2, ±sqrt(3)/2, ±1 when within atol.

    Anchors from CAD are noisy at the 1e-4 level; the symmetry they approximate is exact.
    Rounding is kept only if the result is still orthogonal.
    """
    R = _polar(R)
    rounded = R.copy()
    for nice in _NICE:
        rounded = np.where(np.abs(R - nice) < atol, nice, rounded)
    if np.abs(rounded @ rounded.T - np.eye(3)).max() < 1e-12:
        return rounded
    return R


def base_candidates(robot: Robot, p0: Pose, L: float) -> list[Candidate]:
    """Every isometry of O(3) that carries the base's anchors onto themselves, scored on G_B."""
    features = base_features(robot, p0, L)
    # The CoM is scored (com_error), never matched: an off-centre battery must lead to a
    # diagnosed, rejected candidate, not to a candidate silently never tried.
    features = [f for f in features if f.label != "com"]
    directions = [f.vector / np.linalg.norm(f.vector) for f in features]
    spans_plane = any(
        np.linalg.norm(np.cross(a, b)) > _PARALLEL for a in directions for b in directions
    )
    generating = list(features)
    if not features:
        generating = _principal_axes(p0.inertias[0]) or [Feature(np.eye(3)[0], "x", True)]
        if len(generating) == 1:
            axis = generating[0].vector
            generating.append(Feature(_gauge_direction(robot, p0, axis, L), "gauge", True))
    elif not spans_plane:
        axis = directions[0]
        generating.append(Feature(_gauge_direction(robot, p0, axis, L), "gauge", True))
    fits = _generate(generating, PAIR_TOL * L)
    rotations = _dedupe([snap(R) for R in fits] + [np.eye(3)])

    inertia = p0.inertias[0]
    inertia_norm = max(np.linalg.norm(inertia), 1e-12)
    out = []
    for R in rotations:
        anchor_error = _match_error(R, generating, L)
        if anchor_error > PAIR_TOL:
            continue
        com_error = float(np.linalg.norm(R @ p0.coms[0] - p0.coms[0]) / L)
        inertia_error = float(np.linalg.norm(R @ inertia @ R.T - inertia) / inertia_norm)
        member = com_error <= PAIR_TOL and inertia_error <= INERTIA_TOL
        out.append(Candidate(R, anchor_error, com_error, inertia_error, member, _rounding(R, fits)))
    out.sort(key=lambda c: (not np.allclose(c.R, np.eye(3)), rank_key(c.anchor_error), *_listing_key(robot, p0, c.R)))
    return out


def _rounding(R: np.ndarray, fits: list[np.ndarray]) -> float:
    """[rad] The angle between R and the nearest fit of the same handedness (0 if R is a fit)."""
    angles = [float(np.arccos(np.clip((np.trace(F.T @ R) - 1) / 2, -1.0, 1.0)))
              for F in (_polar(F) for F in fits) if np.linalg.det(F) * np.linalg.det(R) > 0]
    close = [a for a in angles if a <= 2 * SNAP_ANGLE]
    return min(close) if close else 0.0


def _listing_key(robot: Robot, p0: Pose, R: np.ndarray) -> tuple[int, bool]:
    """How candidates are listed, independent of how they were generated.

    Where R sends the first branch (the base child whose origin is nearest R o_1), then
    rotations before reflections.
    """
    kids = robot.children(-1)
    if not kids:
        return 0, bool(np.linalg.det(R) < 0)
    target = R @ p0.origins[kids[0] + 1]
    image = int(np.argmin([np.linalg.norm(p0.origins[k + 1] - target) for k in kids]))
    return image, bool(np.linalg.det(R) < 0)
