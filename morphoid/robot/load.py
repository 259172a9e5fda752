"""``load_robot``: from a path or a bundled robot name to a validated :class:`Robot`."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path

from morphoid.errors import RobotNotFound, UsageError
from morphoid.robot.bundled import bundled_robots, resolve_robot, robots_dir
from morphoid.robot.description import read_description
from morphoid.robot.mjcf import build_mjcf_robot, is_mjcf, read_mjcf
from morphoid.robot.mjcf_validation import raise_if_invalid_mjcf
from morphoid.robot.model import Robot, build_robot, freeze_zero_range_joints, robot_from_model
from morphoid.robot.validation import raise_if_invalid

BUNDLED_PREFIX = "example-robot-data:"

__all__ = ["load_robot", "robot_from_model"]


def load_robot(
    robot: str | Path,
    *,
    fixed_base: bool | None = None,
    xacro_args: dict[str, str] | None = None,
    package_dirs: Sequence[str | Path] = (),
    kinematic_only: bool = False,
) -> Robot:
    """Resolve, expand (xacro), validate and build a robot.

    The base is floating unless ``fixed_base`` is set, the URDF fixes its root to ``world``, or a
    bundled robot is known to be fixed (arms, hands, pendulums). Errors in the description raise
    :class:`~morphoid.errors.DescriptionError`; its warnings (see :mod:`morphoid.robot.validation`) end
    up in ``Robot.warnings``. With ``kinematic_only`` physically impossible inertias are warnings.
    """
    path, bundled = _resolve(str(robot))
    if is_mjcf(path):
        return _load_mjcf(path, fixed_base=fixed_base, xacro_args=xacro_args)
    # like every path on a command line, a relative package folder is taken from the working
    # directory (xacro would read it from the including file's folder)
    dirs = [Path(d).expanduser().absolute() for d in package_dirs]
    if bundled is not None:
        dirs.append(bundled.package_root)
        if fixed_base is None and not bundled.floating_base:
            fixed_base = True
    description = read_description(path, xacro_args=xacro_args, package_dirs=dirs)
    xml, frozen = freeze_zero_range_joints(description.xml)
    warnings = [*frozen, *raise_if_invalid(xml, str(path), kinematic_only=kinematic_only)]
    name = bundled.name if bundled is not None else (description.name or path.stem)
    robot = build_robot(
        xml, name=name, source=portable_source(path), sha256=description.sha256,
        fixed_base=fixed_base, source_lines=description.source_lines,
    )
    return dataclasses.replace(robot, warnings=(*robot.warnings, *warnings))


def _load_mjcf(path: Path, *, fixed_base: bool | None, xacro_args) -> Robot:
    if xacro_args:
        raise UsageError(f"{path}: --xacro-arg applies to xacro files, not to MJCF")
    description = read_mjcf(path)
    warnings = raise_if_invalid_mjcf(description)
    robot = build_mjcf_robot(description, name=description.name or path.stem,
                             source=portable_source(path), fixed_base=fixed_base)
    return dataclasses.replace(robot, warnings=(*robot.warnings, *warnings))


def portable_source(path: Path) -> str:
    """How a spec records where the robot came from: bundled files by their place in the data."""
    root = robots_dir()
    if root is not None:
        try:
            return BUNDLED_PREFIX + path.resolve().relative_to(root.resolve()).as_posix()
        except ValueError:
            pass
    return str(path)


def _resolve(arg: str):
    if arg.startswith(BUNDLED_PREFIX):
        root = robots_dir()
        relative = arg[len(BUNDLED_PREFIX):]
        if root is None or not (root / relative).is_file():
            raise RobotNotFound(f"{arg}: not in the installed example-robot-data "
                                "(pip install example-robot-data, or pass --robot FILE)")
        for bundled in bundled_robots().values():
            if bundled.path.resolve() == (root / relative).resolve():
                return bundled.path, bundled
        return root / relative, None
    return resolve_robot(arg)
