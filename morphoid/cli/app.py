"""The ``morphoid`` command line: parses options, calls the library, renders with rich.

Every library error (:class:`morphoid.errors.MorphoidError`) becomes one line on stderr and exit
code 2, in one place: :func:`main`.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table
from typer._click import exceptions as click_errors  # typer's vendored click

from morphoid.cli.errors import handle_errors, report
from morphoid.errors import MorphoidError, UsageError, shorten

app = typer.Typer(
    name="morphoid",
    help="Find, verify and use the morphological symmetries of a robot from its URDF.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # help texts say "[default: ...]" literally; rich would eat the brackets
)


def console() -> Console:
    """Rich console on stdout; plain when piped, honouring NO_COLOR and FORCE_COLOR."""
    width = int(os.environ["COLUMNS"]) if os.environ.get("COLUMNS", "").isdigit() else None
    if width is None and not sys.stdout.isatty():
        width = 140  # tables of joint maps need room; a pipe has no width of its own
    return Console(width=width, highlight=False, soft_wrap=False)


def _xacro_args(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        if ":=" not in item:
            raise UsageError(f"--xacro-arg {item!r}: expected NAME:=VALUE, e.g. --xacro-arg prefix:=left_")
        key, value = item.split(":=", 1)
        out[key] = value
    return out


@app.command()
@handle_errors
def identify(
    robot: Annotated[str, typer.Argument(help="A .urdf/.xacro file or a bundled robot name (see `morphoid robots`).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Spec file to write [default: <robot>.symmetry.yaml].")] = None,
    fixed_base: Annotated[bool, typer.Option("--fixed-base", help="Treat the root link as fixed to the world.")] = False,
    tol: Annotated[float | None, typer.Option("--tol", help="Relative whole-body dynamics residual under which a symmetry is accepted [default: 7e-2, see docs/tolerance.md].")] = None,
    kinematic_only: Annotated[bool, typer.Option("--kinematic-only", help="Accept every kinematic symmetry whatever the inertias; residuals are still reported.")] = False,
    ignore_limits: Annotated[bool, typer.Option("--ignore-limits", help="Keep elements that map the joint limits outside their ranges.")] = False,
    keep_gravity: Annotated[bool, typer.Option("--keep-gravity", help="Keep only elements that map gravity onto itself.")] = False,
    xacro_arg: Annotated[list[str], typer.Option("--xacro-arg", help="xacro argument NAME:=VALUE (repeatable).")] = [],  # noqa: B006
    package_dir: Annotated[list[Path], typer.Option("--package-dir", help="Folder resolving package:// and $(find pkg) (repeatable).")] = [],  # noqa: B006
    as_json: Annotated[bool, typer.Option("--json", help="Print the spec as JSON on stdout instead of the summary.")] = False,
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="Show every stage of the algorithm.")] = False,
    samples: Annotated[int, typer.Option("--samples", help="Random configurations per verification test.")] = 128,
) -> None:
    """Identify a robot's morphological symmetry group, verify it, and write the spec."""
    from morphoid.cli.options import check_samples, check_tol, safe_stem
    from morphoid.cli.render import render_identify
    from morphoid.io.spec import to_document
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.identify import DEFAULT_TOL, find_symmetries

    check_samples(samples)
    check_tol(tol)
    if output is not None:
        _check_spec_output(output)
    loaded = load_robot(robot, fixed_base=True if fixed_base else None,
                        xacro_args=_xacro_args(xacro_arg), package_dirs=package_dir,
                        kinematic_only=kinematic_only)
    group, analysis = find_symmetries(loaded, tol=DEFAULT_TOL if tol is None else tol,
                                      kinematic_only=kinematic_only, samples=samples,
                                      ignore_limits=ignore_limits, keep_gravity=keep_gravity)
    out = output if output is not None else Path(f"{safe_stem(loaded.name)}.symmetry.yaml")
    _check_spec_output(out)
    group = _write_outputs(group, out)
    if as_json:
        sys.stdout.write(json.dumps(to_document(group), indent=2) + "\n")
        return
    render_identify(console(), group, analysis, str(out), verbose)


def _check_spec_output(out: Path) -> None:
    """Refuse -o before any work: SPEC.yaml and the SPEC.npz beside it must both be writable."""
    from morphoid.io.artifacts import npz_path_for
    from morphoid.io.atomic import check_output

    if out.suffix.lower() == ".npz":
        raise UsageError(f"-o {out}: the spec is YAML; SPEC.npz is written beside it (use -o {out.with_suffix('.yaml')})")
    check_output(out, "-o")
    check_output(npz_path_for(out), f"-o {out} (its NPZ)")


def _write_outputs(group, out: Path):
    """Write SPEC.npz (representations, isotypic bases), then SPEC.yaml referencing it."""
    from morphoid.io.artifacts import write_artifacts

    if out.suffix.lower() == ".npz":
        raise UsageError(f"-o {out}: the spec is YAML; SPEC.npz is written beside it (use -o {out.with_suffix('.yaml')})")
    return write_artifacts(group, out)


@app.command()
@handle_errors
def robots() -> None:
    """List the robots bundled in example-robot-data that morphoid can load by name."""
    from morphoid.robot.bundled import bundled_robots, portable_source

    found = bundled_robots()
    if not found:
        raise MorphoidError("example-robot-data is not installed: pip install example-robot-data")
    table = Table(title=f"{len(found)} bundled robots")
    for col in ("name", "base", "description"):
        table.add_column(col)
    for name in sorted(found):
        b = found[name]
        table.add_row(name, "floating" if b.floating_base else "fixed", portable_source(b.path))
    console().print(table)


from morphoid.cli.basis_cmd import register as register_basis  # noqa: E402  (needs `app` above)

register_basis(app)

from morphoid.cli.show_cmd import register as _register_show  # noqa: E402  (needs `app` above)

_register_show(app)

from morphoid.cli.augment_cmd import register as _register_augment  # noqa: E402  (needs `app` above)

_register_augment(app)

from morphoid.cli.check_cmd import register as _register_check  # noqa: E402  (needs `app` above)

_register_check(app)

from morphoid.cli.decompose_cmd import register as _register_decompose  # noqa: E402  (needs `app` above)

_register_decompose(app)


def main() -> None:
    """Entry point: run the app, turning library and usage errors into one line and exit code 2."""
    try:
        _refuse_folder_outputs(sys.argv[1:])
        code = app(standalone_mode=False)  # non-standalone click returns Exit codes instead of raising
        sys.exit(code if isinstance(code, int) else 0)
    except MorphoidError as e:
        report(e)
        sys.exit(e.exit_code)
    except (typer.Exit, SystemExit) as e:
        code = getattr(e, "exit_code", getattr(e, "code", 0))
        sys.exit(code if isinstance(code, int) else 0)
    except typer.Abort as e:
        # click turns EOFError into Abort as well as Ctrl-C; only Ctrl-C is an interruption
        if isinstance(e.__cause__, EOFError):
            report(MorphoidError(f"an input ended unexpectedly ({e.__cause__ or 'EOFError'}); "
                                 "check that the files given are complete"))
            sys.exit(2)
        sys.stderr.write("morphoid: interrupted\n")
        sys.exit(130)
    except click_errors.NoArgsIsHelpError as e:
        sys.stderr.write(e.ctx.get_help() + "\n" if e.ctx is not None else str(e) + "\n")
        sys.exit(2)
    except click_errors.ClickException as e:
        report(MorphoidError(usage_message(e)))
        sys.exit(2)
    except Exception as e:
        if os.environ.get("MORPHOID_DEBUG"):
            raise
        message = shorten(f"{type(e).__name__}: {e}")
        sys.stderr.write(f"morphoid: internal error: {message} "
                         "(set MORPHOID_DEBUG=1 for the traceback and please report it)\n")
        sys.exit(1)


OUTPUT_OPTIONS = ("-o", "--output", "--plot")


def _refuse_folder_outputs(argv: list[str]) -> None:
    """Refuse ``-o DIR/``: click turns it into Path("DIR"), a file, before any check sees the slash."""
    for k, arg in enumerate(argv):
        option, _, value = arg.partition("=")
        if option in OUTPUT_OPTIONS and not value and k + 1 < len(argv):
            value = argv[k + 1]
        elif option not in OUTPUT_OPTIONS or not value:
            continue
        if value.endswith(("/", os.sep)):
            raise UsageError(f"{option} {value}: names a folder; name a file in it, e.g. {option} "
                             f"{value}out.yaml")


def usage_message(error: click_errors.ClickException) -> str:
    """A click usage error on one line: the command, what is wrong, where to read the usage."""
    ctx = getattr(error, "ctx", None)
    command = ctx.command_path if ctx is not None else "morphoid"
    return f"{command}: {error.format_message().rstrip('.')}; see {command} --help"


if __name__ == "__main__":
    main()
