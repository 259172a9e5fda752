"""``morphoid basis`` (isotypic subspaces of a representation) and ``morphoid export``.

Both read a spec YAML; errors are library errors, turned into exit code 2 by ``morphoid.cli.app.main``.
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

EXPORT_FORMATS = ("morphosymm", "isaaclab", "index-map")


def basis(
    spec: Annotated[Path, typer.Argument(help="A spec YAML written by `morphoid identify`.")],
    rep: Annotated[str, typer.Option("--rep", help="Representation to decompose, e.g. TqQ_js, Q_js, legs, legs*R3, TqQ_js+R3.")] = "TqQ_js",
    subgroup: Annotated[str | None, typer.Option("--subgroup", help="Comma-separated element names of a subgroup to use instead of the whole group, e.g. e,s_xz,s_yz,r180_z.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the subspaces as JSON instead of a table.")] = False,
) -> None:
    """Show the isotypic subspaces of a representation: irrep, multiplicity, dimension, mode."""
    from morphoid.algebra.isotypic import validate_decomposition
    from morphoid.cli.app import console
    from morphoid.reps.modes import describe_modes
    from morphoid.reps.representations import restrict
    from morphoid.symmetry.group import SymmetryGroup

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
    to: Annotated[str, typer.Option("--to", help="Target format: morphosymm (a MorphoSymm robot config), isaaclab (an rsl_rl compute_symmetric_states module), index-map (JSON of the same maps).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="File to write [default: morphosymm: <name>.yaml, the file name MorphoSymm loads by name; isaaclab/index-map: <robot>_symmetry.py or .json; beside the spec].")] = None,
    layout: Annotated[Path | None, typer.Option("--layout", help="isaaclab/index-map: YAML with joint_order, default_joint_pos and the observation terms.")] = None,
    elements: Annotated[str | None, typer.Option("--elements", "--subgroup", "-e", help="The elements to export: comma-separated names of a subgroup (e.g. e,s_xz), gravity (the elements keeping gravity) or all [default: isaaclab/index-map: gravity; morphosymm: the largest subgroup MorphoSymm can express].")] = None,
    name: Annotated[str | None, typer.Option("--name", help="morphosymm: MorphoSymm's robot name (robot_descriptions module <name>_description) [default: from a table of bundled robots, else the spec's].")] = None,
) -> None:
    """Export a spec to another project's format (MorphoSymm config, Isaac Lab symmetry module)."""
    if to not in EXPORT_FORMATS:
        raise UsageError(f"--to {to}: unknown format; valid formats: {', '.join(EXPORT_FORMATS)}")
    if to in ("isaaclab", "index-map"):
        from morphoid.cli.rl_export_cmd import export_rl

        return export_rl(spec, to, layout, output, elements)
    if layout is not None:
        raise UsageError("--layout is for --to isaaclab or index-map, not morphosymm")
    _export_morphosymm(spec, output, elements, name)


def _export_morphosymm(spec: Path, output: Path | None, subgroup: str | None, name: str | None) -> None:
    from morphoid.cli.app import console
    from morphoid.io.morphosymm import loading_instructions, morphosymm_config, write_morphosymm
    from morphoid.symmetry.group import SymmetryGroup

    if name is not None and not re.fullmatch(r"[A-Za-z0-9_+\-]+", name):
        raise UsageError(f"--name {name!r}: MorphoSymm loads <name>_description; use letters, "
                         "digits, '_', '-' or '+'")
    import numpy as np

    group = SymmetryGroup.load(spec)
    elements = None
    if subgroup == "gravity":
        elements = [e.name for e in group.elements if np.allclose(e.R[:, 2], [0.0, 0.0, 1.0], atol=1e-9)]
    elif subgroup is not None and subgroup != "all":
        elements = [n.strip() for n in subgroup.split(",") if n.strip()]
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
