"""``morphoid augment DATA -s SPEC``: a dataset and its images under every symmetry, in one ``.npz``.

The output is streamed into a temporary file and renamed, so a failed run leaves no file behind; on
a terminal a progress bar follows the blocks written.
"""

from __future__ import annotations

import contextlib
import warnings
from pathlib import Path
from typing import Annotated

import typer

from morphoid.cli.console import console, progress_bar
from morphoid.cli.options import Command, check_range, elements_option, spec_option
from morphoid.errors import GeometricWarning, GravityWarning, UsageError

PROGRESS_MIN_ROWS = 200_000  # augmented samples below which a bar would only flicker


def augment(
    data: Annotated[Path, typer.Argument(metavar="DATA", show_default=False, help="Dataset: .npz (numeric arrays, one row per sample) or .csv with a header (columns q_js_0, q_js_1, ... make the array q_js); or a ROS bag (.bag, a ROS 2 bag folder), written back as a bag of the same kind.")],
    spec: spec_option("Spec YAML written by `morphoid identify`.  [required]") = None,
    field: Annotated[list[str], typer.Option("--field", "-f", metavar="NAME=REP", show_default=False, help="The representation of array NAME, e.g. imu_acc=R3, base_quat=quat, energy=invariant (repeatable). Defaults: q_js=Q_js, v_js=TqQ_js, tau=TqQ_js, base_lin_vel=R3, base_ang_vel=R3_pseudo, feet_pos=legs*R3, contact=legs.")] = [],  # noqa: B006
    elements: elements_option("gravity (the elements that keep gravity), all, or element names, comma-separated or repeated (the identity is always kept, first).  [default: gravity]") = [],  # noqa: B006
    output: Annotated[Path | None, typer.Option("-o", "--output", metavar="FILE", help="The augmented .npz [default: <DATA>.augmented.npz].")] = None,
    chunk: Annotated[int | None, typer.Option("--chunk", metavar="N", help="Samples transformed and written per block (bounds memory).  [at least 1]")] = None,
    qpos_order: Annotated[str, typer.Option("--qpos-order", metavar="ORDER", help="pinocchio, or mujoco for data recorded from MuJoCo: every quaternion (quat, ball joints in Q_js) is w x y z.")] = "pinocchio",
    cameras: Annotated[str | None, typer.Option("--cameras", metavar="drop", help="For a LeRobot dataset with camera features: drop them (a joint map cannot mirror pictures).")] = None,
    engine: Annotated[str, typer.Option("--engine", metavar="ENGINE", help="For a folder or glob of recordings: serial (one file at a time) or dask (its bag, on an active distributed client or local processes; pip install \"morphoid[dask]\").")] = "serial",
    workers: Annotated[int | None, typer.Option("--workers", metavar="N", help="Local processes for --engine dask without a cluster.  [at least 1]")] = None,
    topic: Annotated[str | None, typer.Option("--topic", metavar="TOPIC", help="For a ROS bag DATA: its sensor_msgs/JointState topic [default: the only one]. Joints are mapped by name.")] = None,
) -> None:
    """Augment a dataset with the robot's symmetries: every sample x becomes g.x for each g."""
    from rich.table import Table

    from morphoid.augmentation import QPOS_ORDERS, FieldError, parse_fields, write_augmented
    from morphoid.cli.render import print_gravity_notes
    from morphoid.io.arrays import load_arrays
    from morphoid.io.artifacts import npz_path_for
    from morphoid.io.atomic import check_not_input, check_output
    from morphoid.symmetry.element_selection import GRAVITY_KEEPING, element_names
    from morphoid.symmetry.group import SymmetryGroup

    check_range(chunk, "--chunk", low=1)
    check_range(workers, "--workers", low=1)
    if qpos_order not in QPOS_ORDERS:
        raise UsageError(f"--qpos-order {qpos_order}: expected one of {', '.join(QPOS_ORDERS)}")
    if spec is None:
        raise UsageError("augment needs the spec: --spec SPEC.yaml (written by morphoid identify)")
    selection = elements or [GRAVITY_KEEPING]
    from morphoid.io.lerobot import is_dataset
    from morphoid.io.rosbag import is_bag

    if not data.exists() and not _is_batch(data):
        raise UsageError(f"{data}: no such file or folder; name a recording (.npz, .csv, a ROS bag or a LeRobot "
                         "dataset), a folder of them or a quoted glob")
    if _is_batch(data):
        return _augment_batch(data, spec, selection, output, field, engine, workers, chunk=chunk,
                              qpos_order=qpos_order, topic=topic, cameras=cameras)
    if engine != "serial" or workers is not None:
        raise UsageError("--engine and --workers are for a folder or glob of recordings")
    if is_bag(data):
        return _augment_bag(data, spec, selection, output, topic, field)
    if is_dataset(data):
        return _augment_dataset(data, spec, selection, output, field, cameras)
    if cameras is not None:
        raise UsageError(f"--cameras {cameras}: is for LeRobot datasets; {data} is read as arrays")
    if topic is not None:
        raise UsageError(f"--topic {topic}: is for ROS bags; {data} is read as arrays")
    out_path = output if output is not None else data.with_name(f"{data.stem}.augmented.npz")
    check_output(out_path, "-o")
    check_not_input(out_path, {"dataset": data, "spec": spec, "spec's NPZ": npz_path_for(spec)}, "-o")
    group = SymmetryGroup.load(spec)
    fields = parse_fields(field)
    arrays = load_arrays(data)
    try:
        with progress_bar("augmenting", PROGRESS_MIN_ROWS) as progress, _printed_below(GravityWarning):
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
    print_gravity_notes(out, group, names, defaulted=element_names(selection) == [GRAVITY_KEEPING])
    if plan.metadata:
        out.print(f"copied unchanged: {', '.join(plan.metadata)} (per-file values)")
    out.print(f"wrote {out_path} ({plan.output_bytes / 1e6:.1f} MB)")


def _augment_bag(data: Path, spec: Path, selection, output: Path | None, topic: str | None, field) -> None:
    """A bag in, a bag of the same kind out (see :func:`morphoid.augmentation.augment_bag`)."""
    from morphoid.augmentation import augment_bag
    from morphoid.cli.render import print_gravity_notes
    from morphoid.io.atomic import check_output
    from morphoid.symmetry.element_selection import GRAVITY_KEEPING, element_names
    from morphoid.symmetry.group import SymmetryGroup

    if field:
        raise UsageError("--field: a bag's JointState fields are Q_js, TqQ_js and TqQ_js by definition; drop --field")
    folder = data.is_dir() or data.suffix.lower() in (".db3", ".mcap")
    if output is None:
        output = data.with_name(f"{data.stem}_augmented" if folder else f"{data.stem}.augmented.bag")
    if folder:
        if output.exists():
            raise UsageError(f"-o {output}: exists; a ROS 2 bag is a new folder, name one that does not exist")
    else:
        check_output(output, "-o")
    if output.resolve() == data.resolve():
        raise UsageError(f"-o {output}: is the input bag; name another output")
    group = SymmetryGroup.load(spec)
    with _printed_below(GravityWarning):
        plan, states = augment_bag(data, group, output, topic, selection)
    names = [plan.element_names[g] for g in plan.elements]
    out = console()
    out.print(f"{group.robot.name}: {states.samples} JointState messages of {states.topic} x {len(names)} elements "
              f"({', '.join(names)}), joints mapped by name")
    print_gravity_notes(out, group, names, defaulted=element_names(selection) == [GRAVITY_KEEPING])
    out.print(f"wrote {output}: {states.topic} and {', '.join(f'{states.topic}/morphoid/{n}' for n in names[1:])}")


def _augment_dataset(data: Path, spec: Path, selection, output: Path | None, field, cameras: str | None) -> None:
    """A LeRobot dataset in, a new dataset of the same layout out (:func:`morphoid.augmentation.augment_dataset`)."""
    from morphoid.augmentation import augment_dataset, parse_fields
    from morphoid.cli.render import print_gravity_notes
    from morphoid.symmetry.element_selection import GRAVITY_KEEPING, element_names
    from morphoid.symmetry.group import SymmetryGroup

    if cameras not in (None, "drop"):
        raise UsageError(f"--cameras {cameras}: expected drop")
    fields = parse_fields(field)
    other = [f"{name}={rep}" for name, rep in fields.items() if rep != "invariant"]
    if other:
        raise UsageError(f"--field {', '.join(other)}: a LeRobot dataset's features are mapped by joint name; "
                         "--field takes only NAME=invariant there")
    output = output if output is not None else data.with_name(f"{data.name}_augmented")
    if output.resolve() == data.resolve():
        raise UsageError(f"-o {output}: is the input dataset; name another output")
    group = SymmetryGroup.load(spec)
    with _printed_below(GravityWarning):
        dataset, chosen = augment_dataset(data, group, output, selection, invariant=list(fields), cameras=cameras)
    names = [group.names[g] for g in chosen]
    out = console()
    out.print(f"{group.robot.name}: {len(dataset.episodes)} episodes ({dataset.frames.num_rows} frames, LeRobot "
              f"{dataset.version}) x {len(names)} elements ({', '.join(names)}), features mapped by joint name")
    print_gravity_notes(out, group, names, defaulted=element_names(selection) == [GRAVITY_KEEPING])
    out.print(f"wrote {output}: {len(dataset.episodes) * len(names)} episodes, statistics recomputed")


@contextlib.contextmanager
def _printed_below(*kinds: type[Warning]):
    """Silence the library's GeometricWarning (and ``kinds``): the command prints them in its own words."""
    with warnings.catch_warnings():
        for kind in (GeometricWarning, *kinds):
            warnings.simplefilter("ignore", kind)
        yield


def _is_batch(data: Path) -> bool:
    """A glob pattern, or a folder that is neither a ROS 2 bag nor a LeRobot dataset."""
    import glob

    from morphoid.io.lerobot import is_dataset
    from morphoid.io.rosbag import is_bag

    if not data.exists():
        return glob.has_magic(str(data))
    return data.is_dir() and not is_bag(data) and not is_dataset(data)


def _augment_batch(data: Path, spec: Path, selection, output: Path | None, field, engine: str,
                   workers: int | None, **options) -> None:
    """Every recording of a folder or glob into one output folder, file by file."""
    from morphoid.augmentation import augment_recordings, parse_fields
    from morphoid.cli.render import print_geometric_warning
    from morphoid.io.engines import ENGINES, recordings
    from morphoid.symmetry.element_selection import GRAVITY_KEEPING, select_elements
    from morphoid.symmetry.group import SymmetryGroup

    if engine not in ENGINES:
        raise UsageError(f"--engine {engine}: expected one of {', '.join(ENGINES)}")
    sources = recordings(data)
    if output is None and not data.exists():
        raise UsageError(f"{data}: a pattern needs the output folder: -o FOLDER")
    folder = output if output is not None else data.with_name(f"{data.name}_augmented")
    if folder.exists() and not folder.is_dir():
        raise UsageError(f"-o {folder}: is a file; a batch is written into a folder")
    if any(folder.resolve() == s.resolve() for s in sources):
        raise UsageError(f"-o {folder}: is one of the inputs; name another folder")
    with progress_bar("augmenting files", 2) as progress, _printed_below():  # once for every file
        results = augment_recordings(sources, spec, folder, parse_fields(field), selection, engine, workers,
                                     progress=progress if engine == "serial" else None, **options)
    out = console()
    group = SymmetryGroup.load(spec)
    print_geometric_warning(out, group, [group.names[g] for g in select_elements(group, selection, default=GRAVITY_KEEPING)],
                            "augmenting data by them")
    for source, written, n_in, n_out in results:
        out.print(f"{source}: {n_in} samples -> {written} ({n_out})")
    out.print(f"wrote {len(results)} recordings into {folder} ({sum(r[3] for r in results)} samples)")


def register(app: typer.Typer) -> None:
    """Add ``augment`` to the ``morphoid`` app."""
    app.command("augment", cls=Command)(augment)
