"""The evidence behind ``--tol``'s default, written to docs/tolerance.md.

Every candidate's acceptance residual over the bundled robots, identified with tol=1 so nothing is
filtered by the residual. Elements that map the joint limits outside their ranges are left out of
any default group whatever the tolerance, so the evidence that decides the threshold is the
candidates within their limits; the others are listed too.

The widest gaps between consecutive residuals of those candidates in [GAP_LOW, GAP_HIGH] are where
a threshold changes no answer when it is scaled; the default sits in one of them (see the text).

    python tools/tolerance_evidence.py
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from morphoid import find_symmetries, load_robot
from morphoid.robot.bundled import bundled_robots
from morphoid.symmetry.acceptance import ACCEPTANCE_TESTS
from morphoid.symmetry.identify import DEFAULT_TOL

OUT = Path(__file__).resolve().parents[1] / "docs" / "tolerance.md"
GAP_LOW, GAP_HIGH = 1e-2, 1.5e-1  # below: CAD rounding everywhere; above: defects nobody calls noise
EXACT = 1e-9


@dataclass(frozen=True)
class Row:
    """One candidate: its worst acceptance residual, where it comes from, and its limits and gravity."""

    residual: float
    robot: str
    element: str
    test: str
    within_limits: bool
    keeps_gravity: bool | None
    cause: str


def rows() -> list[Row]:
    """One row per non-identity candidate that passed the kinematic stage, on every bundled robot."""
    out = []
    for name in sorted(bundled_robots()):
        group, _ = find_symmetries(load_robot(name), tol=1.0, ignore_limits=True)
        verified = [(e.name, e.verification.residuals, e.verification) for e in group.elements[1:]]
        verified += [(r.name, r.residuals, None) for r in group.rejected if r.residuals]
        causes = {r.name: r.discrepancies for r in group.rejected}
        for element, residuals, v in verified:
            test = max(ACCEPTANCE_TESTS, key=lambda k: residuals[k])
            discrepancies = v.discrepancies if v is not None else causes.get(element, ())
            cause = ""
            if discrepancies and residuals[test] >= EXACT:
                d = discrepancies[0]
                cause = f"{d.image_link} {d.quantity}"
            out.append(Row(residuals[test], name, element, test,
                           v.feasible_limits if v is not None else True,
                           None if v is None else v.preserves_gravity, cause))
    return sorted(out, key=lambda r: r.residual)


@dataclass(frozen=True)
class LimitRow:
    """One candidate's limit residual: the largest fraction of a range its image box leaves."""

    residual: float
    robot: str
    element: str
    joint: str  # the joint where it is largest, with the amount [rad | m] and the range


def limit_rows() -> list[LimitRow]:
    """The limit residual of every non-identity candidate with a joint map, on every bundled robot.

    Only the kinematics is needed (the joint map and the ranges): no dynamics is computed.
    """
    from morphoid.algebra.point_group import describe
    from morphoid.robot.kinematics import length_scale, pose
    from morphoid.symmetry.candidates import base_candidates
    from morphoid.symmetry.joint_action import derive_joint_map
    from morphoid.symmetry.limits import limit_residual

    out = []
    for name in sorted(bundled_robots()):
        robot = load_robot(name)
        p0 = pose(robot, robot.neutral())
        L = length_scale(robot, p0)
        for candidate in base_candidates(robot, p0, L):
            action = derive_joint_map(robot, candidate.R, p0, L).action
            if action is None or np.allclose(candidate.R, np.eye(3)):
                continue
            residual, joints = limit_residual(robot, action)
            where = ""
            if residual > 0:
                worst = max(range(len(robot.joints)), key=lambda i: _leave_fraction(robot, action, i))
                joint = robot.joints[worst]
                where = f"{joint.name} ({_leave(robot, action, worst):.3g} of {joint.upper - joint.lower:.3g})"
            out.append(LimitRow(residual, name, describe(candidate.R)[0], where))
    return sorted(out, key=lambda r: r.residual)


def _leave(robot, action, i: int) -> float:
    from morphoid.symmetry.limits import range_leave

    return range_leave(robot.joints[int(action.perm[i])], robot.joints[i], action.sign[i], action.offset[i])


def _leave_fraction(robot, action, i: int) -> float:
    joint = robot.joints[i]
    return _leave(robot, action, i) / max(joint.upper - joint.lower, 1e-12)


def rounding_rows() -> list[tuple[float, str]]:
    """(angle [rad], robot): how far each bundled robot's base frames fit their exact isometries.

    The largest angle per robot between a candidate and the fit it was snapped from; only the
    kinematics is read.
    """
    from morphoid.robot.kinematics import length_scale, pose
    from morphoid.symmetry.candidates import base_candidates

    rows = []
    for name in sorted(bundled_robots()):
        robot = load_robot(name)
        p0 = pose(robot, robot.neutral())
        angles = [c.rounding for c in base_candidates(robot, p0, length_scale(robot, p0))]
        if max(angles, default=0.0) > 1e-12:
            rows.append((max(angles), name))
    return sorted(rows)


WRITTEN_ANGLES = (("1.5708", np.pi / 2, "pi/2"), ("3.1416", np.pi, "pi"), ("0.785", np.pi / 4, "pi/4"),
                  ("1.571", np.pi / 2, "pi/2"), ("1.57", np.pi / 2, "pi/2"), ("3.14", np.pi, "pi"))


def rounding_section(rows: list[tuple[float, str]]) -> list[str]:
    """docs/tolerance.md's section on ROUNDING_ANGLE and SNAP_ANGLE."""
    from morphoid.symmetry.candidates import NOTED_ROUNDING, ROUNDING_ANGLE, SNAP_ANGLE

    return [
        "",
        "## Description rounding (`ROUNDING_ANGLE`)",
        "",
        "Candidate isometries are fitted to the base's joint anchors and axes (`symmetry/candidates.py`),",
        "and descriptions write their frames to a few digits. The angles they round, and by how much:",
        "",
        "| written | meant | off by [rad] |",
        "|---|---|---:|",
        *[f"| `{w}` | {name} | {abs(float(w) - exact):.1e} |" for w, exact, name in WRITTEN_ANGLES],
        "",
        f"`ROUNDING_ANGLE` = {ROUNDING_ANGLE:g} rad covers angles written to three significant digits. An",
        "isometry fitted between two such frames (a left wheel's and a right wheel's) is off the exact",
        f"one by up to twice that, so a fit within `SNAP_ANGLE` = {SNAP_ANGLE:g} rad of an exact isometry",
        "(entries 0, +-1/2, +-sqrt(2)/2, +-sqrt(3)/2, +-1) is that isometry, and siblings whose lines",
        "agree within `SNAP_ANGLE` (relative, anchors against L) share one line. Snapping hides nothing:",
        "the element is then verified against the dynamics with the exact isometry, so the rounding",
        "shows in its residuals (approximate, or broken past `--tol`), and identify says by how much the",
        f"frames missed it when that is above `NOTED_ROUNDING` = {NOTED_ROUNDING:g} rad (above a CAD export's",
        "printing noise). The next isometries a real robot has are tens of degrees away (a 16-leg ring's",
        "22.5 deg).",
        "",
        "Bundled robots whose frames fit an isometry only after snapping (the largest angle of each):",
        "",
        "| angle [rad] | robot |",
        "|---:|---|",
        *[f"| {a:.2g} | {name} |" for a, name in rows],
        "",
        "Public descriptions beside these: TurtleBot3 burger and waffle (ROBOTIS-GIT/turtlebot3) write",
        "both wheel joints with `rpy=\"-1.57 0 0\"`; with the old snapping (1e-3 on R's entries) their",
        "mirror came out tilted by 1.6 mrad, turning gravity and pairing each wheel with itself with two",
        "offsets; now it is the exact mirror, keeping gravity and swapping the wheels",
        "(tests/test_joint_map_choice.py reproduces this and `rpy=\"0 0 3.14\"` on an arm's first",
        "joint, with the exact twin as the oracle).",
        "",
    ]


def limits_section(table: list[LimitRow]) -> list[str]:
    """docs/tolerance.md's section on LIMIT_EXACT and LIMIT_TOL."""
    from morphoid.symmetry.limits import LIMIT_EXACT, LIMIT_TOL, limit_status

    nonzero = [r for r in table if r.residual > 0]
    lines = [
        "## Joint limits",
        "",
        "An element's *limit residual* is the largest fraction of a joint's range by which the image of",
        "the joint-limit box leaves the box (joint i's image range is s [lo_j, hi_j] + o, angles",
        "compared modulo a full turn). It is graded like the dynamics: exact up to",
        f"`LIMIT_EXACT` = {LIMIT_EXACT:g} (the description's rounding), approximate up to `LIMIT_TOL` =",
        f"{LIMIT_TOL:g}, broken above (rejected at the limits stage; `--ignore-limits` keeps it). The",
        "limit residual of every non-identity candidate with a joint map on the bundled robots, where",
        f"it is not zero ({len(table) - len(nonzero)} of {len(table)} are zero):",
        "",
        "| limit residual | robot | element | where (leaves by, of the range) | grade |",
        "|---:|---|---|---|---|",
        *[f"| {r.residual:.3g} | {r.robot} | {r.element} | {r.joint} | {limit_status(r.residual)} |"
          for r in nonzero if r.residual < 0.5],
        "",
        f"{sum(1 for r in nonzero if r.residual >= 0.5)} more leave by half a range or more (offset-pi maps"
        " on bounded joints, ranges that do not mirror).",
        "",
        "The rounding cluster ends more than a decade below `LIMIT_EXACT`; the first real difference",
        "is a fraction of a percent. Public descriptions tried beside these: a Menagerie quadruped's",
        "two front hip ranges end at 2.24363 and 2.29511 rad (1.6%), Valkyrie's torso yaw range is",
        "[-1.329, 1.181] (5.9%). `LIMIT_TOL` sits in the widest gap above them, between icub's neck",
        "roll (7.7%) and ANYmal C's hip abductions under a half turn (19%, ranges that differ in",
        "kind: inward and outward abduction); half turns on bounded joints leave by 50% or more.",
        "",
    ]
    return lines


def gaps(table: list[Row], count: int = 4) -> list[tuple[Row, Row, float]]:
    """The ``count`` widest multiplicative gaps between consecutive residuals in range, widest first.

    Only candidates within their joint limits count (the others never enter a default group).
    """
    inside = [r for r in table if r.within_limits and GAP_LOW <= r.residual <= GAP_HIGH]
    out = [(a, b, b.residual / a.residual) for a, b in zip(inside, inside[1:], strict=False)]
    return sorted(out, key=lambda g: -g[2])[:count]


def per_robot(table: list[Row], tol: float) -> list[tuple[str, float | None, float | None]]:
    """(robot, worst accepted, best rejected) at ``tol``, candidates within their limits."""
    out = []
    for robot in sorted({r.robot for r in table}):
        mine = [r.residual for r in table if r.robot == robot and r.within_limits]
        accepted = [x for x in mine if x <= tol]
        rejected = [x for x in mine if x > tol]
        out.append((robot, max(accepted) if accepted else None, min(rejected) if rejected else None))
    return out


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:.3g}"


def main() -> None:
    """Write docs/tolerance.md."""
    table = rows()
    feasible = [r.residual for r in table if r.within_limits and r.residual >= EXACT]
    widest = gaps(table)
    robots = per_robot(table, DEFAULT_TOL)
    contrast = [(robot, a, b) for robot, a, b in robots if a is not None and b is not None and a >= EXACT]
    alternatives = []
    for tol in (1e-2, 2e-2, 3.5e-2, 5e-2, DEFAULT_TOL, 1e-1):
        close = [x for x in feasible if tol / 1.25 <= x <= tol * 1.25]
        accepted = sum(1 for x in feasible if x <= tol)
        alternatives.append((tol, accepted, len(close)))
    lines = [
        f"# Why `--tol` defaults to {DEFAULT_TOL:g}",
        "",
        "`--tol` bounds the worst *acceptance residual* of an element, the whole-body dynamics, each",
        "quantity relative to its own scale and the worst over 128 random configurations:",
        "",
        "- `mass_matrix_js`: ||D^-1/2 (M_js(g.q) - rho M_js(q) rho^T) D^-1/2|| / ||D^-1/2 rho M_js rho^T D^-1/2||,",
        "  D its diagonal, so a light distal chain is measured against its own inertia;",
        "- `momentum_linear`, `momentum_angular`: the joint columns of the centroidal momentum matrix",
        "  A_G (pinocchio's `ccrba`), linear rows mapped by R and angular rows by det(R) R (a",
        "  pseudo-vector), each relative to its own norm; `composite_inertia`: I_G(g.q) = R I_G(q) R^T",
        "  (floating base only);",
        "- `gravity_torque`: tau_g(g.q; R g) = rho tau_g(q; g), relative to m g L; `com`: the whole-body",
        "  CoM, relative to L.",
        "",
        "A fixed base's own mass, CoM and inertia enter none of them. Below 1e-9 an element is *exact*.",
        "Per-body parameter differences are no longer part of acceptance: they are the diagnosis (ranked",
        "by how much of the deciding residual mirroring each parameter removes) and the check fingerprint.",
        "",
        "## The evidence",
        "",
        "Every candidate isometry of every robot bundled in example-robot-data that passed the",
        "kinematic stage, identified with tol=1 (generated by `python tools/tolerance_evidence.py`).",
        "Candidates that take the joint limits outside their ranges never enter a default group",
        "(`--ignore-limits` keeps them), so the threshold is decided on the others.",
        "",
        "The widest gaps between consecutive residuals of candidates within their limits, in",
        f"[{GAP_LOW:g}, {GAP_HIGH:g}] (a threshold in a gap changes no answer when moved inside it):",
        "",
        "| from | to | ratio | middle | just below | just above |",
        "|---:|---:|---:|---:|---|---|",
        *[f"| {a.residual:.3g} | {b.residual:.3g} | {r:.2f} | {np.sqrt(a.residual * b.residual):.2g} | "
          f"{a.robot} {a.element} ({a.cause or a.test}) | {b.robot} {b.element} ({b.cause or b.test}) |"
          for a, b, r in widest],
        "",
        "The default is a judgement on this evidence, and these are the alternatives:",
        "",
        "- **2e-2**, the middle of the widest gap, accepts only mirrors whose dynamics agree within",
        "  1.6% (a1's sagittal mirror, its trunk CoM 4 mm off the plane, is the last). It rejects the",
        "  cluster of copy-paste defects at 3-6% of one quantity: Solo12's front/back mirror and",
        "  half-turn (hind shoulders' product of inertia copied, 3.0% of the angular momentum of the",
        "  joint motion), talos_full's mirror (gripper motor CoMs, 3.2% of M_js), baxter's (forearm",
        "  CoMs, 4.2%), hyq's sagittal mirror (trunk CoM 2.2 cm left, 5.6%), ANYmal C's front/back",
        "  mirror (lidar CoM, 5.7%). Solo12 would be C2xC2 {e, s_xy, r180_x, s_xz}, of which only",
        "  two elements keep gravity, and ANYmal C C2.",
        f"- **{DEFAULT_TOL:g}** (the default), in the gap above that cluster (0.061 to 0.0755, talos's",
        "  mirror with its gripper motor CoMs at 6.1% of M_js against so101's wrist CoM at 7.6%), accepts",
        "  it: Solo12 keeps its order 8 (four elements keep gravity, what augmenting data recorded",
        "  under gravity uses), ANYmal C gets the K4 its users expect, and every accepted element",
        "  says which parameter produces its residual and how much of it. It rejects so100's mirror",
        "  (wrist CoM, 8.5% of M_js), bolt's front/back mirror (shoulder CoMs, 9.2% of the angular",
        "  momentum), and everything above.",
        "- **0.12**, the middle of the wider gap 0.092 to 0.148 (since the joint maps keep the limits,",
        "  more candidates reach this table, and this gap outgrew the default's), would accept those",
        "  too, with tiago_pro's mirror (arm CoM, 7.9%) and the half turns about y of go1 and laikago",
        "  (trunk CoMs, 8.2% and 8.7%, gravity-turning). They are single-body defects of 7.5-9%, the",
        "  size the default was chosen to reject; the default stays, and the ladder shows each robot's",
        "  group at 0.12.",
        "- `--tol 1e-2` or `1e-3` keep what is symmetric to CAD precision; `--kinematic-only` keeps",
        "  every kinematic symmetry and still reports the residuals; the ladder printed by",
        "  `morphoid identify` and stored in the spec gives every robot's group at every tolerance.",
        "",
        "Alternatives (candidates within their limits; 'near' counts residuals within a factor 1.25,",
        "whose status flips under a 25% change of the threshold):",
        "",
        "| --tol | accepted | near the threshold |",
        "|---:|---:|---:|",
    ]
    for tol, accepted, close in alternatives:
        mark = " (default)" if tol == DEFAULT_TOL else ""
        lines.append(f"| {tol:g}{mark} | {accepted} of {len(feasible)} | {close} |")
    lines += [
        "",
        f"## Per robot at the default ({DEFAULT_TOL:g})",
        "",
        "The worst accepted and the best rejected candidate residual of each robot (within limits,",
        "exact ones aside) and their ratio: how far the robot's answer is from changing.",
        "",
        "| robot | worst accepted | best rejected | ratio |",
        "|---|---:|---:|---:|",
    ]
    for robot, a, b in robots:
        if a is None and b is None:
            continue
        ratio_text = f"{b / a:.3g}" if a is not None and b is not None and a >= EXACT else "-"
        lines.append(f"| {robot} | {_fmt(a)} | {_fmt(b)} | {ratio_text} |")
    if contrast:
        worst = min(contrast, key=lambda x: x[2] / x[1])
        lines += ["", f"Smallest per-robot contrast: {worst[0]}, {worst[1]:.3g} accepted against "
                  f"{worst[2]:.3g} rejected ({worst[2] / worst[1]:.3g}x)."]
    lines += [
        "",
        "## Every candidate",
        "",
        "| worst residual | robot | element | worst test | within limits | keeps gravity | largest cause "
        "| at the default |",
        "|---:|---|---|---|---|---|---|---|",
    ]
    for r in table:
        if r.residual < EXACT:
            continue
        status = "accepted" if r.residual <= DEFAULT_TOL and r.within_limits else "left out"
        gravity = "-" if r.keeps_gravity is None else ("yes" if r.keeps_gravity else "no")
        lines.append(f"| {r.residual:.3g} | {r.robot} | {r.element} | {r.test} | "
                     f"{'yes' if r.within_limits else 'no'} | {gravity} | {r.cause or '-'} | {status} |")
    exact = sum(1 for r in table if r.residual < EXACT)
    lines += ["", f"{exact} further candidates are exact (< 1e-9) and not listed.", ""]
    lines += limits_section(limit_rows())
    lines += rounding_section(rounding_rows())
    OUT.write_text("\n".join(lines))
    print(f"wrote {OUT} ({len(table)} candidates); widest gaps: "
          + ", ".join(f"{a.residual:.3g}..{b.residual:.3g} ({r:.2f}x)" for a, b, r in widest))


if __name__ == "__main__":
    main()
