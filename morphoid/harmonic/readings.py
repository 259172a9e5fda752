"""What each isotypic subspace makes the robot do in the world: its branch ends' phases.

The character-based description (:mod:`morphoid.reps.modes`, "front and back legs synchronized")
says that leg b does the *mirror image* of leg a's joint motion. A mirror that swaps front and
hind legs reverses the fore-aft direction, so two feet that swing forward together count there
as anti-phase: a real trot lands in "front and back legs synchronized". This module reads each
subspace through the kinematics instead. For an orthonormal basis ``T_k`` of subspace k and the
linear-velocity Jacobian ``J_b`` (3 x n_js, base frame) of branch end b at a posture fixed by the
upright elements,

    G^c_ab = J_a^c P_k J_b^c^T,     r^c_ab = G^c_ab / sqrt(G^c_aa G^c_bb),     P_k = T_k^T T_k,

along the axes c = fore-aft (x), lateral (y), vertical (z): ``r = +1`` the two ends move in phase
in the world (the same direction at the same time, for every motion of the subspace), ``-1`` in
anti-phase, ``cos(theta)`` a lag theta (2-dim irreps). For a 1-dim irrep and an element g
carrying a onto b, ``J_b = R_g J_a rho(g)^T`` at such a posture gives ``r^c = chi(g) (R_g)_cc``
exactly, hence the in-phase classes and the gait words (trot: diagonal pairs; pace: same-side
pairs; bound: front pair and hind pair; pronk: all).

The fore-aft reading does not depend on how the knees are bent (a foot's fore-aft velocity comes
from the joints' lever arms down the leg), so it names the subspace for legs configured alike and
for mirror-configured legs; the vertical reading holds for legs bent as at the posture (mirror
images) and is given beside it when it differs. Without a fore-aft motion the vertical, then the
lateral reading names it; ends that only turn (wheels, rotors) are read by their angular
velocity about the same axes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from morphoid.algebra.isotypic import IsotypicBasis
from morphoid.robot.model import Robot

AXES = ("fore-aft", "lateral", "vertical")
MOTION_TOL = 1e-9  # an axis whose share of the subspace's end motion is below this does not move
PHASE_TOL = 1e-6  # |r - 1| (|r + 1|) below this: in phase (anti-phase); exact +-1 at a symmetric posture
POSITION_TOL = 1e-6  # [m] coordinates closer than this count as equal (ends' layout)
GAITS = {  # (relation within the in-phase pairs of four ends) -> gait
    "diagonal": ("diagonal pairs in phase", "trot-like"),
    "same side": ("same-side pairs in phase", "pace-like"),
    "same end": ("front and hind pairs in phase", "bound-like"),
}


@dataclass(frozen=True, eq=False)
class BranchEnd:
    """The far end of one branch instance: a foot, a hand, a wheel's centre.

    ``position`` [m] in the base frame at the posture; ``linear`` and ``angular`` (3, nv_js) map
    joint velocities to its linear [m/s] and angular [rad/s] velocity in the base frame.
    """

    branch: str
    instance: str
    frame: str
    position: np.ndarray
    linear: np.ndarray
    angular: np.ndarray


@dataclass(frozen=True)
class WorldReading:
    """One subspace read through its branch ends: ``summary`` for tables, ``axes`` per axis."""

    index: int
    summary: str
    technical: str
    axes: tuple[tuple[str, str], ...]
    detail: str


def reading_posture(group, q_ref: np.ndarray) -> np.ndarray:
    """Joint angles where the ends are read: a posture fixed by the upright elements (legs down).

    The fixed point of the elements keeping gravity (Solo's: legs straight down), not that of
    the whole group (whose up/down mirror puts Solo's legs horizontal, where a foot cannot swing
    fore-aft); ``q_ref`` when every element keeps gravity or no such point exists. The phases do
    not depend on which upright-fixed posture is taken (``r^c = chi(g) (R_g)_cc`` at all of them).
    """
    from morphoid.errors import ExportError
    from morphoid.reps.fixed_point import joint_fixed_point
    from morphoid.reps.representations import restrict

    upright = group.gravity_keeping
    if 1 < len(upright) < group.order:
        try:
            return joint_fixed_point(restrict(group, upright))
        except ExportError:
            pass
    return np.array(q_ref, dtype=float)


def subspace_readings(group, robot: Robot, basis: IsotypicBasis | None = None,
                      technical: tuple[str, ...] | None = None) -> tuple[WorldReading, ...]:
    """Every isotypic subspace of ``TqQ_js`` read in the world, as ``decompose`` names them.

    ``basis`` defaults to the group's decomposition of ``TqQ_js`` (``Q_js``'s linear part has the
    same one) and ``technical`` to its character-based descriptions (``describe_modes``); the
    posture is :func:`reading_posture` of the group's symmetric reference configuration ``q*``
    (``q = 0`` where there is none), as in :func:`~morphoid.harmonic.decompose.harmonic_analysis`.
    """
    from morphoid.errors import ExportError
    from morphoid.reps.fixed_point import joint_fixed_point

    if basis is None or technical is None:
        from morphoid.reps.modes import describe_modes

        rep = group.rep("TqQ_js")
        basis = rep.isotypic_decomposition() if basis is None else basis
        technical = tuple(m.summary for m in describe_modes(group, rep, basis)) if technical is None else technical
    try:
        q_ref = joint_fixed_point(group)
    except ExportError:
        q_ref = np.zeros(len(group.robot.joints))
    return world_readings(group, robot, basis, reading_posture(group, q_ref), tuple(technical))


def branch_ends(group, robot: Robot, q_js: np.ndarray) -> tuple[BranchEnd, ...]:
    """The end of every instance of every branch type with two or more instances, at ``q_js`` angles.

    A branch's end is the point farthest from its deepest joint among the frames that joint
    carries (a foot frame), else the centre of mass of its body. The base sits at the identity.
    """
    model, data = robot.model, robot.model.createData()
    q = robot.neutral()
    for joint, angle in zip(robot.joints, q_js):
        if joint.nq == 2:
            q[joint.idx_q:joint.idx_q + 2] = np.cos(angle), np.sin(angle)
        elif joint.nq == 1:
            q[joint.idx_q] = angle
    pin.computeJointJacobians(model, data, q)
    pin.framesForwardKinematics(model, data, q)
    v0 = robot.v_js_offset()
    out = []
    for branch in group.branches:
        if len(branch.instances) < 2:
            continue
        for root, name in zip(branch.instances, branch.instance_names):
            leaf = _deepest_joint(robot, root)
            jid = robot.joints[leaf].pin_id
            frame, local = _end_point(model, jid)
            placement = data.oMi[jid]
            lever = placement.rotation @ local
            J = pin.getJointJacobian(model, data, jid, pin.LOCAL_WORLD_ALIGNED)[:, v0:]
            linear = J[:3] - _skew(lever) @ J[3:]
            out.append(BranchEnd(branch.label, name, frame, placement.translation + lever, linear, J[3:].copy()))
    return tuple(out)


def world_readings(group, robot: Robot, basis: IsotypicBasis, q_js: np.ndarray,
                   technical: tuple[str, ...]) -> tuple[WorldReading, ...]:
    """Read every subspace of ``basis`` (of ``TqQ_js``) through the branch ends at ``q_js``."""
    ends = branch_ends(group, robot, q_js)
    from morphoid.reps.representations import main_branch

    main = main_branch(group)
    order = sorted({e.branch for e in ends}, key=lambda b: b != (main.label if main else None))
    readings = []
    for k in range(len(basis.subspaces)):
        P = basis.projector(k)
        parts, details, axes = [], [], []
        for label in order:
            members = [e for e in ends if e.branch == label]
            noun = _noun(members, main is not None and label == main.label)
            words, per_axis = _branch_reading(members, P, noun)
            if words:
                parts.append(words)
                axes += [(f"{label} {a}" if len(order) > 1 else a, w) for a, w in per_axis]
                details.append(f"{noun} ({', '.join(e.instance for e in members)}): "
                               + "; ".join(f"{a}: {w}" for a, w in per_axis))
        summary = "; ".join(parts) if parts else technical[k]
        readings.append(WorldReading(k, summary, technical[k], tuple(axes),
                                     "; ".join(details) if details else "moves no branch end"))
    return tuple(readings)


def _branch_reading(members: list[BranchEnd], P: np.ndarray, noun: str) -> tuple[str, list[tuple[str, str]]]:
    """(summary words, [(axis, words)]) for the ends of one branch type; ("", []) if none moves."""
    per_axis = []
    scale = max(float(np.linalg.norm(e.position)) for e in members) ** 2  # [m^2]: turning at the ends' reach
    grams = {kind: np.einsum("aci,ij,bcj->cab", J, P, J)  # per axis, the Gram matrix of the ends' motions
             for kind, J in (("linear", np.stack([e.linear for e in members])),
                             ("angular", np.stack([e.angular for e in members])))}
    linear, angular = (float(np.einsum("caa->", grams[k])) for k in ("linear", "angular"))
    if linear <= MOTION_TOL * angular * scale:  # ends that only turn (wheels, rotors): their rotation
        kind, G, total = "angular", grams["angular"], angular
    else:
        kind, G, total = "linear", grams["linear"], linear
    if total <= 0.0:
        return "", []
    for c, axis in enumerate(AXES):
        if np.trace(G[c]) > MOTION_TOL * total:
            name = axis if kind == "linear" else f"turning about the {axis} axis"
            gait = kind == "linear" and axis != "lateral"  # gaits are named by swing and lift
            per_axis.append((name, _pattern(members, G[c], noun if gait else noun.replace("legs", "feet"), gait)))
    if not per_axis:
        return "", []
    readings = dict(per_axis)
    first = per_axis[0]
    words = f"{first[0]}: {first[1]}"
    if first[0] == "fore-aft" and "vertical" in readings:
        words = f"fore-aft and vertical: {first[1]}" if readings["vertical"] == first[1] else \
            f"{words}; vertical: {readings['vertical']}"
    return words, per_axis


def _pattern(members: list[BranchEnd], G: np.ndarray, noun: str, gait_words: bool) -> str:
    """Words for one axis: which ends move together, and (``gait_words``) the gait that pattern is."""
    legs = gait_words and noun == "legs"
    moving = [a for a in range(len(members)) if G[a, a] > MOTION_TOL * np.trace(G)]
    names = [members[a].instance for a in moving]
    r = {(a, b): G[a, b] / np.sqrt(G[a, a] * G[b, b]) for a in moving for b in moving}
    classes: list[list[int]] = []
    for a in moving:
        joined = [c for c in classes if any(r[a, b] > 1 - PHASE_TOL for b in c)]
        classes = [c for c in classes if c not in joined] + [sorted({a, *(x for c in joined for x in c)})]
    classes.sort()
    still = "" if len(moving) == len(members) else \
        f" ({', '.join(m.instance for i, m in enumerate(members) if i not in moving)} still)"
    if len(classes) == 1:
        if len(moving) == 2 and len(members) == 2:
            return f"both {noun} in phase" + (" (hop-like)" if legs else "")
        return (f"all {noun} in phase" + (" (pronk-like)" if legs else "")) if not still else \
            f"{', '.join(names)} in phase{still}"
    opposed = len(classes) == 2 and all(r[a, b] < -1 + PHASE_TOL for a in classes[0] for b in classes[1])
    if opposed and len(moving) == 2:
        return f"{noun} in anti-phase" + (" (walk-like)" if legs and len(members) == 2 else "") + still
    if opposed and len(moving) == 4 and [len(c) for c in classes] == [2, 2]:
        relations = {_relation(members[c[0]].position, members[c[1]].position, members) for c in classes}
        if len(relations) == 1 and (relation := relations.pop()) in GAITS:
            words, gait = GAITS[relation]
            return f"{words} ({gait})" if legs else f"{words}, the pairs in anti-phase"
    listing = lambda c: "{" + ", ".join(members[a].instance for a in c) + "}"  # noqa: E731
    if opposed:
        return f"{listing(classes[0])} in anti-phase with {listing(classes[1])}{still}"
    lags = sorted({round(float(np.degrees(np.arccos(np.clip(r[c[0], d[0]], -1, 1)))))
                   for i, c in enumerate(classes) for d in classes[i + 1:]})
    together = [listing(c) for c in classes if len(c) > 1]
    head = f"in phase: {', '.join(together)}; " if together else ""
    return f"{head}{noun} {', '.join(str(x) for x in lags)} deg apart{still}"


def _relation(p: np.ndarray, q: np.ndarray, members: list[BranchEnd]) -> str | None:
    """"diagonal", "same side" (front and hind of one side) or "same end" (left and right), from positions."""
    centre = np.mean([m.position for m in members], axis=0)
    sx = [np.sign(x) if abs(x) > POSITION_TOL else 0.0 for x in (p[0] - centre[0], q[0] - centre[0])]
    sy = [np.sign(y) if abs(y) > POSITION_TOL else 0.0 for y in (p[1] - centre[1], q[1] - centre[1])]
    if 0.0 in sx or 0.0 in sy:
        return None
    fore_aft, lateral = sx[0] != sx[1], sy[0] != sy[1]
    return {(True, True): "diagonal", (True, False): "same side", (False, True): "same end"}.get((fore_aft, lateral))


def _noun(members: list[BranchEnd], main: bool) -> str:
    below = all(m.position[2] < -POSITION_TOL for m in members)
    return "legs" if main and below else "branch ends"


def _deepest_joint(robot: Robot, root: int) -> int:
    depth = {root: 0}
    for i in range(root + 1, robot.n_js):
        parent = robot.joints[i].parent
        if parent in depth:
            depth[i] = depth[parent] + 1
    return max(depth, key=lambda i: (depth[i], -i))


def _end_point(model, jid: int) -> tuple[str, np.ndarray]:
    """(name, point in the joint frame): the farthest frame the joint carries, else its body's CoM."""
    best, name = np.zeros(3), model.names[jid]
    for frame in model.frames:
        if frame.parentJoint == jid and np.linalg.norm(frame.placement.translation) > np.linalg.norm(best):
            best, name = frame.placement.translation.copy(), frame.name
    if np.linalg.norm(best) <= POSITION_TOL:
        return f"{model.names[jid]} (centre of mass)", model.inertias[jid].lever.copy()
    return name, best


def _skew(r: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
