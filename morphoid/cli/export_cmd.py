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
from morphoid.cli.options import Command, SpecArgument, elements_option, safe_stem
from morphoid.cli.render import print_gravity_notes
from morphoid.cli.wording import cli_wording
from morphoid.errors import UsageError

EXPORT_FORMATS = ("morphosymm", "isaaclab", "index-map")
RL_SUFFIX = {"isaaclab": ".py", "index-map": ".json"}


def export(
    spec: SpecArgument,
    to: Annotated[str, typer.Option("--to", metavar="FORMAT", show_default=False, help="Target format: morphosymm (a MorphoSymm robot config), isaaclab (an rsl_rl compute_symmetric_states module), index-map (JSON of the same maps).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="File to write [default: morphosymm: <name>.yaml, the file name MorphoSymm loads by name; isaaclab/index-map: <robot>_symmetry.py or .json; beside the spec].")] = None,
    layout: Annotated[Path | None, typer.Option("--layout", metavar="FILE", help="isaaclab/index-map: YAML with joint_order, default_joint_pos and the observation terms.")] = None,
    block_order: Annotated[str, typer.Option("--block-order", metavar="ORDER", help="isaaclab/index-map: spec (the spec's element order) or isaaclab (original, left-right s_xz, front-back s_yz, diagonal r180_z, as Isaac Lab's hand-written functions stack them; others after).")] = "spec",
    elements: elements_option("The elements to export: gravity (the elements keeping gravity), all, or the names of a subgroup, comma-separated or repeated (e.g. e,s_xz); morphosymm takes the largest subgroup of gravity or all that MorphoSymm can express.  [default: gravity]") = [],  # noqa: B006
    name: Annotated[str | None, typer.Option("--name", metavar="NAME", help="morphosymm: MorphoSymm's robot name (robot_descriptions module <name>_description) [default: from a table of bundled robots, else the spec's].")] = None,
) -> None:
    """Export a spec to another project's format (MorphoSymm config, Isaac Lab symmetry module)."""
    from morphoid.io.atomic import check_output

    if to not in EXPORT_FORMATS:
        raise UsageError(f"--to {to}: unknown format; valid formats: {', '.join(EXPORT_FORMATS)}")
    if output is not None:
        check_output(output, "-o")  # the writers name a refused path by itself, not by its option
    selection = list(elements) or None
    if to in RL_SUFFIX:
        _export_rl(spec, to, layout, output, selection, block_order)
        return
    if layout is not None:
        raise UsageError("--layout is for --to isaaclab or index-map, not morphosymm")
    if block_order != "spec":
        raise UsageError("--block-order is for --to isaaclab or index-map, not morphosymm")
    _export_morphosymm(spec, output, selection, name)


def _export_rl(spec: Path, to: str, layout: Path | None, output: Path | None, selection: list[str] | None,
               block_order: str = "spec") -> None:
    """Build the maps of ``layout`` under the chosen elements of ``spec`` and write them."""
    from morphoid.io.artifacts import npz_path_for
    from morphoid.io.atomic import check_not_input
    from morphoid.rl.export import BLOCK_ORDERS, build_maps, in_block_order
    from morphoid.rl.isaaclab import write_rl_export
    from morphoid.rl.layout import load_layout
    from morphoid.symmetry.element_selection import GRAVITY_KEEPING, element_names
    from morphoid.symmetry.group import SymmetryGroup

    if layout is None:
        raise UsageError(f"--to {to} needs --layout LAYOUT.yaml (joint order and observation terms; "
                         "see the README, section RL training)")
    suffix = RL_SUFFIX[to]
    if output is not None and output.suffix.lower() != suffix:
        raise UsageError(f"-o {output}: --to {to} writes a {suffix} file; name it {output.with_suffix(suffix).name}")
    if block_order not in BLOCK_ORDERS:
        raise UsageError(f"--block-order {block_order}: expected one of {', '.join(BLOCK_ORDERS)}")
    group = SymmetryGroup.load(spec)
    out_path = output if output is not None else spec.with_name(f"{safe_stem(group.robot.name)}_symmetry{suffix}")
    check_not_input(out_path, {"spec": spec, "spec's NPZ": npz_path_for(spec), "layout": layout},
                    "-o" if output is not None else None)
    maps = in_block_order(build_maps(group, load_layout(layout), spec, selection), block_order)
    write_rl_export(maps, out_path, to)
    dims = ", ".join(f"{name} {m.dim}" for name, m in maps.observations.items())
    if maps.actions is not None:
        dims += f", actions {maps.actions.dim}"
    out = console()
    out.print(f"wrote {out_path} ({to}): elements {', '.join(maps.elements)}; {dims}")
    print_gravity_notes(out, group, maps.elements, defaulted=element_names(selection) in ([], [GRAVITY_KEEPING]))


def _export_morphosymm(spec: Path, output: Path | None, selection: list[str] | None, name: str | None) -> None:
    """Write the MorphoSymm config of the named subgroup, or of the largest one MorphoSymm expresses.

    The largest is taken among the gravity-keeping elements (no selection, ``gravity``) or the whole
    group (``all``).
    """
    from morphoid.io.artifacts import npz_path_for
    from morphoid.io.atomic import check_not_input
    from morphoid.io.morphosymm import loading_instructions, morphosymm_config, write_morphosymm
    from morphoid.reps.representations import restrict
    from morphoid.symmetry.element_selection import ALL, GRAVITY_KEEPING, element_names, selected_names
    from morphoid.symmetry.group import SymmetryGroup

    if name is not None and not re.fullmatch(r"[A-Za-z0-9_+\-]+", name):
        raise UsageError(f"--name {name!r}: MorphoSymm loads <name>_description; use letters, "
                         "digits, '_', '-' or '+'")
    group = SymmetryGroup.load(spec)
    chosen = element_names(selection)
    defaulted = chosen in ([], [GRAVITY_KEEPING])
    subgroup = None if defaulted or chosen == [ALL] else selected_names(group, selection)
    if defaulted:
        group = restrict(group, selected_names(group, GRAVITY_KEEPING))
    if output is None:  # the same plan write_morphosymm makes, to name the file before writing
        plan_name = morphosymm_config(group, subgroup=subgroup, name=name).document["name"]
        output = spec.with_name(f"{safe_stem(plan_name)}.yaml")
    check_not_input(output, {"spec": spec, "spec's NPZ": npz_path_for(spec)}, "-o")
    config = write_morphosymm(group, output, subgroup=subgroup, name=name)
    out = console()
    plan = config.plan
    out.print(f"wrote {output} (MorphoSymm config, name {config.document['name']}, group_label "
              f"{plan.label}, order {plan.group.order})")
    for note in config.notes:
        out.print(f"note: {cli_wording(note)}")
    print_gravity_notes(out, SymmetryGroup.load(spec), plan.group.names, defaulted)
    for line in loading_instructions(output, config.document["name"]):
        out.print(line)


def register(app: typer.Typer) -> None:
    """Add ``export`` to the ``morphoid`` app."""
    app.command("export", cls=Command)(export)
