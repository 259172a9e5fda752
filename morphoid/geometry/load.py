"""``load_geometry``: a robot's shapes from a URDF, xacro or MJCF file or a bundled robot's name."""

from __future__ import annotations

from pathlib import Path

from morphoid.geometry.mjcf_geoms import mjcf_geometry
from morphoid.geometry.shapes import KINDS, RobotGeometry, urdf_geometry
from morphoid.robot.bundled import resolve_robot
from morphoid.robot.description import read_description
from morphoid.robot.model import freeze_zero_range_joints

__all__ = ["load_geometry"]


def load_geometry(
    robot: str | Path, *, kind: str = "collision", xacro_args: dict[str, str] | None = None,
    package_dirs=(),
) -> RobotGeometry:
    """The shapes of a URDF/xacro/MJCF path or a bundled robot name (the arguments of ``load_robot``).

    ``kind="collision"`` reads ``<collision>``; a link without any takes its ``<visual>`` shapes.
    An MJCF file's geoms are read by :func:`morphoid.geometry.mjcf_geoms.mjcf_geometry`.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")
    path, bundled = resolve_robot(str(robot))
    if path.suffix.lower() in (".xml", ".mjcf"):
        return mjcf_geometry(path, kind=kind)
    dirs = [Path(d).expanduser().absolute() for d in package_dirs]
    if bundled is not None:
        dirs += list(bundled.package_dirs)
    description = read_description(path, xacro_args=xacro_args, package_dirs=dirs)
    xml, _ = freeze_zero_range_joints(description.xml)
    return urdf_geometry(xml, path, dirs, kind=kind)
