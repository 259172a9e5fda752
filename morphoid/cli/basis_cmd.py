"""``morphoid basis SPEC``: the isotypic subspaces of a representation, with what each mode does."""

from __future__ import annotations

import json
import sys
from typing import Annotated

import typer
from rich.table import Table
from rich.text import Text

from morphoid.cli.console import console
from morphoid.cli.options import Command, SpecArgument, check_format, elements_option, format_option


def basis(
    spec: SpecArgument,
    rep: Annotated[str, typer.Option("--rep", metavar="REP", help="Representation to decompose, e.g. TqQ_js, Q_js, legs, legs*R3, TqQ_js+R3.")] = "TqQ_js",
    elements: elements_option("The elements of a subgroup to use instead of the whole group, comma-separated or repeated, e.g. e,s_xz,s_yz,r180_z, gravity (the elements keeping gravity) or all.  [default: all]") = [],  # noqa: B006
    fmt: format_option("text (a table) or json (the subspaces as JSON).") = "text",
) -> None:
    """Show the isotypic subspaces of a representation: irrep, multiplicity, dimension, mode."""
    from morphoid.algebra.isotypic import validate_decomposition
    from morphoid.reps.modes import describe_modes
    from morphoid.reps.representations import restrict
    from morphoid.symmetry.group import SymmetryGroup

    check_format(fmt)
    group = SymmetryGroup.load(spec)
    if elements:
        group = restrict(group, elements)
    representation = group.rep(rep)
    decomposition = representation.isotypic_decomposition()
    modes = describe_modes(group, representation, decomposition)
    residuals = validate_decomposition(group.finite_group, representation.matrices, decomposition)
    technical = tuple(m.summary for m in modes)
    readings, unread = _world_readings(group, representation, decomposition, technical)
    rows = []
    for k, (s, m) in enumerate(zip(decomposition.subspaces, modes, strict=True)):
        row = {"index": s.index, "irrep": s.irrep, "kind": s.kind, "irrep_dim": s.irrep_dim,
               "multiplicity": s.multiplicity, "dim": s.dim, "rows": [s.start, s.stop],
               "description": readings[k].summary if readings else m.summary,
               "symmetry_pattern": m.summary, "detail": m.detail}
        if readings:
            row["world_motion"] = dict(readings[k].axes)
            row["world_detail"] = readings[k].detail
        rows.append(row)
    if fmt == "json":
        document = {"spec": str(spec), "robot": group.robot.name, "group": group.label,
                    "order": group.order, "elements": group.names, "rep": representation.name,
                    "dim": representation.dim, "affine": representation.is_affine,
                    "subspaces": rows, "residuals": residuals,
                    "descriptions": "world motion of the branch ends" if readings else "symmetry pattern"}
        if unread:
            document["note"] = unread
        sys.stdout.write(json.dumps(document, indent=2) + "\n")
        return
    out = console()
    table = Table(title=f"{representation.name} ({representation.dim} dims) of {group.robot.name}: "
                        f"{len(rows)} isotypic subspaces under {group.label} (order {group.order})")
    described = "what the robot does (world) / symmetry pattern" if readings else "description"
    for column in ("#", "irrep", "kind", "multiplicity", "dim", described):
        table.add_column(column, justify="right" if column in ("#", "multiplicity", "dim") else "left")
    for row in rows:
        words = Text(row["description"])
        if row["symmetry_pattern"] != row["description"]:
            words.append(f"\n{row['symmetry_pattern']}", style="dim")
        table.add_row(str(row["index"]), row["irrep"], row["kind"], str(row["multiplicity"]),
                      str(row["dim"]), words)
    out.print(table)
    if readings:
        out.print("first line: how the branch ends (feet) move in the world, per axis at a symmetric posture "
                  "(as decompose names them); second: the symmetry pattern (leg b does the mirror image of leg "
                  "a's joint motion)")
    elif unread:
        out.print(f"note: {unread}")
    if representation.is_affine:
        out.print("Q_js is affine (joint offsets): the subspaces are those of its linear part.")
    worst = max(residuals.values(), default=0.0)
    out.print(f"validated: T T^T = I, block diagonal, character projectors (max residual {worst:.1e})")


def _world_readings(group, representation, decomposition, technical):
    """(readings or None, why not or None): the world reading of the joint-space representations.

    Only ``TqQ_js`` and ``Q_js`` (whose linear part it is) move the branch ends; the reading needs
    the spec's robot, so a description that cannot be loaded leaves the symmetry patterns, saying why.
    """
    from morphoid.errors import MorphoidError
    from morphoid.harmonic.readings import subspace_readings
    from morphoid.io.spec import matching_robot

    if representation.name not in ("TqQ_js", "Q_js") or representation.dim != len(group.robot.joints):
        return None, None
    try:
        robot = matching_robot(group, None)
        return subspace_readings(group, robot, decomposition, technical), None
    except MorphoidError as e:
        return None, f"the subspaces are named by their symmetry pattern: the world reading needs the robot ({e})"


def register(app: typer.Typer) -> None:
    """Add ``basis`` to the ``morphoid`` app."""
    app.command("basis", cls=Command)(basis)
