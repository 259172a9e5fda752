"""``identify``: the paper's algorithm for a robot's morphological symmetry group, verified.

1. Bodies and unique bodies (mass and principal moments equal within ``BODY_TOL``).
2. Candidate isometries G_B from the base body (:mod:`morphoid.symmetry.candidates`).
3. Kinematic branches, their types and instances (:mod:`morphoid.symmetry.branches`).
4. The joint-space action of each candidate (:mod:`morphoid.symmetry.joint_action`).
5. Verification at random configurations against pinocchio (:mod:`morphoid.symmetry.verify`);
   an element must also map the closed loops the tree leaves out onto each other
   (:mod:`morphoid.symmetry.loops`).
6. Classification: exact (every residual < 1e-9), approximate (<= tol) or broken, with diagnosis.
7. Closure and Cayley table (:mod:`morphoid.symmetry.elements`), generators and abstract structure
   (:mod:`morphoid.algebra.finite_group`), point group (:mod:`morphoid.algebra.point_group`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pinocchio as pin

from morphoid._numerics import SUM_DIGITS, ZERO_OFFSET, denoise, significant
from morphoid.algebra.finite_group import FiniteGroup, structure_label
from morphoid.algebra.point_group import describe, schoenflies
from morphoid.errors import MorphoidError
from morphoid.robot.kinematics import length_scale, pose
from morphoid.robot.model import Robot
from morphoid.symmetry.acceptance import ACCEPTANCE_TESTS, draw_samples
from morphoid.symmetry.branches import BranchType, branch_permutation, branch_types
from morphoid.symmetry.candidates import NOTED_ROUNDING, Candidate, base_candidates
from morphoid.symmetry.continuous import continuous_symmetry
from morphoid.symmetry.elements import (
    EXACT_TOL,
    Rejection,
    SymmetryElement,
    cayley_table,
    consistent_offsets,
)
from morphoid.symmetry.group import BodyClass, RobotInfo, SymmetryGroup
from morphoid.symmetry.joint_action import JointAction, JointMapChoice, derive_joint_map
from morphoid.symmetry.ladder import choose, ladder, subgroups
from morphoid.symmetry.limits import LIMIT_TOL, fit_offset
from morphoid.symmetry.loops import unmapped_loops
from morphoid.symmetry.verify import verify

# Evidence for the default: docs/tolerance.md (regenerate with tools/tolerance_evidence.py).
# Over the 64 bundled robots, sagittal mirrors broken only by CAD rounding, sensor placement or an
# unmirrored link reach 1.96e-2 (pr2; romeo 1.7e-2; a1's off-centre trunk 1.35e-2; Talos's copied
# forearm 1.04e-2); the nearest rejected candidates are romeo's front/back mirror (2.35e-2) and
# tiago_no_hand's (2.45e-2), and mirrors wrong by construction start at 3.6e-2.
DEFAULT_TOL = 7e-2
BODY_TOL = 1e-2
DEFAULT_SAMPLES = 128


@dataclass(frozen=True)
class Analysis:
    """The intermediate results of every stage, for ``--verbose`` and for tests."""

    body_classes: tuple[BodyClass, ...]
    candidates: tuple[Candidate, ...]
    branch_types: tuple[BranchType, ...]
    branch_permutations: dict[str, dict[str, list[int]]]  # element name -> branch label -> perm
    # element (or candidate) name -> where its joint map was chosen among equivalent ones, and why
    joint_map_choices: dict[str, tuple[JointMapChoice, ...]] = field(default_factory=dict)


def body_classes(robot: Robot, masses, inertias) -> tuple[BodyClass, ...]:
    """Group bodies whose mass and principal moments agree within BODY_TOL (relative)."""
    names = [robot.base_links[0] if robot.base_links else "base"] + [
        j.links[0] if j.links else j.name for j in robot.joints
    ]
    moments = [np.sort(np.linalg.eigvalsh(inertia)) for inertia in inertias]
    classes: list[list[int]] = []
    for k in range(len(masses)):
        for members in classes:
            r = members[0]
            scale_m = max(masses[r], masses[k], 1e-12)
            scale_i = max(np.abs(moments[r]).max(), np.abs(moments[k]).max(), 1e-12)
            if (abs(masses[r] - masses[k]) <= BODY_TOL * scale_m
                    and np.abs(moments[r] - moments[k]).max() <= BODY_TOL * scale_i):
                members.append(k)
                break
        else:
            classes.append([k])
    # As recorded: round-off (below NOISE_RTOL of the robot's largest moment) as 0, six digits.
    largest = max((float(np.abs(m).max()) for m in moments), default=0.0)
    return tuple(
        BodyClass(
            links=tuple(names[k] for k in members), mass=significant(masses[members[0]], SUM_DIGITS),
            principal_moments=tuple(significant(x) for x in denoise(moments[members[0]], largest)),
        )
        for members in classes
    )


def _status(worst: float, tol: float) -> str:
    if worst < EXACT_TOL:
        return "exact"
    return "approximate" if worst <= tol else "broken"


def _grade(check, tol: float, ignore_limits: bool) -> str:
    """The element's status: the worse of its dynamics' and its limits' (unless limits are ignored)."""
    status = _status(check.worst, tol)
    if ignore_limits:
        return status
    return max(status, check.limits_status, key=lambda s: ("exact", "approximate", "broken").index(s))


def _limit_reason(check, robot: Robot) -> str:
    ranges = {j.name: j.upper - j.lower for j in robot.joints}
    parts = [f"{joint} by {amount:.3g} ("
             + (f"{amount / ranges[joint]:.0%} of its range)" if ranges[joint] > 0 else "its range is one value)")
             for joint, amount in check.limit_violations[:3]]
    more = len(check.limit_violations) - 3
    return ("maps the joint limits outside their ranges: " + ", ".join(parts)
            + (f" (+{more} more)" if more > 0 else "")
            + f"; limit residual {check.limit_mismatch:.3g} > {LIMIT_TOL:g}; --ignore-limits keeps it")


def find_symmetries(
    robot: Robot, *, tol: float = DEFAULT_TOL, kinematic_only: bool = False,
    samples: int = DEFAULT_SAMPLES, seed: int = 0, ignore_limits: bool = False,
    keep_gravity: bool = False,
) -> tuple[SymmetryGroup, Analysis]:
    """Run the identification algorithm on a loaded robot.

    An element enters the group when its worst acceptance residual is within ``tol`` (any, with
    ``kinematic_only``), its image of the joint-limit box stays in the box (unless
    ``ignore_limits``) and, with ``keep_gravity``, it maps gravity onto itself. The group is the
    largest closed subgroup of those (:mod:`morphoid.symmetry.ladder`); the ladder lists it at every
    tolerance where it changes.
    """
    if tol <= 0:
        raise MorphoidError(f"tol must be positive, got {tol}")
    p0 = pose(robot, robot.neutral())
    L = length_scale(robot, p0)
    notes = _mass_notes(robot, p0)
    if not float(p0.masses.sum()) > 0:
        kinematic_only = True  # nothing dynamic can be verified: every element is kinematic only
    classes = body_classes(robot, p0.masses, p0.inertias)
    candidates = base_candidates(robot, p0, L)
    types = branch_types(robot)

    draws = draw_samples(robot, samples, seed)
    eligible: list[SymmetryElement] = []
    rejected: list[Rejection] = []
    loop_warnings: list[str] = []
    choices: dict[str, tuple[JointMapChoice, ...]] = {}
    rounded: dict[str, float] = {}
    for cand in candidates:
        name, words, _ = describe(cand.R)
        rounded[name] = cand.rounding
        derivation = derive_joint_map(robot, cand.R, p0, L)
        action, mismatch = derivation.action, derivation.mismatch
        if derivation.choices and not np.allclose(cand.R, np.eye(3)):  # the identity's are no news
            choices[name] = derivation.choices
        if mismatch is not None:
            rejected.append(Rejection(name, words, cand.R, "kinematics",
                                      f"{mismatch.quantity}: {mismatch.detail}"))
            continue
        check = verify(robot, cand.R, action, p0, L, tol, draws)
        element = SymmetryElement(name, words, cand.R, action, _grade(check, tol, ignore_limits), check)
        if not check.feasible_limits and not ignore_limits:
            rejected.append(Rejection(name, words, cand.R, "limits", _limit_reason(check, robot),
                                      dict(check.residuals), check.discrepancies))
        elif keep_gravity and not check.preserves_gravity:
            rejected.append(Rejection(name, words, cand.R, "gravity",
                                      "turns gravity (--keep-gravity keeps only elements that keep it)",
                                      dict(check.residuals), check.discrepancies))
        elif loose_loops := unmapped_loops(robot, cand.R, action, L):
            rejected.append(Rejection(name, words, cand.R, "loops", "; ".join(loose_loops),
                                      dict(check.residuals), check.discrepancies))
            loop_warnings += [f"{problem}; {name} is left out of the group" for problem in loose_loops]
        else:
            eligible.append(element)

    def recheck(R, action):
        check = verify(robot, R, action, p0, L, tol, draws)
        return _grade(check, tol, ignore_limits), check

    eligible = [_offsets_in_range(robot, e) for e in consistent_offsets(robot, eligible, recheck)]
    spans = subgroups(robot, eligible)
    chosen = choose(robot, eligible, None if kinematic_only else tol, spans)
    rungs = ladder(robot, eligible, spans)
    kept = [e for k, e in enumerate(eligible) if k in chosen]
    for k, element in enumerate(eligible):
        if k in chosen:
            continue
        v = element.verification
        if element.status == "broken" and not kinematic_only:
            worst_test = max(ACCEPTANCE_TESTS, key=lambda t: v.residuals[t])
            stage, reason = "dynamics", f"{worst_test} residual {v.residuals[worst_test]:.3g} > tol {tol:g}"
        else:
            stage, reason = "closure", "its products with the other elements are not symmetries"
        rejected.append(Rejection(element.name, element.words, element.R, stage, reason,
                                  dict(v.residuals), v.discrepancies))
    notes = (*notes, *(_rounding_note(e, rounded[e.name]) for e in kept if rounded[e.name] > NOTED_ROUNDING))
    cayley = cayley_table(robot, kept)
    abstract = FiniteGroup(cayley=cayley, names=tuple(e.name for e in kept))
    abstract.check_axioms()
    perms = {
        e.name: {b.label: branch_permutation(b, list(e.action.joint_map)) for b in types}
        for e in kept
    }
    info = RobotInfo(
        name=robot.name, source=robot.source, sha256=robot.sha256,
        base="floating" if robot.floating_base else "fixed",
        joints=robot.joint_infos,
        length_scale=significant(L, SUM_DIGITS), mass=significant(p0.masses.sum(), SUM_DIGITS),
        format=robot.source_format,
    )
    group = SymmetryGroup(
        robot=info, elements=tuple(kept), rejected=tuple(rejected), cayley=cayley,
        generators=tuple(kept[g].name for g in abstract.generators),
        label=structure_label(abstract), point_group=schoenflies([e.R for e in kept]),
        tol=tol, kinematic_only=kinematic_only, samples=samples,
        branches=tuple(types), branch_permutations=perms, body_classes=classes,
        warnings=(*notes, *grouped_warnings(robot.warnings), *loop_warnings), pinocchio_robot=robot, ladder=rungs,
        ignore_limits=ignore_limits, keep_gravity=keep_gravity,
        continuous=continuous_symmetry(robot, kept, L),
    )
    return group, Analysis(classes, tuple(candidates), types, perms, choices)


PLACEHOLDER_MASS = 1000.0  # [kg] a root body this heavy (or massless) on a floating base is a placeholder


def _mass_notes(robot: Robot, p0) -> tuple[str, ...]:
    """What the masses say about the run: nothing dynamic verified, or a root that looks bolted down."""
    if not float(p0.masses.sum()) > 0:
        return (f"{robot.source}: no link has a mass or an inertia, so nothing dynamic was verified: "
                "every element is a kinematic symmetry only (its residuals are zero by construction)",)
    root_mass = float(p0.masses[0])
    if robot.floating_base and robot.joints and (root_mass <= 0 or root_mass >= PLACEHOLDER_MASS):
        root = robot.base_links[0] if robot.base_links else "the root link"
        what = "is massless" if root_mass <= 0 else f"weighs {root_mass:.4g} kg"
        return (f"{root} {what}, a placeholder of a robot bolted down: if it is, identify it with "
                "fixed_base=True (its own mass then enters nothing)",)
    return ()


def _rounding_note(element: SymmetryElement, angle: float) -> str:
    return (f"{element.name}: the base's joint frames fit the exact {element.words} only to "
            f"{angle * 1e3:.2g} mrad (angles written to a few digits, such as rpy=\"1.57\"); morphoid "
            "uses the exact isometry, and its residuals say how far the robot is from it")


def grouped_warnings(warnings: tuple[str, ...]) -> tuple[str, ...]:
    """Warnings that differ only by the quoted name they start with, as one line listing the names.

    ``joint "a": ... cannot move`` for twelve joints is one warning naming the twelve.
    """
    pattern = re.compile(r'^(joint|link|body) "([^"]+)": (.*)$', re.DOTALL)
    groups: dict[tuple[str, str], list[str]] = {}
    order: list[tuple[str, str] | str] = []
    for w in warnings:
        m = pattern.match(w)
        if m is None:
            order.append(w)
            continue
        key = (m[1], m[3])
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append(m[2])
    out = []
    for item in order:
        if isinstance(item, str):
            out.append(item)
            continue
        kind, text = item
        names = groups[item]
        if len(names) == 1:
            out.append(f'{kind} "{names[0]}": {text}')
        else:
            out.append(f"{len(names)} {kind}s ({', '.join(names)}): {text}")
    return tuple(out)


def _offsets_in_range(robot: Robot, element: SymmetryElement) -> SymmetryElement:
    """The element with each revolute offset the representative (mod 2 pi) that keeps its range.

    Composing elements to make their free offsets agree wraps offsets into (-pi, pi]; the action
    is the same modulo 2 pi, only the stored number changes. An offset below ``ZERO_OFFSET`` is
    the round-off of a fit (baxter's fingers: -1.7e-11 m, its last digits the BLAS kernel's): 0.
    """
    a = element.action
    offset = np.array([fit_offset(robot.joints[int(a.perm[i])], joint, a.sign[i], a.offset[i])
                       for i, joint in enumerate(robot.joints)])
    offset = np.where(np.abs(offset) < ZERO_OFFSET, 0.0, offset) + 0.0
    if np.array_equal(offset, a.offset):
        return element
    return replace(element, action=JointAction(perm=a.perm, sign=a.sign, offset=offset, free=a.free,
                                               balls=a.balls))


def identify(
    robot: str | Path | Robot | pin.Model, *, fixed_base: bool | None = None,
    tol: float = DEFAULT_TOL, kinematic_only: bool = False, samples: int = DEFAULT_SAMPLES,
    xacro_args: dict[str, str] | None = None, package_dirs=(), seed: int = 0,
    ignore_limits: bool = False, keep_gravity: bool = False,
) -> SymmetryGroup:
    """Identify the morphological symmetry group of a robot.

    ``robot`` is a URDF/xacro path, a bundled example-robot-data name, a loaded :class:`Robot`,
    or a pinocchio model (taken as is: its root joint decides floating or fixed base).
    """
    from morphoid.robot.load import load_robot, robot_from_model

    if isinstance(robot, Robot):
        loaded = robot
    elif isinstance(robot, pin.Model):
        loaded = robot_from_model(robot)
    else:
        loaded = load_robot(robot, fixed_base=fixed_base, xacro_args=xacro_args,
                            package_dirs=package_dirs, kinematic_only=kinematic_only)
    group, _ = find_symmetries(loaded, tol=tol, kinematic_only=kinematic_only,
                               samples=samples, seed=seed, ignore_limits=ignore_limits,
                               keep_gravity=keep_gravity)
    return group
