"""Inertials against geometry: whether each link's ``<inertial>`` belongs to its shapes.

For every link with a share of the robot's mass (:data:`MASS_SHARE`) and readable shapes, the solid
its shapes bound (each mesh by its convex hull, since CAD meshes are often open, inconsistently
oriented or hollow; primitives tessellated) at uniform density gives a bounding box and radii of
gyration to hold the ``<inertial>`` against, in the link frame:

- **CoM outside the shapes**: the inertial CoM lies outside the shapes' bounding box by more than
  :data:`COM_MARGIN` of the box's diagonal (a body's CoM lies in the convex hull of its mass);
- **inertia unlike the shape**: the largest principal radius of gyration sqrt(I_k / m) differs from
  the uniform solid's by more than a factor :data:`GYRATION_FACTOR` (motors and hollow shells move
  mass about, not by that much; the largest is the link's length, the thin axes are not compared);
- **placeholder**: two links whose mass and inertia tensor are the same numbers although their
  shapes differ in size by more than a factor :data:`PLACEHOLDER_SIZE` (a tensor copied onto
  unlike links).

Evidence for the numbers: docs/geometry_tolerance.md, "Inertials".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from morphoid.geometry.shapes import PRIMITIVES, RobotGeometry
from morphoid.geometry.surface import Moments, combined, convex_hull, tessellate, volume_moments
from morphoid.robot.model import Robot

__all__ = ["COM_MARGIN", "GYRATION_FACTOR", "MASS_SHARE", "PLACEHOLDER_SIZE", "InertialFinding", "inertial_findings"]

COM_MARGIN = 0.1  # of the bounding box's diagonal
GYRATION_FACTOR = 2.5
MASS_SHARE = 5e-3  # links lighter than this share of the robot's mass are not held to their shapes
PLACEHOLDER_SIZE = 1.5


@dataclass(frozen=True)
class InertialFinding:
    """One link whose ``<inertial>`` its shapes contradict."""

    kind: str  # com-outside | inertia-unlike-shape | placeholder
    link: str
    message: str  # one line, numbers included
    other: str = ""  # the other link of a placeholder pair


@dataclass(frozen=True)
class _Solid:
    moments: Moments  # volume moments, link frame
    low: np.ndarray
    high: np.ndarray  # bounding box, link frame

    @property
    def size(self) -> float:
        """The bounding box's diagonal [m]."""
        return float(np.linalg.norm(self.high - self.low))


def _solid(geometry: RobotGeometry, link: str, segments: int = 32) -> _Solid | None:
    parts, corners = [], []
    for shape in geometry.shapes.get(link, ()):
        if shape.kind in PRIMITIVES:
            v, t = tessellate(shape.kind, shape.size, segments)
        else:  # the hull: CAD meshes are often open or inconsistently oriented, and hollow
            hull = convex_hull(shape.vertices)
            if hull is None:
                continue
            v, t = hull
        moments = volume_moments(v, t)
        if not moments.measure > 0:
            continue
        parts.append(moments.moved(shape.rotation, shape.translation))
        corners.append(v @ shape.rotation.T + shape.translation)
    if not parts:
        return None
    points = np.vstack(corners)
    return _Solid(combined(parts), points.min(axis=0), points.max(axis=0))


def _link_frame_inertial(robot: Robot, link: str):
    """(mass, CoM, inertia about the CoM) of ``link``'s <inertial> in its own frame, or None."""
    inertial = robot.link_inertials.get(link)
    if inertial is None or not inertial.mass > 0:
        return None
    fid = robot.model.getFrameId(link, pin.FrameType.BODY)
    if fid >= len(robot.model.frames):
        return None
    to_joint = robot.model.frames[fid].placement  # joint <- link
    rot = to_joint.rotation
    com = rot.T @ (inertial.com - to_joint.translation)
    return inertial.mass, com, rot.T @ inertial.inertia @ rot


def _gyration(inertia: np.ndarray, mass: float) -> np.ndarray:
    return np.sqrt(np.clip(np.linalg.eigvalsh(inertia) / mass, 0.0, None))


def _solid_inertia(m: Moments) -> np.ndarray:
    """Inertia per unit mass about the centroid of a uniform solid: tr(C) 1 - C."""
    return np.trace(m.covariance) * np.eye(3) - m.covariance


def inertial_findings(robot: Robot, geometry: RobotGeometry) -> tuple[InertialFinding, ...]:
    """Every link whose ``<inertial>`` contradicts its shapes (see the module docstring)."""
    out = []
    solids, inertials = {}, {}
    total = sum(i.mass for i in robot.link_inertials.values())
    for link in geometry.links:
        if link in geometry.unread:
            continue
        inertial = _link_frame_inertial(robot, link)
        solid = _solid(geometry, link)
        if inertial is None or solid is None:
            continue
        mass, com, inertia = inertial
        if mass < MASS_SHARE * total:
            continue  # a sensor's placeholder inertial moves nothing
        solids[link], inertials[link] = solid, inertial
        outside = np.maximum(np.maximum(solid.low - com, com - solid.high), 0.0)
        if np.linalg.norm(outside) > COM_MARGIN * solid.size:
            out.append(InertialFinding(
                "com-outside", link,
                f'link "{link}": <inertial> CoM ({", ".join(f"{1e3 * x:.4g}" for x in com)}) mm lies '
                f"{1e3 * np.linalg.norm(outside):.3g} mm outside its {geometry.kind} shapes' bounding box "
                f"(diagonal {1e3 * solid.size:.3g} mm); the inertial may belong to another link"))
            continue
        written = np.sort(_gyration(inertia, mass))
        shaped = np.sort(_gyration(_solid_inertia(solid.moments), 1.0))
        factor = max(written[-1], 1e-12) / max(shaped[-1], 1e-12)  # the largest: the link's length
        factor = max(factor, 1.0 / factor)
        if factor > GYRATION_FACTOR:
            out.append(InertialFinding(
                "inertia-unlike-shape", link,
                f'link "{link}": <inertial> radii of gyration {", ".join(f"{1e3 * x:.3g}" for x in written)} mm, '
                f"its {geometry.kind} shapes' at uniform density {', '.join(f'{1e3 * x:.3g}' for x in shaped)} mm "
                f"(the largest differ by a factor {factor:.2g}); the inertia is not that of this link"))
    groups: dict[tuple, list[str]] = {}
    for link in sorted(inertials):  # links whose mass and principal moments are the same numbers
        mass, _, inertia = inertials[link]
        key = tuple(float(f"{x:.9g}") for x in (mass, *np.linalg.eigvalsh(inertia)))
        groups.setdefault(key, []).append(link)
    for key, links in groups.items():
        sizes = {link: solids[link].size for link in links}
        small, large = min(sizes, key=sizes.get), max(sizes, key=sizes.get)
        if len(links) < 2 or sizes[large] <= PLACEHOLDER_SIZE * sizes[small]:
            continue
        shown = ", ".join(f'"{x}"' for x in links[:4]) + (f" (+{len(links) - 4} more)" if len(links) > 4 else "")
        out.append(InertialFinding(
            "placeholder", small,
            f"links {shown} carry the same <inertial> ({key[0]:.4g} kg, the same principal moments) while "
            f"their {geometry.kind} shapes measure from {1e3 * sizes[small]:.3g} mm ({small}) to "
            f"{1e3 * sizes[large]:.3g} mm ({large}); a placeholder copied onto unlike links", large))
    return tuple(out)
