"""The shapes of an MJCF file: every body's ``<geom>`` as a :class:`~morphoid.geometry.shapes.Shape`.

The same shapes URDF links give, so the comparison of :mod:`morphoid.geometry.mirror` and the
inertial check run on MJCF unchanged; a body is a pinocchio BODY frame of the same name, and its
geoms are in the body frame. MuJoCo's sizes are halves, a Shape's are whole:

- box ``size`` (hx, hy, hz) -> (2 hx, 2 hy, 2 hz); sphere (r,); ellipsoid (rx, ry, rz) semi-axes;
- cylinder and capsule (r, h) with h the half length -> (r, 2 h);
- ``fromto`` (capsule, cylinder, box, ellipsoid): z from the first point to the second, centred
  between them, length the distance, both other sizes ``size[0]`` (MuJoCo's rule);
- ``type="mesh"``: the ``<asset><mesh>`` it names, its ``file`` under ``compiler meshdir`` (else
  ``assetdir``, else beside the model), scaled by ``scale``, or its inline ``vertex``/``face``;
  placed by the geom's pose in the file's own coordinates (MuJoCo's recentring of a mesh on its
  inertial frame moves the geom frame with it, so the surface stays where the file puts it).

Collision geoms are those that collide (``contype`` or ``conaffinity`` nonzero, MuJoCo's default);
visual ones do not (the Menagerie's ``class="visual"``: both zero). A body with none of the kind
asked for takes the other kind, as a URDF link without ``<collision>`` takes its ``<visual>``.
Planes, height fields and SDFs bound no body and are left out (listed once in ``missing``).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pinocchio as pin

from morphoid.geometry.shapes import RobotGeometry, Shape, mesh_shape
from morphoid.robot.mjcf import MjcfDescription, read_mjcf
from morphoid.robot.mjcf_expand import floats, orientation

__all__ = ["mjcf_geometry"]

_FROMTO = ("capsule", "cylinder", "box", "ellipsoid")
_UNBOUNDED = ("plane", "hfield", "sdf")


def mjcf_geometry(path: str | Path, *, kind: str = "collision",
                  description: MjcfDescription | None = None) -> RobotGeometry:
    """The shapes of every body of the MJCF file ``path`` (``kind``: collision or visual)."""
    description = description or read_mjcf(path)
    shapes: dict[str, tuple[Shape, ...]] = {}
    missing: dict[str, str] = {}
    unread = set()
    for body in description.bodies:
        colliding = [g for g in body.geoms if _collides(g)]
        visual = [g for g in body.geoms if not _collides(g)]
        wanted, other = (colliding, visual) if kind == "collision" else (visual, colliding)
        found = []
        for geom in wanted or other:
            count = len(missing)
            shape = _shape(body.name, geom, description, missing)
            if shape is not None:
                found.append(shape)
            elif len(missing) > count or geom.get("type") == "mesh":
                unread.add(body.name)
        shapes[body.name] = tuple(found)
    return RobotGeometry(kind, shapes, tuple(f"{f}: {why}" for f, why in missing.items()), frozenset(unread))


def _collides(geom: dict[str, str]) -> bool:
    return any(_integer(geom.get(key, "1")) != 0 for key in ("contype", "conaffinity"))


def _integer(text: str) -> int:
    try:
        return int(float(text))
    except ValueError:
        return 1


def _shape(body: str, geom: dict[str, str], description: MjcfDescription, missing: dict[str, str]) -> Shape | None:
    tag = geom.get("type", "sphere")
    size = floats(geom.get("size")) or ()
    fromto = floats(geom.get("fromto"))
    if tag in _FROMTO and fromto is not None and len(fromto) == 6:
        start, end = np.array(fromto[:3]), np.array(fromto[3:])
        length = float(np.linalg.norm(end - start))
        axis = (end - start) / length if length > 0 else np.array([0.0, 0.0, 1.0])
        rotation = pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), axis).matrix()
        translation = 0.5 * (start + end)
        radius = size[0] if size else 0.0
        size = {"box": (radius, radius, 0.5 * length), "ellipsoid": (radius, radius, 0.5 * length)}.get(
            tag, (radius, 0.5 * length))
    else:
        rotation = orientation(geom, description.angle_scale, description.compiler.get("eulerseq", "xyz"))
        translation = np.array((floats(geom.get("pos")) or (0.0, 0.0, 0.0))[:3], dtype=float)
    if tag == "box" and len(size) >= 3:
        return Shape(body, "box", rotation, translation, tuple(2.0 * float(s) for s in size[:3]))
    if tag == "sphere" and len(size) >= 1:
        return Shape(body, "sphere", rotation, translation, (float(size[0]),))
    if tag == "ellipsoid" and len(size) >= 3:
        return Shape(body, "ellipsoid", rotation, translation, tuple(float(s) for s in size[:3]))
    if tag in ("cylinder", "capsule") and len(size) >= 2:
        return Shape(body, tag, rotation, translation, (float(size[0]), 2.0 * float(size[1])))
    if tag == "mesh":
        return _mesh(body, geom, rotation, translation, description, missing)
    if tag in _UNBOUNDED:
        missing.setdefault(f'<geom type="{tag}"> of body "{body}"', "bounds no body; left out")
    return None


def _mesh(body: str, geom: dict[str, str], rotation: np.ndarray, translation: np.ndarray,
          description: MjcfDescription, missing: dict[str, str]) -> Shape | None:
    name = geom.get("mesh", "")
    asset = description.meshes.get(name)
    if asset is None:
        missing.setdefault(f'mesh "{name}"', "no <asset><mesh> of that name")
        return None
    scale = tuple((floats(asset.get("scale")) or (1.0, 1.0, 1.0))[:3])
    inline = floats(asset.get("vertex"))
    if inline is not None and len(inline) >= 9 and len(inline) % 3 == 0:
        vertices = np.array(inline, dtype=float).reshape(-1, 3) * np.asarray(scale)
        faces = floats(asset.get("face"))
        if faces is None or len(faces) % 3:
            missing.setdefault(f'mesh "{name}"', "inline vertices without faces (MuJoCo's convex hull) are not read")
            return None
        return Shape(body, "mesh", rotation, translation, (), vertices,
                     np.array(faces, dtype=np.int64).reshape(-1, 3), f"mesh {name}")
    file = _mesh_file(asset.get("file", ""), description)
    if file is None:
        missing.setdefault(asset.get("file", name), "not found (beside the model, under compiler meshdir or assetdir)")
        return None
    return mesh_shape(body, rotation, translation, file, scale, missing)


def _mesh_file(file: str, description: MjcfDescription) -> Path | None:
    if not file:
        return None
    folder = description.compiler.get("meshdir", description.compiler.get("assetdir", ""))
    model_dir = description.path.parent
    path = Path(file) if os.path.isabs(file) else model_dir / folder / file
    return path if path.is_file() else None
