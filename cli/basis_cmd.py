"""``morphoid basis`` (isotypic subspaces of a representation) and ``morphoid export``.

Both read a spec YAML; errors are library errors, turned into exit code 2 by ``cli.app.main``.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from morphoid.errors import UsageError

EXPORT_FORMATS = ("morphosymm",)


def basis(
    spec: Annotated[Path, typer.Argument(help="A spec YAML written by `morphoid identify`.")],
    rep: Annotated[str, typer.Option("--rep", help="Representation to decompose, e.g. TqQ_js, Q_js, legs, legs*R3, TqQ_js+R3.")] = "TqQ_js",
    subgroup: Annotated[str | None, typer.Option("--subgroup", help="Comma-separated element names of a subgroup to use instead of the whole group, e.g. e,s_xz,s_yz,r180_z.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the subspaces as JSON instead of a table.")] = False,
) -> None:
    """Show the isotypic subspaces of a representation: irrep, multiplicity, dimension, mode."""
    from cli.app import console
    from morphoid.isotypic import validate_decomposition
    from morphoid.modes import describe_modes
    from morphoid.representations import restrict
    from morphoid.symmetry_group import SymmetryGroup

    group = SymmetryGroup.load(spec)
    if subgroup is not None:
        group = restrict(group, [n.strip() for n in subgroup.split(",") if n.strip()])
    representation = group.rep(rep)
    decomposition = representation.isotypic_decomposition()
    modes = describe_modes(group, representation, decomposition)
    residuals = validate_decomposition(group.finite_group, representation.matrices, decomposition)
    rows = [
        {"index": s.index, "irrep": s.irrep, "kind": s.kind, "irrep_dim": s.irrep_dim,
         "multiplicity": s.multiplicity, "dim": s.dim, "rows": [s.start, s.stop],
         "description": m.summary, "detail": m.detail}
        for s, m in zip(decomposition.subspaces, modes, strict=True)
    ]
    if as_json:
        document = {"spec": str(spec), "robot": group.robot.name, "group": group.label,
                    "order": group.order, "elements": group.names, "rep": representation.name,
                    "dim": representation.dim, "affine": representation.is_affine,
                    "subspaces": rows, "residuals": residuals}
        sys.stdout.write(json.dumps(document, indent=2) + "\n")
        return
    out = console()
    table = Table(title=f"{representation.name} ({representation.dim} dims) of {group.robot.name}: "
                        f"{len(rows)} isotypic subspaces under {group.label} (order {group.order})")
    for column in ("#", "irrep", "kind", "multiplicity", "dim", "description"):
        table.add_column(column, justify="right" if column in ("#", "multiplicity", "dim") else "left")
    for row in rows:
        table.add_row(str(row["index"]), row["irrep"], row["kind"], str(row["multiplicity"]),
                      str(row["dim"]), row["description"])
    out.print(table)
    if representation.is_affine:
        out.print("Q_js is affine (joint offsets): the subspaces are those of its linear part.")
    worst = max(residuals.values(), default=0.0)
    out.print(f"validated: T T^T = I, block diagonal, character projectors (max residual {worst:.1e})")


def export(
    spec: Annotated[Path, typer.Argument(help="A spec YAML written by `morphoid identify`.")],
    to: Annotated[str, typer.Option("--to", help="Target format: morphosymm (a MorphoSymm robot config).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="File to write [default: <name>.yaml beside the spec, the file name MorphoSymm loads by name].")] = None,
    subgroup: Annotated[str | None, typer.Option("--subgroup", "--elements", help="Comma-separated element names of the subgroup to export, e.g. e,s_xz [default: the largest one MorphoSymm can express].")] = None,
    name: Annotated[str | None, typer.Option("--name", help="MorphoSymm's robot name (robot_descriptions module <name>_description) [default: from a table of bundled robots, else the spec's].")] = None,
) -> None:
    """Export a spec to another project's format (MorphoSymm robot config)."""
    if to not in EXPORT_FORMATS:
        raise UsageError(f"--to {to}: unknown format; valid formats: {', '.join(EXPORT_FORMATS)}")
    if to == "morphosymm":
        _export_morphosymm(spec, output, subgroup, name)


def _export_morphosymm(spec: Path, output: Path | None, subgroup: str | None, name: str | None) -> None:
    from cli.app import console
    from morphoid.morphosymm import loading_instructions, morphosymm_config, write_morphosymm
    from morphoid.symmetry_group import SymmetryGroup

    if name is not None and not re.fullmatch(r"[A-Za-z0-9_+\-]+", name):
        raise UsageError(f"--name {name!r}: MorphoSymm loads <name>_description; use letters, "
                         "digits, '_', '-' or '+'")
    group = SymmetryGroup.load(spec)
    elements = [n.strip() for n in subgroup.split(",") if n.strip()] if subgroup is not None else None
    if output is None:  # the same plan write_morphosymm makes, to name the file before writing
        output = spec.with_name(f"{morphosymm_config(group, subgroup=elements, name=name).document['name']}.yaml")
    if output.resolve() == spec.resolve():
        raise UsageError(f"-o {output}: that is the spec itself; choose another file")
    config = write_morphosymm(group, output, subgroup=elements, name=name)
    out = console()
    plan = config.plan
    out.print(f"wrote {output} (MorphoSymm config, name {config.document['name']}, group_label "
              f"{plan.label}, order {plan.group.order})")
    for note in config.notes:
        out.print(f"note: {note}")
    for line in loading_instructions(output, config.document["name"]):
        out.print(line)


def register(app: typer.Typer) -> None:
    """Add ``basis`` and ``export`` to the ``morphoid`` app."""
    app.command("basis")(basis)
    app.command("export")(export)
