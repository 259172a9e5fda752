"""Reading and writing the array files users feed morphoid (trajectories, datasets).

``.npz`` files are loaded with ``allow_pickle=False``: an object array (a pickle) is refused with
a clear message. ``.csv`` files have a header row; a column named ``q_3`` or ``q[3]`` belongs to the
array ``q``, and a bare column name is a one-column array. Every problem is a :class:`DataError`
naming the file, the array and the fix. Outputs are written to a temporary file and renamed.
"""

from __future__ import annotations

import csv
import io
import re
import zipfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .errors import MorphoidError
from .spec import atomic_write

_COLUMN = re.compile(r"^(?P<name>.+?)(?:[_\[](?P<index>\d+)\]?)$")


class DataError(MorphoidError):
    """An array file that cannot be used as given."""


def load_arrays(path: str | Path) -> dict[str, np.ndarray]:
    """All arrays of an ``.npz`` or ``.csv`` file, as float arrays keyed by name."""
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix == ".npz":
        return _load_npz(path)
    if suffix == ".csv":
        return _load_csv(path)
    raise DataError(f"{path}: unsupported file type {suffix or '(none)'}; use .npz or .csv with a header")


def _load_npz(path: Path) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as data:
            return {key: np.asarray(data[key]) for key in data.files}
    except ValueError as e:
        if "pickle" in str(e).lower():
            raise DataError(f"{path}: holds a pickled object array, which morphoid never loads; save plain "
                            "numeric arrays (np.savez(path, q=q, v=v))") from e
        raise DataError(f"{path}: not a readable .npz file ({e})") from e
    except (OSError, zipfile.BadZipFile) as e:
        raise DataError(f"{path}: not a readable .npz file ({e})") from e


def _load_csv(path: Path) -> dict[str, np.ndarray]:
    text = path.read_text()
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        raise DataError(f"{path}: empty CSV file; the first row must name the columns")
    header, body = rows[0], [r for r in rows[1:] if r]
    if all(_is_number(c) for c in header):
        raise DataError(f"{path}: the first row is numeric; add a header row naming the columns (e.g. q_0,q_1,...)")
    try:
        values = np.array([[float(c) for c in r] for r in body], dtype=float).reshape(len(body), len(header))
    except ValueError as e:
        bad = next(k for k, r in enumerate(body) if len(r) != len(header) or not all(_is_number(c) for c in r))
        raise DataError(f"{path}: row {bad + 2} is not {len(header)} numbers; fix or remove it") from e
    groups: dict[str, list[tuple[int, int]]] = {}
    for col, name in enumerate(header):
        m = _COLUMN.match(name.strip())
        key, index = (m["name"], int(m["index"])) if m else (name.strip(), 0)
        groups.setdefault(key, []).append((index, col))
    out = {}
    for key, cols in groups.items():
        cols.sort()
        out[key] = values[:, [c for _, c in cols]]
        if len(cols) == 1 and not _COLUMN.match(header[cols[0][1]].strip()):
            out[key] = out[key][:, 0]
    return out


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def require(arrays: Mapping[str, np.ndarray], key: str, path: str | Path, option: str) -> np.ndarray:
    """arrays[key] or a DataError saying which keys exist and how to name another."""
    if key not in arrays:
        available = ", ".join(sorted(arrays)) or "none"
        raise DataError(f"{path}: no array '{key}' (arrays: {available}); name yours with {option} NAME")
    return np.asarray(arrays[key], dtype=float)


def finite_rows(x: np.ndarray, name: str, path: str | Path, drop: bool) -> np.ndarray:
    """Boolean mask of the rows (samples) without NaN or inf; refuse them unless ``drop``."""
    flat = x.reshape(len(x), -1)
    bad = ~np.isfinite(flat).all(axis=1)
    if bad.any() and not drop:
        rows = np.flatnonzero(bad)
        first = ", ".join(str(r) for r in rows[:5])
        raise DataError(f"{path}: '{name}' has {len(rows)} row(s) with NaN or inf (first: {first}); "
                        "clean them, or pass --drop-nan to drop them")
    return ~bad


ZIP_EPOCH = (1980, 1, 1, 0, 0, 0)  # fixed member timestamps: the same arrays give the same bytes


def npz_bytes(arrays: Mapping[str, np.ndarray]) -> bytes:
    """An ``np.load``-able NPZ of ``arrays`` whose bytes depend only on the arrays."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, array in arrays.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=ZIP_EPOCH)
            info.compress_type = zipfile.ZIP_DEFLATED
            with archive.open(info, "w") as member:
                np.lib.format.write_array(member, np.asarray(array), allow_pickle=False)
    return buffer.getvalue()


def save_arrays(path: str | Path, arrays: Mapping[str, np.ndarray]) -> Path:
    """Write an ``.npz`` atomically (temporary file, then rename), reproducible to the byte."""
    path = Path(path)
    atomic_write(path, npz_bytes(arrays))
    return path
