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
import secrets
import signal
import stat
import tempfile
import threading
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import BinaryIO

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
    limit = _name_limit(path)
    for part in path.parts:
        if len(os.fsencode(part)) > limit:
            raise OutputError(f"{_shown(where)}: a name in it is {len(os.fsencode(part))} bytes, longer than "
                              f"the file system takes ({limit}); name a shorter file")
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


def check_not_input(path: str | Path, inputs: dict[str, str | Path | None], option: str | None = None) -> None:
    """Refuse an output that is one of the command's inputs: the same path, link or inode.

    ``inputs`` maps what each input is (``"description"``, ``"spec"``, ...) to its path (None or a
    name that is no file is skipped). Writing there would replace the input with the output.
    """
    where = _shown(_where(Path(path), option))
    for role, source in inputs.items():
        if source is not None and _same_file(Path(path), Path(source)):
            raise OutputError(f"{where}: that is the {role} ({_shown(str(source))}) this command reads; "
                              "writing it would replace it: choose another file")


def _same_file(a: Path, b: Path) -> bool:
    try:
        if os.path.realpath(a) == os.path.realpath(b):
            return True
        return a.exists() and b.exists() and os.path.samefile(a, b)  # hard links
    except (OSError, ValueError):
        return False


# Signals whose default action ends the process at once, leaving the temporary files behind.
_TERMINATING = tuple(getattr(signal, name) for name in ("SIGTERM", "SIGHUP") if hasattr(signal, name))


@contextlib.contextmanager
def terminating_signals_exit() -> Iterator[None]:
    """While writing: SIGTERM and SIGHUP raise SystemExit(128 + signal), as Ctrl-C raises KeyboardInterrupt.

    So the temporary files are removed on the way out and the exit code is the shell's for that
    signal (143, 129). Only a handler left at its default is replaced (a program's own stays),
    and only in the main thread (the only one Python delivers signals to).
    """
    installed = {}
    if threading.current_thread() is threading.main_thread():
        for signum in _TERMINATING:
            if signal.getsignal(signum) is signal.SIG_DFL:
                installed[signum] = signal.signal(signum, _exit_on_signal)
    try:
        yield
    finally:
        for signum, previous in installed.items():
            signal.signal(signum, previous)


@contextlib.contextmanager
def _signals_deferred() -> Iterator[None]:
    """Hold SIGINT, SIGTERM and SIGHUP until the block is done (they arrive, raising, right after)."""
    held = {signal.SIGINT, *_TERMINATING}
    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _exit_on_signal(signum, frame):
    raise SystemExit(128 + signum)


@contextlib.contextmanager
def atomic_open(path: str | Path, option: str | None = None) -> Iterator[BinaryIO]:
    """A binary file handle whose content appears at ``path`` only when the block succeeds.

    ``path`` is checked first (:func:`check_output`); missing folders are created. It writes to
    a temporary file beside ``path`` and renames it into place; on any error, or Ctrl-C, the
    temporary file is removed and ``path`` is untouched; SIGTERM and SIGHUP too
    (:func:`terminating_signals_exit`).
    """
    path = check_output(path, option)
    where = _where(path, option)
    tmp = None
    with terminating_signals_exit():
        try:
            with _signals_deferred():  # a signal between mkstemp and the assignment would leak the file
                fd, tmp = _temporary(path, where)
            with os.fdopen(fd, "wb") as handle:
                yield handle
            _publishable(tmp)
            os.replace(tmp, path)
        except OSError as e:
            if tmp is not None:
                Path(tmp).unlink(missing_ok=True)
            _refuse_write(e, where)
            raise
        except BaseException:
            if tmp is not None:
                Path(tmp).unlink(missing_ok=True)
            raise


def atomic_write(path: str | Path, data: str | bytes, option: str | None = None) -> None:
    """Write ``data`` (text as UTF-8) to ``path`` atomically (:func:`atomic_open`)."""
    with atomic_open(path, option) as handle:
        handle.write(data.encode() if isinstance(data, str) else data)


def _name_limit(path: Path) -> int:
    """The longest file name [bytes] the folder of ``path`` takes (255 on ext4, tmpfs, xfs)."""
    try:
        folder = next((p for p in Path(os.path.abspath(path)).parents if _is_folder(p)), Path("/"))
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def _is_folder(path: Path) -> bool:
    try:
        return path.is_dir()
    except OSError:  # a parent whose own name is too long
        return False


def _shown(where: str, limit: int = 120) -> str:
    """A path cut for a message: its start and its end."""
    return where if len(where) <= limit else f"{where[:limit // 2]}...{where[-limit // 2:]}"


def atomic_write_all(files: Sequence[tuple[str | Path, str | bytes]], option: str | None = None) -> None:
    """Write several files as one transaction: every new file appears, or every old one stays.

    Each file is checked (:func:`check_output`) and written to a temporary file beside it before
    any is renamed, so a full disk or Ctrl-C while writing leaves every old file as it was and
    no temporary file behind. The renames then run in the order given (a spec's NPZ before its
    YAML); should one of them fail, the files already replaced get their old content back (kept
    as hard links until the last rename succeeds).
    """
    targets = [(check_output(path, option), data) for path, data in files]
    written: list[tuple[Path, str]] = []  # (final path, temporary file)
    with terminating_signals_exit():
        _write_all(targets, written, option)


def _write_all(targets: list[tuple[Path, str | bytes]], written: list[tuple[Path, str]], option: str | None) -> None:
    try:
        for path, data in targets:
            where = _where(path, option)
            with _signals_deferred():
                fd, tmp = _temporary(path, where)
                written.append((path, tmp))
            try:
                with os.fdopen(fd, "wb") as handle:
                    handle.write(data.encode() if isinstance(data, str) else data)
                _publishable(tmp)
            except OSError as e:
                _refuse_write(e, where)
                raise
        _replace_all(written, option)
    finally:
        for _, tmp in written:
            Path(tmp).unlink(missing_ok=True)


def _replace_all(written: list[tuple[Path, str]], option: str | None) -> None:
    """Rename each temporary file onto its path; on a failure put the replaced files back."""
    backups: list[tuple[Path, str | None]] = []  # (path, hard link to its old content or None if new)
    try:
        for path, _ in written:
            backups.append((path, _keep_old(path)))
        done = 0
        try:
            for path, tmp in written:
                os.replace(tmp, path)
                done += 1
        except BaseException as failure:
            for path, old in backups[:done]:
                with contextlib.suppress(OSError):
                    if old is None:
                        path.unlink()
                    else:
                        os.replace(old, path)
            if isinstance(failure, OSError):
                _refuse_write(failure, _where(written[done][0], option))
            raise
    finally:
        for _, old in backups:
            if old is not None:
                Path(old).unlink(missing_ok=True)


def _keep_old(path: Path) -> str | None:
    """A hard link to ``path``'s current content (None when there is none, or links are refused)."""
    if not path.exists():
        return None
    old = str(path.parent / f".{path.name[:100]}.{secrets.token_hex(6)}.old")
    try:
        os.link(path, old)
    except OSError:
        return None  # a file system without hard links: the old file cannot be put back
    return old


def _temporary(path: Path, where: str) -> tuple[int, str]:
    """A new temporary file beside ``path`` (its folders created): (descriptor, name)."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        return tempfile.mkstemp(dir=path.parent, prefix=f".{path.name[:100]}.", suffix=".tmp")
    except OSError as e:
        raise OutputError(f"{where}: cannot be written ({e.strerror}); choose another path") from e


def _publishable(tmp: str) -> None:
    """Give a finished temporary file the permissions of an ordinary file (mkstemp makes 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # a spec is an ordinary shared file


def _refuse_write(e: OSError, where: str) -> None:
    """Raise OutputError from ``e`` when it is a full disk, a read-only folder, ...; else return."""
    if e.errno in _WRITE_ERRNOS:
        raise OutputError(f"{where}: cannot be written ({e.strerror}); free space or choose another path") from e


def _where(path: Path, option: str | None) -> str:
    """How a message names the output: ``-o out.yaml`` when it came from an option, else the path."""
    return f"{option} {path}" if option else str(path)
