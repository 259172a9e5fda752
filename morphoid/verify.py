"""Verification of a candidate symmetry against the robot's own dynamics, and its diagnosis.

For an element g = (R, joint action) and random configurations q (never the ones used to derive
g), morphoid checks with pinocchio (relative residuals, worst over samples and bodies):

- ``com``: body CoMs map by R, c_phi(k)(g.q) = R c_k(q); mass-weighted RMS error   (/ L)
- ``inertia``: world-frame rotational inertias, I_phi(k)(g.q) = R I_k(q) R^T      (/ max ||I||)
- ``mass_matrix_js``: M_js(g.q) = rho(g) M_js(q) rho(g)^T                        (/ ||M_js||)
- ``mass_matrix``: the same on the floating-base M, with the base action           (/ ||M||)
- ``potential``: U(g.q; R gravity) = U(q; gravity), the environment transformed    (/ m g L)
- ``parameters``: the paired bodies' masses, CoMs, inertias, joint origins and axes at q0 and
  g.q0, each relative to its own scale (the paper's constraints on kinematic and dynamic
  parameters); this is the test that names the links that break a symmetry. The same
  comparisons, split into ``FINGERPRINT_COMPONENTS``, are each pair's fingerprint
  (``Verification.link_residuals``), which ``morphoid check`` compares with the spec.

Floors keep tiny bodies from dominating: masses below ``MASS_FLOOR`` x total mass and inertias below
``INERTIA_FLOOR`` x the largest body inertia are compared against those floors.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from .assignment import linear_sum_assignment
from .geometry import Pose, joint_anchors, pose
from .joint_action import JointAction
from .robot import Robot
from .transform import act_q, random_configurations, velocity_rep

MASS_FLOOR = 1e-3
INERTIA_FLOOR = 1e-3
LENGTH_FLOOR = 1e-2  # fraction of L under which a lever arm is compared against 0.01 L
GRAVITY = np.array([0.0, 0.0, -9.81])
TESTS = ("com", "inertia", "mass_matrix_js", "mass_matrix", "potential", "parameters")
# The tests that decide acceptance against --tol: the dynamics (mass matrices, potential energy)
# and the mass distribution in space (body CoMs, and world-frame inertias at the robot's scale,
# which carry the centroidal angular momentum). ``parameters`` compares every link pair to its own
# scale: it names the links that break an element, but a product of inertia of 5e-5 kg m^2 with the
# wrong sign on one shoulder (Solo12's hind legs, 22% of that entry) must not outvote dynamics
# that are equivariant to 1e-4.
ACCEPTANCE_TESTS = ("com", "inertia", "mass_matrix_js", "mass_matrix", "potential")


@dataclass(frozen=True)
class Discrepancy:
    """One quantity of a pair of links that differs under an element."""

    source_link: str
    image_link: str
    quantity: str  # mass | CoM | rotational inertia | joint origin | joint axis
    source_value: str
    image_value: str
    relative: float

    def __str__(self) -> str:
        if self.source_link == self.image_link:
            return (f"{self.source_link} {self.quantity} is not invariant: {self.image_value}, "
                    f"mapped {self.source_value} ({100 * self.relative:.3g}%)")
        return (f"{self.image_link} {self.quantity} {self.image_value} vs {self.source_link} "
                f"{self.source_value} mapped ({100 * self.relative:.3g}%)")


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
    ``recorded`` is the spec's relative difference of that quantity, set by ``morphoid check``.
    """

    discrepancy: Discrepancy
    target: tuple[str, str]  # ("link" | "joint", name) of the image side, where a fix goes
    components: tuple[float, ...] = ()
    recorded: float | None = None

    def __str__(self) -> str:
        text = str(self.discrepancy)
        if self.target[0] == "joint":
            text = f"joint {self.target[1]}: {text}"
        if self.recorded is not None:
            text += f", recorded {100 * self.recorded:.3g}%"
        return text


@dataclass(frozen=True)
class PairComparison:
    """Body k and its image phi_g(k), every parameter compared at q0 and g.q0."""

    key: str  # the source body's first link, under which ``Verification.link_residuals`` files it
    causes: tuple[Cause, ...]  # joint origin and axis (k > 0), then mass, CoM, inertia per link pair
    fingerprint: tuple[float, ...]  # per FINGERPRINT_COMPONENTS, the largest over the link pairs

    @property
    def worst(self) -> Cause:
        """The quantity that differs most (relative to its own scale)."""
        return max(self.causes, key=lambda c: c.discrepancy.relative)


def fmt_vec(x: np.ndarray, unit: str) -> str:
    """'[0.1, -0.2, 0] m': a vector as diagnoses print it."""
    return "[" + ", ".join(f"{v:.4g}" for v in x) + f"] {unit}"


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
                             mass_rel), target, (mass_rel,))]
    com_src = frame_img.T @ (R @ (src.com - origin_src))
    com_img = frame_img.T @ (img.com - origin_img)
    com_scale = max(np.linalg.norm(com_src), length_floor)
    out.append(Cause(Discrepancy(src.name, img.name, "CoM", fmt_vec(com_src, "m"), fmt_vec(com_img, "m"),
                                 _rel(np.linalg.norm(com_img - com_src), com_scale)),
                     target, _rel_components(com_img - com_src, com_scale)))
    inertia_src = frame_img.T @ (R @ src.inertia @ R.T) @ frame_img
    inertia_img = frame_img.T @ img.inertia @ frame_img
    diff = inertia_img - inertia_src
    inertia_scale = max(np.linalg.norm(inertia_src), inertia_floor)
    k = max(range(len(_INERTIA_ENTRIES)), key=lambda i: abs(diff[_INERTIA_ENTRIES[i]]))
    label, entry = QUANTITY_COMPONENTS["rotational inertia"][k], _INERTIA_ENTRIES[k]
    out.append(Cause(Discrepancy(src.name, img.name, "rotational inertia",
                                 f"{label} {inertia_src[entry]:.4g} kg m^2",
                                 f"{label} {inertia_img[entry]:.4g} kg m^2",
                                 _rel(np.linalg.norm(diff), inertia_scale)),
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
    q0 if already computed.
    """
    if p0 is None:
        p0 = pose(robot, robot.neutral())
    p1 = pose(robot, act_q(robot, R, action, robot.neutral()))
    phi = [0] + [int(i) + 1 for i in action.joint_map]
    # A joint is a line: its "origin" is compared as its anchor (geometry.joint_anchors), so an
    # origin written elsewhere on the same axis is the same joint.
    a0, a1 = joint_anchors(robot, p0), joint_anchors(robot, p1)
    inertia_ref = max(np.linalg.norm(p0.inertias, axis=(1, 2)).max(), 1e-12)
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
                src_key, img_key, "joint origin", fmt_vec(lever_src, "m"), fmt_vec(lever_img, "m"),
                _rel(np.linalg.norm(lever_img - lever_src), scale)),
                joint, _rel_components(lever_img - lever_src, scale)))
            axis_src, axis_img = R @ p0.axes[k], p1.axes[m]
            cosine = float(axis_src @ axis_img)
            causes.append(Cause(Discrepancy(
                src_key, img_key, "joint axis", fmt_vec(axis_src, ""), fmt_vec(axis_img, ""),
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
        for a, b in pairs:
            causes += _compare_mass(a, b, R, a0[k], a1[m], p1.rotations[m], *floors)
        fingerprint = np.zeros(len(FINGERPRINT_COMPONENTS))
        for c in causes:
            at = component_indices(c.discrepancy.quantity)
            fingerprint[at] = np.maximum(fingerprint[at], c.components)
        out.append(PairComparison(src_key, tuple(causes), tuple(float(x) for x in fingerprint)))
    return out


def parameter_discrepancies(robot: Robot, R, action: JointAction, p0: Pose, L: float) -> list[Discrepancy]:
    """The worst quantity of every body pair (see ``compare_pairs``), the robot's own floors."""
    pairs = compare_pairs(robot, R, action, L, float(p0.masses.sum()), p0)
    return [pair.worst.discrepancy for pair in pairs]


@dataclass(frozen=True)
class Verification:
    """Worst relative residual of each test, and what breaks the element."""

    residuals: dict[str, float]
    preserves_gravity: bool
    feasible_limits: bool
    limit_mismatch: float
    discrepancies: tuple[Discrepancy, ...]  # pairs over tolerance, worst first
    # The fingerprint of every body pair (``PairComparison.fingerprint``, FINGERPRINT_COMPONENTS),
    # keyed by the source body's first link: what `morphoid check` compares component by
    # component, so a 0.1% edit of any link shows even under a larger recorded difference.
    link_residuals: dict[str, tuple[float, ...]] = field(default_factory=dict)

    @property
    def worst(self) -> float:
        """The largest acceptance residual: what --tol is compared with."""
        return max(self.residuals[k] for k in ACCEPTANCE_TESTS)


def _limits_feasible(robot: Robot, action: JointAction) -> tuple[bool, float]:
    """Whether the joint position limits map onto themselves: s [lo_j, hi_j] + o = [lo_i, hi_i]."""
    worst = 0.0
    for i, joint in enumerate(robot.joints):
        src = robot.joints[int(action.perm[i])]
        if not (np.isfinite(src.lower) and np.isfinite(joint.lower)):
            continue
        lo, hi = sorted((action.sign[i] * src.lower + action.offset[i],
                         action.sign[i] * src.upper + action.offset[i]))
        if joint.type != "prismatic":  # an interval of angles is the same shifted by 2 pi
            if joint.upper - joint.lower >= 2 * np.pi - 1e-9 and src.upper - src.lower >= 2 * np.pi - 1e-9:
                continue  # a full turn maps onto itself whatever the offset
            turns = np.round((joint.lower - lo) / (2 * np.pi)) * 2 * np.pi
            lo, hi = lo + turns, hi + turns
        span = max(joint.upper - joint.lower, 1e-9)
        worst = max(worst, abs(lo - joint.lower) / span, abs(hi - joint.upper) / span)
    return worst <= 1e-6, float(worst)


@dataclass(frozen=True)
class Samples:
    """Random configurations with what the source side of every test needs, computed once."""

    qs: np.ndarray  # (N, nq)
    coms: np.ndarray  # (N, nb, 3)
    inertias: np.ndarray  # (N, nb, 3, 3)
    mass_matrices: np.ndarray  # (N, nv, nv)
    potentials: np.ndarray  # (N,) [J], gravity GRAVITY


def _full(M: np.ndarray) -> np.ndarray:
    return np.triu(M) + np.triu(M, 1).T


def draw_samples(robot: Robot, n: int, seed: int) -> Samples:
    """``n`` random configurations (see ``random_configurations``) and their source quantities."""
    model = robot.model
    data = model.createData()
    qs = random_configurations(robot, n, np.random.default_rng(seed))
    coms, inertias, mass_matrices, potentials = [], [], [], []
    for q in qs:
        p = pose(robot, q, data)
        coms.append(p.coms)
        inertias.append(p.inertias)
        mass_matrices.append(_full(pin.crba(model, data, q)))
        potentials.append(-float(p.masses @ (p.coms @ GRAVITY)))
    return Samples(qs, np.array(coms), np.array(inertias), np.array(mass_matrices), np.array(potentials))


def _conjugation(robot: Robot, R: np.ndarray, action: JointAction):
    """M -> rho(g) M rho(g)^T without dense products (a 100-joint robot makes them the cost).

    rho = diag(R, det(R) R, P) on a floating base, P the signed permutation of the joints:
    (P X)_i = sign_i X[perm_i], so the joint rows and columns are gathered and signed.
    """
    n0 = robot.v_js_offset()
    index = np.concatenate([np.arange(n0), n0 + action.perm])
    signs = np.concatenate([np.ones(n0), action.sign])
    base = velocity_rep(robot, R, action)[:n0, :n0] if n0 else None

    def conjugate(M: np.ndarray) -> np.ndarray:
        out = M[np.ix_(index, index)] * signs[:, None] * signs[None, :]
        if base is not None:
            out[:n0, :] = base @ out[:n0, :]
            out[:, :n0] = out[:, :n0] @ base.T
        return out

    return conjugate


def verify(
    robot: Robot, R: np.ndarray, action: JointAction, p0: Pose, L: float, tol: float,
    samples: Samples,
) -> Verification:
    """Check g = (R, action) at the sampled configurations against pinocchio."""
    model = robot.model
    data = model.createData()
    gqs = act_q(robot, R, action, samples.qs)
    conjugate = _conjugation(robot, R, action)
    js = slice(robot.v_js_offset(), model.nv)
    phi = np.array([0] + [int(i) + 1 for i in action.joint_map])
    total_mass = p0.masses.sum()
    # World inertias are compared at the robot's scale (the largest body inertia); per-body
    # relative differences are the ``parameters`` test, which names the links.
    inertia_scale = max(np.linalg.norm(p0.inertias, axis=(1, 2)).max(), 1e-12)
    weights = p0.masses / max(total_mass, 1e-300)
    res = dict.fromkeys(TESTS, 0.0)
    for n, gq in enumerate(gqs):
        b = pose(robot, gq, data)
        com_err = np.sqrt(weights @ np.sum((b.coms[phi] - samples.coms[n] @ R.T) ** 2, axis=1)) / L
        inertia_err = np.linalg.norm(b.inertias[phi] - R @ samples.inertias[n] @ R.T, axis=(1, 2))
        res["com"] = max(res["com"], float(com_err))
        res["inertia"] = max(res["inertia"], float(inertia_err.max()) / inertia_scale)
        Ma, Mb = samples.mass_matrices[n], _full(pin.crba(model, data, gq))
        mapped = conjugate(Ma)
        full = np.linalg.norm(Mb - mapped) / max(np.linalg.norm(Ma), 1e-300)
        Ma_js, Mb_js = Ma[js, js], Mb[js, js]
        part = np.linalg.norm(Mb_js - mapped[js, js]) / max(np.linalg.norm(Ma_js), 1e-300)
        res["mass_matrix"] = max(res["mass_matrix"], float(full))
        res["mass_matrix_js"] = max(res["mass_matrix_js"], float(part if robot.n_js else 0.0))
        u_b = -float(b.masses @ (b.coms @ (R @ GRAVITY)))
        res["potential"] = max(res["potential"], abs(u_b - samples.potentials[n]) / (total_mass * 9.81 * L))
    pairs = compare_pairs(robot, R, action, L, total_mass, p0)
    discrepancies = [pair.worst.discrepancy for pair in pairs]
    res["parameters"] = max(d.relative for d in discrepancies)
    over = sorted((d for d in discrepancies if d.relative > tol), key=lambda d: -d.relative)
    feasible, limit_mismatch = _limits_feasible(robot, action)
    return Verification(
        residuals=res,
        preserves_gravity=bool(np.allclose(R @ np.array([0.0, 0.0, 1.0]), [0.0, 0.0, 1.0], atol=1e-9)),
        feasible_limits=feasible,
        limit_mismatch=limit_mismatch,
        discrepancies=tuple(over),
        link_residuals={pair.key: pair.fingerprint for pair in pairs},
    )
