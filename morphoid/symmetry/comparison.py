"""The per-body comparison of an element: each body and its image, parameter by parameter.

For g = (R, joint action), body k and its image phi_g(k) are compared at q0 and g.q0: masses,
CoMs, rotational inertias, joint origins and axes, each relative to its own scale (the paper's
constraints on kinematic and dynamic parameters). This is not an acceptance test (that is the
whole-body dynamics, :mod:`morphoid.symmetry.acceptance`): it names the links that break an
element (:mod:`morphoid.symmetry.diagnosis` measures which of them matter) and, split into
``FINGERPRINT_COMPONENTS``, is each pair's fingerprint, which ``morphoid check`` compares with
the spec.

Floors keep tiny bodies from dominating: masses below ``MASS_FLOOR`` x total mass and inertias below
``INERTIA_FLOOR`` x the largest body inertia are compared against those floors.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from morphoid._numerics import denoise, rank_key
from morphoid.algebra.assignment import linear_sum_assignment
from morphoid.robot.kinematics import Pose, joint_anchors, pose
from morphoid.robot.model import BALL, Robot
from morphoid.symmetry.action import act_q
from morphoid.symmetry.group import Discrepancy, JointAction

MASS_FLOOR = 1e-3
INERTIA_FLOOR = 1e-3
LENGTH_FLOOR = 1e-2  # fraction of L under which a lever arm is compared against 0.01 L


# A pair's fingerprint, one absolute relative difference per component, in this order (the
# spec's ``link_residuals`` arrays): CoM (from the joint's anchor) and inertia in the image body's
# joint frame, joint origin (the lever from the parent joint's anchor) and axis in the base frame
# at q0.
FINGERPRINT_COMPONENTS = (
    "mass", "com_x", "com_y", "com_z", "ixx", "iyy", "izz", "ixy", "ixz", "iyz",
    "origin_x", "origin_y", "origin_z", "axis_x", "axis_y", "axis_z",
)
QUANTITY_COMPONENTS = {
    "mass": FINGERPRINT_COMPONENTS[0:1],
    "CoM": FINGERPRINT_COMPONENTS[1:4],
    "rotational inertia": FINGERPRINT_COMPONENTS[4:10],
    "joint origin": FINGERPRINT_COMPONENTS[10:13],
    "joint axis": FINGERPRINT_COMPONENTS[13:16],
}
_INERTIA_ENTRIES = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))  # ixx, iyy, izz, ixy, ixz, iyz


def component_indices(quantity: str) -> list[int]:
    """Positions of a quantity's components in ``FINGERPRINT_COMPONENTS``."""
    return [FINGERPRINT_COMPONENTS.index(c) for c in QUANTITY_COMPONENTS[quantity]]


def quantity_relative(quantity: str, components) -> float:
    """A quantity's ``Discrepancy.relative`` rebuilt from its fingerprint components.

    mass: the component; CoM and joint origin: the Euclidean norm; rotational inertia: the
    Frobenius norm of the symmetric difference; joint axis: 1 - |cos| = ||b - s a||^2 / 2 (unit
    axes, s the sign aligning them).
    """
    x = np.asarray(components, dtype=float)
    if quantity == "rotational inertia":
        return float(np.sqrt(x[:3] @ x[:3] + 2 * x[3:] @ x[3:]))
    if quantity == "joint axis":
        return float(x @ x / 2)
    return float(np.linalg.norm(x))


@dataclass(frozen=True)
class Cause:
    """One compared quantity of a pair of links, and where a fix goes.

    ``components`` are the quantity's fingerprint components (``QUANTITY_COMPONENTS``);
    ``recorded`` is the spec's relative difference of that quantity and ``grown`` the component
    that grew most (name, now, recorded), both set by ``morphoid check``. The message prints
    ``grown``: the check compares components, each against its own recorded value in the same
    measure, so the printed pair always shows the increase (the quantity's own percentage is
    against another scale, and its norm can shrink while one component grows).
    """

    discrepancy: Discrepancy
    target: tuple[str, str]  # ("link" | "joint", name) of the image side, where a fix goes
    components: tuple[float, ...] = ()
    recorded: float | None = None
    grown: tuple[str, float, float] | None = None

    def __str__(self) -> str:
        text = str(self.discrepancy)
        if self.target[0] == "joint":
            text = f"joint {self.target[1]}: {text}"
        if self.grown is not None:
            name, now, was = self.grown
            now_text, was_text = distinct_percentages(now, was)
            text += f"; fingerprint {name} {now_text}, recorded {was_text}"
        return text


def distinct_percentages(a: float, b: float, digits: int = 3, most: int = 6) -> tuple[str, str]:
    """``a`` and ``b`` as percentages, with more significant digits (up to ``most``) until they differ.

    Two different numbers rounded to 3 digits can print alike (0.509% and 0.509%); a grown
    component must not print equal to, or below, the value it grew from.
    """
    for d in range(digits, most + 1):
        pair = f"{100 * a:.{d}g}%", f"{100 * b:.{d}g}%"
        if pair[0] != pair[1]:
            return pair
    return pair


@dataclass(frozen=True)
class PairComparison:
    """Body k and its image phi_g(k), every parameter compared at q0 and g.q0."""

    key: str  # the source body's first link, under which ``Verification.link_residuals`` files it
    causes: tuple[Cause, ...]  # joint origin and axis (k > 0), then mass, CoM, inertia per link pair
    fingerprint: tuple[float, ...]  # per FINGERPRINT_COMPONENTS, the largest over the link pairs

    @property
    def worst(self) -> Cause:
        """The quantity that differs most (relative to its own scale)."""
        return max(self.causes, key=lambda c: rank_key(c.discrepancy.relative))


def fmt_vec(x: np.ndarray, unit: str, scale: float) -> str:
    """'[0.1, -0.2, 0] m': a vector as diagnoses print it, round-off against ``scale`` as 0.

    ``scale`` is the quantity's own (the robot's length L for a CoM or a lever, 1 for an axis):
    an entry mirrored onto the plane of symmetry comes out as 1e-17 m, and prints 0.
    """
    return "[" + ", ".join(f"{v:.4g}" for v in denoise(x, scale)) + f"] {unit}"


def _fmt_entry(label: str, value: float, scale: float) -> str:
    """'ixz -0.0001084 kg m^2': one inertia entry as diagnoses print it (round-off as 0)."""
    return f"{label} {float(denoise([value], scale)[0]):.4g} kg m^2"


def _rel(diff: float, scale: float) -> float:
    return float(diff / scale) if scale > 0 else (0.0 if diff == 0 else np.inf)


def _rel_components(diff: np.ndarray, scale: float) -> tuple[float, ...]:
    return tuple(_rel(abs(float(d)), scale) for d in diff)


def _body_link(robot: Robot, k: int) -> str:
    links = robot.base_links if k == 0 else robot.joints[k - 1].links
    return links[0] if links else (robot.joints[k - 1].name if k else "base")


@dataclass(frozen=True)
class _MassPoint:
    """A body or link at a configuration: mass, CoM and inertia in world axes."""

    name: str
    mass: float
    com: np.ndarray
    inertia: np.ndarray


def _links_of(robot: Robot, k: int, p: Pose) -> list[_MassPoint]:
    links = robot.base_links if k == 0 else robot.joints[k - 1].links
    rot, origin = p.rotations[k], p.origins[k]
    out = []
    for name in links:
        li = robot.link_inertials.get(name)
        if li is not None and li.mass > 0:
            out.append(_MassPoint(name, li.mass, origin + rot @ li.com, rot @ li.inertia @ rot.T))
    return out


def _compare_mass(src: _MassPoint, img: _MassPoint, R, origin_src, origin_img, frame_img,
                  mass_floor: float, length_floor: float, inertia_floor: float) -> list[Cause]:
    """Mass, CoM and inertia of a pair of links, the image link the target.

    Values are written in the image body's joint frame, where a maintainer fixes the URDF.
    """
    target = ("link", img.name)
    mass_scale = max(src.mass, mass_floor)
    mass_rel = _rel(abs(img.mass - src.mass), mass_scale)
    out = [Cause(Discrepancy(src.name, img.name, "mass", f"{src.mass:.4g} kg", f"{img.mass:.4g} kg",
                             mass_rel, mass_rel, "its mass"), target, (mass_rel,))]
    com_src = frame_img.T @ (R @ (src.com - origin_src))
    com_img = frame_img.T @ (img.com - origin_img)
    com_scale = max(np.linalg.norm(com_src), length_floor)
    length = length_floor / LENGTH_FLOOR  # L
    out.append(Cause(Discrepancy(src.name, img.name, "CoM", fmt_vec(com_src, "m", length),
                                 fmt_vec(com_img, "m", length),
                                 _rel(np.linalg.norm(com_img - com_src), com_scale),
                                 _rel(np.linalg.norm(com_img - com_src), length_floor / LENGTH_FLOOR), "L"),
                     target, _rel_components(com_img - com_src, com_scale)))
    inertia_src = frame_img.T @ (R @ src.inertia @ R.T) @ frame_img
    inertia_img = frame_img.T @ img.inertia @ frame_img
    diff = inertia_img - inertia_src
    inertia_scale = max(np.linalg.norm(inertia_src), inertia_floor)
    k = max(range(len(_INERTIA_ENTRIES)), key=lambda i: abs(diff[_INERTIA_ENTRIES[i]]))
    label, entry = QUANTITY_COMPONENTS["rotational inertia"][k], _INERTIA_ENTRIES[k]
    out.append(Cause(Discrepancy(src.name, img.name, "rotational inertia",
                                 _fmt_entry(label, inertia_src[entry], inertia_scale),
                                 _fmt_entry(label, inertia_img[entry], inertia_scale),
                                 _rel(np.linalg.norm(diff), inertia_scale),
                                 _rel(np.linalg.norm(diff), max(np.abs(inertia_src).max(), inertia_floor)),
                                 "its largest entry"),
                     target, _rel_components(np.array([diff[e] for e in _INERTIA_ENTRIES]), inertia_scale)))
    return out


def compare_pairs(robot: Robot, R: np.ndarray, action: JointAction, L: float, total_mass: float,
                  p0: Pose | None = None) -> list[PairComparison]:
    """Compare every body pair (k, phi(k)) at q0 and g.q0 (the paper's parameter constraints).

    Each quantity is relative to its own scale: |m' - m| / max(m, MASS_FLOOR M); CoM and joint
    origin |c' - R c| / max(|R c|, LENGTH_FLOOR L); inertia ||I' - R I R^T||_F / max(||I||_F,
    INERTIA_FLOOR max_k ||I_k||_F); joint axis 1 - |a' . R a|. A joint origin is its anchor on the
    axis line (``geometry.joint_anchors``), its lever taken from the parent's anchor. The
    fingerprint splits the same differences per component (the axis as |a' - s R a|,
    s = sign(a' . R a)). Where pinocchio merged several URDF links into one body, the links are
    paired too, so a diagnosis names the link to fix (a foot fixed to a shin), not only the body.
    ``L`` and ``total_mass`` set the floors (the recorded ones in a check); ``p0`` is the pose at
    q0 if already computed. A fixed base's own mass, CoM and inertia are not compared (no
    dynamics sees them): its pair has no causes.
    """
    if p0 is None:
        p0 = pose(robot, robot.neutral())
    p1 = pose(robot, act_q(robot, R, action, robot.neutral()))
    phi = [0] + [int(i) + 1 for i in action.joint_map]
    # A joint is a line: its "origin" is compared as its anchor (geometry.joint_anchors), so an
    # origin written elsewhere on the same axis is the same joint.
    a0, a1 = joint_anchors(robot, p0), joint_anchors(robot, p1)
    moving = 0 if robot.floating_base else 1  # a fixed base's own parameters enter nothing
    inertia_ref = max(np.linalg.norm(p0.inertias[moving:], axis=(1, 2)).max(initial=0.0), 1e-12)
    floors = (MASS_FLOOR * total_mass, LENGTH_FLOOR * L, INERTIA_FLOOR * inertia_ref)
    out = []
    for k, m in enumerate(phi):
        src_key, img_key = _body_link(robot, k), _body_link(robot, m)
        causes = []
        if k > 0:
            joint = ("joint", robot.joints[m - 1].name)
            lever_src = R @ (a0[k] - a0[robot.joints[k - 1].parent + 1])
            lever_img = a1[m] - a1[robot.joints[m - 1].parent + 1]
            scale = max(np.linalg.norm(lever_src), LENGTH_FLOOR * L)
            causes.append(Cause(Discrepancy(
                src_key, img_key, "joint origin", fmt_vec(lever_src, "m", L), fmt_vec(lever_img, "m", L),
                _rel(np.linalg.norm(lever_img - lever_src), scale),
                _rel(np.linalg.norm(lever_img - lever_src), L), "L"),
                joint, _rel_components(lever_img - lever_src, scale)))
            axis_src, axis_img = R @ p0.axes[k], p1.axes[m]
            # a ball joint is a point: no axis, nothing to compare (its cosine would read 0)
            cosine = 1.0 if robot.joints[m - 1].type == BALL else float(axis_src @ axis_img)
            causes.append(Cause(Discrepancy(
                src_key, img_key, "joint axis", fmt_vec(axis_src, "", 1.0), fmt_vec(axis_img, "", 1.0),
                1.0 - min(abs(cosine), 1.0)),
                joint, tuple(float(x) for x in np.abs(axis_img - np.copysign(1.0, cosine) * axis_src))))
        pairs = [(_MassPoint(src_key, p0.masses[k], p0.coms[k], p0.inertias[k]),
                  _MassPoint(img_key, p1.masses[m], p1.coms[m], p1.inertias[m]))]
        links_src, links_img = _links_of(robot, k, p0), _links_of(robot, m, p1)
        if len(links_src) > 1 and len(links_src) == len(links_img):
            cost = np.array([[np.linalg.norm(R @ a.com - b.com) / L
                              + abs(a.mass - b.mass) / max(a.mass, b.mass) for b in links_img]
                             for a in links_src])
            rows, cols = linear_sum_assignment(cost)
            pairs = [(links_src[r], links_img[c]) for r, c in zip(rows, cols, strict=True)]
        for a, b in pairs if k >= moving else ():
            causes += _compare_mass(a, b, R, a0[k], a1[m], p1.rotations[m], *floors)
        fingerprint = np.zeros(len(FINGERPRINT_COMPONENTS))
        for c in causes:
            at = component_indices(c.discrepancy.quantity)
            fingerprint[at] = np.maximum(fingerprint[at], c.components)
        out.append(PairComparison(src_key, tuple(causes), tuple(float(x) for x in fingerprint)))
    return out
