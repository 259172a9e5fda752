"""``SPEC.npz``: the representations and isotypic bases of a spec, beside ``SPEC.yaml``.

The YAML references the NPZ by file name and sha256 under ``artifacts.representations``; the NPZ
is written first and the YAML second, each atomically (temporary file, then rename), so a
reader never sees a YAML pointing at a half-written NPZ, and a stale or edited NPZ fails the
hash check. The zip is written with fixed timestamps, so equal arrays give equal bytes.

Arrays (``|G|`` elements in the order of ``group.elements``, n joints, nq position coordinates):

- ``element_names``, ``generators``, ``cayley`` (|G| x |G|), ``R`` (|G| x 3 x 3)
- ``rep_Q_js`` (|G| x nq x nq, the linear part), ``offset_Q_js`` (|G| x nq; equal to
  ``(I - rep_Q_js[g]) q*`` to the digit where a common fixed point q* exists, see
  :func:`fixed_point_consistent_offsets`), ``periodic_Q_js`` (nq, angles modulo 2 pi),
  ``coordinates_Q_js``
- ``rep_TqQ_js`` (|G| x n x n, n joint velocities: 3 per ball joint), ``coordinates_TqQ_js``
  (joint names; ``<joint>.wx|wy|wz`` for a ball joint)
- for X in Q_js, TqQ_js: ``T_X`` (orthogonal, rows grouped by subspace, ``x_iso = T_X @ x``),
  ``dims_X``, ``irreps_X``, ``kinds_X``, ``multiplicities_X``, ``descriptions_X``
- ``rep_R3``, ``rep_R3_pseudo``, and when the robot has branches ``rep_legs``, ``legs``
- ``irrep_names``, ``irrep_dims``, ``irrep_kinds``, ``characters`` (irreps x |G|), and
  ``irrep_<name>`` (|G| x d x d) for each irrep
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import zipfile
from pathlib import Path

import numpy as np

from morphoid.errors import ArtifactError, ExportError
from morphoid.io.arrays import npz_bytes
from morphoid.io.atomic import atomic_write
from morphoid.io.spec import artifact_bytes, spec_text
from morphoid.reps.fixed_point import fixed_point_offsets, joint_fixed_point
from morphoid.reps.modes import describe_modes
from morphoid.reps.representations import main_branch
from morphoid.symmetry.group import SymmetryGroup

__all__ = ["ARTIFACT_KEY", "ArtifactError", "artifact_arrays", "load_artifacts", "npz_path_for",
           "write_artifacts"]

ARTIFACT_KEY = "representations"  # name of the NPZ's entry under ``artifacts`` in the YAML
FORMAT_VERSION = 1


def artifact_arrays(group: SymmetryGroup) -> dict[str, np.ndarray]:
    """Every array of ``SPEC.npz`` (see the module docstring), computed from the group."""
    arrays: dict[str, np.ndarray] = {
        "format_version": np.array(FORMAT_VERSION),
        "element_names": _strings(group.names),
        "generators": _strings(group.generators),
        "cayley": np.asarray(group.cayley, dtype=np.int64),
        "R": np.array([e.R for e in group.elements], dtype=float),
    }
    for name in ("Q_js", "TqQ_js"):
        rep = group.rep(name)
        basis = rep.isotypic_decomposition()
        arrays[f"rep_{name}"] = rep.matrices
        arrays[f"coordinates_{name}"] = _strings(rep.coordinates)
        arrays[f"T_{name}"] = np.asarray(basis.T)
        arrays[f"dims_{name}"] = np.asarray(basis.dims, dtype=np.int64)
        arrays[f"irreps_{name}"] = _strings(s.irrep for s in basis.subspaces)
        arrays[f"kinds_{name}"] = _strings(s.kind for s in basis.subspaces)
        arrays[f"multiplicities_{name}"] = np.array(
            [s.multiplicity for s in basis.subspaces], dtype=np.int64
        )
        arrays[f"descriptions_{name}"] = _strings(
            m.summary for m in describe_modes(group, rep, basis)
        )
        if name == "Q_js":
            arrays["offset_Q_js"] = fixed_point_consistent_offsets(group, rep.offsets)
            arrays["periodic_Q_js"] = rep.periodic
    arrays["rep_R3"] = group.rep("R3").matrices
    arrays["rep_R3_pseudo"] = group.rep("R3_pseudo").matrices
    legs = main_branch(group)
    if legs is not None:
        arrays["rep_legs"] = group.rep("legs").matrices
        arrays["legs"] = _strings(legs.instance_names)
    irreps = group.irreps
    arrays["irrep_names"] = _strings(i.name for i in irreps)
    arrays["irrep_dims"] = np.array([i.dim for i in irreps], dtype=np.int64)
    arrays["irrep_kinds"] = _strings(i.kind for i in irreps)
    arrays["characters"] = np.array([i.character for i in irreps], dtype=float)
    for irrep in irreps:
        arrays[f"irrep_{irrep.name}"] = np.asarray(irrep.matrices, dtype=float)
    return arrays


def fixed_point_consistent_offsets(group: SymmetryGroup, offsets: np.ndarray) -> np.ndarray:
    """``offset_Q_js``: the spec's offsets, each revolute angle's written as ``(I - A_g) q*``.

    ``q*`` is the common fixed point of the joint-space action (MorphoSymm's ``q_zero``, the
    centre of ``morphoid decompose``): the offsets then agree with it to the digit, not only
    modulo 2 pi (Solo's hind hip flexions read -pi, their front ones pi). Without such a point
    (a joint turned by a quarter turn) the spec's offsets are kept.
    """
    try:
        exact = fixed_point_offsets(group, joint_fixed_point(group))
    except ExportError:
        return offsets
    out = np.array(offsets, dtype=float, copy=True)
    start = 0
    for i, (_, kind, nq, _) in enumerate(group.robot.joints):
        if kind != "continuous":
            out[:, start] = exact[:, i]
        start += int(nq)
    return out


def npz_path_for(yaml_path: str | Path) -> Path:
    """``SPEC.npz`` beside ``SPEC.yaml`` (``solo12.symmetry.yaml`` -> ``solo12.symmetry.npz``)."""
    return Path(yaml_path).with_suffix(".npz")


def write_artifacts(group: SymmetryGroup, yaml_path: str | Path) -> SymmetryGroup:
    """Write ``SPEC.npz``, then ``SPEC.yaml`` referencing it; return the group as saved."""
    yaml_path = Path(yaml_path)
    npz_path = npz_path_for(yaml_path)
    data = npz_bytes(artifact_arrays(group))
    entry = {"file": npz_path.name, "sha256": hashlib.sha256(data).hexdigest()}
    group = dataclasses.replace(group, artifacts={**group.artifacts, ARTIFACT_KEY: entry})
    # Validate the YAML before touching either file: a refused spec must not leave an old YAML
    # pointing at a new NPZ whose sha256 it does not record.
    text = spec_text(group, yaml_path)
    atomic_write(npz_path, data)
    atomic_write(yaml_path, text)
    return group


def load_artifacts(yaml_path: str | Path) -> dict[str, np.ndarray]:
    """The arrays of the NPZ a spec references, after checking its sha256 (no pickles).

    Raises ArtifactError when the entry or the file is missing, the hash differs, the file is
    not an NPZ of plain arrays, or its arrays do not fit the spec (element names, shapes,
    finite numbers).
    """
    yaml_path = Path(yaml_path)
    group = SymmetryGroup.load(yaml_path)
    regenerate = f"regenerate both with morphoid identify {group.robot.name} -o {yaml_path}"
    entry = group.artifacts.get(ARTIFACT_KEY)
    if entry is None:
        raise ArtifactError(f"{yaml_path}: no artifacts.{ARTIFACT_KEY} entry; {regenerate}")
    npz_path, data = artifact_bytes(yaml_path, entry, regenerate)
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as archive:
            arrays = {name: archive[name] for name in archive.files}
    except (ValueError, OSError, EOFError, zipfile.BadZipFile) as e:
        raise ArtifactError(f"{npz_path}: not an NPZ of plain arrays ({e}); {regenerate}") from e
    _check_arrays(arrays, group, f"{npz_path}", regenerate)
    return arrays


def _check_arrays(arrays: dict[str, np.ndarray], group: SymmetryGroup, where: str, fix: str) -> None:
    """The NPZ's arrays belong to this spec: its elements, its joints, finite numbers."""
    order, n = group.order, len(group.robot.velocity_coordinates)
    expected = {"element_names": (order,), "R": (order, 3, 3), "rep_TqQ_js": (order, n, n),
                "T_TqQ_js": (n, n), "cayley": (order, order)}
    for name, shape in expected.items():
        if name not in arrays:
            raise ArtifactError(f"{where}: has no array {name!r}; {fix}")
        if arrays[name].shape != shape:
            raise ArtifactError(f"{where}: {name!r} has shape {arrays[name].shape}, expected {shape} "
                                f"for {group.robot.name}'s spec; {fix}")
    if [str(x) for x in arrays["element_names"]] != list(group.names):
        raise ArtifactError(f"{where}: element_names differ from the spec's elements; {fix}")
    for name, array in arrays.items():
        if array.dtype.kind == "f" and not np.all(np.isfinite(array)):
            raise ArtifactError(f"{where}: {name!r} holds NaN or inf; {fix}")
    dims = arrays.get("dims_TqQ_js")
    if dims is None or dims.ndim != 1 or int(np.sum(dims)) != n or np.any(dims < 1):
        raise ArtifactError(f"{where}: dims_TqQ_js does not split the {n} joint velocities; {fix}")


def _strings(values) -> np.ndarray:
    """A unicode array (never dtype object, which would need pickle to load)."""
    values = [str(v) for v in values]
    return np.array(values, dtype=f"<U{max([1, *(len(v) for v in values)])}")
