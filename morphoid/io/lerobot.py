"""LeRobot datasets (v2.1 and v3.0 layouts): numeric features by joint name, augmented copies.

A LeRobot dataset is a folder with ``meta/info.json`` (the features, each with ``dtype``, ``shape``
and ``names``), frames in parquet files under ``data/`` and per-episode metadata (``meta/episodes.jsonl``
in v2.1, ``meta/episodes/*/*.parquet`` in v3.0). Read with pyarrow (the optional extra
``morphoid[lerobot]``); lerobot itself (and torch) is not needed.

A feature's entries are mapped to the robot's joints **by name**: ``JOINT``, ``JOINT.pos`` (a
position [rad, m]), ``JOINT.vel`` (a velocity) or ``JOINT.effort`` / ``JOINT.torque``. Under an
element g with joint action (perm, sign, offset) entry ``JOINT_i.kind`` of the image takes
``sign_i x[JOINT_perm_i.kind] (+ offset_i for positions)``, the spec's definition; the partner entry
must be in the same feature. Entries that are not joints are refused unless named invariant
(copied unchanged), and so are numeric features with no joint names other than LeRobot's own
bookkeeping columns (``timestamp``, ``frame_index``, ``episode_index``, ``index``, ``task_index``)
and ``next.reward`` / ``next.done`` / ``next.success``, which are invariant.

Cameras cannot be mirrored by a joint map: every ``image`` or ``video`` feature must be dropped
(``cameras="drop"``); the augmented dataset then has none, so mirrored states never sit beside
unmirrored pictures.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from morphoid.errors import DataError, MissingDependency

VERSIONS = ("v2.0", "v2.1", "v3.0")
BOOKKEEPING = ("timestamp", "frame_index", "episode_index", "index", "task_index")
INVARIANT_FEATURES = ("next.reward", "next.done", "next.success")
CAMERA_DTYPES = ("image", "video")
KIND_SUFFIXES = {".pos": "pos", ".vel": "vel", ".effort": "effort", ".torque": "effort"}
STATS = ("min", "max", "mean", "std", "count")
QUANTILE = re.compile(r"^q(\d\d)$")
MAX_EPISODE_ROWS = 1000  # rows of one v2.1 episodes.jsonl chunk folder (LeRobot's chunks_size default)


@dataclass(frozen=True)
class Entry:
    """One entry of a feature: column ``column`` is joint ``joint`` (index in the spec), as ``kind``."""

    column: int
    joint: int
    kind: str  # pos | vel | effort


@dataclass(frozen=True, eq=False)
class Dataset:
    """A LeRobot dataset read into memory: its info, its frames (a pyarrow Table), its episodes."""

    root: Path
    version: str
    info: dict
    frames: object  # pyarrow.Table, rows in global index order
    episodes: tuple[dict, ...]  # per-episode metadata: episode_index, tasks, length (+ v3.0 columns)

    @property
    def features(self) -> dict:
        """``info["features"]``."""
        return self.info["features"]


def _pyarrow():
    try:
        import pyarrow  # noqa: F401
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        raise MissingDependency("reading a LeRobot dataset", "lerobot", "pyarrow") from None
    import pyarrow as pa
    import pyarrow.parquet as pq
    return pa, pq


def is_dataset(path: str | Path) -> bool:
    """A folder holding ``meta/info.json``."""
    return (Path(path) / "meta" / "info.json").is_file()


def read_dataset(root: str | Path) -> Dataset:
    """Read ``root``'s info, frames and episodes; DataError naming the file and the fix otherwise."""
    pa, pq = _pyarrow()
    root = Path(root)
    info_path = root / "meta" / "info.json"
    if not info_path.is_file():
        raise DataError(f"{root}: no meta/info.json; pass the folder of a LeRobot dataset")
    try:
        info = json.loads(info_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise DataError(f"{info_path}: not readable JSON ({e}); restore the dataset's info.json") from e
    version = info.get("codebase_version") if isinstance(info, dict) else None
    if version not in VERSIONS:
        raise DataError(f"{info_path}: codebase_version {version!r}; morphoid reads LeRobot {', '.join(VERSIONS)}")
    if not isinstance(info.get("features"), dict) or not info["features"]:
        raise DataError(f"{info_path}: no 'features'; a LeRobot info.json lists its features")
    files = sorted((root / "data").glob("*/*.parquet"))
    if not files:
        raise DataError(f"{root}: no data/*/*.parquet files; the dataset holds no frames")
    try:
        frames = pa.concat_tables([pq.read_table(f) for f in files], promote_options="default")
    except (OSError, pa.ArrowException) as e:
        raise DataError(f"{root}: a data file is not readable parquet ({e})") from e
    if "index" in frames.column_names:
        frames = frames.sort_by("index")
    episodes = _read_episodes(root, version, pa, pq)
    return Dataset(root, version, info, frames, tuple(episodes))


def _read_episodes(root: Path, version: str, pa, pq) -> list[dict]:
    if version == "v3.0":
        files = sorted((root / "meta" / "episodes").glob("*/*.parquet"))
        if not files:
            raise DataError(f"{root}: no meta/episodes/*/*.parquet; a v3.0 dataset lists its episodes there")
        rows = pa.concat_tables([pq.read_table(f) for f in files], promote_options="default").to_pylist()
    else:
        path = root / "meta" / "episodes.jsonl"
        if not path.is_file():
            raise DataError(f"{root}: no meta/episodes.jsonl; a {version} dataset lists its episodes there")
        try:
            rows = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            raise DataError(f"{path}: not JSON lines ({e})") from e
    return sorted(rows, key=lambda r: int(r["episode_index"]))


def feature_names(dataset: Dataset, feature: str) -> list[str]:
    """The entry names of a 1-D feature (``names`` as a list, or a dict holding one list)."""
    names = dataset.features[feature].get("names")
    if isinstance(names, dict) and len(names) == 1:
        names = next(iter(names.values()))
    return [str(n) for n in names] if isinstance(names, list) else []


def joint_entries(dataset: Dataset, feature: str, joints: Sequence[str], invariant: Iterable[str] = ()) -> list[Entry]:
    """Map each entry of ``feature`` to a joint of the spec by name (see the module docstring)."""
    where = f"{dataset.root}: feature {feature}"
    names = feature_names(dataset, feature)
    keep = set(invariant)
    entries, seen, unknown = [], {}, []
    for column, name in enumerate(names):
        base, kind = name, "pos"
        for suffix, what in KIND_SUFFIXES.items():
            if name.endswith(suffix):
                base, kind = name[: -len(suffix)], what
                break
        if base not in joints:
            if name not in keep:
                unknown.append(name)
            continue
        key = (base, kind)
        if key in seen:
            raise DataError(f"{where}: entries {names[seen[key]]!r} and {name!r} are both the {kind} of joint "
                            f"{base}; keep one")
        seen[key] = column
        entries.append(Entry(column, joints.index(base), kind))
    if unknown:
        verb = "are not joints" if len(unknown) > 1 else "is not a joint"
        raise DataError(f"{where}: {', '.join(unknown)} {verb} of the robot "
                        f"(joints: {', '.join(joints)}); name them after the robot's joints, or keep them unchanged "
                        "with invariant=[NAME, ...]")
    return entries


@dataclass(frozen=True)
class FeatureMap:
    """How one numeric feature is transformed: per element, ``out = sign * x[:, source] + offset``."""

    feature: str
    source: np.ndarray  # (|G|, d) column indices
    sign: np.ndarray  # (|G|, d)
    offset: np.ndarray  # (|G|, d)


def feature_maps(dataset: Dataset, group, invariant: Iterable[str] = ()) -> list[FeatureMap]:
    """A :class:`FeatureMap` per numeric feature with joint entries; invariant ones are left out.

    Refuses (DataError) a feature whose entries are not all joints or invariant, a joint whose
    partner under some element is missing from the same feature, and joints JointState-style
    multi-DoF (ball) joints, which one column cannot carry.
    """
    joints = [j[0] for j in group.robot.joints]
    invariant = set(invariant)
    multi = [j[0] for j in group.robot.joints if int(j[3]) != 1]
    maps = []
    for feature, spec in dataset.features.items():
        if feature in BOOKKEEPING or feature in INVARIANT_FEATURES or feature in invariant:
            continue
        if spec.get("dtype") in CAMERA_DTYPES or spec.get("dtype") == "string":
            continue
        shape = tuple(spec.get("shape") or ())
        entries = joint_entries(dataset, feature, joints, invariant) if len(shape) == 1 else None
        if not entries:
            raise DataError(f"{dataset.root}: feature {feature} (shape {list(shape)}) names no joint of the robot; "
                            f"keep it unchanged with invariant=['{feature}'] or drop it from the dataset")
        if multi and any(joints[e.joint] in multi for e in entries):
            raise DataError(f"{dataset.root}: feature {feature}: joint {', '.join(multi)} has several degrees of "
                            "freedom, which one entry cannot carry")
        d = int(shape[0])
        where = {(e.joint, e.kind): e.column for e in entries}
        source = np.tile(np.arange(d), (group.order, 1))
        sign, offset = np.ones((group.order, d)), np.zeros((group.order, d))
        for g, element in enumerate(group.elements):
            action = element.action
            for e in entries:
                partner = (int(action.perm[e.joint]), e.kind)
                if partner not in where:
                    raise DataError(f"{dataset.root}: feature {feature}: {element.name} maps joint "
                                    f"{joints[e.joint]} onto {joints[partner[0]]}, whose {e.kind} is not in the "
                                    "feature; record both joints of every mirrored pair")
                source[g, e.column] = where[partner]
                sign[g, e.column] = float(action.sign[e.joint])
                offset[g, e.column] = float(action.offset[e.joint]) if e.kind == "pos" else 0.0
        maps.append(FeatureMap(feature, source, sign, offset))
    return maps


def _column(frames, feature: str) -> np.ndarray:
    values = frames.column(feature).to_pylist()
    return np.asarray(values, dtype=float).reshape(len(values), -1)


def augmented_frames(dataset: Dataset, group, elements: Sequence[int], maps: Sequence[FeatureMap],
                     drop: Iterable[str] = ()):
    """The frames of the augmented dataset: for the k-th element, the episodes shifted by k E.

    Columns of ``drop`` (cameras) are removed; ``index`` and ``episode_index`` continue after the
    originals; every mapped feature is transformed, every other column copied.
    """
    pa, _ = _pyarrow()
    frames = dataset.frames.drop_columns([c for c in drop if c in dataset.frames.column_names])
    n_frames, n_episodes = frames.num_rows, len(dataset.episodes)
    blocks = []
    for k, g in enumerate(elements):
        block = frames
        for m in maps:
            x = _column(frames, m.feature)
            y = m.sign[g] * x[:, m.source[g]] + m.offset[g]
            dtype = frames.schema.field(m.feature).type
            value_type = dtype.value_type if hasattr(dtype, "value_type") else pa.float32()
            values = pa.array(y.ravel(), type=pa.float64()).cast(value_type)  # float32 features stay float32
            if pa.types.is_fixed_size_list(dtype):
                array = pa.FixedSizeListArray.from_arrays(values, y.shape[1])
            else:
                array = pa.ListArray.from_arrays(pa.array(np.arange(0, y.size + 1, y.shape[1], dtype=np.int32)),
                                                 values).cast(dtype)
            block = block.set_column(block.schema.get_field_index(m.feature), m.feature, array)
        for name, shift in (("index", k * n_frames), ("episode_index", k * n_episodes)):
            if name in block.column_names:
                column = np.asarray(block.column(name).to_numpy()) + shift
                block = block.set_column(block.schema.get_field_index(name), name,
                                         pa.array(column, type=block.schema.field(name).type))
        blocks.append(block)
    return pa.concat_tables(blocks)


def feature_stats(x: np.ndarray, names: Iterable[str]) -> dict[str, list]:
    """LeRobot's per-feature statistics over the first axis: min, max, mean, std, count, qNN."""
    out = {}
    for name in names:
        if name == "count":
            out[name] = [int(len(x))]
        elif name in ("min", "max", "mean", "std"):
            out[name] = getattr(np, name)(x, axis=0).tolist()
        elif QUANTILE.match(name):
            out[name] = np.quantile(x, int(name[1:]) / 100, axis=0).tolist()
    return out


def _numeric_columns(frames, features: Mapping[str, dict]) -> dict[str, np.ndarray]:
    out = {}
    for name, spec in features.items():
        if spec.get("dtype") in (*CAMERA_DTYPES, "string") or name not in frames.column_names:
            continue
        out[name] = _column(frames, name)
    return out


def write_augmented_dataset(dataset: Dataset, output: str | Path, group, elements: Sequence[int],
                            invariant: Iterable[str] = (), cameras: str | None = None) -> Path:
    """Write the augmented copy of ``dataset`` into the new folder ``output`` (same layout and version).

    Episodes are appended: element k's copy of episode e is episode ``k E + e`` with the same tasks
    and length; ``meta/`` is rewritten (info totals, episodes, per-episode and global statistics
    recomputed); tasks are copied. ``cameras="drop"`` removes every camera feature (required when
    the dataset has any). The folder is built beside ``output`` and renamed into place.
    """
    pa, pq = _pyarrow()
    output = Path(output)
    if output.exists():
        raise DataError(f"{output}: exists; the augmented dataset is written to a new folder")
    camera_features = [f for f, s in dataset.features.items() if s.get("dtype") in CAMERA_DTYPES]
    if camera_features and cameras != "drop":
        raise DataError(f"{dataset.root}: camera feature {', '.join(camera_features)} cannot be mirrored by the joint "
                        "map (video frames would stay unmirrored beside mirrored states); drop them with "
                        "cameras='drop'")
    maps = feature_maps(dataset, group, invariant)
    frames = augmented_frames(dataset, group, elements, maps, drop=camera_features)
    features = {f: s for f, s in dataset.features.items() if f not in camera_features}
    info = {**dataset.info, "features": features}
    episodes = []
    for k in range(len(elements)):
        for row in dataset.episodes:
            episodes.append({**row, "episode_index": int(row["episode_index"]) + k * len(dataset.episodes)})
    tmp = Path(tempfile.mkdtemp(prefix=f".{output.name}.", dir=output.parent))
    try:
        if dataset.version == "v3.0":
            _write_v3(tmp, dataset, info, frames, episodes, features, pa, pq)
        else:
            _write_v2(tmp, dataset, info, frames, episodes, features, pa, pq)
        os.replace(tmp, output)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return output


def _stat_names(dataset: Dataset, feature: str) -> list[str]:
    """The statistics the source records for ``feature`` (LeRobot's five when it has none)."""
    path = dataset.root / "meta" / "stats.json"
    try:
        stats = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        stats = {}
    names = list(stats.get(feature, {})) if isinstance(stats.get(feature), dict) else []
    return [n for n in names if n in STATS or QUANTILE.match(n)] or list(STATS)


def _episode_slices(frames, episodes) -> list[slice]:
    start, out = 0, []
    for row in episodes:
        out.append(slice(start, start + int(row["length"])))
        start += int(row["length"])
    if start != frames.num_rows:
        raise DataError(f"episode lengths add up to {start} frames but the data holds {frames.num_rows}; "
                        "repair meta/ (the lengths) before augmenting")
    return out


def _write_json(path: Path, data) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=4, ensure_ascii=False) + "\n", encoding="utf-8")


def _totals(info: dict, frames, episodes) -> dict:
    return {**info, "total_episodes": len(episodes), "total_frames": frames.num_rows,
            "splits": {"train": f"0:{len(episodes)}"}}


def _write_v2(tmp: Path, dataset: Dataset, info: dict, frames, episodes, features, pa, pq) -> None:
    chunks = int(info.get("chunks_size") or MAX_EPISODE_ROWS)
    pattern = info.get("data_path") or "data/chunk-{episode_chunk:03d}/episode_{episode_index:06d}.parquet"
    columns = _numeric_columns(frames, features)
    stats_lines = []
    for row, rows in zip(episodes, _episode_slices(frames, episodes)):
        e = int(row["episode_index"])
        path = tmp / pattern.format(episode_chunk=e // chunks, episode_index=e)
        path.parent.mkdir(parents=True, exist_ok=True)
        pq.write_table(frames.slice(rows.start, rows.stop - rows.start), path)
        stats_lines.append({"episode_index": e, "stats": {
            f: feature_stats(x[rows], _stat_names(dataset, f)) for f, x in columns.items()}})
    out = _totals(info, frames, episodes)
    out["total_chunks"] = (len(episodes) - 1) // chunks + 1
    if "total_videos" in out:
        out["total_videos"] = 0  # every camera was dropped
    if "video_path" in out:
        out["video_path"] = None
    _write_json(tmp / "meta" / "info.json", out)
    meta = tmp / "meta"
    (meta / "episodes.jsonl").write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in episodes),
                                         encoding="utf-8")
    if dataset.version == "v2.1":
        (meta / "episodes_stats.jsonl").write_text(
            "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in stats_lines), encoding="utf-8")
    for name in ("tasks.jsonl",):
        if (dataset.root / "meta" / name).is_file():
            shutil.copyfile(dataset.root / "meta" / name, meta / name)
    _write_json(meta / "stats.json", {f: feature_stats(x, _stat_names(dataset, f)) for f, x in columns.items()})


def _write_v3(tmp: Path, dataset: Dataset, info: dict, frames, episodes, features, pa, pq) -> None:
    data_path = tmp / "data" / "chunk-000" / "file-000.parquet"
    data_path.parent.mkdir(parents=True)
    pq.write_table(frames, data_path)
    columns = _numeric_columns(frames, features)
    rows = []
    for row, where in zip(episodes, _episode_slices(frames, episodes)):
        kept = {k: v for k, v in row.items() if not k.startswith(("stats/", "videos/"))}
        kept.update({"data/chunk_index": 0, "data/file_index": 0, "dataset_from_index": where.start,
                     "dataset_to_index": where.stop, "meta/episodes/chunk_index": 0, "meta/episodes/file_index": 0})
        for f, x in columns.items():
            for name, value in feature_stats(x[where], _stat_names(dataset, f)).items():
                kept[f"stats/{f}/{name}"] = value
        rows.append(kept)
    episodes_path = tmp / "meta" / "episodes" / "chunk-000" / "file-000.parquet"
    episodes_path.parent.mkdir(parents=True)
    pq.write_table(pa.Table.from_pylist(rows), episodes_path)
    out = _totals(info, frames, episodes)
    if "video_path" in out:
        out["video_path"] = None  # every camera was dropped
    _write_json(tmp / "meta" / "info.json", out)
    if (dataset.root / "meta" / "tasks.parquet").is_file():
        shutil.copyfile(dataset.root / "meta" / "tasks.parquet", tmp / "meta" / "tasks.parquet")
    _write_json(tmp / "meta" / "stats.json", {f: feature_stats(x, _stat_names(dataset, f)) for f, x in columns.items()})
