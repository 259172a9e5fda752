"""Symmetry data augmentation: each sample x of a dataset becomes its orbit {g.x : g in G}.

Paper, section "Data augmentation": a robot with symmetry group G turns every recorded sample
(x, y) into |G| physically valid samples (g.x, g.y), each field transformed by its own
representation, ``g.x = rho(g) x + b_g`` (see :mod:`morphoid.reps.representations`). A field is named
``NAME=REP`` with REP any representation of the group (``Q_js``, ``TqQ_js``, ``R3``, ``R3_pseudo``,
``legs*R3``, sums with ``+``, ...) or one of:

- ``quat``: base orientation as a quaternion ``(x, y, z, w)``, pinocchio's, Eigen's and scipy's
  order (``quat_wxyz`` for ``(w, x, y, z)``, MuJoCo's). The spec acts on the base pose by
  conjugation, ``R_B -> R_g R_B R_g^T``. That is conjugation by the *proper* rotation
  ``det(R_g) R_g`` (the signs cancel), so the quaternion keeps w and its vector part, the rotation
  axis, turns as a pseudo-vector: ``quat = R3_pseudo + trivial``. The map is linear and exact, keeps
  the quaternion's sign (no hemisphere flips) and gives a proper rotation even when det R_g = -1.
- ``rotmat``: the same orientation as a 3x3 matrix (or its 9 entries, row-major):
  ``vec(R R_B R^T) = (R (x) R) vec(R_B)``, i.e. ``R3*R3``.
- ``invariant``: copied unchanged, whatever its size (kinetic energy, terrain label).

Arrays have one row per sample, ``(N, d)``, ``(N,)`` (d = 1) or ``(N, T, d)`` (a history of T
frames, acted on frame by frame); a ``rotmat`` field may be ``(N, [T,] 3, 3)``. The output repeats
the dataset once per selected element, identity first: rows ``k N .. (k+1) N - 1`` hold
``g_k.x`` (so the original data is the first block), ``element`` is the index of g_k in
``group.elements`` and ``element_names`` all the group's names. Joint angles are not wrapped:
a round trip ``g^-1.(g.q)`` gives q back up to 2 pi. Float arrays keep their dtype; integer and
boolean arrays (contact flags) keep theirs under pure permutations and become float64 otherwise.
"""

from __future__ import annotations

import dataclasses
import warnings
import zipfile
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from morphoid.errors import (
    DataError,
    FieldError,
    GeometricWarning,
    GravityWarning,
    MorphoidError,
    UnknownRepresentation,
)
from morphoid.io.atomic import atomic_open
from morphoid.io.mujoco_state import QPOS_ORDERS, mujoco_quaternions
from morphoid.reps.fields import field_representation
from morphoid.reps.representations import Representation
from morphoid.symmetry.element_selection import (
    GRAVITY_KEEPING,
    geometric_elements,
    geometric_warning,
    gravity_turning,
    gravity_warning,
    select_elements,
)

if TYPE_CHECKING:
    from morphoid.io.rosbag import JointStates
    from morphoid.symmetry.group import SymmetryGroup

# Names that need no --field: the paper's proprioceptive measurements, in the base frame.
DEFAULT_FIELDS = {
    "q_js": "Q_js",  # joint positions [rad, m]
    "v_js": "TqQ_js",  # joint velocities [rad/s, m/s]
    "tau": "TqQ_js",  # joint torques [N m, N]
    "base_lin_vel": "R3",  # base linear velocity, base frame [m/s]
    "base_ang_vel": "R3_pseudo",  # base angular velocity, base frame [rad/s]
    "feet_pos": "legs*R3",  # per-foot positions in the base frame, legs in branch-instance order [m]
    "contact": "legs",  # per-leg contact states
}
INVARIANT = "invariant"
RESERVED = ("element", "element_names")
CHUNK_VALUES = 1 << 21  # values per block: 16 MB of float64, enough to amortize the Python loop
_FIELD_SYNTAX = "fields={'NAME': 'REP'} (e.g. {'imu_acc': 'R3', 'energy': 'invariant'})"


@dataclass(frozen=True, eq=False)
class FieldAction:
    """How one array is augmented: its representation, per-sample shape and output dtype.

    ``rep`` is None for an ``invariant`` field (copied). ``kernels[g]`` applies rho(g) to a
    ``(rows, dim)`` block.
    """

    name: str
    spec: str
    rep: Representation | None
    sample_shape: tuple[int, ...]
    dtype: np.dtype
    default: bool
    kernels: tuple[_Kernel, ...] = dataclasses.field(repr=False, default=())

    @property
    def dim(self) -> int:
        """d, the size of the vector each frame is: the representation's dimension."""
        return self.rep.dim if self.rep is not None else max(1, int(np.prod(self.sample_shape[-1:])))


@dataclass(frozen=True, eq=False)
class AugmentationPlan:
    """What augmenting a dataset does, validated before any data is touched.

    Every field's action, the elements to apply (indices into ``group.elements``, identity
    first) and the number of samples N.
    """

    fields: tuple[FieldAction, ...]
    elements: tuple[int, ...]
    element_names: tuple[str, ...]  # all of the group's elements, in the spec's order
    n_samples: int
    metadata: tuple[str, ...] = ()  # per-file arrays copied unchanged: scalars (dt), strings (joint_names)

    @property
    def n_out(self) -> int:
        """Samples in the augmented dataset: |elements| x N."""
        return len(self.elements) * self.n_samples

    def output_shape(self, action: FieldAction) -> tuple[int, ...]:
        """Shape of a field's augmented array."""
        return (self.n_out, *action.sample_shape)

    @property
    def output_bytes(self) -> int:
        """Size of the augmented arrays (without ``element``)."""
        return sum(int(np.prod(self.output_shape(a))) * a.dtype.itemsize for a in self.fields)


@dataclass(frozen=True, eq=False)
class _Kernel:
    """rho(g) on rows: a gather with signs when rho(g) is a signed permutation, else a matmul.

    The gather is exact and keeps a NaN in its own coordinate; a dense product (a 120 degree
    rotation) mixes the coordinates it rotates.
    """

    perm: np.ndarray | None
    sign: np.ndarray | None  # None: all +1
    matrix_t: np.ndarray | None  # rho(g)^T for the dense product
    offset: np.ndarray | None  # None: zero

    def __call__(self, x: np.ndarray, out: np.ndarray) -> None:
        if x.dtype != out.dtype:
            x = x.astype(out.dtype)
        if self.perm is not None:
            np.take(x, self.perm, axis=1, out=out, mode="clip")  # "raise" would buffer `out`
            if self.sign is not None:
                out *= self.sign
        else:
            np.matmul(x, self.matrix_t.astype(out.dtype, copy=False), out=out)
        if self.offset is not None:
            out += self.offset


# ----------------------------------------------------------------------------- field specs
def parse_fields(items: Iterable[str]) -> dict[str, str]:
    """``["q=Q_js", "energy=invariant"]`` -> ``{"q": "Q_js", "energy": "invariant"}``."""
    out: dict[str, str] = {}
    problems = []
    for item in items:
        name, sep, rep = str(item).partition("=")
        name, rep = name.strip(), rep.strip()
        if not sep or not name or not rep:
            problems.append(f"field {item!r}: expected NAME=REP, e.g. 'imu_acc=R3'")
        elif name in out and out[name] != rep:
            problems.append(f"field {name!r} mapped twice ({out[name]} and {rep}); keep one")
        else:
            out[name] = rep
    if problems:
        raise FieldError(problems)
    return out


# ----------------------------------------------------------------------------- planning
def plan_augmentation(
    arrays: Mapping[str, np.ndarray],
    group: SymmetryGroup,
    fields: Mapping[str, str] | Iterable[str] | None = None,
    elements: Iterable[str] | str | None = None,
    qpos_order: str = "pinocchio",
) -> AugmentationPlan:
    """Check every array against its representation and choose the elements, before any work.

    ``fields`` maps array names to representations (or is a list of ``NAME=REP`` strings); the
    names of :data:`DEFAULT_FIELDS` need no entry. ``elements`` is None or ``"gravity"`` for the
    elements that keep gravity (data recorded under gravity stays physical only under those),
    ``"all"`` for the whole group, or element names (the identity is always included, first; see
    :func:`~morphoid.symmetry.element_selection.select_elements`, which raises UnknownElement for a name the
    group lacks); a selection with elements that turn gravity warns (:class:`GravityWarning`). Every problem (unmapped
    array, unknown representation, dimension mismatch, different sample counts) is collected into
    one :class:`FieldError`. ``qpos_order="mujoco"``: every quaternion of the data is w x y z
    (:func:`mujoco_quaternions`).
    """
    if qpos_order not in QPOS_ORDERS:
        raise FieldError([f"qpos order {qpos_order!r}: expected one of {', '.join(QPOS_ORDERS)}"])
    explicit = dict(fields) if isinstance(fields, Mapping) else parse_fields(fields or ())
    chosen = select_elements(group, elements, default=GRAVITY_KEEPING)
    problems: list[str] = []
    if not arrays:
        problems.append("the data holds no arrays")
    for name in explicit:
        if name not in arrays:
            available = ", ".join(sorted(arrays)) or "none"
            problems.append(f"field {name}={explicit[name]}: no array {name!r} in the data (arrays: {available})")
    for name in RESERVED:
        if name in arrays:
            problems.append(f"array {name!r}: the name is reserved for the output's element index; rename it")
    metadata = tuple(n for n in arrays if n not in explicit and n not in DEFAULT_FIELDS and n not in RESERVED
                     and is_metadata(arrays[n]))
    unmapped = [n for n in arrays if n not in explicit and n not in DEFAULT_FIELDS and n not in RESERVED
                and n not in metadata]
    if unmapped:
        listing = ", ".join(f"{n} {tuple(np.shape(arrays[n]))}" for n in unmapped)
        problems.append(f"no representation for {listing}: map each with {_FIELD_SYNTAX}; guessing would "
                        f"corrupt data (default names: {', '.join(DEFAULT_FIELDS)})")
    lengths = {n: np.shape(a)[0] for n, a in arrays.items() if np.ndim(a) > 0 and n not in metadata}
    if len(set(lengths.values())) > 1:
        listing = ", ".join(f"{n} {v}" for n, v in lengths.items())
        problems.append(f"arrays have different numbers of samples ({listing}); every array needs one row per sample")
    actions = []
    for name, array in arrays.items():
        spec = explicit.get(name, DEFAULT_FIELDS.get(name))
        if spec is None or name in RESERVED:
            continue
        action = _field_action(group, name, spec, np.asarray(array), name not in explicit, chosen, problems,
                               qpos_order)
        if action is not None:
            actions.append(action)
    if problems:
        raise FieldError(problems)
    turning = gravity_turning(group, [group.names[g] for g in chosen])
    if turning:
        warnings.warn(gravity_warning(turning), GravityWarning, stacklevel=3)
    _warn_geometric(group, chosen, 4)
    n = next(iter(lengths.values()), 0)
    return AugmentationPlan(tuple(actions), tuple(chosen), tuple(group.names), int(n), metadata)


def _warn_geometric(group: SymmetryGroup, chosen, stacklevel: int) -> None:
    """GeometricWarning when the chosen elements include some the dynamics never verified."""
    geometric = geometric_elements(group, [group.names[g] for g in chosen])
    if geometric:
        warnings.warn(geometric_warning(geometric, "augmenting data by them"), GeometricWarning,
                      stacklevel=stacklevel)


def is_metadata(array) -> bool:
    """A per-file array rather than one row per sample: a scalar (``dt``) or strings (``joint_names``)."""
    array = np.asarray(array)
    return array.ndim == 0 or array.dtype.kind in "US"


JOINT_FIELDS = ("q_js", "v_js", "tau")  # the default fields with one column per joint


def joints_by_name(arrays: Mapping[str, np.ndarray], group: SymmetryGroup,
                   where: str = "the data") -> dict[str, np.ndarray]:
    """``arrays`` with q_js, v_js and tau in the spec's joint order when a ``joint_names`` array names theirs.

    The names are mapped by :func:`~morphoid.io.arrays.joint_columns` (a missing or unknown name
    is a DataError) and ``joint_names`` becomes the spec's order, the order of the output's
    columns. Without ``joint_names``, or with the spec's order, ``arrays`` are returned as given.
    """
    from morphoid.errors import DataError
    from morphoid.io.arrays import joint_columns

    if "joint_names" not in arrays:
        return dict(arrays)
    names = [str(x) for x in np.asarray(arrays["joint_names"]).ravel()]
    joints = [j[0] for j in group.robot.joints]
    if names == joints:
        return dict(arrays)
    index = joint_columns(names, joints, where)
    if any(int(j[2]) != 1 or int(j[3]) != 1 for j in group.robot.joints):
        raise DataError(f"{where}: joint_names is in another order than the spec's and the robot has continuous "
                        "or ball joints; write q_js, v_js and tau in the spec's joint order")
    out = dict(arrays)
    for name in JOINT_FIELDS:
        if name in out and np.ndim(out[name]) == 2 and np.shape(out[name])[1] == len(joints):
            out[name] = np.asarray(out[name])[:, index]
    out["joint_names"] = np.array(joints)
    return out


def _field_action(group, name, spec, array, default, chosen, problems,
                  qpos_order: str = "pinocchio") -> FieldAction | None:
    spec = str(spec).strip()
    where = f"field {name}={spec}" + (" (default)" if default else "")
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == bool):
        problems.append(f"{where}: array of {array.dtype}, not numbers")
        return None
    if array.ndim == 0:
        problems.append(f"{where}: a scalar, not one row per sample; remove it from the data")
        return None
    if array.shape[0] == 0:
        problems.append(f"{where}: no samples (shape {array.shape}); give at least one row")
        return None
    if array.ndim > (4 if spec == "rotmat" else 3):
        problems.append(f"{where}: shape {array.shape} has {array.ndim} axes; arrays are N x d or N x T x d "
                        "(N samples, T history steps)")
        return None
    sample_shape = tuple(array.shape[1:])
    if spec == INVARIANT:
        kernel = _Kernel(np.arange(int(np.prod(sample_shape[-1:]))), None, None, None)
        return FieldAction(name, spec, None, sample_shape, array.dtype, default, (kernel,) * group.order)
    try:
        rep = field_representation(group, spec)
    except UnknownRepresentation as e:
        problems.append(f"{where}: {e}")
        return None
    if qpos_order == "mujoco":
        rep = mujoco_quaternions(rep)
    d = _frame_size(spec, sample_shape)
    if d != rep.dim:
        per = "frame" if array.ndim > 2 else "sample"
        problems.append(f"{where}: {d} value{'s' * (d != 1)} per {per} (shape {array.shape}) but {rep.name} has "
                        f"dimension {rep.dim}{_hint(group, spec, d, rep.dim)}")
        return None
    kernels = tuple(_kernel(rep.matrices[g], rep.offsets[g]) for g in range(group.order))
    keeps_integers = all(kernels[g].perm is not None and kernels[g].sign is None and kernels[g].offset is None
                         for g in chosen)
    dtype = array.dtype if np.issubdtype(array.dtype, np.inexact) or keeps_integers else np.dtype(float)
    return FieldAction(name, spec, rep, sample_shape, np.dtype(dtype), default, kernels)


def _frame_size(spec: str, sample_shape: tuple[int, ...]) -> int:
    if spec == "rotmat" and sample_shape[-2:] == (3, 3):
        return 9
    return int(sample_shape[-1]) if sample_shape else 1


def _hint(group, spec: str, d: int, dim: int) -> str:
    if group.robot.base != "floating":
        return ""
    if spec == "Q_js" and d == dim + 7:
        return "; a full pinocchio configuration? map it with fields={'NAME': 'R3+quat+Q_js'}"
    if spec == "TqQ_js" and d == dim + 6:
        return "; a full pinocchio velocity? map it with fields={'NAME': 'R3+R3_pseudo+TqQ_js'}"
    return ""


def _kernel(matrix: np.ndarray, offset: np.ndarray) -> _Kernel:
    nonzero = matrix != 0
    offset_or_none = offset.copy() if np.any(offset) else None
    if (nonzero.sum(axis=1) == 1).all() and np.isin(matrix[nonzero], (-1.0, 1.0)).all():
        perm = np.argmax(nonzero, axis=1) if len(matrix) else np.zeros(0, dtype=int)
        sign = matrix[np.arange(len(matrix)), perm]
        return _Kernel(perm, None if (sign > 0).all() else sign, None, offset_or_none)
    return _Kernel(None, None, np.ascontiguousarray(matrix.T), offset_or_none)


# ----------------------------------------------------------------------------- applying
def augment(
    arrays: Mapping[str, np.ndarray],
    group: SymmetryGroup,
    fields: Mapping[str, str] | Iterable[str] | None = None,
    elements: Iterable[str] | str | None = None,
    chunk: int | None = None,
    qpos_order: str = "pinocchio",
) -> dict[str, np.ndarray]:
    """The augmented dataset in memory, ``{name: array, "element": ..., "element_names": ...}``.

    Every array once per element, ``element`` the index into ``group.elements`` of the element
    that made each sample and ``element_names`` the group's names. See the module docstring for the
    layout and :func:`plan_augmentation` for ``fields``, ``elements`` and ``qpos_order``; ``chunk``
    is the number of samples transformed per block (memory of the temporaries).
    """
    arrays = joints_by_name(arrays, group)
    plan = plan_augmentation(arrays, group, fields, elements, qpos_order)
    out = {}
    for action in plan.fields:
        result = np.empty(plan.output_shape(action), dtype=action.dtype)
        values = int(np.prod(action.sample_shape))
        flat = result.reshape(plan.n_out, values)
        start = 0
        for block in _blocks(plan, action, np.asarray(arrays[action.name]), chunk):
            flat[start:start + len(block)] = block.reshape(len(block), values)
            start += len(block)
        out[action.name] = result
    out.update({name: np.asarray(arrays[name]) for name in plan.metadata})
    out["element"] = element_index(plan)
    out["element_names"] = np.array(plan.element_names)
    return out


def element_index(plan: AugmentationPlan) -> np.ndarray:
    """``element[k N + n] = plan.elements[k]``: which element made each output sample."""
    return np.repeat(np.asarray(plan.elements, dtype=np.int64), plan.n_samples)


def _blocks(plan: AugmentationPlan, action: FieldAction, x: np.ndarray, chunk: int | None) -> Iterator[np.ndarray]:
    """The field's augmented rows, element by element, in blocks of ``chunk`` samples."""
    n, d = plan.n_samples, action.dim
    values = int(np.prod(action.sample_shape))  # per sample
    if values == 0:  # a robot without joints has an empty q_js
        for _ in plan.elements:
            yield np.empty((n, *action.sample_shape), dtype=action.dtype)
        return
    step = max(1, int(chunk) if chunk else CHUNK_VALUES // values)
    buffer = np.empty(min(step, max(n, 1)) * values, dtype=action.dtype)
    for g in plan.elements:
        kernel = action.kernels[g]
        for start in range(0, n, step):
            stop = min(start + step, n)
            rows = x[start:stop].reshape(-1, d)
            out = buffer[:rows.size].reshape(rows.shape)
            kernel(rows, out)
            yield out.reshape(stop - start, *action.sample_shape)


def orbit(x: np.ndarray, rep: Representation) -> np.ndarray:
    """``[g.x for g in G]``, shape ``(|G|, *x.shape)``.

    ``x`` is ``(d,)``, ``(N, d)`` or ``(N, T, d)``, acted on along the last axis (angles are not
    wrapped).
    """
    x = np.asarray(x, dtype=float)
    if x.shape[-1:] != (rep.dim,):
        raise FieldError([f"orbit under {rep.name}: the last axis of an array of shape {x.shape} must be "
                          f"{rep.dim} long"])
    return np.stack([x @ rep.matrices[g].T + rep.offsets[g] for g in range(len(rep.matrices))])


# ----------------------------------------------------------------------------- streaming NPZ
def write_augmented(
    path: str | Path,
    arrays: Mapping[str, np.ndarray],
    group: SymmetryGroup,
    fields: Mapping[str, str] | Iterable[str] | None = None,
    elements: Iterable[str] | str | None = None,
    chunk: int | None = None,
    qpos_order: str = "pinocchio",
    progress: Callable[[int, int], None] | None = None,
) -> AugmentationPlan:
    """Augment and write an ``.npz`` (what :func:`augment` returns), streaming block by block.

    ``np.savez`` needs every array in memory; here each array's ``.npy`` member is written into
    the (uncompressed) zip as it is computed, so memory stays at one block of ``chunk`` samples
    whatever |G| N. The file appears only when complete (temporary file, then rename).
    ``progress(done, total)``, if given, is called after each block with the output samples
    written so far (total: |G| N, the samples of the summary; the arrays are written one after
    the other, so a sample counts as the share of its arrays written).
    """
    path = Path(path)
    if path.suffix.lower() != ".npz":
        raise FieldError([f"{path}: the output is an .npz file; name it {path.with_suffix('.npz').name}"])
    arrays = joints_by_name(arrays, group, str(path))
    plan = plan_augmentation(arrays, group, fields, elements, qpos_order)
    total, done = plan.n_out, 0
    with atomic_open(path) as handle, zipfile.ZipFile(handle, "w", zipfile.ZIP_STORED, allowZip64=True) as zf:
        for action in plan.fields:
            blocks = _blocks(plan, action, np.asarray(arrays[action.name]), chunk)
            if progress is not None:
                blocks = _reporting(blocks, progress, done, total, len(plan.fields))
            _write_member(zf, action.name, plan.output_shape(action), action.dtype, blocks)
            done += plan.n_out
        index = np.asarray(plan.elements, dtype=np.int64)
        _write_member(zf, "element", (plan.n_out,), index.dtype,
                      (np.full(plan.n_samples, g, dtype=np.int64) for g in index))
        names = np.array(plan.element_names)
        _write_member(zf, "element_names", names.shape, names.dtype, iter([names]))
        for name in plan.metadata:
            value = np.asarray(arrays[name])
            _write_member(zf, name, value.shape, value.dtype, iter([value]))
    return plan


def _reporting(blocks: Iterator[np.ndarray], progress: Callable[[int, int], None], done: int,
               total: int, arrays: int) -> Iterator[np.ndarray]:
    """``blocks`` unchanged, calling ``progress(samples so far, total samples)`` after each one.

    ``done`` counts rows over every array written so far; ``arrays`` rows make one output sample.
    """
    for block in blocks:
        yield block
        done += len(block)
        progress(done // arrays, total)


def _write_member(zf: zipfile.ZipFile, name: str, shape, dtype, blocks: Iterator[np.ndarray]) -> None:
    """One ``NAME.npy`` in the zip, header first, then the C-order data block by block."""
    header = {"descr": np.lib.format.dtype_to_descr(np.dtype(dtype)), "fortran_order": False,
              "shape": tuple(int(s) for s in shape)}
    with zf.open(f"{name}.npy", "w", force_zip64=True) as member:
        try:
            np.lib.format.write_array_header_1_0(member, header)
        except ValueError:  # a header over 64 KiB (never for these shapes)
            np.lib.format.write_array_header_2_0(member, header)
        for block in blocks:
            member.write(np.ascontiguousarray(block, dtype=dtype).reshape(-1).view(np.uint8))


# ----------------------------------------------------------------------------- recordings
def augment_bag(
    source: str | Path,
    group: SymmetryGroup,
    output: str | Path,
    topic: str | None = None,
    elements: Iterable[str] | str | None = "gravity",
) -> tuple[AugmentationPlan, JointStates]:
    """A ROS bag's JointState topic under every selected element, written as a bag of the same kind.

    The joints are mapped by name (:func:`morphoid.io.rosbag.joint_space_arrays`); positions,
    velocities and efforts are the fields ``Q_js``, ``TqQ_js`` and ``TqQ_js``. The output holds
    the original topic and, for every other element g, ``<topic>/morphoid/<g>`` with the same
    stamps, joint names and name order (:func:`morphoid.io.rosbag.write_joint_states`). Only the
    joint states are written: other topics of the source would be unmirrored beside mirrored joints.
    """
    from morphoid.io.rosbag import joint_space_arrays, read_joint_states, write_joint_states

    states = read_joint_states(source, topic)
    arrays = joint_space_arrays(states, group.robot.joints)
    plan = plan_augmentation(arrays, group, None, elements)
    out = augment(arrays, group, None, elements)
    n = plan.n_samples
    copies = {plan.element_names[g]: {name: out[name][k * n:(k + 1) * n] for name in arrays}
              for k, g in enumerate(plan.elements)}
    write_joint_states(output, states, copies, group.robot.joints)
    return plan, states


def augment_dataset(
    source: str | Path,
    group: SymmetryGroup,
    output: str | Path,
    elements: Iterable[str] | str | None = "gravity",
    invariant: Iterable[str] = (),
    cameras: str | None = None,
):
    """A LeRobot dataset with one copy of every episode per selected element, as a new dataset.

    Numeric features are mapped to the spec's joints by name (:mod:`morphoid.io.lerobot`); the
    output keeps the source's layout and version, episodes appended (element k's copy of episode e
    is ``k E + e``), statistics recomputed. Returns ``(dataset, element indices)``.
    """
    from morphoid.io.lerobot import read_dataset, write_augmented_dataset

    dataset = read_dataset(source)
    chosen = select_elements(group, elements, default=GRAVITY_KEEPING)
    turning = gravity_turning(group, [group.names[g] for g in chosen])
    if turning:
        warnings.warn(gravity_warning(turning), GravityWarning, stacklevel=2)
    _warn_geometric(group, chosen, 3)
    write_augmented_dataset(dataset, output, group, chosen, invariant=invariant, cameras=cameras)
    return dataset, tuple(chosen)


def augment_one(source: Path, spec: str | Path, output: Path, fields: Mapping[str, str] | None = None,
                elements: Iterable[str] | str | None = "gravity", **options) -> tuple[str, str, int, int]:
    """Augment one recording into ``output``: ``(source, output, samples in, samples out)``.

    The unit of :func:`augment_recordings`: it loads the spec itself, so it pickles to a worker
    as a path. Array files give an ``.npz``, bags a bag, LeRobot datasets a dataset.
    """
    from morphoid.io.arrays import load_arrays
    from morphoid.io.lerobot import is_dataset
    from morphoid.io.rosbag import is_bag
    from morphoid.symmetry.group import SymmetryGroup

    group = SymmetryGroup.load(spec)
    source, output = Path(source), Path(output)
    if is_bag(source):
        plan, _ = augment_bag(source, group, output, options.get("topic"), elements)
        return str(source), str(output), plan.n_samples, plan.n_out
    if is_dataset(source):
        dataset, chosen = augment_dataset(source, group, output, elements, invariant=list(fields or {}),
                                          cameras=options.get("cameras"))
        return str(source), str(output), dataset.frames.num_rows, dataset.frames.num_rows * len(chosen)
    plan = write_augmented(output, load_arrays(source), group, fields, elements, chunk=options.get("chunk"),
                           qpos_order=options.get("qpos_order", "pinocchio"))
    return str(source), str(output), plan.n_samples, plan.n_out


def augmented_name(source: Path) -> str:
    """The output name of one recording in a batch: ``walk.npz`` -> ``walk.augmented.npz``."""
    from morphoid.io.lerobot import is_dataset
    from morphoid.io.rosbag import is_bag

    if is_dataset(source) or (is_bag(source) and source.is_dir()):
        return f"{source.name}_augmented"
    if is_bag(source):
        return f"{source.stem}.augmented.bag"
    return f"{source.stem}.augmented.npz"


def augment_recordings(sources: Iterable[Path], spec: str | Path, folder: str | Path,
                       fields: Mapping[str, str] | None = None, elements: Iterable[str] | str | None = "gravity",
                       engine: str = "serial", workers: int | None = None,
                       progress: Callable[[int, int], None] | None = None, **options) -> list[tuple]:
    """Augment every recording into ``folder``, file by file (bounded memory), on ``engine``.

    One output per input (:func:`augmented_name`), written atomically; the results, one tuple
    per file in the sources' order, are the same whichever engine ran them
    (:func:`morphoid.io.engines.map_files`).
    """
    import functools

    from morphoid.io.engines import map_files

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    sources = [Path(s) for s in sources]
    names = [augmented_name(s) for s in sources]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise FieldError([f"{folder}: several recordings would be written as {', '.join(twice)}; rename them"])
    work = functools.partial(_augment_pair, spec=str(spec), fields=dict(fields or {}), elements=elements,
                             options=options)
    pairs = [(s, folder / n) for s, n in zip(sources, names)]
    return map_files(work, pairs, engine, workers, progress)


def _augment_pair(pair, spec, fields, elements, options):
    """One recording of a batch; its refusal names it (the files before it stay written, each whole)."""
    try:
        return augment_one(pair[0], spec, pair[1], fields, elements, **options)
    except MorphoidError as e:  # always a DataError: one argument, so it crosses a Dask worker's pickling whole
        said = str(e)
        raise DataError(said if said.startswith(f"{pair[0]}: ") else f"{pair[0]}: {said}") from e
