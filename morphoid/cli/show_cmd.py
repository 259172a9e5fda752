"""``morphoid show``: draw a spec's symmetries (or its normal modes) to a PNG or SVG file.

Library errors become one line and exit code 2 (``morphoid.cli.errors.handle_errors``); the image is
written atomically, so a failed run leaves no file behind.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from morphoid.cli.errors import handle_errors
from morphoid.errors import UsageError


@handle_errors
def show(
    spec: Annotated[Path, typer.Argument(help="A spec YAML written by `morphoid identify`.")],
    q: Annotated[str | None, typer.Option("--q", help="Configuration: random (seeded), neutral, or a .npy/.npz/.csv/.txt file with one configuration (nq, or nq_js joint values) [default: random].")] = None,
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Image to write, .png or .svg [default: <robot>.symmetries.png, or <robot>.modes.png].")] = None,
    element: Annotated[list[str], typer.Option("--element", help="Only this element, beside the identity (repeatable, or comma-separated).")] = [],  # noqa: B006
    modes: Annotated[bool, typer.Option("--modes", help="One panel per isotypic subspace of TqQ_js instead: the robot displaced from neutral along it.")] = False,
    robot: Annotated[str | None, typer.Option("--robot", help="The robot's URDF or xacro, or a bundled name, when the spec's source is not at hand.")] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of --q random.")] = 0,
) -> None:
    """Draw the robot in the configuration g.q for every symmetry g, or its normal modes."""
    from morphoid.cli.app import console
    from morphoid.cli.options import safe_stem
    from morphoid.io.atomic import check_output
    from morphoid.io.spec import matching_robot
    from morphoid.show import scene as pictures
    from morphoid.symmetry.group import SymmetryGroup

    names = [n.strip() for item in element for n in item.split(",") if n.strip()]
    if modes and (names or q is not None):
        raise UsageError("--modes draws every isotypic subspace from the neutral configuration; "
                         "drop --element and --q")
    group = SymmetryGroup.load(spec)
    out = output if output is not None else Path(
        f"{safe_stem(group.robot.name)}.{'modes' if modes else 'symmetries'}.png")
    if out.suffix.lower().lstrip(".") not in pictures.FORMATS:
        raise UsageError(f"-o {out}: use a .png or .svg file name")
    check_output(out, "-o")
    loaded = matching_robot(group, robot)
    if modes:
        picture = pictures.mode_picture(group, loaded)
    else:
        q_arg = q if q is not None else "random"
        configuration = pictures.configuration(loaded, q_arg, seed=seed)
        caption = f"q {q_arg}" + (f" (seed {seed})" if q_arg == "random" else "")
        picture = pictures.symmetry_picture(group, loaded, configuration, names, caption=caption)
    pictures.render(picture, out)
    width, height = picture.pixels
    what = "isotypic subspaces" if modes else "elements"
    console().print(f"wrote {out} ({len(picture.panels)} {what}, {width}x{height} px)")


def register(app: typer.Typer) -> None:
    """Add ``show`` to the ``morphoid`` app."""
    app.command("show")(show)
