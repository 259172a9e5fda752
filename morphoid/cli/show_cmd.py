"""``morphoid show SPEC``: draw a spec's symmetries (or its normal modes) to a PNG or SVG file.

The robot's shapes are drawn where they can be read (decimated meshes and primitives,
:mod:`morphoid.show.meshes`), stick figures otherwise, with a note saying why.

The image is written atomically, so a failed run leaves no file behind.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from morphoid.cli.console import console
from morphoid.cli.options import (
    Command,
    FixedBase,
    PackageDirs,
    SpecArgument,
    XacroArgs,
    check_fixed_base,
    elements_option,
    safe_stem,
    xacro_args,
)
from morphoid.errors import UsageError


def show(
    spec: SpecArgument,
    q: Annotated[str | None, typer.Option("--q", metavar="Q", help="Configuration: random (seeded), neutral, or a .npy/.npz/.csv/.txt file with one configuration (nq, or nq_js joint values) [default: random].")] = None,
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="Image to write, .png or .svg [default: <robot>.symmetries.png, or <robot>.modes.png].")] = None,
    elements: elements_option("Only these elements, beside the identity: names, comma-separated or repeated, gravity (the elements keeping gravity) or all.  [default: all]") = [],  # noqa: B006
    modes: Annotated[bool, typer.Option("--modes", help="One panel per isotypic subspace of TqQ_js instead: the robot displaced from neutral along it.")] = False,
    robot: Annotated[str | None, typer.Option("--robot", metavar="ROBOT", help="The robot's URDF, xacro or MJCF file, or a bundled name, when the spec's source is not at hand.")] = None,
    xacro_arg: XacroArgs = [],  # noqa: B006
    package_dir: PackageDirs = [],  # noqa: B006
    fixed_base: FixedBase = False,
    seed: Annotated[int, typer.Option("--seed", metavar="N", help="Seed of --q random.")] = 0,
    sticks: Annotated[bool, typer.Option("--sticks", help="Draw stick figures even where the robot's meshes can be read (they are drawn by default, decimated).")] = False,
    highlight: Annotated[str | None, typer.Option("--highlight", metavar="LINK", help="With meshes: draw LINK in full colour in panel e and, in each panel g, its mirrored partner (the link g maps it onto), the others faded.")] = None,
) -> None:
    """Draw the robot in the configuration g.q for every symmetry g, or its normal modes."""
    from morphoid.io.atomic import check_not_input, check_output
    from morphoid.io.spec import matching_robot
    from morphoid.show import scene as pictures
    from morphoid.symmetry.element_selection import element_names
    from morphoid.symmetry.group import SymmetryGroup

    names = list(elements)
    if modes and highlight is not None:
        raise UsageError("--highlight marks a link's mirrored partner in each element's panel; drop --modes")
    if modes and (element_names(names) or q is not None):
        raise UsageError("--modes draws every isotypic subspace from the neutral configuration; "
                         "drop --elements and --q")
    group = SymmetryGroup.load(spec)
    check_fixed_base(group, fixed_base)
    out = output if output is not None else Path(
        f"{safe_stem(group.robot.name)}.{'modes' if modes else 'symmetries'}.png")
    if out.suffix.lower().lstrip(".") not in pictures.FORMATS:
        raise UsageError(f"-o {out}: use a .png or .svg file name")
    check_output(out, "-o")
    check_not_input(out, {"spec": spec, "description": robot}, "-o")
    loaded = matching_robot(group, robot, xacro_args=xacro_args(xacro_arg), package_dirs=package_dir)
    meshes, note = None, ""
    if not sticks:
        from morphoid.show.meshes import drawable_geometry

        geometry, note = drawable_geometry(loaded, xacro_args=xacro_args(xacro_arg), package_dirs=package_dir)
        meshes = pictures.picture_meshes(loaded, geometry) if geometry is not None else None
    if modes:
        picture = _world_subtitles(pictures.mode_picture(group, loaded, meshes=meshes), group, loaded)
    else:
        q_arg = q if q is not None else "random"
        configuration = pictures.configuration(loaded, q_arg, seed=seed)
        caption = f"q {q_arg}" + (f" (seed {seed})" if q_arg == "random" else "")
        picture = pictures.symmetry_picture(group, loaded, configuration, names, caption=caption, meshes=meshes,
                                            highlight=highlight)
    pictures.render(picture, out)
    width, height = picture.pixels
    what = "isotypic subspaces" if modes else "elements"
    console().print(f"wrote {out} ({len(picture.panels)} {what}, {width}x{height} px)")
    if meshes is not None:
        console().print(f"drew the shapes of {len(meshes.links)} links "
                        f"({meshes.faces} of their {meshes.faces_read} triangles per panel)", highlight=False)
    if note:
        console().print(f"note: {note}", highlight=False)


def _world_subtitles(picture, group, robot):
    """The mode picture with each panel's subspace named as decompose names it (the world reading).

    The panels follow ``TqQ_js``'s isotypic decomposition in order, as the readings do; a
    subspace that moves no branch end keeps its symmetry pattern (the reading falls back to it).
    """
    import dataclasses
    import textwrap

    from morphoid.harmonic.readings import subspace_readings

    readings = subspace_readings(group, robot)
    words = [textwrap.fill(r.summary, 52, max_lines=3, break_on_hyphens=False, placeholder=" ...") for r in readings]
    panels = tuple(dataclasses.replace(panel, subtitle=subtitle)
                   for panel, subtitle in zip(picture.panels, words, strict=True))
    return dataclasses.replace(picture, panels=panels)


def register(app: typer.Typer) -> None:
    """Add ``show`` to the ``morphoid`` app."""
    app.command("show", cls=Command)(show)
