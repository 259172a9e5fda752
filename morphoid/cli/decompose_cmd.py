"""``morphoid decompose``: Dynamics' Harmonic Analysis of a recorded trajectory.

Reads TRAJ, projects it on the isotypic subspaces of the spec's ``TqQ_js`` and prints each
subspace's share of the kinetic energy. Bad input is found before anything is written; outputs are
written atomically; on a terminal a progress bar follows long trajectories.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from morphoid.cli.console import console, progress_bar
from morphoid.cli.options import (
    Command,
    FixedBase,
    PackageDirs,
    XacroArgs,
    check_fixed_base,
    hidden_path,
    one_of,
    robot_options,
    spec_option,
)
from morphoid.errors import UsageError

PROGRESS_MIN_SAMPLES = 100_000  # a progress bar below this would only flicker


def decompose(
    traj: Annotated[Path, typer.Argument(metavar="TRAJ", show_default=False, help="Trajectory .npz (no pickles) or .csv with a header: q (T x nq or T x nq_js), v (T x nv or T x nv_js), optional tau, t or dt. Pinocchio joint order, radians.")],
    spec: spec_option("Spec YAML written by `morphoid identify` [default: identify --robot first].") = None,
    symmetry: hidden_path("--symmetry") = None,
    robot: Annotated[str | None, typer.Option("--robot", metavar="ROBOT", help="URDF/xacro/MJCF file or bundled robot name [default: the spec's source].")] = None,
    xacro_arg: XacroArgs = [],  # noqa: B006
    package_dir: PackageDirs = [],  # noqa: B006
    fixed_base: FixedBase = False,
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="Write every array (projections, energies, powers) to this .npz.")] = None,
    plot: Annotated[Path | None, typer.Option("--plot", metavar="FILE", help="Draw the energy share per subspace over time and the totals (.png or .svg).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the summary as JSON instead of a table.")] = False,
    q_key: Annotated[str | None, typer.Option("--q-key", metavar="NAME", help="Name of the configuration array [default: q].")] = None,
    v_key: Annotated[str | None, typer.Option("--v-key", metavar="NAME", help="Name of the velocity array [default: v].")] = None,
    tau_key: Annotated[str | None, typer.Option("--tau-key", metavar="NAME", help="Name of the torque array [default: tau].")] = None,
    t_key: Annotated[str | None, typer.Option("--t-key", metavar="NAME", help="Name of the time stamps [s] [default: t].")] = None,
    dt_key: Annotated[str | None, typer.Option("--dt-key", metavar="NAME", help="Name of the time step [s] [default: dt].")] = None,
    drop_nan: Annotated[bool, typer.Option("--drop-nan", help="Drop samples with NaN or inf instead of refusing the file.")] = False,
    qpos_order: Annotated[str, typer.Option("--qpos-order", metavar="ORDER", help="pinocchio, or mujoco for data recorded from MuJoCo (MJCF robots): base quaternion w x y z, free-joint qvel and qfrc linear part in the world frame; converted.")] = "pinocchio",
) -> None:
    """Project a trajectory on the isotypic subspaces and split its kinetic energy among them."""
    from morphoid.harmonic.decompose import harmonic_analysis
    from morphoid.harmonic.plot import check_plot_path, require_matplotlib, write_energy_plot
    from morphoid.io.atomic import check_output
    from morphoid.io.trajectory import TrajectoryKeys, read_trajectory

    if output is not None and output.suffix.lower() != ".npz":
        raise UsageError(f"-o {output}: the arrays are written as .npz; use -o OUT.npz")
    if output is not None:
        check_output(output, "-o")
    from morphoid.io.mujoco_state import QPOS_ORDERS, trajectory_from_mujoco

    if qpos_order not in QPOS_ORDERS:
        raise UsageError(f"--qpos-order {qpos_order}: expected one of {', '.join(QPOS_ORDERS)}")
    if plot is not None:
        check_plot_path(plot)
        check_output(plot, "--plot")
        require_matplotlib()
    spec = one_of(spec, symmetry, "--spec", "--symmetry")
    group, loaded, basis, descriptions = _group_and_robot(spec, robot, robot_options(xacro_arg, package_dir, fixed_base))
    named = {"q": q_key, "v": v_key, "tau": tau_key, "t": t_key, "dt": dt_key}
    keys = TrajectoryKeys(**{role: key for role, key in named.items() if key is not None})
    required = tuple(role for role, key in named.items() if key is not None and role != "q")
    trajectory = read_trajectory(traj, loaded, keys, required=required, drop_nan=drop_nan)
    if qpos_order == "mujoco":
        trajectory = trajectory_from_mujoco(loaded, trajectory)
    with progress_bar("decomposing", PROGRESS_MIN_SAMPLES) as progress:
        analysis = harmonic_analysis(group, loaded, trajectory, basis=basis, descriptions=descriptions,
                                     progress=progress)
    written = []
    if output is not None:
        from morphoid.io.arrays import save_arrays

        save_arrays(output, analysis.arrays())
        written.append(str(output))
    if plot is not None:
        write_energy_plot(analysis, plot)
        written.append(str(plot))
    summary = analysis.summary()
    if as_json:
        summary["trajectory"] = str(traj)
        summary["spec"] = str(spec) if spec is not None else None
        sys.stdout.write(json.dumps(summary, indent=2) + "\n")
        return
    _render(console(), analysis, summary, traj, written)
    turning = [e.name for e in group.elements
               if e.verification is not None and not e.verification.preserves_gravity]
    if turning:
        console().print(f"note: the decomposition uses every element of {group.title}, "
                        f"{', '.join(turning)} included: kinetic energy does not see gravity")


def _group_and_robot(spec: Path | None, robot: str | None, options: dict):
    """(group, robot, basis, descriptions): from the spec (and its NPZ), or identify ``robot``.

    ``options`` are the robot options (:func:`~morphoid.cli.options.robot_options`); beside a spec
    the base is the spec's.
    """
    from morphoid.harmonic.decompose import saved_basis
    from morphoid.io.artifacts import ARTIFACT_KEY, load_artifacts
    from morphoid.io.spec import matching_robot
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.group import SymmetryGroup

    if spec is None:
        if robot is None:
            raise UsageError("give the symmetry spec with --spec SPEC.yaml, or the robot with --robot ROBOT "
                             "to identify its symmetries first")
        from morphoid.symmetry.identify import find_symmetries

        loaded = load_robot(robot, **options)
        group, _ = find_symmetries(loaded)
        return group, loaded, None, None
    group = SymmetryGroup.load(spec)
    check_fixed_base(group, options["fixed_base"] is True)
    loaded = matching_robot(group, robot, xacro_args=options["xacro_args"], package_dirs=options["package_dirs"])
    if ARTIFACT_KEY not in group.artifacts:
        return group, loaded, None, None
    basis, descriptions = saved_basis(load_artifacts(spec))
    return group, loaded, basis, descriptions


def _render(out, analysis, summary: dict, traj: Path, written: list[str]) -> None:
    timed = analysis.t is not None or analysis.dt is not None
    energy_unit, work_unit = ("J s", "J") if timed else ("J, summed", "W, summed")
    has_work = analysis.power is not None
    table = Table(title=f"{analysis.robot}: kinetic energy of {traj.name} ({summary['samples']} samples) "
                        f"per isotypic subspace of TqQ_js under {analysis.group}")
    for column in ("#", "irrep", "dim", "description", "share", f"kinetic energy [{energy_unit}]",
                   *([f"work [{work_unit}]"] if has_work else [])):
        table.add_column(column, justify="left" if column in ("irrep", "description") else "right")

    def row(index, irrep, dim, description, part, work=None):
        share = "-" if part.get("kinetic_energy_share") is None else f"{100 * part['kinetic_energy_share']:.2f}%"
        table.add_row(index, irrep, dim, description, share, f"{part['kinetic_energy']:.6g}",
                      *([("-" if work is None else f"{work:.6g}")] if has_work else []))

    for s in summary["subspaces"]:
        row(str(s["index"]), s["irrep"], str(s["dim"]), s["description"], s, s["power"])
    if "floating_base" in summary:
        base = summary["floating_base"]
        row("", "", "6", "floating base (base twist, joints at rest)", base, base["power"])
    row("", "", "", "cross terms (couplings between the parts)", summary["cross_terms"])
    total = {"kinetic_energy": summary["total_kinetic_energy"], "kinetic_energy_share": 1.0}
    work = None if not has_work else sum(s["power"] for s in summary["subspaces"]) + (
        summary.get("floating_base", {}).get("power") or 0.0)
    row("", "", "", "total", total, work)
    out.print(table)
    out.print(f"integrated by {analysis.integration}; shares of the total kinetic energy")
    for note in summary["notes"]:
        out.print(f"note: {note}")
    for path in written:
        out.print(f"wrote {path}")


def register(app: typer.Typer) -> None:
    """Add ``decompose`` to the ``morphoid`` app."""
    app.command("decompose", cls=Command)(decompose)
