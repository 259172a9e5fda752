"""Safe output files: refuse paths that are not regular files, write to a temporary file and rename.

Every file morphoid writes (specs, NPZ, datasets, configs, pictures, reports) goes through
:func:`atomic_open`, so a failure or Ctrl-C never leaves a half-written file and never replaces a
device, a FIFO or a folder. Messages start with the path; a caller that took the path from an
option (the CLI's ``-o``) passes the option's name as ``option`` and the message names it too.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from pathlib import Path

from morphoid.errors import OutputError

# Where morphoid never writes: kernel and device file systems, whose "files" are not data.
_SPECIAL_ROOTS = (Path("/proc"), Path("/sys"), Path("/dev"))

# What a failed write reports as "cannot be written" rather than as a bug (full disk, read-only, ...).
_WRITE_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EROFS, errno.EACCES,
                 errno.EPERM, errno.EISDIR, errno.ENOTDIR, errno.EXDEV}


def check_output(path: str | Path, option: str | None = None) -> Path:
    """Refuse an output path that is not a regular file or absent; return it as a Path.

    A folder, a device node (``/dev/full``), a FIFO, a socket, or anything under ``/proc``,
    ``/sys`` or ``/dev`` raises :class:`OutputError`, so the atomic rename can never replace a
    non-regular file. Missing folders are not an error: :func:`atomic_open` creates them (every
    morphoid output does so). ``option`` (e.g. ``"-o"``) is how the caller's user named the path.
    """
    text = str(path)
    path = Path(path)
    where = _where(path, option)
    example = f"out/{path.name or 'out'}"
    fix = f"name a regular file, e.g. {f'{option} ' if option else ''}{example}"
    if text.endswith(("/", os.sep)) or path.is_dir():
        raise OutputError(f"{where}: is a folder; {fix}")
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        mode = None
    except OSError as e:
        raise OutputError(f"{where}: cannot be written ({e.strerror}); {fix}") from e
    if mode is not None and not stat.S_ISREG(mode):
        kind = ("a FIFO" if stat.S_ISFIFO(mode) else "a socket" if stat.S_ISSOCK(mode)
                else "a device node" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "not a regular file")
        raise OutputError(f"{where}: is {kind}, which morphoid never replaces; {fix}")
    resolved = Path(os.path.realpath(path))
    for root in _SPECIAL_ROOTS:
        if resolved == root or root in resolved.parents:
            raise OutputError(f"{where}: is under {root}, a system file system; {fix}")
    for parent in resolved.parents:
        if parent.exists():
            if not parent.is_dir():
                raise OutputError(f"{where}: {parent} is not a folder; {fix}")
            break
    return path


@contextlib.contextmanager
def atomic_open(path: str | Path, option: str | None = None):
    """A binary file handle whose content appears at ``path`` only when the block succeeds.

    ``path`` is checked first (:func:`check_output`); missing folders are created. It writes to
    a temporary file beside ``path`` and renames it into place; on any error, or Ctrl-C, the
    temporary file is removed and ``path`` is untouched.
    """
    path = check_output(path, option)
    where = _where(path, option)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name[:100]}.", suffix=".tmp")
    except OSError as e:
        raise OutputError(f"{where}: cannot be written ({e.strerror}); choose another path") from e
    try:
        with os.fdopen(fd, "wb") as handle:
            yield handle
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; a spec is an ordinary shared file
        os.replace(tmp, path)
    except OSError as e:
        Path(tmp).unlink(missing_ok=True)
        if e.errno in _WRITE_ERRNOS:
            raise OutputError(f"{where}: cannot be written ({e.strerror}); "
                              f"free space or choose another path") from e
        raise
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write(path: str | Path, data: str | bytes, option: str | None = None) -> None:
    """Write ``data`` (text as UTF-8) to ``path`` atomically (:func:`atomic_open`)."""
    with atomic_open(path, option) as handle:
        handle.write(data.encode() if isinstance(data, str) else data)


def _where(path: Path, option: str | None) -> str:
    """How a message names the output: ``-o out.yaml`` when it came from an option, else the path."""
    return f"{option} {path}" if option else str(path)
