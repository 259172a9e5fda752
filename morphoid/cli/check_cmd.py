"""``morphoid check``: the CI gate.

Exit 0 when every description holds, 1 when one is broken, 2 on usage or input errors (a robot
that cannot be read or has no spec is reported, and the others are still checked). On a terminal a
progress bar counts the descriptions checked.
"""

from __future__ import annotations

import glob
import shlex
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console

from morphoid.check.report import REPORTERS, exit_code, render, render_text, write_step_summary
from morphoid.cli.console import console, progress_bar
from morphoid.cli.options import (
    Command,
    FixedBase,
    PackageDirs,
    XacroArgs,
    check_fixed_base,
    check_format,
    robot_options,
    spec_option,
    xacro_args,
)
from morphoid.errors import MorphoidError, UsageError

SPEC_SUFFIX = ".symmetry.yaml"
_GLOB_CHARS = set("*?[")


def expand_robots(arguments: list[str]) -> list[str]:
    """Files, bundled names and globs (``**`` recursive, expanded here, sorted) in order."""
    out: list[str] = []
    for arg in arguments:
        if _GLOB_CHARS & set(arg) and not Path(arg).exists():
            matches = sorted(p for p in glob.glob(arg, recursive=True) if Path(p).is_file())
            if not matches:
                raise UsageError(f"{arg}: no file matches this pattern")
            out += matches
        else:
            out.append(arg)
    return list(dict.fromkeys(out))


def spec_name(robot: str) -> str:
    """The name a description pairs by under --specs: ``urdf/solo12.urdf.xacro`` -> ``solo12``."""
    from morphoid.robot.load import description_stem

    return description_stem(Path(robot.split(":", 1)[1] if robot.startswith("example-robot-data:") else robot).name)


def check(
    robots: Annotated[list[str], typer.Argument(metavar="ROBOT", show_default=False, help="Descriptions: .urdf/.xacro/MJCF files, globs such as 'urdf/**/*.urdf' (quoted; expanded by morphoid), or bundled robot names.")],
    spec: spec_option("Spec every ROBOT must match (written by morphoid identify), or a MorphoSymm robot config to audit.") = None,
    specs: Annotated[Path | None, typer.Option("--specs", metavar="DIR", help="Folder of specs: ROBOT pairs with DIR/<name>.symmetry.yaml (urdf/solo12.urdf -> DIR/solo12.symmetry.yaml).")] = None,
    expect_group: Annotated[str | None, typer.Option("--expect-group", metavar="LABEL", help="Group every ROBOT must have, compared by structure: an abstract label (C2xC2), a point group (C2v, D2h) or a MorphoSymm label (K4, DH2), any case.")] = None,
    min_order: Annotated[int | None, typer.Option("--min-order", metavar="N", help="Smallest group order accepted.")] = None,
    tol: Annotated[float | None, typer.Option("--tol", metavar="TOL", help="Acceptance tolerance (default: the spec's, else 7e-2).")] = None,
    fmt: Annotated[str, typer.Option("--format", metavar="FORMAT", help=f"Output: {', '.join(REPORTERS)}.")] = "text",
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="Write the report to FILE instead of stdout.")] = None,
    xacro_arg: XacroArgs = [],  # noqa: B006
    package_dir: PackageDirs = [],  # noqa: B006
    fixed_base: FixedBase = False,
    geometry: Annotated[bool, typer.Option("--geometry", help="Also hold each link's <inertial> against its visual shapes (notes MORPHOID009).")] = False,
    recheck: Annotated[bool, typer.Option("--recheck", help="Identify every description again, also one unchanged since its spec was written (a URDF or xacro whose expanded text has the sha256 the unedited spec records, checked by the morphoid version that wrote it), which otherwise passes on the recorded verification.")] = False,
) -> None:
    """Check that descriptions still have their recorded symmetry (exit 0 holds, 1 broken, 2 error).

    A description that cannot be read (or has no spec) gives one error line on stderr and exit
    code 2, but the others are still checked and the report is still written (stdout or -o),
    listing the errors beside the results.
    """
    from morphoid.check.gate import check_morphosymm, check_robot, expected_structure
    from morphoid.cli.errors import report
    from morphoid.cli.options import check_tol
    from morphoid.cli.wording import cli_wording
    from morphoid.io.atomic import check_not_input, check_output
    from morphoid.symmetry.group import SymmetryGroup

    check_format(fmt, tuple(REPORTERS))
    expect = spec
    if expect is not None and specs is not None:
        raise UsageError("--spec and --specs are alternatives: give one spec for every robot, "
                         "or a folder to pair them by name")
    if expect is None and specs is None and expect_group is None and min_order is None:
        raise UsageError("nothing to check against: pass --spec SPEC.yaml, --specs DIR, "
                         "--expect-group LABEL or --min-order N")
    if specs is not None and not specs.is_dir():
        raise UsageError(f"--specs {specs}: not a folder")
    check_tol(tol)
    expected_structure(expect_group)  # a name that names no group: one line, exit 2, before any work
    if output is not None:
        check_output(output, "-o")
        check_not_input(output, {"spec": expect}, "-o")
    options = robot_options(xacro_arg, package_dir, fixed_base)
    morphosymm = _morphosymm_document(expect)
    if morphosymm is not None and (expect_group is not None or min_order is not None):
        raise UsageError("--spec with a MorphoSymm config checks its own group_label; "
                         "drop --expect-group / --min-order")
    if morphosymm is not None and fixed_base:
        raise UsageError("--fixed-base: a MorphoSymm config says its base itself (fix_base); drop --fixed-base")
    expected = SymmetryGroup.load(expect) if expect is not None and morphosymm is None else None
    if expected is not None:
        check_fixed_base(expected, fixed_base)

    results, errors = [], []
    described = expand_robots(robots)
    for d in described if output is not None else ():
        paired = specs / f"{spec_name(d)}{SPEC_SUFFIX}" if specs is not None else None
        check_not_input(output, {"description": d, "spec": paired}, "-o")
    with progress_bar("checking", minimum=2) as progress:
        if progress is not None:
            progress(0, len(described))
        for done, robot in enumerate(described, 1):
            try:
                spec = expect
                if specs is not None:
                    spec = specs / f"{spec_name(robot)}{SPEC_SUFFIX}"
                    if not spec.is_file():
                        raise UsageError(_no_spec(robot, spec, xacro_arg, package_dir))
                    expected = SymmetryGroup.load(spec)
                if morphosymm is not None:
                    result = check_morphosymm(robot, expect, document=morphosymm, tol=tol,
                                              xacro_args=options["xacro_args"], package_dirs=package_dir)
                else:
                    if specs is not None:
                        check_fixed_base(expected, fixed_base)
                    result = check_robot(robot, expected, expect_group=expect_group, min_order=min_order,
                                         tol=tol, geometry=geometry, recheck=recheck, **options)
                if spec is not None:
                    result = _with_spec(result, str(spec))
                results.append(result)
            except MorphoidError as e:
                errors.append((robot, cli_wording(str(e))))
                report(e)
            if progress is not None:
                progress(done, len(described))
    if fmt == "github":
        write_step_summary(results, errors)
    if fmt == "text" and output is None:
        render_text(_console(), results, errors)  # rich: colour on a terminal, plain when piped
    elif output is None:
        sys.stdout.write(render(fmt, results, errors))
    else:
        _write(output, render(fmt, results, errors))
    raise typer.Exit(exit_code(results, errors))


def _no_spec(robot: str, spec: Path, xacro_arg: list[str], package_dir: list[Path]) -> str:
    """Why ``robot`` cannot be checked under --specs, and the command that records its spec.

    The command (with the same robot options) is suggested only if the description loads: one
    that identify refuses (an impossible inertia, an unsupported joint) gets that refusal instead.
    """
    from morphoid.robot.load import load_robot

    try:
        load_robot(robot, xacro_args=xacro_args(xacro_arg), package_dirs=package_dir)
    except MorphoidError as e:
        return f"no spec {spec} for {robot}, and identify cannot record one: {e}"
    options = [x for a in xacro_arg for x in ("--xacro-arg", a)]
    options += [x for d in package_dir for x in ("--package-dir", str(d))]
    return f"no spec {spec} for {robot}; record one with: " + shlex.join(
        ["morphoid", "identify", robot, *options, "-o", str(spec)])


def _morphosymm_document(expect: Path | None) -> dict | None:
    """The YAML of --spec when it is a MorphoSymm robot config (its keys), its defaults merged.

    Once the file is a config, a problem in it or its defaults is reported as the config's.
    """
    from morphoid.io.morphosymm import is_morphosymm_config, is_morphosymm_file, read_config_document

    if expect is None or not expect.is_file() or not is_morphosymm_file(expect):
        return None
    document = read_config_document(expect)
    return document if is_morphosymm_config(document) else None


def _console() -> Console:
    """Rich console on stdout, one finding per line (no wrapping), so CI logs stay greppable.

    Colour follows NO_COLOR / FORCE_COLOR and is off when piped (rich decides).
    """
    base = console()
    return Console(width=base.width, highlight=False, soft_wrap=True)


def _with_spec(result, spec: str):
    import dataclasses

    return dataclasses.replace(result, spec=spec)


def _write(path: Path, text: str) -> None:
    from morphoid.io.atomic import atomic_write

    try:
        atomic_write(path, text, "-o")
    except OSError as e:
        raise UsageError(f"-o {path}: cannot write the report: {e.strerror}") from e


def register(app: typer.Typer) -> None:
    """Add ``check`` to the ``morphoid`` app."""
    app.command("check", cls=Command)(check)
