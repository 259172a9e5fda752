"""``morphoid export SPEC --to FORMAT``: a spec in another project's format.

``morphosymm`` writes a MorphoSymm robot config; ``isaaclab`` (an rsl_rl ``compute_symmetric_states``
module) and ``index-map`` (JSON of the same maps) need ``--layout`` (joint order and observation
terms). Every output appears only when complete (atomic write).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated

import typer

from morphoid.cli.console import console
from morphoid.cli.options import Command, SpecArgument, elements_option, hidden_list
from morphoid.cli.wording import cli_wording
from morphoid.errors import UsageError

EXPORT_FORMATS = ("morphosymm", "isaaclab", "index-map")
RL_SUFFIX = {"isaaclab": ".py", "index-map": ".json"}


def export(
    spec: SpecArgument,
    to: Annotated[str, typer.Option("--to", metavar="FORMAT", show_default=False, help="Target format: morphosymm (a MorphoSymm robot config), isaaclab (an rsl_rl compute_symmetric_states module), index-map (JSON of the same maps).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="File to write [default: morphosymm: <name>.yaml, the file name MorphoSymm loads by name; isaaclab/index-map: <robot>_symmetry.py or .json; beside the spec].")] = None,
    layout: Annotated[Path | None, typer.Option("--layout", metavar="FILE", help="isaaclab/index-map: YAML with joint_order, default_joint_pos and the observation terms.")] = None,
    elements: elements_option("The elements to export: names of a subgroup, comma-separated or repeated (e.g. e,s_xz), gravity (the elements keeping gravity) or all [default: isaaclab/index-map: gravity; morphosymm: the largest subgroup MorphoSymm can express].") = [],  # noqa: B006
    subgroup: hidden_list("--subgroup") = [],  # noqa: B006
    name: Annotated[str | None, typer.Option("--name", metavar="NAME", help="morphosymm: MorphoSymm's robot name (robot_descriptions module <name>_description) [default: from a table of bundled robots, else the spec's].")] = None,
) -> None:
    """Export a spec to another project's format (MorphoSymm config, Isaac Lab symmetry module)."""
    from morphoid.io.atomic import check_output

    if to not in EXPORT_FORMATS:
        raise UsageError(f"--to {to}: unknown format; valid formats: {', '.join(EXPORT_FORMATS)}")
    if output is not None:
        check_output(output, "-o")  # the writers name a refused path by itself, not by its option
    selection = [*elements, *subgroup] or None
    if to in RL_SUFFIX:
        _export_rl(spec, to, layout, output, selection)
        return
    if layout is not None:
        raise UsageError("--layout is for --to isaaclab or index-map, not morphosymm")
    _export_morphosymm(spec, output, selection, name)


def _export_rl(spec: Path, to: str, layout: Path | None, output: Path | None, selection: list[str] | None) -> None:
    """Build the maps of ``layout`` under the chosen elements of ``spec`` and write them."""
    from morphoid.rl.export import build_maps
    from morphoid.rl.isaaclab import write_rl_export
    from morphoid.rl.layout import load_layout
    from morphoid.symmetry.group import SymmetryGroup

    if layout is None:
        raise UsageError(f"--to {to} needs --layout LAYOUT.yaml (joint order and observation terms; "
                         "see the README, section RL training)")
    suffix = RL_SUFFIX[to]
    if output is not None and output.suffix.lower() != suffix:
        raise UsageError(f"-o {output}: --to {to} writes a {suffix} file; name it {output.with_suffix(suffix).name}")
    group = SymmetryGroup.load(spec)
    maps = build_maps(group, load_layout(layout), spec, selection)
    out_path = output if output is not None else spec.with_name(f"{group.robot.name}_symmetry{suffix}")
    write_rl_export(maps, out_path, to)
    dims = ", ".join(f"{name} {m.dim}" for name, m in maps.observations.items())
    if maps.actions is not None:
        dims += f", actions {maps.actions.dim}"
    console().print(f"wrote {out_path} ({to}): elements {', '.join(maps.elements)}; {dims}")


def _export_morphosymm(spec: Path, output: Path | None, selection: list[str] | None, name: str | None) -> None:
    """Write the MorphoSymm config: of the selection, or (no selection, ``all``) the largest subgroup it expresses."""
    from morphoid.io.morphosymm import loading_instructions, morphosymm_config, write_morphosymm
    from morphoid.symmetry.group import SymmetryGroup
    from morphoid.symmetry.subgroup import ALL, element_names, selected_names

    if name is not None and not re.fullmatch(r"[A-Za-z0-9_+\-]+", name):
        raise UsageError(f"--name {name!r}: MorphoSymm loads <name>_description; use letters, "
                         "digits, '_', '-' or '+'")
    group = SymmetryGroup.load(spec)
    subgroup = None if element_names(selection) in ([], [ALL]) else selected_names(group, selection)
    if output is None:  # the same plan write_morphosymm makes, to name the file before writing
        output = spec.with_name(f"{morphosymm_config(group, subgroup=subgroup, name=name).document['name']}.yaml")
    if output.resolve() == spec.resolve():
        raise UsageError(f"-o {output}: that is the spec itself; choose another file")
    config = write_morphosymm(group, output, subgroup=subgroup, name=name)
    out = console()
    plan = config.plan
    out.print(f"wrote {output} (MorphoSymm config, name {config.document['name']}, group_label "
              f"{plan.label}, order {plan.group.order})")
    for note in config.notes:
        out.print(f"note: {cli_wording(note)}")
    for line in loading_instructions(output, config.document["name"]):
        out.print(line)


def register(app: typer.Typer) -> None:
    """Add ``export`` to the ``morphoid`` app."""
    app.command("export", cls=Command)(export)
