"""``morphoid augment DATA -s SPEC``: a dataset and its images under every symmetry, in one ``.npz``.

The output is streamed into a temporary file and renamed, so a failed run leaves no file behind; on
a terminal a progress bar follows the blocks written.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from morphoid.cli.console import console, progress_bar
from morphoid.cli.options import Command, elements_option, hidden_path, one_of, spec_option
from morphoid.errors import UsageError

PROGRESS_MIN_ROWS = 200_000  # augmented samples below which a bar would only flicker


def augment(
    data: Annotated[Path, typer.Argument(metavar="DATA", show_default=False, help="Dataset: .npz (numeric arrays, one row per sample) or .csv with a header (columns q_js_0, q_js_1, ... make the array q_js).")],
    spec: spec_option("Spec YAML written by `morphoid identify`.  [required]") = None,
    symmetry: hidden_path("--symmetry") = None,
    field: Annotated[list[str], typer.Option("--field", "-f", metavar="NAME=REP", show_default=False, help="The representation of array NAME, e.g. imu_acc=R3, base_quat=quat, energy=invariant (repeatable). Defaults: q_js=Q_js, v_js=TqQ_js, tau=TqQ_js, base_lin_vel=R3, base_ang_vel=R3_pseudo, feet_pos=legs*R3, contact=legs.")] = [],  # noqa: B006
    elements: elements_option("gravity (the elements that keep gravity), all, or element names, comma-separated or repeated (the identity is always kept, first).  [default: gravity]") = [],  # noqa: B006
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="The augmented .npz [default: <DATA>.augmented.npz].")] = None,
    chunk: Annotated[int | None, typer.Option("--chunk", metavar="N", min=1, help="Samples transformed and written per block (bounds memory).")] = None,
    qpos_order: Annotated[str, typer.Option("--qpos-order", metavar="ORDER", help="pinocchio, or mujoco for data recorded from MuJoCo: every quaternion (quat, ball joints in Q_js) is w x y z.")] = "pinocchio",
) -> None:
    """Augment a dataset with the robot's symmetries: every sample x becomes g.x for each g."""
    from rich.table import Table

    from morphoid.augmentation import QPOS_ORDERS, FieldError, parse_fields, write_augmented
    from morphoid.io.arrays import load_arrays
    from morphoid.io.atomic import check_output
    from morphoid.symmetry.group import SymmetryGroup
    from morphoid.symmetry.subgroup import GRAVITY, element_names

    spec = one_of(spec, symmetry, "--spec", "--symmetry")
    if qpos_order not in QPOS_ORDERS:
        raise UsageError(f"--qpos-order {qpos_order}: expected one of {', '.join(QPOS_ORDERS)}")
    if spec is None:
        raise UsageError("augment needs the spec: --spec SPEC.yaml (written by morphoid identify)")
    selection = elements or [GRAVITY]
    out_path = output if output is not None else data.with_name(f"{data.stem}.augmented.npz")
    check_output(out_path, "-o")
    group = SymmetryGroup.load(spec)
    fields = parse_fields(field)
    arrays = load_arrays(data)
    try:
        with progress_bar("augmenting", PROGRESS_MIN_ROWS) as progress:
            plan = write_augmented(out_path, arrays, group, fields, selection, chunk=chunk,
                                    qpos_order=qpos_order, progress=progress)
    except FieldError as e:  # name the dataset: the problems are about its arrays
        raise FieldError([f"{data}: {e.problems[0]}", *e.problems[1:]]) from e
    table = Table(title=f"{group.robot.name}: {plan.n_samples} samples x {len(plan.elements)} elements "
                        f"= {plan.n_out} samples")
    for column in ("array", "shape", "representation", "augmented"):
        table.add_column(column)
    for action in plan.fields:
        table.add_row(action.name, str((plan.n_samples, *action.sample_shape)),
                      action.spec + (" (default)" if action.default else ""), str(plan.output_shape(action)))
    out = console()
    out.print(table)
    names = [plan.element_names[g] for g in plan.elements]
    out.print(f"{group.title}; elements {', '.join(names)} (originals first; 'element' indexes "
              "'element_names')")
    turning = [e.name for e in group.elements
               if e.verification is not None and not e.verification.preserves_gravity]
    if element_names(selection) == [GRAVITY] and turning:
        out.print(f"left out {', '.join(turning)}: they turn gravity (R g != g), so samples recorded under "
                  "gravity would become samples under turned gravity; --elements all includes them")
    elif turning and set(turning) & set(names):
        out.print(f"[yellow]warning:[/] {', '.join(n for n in names if n in turning)} turn gravity: their "
                  "images of data recorded under gravity are samples under turned gravity")
    out.print(f"wrote {out_path} ({plan.output_bytes / 1e6:.1f} MB)")


def register(app: typer.Typer) -> None:
    """Add ``augment`` to the ``morphoid`` app."""
    app.command("augment", cls=Command)(augment)
