"""``morphoid check``: the CI gate.

Exit 0 when every description holds, 1 when one is broken, 2 on usage or input errors (a robot
that cannot be read or has no spec is reported, and the others are still checked). On a terminal a
progress bar counts the descriptions checked.
"""

from __future__ import annotations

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
    check_format,
    robot_options,
    spec_option,
)
from morphoid.errors import MissingSpec, MorphoidError, UsageError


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
    from morphoid.check.run import plan_checks, run_checks
    from morphoid.cli.errors import report
    from morphoid.cli.wording import cli_wording
    from morphoid.io.atomic import check_not_input

    check_format(fmt, tuple(REPORTERS))
    _check_options(spec, specs, expect_group, min_order, tol, output)
    plan = plan_checks(robots, spec, specs, expect_group=expect_group, min_order=min_order, tol=tol,
                       geometry=geometry, recheck=recheck, **robot_options(xacro_arg, package_dir, fixed_base))
    for description, paired in plan.pairs if output is not None else ():
        check_not_input(output, {"description": description, "spec": paired if plan.by_name else None}, "-o")

    def cli_error(e: MorphoidError) -> MorphoidError:
        return _no_spec(e, xacro_arg, package_dir) if isinstance(e, MissingSpec) and e.refusal is None else e

    with progress_bar("checking", minimum=2) as progress:
        run = run_checks(plan, progress, on_error=lambda robot, e: report(cli_error(e)))
    results = list(run.results)
    errors = [(robot, cli_wording(str(cli_error(e)))) for robot, e in run.errors]
    if fmt == "github":
        write_step_summary(results, errors)
    if fmt == "text" and output is None:
        render_text(_console(), results, errors)  # rich: colour on a terminal, plain when piped
    elif output is None:
        sys.stdout.write(render(fmt, results, errors))
    else:
        _write(output, render(fmt, results, errors))
    raise typer.Exit(exit_code(results, errors))


def _check_options(spec: Path | None, specs: Path | None, expect_group: str | None, min_order: int | None,
                   tol: float | None, output: Path | None) -> None:
    """Refuse contradictory or impossible options, in the flags' words, before any work."""
    from morphoid.check.gate import expected_structure
    from morphoid.cli.options import check_tol
    from morphoid.io.atomic import check_not_input, check_output

    if spec is not None and specs is not None:
        raise UsageError("--spec and --specs are alternatives: give one spec for every robot, "
                         "or a folder to pair them by name")
    if spec is None and specs is None and expect_group is None and min_order is None:
        raise UsageError("nothing to check against: pass --spec SPEC.yaml, --specs DIR, "
                         "--expect-group LABEL or --min-order N")
    if specs is not None and not specs.is_dir():
        raise UsageError(f"--specs {specs}: not a folder")
    check_tol(tol)
    expected_structure(expect_group)  # a name that names no group: one line, exit 2, before any work
    if output is not None:
        check_output(output, "-o")
        check_not_input(output, {"spec": spec}, "-o")


def _no_spec(error: MissingSpec, xacro_arg: list[str], package_dir: list[Path]) -> UsageError:
    """The library's missing spec with the command that records it, with the same robot options."""
    options = [x for a in xacro_arg for x in ("--xacro-arg", a)]
    options += [x for d in package_dir for x in ("--package-dir", str(d))]
    return UsageError(f"no spec {error.spec} for {error.robot}; record one with: " + shlex.join(
        ["morphoid", "identify", error.robot, *options, "-o", str(error.spec)]))


def _console() -> Console:
    """Rich console on stdout, one finding per line (no wrapping), so CI logs stay greppable.

    Colour follows NO_COLOR / FORCE_COLOR and is off when piped (rich decides).
    """
    base = console()
    return Console(width=base.width, highlight=False, soft_wrap=True)


def _write(path: Path, text: str) -> None:
    from morphoid.io.atomic import atomic_write

    try:
        atomic_write(path, text, "-o")
    except OSError as e:
        raise UsageError(f"-o {path}: cannot write the report: {e.strerror}") from e


def register(app: typer.Typer) -> None:
    """Add ``check`` to the ``morphoid`` app."""
    app.command("check", cls=Command)(check)
