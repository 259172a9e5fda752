"""Triangle surfaces: primitives tessellated, surface and volume moments, STL/OBJ writers.

Surface moments (area-weighted, exact for the triangles): for a triangle (a, b, c) of area A,
int x dA = A s / 3 and int x x^T dA = A / 12 (a a^T + b b^T + c c^T + s s^T), s = a + b + c.
Volume moments of a closed, consistently oriented surface by signed tetrahedra with the origin:
V = sum det[a b c] / 6 and int x x^T dV = sum V_t / 20 (a a^T + b b^T + c c^T + s s^T).
Neither needs a watertight mesh for the surface ones; the volume ones are used only when every
edge is shared by exactly two triangles (else the convex hull stands in).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["Moments", "combined", "convex_hull", "is_closed", "surface_moments", "tessellate", "volume_moments",
           "write_obj", "write_stl"]

SEGMENTS = 32  # around a cylinder, capsule or sphere: its moments are isotropic about the axis


@dataclass(frozen=True)
class Moments:
    """Zeroth, first and second moments of a surface (area [m^2]) or solid (volume [m^3])."""

    measure: float
    centroid: np.ndarray  # (3,) [m]
    covariance: np.ndarray  # (3, 3) [m^2], about the centroid, per unit measure

    def moved(self, rotation: np.ndarray, translation: np.ndarray) -> Moments:
        """The same surface or solid after x -> rotation x + translation."""
        return Moments(self.measure, rotation @ self.centroid + translation, rotation @ self.covariance @ rotation.T)

    @functools.cached_property
    def radii(self) -> np.ndarray:
        """S = sqrtm(covariance) [m], the principal radii of gyration as a symmetric matrix."""
        w, v = np.linalg.eigh(self.covariance)
        return (v * np.sqrt(np.clip(w, 0.0, None))) @ v.T


def combined(parts: list[Moments]) -> Moments:
    """The moments of several surfaces (or solids) together (parallel-axis theorem)."""
    total = sum(p.measure for p in parts)
    if not total > 0:
        return Moments(0.0, np.zeros(3), np.zeros((3, 3)))
    centroid = sum(p.measure * p.centroid for p in parts) / total
    second = sum(p.measure * (p.covariance + np.outer(p.centroid, p.centroid)) for p in parts) / total
    cov = second - np.outer(centroid, centroid)
    return Moments(total, centroid, 0.5 * (cov + cov.T))


def _corners(vertices: np.ndarray, triangles: np.ndarray):
    tri = vertices[triangles]
    return tri[:, 0], tri[:, 1], tri[:, 2]


def _second(a, b, c) -> np.ndarray:
    s = a + b + c
    return (np.einsum("ni,nj->nij", a, a) + np.einsum("ni,nj->nij", b, b)
            + np.einsum("ni,nj->nij", c, c) + np.einsum("ni,nj->nij", s, s))


def _moments(weights: np.ndarray, firsts: np.ndarray, seconds: np.ndarray) -> Moments:
    total = float(weights.sum())
    if not abs(total) > 0:
        return Moments(0.0, np.zeros(3), np.zeros((3, 3)))
    centroid = firsts.sum(axis=0) / total
    second = seconds.sum(axis=0) / total
    cov = second - np.outer(centroid, centroid)
    return Moments(total, centroid, 0.5 * (cov + cov.T))


def surface_moments(vertices: np.ndarray, triangles: np.ndarray) -> Moments:
    """Area, area centroid and area covariance of a triangle surface (open or closed)."""
    a, b, c = _corners(vertices, triangles)
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    return _moments(area, area[:, None] * (a + b + c) / 3.0, area[:, None, None] * _second(a, b, c) / 12.0)


def volume_moments(vertices: np.ndarray, triangles: np.ndarray) -> Moments:
    """Volume, centre of volume and covariance of the solid a closed triangle surface bounds.

    Orientation is taken from the sign of the total volume, so inward-facing meshes work.
    """
    a, b, c = _corners(vertices, triangles)
    vol = np.einsum("ni,ni->n", a, np.cross(b, c)) / 6.0
    sign = 1.0 if vol.sum() >= 0 else -1.0
    vol = sign * vol
    return _moments(vol, vol[:, None] * (a + b + c) / 4.0, vol[:, None, None] * _second(a, b, c) / 20.0)


def is_closed(triangles: np.ndarray) -> bool:
    """Every undirected edge is shared by exactly two triangles."""
    if len(triangles) < 4:
        return False
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return bool(np.all(counts == 2))


def convex_hull(vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The convex hull's (vertices, triangles), outward, or None for a flat or degenerate point set."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        hull = ConvexHull(vertices)
    except (QhullError, ValueError):
        return None
    tri = hull.simplices.astype(np.int64)
    a, b, c = vertices[tri[:, 0]], vertices[tri[:, 1]], vertices[tri[:, 2]]
    inward = np.einsum("ni,ni->n", np.cross(b - a, c - a), hull.equations[:, :3]) < 0  # qhull orders at random
    tri[inward] = tri[inward][:, ::-1]
    return vertices, tri


def tessellate(kind: str, size: tuple[float, ...], segments: int = SEGMENTS) -> tuple[np.ndarray, np.ndarray]:
    """A closed, outward-oriented triangle surface of a primitive in its own frame (axis z, centred)."""
    if kind == "box":
        hx, hy, hz = (0.5 * s for s in size)
        v = np.array([[x, y, z] for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)])
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        t = [(a, b, c) for a, b, c, d in quads] + [(a, c, d) for a, b, c, d in quads]
        return v, np.array(t, dtype=np.int64)
    if kind == "sphere":
        u = np.linspace(0.0, np.pi, segments // 2 + 1)[1:-1]
        return _revolve(size[0] * np.sin(u), -size[0] * np.cos(u), -size[0], size[0], segments)
    if kind == "ellipsoid":  # the unit sphere stretched along its axes (a linear map keeps it closed)
        v, t = tessellate("sphere", (1.0,), segments)
        return v * np.asarray(size, dtype=float), t
    radius, length = size
    if kind == "cylinder":
        r, z = np.array([radius, radius]), np.array([-0.5 * length, 0.5 * length])
        return _revolve(r, z, -0.5 * length, 0.5 * length, segments)
    if kind == "capsule":
        u = np.linspace(0.0, 0.5 * np.pi, segments // 4 + 1)[1:]  # bottom cap up to its equator
        r = radius * np.sin(u)
        z = -0.5 * length - radius * np.cos(u)
        r, z = np.concatenate([r, r[::-1]]), np.concatenate([z, -z[::-1]])
        return _revolve(r, z, -0.5 * length - radius, 0.5 * length + radius, segments)
    raise ValueError(f"no tessellation for {kind!r}")


def _revolve(r: np.ndarray, z: np.ndarray, z_bottom: float, z_top: float, segments: int):
    """A closed surface of revolution about z: rings (r_k, z_k) bottom to top, closed at both ends."""
    ring = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    rings = np.stack([np.c_[ri * np.cos(ring), ri * np.sin(ring), np.full(segments, zi)] for ri, zi in zip(r, z)])
    v = np.vstack([rings.reshape(-1, 3), [[0.0, 0.0, z_bottom], [0.0, 0.0, z_top]]])
    n, m = segments, len(rings)
    bottom, top = m * n, m * n + 1
    t = []
    for i in range(n):
        j = (i + 1) % n
        t.append((bottom, j, i))
        t.append((top, (m - 1) * n + i, (m - 1) * n + j))
        for k in range(m - 1):
            a, b, c, d = k * n + i, k * n + j, (k + 1) * n + j, (k + 1) * n + i
            t += [(a, b, c), (a, c, d)]
    return v, np.array(t, dtype=np.int64)


def write_stl(path: str | Path, vertices: np.ndarray, triangles: np.ndarray) -> Path:
    """A binary STL of the triangles (float32, as every STL is)."""
    tri = np.asarray(vertices, dtype=float)[np.asarray(triangles)]
    record = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    out = np.zeros(len(tri), dtype=record)
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    out["normal"] = normal / np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-300)
    out["v"] = tri
    path = Path(path)
    path.write_bytes(b"morphoid".ljust(80, b" ") + np.uint32(len(tri)).tobytes() + out.tobytes())
    return path


def write_obj(path: str | Path, vertices: np.ndarray, triangles: np.ndarray) -> Path:
    """A Wavefront OBJ of the triangles (1-based indices), full float precision."""
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in np.asarray(vertices, dtype=float).tolist()]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in np.asarray(triangles).tolist()]
    path = Path(path)
    path.write_text("\n".join(lines) + "\n")
    return path
