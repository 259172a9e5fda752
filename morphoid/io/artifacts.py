"""``SPEC.npz``: the arrays of a spec, beside ``SPEC.yaml``; the one module that reads and writes it.

The YAML references the NPZ by file name and sha256 under ``artifacts.representations``
(:data:`ARTIFACT_KEY`); :func:`morphoid.io.spec.save_spec` writes both as one transaction (NPZ
and YAML to temporary files, then both renamed, :func:`morphoid.io.atomic.atomic_write_all`), so
a full disk leaves the old pair as it was, and a stale or edited NPZ fails the hash check. The zip
is written with fixed timestamps, so equal arrays give equal bytes.

The arrays are computed by :func:`morphoid.reps.spec_arrays.spec_arrays` (see there for what each
holds); this module adds ``format_version``, encodes, names, reads and checks them.
"""

from __future__ import annotations

import hashlib
import io
import stat
import zipfile
from pathlib import Path

import numpy as np

from morphoid.errors import ArtifactError, SpecError
from morphoid.io.arrays import npz_bytes
from morphoid.reps.spec_arrays import spec_arrays
from morphoid.symmetry.action import signed_permutation
from morphoid.symmetry.group import SymmetryGroup

__all__ = ["ARTIFACT_KEY", "ArtifactError", "artifact_arrays", "artifact_bytes", "artifact_name",
           "encode_artifacts", "load_artifacts", "npz_path_for", "read_artifacts", "regenerate_advice"]

ARTIFACT_KEY = "representations"  # name of the NPZ's entry under ``artifacts`` in the YAML
FORMAT_VERSION = 1
MAX_ARTIFACT_BYTES = 512 * 2**20
COMPOSITION_TOL = 1e-6  # stored numbers are printed to 17 digits; an edit is far larger


def artifact_arrays(group: SymmetryGroup) -> dict[str, np.ndarray]:
    """Every array of ``SPEC.npz``: ``format_version``, then :func:`spec_arrays`."""
    return {"format_version": np.array(FORMAT_VERSION), **spec_arrays(group)}


def encode_artifacts(arrays: dict[str, np.ndarray]) -> tuple[bytes, str]:
    """The NPZ bytes of ``arrays`` and their sha256 (hex), what the YAML records."""
    data = npz_bytes(arrays)
    return data, hashlib.sha256(data).hexdigest()


def npz_path_for(yaml_path: str | Path) -> Path:
    """``SPEC.npz`` beside ``SPEC.yaml`` (``solo12.symmetry.yaml`` -> ``solo12.symmetry.npz``)."""
    return Path(yaml_path).with_suffix(".npz")


def regenerate_advice(group: SymmetryGroup, yaml_path: str | Path) -> str:
    """How every NPZ message ends: the command that writes both files again."""
    return f"regenerate both with morphoid identify {group.robot.name} -o {yaml_path}"


def read_artifacts(yaml_path: str | Path, group: SymmetryGroup) -> dict[str, np.ndarray]:
    """The arrays of the NPZ ``group`` (read from ``yaml_path``) references, checked against it.

    Checked: the file name (beside the spec), the file (regular, at most ``MAX_ARTIFACT_BYTES``),
    its sha256, that it is an NPZ of plain arrays (no pickles), and that its arrays fit the spec
    (joint coordinates, element names, the same R and joint-velocity maps as the YAML, shapes,
    finite numbers). Raises ArtifactError naming the NPZ, or SpecError for a bad file name.
    """
    yaml_path = Path(yaml_path)
    fix = regenerate_advice(group, yaml_path)
    entry = group.artifacts.get(ARTIFACT_KEY)
    if entry is None:
        raise ArtifactError(f"{yaml_path}: no artifacts.{ARTIFACT_KEY} entry; {fix}")
    npz_path, data = artifact_bytes(yaml_path, entry, fix)
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as archive:
            arrays = {name: archive[name] for name in archive.files}
    except (ValueError, OSError, EOFError, zipfile.BadZipFile) as e:
        raise ArtifactError(f"{npz_path}: not an NPZ of plain arrays ({e}); {fix}") from e
    _check_artifact_names(group, npz_path, arrays, fix)
    _check_arrays(arrays, group, str(npz_path), fix)
    return arrays


def load_artifacts(yaml_path: str | Path) -> dict[str, np.ndarray]:
    """The arrays of the NPZ a spec references, the spec read and both checked (:func:`read_artifacts`).

    Raises ArtifactError when the entry or the file is missing, the hash differs, the file is
    not an NPZ of plain arrays, or its arrays do not fit the spec.
    """
    return read_artifacts(yaml_path, SymmetryGroup.load(yaml_path))


def artifact_name(name: str, where: str) -> str:
    """The NPZ a spec references: a plain file name in the spec's own folder, nothing else."""
    if not name or name in (".", "..") or "/" in name or "\\" in name or "\0" in name \
            or Path(name).name != name:
        raise SpecError(f"{where}: artifacts/{ARTIFACT_KEY}/file {name!r} is not a file name "
                        "beside the spec (paths to other folders are refused); regenerate it "
                        "with morphoid identify")
    return name


def artifact_bytes(spec_path: str | Path, entry: dict, regenerate: str) -> tuple[Path, bytes]:
    """The bytes of the NPZ a spec references, after checking the file and its sha256.

    Refuses a name that leaves the spec's folder, anything but a regular file (``/dev/zero``
    would never end), a file over ``MAX_ARTIFACT_BYTES``, and a sha256 other than the recorded one.
    """
    spec_path = Path(spec_path)
    npz_path = spec_path.parent / artifact_name(entry["file"], str(spec_path))
    try:
        info = npz_path.stat()
        if not stat.S_ISREG(info.st_mode):
            raise ArtifactError(f"{npz_path}: the NPZ referenced by {spec_path} is not a regular file; "
                            f"{regenerate}")
        if info.st_size > MAX_ARTIFACT_BYTES:
            raise ArtifactError(f"{npz_path}: {info.st_size} bytes, over the {MAX_ARTIFACT_BYTES >> 20} MB "
                            f"of a spec's NPZ; {regenerate}")
        with open(npz_path, "rb") as handle:
            data = handle.read(MAX_ARTIFACT_BYTES + 1)
    except OSError as e:
        raise ArtifactError(f"{npz_path}: cannot read the NPZ referenced by {spec_path} "
                        f"({e.strerror}); {regenerate}") from e
    digest = hashlib.sha256(data).hexdigest()
    if digest != entry["sha256"]:
        raise ArtifactError(
            f"{npz_path}: sha256 {digest[:12]}... differs from {str(entry['sha256'])[:12]}... "
            f"recorded in {spec_path} (the NPZ was modified or belongs to another spec); "
            f"{regenerate}"
        )
    return npz_path, data


def _check_artifact_names(group: SymmetryGroup, npz_path: Path, arrays: dict[str, np.ndarray],
                          fix: str) -> None:
    """The NPZ names the spec's joints and elements (an edited YAML no longer matches it)."""
    missing = [name for name in ("coordinates_TqQ_js", "element_names") if name not in arrays]
    if missing:
        raise ArtifactError(f"{npz_path}: not an NPZ of plain arrays with the spec's names "
                            f"(KeyError: {missing[0]!r}); {fix}")
    coordinates = [str(x) for x in arrays["coordinates_TqQ_js"]]
    elements = [str(x) for x in arrays["element_names"]]
    expected_coordinates = group.robot.velocity_coordinates
    if coordinates != expected_coordinates:
        k = next((i for i, (a, b) in enumerate(zip(coordinates, expected_coordinates)) if a != b),
                 min(len(coordinates), len(expected_coordinates)))
        raise ArtifactError(f"{npz_path}: its joints differ from the spec's (joint {k}: "
                            f"{(coordinates[k:k + 1] or ['none'])[0]!r} in the NPZ, "
                            f"{(expected_coordinates[k:k + 1] or ['none'])[0]!r} in the YAML); {fix}")
    if elements != list(group.names):
        raise ArtifactError(f"{npz_path}: its elements differ from the spec's; {fix}")
    _check_artifact_maps(group, npz_path, arrays, fix)


def _check_artifact_maps(group: SymmetryGroup, npz_path: Path, arrays: dict[str, np.ndarray], fix: str) -> None:
    """The NPZ holds the YAML's maps: each element's R and joint-velocity signed permutation."""
    n = len(group.robot.velocity_coordinates)
    # The YAML is what consumers act with; the NPZ must hold the same maps (an edited R or sign in
    # the YAML keeps both files well formed and their hashes right, but they no longer agree).
    expected = {"R": np.array([e.R for e in group.elements], dtype=float),
                "rep_TqQ_js": np.array([signed_permutation(e.action) for e in group.elements]).reshape(
                    group.order, n, n)}
    for name, values in expected.items():
        array = arrays.get(name)
        if array is None or array.shape != values.shape or not np.allclose(array, values, rtol=0,
                                                                          atol=COMPOSITION_TOL):
            k = next((i for i in range(group.order) if array is None or array.shape != values.shape
                      or not np.allclose(array[i], values[i], rtol=0, atol=COMPOSITION_TOL)), 0)
            raise ArtifactError(f"{npz_path}: its {name} of element {group.names[k]!r} differs from the "
                                f"spec's; one of the two was edited; {fix}")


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
