"""Many recordings, one at a time: a folder or glob of files mapped file by file, optionally on Dask.

:func:`recordings` lists what a folder or a glob holds (array files, ROS bags, LeRobot datasets),
in sorted order; :func:`map_files` runs one picklable function per item, in order, serially (one
file in memory at a time) or on `Dask <https://docs.dask.org>`_'s bag when the user installed it
(``morphoid[dask]``): with a ``distributed`` client active the work goes to its cluster, otherwise
to local processes. The results come back in the items' order, so a merge over them is the same
whichever engine ran them.
"""

from __future__ import annotations

import glob
import itertools
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from morphoid.errors import DataError, MissingDependency
from morphoid.io.lerobot import is_dataset
from morphoid.io.rosbag import is_bag

ENGINES = ("serial", "dask")
ARRAY_SUFFIXES = (".npz", ".csv")
MAX_FILES = 100_000  # items of one batch: a glob that matches more is a mistake, not a dataset


def is_recording(path: Path) -> bool:
    """An array file, a ROS bag, or a LeRobot dataset."""
    return is_bag(path) or is_dataset(path) or (path.is_file() and path.suffix.lower() in ARRAY_SUFFIXES)


def recordings(source: str | Path) -> list[Path]:
    """The recordings of a folder (its entries that are recordings) or of a glob pattern, sorted.

    A path that is itself one recording (a file, a bag folder, a dataset folder) gives itself.
    """
    text = str(source)
    path = Path(source)
    if path.exists() and (not path.is_dir() or is_bag(path) or is_dataset(path)):
        return [path]
    if path.is_dir():
        items = sorted(p for p in path.iterdir() if not p.name.startswith(".") and is_recording(p))
        where = f"{path}: a folder"
    elif glob.has_magic(text):
        items = sorted(Path(p) for p in glob.iglob(text, recursive=True) if is_recording(Path(p)))
        where = f"{text}: a pattern"
    else:
        raise DataError(f"{path}: no such file or folder")
    if not items:
        deeper = path.is_dir() and any(is_recording(p) for p in itertools.islice(path.rglob("*"), 10_000))
        hint = (f"its recordings are in subfolders: quote a recursive glob, e.g. '{path}/**/*.npz'" if deeper
                else "check the path")
        raise DataError(f"{where} matching no recording (.npz, .csv, ROS bags, LeRobot datasets); {hint}")
    if len(items) > MAX_FILES:
        raise DataError(f"{where} matching {len(items)} recordings, more than {MAX_FILES}; split the batch")
    return items


def map_files(function: Callable[[Any], Any], items: Sequence[Any], engine: str = "serial",
              workers: int | None = None, progress: Callable[[int, int], None] | None = None) -> list:
    """``[function(item) for item in items]``, on ``engine``; ``progress(done, total)`` after each (serial).

    ``function`` and the items must pickle (a module-level function, ``functools.partial`` of
    one) for Dask. ``workers`` bounds Dask's local processes when no distributed client is active.
    """
    if engine not in ENGINES:
        raise DataError(f"engine {engine!r}: expected one of {', '.join(ENGINES)}")
    items = list(items)
    if engine == "serial":
        out = []
        for k, item in enumerate(items):
            out.append(function(item))
            if progress is not None:
                progress(k + 1, len(items))
        return out
    try:
        import dask
        import dask.bag as db
    except ImportError:
        raise MissingDependency("engine='dask'", "dask", "dask") from None
    bag = db.from_sequence(items, npartitions=max(1, len(items)))
    if _distributed_client() is not None:
        return list(bag.map(function).compute())
    with dask.config.set(scheduler="processes", num_workers=workers):
        return list(bag.map(function).compute())


def _distributed_client():
    try:
        from distributed import get_client
    except ImportError:
        return None
    try:
        return get_client()
    except ValueError:  # no client is active
        return None
