"""``check_robot``: whether a robot description still has the symmetry its spec records.

The gate ``morphoid check`` runs in CI. The current description is identified with the spec's
tolerance and samples, then compared with the recorded group G:

- the group: same label, order and elements (MORPHOID002); the same joints (MORPHOID005);
- every recorded g = (R_g, joint map), the map translated through joint *names*, since
  reordering a URDF's elements may change pinocchio's joint order but not the symmetry: the
  current description must have g with that very map (MORPHOID003), its acceptance residuals
  within tol (MORPHOID001);
- the fingerprint: for every body pair (k, phi_g(k)), the vector f_k of absolute relative
  differences of :data:`morphoid.symmetry.comparison.FINGERPRINT_COMPONENTS` (mass; CoM x, y, z and the six
  inertia entries in the image body's joint frame; joint origin (its anchor on the axis line,
  see :func:`morphoid.robot.kinematics.joint_anchors`) and axis x, y, z in the base frame) must not
  exceed the recorded one in any component: f_k,i > f_k,i,rec + FINGERPRINT_ATOL
  + FINGERPRINT_RTOL f_k,i,rec is a regression (MORPHOID004) naming the links, the quantity whose
  component grew, both values, and that component now and as recorded (one measure, printed with
  the digits that tell them apart).

Why those thresholds: f_k is computed at the neutral pose without random samples, and the spec
stores it to 6 significant digits. Harmless edits (reordered elements, visuals, meshes, comments)
reproduce it bit for bit (tests/test_check.py), so the threshold only has to absorb the 6-digit
rounding (one unit in the last digit is at most 1e-5 relative) and floating-point noise on exact
pairs (at most 1e-9, stored as 0). A 0.1% edit of a mass, CoM or inertia moves some component by
~1e-3 / sqrt(3) or more, a 0.1% tilt of a joint axis moves a component of a' - s R a by ~1e-3
(where 1 - |cos| moves by 5e-7): all far above 1e-9 + 1e-4 f_k,i,rec. The current f_k is computed
with the recorded length scale L and total mass, so a symmetric edit that changes the robot's size
does not move the floored comparisons (``verify.LENGTH_FLOOR``, ``MASS_FLOOR``).

Each component is compared on its own, so an edit shows even on a pair that already differs more
in another quantity or component (a 1% mass change on a pair whose CoMs differ by 5%); one number
per pair, the pair's worst, hid those. What the spec still cannot show: where pinocchio merged
several links into one body, a component is the largest over the link pairs, so an edit of one
link below another link's same component is invisible; and differences are absolute, so one that
changes sign but not size is too. Verification residuals that grew (3 digits kept, 5% margin) are
then reported, as a note (MORPHOID008): a symmetric edit moves these normalised residuals too. A
fingerprint that went down without any component growing is a note (MORPHOID007).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from morphoid._numerics import stored_measure, wrap_angle
from morphoid._version import GENERATOR
from morphoid.algebra.finite_group import structure_label
from morphoid.algebra.group_names import group_structure
from morphoid.errors import ConfigError, MorphoidError, SpecError, UnsupportedDescription, UsageError
from morphoid.geometry.witness import GEOMETRIC
from morphoid.robot.kinematics import length_scale, pose
from morphoid.robot.model import Robot
from morphoid.symmetry.acceptance import ACCEPTANCE_TESTS, TESTS, draw_samples
from morphoid.symmetry.comparison import QUANTITY_COMPONENTS, Cause, compare_pairs, component_indices, quantity_relative
from morphoid.symmetry.elements import same_element
from morphoid.symmetry.group import SymmetryGroup
from morphoid.symmetry.identify import DEFAULT_SAMPLES, DEFAULT_TOL, find_symmetries
from morphoid.symmetry.joint_action import JointAction
from morphoid.symmetry.verify import verify

FINGERPRINT_ATOL = 1e-9
FINGERPRINT_RTOL = 1e-4
RESIDUAL_ATOL = 1e-9
# A spec keeps verification residuals to 3 digits, and tools/robot_specs.py accepts 5% between
# machines for them (BLAS rounding moves the last digit): a residual that grew by more is news.
RESIDUAL_RTOL = 5e-2
R_ATOL = 1e-6  # same_element's tolerance on R_g
MAX_CAUSES_IN_MESSAGE = 3


@dataclass(frozen=True)
class Rule:
    """A kind of finding, with the stable id SARIF and annotations use."""

    id: str
    name: str
    summary: str
    level: str  # error | note


RULES = (
    Rule("MORPHOID001", "symmetry-broken",
         "A recorded symmetry no longer holds: a residual exceeds the tolerance.", "error"),
    Rule("MORPHOID002", "group-changed",
         "The symmetry group differs from the recorded or expected one.", "error"),
    Rule("MORPHOID003", "joint-map-changed",
         "A symmetry still holds but maps the joints differently (pairing, sign or offset).", "error"),
    Rule("MORPHOID004", "asymmetry-increased",
         "Links paired by a symmetry differ more than the spec records.", "error"),
    Rule("MORPHOID005", "joints-changed",
         "Joints were added, removed or renamed since the spec was recorded.", "error"),
    Rule("MORPHOID006", "order-below-minimum", "The symmetry group is smaller than --min-order.",
         "error"),
    Rule("MORPHOID007", "spec-outdated",
         "The description changed but kept (or improved) its symmetry; the spec can be regenerated.",
         "note"),
    Rule("MORPHOID008", "residual-increased",
         "A verification residual grew although no pair of links differs more than recorded.", "note"),
    Rule("MORPHOID009", "inertial-unlike-geometry",
         "A link's <inertial> contradicts its shapes: CoM outside them, an inertia unlike theirs, or the "
         "same tensor on unlike links (geometry=True / --geometry).", "note"),
)
RULE = {r.name: r for r in RULES}


@dataclass(frozen=True)
class Finding:
    """One thing the check found, e.g. a symmetry broken by one link's mass."""

    rule: Rule
    message: str  # one line, numbers included
    element: str = ""  # symmetry element, "" for the group
    target: tuple[str, str] | None = None  # ("link" | "joint", name) to point an annotation at
    causes: tuple[Cause, ...] = ()

    @property
    def level(self) -> str:
        """The finding's level: error (the check fails) or note."""
        return self.rule.level

    @property
    def links(self) -> tuple[str, ...]:
        """Every link the finding names, its target first."""
        names = [self.target[1]] if self.target and self.target[0] == "link" else []
        for c in self.causes:
            names += [c.discrepancy.image_link, c.discrepancy.source_link]
        return tuple(dict.fromkeys(names))

    @property
    def joints(self) -> tuple[str, ...]:
        """Every joint the finding names."""
        out = [self.target[1]] if self.target and self.target[0] == "joint" else []
        out += [c.target[1] for c in self.causes if c.target[0] == "joint"]
        return tuple(dict.fromkeys(out))


@dataclass(frozen=True)
class ElementCheck:
    """A recorded element and what became of it."""

    name: str
    words: str
    recorded_status: str  # exact | approximate | broken (kinematic-only specs)
    status: str  # holds | broken | changed (another joint map) | missing (not identified)
    worst: float  # acceptance residual of the recorded map on the current description
    recorded_worst: float


@dataclass(frozen=True)
class CheckResult:
    """The outcome of checking one description."""

    robot: str
    path: str  # the description file that was checked
    spec: str | None  # the spec file compared against, if any
    expected_label: str | None
    expected_order: int | None
    label: str
    order: int
    point_group: str
    tol: float
    elements: tuple[ElementCheck, ...]
    findings: tuple[Finding, ...]
    source_lines: dict[tuple[str, str], int] = field(default_factory=dict, repr=False)
    # True when the description (its expanded text's sha256) and morphoid (its version) are those
    # that wrote the unedited spec: the recorded verification stands, nothing was identified again
    recorded: bool = False

    @property
    def holds(self) -> bool:
        """True when no finding is an error."""
        return not any(f.level == "error" for f in self.findings)

    @property
    def errors(self) -> tuple[Finding, ...]:
        """The findings that fail the check."""
        return tuple(f for f in self.findings if f.level == "error")

    @property
    def title(self) -> str:
        """"C2xC2 (order 4), point group C2v"."""
        return f"{self.label} (order {self.order}), point group {self.point_group}"

    def line_of(self, finding: Finding) -> int | None:
        """Line of the finding's <link> or <joint> in the file the user edits, if known."""
        targets = [finding.target] if finding.target else []
        targets += [c.target for c in finding.causes]
        targets += [("link", name) for name in finding.links]
        for target in targets:
            if target in self.source_lines:
                return self.source_lines[target]
        return None


def fingerprint(x: float) -> float:
    """A fingerprint component as a spec stores it (6 significant digits, round-off as 0)."""
    return stored_measure(x, 6)


def increased(recorded: float, current: float) -> bool:
    """True when ``current`` is a regression of a recorded fingerprint component (module docstring)."""
    return current > recorded + FINGERPRINT_ATOL + FINGERPRINT_RTOL * recorded


def translate_action(action: JointAction, recorded_names: Sequence[str],
                     current_names: Sequence[str]) -> JointAction:
    """A recorded joint map in the current joint order, matched by joint name."""
    index = {name: i for i, name in enumerate(recorded_names)}
    current_index = {name: i for i, name in enumerate(current_names)}
    rows = [index[name] for name in current_names]
    perm = np.array([current_index[recorded_names[int(action.perm[i])]] for i in rows], dtype=int)
    balls = {current_index[recorded_names[k]]: B for k, B in action.balls.items()}
    return JointAction(perm=perm, sign=np.asarray(action.sign, dtype=float)[rows],
                       offset=np.asarray(action.offset, dtype=float)[rows], balls=balls)


def _worst(residuals: dict[str, float]) -> tuple[str, float]:
    test = max(ACCEPTANCE_TESTS, key=lambda k: residuals.get(k, 0.0))
    return test, float(residuals.get(test, 0.0))


def _joint_map_changes(robot: Robot, recorded: JointAction, current: JointAction) -> list[str]:
    """'FR_HFE <- +FL_HFE, now -FL_HFE' for every joint whose image changed."""
    names = [j.name for j in robot.joints]

    def term(action, i):
        sign = "+" if action.sign[i] > 0 else "-"
        offset = action.offset[i]
        if i in action.balls:  # a ball joint: its rotation B instead of a sign
            rows = "; ".join(" ".join(f"{x:.3g}" for x in row) for row in action.balls[i] + 0.0)
            return f"B[{rows}] {names[int(action.perm[i])]}"
        return f"{sign}{names[int(action.perm[i])]}" + (f"{offset:+.4g}" if abs(offset) > 1e-9 else "")

    changes = []
    for i in range(len(names)):
        a, b = term(recorded, i), term(current, i)
        if a != b:
            changes.append(f"{names[i]} <- {a}, now {b}")
    return changes


def _grown_causes(causes: Sequence[Cause], recorded: Sequence[float]) -> list[Cause]:
    """The causes with a component grown beyond ``recorded``.

    Each carries its quantity's recorded value and the component that grew most, as the spec
    stores both numbers (6 digits), which the message prints side by side.
    """
    out = []
    for c in causes:
        quantity = c.discrepancy.quantity
        at = component_indices(quantity)
        grown = [(fingerprint(x) - recorded[i], name, fingerprint(x), recorded[i])
                 for name, i, x in zip(QUANTITY_COMPONENTS[quantity], at, c.components, strict=True)
                 if increased(recorded[i], fingerprint(x))]
        if grown:
            was = quantity_relative(quantity, [recorded[i] for i in at])
            _, name, now, before = max(grown)
            out.append(replace(c, recorded=fingerprint(was), grown=(name, now, before)))
    return out


def _dedupe(causes: list[Cause]) -> list[Cause]:
    """One cause per pair of links and quantity (an involution shows each pair twice)."""
    seen, out = set(), []
    for c in sorted(causes, key=lambda c: -c.discrepancy.relative):
        d = c.discrepancy
        key = (frozenset((d.source_link, d.image_link)), d.quantity)
        if key not in seen:
            seen.add(key)
            out.append(c)
    return out


def _residual_increases(recorded: dict[str, float], current: dict[str, float]) -> list[str]:
    """'mass_matrix_js 2.34e-04, recorded 2.14e-04' for each verification residual that grew."""
    out = []
    for test in (t for t in TESTS if t != "parameters"):  # parameters: the fingerprint's job
        rec, now = _round3(recorded.get(test, 0.0)), _round3(current.get(test, 0.0))
        if now > rec * (1 + RESIDUAL_RTOL) + RESIDUAL_ATOL:
            out.append(f"{test} residual {now:.3g}, recorded {rec:.3g}")
    return out


def _round3(x: float) -> float:
    """A verification residual as a spec stores it (3 significant digits, round-off as 0)."""
    return stored_measure(x, 3)


def _more(items: list, shown: int = MAX_CAUSES_IN_MESSAGE) -> str:
    return f" (and {len(items) - shown} more)" if len(items) > shown else ""


def _compare_element(expected, e, loaded, current, tol, draws, names, shapes=None):
    """(ElementCheck, findings) of one recorded element on the current description.

    A ``geometric`` element (verified by the shapes, not the dynamics) is broken when the current
    shapes no longer map onto their images (``shapes``: the geometry's report on the current
    kinematic group), whatever its dynamics residual, which never verified it.
    """
    action = translate_action(e.action, expected.robot.joint_names, names)
    match = next((c for c in current.elements if same_element(c.as_pair, (e.R, action))), None)
    same_R = next((c for c in current.elements if np.allclose(c.R, e.R, atol=R_ATOL)), None)
    if match is not None:
        residuals = match.verification.residuals
    else:
        p0 = pose(loaded, loaded.neutral())
        residuals = verify(loaded, e.R, action, p0, length_scale(loaded, p0), tol, draws()).residuals
    test, worst = _worst(residuals)
    recorded_residuals = e.verification.residuals if e.verification else {}
    rec_worst = _worst(recorded_residuals)[1]

    pairs = compare_pairs(loaded, e.R, action, expected.robot.length_scale, expected.robot.mass)
    recorded_fp = e.verification.link_residuals if e.verification else {}
    regressions, improved = [], []
    for pair in pairs:
        if pair.key not in recorded_fp:
            continue
        rec = [fingerprint(float(x)) for x in recorded_fp[pair.key]]
        now = [fingerprint(x) for x in pair.fingerprint]
        if any(increased(r, n) for r, n in zip(rec, now, strict=True)):
            regressions += _grown_causes(pair.causes, rec)
        elif any(increased(n, r) for r, n in zip(rec, now, strict=True)):
            improved.append(pair.key)
    regressions = _dedupe(regressions)

    findings = []
    lost_shapes = None
    label = f"{e.name} ({e.words})"
    if match is not None:
        status = "holds"
    elif same_R is not None:
        status = "changed"
        changes = _joint_map_changes(loaded, action, same_R.action)
        first = changes[0].split(" <- ")[0] if changes else ""
        findings.append(Finding(
            RULE["joint-map-changed"],
            f"{label} holds with another joint map: {'; '.join(changes[:MAX_CAUSES_IN_MESSAGE])}"
            f"{_more(changes)} (a flipped or tilted joint axis, or swapped joint names?)",
            e.name, ("joint", first) if first else None))
    else:
        geometric = e.status == GEOMETRIC
        lost_shapes = shapes.element(e.name) if geometric and shapes is not None else None
        if lost_shapes is not None and lost_shapes.mirrored(shapes.tol):
            lost_shapes = None  # mirrored, but no longer in a closed group of such elements
        status = "broken" if lost_shapes is not None or (not geometric and (worst > tol or e.status == "broken")) \
            else "missing"
    if status == "broken" and lost_shapes is not None:
        worst_pair = lost_shapes.residuals[0]
        where = worst_pair.parts[0] if worst_pair.parts else worst_pair
        findings.append(Finding(
            RULE["symmetry-broken"],
            f"{label}, verified by geometry, no longer holds: its shapes are not mirrored (worst "
            f"{lost_shapes.worst:.2g} of a link's size > tol {shapes.tol:g}): "
            f"{worst_pair.describe(expected.robot.length_scale)}",
            e.name, ("link", where.link)))
    elif status == "broken":
        # The pairs that moved explain the break; pairs over tol that were already recorded so
        # (Solo12's copied shoulder products of inertia) are not news.
        causes = regressions or _dedupe([c for pair in pairs for c in pair.causes
                                         if c.discrepancy.relative > tol])
        text = "; ".join(str(c) for c in causes[:MAX_CAUSES_IN_MESSAGE])
        findings.append(Finding(
            RULE["symmetry-broken"],
            f"{label} no longer holds: {test} residual {worst:.3g} > tol {tol:g} (recorded "
            f"{rec_worst:.3g})" + (f"; {text}{_more(causes)}" if text else ""),
            e.name, causes[0].target if causes else None, tuple(causes)))
    else:
        for c in regressions:
            findings.append(Finding(
                RULE["asymmetry-increased"], f"{label}: {c}", e.name, c.target, (c,)))
        grown = _residual_increases(recorded_residuals, residuals) if not regressions else []
        if grown:
            # A note, not an error: a symmetric edit (four lighter legs) moves these normalised
            # residuals too, while a one-sided edit the fingerprint cannot see (one link of a
            # merged body, under another link's larger difference) shows only here.
            findings.append(Finding(
                RULE["residual-increased"],
                f"{label}: {'; '.join(grown)}; no pair of links differs more than recorded",
                e.name))
    if improved and status == "holds":
        findings.append(Finding(
            RULE["spec-outdated"], f"{label}: {', '.join(improved)} now closer to their images than "
            "recorded; regenerate the spec to tighten the check", e.name, ("link", improved[0])))
    return ElementCheck(e.name, e.words, e.status, status, worst, rec_worst), findings


def _blame(findings: list[Finding]) -> list[Finding]:
    """Point each finding at the link it shares with the most other findings.

    An edit of one link breaks every pair that link belongs to (under each element), while the
    links it is paired with appear once: the common link is the one to fix.
    """
    counts = Counter(link for f in findings for c in f.causes
                     for link in {c.discrepancy.source_link, c.discrepancy.image_link})
    out = []
    for f in findings:
        if not f.causes or f.target is None or f.target[0] != "link":
            out.append(f)
            continue
        d = f.causes[0].discrepancy
        best = max((d.image_link, d.source_link), key=lambda name: counts[name])
        out.append(Finding(f.rule, f.message, f.element, ("link", best), f.causes))
    return out


def expected_structure(expect_group: str | None) -> str | None:
    """The isomorphism type ``expect_group`` names (``K4``, ``C2v``, ``D2`` -> ``C2xC2``), or None.

    Groups compare by structure, so the abstract label, the point group and MorphoSymm's label of
    one group all hold; a name that names no group is a UsageError, before any work.
    """
    if expect_group is None:
        return None
    try:
        return group_structure(expect_group)
    except UsageError as e:
        raise UsageError(f"expect_group={e}") from e


def check_robot(
    robot: str | Path | Robot,
    expected: SymmetryGroup | str | Path | None = None,
    *,
    expect_group: str | None = None,
    min_order: int | None = None,
    tol: float | None = None,
    fixed_base: bool | None = None,
    xacro_args: dict[str, str] | None = None,
    package_dirs: Sequence[str | Path] = (),
    samples: int | None = None,
    geometry: bool = False,
    recheck: bool = False,
) -> CheckResult:
    """Check a description against a recorded spec, a group label and/or a minimum order.

    A URDF or xacro whose expanded text has the sha256 the spec records, checked by the morphoid
    version that wrote the spec (unedited since: its ``document_sha256`` matches), with the spec's
    own identification settings, is not identified again: the identification is deterministic,
    so it would find the recorded group, and the result says so (``CheckResult.recorded``).
    ``recheck`` identifies it all the same.

    With ``geometry``, each link's ``<inertial>`` is also held against its visual shapes
    (:mod:`morphoid.geometry.inertials`): a note (MORPHOID009) per contradiction, on the link.
    A spec whose elements are ``geometric`` (the shapes verified them, not the dynamics) is
    checked by the shapes again (:func:`morphoid.geometry.geometric_group` of the current
    kinematic symmetries), its robot loaded whatever its inertias: an element whose shapes no
    longer map onto their images is broken (MORPHOID001) on the link that differs most.

    ``expected`` is a :class:`SymmetryGroup` or the path of its spec; its tol, samples,
    kinematic-only flag and base type are used unless overridden. Raises
    :class:`~morphoid.errors.MorphoidError` subclasses on bad input (exit code 2 in the CLI).
    """
    from morphoid.robot.load import load_robot

    spec_path = None
    if isinstance(expected, (str, Path)):
        spec_path = str(expected)
        expected = SymmetryGroup.load(expected)
    if expected is None and expect_group is None and min_order is None:
        raise UsageError("nothing to check against: pass expected=SPEC, expect_group=LABEL or "
                         "min_order=N")
    if min_order is not None and min_order < 1:
        raise UsageError(f"min_order=N must be at least 1, got {min_order}")
    wanted = expected_structure(expect_group)
    if fixed_base is None and expected is not None:
        fixed_base = expected.robot.base == "fixed"
    # a spec the geometry verified (identify --geometry) is checked by the geometry again: its
    # robot may have inertias the dynamics cannot use, so they are not required here either
    geometric = expected is not None and any(e.status == GEOMETRIC for e in expected.elements)
    # (its shapes, mesh files the description's sha256 does not cover, are read again too)
    if not recheck and not geometry and not geometric and expected is not None and not isinstance(robot, Robot) \
            and _recorded_stands(expected, robot, tol, samples, fixed_base, xacro_args, package_dirs):
        return _recorded_result(robot, expected, spec_path, wanted, expect_group, min_order)
    if isinstance(robot, Robot):
        loaded = robot
    else:
        loaded = load_robot(robot, fixed_base=fixed_base, xacro_args=xacro_args,
                            package_dirs=package_dirs, kinematic_only=geometric)
    if expected is not None and expected.robot.format != loaded.source_format:
        where = spec_path or "the spec"
        raise SpecError(f"{where}: recorded from a {expected.robot.format.upper()} description, but "
                        f"{_description_path(robot, loaded) or loaded.name} is {loaded.source_format.upper()}; "
                        f"pass the spec recorded from this file (for MJCF files: the one under robot_specs/mjcf)")
    tol = tol if tol is not None else (expected.tol if expected is not None else DEFAULT_TOL)
    samples = samples or (expected.samples if expected is not None else DEFAULT_SAMPLES)
    kinematic_only = bool(expected.kinematic_only) if expected is not None else False
    current, _ = find_symmetries(loaded, tol=tol, kinematic_only=kinematic_only or geometric, samples=samples)
    shapes = None
    if geometric:
        from morphoid.geometry import geometric_group, load_geometry

        where = loaded.source if isinstance(robot, Robot) else robot
        current, shapes = geometric_group(current, load_geometry(where, xacro_args=xacro_args,
                                                                 package_dirs=package_dirs))

    findings: list[Finding] = []
    elements: list[ElementCheck] = []
    if expected is not None:
        elements, findings = _compare(expected, loaded, current, tol, samples, shapes)
    if wanted is not None and structure_label(current.finite_group) != wanted:
        named = expect_group if wanted == expect_group else f"{expect_group} ({wanted})"
        findings.append(Finding(RULE["group-changed"], f"group {current.title}, expected {named}"))
    if min_order is not None and current.order < min_order:
        findings.append(Finding(RULE["order-below-minimum"],
                                f"group {current.title} has order {current.order} < --min-order "
                                f"{min_order}"))
    if geometry:
        from morphoid.geometry import inertial_findings, load_geometry

        shapes = load_geometry(loaded.source if isinstance(robot, Robot) else robot, kind="visual",
                               xacro_args=xacro_args, package_dirs=package_dirs)
        findings += [Finding(RULE["inertial-unlike-geometry"], f.message, target=("link", f.link))
                     for f in inertial_findings(loaded, shapes)]
    return CheckResult(
        robot=loaded.name, path=_description_path(robot, loaded), spec=spec_path,
        expected_label=expected.label if expected is not None else expect_group,
        expected_order=expected.order if expected is not None else None,
        label=current.label, order=current.order, point_group=current.point_group, tol=tol,
        elements=tuple(elements), findings=tuple(findings), source_lines=dict(loaded.source_lines),
    )


def _recorded_stands(expected: SymmetryGroup, robot, tol, samples, fixed_base, xacro_args, package_dirs) -> bool:
    """Identifying ``robot`` again would reproduce ``expected``: same description, morphoid and settings."""
    from morphoid.robot.load import description_sha256

    same_settings = (tol in (None, expected.tol) and (not samples or samples == expected.samples)
                     and fixed_base == (expected.robot.base == "fixed")
                     and not expected.ignore_limits and not expected.keep_gravity)  # what the check identifies with
    if not same_settings or expected.written_by != GENERATOR or expected.robot.format != "urdf" \
            or not expected.robot.sha256:
        return False
    return description_sha256(robot, xacro_args=xacro_args, package_dirs=package_dirs) == expected.robot.sha256


def _recorded_result(robot, expected: SymmetryGroup, spec_path, wanted, expect_group, min_order) -> CheckResult:
    """The check of an unchanged description: the recorded group and residuals, as identification would give."""
    findings = []
    if wanted is not None and structure_label(expected.finite_group) != wanted:
        named = expect_group if wanted == expect_group else f"{expect_group} ({wanted})"
        findings.append(Finding(RULE["group-changed"], f"group {expected.title}, expected {named}"))
    if min_order is not None and expected.order < min_order:
        findings.append(Finding(RULE["order-below-minimum"],
                                f"group {expected.title} has order {expected.order} < --min-order {min_order}"))
    elements = []
    for e in expected.elements[1:]:
        worst = _worst(e.verification.residuals if e.verification else {})[1]
        elements.append(ElementCheck(e.name, e.words, e.status, "holds", worst, worst))
    return CheckResult(
        robot=expected.robot.name, path=_description_path(robot, None), spec=spec_path,  # as recorded
        expected_label=expected.label, expected_order=expected.order, label=expected.label,
        order=expected.order, point_group=expected.point_group, tol=expected.tol,
        elements=tuple(elements), findings=tuple(findings), recorded=True,
    )


def _compare(expected: SymmetryGroup, loaded: Robot, current: SymmetryGroup, tol: float,
             samples: int, shapes=None) -> tuple[list[ElementCheck], list[Finding]]:
    names = [j.name for j in loaded.joints]
    recorded = expected.robot.joint_names
    findings: list[Finding] = []
    elements: list[ElementCheck] = []
    if sorted(names) != sorted(recorded):
        added = sorted(set(names) - set(recorded))
        removed = sorted(set(recorded) - set(names))
        parts = ([f"added {', '.join(added)}"] if added else []) + (
            [f"removed {', '.join(removed)}"] if removed else [])
        findings.append(Finding(
            RULE["joints-changed"], f"joints {'; '.join(parts)} since the spec was recorded "
            "(regenerate it with morphoid identify if intended)", "",
            ("joint", added[0]) if added else None))
    else:
        cache: list = []

        def draws():
            if not cache:  # the verification samples, drawn only if an element must be re-verified
                cache.append(draw_samples(loaded, samples, 0))
            return cache[0]

        for e in expected.elements[1:]:  # elements[0], the identity, holds by definition
            check, found = _compare_element(expected, e, loaded, current, tol, draws, names, shapes)
            elements.append(check)
            findings += found
        findings = _blame(findings)
    # Broken elements have their own finding; say here why the others were not identified.
    why = {x.name: f"{x.stage}: {x.reason}" for x in current.rejected}
    missing = {e.name for e in elements if e.status == "missing"}
    # a description edit that takes an element's joint limits outside their ranges (a flipped
    # axis) loses it at the limits stage: the reason names the joints
    left_out = {x.name for x in current.rejected if x.stage in ("limits", "gravity")}
    lost = [n + (f" ({why[n]})" if n in why and (n in missing or n in left_out) else "")
            for n in expected.names if n not in current.names]
    gained = [n for n in current.names if n not in expected.names]
    if expected.label != current.label or expected.order != current.order or lost or gained:
        parts = ([f"lost {', '.join(lost)}"] if lost else []) + (
            [f"gained {', '.join(gained)}"] if gained else [])
        findings.insert(0, Finding(
            RULE["group-changed"],
            f"group {current.title}, recorded {expected.title}" + (f": {'; '.join(parts)}" if parts else "")))
    if current.robot.sha256 != expected.robot.sha256 and not any(f.level == "error" for f in findings):
        findings.append(Finding(RULE["spec-outdated"],
                                "the description changed since the spec was recorded (sha256) but "
                                "keeps its symmetry"))
    return elements, findings


def _description_path(robot, loaded: Robot) -> str:
    if isinstance(robot, Robot):
        return loaded.source
    path = Path(str(robot))
    if path.is_file():
        return str(path)
    from morphoid.robot.bundled import resolve_robot

    return str(resolve_robot(str(robot))[0])


# ----------------------------------------------------------------------------- MorphoSymm configs
def check_morphosymm(
    robot: str | Path | Robot,
    config_path: str | Path,
    *,
    document: dict | None = None,
    tol: float | None = None,
    xacro_args: dict[str, str] | None = None,
    package_dirs: Sequence[str | Path] = (),
    samples: int | None = None,
) -> CheckResult:
    """Audit a (hand-written) MorphoSymm robot config against the robot's dynamics.

    Entry k of ``permutation_*``/``reflection_*`` is paired with generator k of the label's fixed
    group, R_k from :func:`morphoid.io.morphosymm.convention`; with ``q_zero`` it is the joint action
    MorphoSymm applies (:func:`morphoid.io.morphosymm.entry_action`). Each generator is verified like
    any spec element (:func:`morphoid.symmetry.verify.verify`: CoMs, inertias, mass matrices, potential,
    at random configurations); when all hold, so is every element they generate. A generator
    that does not hold is a MORPHOID001 finding naming the joints whose sign, permutation or zero
    differs from the robot's own symmetry with that R, and the corrected entries.
    """
    from morphoid.io.morphosymm import entry_action, read_config, read_config_document
    from morphoid.robot.load import load_robot

    config_path = str(config_path)
    document = read_config_document(config_path) if document is None else document
    fixed_base = bool(document.get("fix_base", False))
    try:
        loaded = robot if isinstance(robot, Robot) else load_robot(
            robot, fixed_base=fixed_base or None, xacro_args=xacro_args, package_dirs=package_dirs)
    except UnsupportedDescription as e:
        if fixed_base and "free joint" in str(e):  # the config asked for it, not a flag the user passed
            raise ConfigError(f"{config_path}: fix_base: true, but {robot} has a free joint, so its base "
                              "floats; set fix_base: false, or remove the free joint to audit it with its "
                              "base fixed") from e
        raise
    joints = loaded.joint_infos
    config = read_config(document, config_path, joints)
    tol = DEFAULT_TOL if tol is None else tol
    samples = samples or DEFAULT_SAMPLES
    current, _ = find_symmetries(loaded, tol=tol, samples=samples)
    p0 = pose(loaded, loaded.neutral())
    L = length_scale(loaded, p0)
    draws = draw_samples(loaded, samples, 0)
    names = [j.name for j in loaded.joints]

    findings: list[Finding] = []
    elements: list[ElementCheck] = []
    generated: list[tuple[np.ndarray, JointAction]] = []
    for entry in config.entries:
        action = entry_action(config, entry, joints)
        generated.append((entry.R, action))
        result = verify(loaded, entry.R, action, p0, L, tol, draws)
        test, worst = _worst(result.residuals)
        words = f"generator {entry.index + 1} of {config.label}"
        holds = worst <= tol
        elements.append(ElementCheck(entry.name, words, "hand-written", "holds" if holds else "broken",
                                     worst, 0.0))
        if not holds:
            findings.append(_config_finding(config, entry, action, current, names, test, worst, tol))
    if all(e.status == "holds" for e in elements):
        findings += _check_generated(config, loaded, generated, p0, L, tol, draws, elements)
    return CheckResult(
        robot=loaded.name, path=_description_path(robot, loaded), spec=config_path,
        expected_label=config.label, expected_order=config.convention.order,
        label=current.label, order=current.order, point_group=current.point_group, tol=tol,
        elements=tuple(elements), findings=tuple(findings), source_lines=dict(loaded.source_lines),
    )


def _check_generated(config, loaded, generated, p0, L, tol, draws, elements) -> list[Finding]:
    """Every element the generators generate: the relations hold and each is a symmetry."""
    from morphoid.algebra.point_group import describe
    from morphoid.symmetry.elements import compose

    closure = [(np.eye(3), JointAction(perm=np.arange(loaded.n_js), sign=np.ones(loaded.n_js),
                                       offset=np.zeros(loaded.n_js)))]
    frontier = list(closure)
    while frontier and len(closure) <= 4 * config.convention.order:
        a = frontier.pop()
        for g in generated:
            b = compose(loaded, a, g)
            if not any(same_element(b, c) for c in closure):
                closure.append(b)
                frontier.append(b)
    if len(closure) != config.convention.order:
        clash = next(describe(b[0])[0] for b in closure
                     if sum(np.allclose(b[0], c[0], atol=R_ATOL) for c in closure) > 1)
        return [Finding(RULE["joint-map-changed"],
                        f"the entries do not generate {config.label} (order "
                        f"{config.convention.order}) but {len(closure)} joint maps: {clash} gets two "
                        "different ones, so MorphoSymm's representation is not a homomorphism")]
    findings = []
    shown = {e.name for e in elements}
    for R, action in closure[1:]:
        name = describe(R)[0]
        if name in shown:
            continue
        result = verify(loaded, R, action, p0, L, tol, draws)
        test, worst = _worst(result.residuals)
        ok = worst <= tol
        elements.append(ElementCheck(name, f"generated in {config.label}", "hand-written",
                                     "holds" if ok else "broken", worst, 0.0))
        if not ok:
            findings.append(Finding(RULE["symmetry-broken"],
                                    f"{name} (generated in {config.label}) does not hold: {test} "
                                    f"residual {worst:.3g} > tol {tol:g}", name))
    return findings


def _config_finding(config, entry, action, current, names, test, worst, tol) -> Finding:
    """MORPHOID001 for a generator entry: which joints are wrong and the corrected entries."""
    label = f"{entry.name} (generator {entry.index + 1} of {config.label})"
    head = (f"{label} does not hold as written in {Path(config.path).name}: {test} residual "
            f"{worst:.3g} > tol {tol:g}")
    truth = next((e for e in current.elements if np.allclose(e.R, entry.R, atol=R_ATOL)), None)
    if truth is None:
        rejected = next((r for r in current.rejected if np.allclose(r.R, entry.R, atol=R_ATOL)), None)
        why = (f"identification rejects {entry.name} ({rejected.stage}: {rejected.reason})"
               if rejected is not None else f"{entry.name} is not even a kinematic candidate")
        return Finding(RULE["symmetry-broken"],
                       f"{head}; {why}, so {current.robot.name}'s group is {current.title} and "
                       f"{config.label} cannot hold; export the largest label it has with morphoid "
                       "export --to morphosymm", entry.name)
    right = truth.action
    k = entry.index
    wrong_perm = [names[i] for i in range(len(names)) if int(right.perm[i]) != int(action.perm[i])]
    wrong_sign = [names[i] for i in range(len(names))
                  if int(right.perm[i]) == int(action.perm[i]) and right.sign[i] != action.sign[i]]
    parts = []
    if wrong_perm:
        parts.append(f"joints paired wrongly: {', '.join(wrong_perm)}")
    if wrong_sign:
        parts.append(f"joints with the wrong sign: {', '.join(wrong_sign)}")
    exported = _exported_entries(current, config)
    if exported is not None and truth.name in exported["morphoid_generators"]:
        j = exported["morphoid_generators"].index(truth.name)
        keys = ["permutation_TqQ_js", "reflection_TqQ_js"]
        if wrong_perm or wrong_sign:
            keys += ["permutation_Q_js", "reflection_Q_js"]
        fixes = [f"{key}[{k}] = {exported[key][j]}" for key in keys]
        if not wrong_perm and not wrong_sign:  # the signed permutation is right: q_zero is not
            bad = [names[i] for i in range(len(names))
                   if abs(wrap_angle(exported["offsets"][j][i] - action.offset[i])) > 1e-6]
            parts.append(f"q_zero gives the wrong offsets at: {', '.join(bad) or '(none)'}")
            fixes.append(f"q_zero = {exported['q_zero']}")
    else:
        fixes = [f"permutation_TqQ_js[{k}] = {[int(p) for p in right.perm]}",
                 f"reflection_TqQ_js[{k}] = {[int(x) for x in right.sign]}"]
        if not wrong_perm and not wrong_sign:
            parts.append("the offsets it needs are not linear about any q_zero")
    corrected = verify_corrected(current, truth)
    text = (f"{head}; {'; '.join(parts)}; corrected entries (residual {corrected:.1e}): "
            f"{'; '.join(fixes)}")
    first = (wrong_perm or wrong_sign or [""])[0]
    return Finding(RULE["symmetry-broken"], text, entry.name, ("joint", first) if first else None)


def verify_corrected(current: SymmetryGroup, element) -> float:
    """The acceptance residual of the robot's own element (what the corrected entries give)."""
    return _worst(element.verification.residuals)[1] if element.verification else 0.0


def _exported_entries(current: SymmetryGroup, config) -> dict | None:
    """What ``morphoid export`` writes for the config's label (None if it cannot), with offsets."""
    from morphoid.io.morphosymm import morphosymm_config
    from morphoid.reps.fixed_point import fixed_point_offsets, joint_fixed_point
    from morphoid.reps.representations import restrict

    names = [e.name for e in current.elements
             if any(np.allclose(e.R, R, atol=R_ATOL) for R in config.convention.rotations)]
    try:
        exported = morphosymm_config(current, subgroup=names)
        if exported.plan.label != config.label and exported.plan.group.order != config.convention.order:
            return None
        sub = restrict(current, names)
        offsets = fixed_point_offsets(sub, joint_fixed_point(sub))
    except MorphoidError:
        return None
    doc = dict(exported.document)
    doc["offsets"] = [offsets[sub.names.index(n)] for n in doc["morphoid_generators"]]
    return doc

