"""The robot's shapes for a picture: each link's meshes and primitives, decimated, placed at q.

A picture draws some 10^3 triangles per panel in matplotlib (no GPU), so each link's surface is
thinned by vertex clustering: vertices are snapped to a cubic grid of cell ``h`` and merged
(their mean), triangles that collapse are dropped. ``h`` is chosen by bisection so the link
keeps at most its share of :data:`FACE_BUDGET` (shares by triangle count, at least
:data:`MIN_FACES`); a link already under its share is drawn unchanged. Decimation happens once
per link in its own frame; :func:`placed_meshes` then applies each link's pose at q, so a panel's
triangles are exactly ``R_link v + p_link`` of the decimated vertices.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from morphoid.geometry.shapes import PRIMITIVES, RobotGeometry, placed
from morphoid.geometry.surface import tessellate
from morphoid.robot.model import Robot

__all__ = ["FACE_BUDGET", "LinkMesh", "RobotMeshes", "decimate", "drawable_geometry", "placed_meshes", "robot_meshes"]

FACE_BUDGET = 6000  # triangles per panel, the whole robot
MIN_FACES = 40  # a link's least share (a small link stays recognisable)
SEGMENTS = 16  # around a drawn cylinder, capsule, sphere or ellipsoid
BISECTIONS = 12


@dataclass(frozen=True)
class LinkMesh:
    """One link's decimated surface: ``vertices`` (n, 3) [m] and ``faces`` (m, 3) indices."""

    link: str
    colour: int  # the limb's legend index, -1 for the base
    vertices: np.ndarray
    faces: np.ndarray


@dataclass(frozen=True)
class RobotMeshes:
    """Every drawn link's surface in its own frame, and what could not be drawn."""

    kind: str  # visual | collision
    links: tuple[LinkMesh, ...]
    faces_read: int  # triangles before decimation
    left_out: tuple[str, ...] = ()  # links with a shape that could not be read

    @property
    def faces(self) -> int:
        """Triangles drawn per panel."""
        return sum(len(m.faces) for m in self.links)


def decimate(vertices: np.ndarray, faces: np.ndarray, budget: int) -> tuple[np.ndarray, np.ndarray]:
    """At most ``budget`` triangles of the surface, by vertex clustering (module docstring)."""
    vertices = np.asarray(vertices, dtype=float)
    faces = np.asarray(faces, dtype=np.int64)
    if len(faces) <= budget:
        return vertices, faces
    extent = float(np.ptp(vertices, axis=0).max())
    low, high = 0.0, extent  # high: one cell, nothing left
    best = _cluster(vertices, faces, extent)
    for _ in range(BISECTIONS):
        cell = 0.5 * (low + high)
        v, f = _cluster(vertices, faces, cell)
        if len(f) <= budget:
            high, best = cell, (v, f)
        else:
            low = cell
    return best


def _cluster(vertices: np.ndarray, faces: np.ndarray, cell: float) -> tuple[np.ndarray, np.ndarray]:
    # one int64 key per grid cell (and per triangle): 1-D np.unique is many times faster than axis=0
    cell = max(cell, float(np.ptp(vertices, axis=0).max()) / 2**20, 1e-12)
    keys = np.floor((vertices - vertices.min(axis=0)) / cell).astype(np.int64)
    span = keys.max(axis=0) + 1
    _, inverse, counts = np.unique((keys[:, 0] * span[1] + keys[:, 1]) * span[2] + keys[:, 2],
                                   return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    merged = np.column_stack([np.bincount(inverse, weights=vertices[:, k], minlength=len(counts))
                              for k in range(3)]) / counts[:, None]
    f = inverse[faces]
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])
    f = f[keep]
    ordered = np.sort(f, axis=1)
    n = np.int64(len(counts))
    if n < 2**20:  # n^3 fits in an int64
        _, first = np.unique((ordered[:, 0] * n + ordered[:, 1]) * n + ordered[:, 2], return_index=True)
    else:
        _, first = np.unique(ordered, axis=0, return_index=True)
    return merged, f[np.sort(first)]


def _link_surface(geometry: RobotGeometry, link: str) -> tuple[np.ndarray, np.ndarray]:
    parts, offset, faces = [], 0, []
    for shape in geometry.shapes.get(link, ()):
        if shape.kind in PRIMITIVES:
            v, t = tessellate(shape.kind, shape.size, SEGMENTS)
        elif shape.vertices is not None and shape.triangles is not None:
            v, t = shape.vertices, shape.triangles
        else:
            continue
        parts.append(np.asarray(v, dtype=float) @ shape.rotation.T + shape.translation)
        faces.append(np.asarray(t, dtype=np.int64) + offset)
        offset += len(v)
    if not parts:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    return np.vstack(parts), np.vstack(faces)


def robot_meshes(robot: Robot, geometry: RobotGeometry, colours: dict[str, int],
                 budget: int = FACE_BUDGET) -> RobotMeshes:
    """Each link's surface (``colours``: link -> legend index, -1 the base) within ``budget`` triangles."""
    surfaces = {link: _link_surface(geometry, link) for link in geometry.links if link in colours}
    surfaces = {k: s for k, s in surfaces.items() if len(s[1])}
    total = sum(len(f) for _, f in surfaces.values())
    links = []
    for link, (v, f) in surfaces.items():
        share = max(MIN_FACES, int(budget * len(f) / max(total, 1)))
        dv, df = decimate(v, f, share)
        links.append(LinkMesh(link, colours[link], dv, df))
    left_out = tuple(sorted(link for link in geometry.unread if link in colours))
    return RobotMeshes(geometry.kind, tuple(links), total, left_out)


def placed_meshes(robot: Robot, meshes: RobotMeshes, q: np.ndarray) -> tuple[LinkMesh, ...]:
    """Every link's decimated surface at configuration ``q``, in the world frame of the picture."""
    poses = placed(robot, q)
    out = []
    for mesh in meshes.links:
        pose = poses.get(mesh.link)
        if pose is not None:
            out.append(LinkMesh(mesh.link, mesh.colour, mesh.vertices @ pose.rotation.T + pose.translation,
                                mesh.faces))
    return tuple(out)


def drawable_geometry(robot: Robot, *, xacro_args: dict[str, str] | None = None, package_dirs=()
                      ) -> tuple[RobotGeometry | None, str]:
    """The shapes to draw, or None; and a note on what is not drawn as it is described.

    Each link's visual shapes; a link without any, or whose visual mesh cannot be read, its
    collision shapes (the Menagerie's MJCF without its mesh files keeps its collision primitives).
    None when no link has a shape that can be read (missing mesh files, or a format that needs
    coal: ``pip install 'morphoid[geometry]'``): the picture draws sticks and the note says why.
    Never raises for the shapes: a picture does not depend on them.
    """
    import dataclasses

    from morphoid.errors import MorphoidError
    from morphoid.geometry.load import load_geometry

    where = {"xacro_args": xacro_args, "package_dirs": package_dirs}
    try:
        geometry = load_geometry(robot.source, kind="visual", **where)
    except (MorphoidError, OSError, ValueError) as e:
        return None, f"sticks drawn: the shapes of {robot.name} cannot be read ({e})"
    missing = "; ".join(geometry.missing[:2]) + (f" (+{len(geometry.missing) - 2} more)"
                                                 if len(geometry.missing) > 2 else "")
    substituted: list[str] = []
    if geometry.unread:
        collision = load_geometry(robot.source, kind="collision", **where)
        substituted = sorted(link for link in geometry.unread
                             if collision.shapes.get(link) and link not in collision.unread)
        shapes = {**geometry.shapes, **{link: collision.shapes[link] for link in substituted}}
        geometry = dataclasses.replace(geometry, shapes=shapes, unread=geometry.unread - set(substituted))
    if not geometry.links:
        why = f"no mesh could be read: {missing}" if geometry.missing else "its description has no shapes"
        return None, f"sticks drawn: {why}"
    notes = []
    if substituted:
        notes.append(f"{len(substituted)} links drawn with their collision shapes")
    if geometry.unread:
        notes.append(f"{len(geometry.unread)} links drawn without their shapes")
    return geometry, (f"{' and '.join(notes)}: a visual mesh could not be read ({missing})" if notes else "")
