"""Options shared by the commands, and the checks of their values (each failing with one line, exit 2).

The CLI convention, in one place:

- a spec that is the command's main input is an argument (``basis SPEC``); a spec beside data is
  ``--spec/-s`` (``augment DATA -s SPEC``);
- element selections are ``--elements/-e NAMES`` (comma-separated or repeated; ``all``,
  ``gravity``);
- wherever a robot is loaded: ``--xacro-arg``, ``--package-dir``, ``--fixed-base``;
- machine-readable output is ``--format FORMAT`` (``text`` or ``json``; ``check`` adds ``github``,
  ``sarif``, ``junit``), never a separate ``--json``;
- metavars say what to type (FILE, NAMES, N), not Python types.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Annotated

import typer
from typer.core import TyperArgument, TyperCommand

from morphoid.errors import UsageError
from morphoid.io.spec import MAX_SAMPLES


class Command(TyperCommand):
    """A morphoid command whose --help reads as plain words, not Python.

    Arguments show their metavar (``SPEC``), not a type (typer adds ``<path>``, ``<list[str]>``),
    and appear in the usage line as click writes them (``check [OPTIONS] ROBOT...``; typer writes
    ``{ROBOT}...``). Number options take no ``min=``/``max=`` (typer's range text, ``[x>=1]``, is
    drawn by hooks that changed between typer releases): their help ends in :func:`range_text`'s
    words and :func:`check_range` refuses what is outside.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        for param in self.params:
            if isinstance(param, TyperArgument) and param.metavar is not None:
                param.display_type_rich = _no_type  # read by typer >= 0.26 for the help table; earlier ones show the metavar

    def collect_usage_pieces(self, ctx) -> list[str]:
        """The usage line after the command's name (click's public hook): ``[OPTIONS] ROBOT...``."""
        pieces = [self.options_metavar] if self.options_metavar else []
        return pieces + [usage_name(p) for p in self.get_params(ctx) if isinstance(p, TyperArgument)]


def _no_type(ctx) -> None:
    return None


def usage_name(argument: TyperArgument) -> str:
    """An argument in the usage line: ``SPEC``, ``[SPEC]`` if optional, ``ROBOT...`` if repeatable."""
    name = argument.metavar or argument.name.upper()
    name = name if argument.required else f"[{name}]"
    return name + ("..." if argument.nargs != 1 else "")


def range_text(low: float | None, high: float | None) -> str | None:
    """The allowed values of a number option in words: ``at least 1``, ``between 1 and 9``."""
    if low is None and high is None:
        return None
    if high is None:
        return f"at least {low}"
    if low is None:
        return f"at most {high}"
    return f"between {low} and {high}"


SpecArgument = Annotated[Path, typer.Argument(metavar="SPEC", show_default=False,
                                              help="A spec YAML written by `morphoid identify`.")]
XacroArgs = Annotated[list[str], typer.Option("--xacro-arg", metavar="NAME:=VALUE", show_default=False,
                                              help="xacro argument (repeatable).")]
PackageDirs = Annotated[list[Path], typer.Option("--package-dir", metavar="DIR", show_default=False,
                                                 help="Folder resolving package:// and $(find pkg) (repeatable).")]
FixedBase = Annotated[bool, typer.Option("--fixed-base", help="Treat the root link as fixed to the world.")]


def spec_option(help: str):
    """``--spec/-s FILE``: a spec beside the command's data."""
    return Annotated[Path | None, typer.Option("--spec", "-s", metavar="FILE", show_default=False, help=help)]


def elements_option(help: str):
    """``--elements/-e NAMES``: comma-separated or repeated element names, ``all`` or ``gravity``."""
    return Annotated[list[str], typer.Option("--elements", "-e", metavar="NAMES", show_default=False, help=help)]


TEXT, JSON = "text", "json"
OUTPUT_FORMATS = (TEXT, JSON)


def format_option(help: str):
    """``--format FORMAT``: ``text`` (rich, for people) or ``json`` (for scripts) on stdout."""
    return Annotated[str, typer.Option("--format", metavar="FORMAT", help=help)]


def check_format(fmt: str, formats: tuple[str, ...] = OUTPUT_FORMATS) -> str:
    """``--format`` is one of ``formats``; anything else is a usage error naming them."""
    if fmt not in formats:
        raise UsageError(f"--format {fmt}: unknown format; valid formats: {', '.join(formats)}")
    return fmt


def xacro_args(items: list[str]) -> dict[str, str]:
    """``--xacro-arg NAME:=VALUE`` items as a mapping for :func:`morphoid.robot.load.load_robot`."""
    out = {}
    for item in items:
        if ":=" not in item:
            raise UsageError(f"--xacro-arg {item!r}: expected NAME:=VALUE, e.g. --xacro-arg prefix:=left_")
        key, value = item.split(":=", 1)
        out[key] = value
    return out


def robot_options(xacro_arg: list[str], package_dir: list[Path], fixed_base: bool) -> dict:
    """The robot options of a command as keyword arguments of :func:`~morphoid.robot.load.load_robot`.

    Without ``--fixed-base`` the base is left to the description (None), not forced floating.
    """
    missing = [d for d in package_dir if not d.is_dir()]
    if missing:
        raise UsageError(f"--package-dir {missing[0]}: no such folder; name the folder that holds the "
                         "description's packages (a ROS workspace's src)")
    return {"xacro_args": xacro_args(xacro_arg), "package_dirs": list(package_dir),
            "fixed_base": True if fixed_base else None}


def check_tol(tol: float | None, option: str = "--tol") -> float | None:
    """A tolerance is a finite number > 0 (``nan`` and ``inf`` parse as floats)."""
    if tol is not None and not (math.isfinite(tol) and tol > 0):
        raise UsageError(f"{option} {tol}: must be a finite number > 0, e.g. {option} 7e-2")
    return tol


def check_range(value: float | None, option: str, low: float | None = None, high: float | None = None):
    """A number option within ``[low, high]`` (None: unbounded on that side; an unset option passes)."""
    if value is not None and ((low is not None and value < low) or (high is not None and value > high)):
        shown = str(value) if len(str(value)) <= 20 else f"{str(value)[:12]}... ({len(str(value))} digits)"
        raise UsageError(f"{option} {shown}: must be {range_text(low, high)}")
    return value


def check_samples(samples: int, option: str = "--samples") -> int:
    """Random configurations per test: 1 to ``MAX_SAMPLES`` (memory and time grow with it)."""
    if not 1 <= samples <= MAX_SAMPLES:
        shown = str(samples) if len(str(samples)) <= 20 else f"{str(samples)[:12]}... ({len(str(samples))} digits)"
        raise UsageError(f"{option} {shown}: must be between 1 and {MAX_SAMPLES}, e.g. {option} 128")
    return samples


def safe_stem(name: str, fallback: str = "robot") -> str:
    """A robot name usable as a default file name: no folders, no odd characters, short."""
    stem = re.sub(r"[^A-Za-z0-9_.+-]", "_", str(name)).strip(".")[:100]
    return stem or fallback


def check_fixed_base(group, fixed_base: bool) -> None:
    """``--fixed-base`` beside a spec must agree with the base the spec records."""
    if fixed_base and group.robot.base != "fixed":
        raise UsageError(f"--fixed-base: the spec of {group.robot.name} records a floating base; drop "
                         "--fixed-base, or make a spec with morphoid identify ROBOT --fixed-base")
