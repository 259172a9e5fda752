"""The geometry's verdict on a group: every element (kept or rejected) checked on the shapes.

:func:`geometry_report` compares, for each element of the group and each candidate rejected after
its joint action was derived (stages dynamics, closure, limits, gravity, loops), the shapes of
every body with its image's (:mod:`morphoid.geometry.mirror`). :func:`geometric_group` is the
group the geometry verifies where the inertias cannot: among the kinematic symmetries (identified
with ``kinematic_only``), the largest closed subgroup whose elements all map the shapes onto
themselves within :data:`~morphoid.geometry.mirror.GEOMETRY_TOL`; its elements are marked
``geometric`` (verified by geometry, not by dynamics).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from morphoid.algebra.finite_group import FiniteGroup, structure_label
from morphoid.algebra.point_group import schoenflies
from morphoid.errors import MorphoidError
from morphoid.geometry.inertials import InertialFinding, inertial_findings
from morphoid.geometry.mirror import GEOMETRY_TOL, PairResidual, geometry_residuals, worst
from morphoid.geometry.shapes import RobotGeometry
from morphoid.robot.kinematics import pose
from morphoid.symmetry.elements import Rejection, cayley_table
from morphoid.symmetry.group import SymmetryGroup
from morphoid.symmetry.joint_action import derive_joint_action
from morphoid.symmetry.ladder import choose, subgroups

__all__ = ["GEOMETRIC", "ElementGeometry", "GeometryReport", "geometric_group", "geometry_report"]

GEOMETRIC = "geometric"  # the status of an element verified by geometry instead of dynamics
_DERIVED_STAGES = ("dynamics", "closure", "limits", "gravity", "loops")  # a joint action exists
SHOWN_PAIRS = 3


@dataclass(frozen=True)
class ElementGeometry:
    """One element's shape residuals, worst pair first."""

    name: str
    words: str
    stage: str  # "" for an element of the group, else the stage that rejected it
    residuals: tuple[PairResidual, ...]

    @property
    def worst(self) -> float:
        """The largest relative residual over the body pairs (0 without geometry)."""
        return worst(self.residuals)

    def mirrored(self, tol: float = GEOMETRY_TOL) -> bool:
        """Every body's shapes map onto its image's within ``tol`` of their size."""
        return self.worst <= tol


@dataclass(frozen=True)
class GeometryReport:
    """The geometry's verdict on every element, and the mesh files that could not be read."""

    kind: str  # collision | visual
    tol: float
    length_scale: float  # L [m]
    elements: tuple[ElementGeometry, ...]
    missing: tuple[str, ...] = ()
    links_with_geometry: int = 0
    inertials: tuple[InertialFinding, ...] = ()  # <inertial> tags the shapes contradict

    def element(self, name: str) -> ElementGeometry | None:
        """The entry of element ``name``, or None."""
        return next((e for e in self.elements if e.name == name), None)

    def lines(self, limit: int = SHOWN_PAIRS) -> list[str]:
        """The diagnosis in words: one line per element, then its worst pairs above tol."""
        out = []
        for e in self.elements:
            where = "" if not e.stage else f" (rejected: {e.stage})"
            verdict = "mirrored" if e.mirrored(self.tol) else "not mirrored"
            out.append(f"{e.name}{where}: shapes {verdict}, worst {e.worst:.2g} of a link's size")
            bad = [r for r in e.residuals if r.relative > self.tol][:limit]
            out += [f"  {r.describe(self.length_scale)}" for r in bad]
        out += [f"inertial against its shapes: {f.message}" for f in self.inertials]
        out += [f"mesh not read: {m}" for m in self.missing]
        return out

    def to_dict(self) -> dict:
        """JSON-ready: per element its worst residual and the pairs above tol."""
        return {
            "kind": self.kind, "tol": self.tol, "missing": list(self.missing),
            "inertials": [{"kind": f.kind, "link": f.link, "other": f.other, "message": f.message}
                          for f in self.inertials],
            "elements": {
                e.name: {
                    "stage": e.stage or "group", "worst": _finite(e.worst), "mirrored": e.mirrored(self.tol),
                    "pairs": [{"link": r.link, "image": r.image, "method": r.method,
                               "distance_m": _finite(r.distance), "relative": _finite(r.relative),
                               "detail": r.detail} for r in e.residuals if r.relative > self.tol],
                } for e in self.elements
            },
        }


def _finite(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def geometry_report(group: SymmetryGroup, geometry: RobotGeometry, tol: float = GEOMETRY_TOL,
                    inertial_shapes: RobotGeometry | None = None) -> GeometryReport:
    """The shape residuals of the group's elements and of its rejected candidates that have an action.

    The ``<inertial>`` tags are held against ``inertial_shapes`` (the visual ones are better: a
    collision model is often a simplified part of the link), else against ``geometry``.
    """
    robot = group.pinocchio_robot
    if robot is None:
        raise MorphoidError("geometry_report needs the group as identified (with its robot), not a loaded spec")
    L = group.robot.length_scale
    entries = [ElementGeometry(e.name, e.words, "", geometry_residuals(robot, geometry, e.R, e.action))
               for e in group.elements]
    p0 = None
    for r in group.rejected:
        if r.stage not in _DERIVED_STAGES:
            continue
        p0 = p0 or pose(robot, robot.neutral())
        action, mismatch = derive_joint_action(robot, r.R, p0, L)
        if mismatch is None:
            entries.append(ElementGeometry(r.name, r.words, r.stage,
                                           geometry_residuals(robot, geometry, r.R, action)))
    return GeometryReport(geometry.kind, tol, L, tuple(entries), geometry.missing, len(geometry.links),
                          inertial_findings(robot, inertial_shapes or geometry))


def geometric_group(kinematic: SymmetryGroup, geometry: RobotGeometry, tol: float = GEOMETRY_TOL
                    ) -> tuple[SymmetryGroup, GeometryReport]:
    """The largest closed subgroup of ``kinematic``'s elements that the shapes verify.

    ``kinematic`` is identified with ``kinematic_only`` (its elements are every kinematic symmetry
    that closes); each kept element's status becomes ``geometric`` and each dropped one is a
    rejection at the stage ``geometry`` naming its worst body pair.
    """
    robot = kinematic.pinocchio_robot
    if robot is None:
        raise MorphoidError("geometric_group needs the group as identified (with its robot)")
    if not geometry.links:
        raise MorphoidError(f"{kinematic.robot.source}: no link has {geometry.kind} or visual geometry; "
                            "the geometry cannot verify any symmetry")
    report = geometry_report(kinematic, geometry, tol)
    passing = [e for e in kinematic.elements if report.element(e.name).mirrored(tol)]
    dropped = [e for e in kinematic.elements if not report.element(e.name).mirrored(tol)]
    spans = subgroups(robot, passing)
    chosen = choose(robot, passing, None, spans)
    kept = [dataclasses.replace(e, status=GEOMETRIC) for k, e in enumerate(passing) if k in chosen]
    rejected = [*kinematic.rejected]
    for e in dropped + [e for k, e in enumerate(passing) if k not in chosen]:
        g = report.element(e.name)
        why = (f"shapes not mirrored: {g.residuals[0].describe(kinematic.robot.length_scale)}"
               if not g.mirrored(tol) else "its products with the other geometric elements are not symmetries")
        residuals = dict(e.verification.residuals) if e.verification else {}
        rejected.append(Rejection(e.name, e.words, e.R, "geometry", why, residuals,
                                  e.verification.discrepancies if e.verification else ()))
    cayley = cayley_table(robot, kept)
    abstract = FiniteGroup(cayley=cayley, names=tuple(e.name for e in kept))
    abstract.check_axioms()
    names = {e.name for e in kept}
    group = dataclasses.replace(
        kinematic, elements=tuple(kept), rejected=tuple(rejected), cayley=cayley,
        generators=tuple(kept[g].name for g in abstract.generators), label=structure_label(abstract),
        point_group=schoenflies([e.R for e in kept]), ladder=(),
        branch_permutations={k: v for k, v in kinematic.branch_permutations.items() if k in names},
        warnings=(*kinematic.warnings, f"verified by geometry ({geometry.kind} shapes, tol {tol:g} of each "
                                       "link's size), not by dynamics: the inertias were not used"),
    )
    return group, report
