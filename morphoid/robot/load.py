"""``load_robot``: from a path or a bundled robot name to a validated :class:`Robot`.

Which reader a file goes to is decided by its suffix alone, in :data:`READERS`: adding an input
format is adding one reader function and its suffixes there.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from morphoid.errors import RobotNotFound, UsageError
from morphoid.robot.bundled import BundledRobot, portable_source, resolve_robot
from morphoid.robot.description import read_description
from morphoid.robot.model import Robot, build_robot, freeze_zero_range_joints, robot_from_model
from morphoid.robot.validation import raise_if_invalid

__all__ = ["READERS", "LoadOptions", "description_sha256", "description_stem", "load_robot", "robot_from_model"]


@dataclass(frozen=True)
class LoadOptions:
    """What a caller of :func:`load_robot` may ask of every reader (each uses what applies)."""

    fixed_base: bool | None = None
    xacro_args: Mapping[str, str] | None = None
    package_dirs: tuple[Path, ...] = ()
    kinematic_only: bool = False


Reader = Callable[[Path, "BundledRobot | None", LoadOptions], Robot]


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
    path, bundled = resolve_robot(str(robot))
    # like every path on a command line, a relative package folder is taken from the working
    # directory (xacro would read it from the including file's folder)
    options = LoadOptions(fixed_base=fixed_base, xacro_args=xacro_args, kinematic_only=kinematic_only,
                          package_dirs=tuple(Path(d).expanduser().absolute() for d in package_dirs))
    return READERS[_suffix(path)](path, bundled, options)


def description_sha256(
    robot: str | Path,
    *,
    xacro_args: dict[str, str] | None = None,
    package_dirs: Sequence[str | Path] = (),
) -> str | None:
    """The ``Robot.sha256`` :func:`load_robot` would record, without validating or building the robot.

    That is the sha256 of a URDF's text, or of a xacro's expansion (the text pinocchio reads), for
    URDF and xacro only: None for MJCF, whose inertias may come from its mesh files.
    """
    path, bundled = resolve_robot(str(robot))
    if READERS[_suffix(path)] is not _load_urdf:
        return None
    options = LoadOptions(xacro_args=xacro_args,
                          package_dirs=tuple(Path(d).expanduser().absolute() for d in package_dirs))
    return _read_urdf(path, bundled, options).sha256


def _read_urdf(path: Path, bundled: BundledRobot | None, options: LoadOptions):
    dirs = [*options.package_dirs, *([bundled.package_root] if bundled is not None else [])]
    return read_description(path, xacro_args=options.xacro_args, package_dirs=dirs)


def _load_urdf(path: Path, bundled: BundledRobot | None, options: LoadOptions) -> Robot:
    """URDF, and xacro expanded to URDF (read_description tells them apart)."""
    fixed_base = options.fixed_base
    if bundled is not None and fixed_base is None and not bundled.floating_base:
        fixed_base = True
    description = _read_urdf(path, bundled, options)
    xml, frozen = freeze_zero_range_joints(description.xml)
    warnings = [*description.notes, *frozen,
                *raise_if_invalid(xml, str(path), kinematic_only=options.kinematic_only)]
    name = bundled.name if bundled is not None else (description.name or path.stem)
    robot = build_robot(
        xml, name=name, source=portable_source(path), sha256=description.sha256,
        fixed_base=fixed_base, source_lines=description.source_lines,
    )
    return dataclasses.replace(robot, warnings=(*robot.warnings, *warnings))


def _load_mjcf(path: Path, bundled: BundledRobot | None, options: LoadOptions) -> Robot:
    """MuJoCo's MJCF, read by pinocchio (see morphoid.robot.mjcf)."""
    # imported here: a URDF run never loads the MJCF reader (tests/test_imports.py)
    from morphoid.robot.mjcf import build_mjcf_robot, read_mjcf
    from morphoid.robot.mjcf_validation import raise_if_invalid_mjcf

    if options.xacro_args:
        raise UsageError(f"{path}: xacro_args=... applies to xacro files, not to MJCF")
    description = read_mjcf(path)
    warnings = raise_if_invalid_mjcf(description)
    robot = build_mjcf_robot(description, name=description.name or path.stem,
                             source=portable_source(path), fixed_base=options.fixed_base)
    return dataclasses.replace(robot, warnings=(*robot.warnings, *warnings))


READERS: dict[str, Reader] = {
    ".urdf": _load_urdf,
    ".urdf.xacro": _load_urdf,
    ".xacro": _load_urdf,
    ".xml": _load_mjcf,
    ".mjcf": _load_mjcf,
}
"""Description readers by file suffix (case-sensitive; the longest matching suffix wins)."""


def _suffix(path: Path) -> str:
    """The READERS key of ``path``; RobotNotFound naming the readable suffixes if none."""
    for suffix in sorted(READERS, key=len, reverse=True):
        if path.name.endswith(suffix):
            return suffix
    *others, last = READERS
    raise RobotNotFound(f"{path}: not a robot description; morphoid reads {', '.join(others)} and "
                        f"{last} files")


def description_stem(name: str) -> str:
    """The file name without its description suffix: ``solo12.urdf.xacro`` -> ``solo12``."""
    for suffix in sorted(READERS, key=len, reverse=True):
        if name.endswith(suffix):
            return name.removesuffix(suffix)
    return name
