"""``morphoid augment``: a dataset and its images under every symmetry, in one ``.npz``.

Library errors become one line and exit code 2 (``morphoid.cli.errors.handle_errors``); the output is
streamed into a temporary file and renamed, so a failed run leaves no file behind.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from morphoid.cli.errors import handle_errors


@handle_errors
def augment(
    data: Annotated[Path, typer.Argument(help="Dataset: .npz (numeric arrays, one row per sample) or .csv with a header (columns q_js_0, q_js_1, ... make the array q_js).")],
    symmetry: Annotated[Path, typer.Option("--symmetry", "-s", help="Spec YAML written by `morphoid identify`.")],
    field: Annotated[list[str], typer.Option("--field", "-f", help="NAME=REP: the representation of array NAME, e.g. imu_acc=R3, base_quat=quat, energy=invariant (repeatable). Defaults: q_js=Q_js, v_js=TqQ_js, tau=TqQ_js, base_lin_vel=R3, base_ang_vel=R3_pseudo, feet_pos=legs*R3, contact=legs.")] = [],  # noqa: B006
    elements: Annotated[str, typer.Option("--elements", "-e", help="gravity (the elements that keep gravity), all, or comma-separated element names (the identity is always kept, first).")] = "gravity",
    output: Annotated[Path | None, typer.Option("-o", "--output", help="The augmented .npz [default: <DATA>.augmented.npz].")] = None,
    chunk: Annotated[int | None, typer.Option("--chunk", min=1, help="Samples transformed and written per block (bounds memory).")] = None,
    qpos_order: Annotated[str, typer.Option("--qpos-order", help="pinocchio, or mujoco for data recorded from MuJoCo: every quaternion (quat, ball joints in Q_js) is w x y z.")] = "pinocchio",
) -> None:
    """Augment a dataset with the robot's symmetries: every sample x becomes g.x for each g."""
    from rich.table import Table

    from morphoid.augment import QPOS_ORDERS, FieldError, parse_fields, write_augmented
    from morphoid.cli.app import console
    from morphoid.errors import UsageError
    from morphoid.io.arrays import load_arrays
    from morphoid.io.atomic import check_output
    from morphoid.symmetry.group import SymmetryGroup

    if qpos_order not in QPOS_ORDERS:
        raise UsageError(f"--qpos-order {qpos_order}: expected one of {', '.join(QPOS_ORDERS)}")
    out_path = output if output is not None else data.with_name(f"{data.stem}.augmented.npz")
    check_output(out_path, "-o")
    group = SymmetryGroup.load(symmetry)
    fields = parse_fields(field)
    arrays = load_arrays(data)
    try:
        plan = write_augmented(out_path, arrays, group, fields, elements, chunk=chunk, qpos_order=qpos_order)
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
    if elements.strip() == "gravity" and turning:
        out.print(f"left out {', '.join(turning)}: they turn gravity (R g != g), so samples recorded under "
                  "gravity would become samples under turned gravity; --elements all includes them")
    elif turning and set(turning) & set(names):
        out.print(f"[yellow]warning:[/] {', '.join(n for n in names if n in turning)} turn gravity: their "
                  "images of data recorded under gravity are samples under turned gravity")
    out.print(f"wrote {out_path} ({plan.output_bytes / 1e6:.1f} MB)")


def register(app: typer.Typer) -> None:
    """Add ``augment`` to the ``morphoid`` app."""
    app.command("augment")(augment)
