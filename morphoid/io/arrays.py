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
import stat
import zipfile
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from morphoid.errors import DataError
from morphoid.io.atomic import atomic_write

_COLUMN = re.compile(r"^(?P<name>.+?)(?:[_\[](?P<index>\d+)\]?)$")


MAX_CSV_FIELD = 1 << 20  # characters of one CSV field (Python's csv module stops at 128 KiB)


def load_arrays(path: str | Path) -> dict[str, np.ndarray]:
    """All arrays of an ``.npz`` or ``.csv`` file, keyed by name; DataError naming the file.

    Refused before anything is allocated: a path that is not a regular file (a FIFO would never
    end), an empty file, a member whose ``.npy`` header declares more data than the member holds,
    object arrays (pickles). Refused after reading: files without arrays, CSV that is not UTF-8
    text or not one number per field. Whether an array is usable (:func:`check_numeric`) is up to
    the reader: an augmented file holds ``element_names`` strings beside its numbers.
    """
    path = Path(path)
    check_input_file(path)
    suffix = path.suffix.lower()
    if suffix == ".npz":
        arrays = _load_npz(path)
    elif suffix == ".csv":
        arrays = _load_csv(path)
    else:
        raise DataError(f"{path}: unsupported file type {suffix or '(none)'}; use .npz or .csv with a header")
    if not arrays:
        raise DataError(f"{path}: holds no arrays; save the data as named arrays (np.savez(path, q=q, v=v))")
    return arrays


def check_input_file(path: Path) -> None:
    """Refuse a missing path, a folder, a device or FIFO, and a 0-byte file, by name."""
    try:
        info = path.stat()
    except FileNotFoundError:
        raise DataError(f"{path}: no such file") from None
    except OSError as e:
        raise DataError(f"{path}: cannot read it ({e.strerror})") from e
    if stat.S_ISDIR(info.st_mode):
        raise DataError(f"{path}: is a folder; pass a data file (.npz or .csv)")
    if not stat.S_ISREG(info.st_mode):
        raise DataError(f"{path}: is not a regular file (a device or a FIFO); pass a data file")
    if info.st_size == 0:
        raise DataError(f"{path}: is empty (0 bytes); pass a complete data file")


def check_numeric(array: np.ndarray, key: str, path: str | Path) -> None:
    """Real numbers or booleans, at least one value (DataError naming the array otherwise)."""
    if array.dtype.kind not in "biuf":
        what = {"U": "strings", "S": "bytes", "c": "complex numbers", "O": "objects",
                "V": "structured records", "M": "dates", "m": "time spans"}.get(array.dtype.kind, "non-numbers")
        raise DataError(f"{path}: array '{key}' holds {what} (dtype {array.dtype}); morphoid reads real "
                        "numbers: save it as a float array")
    if array.size == 0:
        raise DataError(f"{path}: array '{key}' is empty (shape {array.shape}); give at least one sample")


def npy_header(handle, size: int, where: str) -> tuple[tuple[int, ...], np.dtype]:
    """Shape and dtype of a ``.npy`` stream of ``size`` bytes, checked before any allocation.

    The header must be readable, hold no object dtype (a pickle) and declare no more data than
    the stream holds (a header claiming 10^12 rows would otherwise allocate terabytes).
    """
    try:
        version = np.lib.format.read_magic(handle)
        if version == (1, 0):
            shape, fortran, dtype = np.lib.format.read_array_header_1_0(handle)
        else:
            shape, fortran, dtype = np.lib.format.read_array_header_2_0(handle, max_header_size=10**6)
    except (ValueError, OSError, EOFError, SyntaxError, TypeError) as e:
        raise DataError(f"{where}: not a readable .npy array ({' '.join(str(e).split())[:200]})") from e
    if dtype.hasobject:
        raise DataError(f"{where}: holds a pickled object array, which morphoid never loads; save plain "
                        "numeric arrays (np.savez(path, q=q, v=v))")
    declared = int(np.prod(shape, dtype=object)) * dtype.itemsize
    available = size - handle.tell()
    if declared > available:
        raise DataError(f"{where}: its header declares shape {shape} ({declared} bytes) but the file "
                        f"holds {available} bytes of data; the file is truncated or corrupt")
    return tuple(shape), dtype


def load_npy(path: Path) -> np.ndarray:
    """One ``.npy`` array (no pickles), its header checked against the file size first."""
    check_input_file(path)
    try:
        with open(path, "rb") as handle:
            npy_header(handle, path.stat().st_size, str(path))
            handle.seek(0)
            return np.load(handle, allow_pickle=False)
    except (ValueError, OSError, EOFError) as e:
        raise DataError(f"{path}: not a readable .npy file ({' '.join(str(e).split())[:200]})") from e


def _load_npz(path: Path) -> dict[str, np.ndarray]:
    try:
        with zipfile.ZipFile(path) as archive:
            for info in archive.infolist():
                if info.filename.endswith(".npy"):
                    with archive.open(info) as member:
                        npy_header(member, info.file_size, f"{path}: member {info.filename}")
        with np.load(path, allow_pickle=False) as data:
            return {key: np.asarray(data[key]) for key in data.files if f"{key}.npy" in data.zip.namelist()}
    except DataError:
        raise
    except ValueError as e:
        if "pickle" in str(e).lower():
            raise DataError(f"{path}: holds a pickled object array, which morphoid never loads; save plain "
                            "numeric arrays (np.savez(path, q=q, v=v))") from e
        raise DataError(f"{path}: not a readable .npz file ({e})") from e
    except (OSError, EOFError, zipfile.BadZipFile, zipfile.LargeZipFile, NotImplementedError) as e:
        raise DataError(f"{path}: not a readable .npz file ({e})") from e
    except MemoryError as e:
        raise DataError(f"{path}: its arrays do not fit in memory; split the data into smaller files") from e


def _load_csv(path: Path) -> dict[str, np.ndarray]:
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise DataError(f"{path}: not UTF-8 text (byte {e.start}: {e.reason}); save the CSV as UTF-8 "
                        "(or use .npz)") from e
    limit = csv.field_size_limit()
    try:
        csv.field_size_limit(MAX_CSV_FIELD)
        rows = list(csv.reader(io.StringIO(text)))
    except csv.Error as e:
        raise DataError(f"{path}: not a CSV file ({e}); write one number per field, a header row first") from e
    finally:
        csv.field_size_limit(limit)
    if not rows:
        raise DataError(f"{path}: empty CSV file; the first row must name the columns")
    header, body = rows[0], [r for r in rows[1:] if r]
    if all(_is_number(c) for c in header):
        raise DataError(f"{path}: the first row is numeric; add a header row naming the columns (e.g. q_0,q_1,...)")
    if not body:
        raise DataError(f"{path}: has a header but no data rows; give at least one sample")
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
    """arrays[key] or a DataError saying which keys exist and how to name another.

    ``option`` is how the caller names the key, with NAME for the user's array name (e.g.
    ``TrajectoryKeys(v=NAME)``).
    """
    if key not in arrays:
        available = ", ".join(sorted(arrays)) or "none"
        raise DataError(f"{path}: no array '{key}' (arrays: {available}); name yours with {option}")
    check_numeric(np.asarray(arrays[key]), key, path)
    return np.asarray(arrays[key], dtype=float)


def finite_rows(x: np.ndarray, name: str, path: str | Path, drop: bool) -> np.ndarray:
    """Boolean mask of the rows (samples) without NaN or inf; refuse them unless ``drop``."""
    flat = x.reshape(len(x), -1)
    bad = ~np.isfinite(flat).all(axis=1)
    if bad.any() and not drop:
        rows = np.flatnonzero(bad)
        first = ", ".join(str(r) for r in rows[:5])
        raise DataError(f"{path}: '{name}' has {len(rows)} row(s) with NaN or inf (first: {first}); "
                        "clean them, or pass drop_nan=True to drop them")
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


def joint_columns(names: Sequence[str], joints: Sequence[str], where: str) -> np.ndarray:
    """``index`` with ``data[:, index]`` in ``joints`` order, mapping the data's ``names``.

    Used for every recording whose columns are named (ROS bags, NPZ ``joint_names``, CSV headers,
    ``joint_names=[...]``). A joint of the robot missing from the data, or a name the robot lacks, is a DataError that
    lists them (extra names are refused rather than dropped: a renamed joint would otherwise
    vanish silently).
    """
    names, joints = [str(n) for n in names], [str(j) for j in joints]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise DataError(f"{where}: joint {', '.join(twice)} named twice; name each joint once")
    missing = [j for j in joints if j not in names]
    unknown = [n for n in names if n not in joints]
    if missing or unknown:
        parts = []
        if missing:
            parts.append(f"the robot's joint{'s' * (len(missing) > 1)} {', '.join(missing)} "
                         f"{'are' if len(missing) > 1 else 'is'} missing")
        if unknown:
            parts.append(f"{', '.join(unknown)} {'are' if len(unknown) > 1 else 'is'} not joints of the robot")
        raise DataError(f"{where}: {'; '.join(parts)} (robot joints: {', '.join(joints)}); record every joint of the "
                        "robot, under the description's names")
    return np.array([names.index(j) for j in joints], dtype=np.int64)
