"""Geometry as a second witness: whether R maps each body's shapes onto its partner's.

For an element g = (R, action), body k at the reference configuration q0 and its image body
phi(k) at g.q0 must satisfy R G_k(q0) = G_phi(k)(g.q0) (the shapes in the base frame). Per body
pair this module measures, in metres, how far that is from true:

- both bodies only primitives, kind for kind: exactly, by their defining points (a box's eight
  corners, a cylinder's or capsule's axis end points and radius, a sphere's centre and radius,
  an ellipsoid's six axis end points),
  matched one to one; the distance is the largest displacement of a defining point (or radius);
- otherwise (meshes): by the surface moments of each body's shapes together (primitives
  tessellated): d = max(|R c_k - c_phi(k)|, ||R S_k R^T - S_phi(k)||_2, |rho_k - rho_phi(k)|), with
  c the area centroid, S the principal radii of gyration (sqrtm of the area covariance) and
  rho = sqrt(area / 4 pi) (a sphere's radius). Moments are exact integrals of the triangles, so
  two tessellations of mirrored CAD agree to their rounding whatever their vertex counts.

The residual is d relative to the body's size s = max(||S||_2, rho) of the larger of the two
(a 5% larger foot moves it by 5%), and the tolerance :data:`GEOMETRY_TOL` (evidence in
docs/geometry_tolerance.md). Diagnoses also give d as a fraction of L.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from morphoid.geometry.shapes import PRIMITIVES, RobotGeometry, Shape, placed
from morphoid.geometry.surface import Moments, combined, surface_moments, tessellate
from morphoid.robot.model import Robot
from morphoid.symmetry.action import act_q
from morphoid.symmetry.joint_action import JointAction

__all__ = ["GEOMETRY_TOL", "BodyShapes", "PairResidual", "body_shapes", "geometry_residuals", "worst"]

# Evidence: docs/geometry_tolerance.md (tools/geometry_evidence.py). Over the bundled robots,
# elements the dynamics accepts reach 1.1e-2 where the CAD is mirrored up to rounding (kinova
# 9.6e-3, anymal 5.6e-3); the next ones name real differences from 3.9e-2 on (g1, anymal_c's
# base sensors 5.1e-2, talos_full's grippers 0.12); a foot drawn 5% larger is 4.8e-2.
GEOMETRY_TOL = 2e-2
SEGMENTS = 64  # primitives tessellated for a mesh comparison: a uv-sphere's anisotropy is 1.5e-3


@dataclass(frozen=True)
class BodyShapes:
    """The shapes of one link (or of a body's links together) placed in the base frame."""

    name: str  # the link (how diagnoses name it)
    primitives: tuple[tuple[str, np.ndarray, tuple[float, ...]], ...]  # (kind, points (n, 3), radii)
    surface: Moments  # of every shape together, primitives tessellated, base frame
    all_primitive: bool
    unread: bool = False  # one of its links has a mesh that could not be read

    def moments(self) -> Moments:
        """Surface moments of every shape together."""
        return self.surface


@dataclass(frozen=True)
class PairResidual:
    """How well R maps the geometry of ``link`` (at q0) onto that of ``image`` (at g.q0)."""

    link: str
    image: str
    method: str  # primitives | moments | missing
    distance: float  # [m]
    size: float  # [m], the larger body's size
    detail: str = ""
    meshes: bool = False  # one of the two bodies has a mesh
    parts: tuple[PairResidual, ...] = ()  # a body of several links: its links paired, worst first

    @property
    def relative(self) -> float:
        """The distance over the size (inf when one side has no geometry)."""
        if self.method == "missing":
            return float("inf")
        return self.distance / max(self.size, 1e-12)

    def describe(self, L: float) -> str:
        """'FL_FOOT mesh vs FR_FOOT mesh: 4.1 mm (0.7% of L, 4.8% of its size)'."""
        if self.method == "missing":
            return f"{self.link} vs {self.image}: {self.detail}"
        what = "mesh" if self.meshes else "shapes"
        if self.parts:
            what = "body"
        text = (f"{self.link} {what} vs {self.image} {what}: {self.distance * 1e3:.3g} mm "
                f"({100 * self.distance / L:.2g}% of L, {100 * self.relative:.2g}% of its size)"
                + (f"; {self.detail}" if self.detail else ""))
        if self.parts and self.parts[0].relative > 0:
            text += f"; most of all {self.parts[0].describe(L)}"
        return text


def _defining_points(shape: Shape, rotation: np.ndarray, translation: np.ndarray):
    if shape.kind == "box":
        half = 0.5 * np.asarray(shape.size)
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * half
        return corners @ rotation.T + translation, ()
    if shape.kind == "sphere":
        return translation[None, :], (shape.size[0],)
    if shape.kind == "ellipsoid":
        axes = rotation * np.asarray(shape.size)  # column i: semi-axis i
        return np.vstack([translation + axes.T, translation - axes.T]), ()
    radius, length = shape.size
    axis = rotation[:, 2] * 0.5 * length
    return np.array([translation - axis, translation + axis]), (radius,)


def body_shapes(robot: Robot, geometry: RobotGeometry, q: np.ndarray, segments: int = SEGMENTS
                ) -> list[list[BodyShapes]]:
    """Per body (index 0 the base, then ``robot.joints`` in order) its links' shapes at q.

    One entry per link with shapes (pinocchio merges links fixed to each other into one body);
    a link whose mesh could not be read is an entry with ``unread`` set and no triangles.
    """
    poses = placed(robot, q)
    bodies = [robot.base_links, *(j.links for j in robot.joints)]
    return [[shapes for link in links if (shapes := _link_shapes(link, poses, geometry, segments)) is not None]
            for links in bodies]


def _link_shapes(link: str, poses, geometry: RobotGeometry, segments: int) -> BodyShapes | None:
    pose = poses.get(link)
    unread = link in geometry.unread
    shapes = geometry.shapes.get(link, ()) if pose is not None else ()
    if not shapes:
        return None if not unread else BodyShapes(link, (), combined([]), False, True)
    prims = []
    for shape in shapes:
        if shape.kind in PRIMITIVES:
            rot = pose.rotation @ shape.rotation
            prims.append((shape.kind, *_defining_points(shape, rot, pose.rotation @ shape.translation
                                                         + pose.translation)))
    surface = local_moments(geometry, link, segments).moved(pose.rotation, pose.translation)
    return BodyShapes(link, tuple(prims), surface, len(prims) == len(shapes), unread)


@functools.lru_cache(maxsize=4096)
def local_moments(geometry: RobotGeometry, link: str, segments: int = SEGMENTS) -> Moments:
    """The surface moments of a link's shapes in its own frame (computed once per link)."""
    parts = []
    for shape in geometry.shapes.get(link, ()):
        v, t = (tessellate(shape.kind, shape.size, segments) if shape.kind in PRIMITIVES
                else (shape.vertices, shape.triangles))
        parts.append(surface_moments(v, t).moved(shape.rotation, shape.translation))
    return combined(parts)


def _union(parts: list[BodyShapes]) -> BodyShapes:
    return BodyShapes(parts[0].name, tuple(x for p in parts for x in p.primitives),
                      combined([p.surface for p in parts]),
                      all(p.all_primitive for p in parts), any(p.unread for p in parts))


def _primitive_distance(a, b, R: np.ndarray) -> float:
    kind_a, pts_a, radii_a = a
    kind_b, pts_b, radii_b = b
    if kind_a != kind_b or len(pts_a) != len(pts_b):
        return np.inf
    mapped = pts_a @ R.T
    cost = np.linalg.norm(mapped[:, None, :] - pts_b[None, :, :], axis=2)
    rows, cols = linear_sum_assignment(cost)
    radius = max((abs(x - y) for x, y in zip(radii_a, radii_b)), default=0.0)
    return float(max(cost[rows, cols].max(), radius))


def _size(m: Moments) -> float:
    return float(max(np.linalg.norm(m.radii, 2), np.sqrt(m.measure / (4 * np.pi))))


def compare_bodies(source: BodyShapes, image: BodyShapes, R: np.ndarray) -> PairResidual:
    """The residual of R mapping ``source``'s shapes onto ``image``'s (both in the base frame)."""
    ms, mi = source.moments(), image.moments()
    size = max(_size(ms), _size(mi))
    if source.all_primitive and image.all_primitive and len(source.primitives) == len(image.primitives):
        cost = np.array([[_primitive_distance(a, b, R) for b in image.primitives] for a in source.primitives])
        finite = np.where(np.isfinite(cost), cost, 1e9)
        rows, cols = linear_sum_assignment(finite)
        # one to one within the tolerance: exact; otherwise the moments weigh each misplaced part
        # by its share of the body (a small sensor box off the plane is not the whole body)
        if np.all(np.isfinite(cost[rows, cols])) and cost[rows, cols].max() <= GEOMETRY_TOL * size:
            return PairResidual(source.name, image.name, "primitives", float(cost[rows, cols].max()), size)
    centre = float(np.linalg.norm(R @ ms.centroid - mi.centroid))
    shape = float(np.linalg.norm(R @ ms.radii @ R.T - mi.radii, 2))
    rho = float(abs(np.sqrt(ms.measure) - np.sqrt(mi.measure)) / np.sqrt(4 * np.pi))
    parts = {"centroid": centre, "radii of gyration": shape, "area": rho}
    deciding = max(parts, key=parts.get)
    meshes = not (source.all_primitive and image.all_primitive)
    return PairResidual(source.name, image.name, "moments", parts[deciding], size,
                        f"{deciding} differs" if parts[deciding] > 0 else "", meshes)


def geometry_residuals(robot: Robot, geometry: RobotGeometry, R: np.ndarray, action: JointAction,
                       q0: np.ndarray | None = None) -> tuple[PairResidual, ...]:
    """One residual per link with geometry and its image under (R, action), worst first.

    The links of a body and of its image are paired one to one (by the assignment that fits
    best); bodies with different numbers of links with shapes are compared as wholes. A body
    whose image has no geometry (or the reverse) is a "missing" residual; a pair where neither has
    any, or where a mesh could not be read, is left out, and so is a fixed base. Each unordered body pair (and each body
    mapped onto itself) once.
    """
    q0 = robot.neutral() if q0 is None else q0
    R = np.asarray(R, dtype=float)
    here = body_shapes(robot, geometry, q0)
    there = body_shapes(robot, geometry, act_q(robot, R, action, q0))
    image_of = [0, *(1 + int(k) for k in action.joint_map)]  # body k -> body image_of[k]
    names = [robot.base_links[0] if robot.base_links else "base",
             *(j.links[0] if j.links else j.name for j in robot.joints)]
    out, seen = [], set()
    for k, m in enumerate(image_of):
        if k == 0 and not robot.floating_base:
            continue  # a fixed base does not move: its shape enters nothing, as its inertia (UR's cable outlet)
        if (m, k) in seen:
            continue
        seen.add((k, m))
        a, b = here[k], there[m]
        if (not a and not b) or any(x.unread for x in (*a, *b)):
            continue  # nothing to compare, or a mesh file is missing (listed once in geometry.missing)
        if not a or not b:
            lacking = names[k] if not a else names[m]
            out.append(PairResidual(names[k], names[m], "missing", np.inf, 0.0,
                                    detail=f"{lacking} has no geometry"))
        elif len(a) == len(b) == 1:
            out.append(compare_bodies(a[0], b[0], R))
        else:
            # the body decides (a small sensor off the plane weighs by its share of the body);
            # its links, paired by the assignment that fits best, say where it differs
            whole = compare_bodies(_union(a), _union(b), R)
            if len(a) == len(b):
                # pairing by centroid and area only (cheap); the matched pairs are then compared
                centroids = np.array([x.surface.centroid for x in a]) @ R.T
                cost = np.linalg.norm(centroids[:, None] - np.array([y.surface.centroid for y in b])[None], axis=2)
                rho = np.sqrt([x.surface.measure for x in a])
                cost += np.abs(rho[:, None] - np.sqrt([y.surface.measure for y in b])[None]) / np.sqrt(4 * np.pi)
                rows, cols = linear_sum_assignment(cost)
                parts = sorted((compare_bodies(a[i], b[j], R) for i, j in zip(rows, cols)),
                               key=lambda r: -r.relative)
                whole = dataclasses.replace(whole, parts=tuple(parts))
            out.append(whole)
    return tuple(sorted(out, key=lambda r: -r.relative))


def worst(residuals: tuple[PairResidual, ...]) -> float:
    """The largest relative residual (0 for no geometry at all)."""
    return max((r.relative for r in residuals), default=0.0)
