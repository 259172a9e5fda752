"""``morphoid export SPEC --to isaaclab|index-map --layout LAYOUT.yaml``: RL symmetry maps.

Called from the ``export`` command (``cli/basis_cmd.py``) for these two formats; library errors
become one line and exit code 2 there. The output appears only when complete (atomic write).
"""

from __future__ import annotations

from pathlib import Path

from morphoid.cli.errors import handle_errors
from morphoid.errors import UsageError

RL_FORMATS = ("isaaclab", "index-map")
SUFFIX = {"isaaclab": ".py", "index-map": ".json"}


@handle_errors
def export_rl(spec: Path, to: str, layout: Path | None, output: Path | None, elements: str | None) -> None:
    """Build the maps of ``layout`` under the chosen elements of ``spec`` and write them."""
    from morphoid.cli.app import console
    from morphoid.rl.export import build_maps
    from morphoid.rl.isaaclab import write_rl_export
    from morphoid.rl.layout import load_layout
    from morphoid.symmetry.group import SymmetryGroup

    if layout is None:
        raise UsageError(f"--to {to} needs --layout LAYOUT.yaml (joint order and observation terms; "
                         "see the README, section RL training)")
    if output is not None and output.suffix.lower() != SUFFIX[to]:
        raise UsageError(f"-o {output}: --to {to} writes a {SUFFIX[to]} file; name it "
                         f"{output.with_suffix(SUFFIX[to]).name}")
    group = SymmetryGroup.load(spec)
    maps = build_maps(group, load_layout(layout), spec, elements)
    default_name = f"{group.robot.name}_symmetry{SUFFIX[to]}"
    out_path = output if output is not None else spec.with_name(default_name)
    write_rl_export(maps, out_path, to)
    dims = ", ".join(f"{name} {m.dim}" for name, m in maps.observations.items())
    if maps.actions is not None:
        dims += f", actions {maps.actions.dim}"
    console().print(f"wrote {out_path} ({to}): elements {', '.join(maps.elements)}; {dims}")
