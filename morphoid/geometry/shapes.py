"""A robot's geometry: the ``<collision>`` or ``<visual>`` shapes of every link, meshes loaded.

Primitives (box, cylinder, sphere, capsule) keep their parameters, so that two of them compare
exactly; a mesh is its triangles, loaded by coal (assimp: STL, OBJ, DAE, ...), which pinocchio's
wheel brings along, so the geometry path needs no dependency of its own. A mesh file that cannot
be read is listed once in ``RobotGeometry.missing`` and its shape left out; nothing here raises
for a missing file.

Poses are in the link frame (URDF ``<origin>``); :func:`placed` puts a shape in the base frame
with pinocchio forward kinematics. :func:`morphoid.geometry.load.load_geometry` reads a robot's
shapes whatever its format (MJCF geoms: :mod:`morphoid.geometry.mjcf_geoms`).
"""

from __future__ import annotations

import functools
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin

from morphoid.robot.description import find_package
from morphoid.robot.model import Robot
from morphoid.robot.urdf_xml import local_name, parse_urdf, xml_child, xml_children

__all__ = ["KINDS", "PRIMITIVES", "RobotGeometry", "Shape", "mesh_error", "placed", "read_mesh", "resolve_mesh",
           "urdf_geometry"]

PRIMITIVES = ("box", "cylinder", "sphere", "capsule", "ellipsoid")  # ellipsoid: MJCF only
KINDS = ("collision", "visual")


@dataclass(frozen=True)
class Shape:
    """One geometric shape of a link, in the link frame.

    ``size``: box (x, y, z) full lengths [m]; cylinder and capsule (radius, length); sphere
    (radius,); ellipsoid (x, y, z) semi-axes. A mesh has ``vertices`` (N, 3) [m, scaled] and
    ``triangles`` (M, 3) in its own frame.
    """

    link: str
    kind: str  # box | cylinder | sphere | capsule | mesh
    rotation: np.ndarray  # (3, 3) link frame <- shape frame
    translation: np.ndarray  # (3,) [m]
    size: tuple[float, ...] = ()
    vertices: np.ndarray | None = field(default=None, repr=False)
    triangles: np.ndarray | None = field(default=None, repr=False)
    file: str = ""


@dataclass(frozen=True, eq=False)
class RobotGeometry:
    """Every link's shapes (``kind``: collision or visual) and the mesh files that could not be read."""

    kind: str
    shapes: dict[str, tuple[Shape, ...]] = field(repr=False)
    missing: tuple[str, ...] = ()  # "FILE: why", one per file
    unread: frozenset[str] = frozenset()  # links with a shape left out (its mesh could not be read)

    @property
    def links(self) -> tuple[str, ...]:
        """The links that carry at least one shape."""
        return tuple(name for name, s in self.shapes.items() if s)


def placed(robot: Robot, q: np.ndarray) -> dict[str, pin.SE3]:
    """The pose of every link frame in the base frame at configuration ``q`` (base at the identity)."""
    model = robot.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    out = {}
    for fid, frame in enumerate(model.frames):
        if frame.type == pin.FrameType.BODY:
            out[frame.name] = data.oMf[fid]
    return out


def urdf_geometry(xml: str, path: Path, package_dirs=(), *, kind: str = "collision") -> RobotGeometry:
    """The shapes of every link of URDF text ``xml`` (read from ``path``: relative meshes resolve there)."""
    root = parse_urdf(xml, str(path))
    other = "visual" if kind == "collision" else "collision"
    shapes: dict[str, tuple[Shape, ...]] = {}
    missing: dict[str, str] = {}
    unread = set()
    for link in xml_children(root, "link"):
        name = link.get("name", "")
        elements = list(xml_children(link, kind)) or list(xml_children(link, other))
        found = []
        for element in elements:
            count = len(missing)
            shape = _shape(name, element, Path(path), tuple(package_dirs), missing)
            if shape is not None:
                found.append(shape)
            elif len(missing) > count or _names_mesh(element):
                unread.add(name)
        shapes[name] = tuple(found)
    return RobotGeometry(kind, shapes, tuple(f"{f}: {why}" for f, why in missing.items()), frozenset(unread))


def _names_mesh(element) -> bool:
    geometry = xml_child(element, "geometry")
    return geometry is not None and xml_child(geometry, "mesh") is not None


def _floats(text: str | None, n: int, default: float = 0.0) -> np.ndarray:
    if not text:
        return np.full(n, default)
    values = [float(x) for x in text.split()]
    return np.array(values if len(values) == n else [values[0]] * n if len(values) == 1 else values[:n])


def _shape(link: str, element, path: Path, package_dirs: tuple, missing: dict[str, str]) -> Shape | None:
    origin = xml_child(element, "origin")
    rpy = _floats(origin.get("rpy") if origin is not None else None, 3)
    xyz = _floats(origin.get("xyz") if origin is not None else None, 3)
    rotation = pin.rpy.rpyToMatrix(*rpy)
    geometry = xml_child(element, "geometry")
    if geometry is None:
        return None
    body = next((c for c in geometry if local_name(c)), None)
    if body is None:
        return None
    tag = local_name(body)
    if tag == "box":
        return Shape(link, "box", rotation, xyz, tuple(_floats(body.get("size"), 3)))
    if tag in ("cylinder", "capsule"):
        return Shape(link, tag, rotation, xyz, (float(body.get("radius", 0)), float(body.get("length", 0))))
    if tag == "sphere":
        return Shape(link, "sphere", rotation, xyz, (float(body.get("radius", 0)),))
    if tag != "mesh":
        return None
    uri = body.get("filename", "")
    scale = tuple(_floats(body.get("scale"), 3, 1.0))
    file = resolve_mesh(uri, path, package_dirs)
    if file is None:
        missing.setdefault(uri, "not found (pass its package folder with package_dirs)")
        return None
    return mesh_shape(link, rotation, xyz, file, scale, missing)


def mesh_shape(owner: str, rotation, translation, file, scale, missing: dict[str, str]) -> Shape | None:
    """The mesh ``file`` read as a Shape of ``owner``; None, and why in ``missing``, if it cannot be read."""
    try:
        vertices, triangles = read_mesh(str(file), scale)
    except ValueError as e:
        missing.setdefault(str(file), mesh_error(e))
        return None
    return Shape(owner, "mesh", rotation, translation, (), vertices, triangles, str(file))


def mesh_error(error: Exception) -> str:
    """The message of a reader's error in one line (coal's spans several: keep its 'message:')."""
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    said = [line.removeprefix("message:").strip() for line in lines if line.startswith("message:")]
    return (said or lines or ["unreadable"])[0]


def resolve_mesh(uri: str, path: Path, package_dirs: tuple = ()) -> Path | None:
    """The file a mesh URI names (``package://``, ``file://`` or a path relative to the URDF), or None."""
    if uri.startswith("package://"):
        rest = uri[len("package://"):].lstrip("/")
        package, _, relative = rest.partition("/")
        folder = find_package(package, package_dirs, near=path)
        file = folder / relative if folder is not None else None
    elif uri.startswith("file://"):
        file = Path(uri[len("file://"):])
    else:
        file = Path(uri) if os.path.isabs(uri) else Path(path).parent / uri
    return file if file is not None and file.is_file() else None


@functools.lru_cache(maxsize=256)
def read_mesh(file: str, scale: tuple[float, float, float] = (1.0, 1.0, 1.0)) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (N, 3) [m], triangles (M, 3) int) of a mesh file, scaled; ValueError if unreadable.

    Binary and ASCII STL are read with numpy; every other format (OBJ, DAE, ...) through coal's
    assimp loader.
    """
    if file.lower().endswith(".stl"):
        vertices, triangles = _read_stl(file)
    else:
        vertices, triangles = _read_with_coal(file)
    vertices = vertices * np.asarray(scale, dtype=float)
    vertices.setflags(write=False)
    triangles.setflags(write=False)
    return vertices, triangles


def _read_with_coal(file: str) -> tuple[np.ndarray, np.ndarray]:
    try:
        import coal
    except ImportError as e:  # pragma: no cover - pin's wheel brings coal
        raise ValueError("reading this mesh format needs coal: pip install 'morphoid[geometry]'") from e
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        bvh = coal.MeshLoader().load(file, np.ones(3))
        vertices = np.array(bvh.vertices(), dtype=float).reshape(-1, 3)
        triangles = np.array([[t[0], t[1], t[2]] for t in (bvh.tri_indices(i) for i in range(bvh.num_tris))],
                             dtype=np.int64).reshape(-1, 3)
    return vertices, triangles


def _read_stl(file: str) -> tuple[np.ndarray, np.ndarray]:
    data = Path(file).read_bytes()
    if len(data) >= 84:
        count = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
        if 84 + 50 * count == len(data):
            record = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
            corners = np.frombuffer(data, dtype=record, count=count, offset=84)["v"].astype(float)
            return _indexed(corners.reshape(-1, 3))
    text = data.decode("ascii", errors="replace")
    if "vertex" not in text:
        raise ValueError("not an STL file (neither binary nor ASCII)")
    try:
        corners = np.array([[float(x) for x in line.split()[1:4]] for line in text.splitlines()
                            if line.strip().startswith("vertex")])
    except ValueError as e:
        raise ValueError(f"malformed ASCII STL ({e})") from e
    if len(corners) % 3:
        raise ValueError("malformed ASCII STL (vertex count is not a multiple of 3)")
    return _indexed(corners)


def _indexed(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shared vertices of a triangle soup (STL repeats each corner), so closedness can be seen."""
    vertices, inverse = np.unique(corners, axis=0, return_inverse=True)
    return vertices, inverse.reshape(-1, 3).astype(np.int64)
