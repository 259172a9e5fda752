"""``morphoid identify ROBOT``: find and verify the symmetry group, write the spec (YAML and NPZ)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated

import typer

from morphoid.cli.console import console
from morphoid.cli.options import (
    Command,
    FixedBase,
    PackageDirs,
    XacroArgs,
    check_format,
    check_samples,
    check_tol,
    format_option,
    robot_options,
    safe_stem,
)
from morphoid.errors import DescriptionError, UsageError


def identify(
    robot: Annotated[str, typer.Argument(metavar="ROBOT", show_default=False, help="A .urdf/.xacro/MJCF file or a bundled robot name (see `morphoid robots`).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="Spec file to write (and SPEC.npz beside it) [default: <robot>.symmetry.yaml; with --format json: none].")] = None,
    fixed_base: FixedBase = False,
    tol: Annotated[float | None, typer.Option("--tol", metavar="TOL", help="Relative whole-body dynamics residual under which a symmetry is accepted [default: 7e-2; the evidence: the README (the package description), \"What identification does\", step 6].")] = None,
    kinematic_only: Annotated[bool, typer.Option("--kinematic-only", help="Accept every kinematic symmetry whatever the inertias; residuals are still reported.")] = False,
    ignore_limits: Annotated[bool, typer.Option("--ignore-limits", help="Keep elements that map the joint limits outside their ranges.")] = False,
    keep_gravity: Annotated[bool, typer.Option("--keep-gravity", help="Keep only elements that map gravity onto itself.")] = False,
    xacro_arg: XacroArgs = [],  # noqa: B006
    package_dir: PackageDirs = [],  # noqa: B006
    fmt: format_option("text (a summary) or json (the spec as JSON on stdout, instead of the summary; no file is written unless -o is given).") = "text",
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="Show every stage of the algorithm.")] = False,
    samples: Annotated[int, typer.Option("--samples", metavar="N", help="Random configurations per verification test.")] = 128,
    geometry: Annotated[bool, typer.Option("--geometry", help="Also compare each link's shapes (collision, else visual meshes and primitives) with its image's; with --kinematic-only, or where the inertias are unusable, the geometry verifies the kinematic symmetries instead of the dynamics.")] = False,
) -> None:
    """Identify a robot's morphological symmetry group, verify it, and write the spec."""
    from morphoid.cli.render import render_geometry, render_identify
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.identify import DEFAULT_TOL, find_symmetries

    check_format(fmt)
    check_samples(samples)
    check_tol(tol)
    as_json = fmt == "json"
    if output is not None:
        _check_spec_output(output, robot)
    options = robot_options(xacro_arg, package_dir, fixed_base)
    unusable = None
    try:
        loaded = load_robot(robot, **options, kinematic_only=kinematic_only)
    except DescriptionError as e:
        if kinematic_only or "kinematic_only=True" not in str(e):
            raise
        if not geometry:  # where the inertias fail, the shapes may still verify the kinematics
            raise DescriptionError(e.path, [(e.problems[0][0], e.problems[0][1]
                                             + " (or --geometry verifies them by the link shapes)"),
                                            *e.problems[1:]]) from e
        loaded = load_robot(robot, **options, kinematic_only=True)  # raises again for anything else
        element, message = e.problems[0]
        more = len(e.problems) - 1
        unusable = (f"{element}: {message.split('; kinematic_only=True')[0]}"
                    + (f" (and {more} more problem{'s' if more > 1 else ''})" if more else ""))
    by_geometry = geometry and (kinematic_only or unusable is not None)
    group, analysis = find_symmetries(loaded, tol=DEFAULT_TOL if tol is None else tol,
                                      kinematic_only=kinematic_only or by_geometry, samples=samples,
                                      ignore_limits=ignore_limits, keep_gravity=keep_gravity)
    report = None
    if geometry:
        group, report = _geometry(group, robot, options, by_geometry, unusable)
    if as_json and output is None:  # what --help says: the spec on stdout, instead of the summary and files
        _print_json(group, report)
        return
    out = output if output is not None else Path(f"{safe_stem(loaded.name)}.symmetry.yaml")
    _check_spec_output(out, robot)
    group = _write_outputs(group, out)
    if as_json:
        _print_json(group, report)
        return
    render_identify(console(), group, analysis, str(out), verbose)
    if report is not None:
        render_geometry(console(), report, by_geometry)


def _print_json(group, report) -> None:
    """The spec as JSON on stdout, with the geometry's verdicts under ``geometry`` when asked."""
    from morphoid.io.spec import to_document

    document = to_document(group)
    if report is not None:
        document["geometry"] = report.to_dict()
    sys.stdout.write(json.dumps(document, indent=2) + "\n")


def _geometry(group, robot: str, options: dict, by_geometry: bool, unusable: str | None):
    """The geometry's report on the group, and the group it verifies when the dynamics cannot."""
    import dataclasses

    from morphoid.geometry import geometric_group, geometry_report, load_geometry

    where = {"xacro_args": options.get("xacro_args"), "package_dirs": options.get("package_dirs", ())}
    shapes = load_geometry(robot, **where)
    if not by_geometry:  # inertials against the visual shapes: collision models are often simplified
        return group, geometry_report(group, shapes, inertial_shapes=load_geometry(robot, kind="visual", **where))
    group, report = geometric_group(group, shapes)
    if unusable is not None:
        group = dataclasses.replace(group, warnings=(f"the inertias cannot verify a symmetry ({unusable}); "
                                                     "the geometry did", *group.warnings))
    return group, report


def _check_spec_output(out: Path, robot: str) -> None:
    """Refuse -o before any work: SPEC.yaml and the SPEC.npz beside it must both be writable (not ROBOT)."""
    from morphoid.io.artifacts import npz_path_for
    from morphoid.io.atomic import check_not_input, check_output

    if out.suffix.lower() == ".npz":
        raise UsageError(f"-o {out}: the spec is YAML; SPEC.npz is written beside it (use -o {out.with_suffix('.yaml')})")
    check_output(out, "-o")
    check_output(npz_path_for(out), f"-o {out} (its NPZ)")
    check_not_input(out, {"description": robot}, "-o")
    check_not_input(npz_path_for(out), {"description": robot}, f"-o {out} (its NPZ)")


def _write_outputs(group, out: Path):
    """Write SPEC.npz (representations, isotypic bases) and SPEC.yaml referencing it: the library's save."""
    from morphoid.io.spec import save_spec

    return save_spec(group, out)


def register(app: typer.Typer) -> None:
    """Add ``identify`` to the ``morphoid`` app."""
    app.command("identify", cls=Command)(identify)
