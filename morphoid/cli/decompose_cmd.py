"""``morphoid decompose``: Dynamics' Harmonic Analysis of a recorded trajectory.

Reads TRAJ, projects it on the isotypic subspaces of the spec's ``TqQ_js`` and prints each
subspace's share of the kinetic energy. Bad input is found before anything is written; outputs are
written atomically; on a terminal a progress bar follows long trajectories.
"""

from __future__ import annotations

import json
import sys
import warnings
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table
from rich.text import Text

from morphoid.cli.console import console, progress_bar
from morphoid.cli.options import (
    Command,
    FixedBase,
    PackageDirs,
    XacroArgs,
    check_format,
    check_range,
    elements_option,
    format_option,
    robot_options,
    spec_option,
)
from morphoid.cli.wording import cli_wording
from morphoid.errors import GeometricWarning, UsageError

PROGRESS_MIN_SAMPLES = 100_000  # a progress bar below this would only flicker


def decompose(
    traj: Annotated[Path, typer.Argument(metavar="TRAJ", show_default=False, help="Trajectory .npz (no pickles) or .csv with a header: q (T x nq or T x nq_js), v (T x nv or T x nv_js), optional tau, t or dt. Pinocchio joint order, radians. Or a ROS bag (.bag, a ROS 2 bag folder, .db3, .mcap; pip install \"morphoid[ros]\").")],
    spec: spec_option("Spec YAML written by `morphoid identify` [default: identify --robot first].") = None,
    robot: Annotated[str | None, typer.Option("--robot", metavar="ROBOT", help="URDF/xacro/MJCF file or bundled robot name [default: the spec's source].")] = None,
    xacro_arg: XacroArgs = [],  # noqa: B006
    package_dir: PackageDirs = [],  # noqa: B006
    fixed_base: FixedBase = False,
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="Write every array (projections, energies, powers) to this .npz.")] = None,
    plot: Annotated[Path | None, typer.Option("--plot", metavar="FILE", help="Draw each part's kinetic energy over time, one row each on a common time axis, the subspaces' shares (smoothed, negligible instants masked: --smooth, --mask) and the totals (.png or .svg).")] = None,
    trajectory_plot: Annotated[Path | None, typer.Option("--trajectory-plot", metavar="FILE", help="Draw each subspace's trajectory over time, T_k (q_js - q*) and T_k v_js, one row each (.png or .svg).")] = None,
    elements: elements_option("The elements of a subgroup to decompose under instead of the whole group, comma-separated or repeated, e.g. e,s_xz, gravity (the elements keeping gravity) or all.  [default: all]") = [],  # noqa: B006
    fmt: format_option("text (a table) or json (the summary as JSON).") = "text",
    q_key: Annotated[str | None, typer.Option("--q", metavar="NAME", help="Name of the configuration array in TRAJ [default: q].")] = None,
    v_key: Annotated[str | None, typer.Option("--v", metavar="NAME", help="Name of the velocity array in TRAJ [default: v].")] = None,
    tau_key: Annotated[str | None, typer.Option("--tau", metavar="NAME", help="Name of the torque array in TRAJ [default: tau].")] = None,
    t_key: Annotated[str | None, typer.Option("--t", metavar="NAME", help="Name of the time stamps [s] in TRAJ [default: t].")] = None,
    dt_key: Annotated[str | None, typer.Option("--dt", metavar="NAME", help="Name of the time step [s] in TRAJ [default: dt].")] = None,
    topic: Annotated[str | None, typer.Option("--topic", metavar="TOPIC", help="For a ROS bag TRAJ: its sensor_msgs/JointState topic [default: the only one]. Joints are mapped by name.")] = None,
    base_topic: Annotated[str | None, typer.Option("--base-topic", metavar="TOPIC", help="For a ROS bag TRAJ of a floating-base robot: its nav_msgs/Odometry topic, for the full state (interpolated at the joint states' stamps).")] = None,
    drop_nan: Annotated[bool, typer.Option("--drop-nan", help="Drop samples with NaN or inf instead of refusing the file.")] = False,
    qpos_order: Annotated[str, typer.Option("--qpos-order", metavar="ORDER", help="pinocchio, or mujoco for data recorded from MuJoCo (MJCF robots): base quaternion w x y z, free-joint qvel and qfrc linear part in the world frame; converted.")] = "pinocchio",
    joint_order: Annotated[str | None, typer.Option("--joint-order", metavar="NAMES", help="The joints of TRAJ's columns in order, comma-separated, mapped onto the robot's by name [default: TRAJ's joint_names array, else pinocchio order].")] = None,
    t0: Annotated[float | None, typer.Option("--t0", metavar="SECONDS", help="Start of the time window analysed (table, JSON, -o and plots): TRAJ's time stamps t, else dt times the sample index; a sample index without either [default: the first sample].")] = None,
    t1: Annotated[float | None, typer.Option("--t1", metavar="SECONDS", help="End of the time window, included [default: the last sample].")] = None,
    smooth: Annotated[float | None, typer.Option("--smooth", metavar="SECONDS", help="Window of the --plot share row's moving average, in seconds (samples without time stamps); 0 draws the per-sample share [default: 1/200 of the window's span].  [at least 0]")] = None,
    mask: Annotated[float | None, typer.Option("--mask", metavar="FRACTION", show_default=False, help="--plot's share row leaves out instants whose subspace energy sum_k KE_k is below FRACTION of the recording's mean (over the whole recording, whatever the window) [default: 0.01].  [at least 0]")] = None,
) -> None:
    """Project a trajectory on the isotypic subspaces and split its kinetic energy among them."""
    from morphoid.harmonic.decompose import harmonic_analysis, small_pages
    from morphoid.harmonic.inputs import decomposition_inputs
    from morphoid.harmonic.plot import check_plot_path, require_matplotlib, write_energy_plot, write_trajectory_plot
    from morphoid.harmonic.series import MASK_FRACTION
    from morphoid.harmonic.window import time_window
    from morphoid.io.artifacts import npz_path_for
    from morphoid.io.atomic import check_not_input, check_output
    from morphoid.io.trajectory import TrajectoryKeys, read_trajectory

    check_format(fmt)
    check_range(smooth, "--smooth", low=0)
    check_range(mask, "--mask", low=0)
    as_json = fmt == "json"
    if output is not None and output.suffix.lower() != ".npz":
        raise UsageError(f"-o {output}: the arrays are written as .npz; use -o OUT.npz")
    if output is not None:
        check_output(output, "-o")
    from morphoid.io.mujoco_state import QPOS_ORDERS, trajectory_from_mujoco

    if qpos_order not in QPOS_ORDERS:
        raise UsageError(f"--qpos-order {qpos_order}: expected one of {', '.join(QPOS_ORDERS)}")
    for path, option in ((plot, "--plot"), (trajectory_plot, "--trajectory-plot")):
        if path is not None:
            check_plot_path(path)
            check_output(path, option)
            require_matplotlib()
    if t0 is not None and t1 is not None and t1 < t0:
        raise UsageError(f"--t1 {t1:g} is before --t0 {t0:g}")
    inputs = {"trajectory": traj, "spec": spec, "spec's NPZ": spec and npz_path_for(spec), "description": robot}
    for path, option in ((output, "-o"), (plot, "--plot"), (trajectory_plot, "--trajectory-plot")):
        if path is not None:
            check_not_input(path, inputs, option)
    if spec is None and robot is None:
        raise UsageError("give the symmetry spec with --spec SPEC.yaml, or the robot with --robot ROBOT "
                         "to identify its symmetries first")
    prepared = decomposition_inputs(spec, robot, elements=elements or None, **robot_options(xacro_arg, package_dir,
                                                                                            fixed_base))
    group, loaded = prepared.group, prepared.robot
    named = {"q": q_key, "v": v_key, "tau": tau_key, "t": t_key, "dt": dt_key}
    keys = TrajectoryKeys(**{role: key for role, key in named.items() if key is not None})
    required = tuple(role for role, key in named.items() if key is not None and role != "q")
    names = None if joint_order is None else [n.strip() for n in joint_order.split(",") if n.strip()]
    if joint_order is not None and not names:
        raise UsageError(f"--joint-order {joint_order!r}: name the joints of the columns, comma-separated")
    with small_pages():  # a recording read once: huge pages would only stall its first touch
        trajectory = read_trajectory(traj, loaded, keys, required=required, drop_nan=drop_nan, joint_names=names,
                                     topic=topic, base_topic=base_topic)
    if qpos_order == "mujoco":
        trajectory = trajectory_from_mujoco(loaded, trajectory)
    with progress_bar("decomposing", PROGRESS_MIN_SAMPLES, unit="samples") as progress, warnings.catch_warnings():
        warnings.simplefilter("ignore", GeometricWarning)  # printed on stderr in the CLI's words
        analysis = harmonic_analysis(group, loaded, trajectory, basis=prepared.basis,
                                     descriptions=prepared.descriptions, progress=progress)
    from morphoid.cli.render import print_geometric_warning

    print_geometric_warning(Console(stderr=True, highlight=False), group, None, "splitting the energy by them")
    if prepared.notes:
        import dataclasses

        analysis = dataclasses.replace(analysis, notes=(*analysis.notes, *prepared.notes))
    analysis = time_window(analysis, t0, t1)
    written = []
    if output is not None:
        from morphoid.io.arrays import save_arrays

        save_arrays(output, analysis.arrays())
        written.append(str(output))
    if plot is not None:
        write_energy_plot(analysis, plot, smooth, MASK_FRACTION if mask is None else mask)
        written.append(str(plot))
    if trajectory_plot is not None:
        write_trajectory_plot(analysis, trajectory_plot)
        written.append(str(trajectory_plot))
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


def _render(out, analysis, summary: dict, traj: Path, written: list[str]) -> None:
    timed = analysis.t is not None or analysis.dt is not None
    energy_column = "energy over the window [J·s]" if timed else "kinetic energy summed over samples [J]"
    work_unit = "J" if timed else "W, summed"
    has_work = analysis.power is not None
    joint_shares = analysis.kinetic_energy_joints is not None
    table = Table(title=f"{analysis.robot}: kinetic energy of {traj.name} ({summary['samples']} samples) "
                        f"per isotypic subspace of TqQ_js under {analysis.group}")
    for column in ("#", "irrep", "dim", "what the robot does (world) / symmetry pattern", "share",
                   *(["joint share"] if joint_shares else []), "mean kinetic energy [J]", energy_column,
                   *([f"work [{work_unit}]"] if has_work else [])):
        table.add_column(column, justify="left" if column[0].isalpha() and "[" not in column else "right",
                         ratio=3 if column.startswith("what") else None)

    def row(index, irrep, dim, description, part, work=None, mean=None):
        share = "-" if part.get("kinetic_energy_share") is None else f"{100 * part['kinetic_energy_share']:.2f}%"
        joint = part.get("joint_space_share")
        table.add_row(index, irrep, dim, description, share,
                      *([("-" if joint is None else f"{100 * joint:.2f}%")] if joint_shares else []),
                      "-" if mean is None else f"{mean:.6g}", f"{part['kinetic_energy']:.6g}",
                      *([("-" if work is None else f"{work:.6g}")] if has_work else []))

    for s in summary["subspaces"]:
        words = Text(s["description"])
        if s["symmetry_pattern"] != s["description"]:
            words.append(f"\n{s['symmetry_pattern']}", style="dim")
        row(str(s["index"]), s["irrep"], str(s["dim"]), words, s, s["power"], s["kinetic_energy_mean"])
    if "floating_base" in summary:
        base = summary["floating_base"]
        row("", "", "6", "floating base (base twist, joints at rest)", base, base["power"],
            float(analysis.kinetic_energy_base.mean()))
    row("", "", "", "cross terms (couplings between the parts)", summary["cross_terms"],
        mean=float(analysis.kinetic_energy_cross.mean()))
    total = {"kinetic_energy": summary["total_kinetic_energy"], "kinetic_energy_share": 1.0}
    work = None if not has_work else sum(s["power"] for s in summary["subspaces"]) + (
        summary.get("floating_base", {}).get("power") or 0.0)
    row("", "", "", "total", total, work, summary["total_kinetic_energy_mean"])
    out.print(table)
    out.print(f"integrated by {analysis.integration}; share: of the total kinetic energy"
              + ("; joint share: of the joint-space kinetic energy 1/2 v_js^T M_js v_js (base at rest, "
                 f"{summary['joint_space']['kinetic_energy']:.6g}), the paper's quantity" if joint_shares else ""))
    out.print("first line: how the branch ends (feet) move in the world, per axis at a symmetric posture; "
              "second: the symmetry pattern (leg b does the mirror image of leg a's joint motion)")
    for note in summary["notes"]:
        out.print(f"note: {cli_wording(note)}")
    for path in written:
        out.print(f"wrote {path}")


def register(app: typer.Typer) -> None:
    """Add ``decompose`` to the ``morphoid`` app."""
    app.command("decompose", cls=Command)(decompose)
