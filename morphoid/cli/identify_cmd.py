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
    check_samples,
    check_tol,
    robot_options,
    safe_stem,
)
from morphoid.errors import UsageError


def identify(
    robot: Annotated[str, typer.Argument(metavar="ROBOT", show_default=False, help="A .urdf/.xacro/MJCF file or a bundled robot name (see `morphoid robots`).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="Spec file to write [default: <robot>.symmetry.yaml].")] = None,
    fixed_base: FixedBase = False,
    tol: Annotated[float | None, typer.Option("--tol", metavar="TOL", help="Relative whole-body dynamics residual under which a symmetry is accepted [default: 7e-2, see docs/tolerance.md].")] = None,
    kinematic_only: Annotated[bool, typer.Option("--kinematic-only", help="Accept every kinematic symmetry whatever the inertias; residuals are still reported.")] = False,
    ignore_limits: Annotated[bool, typer.Option("--ignore-limits", help="Keep elements that map the joint limits outside their ranges.")] = False,
    keep_gravity: Annotated[bool, typer.Option("--keep-gravity", help="Keep only elements that map gravity onto itself.")] = False,
    xacro_arg: XacroArgs = [],  # noqa: B006
    package_dir: PackageDirs = [],  # noqa: B006
    as_json: Annotated[bool, typer.Option("--json", help="Print the spec as JSON on stdout instead of the summary.")] = False,
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="Show every stage of the algorithm.")] = False,
    samples: Annotated[int, typer.Option("--samples", metavar="N", help="Random configurations per verification test.")] = 128,
) -> None:
    """Identify a robot's morphological symmetry group, verify it, and write the spec."""
    from morphoid.cli.render import render_identify
    from morphoid.io.spec import to_document
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.identify import DEFAULT_TOL, find_symmetries

    check_samples(samples)
    check_tol(tol)
    if output is not None:
        _check_spec_output(output)
    loaded = load_robot(robot, **robot_options(xacro_arg, package_dir, fixed_base), kinematic_only=kinematic_only)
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

    return write_artifacts(group, out)


def register(app: typer.Typer) -> None:
    """Add ``identify`` to the ``morphoid`` app."""
    app.command("identify", cls=Command)(identify)
