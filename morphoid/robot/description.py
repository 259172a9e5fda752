"""Read a URDF or xacro description: expand xacro, find packages, locate elements in the source.

:func:`read_description` expands xacro and returns the URDF text with where each link and joint is
written. Checking that text is :mod:`morphoid.robot.validation`'s job (a file that is not XML is
reported through its :func:`~morphoid.robot.validation.validate_urdf`, so the message is the same).

Meshes are never loaded: symmetries are found from kinematics and inertias only.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import io
import json
import os
import re
import select
import signal
import threading
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from lxml import etree

from morphoid.errors import DescriptionError, RobotNotFound, UsageError
from morphoid.robot.urdf_xml import local_name, parse_urdf, xml_children
from morphoid.robot.validation import validate_urdf

__all__ = ["Description", "find_package", "read_description"]


@dataclass(frozen=True)
class Description:
    """A robot description expanded to URDF text.

    ``source_lines`` maps ``("link" | "joint", name)`` to the line where that element is written in
    the file the user edits (for xacro, only elements whose name is a literal in the top file).
    ``mesh_packages`` lists the packages of ``package://`` mesh URIs that could not be found.
    """

    path: Path
    name: str
    xml: str
    sha256: str
    source_lines: dict[tuple[str, str], int] = field(repr=False)
    mesh_packages: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()  # warnings about how the file was read


def read_description(
    path: Path,
    *,
    xacro_args: Mapping[str, str] | None = None,
    package_dirs: Sequence[Path] = (),
) -> Description:
    """Read a ``.urdf`` file, or expand a ``.xacro``/``.urdf.xacro`` file, without validating it.

    A ``.urdf`` holding xacro (``xacro:`` elements, ``${...}``, ``$(arg ...)``) is expanded too,
    with a note; ``xacro_args`` for a file that is not expanded is a :class:`UsageError`.

    ``$(find pkg)`` and ``package://pkg/`` are resolved through ``package_dirs``, then
    ``ROS_PACKAGE_PATH`` (and ``AMENT_PREFIX_PATH``), then the folders above ``path``.
    """
    path = Path(path)
    if not path.is_file():
        raise RobotNotFound(f"{path}: no such file")
    if path.stat().st_size > MAX_DESCRIPTION_BYTES:
        raise DescriptionError(str(path), [("robot", f"the file is {path.stat().st_size >> 20} MB, over the "
                                                     f"{MAX_DESCRIPTION_BYTES >> 20} MB limit of a description; "
                                                     "remove what the dynamics does not need")])
    package_dirs = tuple(Path(d).expanduser().absolute() for d in package_dirs)
    notes: tuple[str, ...] = ()
    text = None
    if path.suffix != ".xacro":
        try:
            text = path.read_bytes().decode("utf-8-sig")
        except UnicodeDecodeError as e:
            raise DescriptionError(
                str(path), [("robot", f"is not UTF-8 text ({e.reason} at byte {e.start}); "
                                      "save the file as UTF-8")]
            ) from e
        found = _xacro_in(text)
        if found:
            notes = (f"robot: {path.name} holds xacro ({found[:40]}), so morphoid expanded it with "
                     "xacro; name the file .urdf.xacro to say so",)
        elif xacro_args:
            raise UsageError(f"{path}: xacro_args=... applies to xacro files, and {path.name} holds "
                             "no xacro (no xacro: element, ${...} or $(arg ...)); drop it")
    if text is None or notes:
        xml = _expand_xacro(path, dict(xacro_args or {}), package_dirs)
        root = _root_or_raise(xml, path)
        source_lines = _xacro_source_lines(path, _robot_elements(root))
    else:
        xml = text
        root = _root_or_raise(xml, path)
        source_lines = {key: el.sourceline for key, el in _robot_elements(root).items()}
    meshes = {_package_name(uri) for uri in _mesh_uris(root)}
    unresolved = sorted(p for p in meshes if find_package(p, package_dirs, near=path) is None)
    return Description(
        path=path,
        name=root.get("name", ""),
        xml=xml,
        sha256=hashlib.sha256(xml.encode("utf-8")).hexdigest(),
        source_lines=source_lines,
        mesh_packages=tuple(unresolved),
        notes=notes,
    )


def _root_or_raise(xml: str, path: Path) -> etree._Element:
    try:
        return parse_urdf(xml, str(path))
    except etree.XMLSyntaxError:
        problems = validate_urdf(xml, str(path))
        raise DescriptionError(str(path), [(p.element, p.message) for p in problems]) from None


def _robot_elements(root) -> dict[tuple[str, str], etree._Element]:
    found: dict[tuple[str, str], etree._Element] = {}
    for tag in ("link", "joint"):
        for el in xml_children(root, tag):
            if el.get("name"):
                found.setdefault((tag, el.get("name")), el)
    return found


def _mesh_uris(root) -> Iterator[str]:
    for el in root.iter(etree.Element):
        uri = el.get("filename", "") if local_name(el) == "mesh" else ""
        if uri.startswith("package://"):
            yield uri


def _package_name(uri: str) -> str:
    # example-robot-data writes both package://pkg/... and package:///pkg/...
    return uri[len("package://"):].lstrip("/").split("/", 1)[0]


# --- packages --------------------------------------------------------------------------------


def find_package(name: str, package_dirs: Sequence[Path] = (), near: Path | None = None):
    """Find the folder of ROS package ``name``; None if it is nowhere.

    Looks in order in ``package_dirs`` (each a package or a folder of packages), in
    ``ROS_PACKAGE_PATH``, in ``AMENT_PREFIX_PATH``'s ``share`` folders, then in the folders above
    ``near``: one named ``name`` or holding a package.xml naming it, or a sibling named ``name``.
    """
    roots = [*map(Path, package_dirs)]
    roots += [Path(p) for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    roots += [Path(p) / "share" for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep)
              if p]
    for root in roots:
        if (found := _package_in(root, name)) is not None:
            return found
    if near is not None:
        for parent in Path(near).resolve().parents:
            if parent.name == name or _package_xml_name(parent) == name:
                return parent
            if (parent / name).is_dir():
                return parent / name
    return None


def _package_in(root: Path, name: str) -> Path | None:
    if not root.is_dir():
        return None
    if _package_xml_name(root) == name:
        return root
    if (root / name).is_dir():
        return root / name
    if root.name == name:
        return root
    with contextlib.suppress(OSError):
        for child in sorted(root.iterdir()):
            if _package_xml_name(child) == name:  # folder name differs from package name
                return child
    return None


@functools.lru_cache(maxsize=1024)
def _package_xml_name(folder: Path) -> str | None:
    try:
        return etree.parse(str(folder / "package.xml")).findtext("name", "").strip() or None
    except (OSError, etree.XMLSyntaxError):
        return None


# --- xacro -----------------------------------------------------------------------------------

_XACRO_LOCK = threading.Lock()  # xacro keeps its state in module globals


class _PackageNotFound(Exception):
    def __init__(self, package: str):
        super().__init__(package)
        self.package = package


# xacro in a file named .urdf (a wheeled base's files): a substitution of xacro in a value
_XACRO_SUBSTITUTION = re.compile(r"\$\{[^}]*\}|\$\((arg|find|env|optenv|eval|dirname) ")
_XACRO_NAMESPACE = "http://www.ros.org/wiki/xacro"


def _xacro_in(text: str) -> str:
    """What makes ``text`` xacro: an xacro element or a substitution ("" for plain URDF).

    Generated URDFs often keep ``xmlns:xacro`` on ``<robot>``: a declaration is not xacro.
    """
    try:
        root = parse_urdf(text)
    except etree.XMLSyntaxError:
        return ""  # validation reports the XML
    for el in root.iter(etree.Element):
        if el.tag.startswith(f"{{{_XACRO_NAMESPACE}}}") or el.tag.startswith("xacro:"):
            return f"<{local_name(el)}>"
        for value in el.attrib.values():
            if (match := _XACRO_SUBSTITUTION.search(value)) is not None:
                return match[0]
    return ""
MAX_DESCRIPTION_BYTES = 64 * 2**20  # a URDF file (a 300-joint robot is under 1 MB)
XACRO_TIME_LIMIT = 30.0  # [s] of xacro evaluation; a macro calling itself twice per level never ends
XACRO_OUTPUT_LIMIT = 64 * 2**20  # characters of expanded URDF (a 1000-joint robot is ~2 MB)
XACRO_MEMORY_LIMIT = 2 * 2**30  # bytes the evaluating process may add to its address space


def _expand_xacro(path: Path, args: dict[str, str], package_dirs: tuple[Path, ...]) -> str:
    """Expand xacro in a forked child bounded in time, output size and memory.

    xacro evaluates ``${...}`` as Python: ``${9**9**9}`` runs for minutes inside one bytecode,
    where no signal can stop it, so the evaluation runs in a child process that is killed at
    ``XACRO_TIME_LIMIT``. Without ``os.fork`` (Windows) it runs here, unbounded.
    """
    if not hasattr(os, "fork"):
        with _XACRO_LOCK:
            return _run_xacro(path, args, package_dirs)
    import xacro  # noqa: F401  (imported once here, not in every child)

    with _XACRO_LOCK:  # held by the parent only: the child inherits it locked
        read_end, write_end = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: evaluate, send JSON, exit without cleanup
            code = 0
            try:
                os.close(read_end)
                _limit_memory(XACRO_MEMORY_LIMIT)
                payload = _child_payload(path, args, package_dirs)
                with os.fdopen(write_end, "wb") as out:
                    out.write(json.dumps(payload).encode("utf-8"))
            except BaseException:
                code = 1
            finally:
                os._exit(code)
        os.close(write_end)
        try:
            data = _read_child(read_end, time.monotonic() + XACRO_TIME_LIMIT)
        finally:
            os.close(read_end)
            _reap(pid)
    where = [("xacro", "")]
    if data is None:
        where[0] = ("xacro", f"evaluation stopped after the {XACRO_TIME_LIMIT:g} s limit (a macro "
                             "that calls itself, or a huge ${...} expression); fix the xacro source")
    elif data == b"too large":
        where[0] = ("xacro", f"the expanded URDF is over the {XACRO_OUTPUT_LIMIT >> 20} MB limit "
                             "(a macro that calls itself, or a huge loop); fix the xacro source")
    else:
        try:
            payload = json.loads(data.decode("utf-8"))
        except (UnicodeDecodeError, ValueError):
            payload = {"problems": [["xacro", "evaluation failed (out of memory, over the "
                                              f"{XACRO_MEMORY_LIMIT >> 30} GB limit, or crashed); "
                                              "fix the xacro source"]]}
        if "xml" in payload:
            return payload["xml"]
        where = [tuple(p) for p in payload["problems"]]
    raise DescriptionError(str(path), where)


def _child_payload(path: Path, args: dict[str, str], package_dirs: tuple[Path, ...]) -> dict:
    try:
        xml = _run_xacro(path, args, package_dirs)
    except DescriptionError as e:
        return {"problems": [list(p) for p in e.problems]}
    except MemoryError:
        return {"problems": [["xacro", f"evaluation needs more than the {XACRO_MEMORY_LIMIT >> 30} GB "
                                       "memory limit; fix the xacro source"]]}
    except RecursionError:
        return {"problems": [["xacro", "macros nest too deeply (infinite recursion?); fix the xacro "
                                       "source"]]}
    except Exception as e:  # xacro's own bugs on hostile input: still one line about the file
        return {"problems": [["xacro", f"{type(e).__name__}: {e}; fix the xacro source"]]}
    if len(xml) > XACRO_OUTPUT_LIMIT:
        return {"problems": [["xacro", f"the expanded URDF is over the {XACRO_OUTPUT_LIMIT >> 20} MB "
                                       "limit (a macro that calls itself, or a huge loop); fix the "
                                       "xacro source"]]}
    return {"xml": xml}


def _limit_memory(extra: int) -> None:
    """Cap the address space at its current size plus ``extra`` bytes (Linux; else no-op)."""
    try:
        import resource

        with open("/proc/self/statm") as handle:
            current = int(handle.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        limit = current + extra
        if hard != resource.RLIM_INFINITY:
            limit = min(limit, hard)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    except (ImportError, OSError, ValueError):
        pass


def _read_child(fd: int, deadline: float) -> bytes | None:
    """The child's output; None at the deadline, b"too large" past the output limit."""
    chunks, size = [], 0
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        ready, _, _ = select.select([fd], [], [], left)
        if not ready:
            return None
        chunk = os.read(fd, 1 << 20)
        if not chunk:
            return b"".join(chunks)
        size += len(chunk)
        if size > 2 * XACRO_OUTPUT_LIMIT + 4096:  # JSON escapes at most double the text
            return b"too large"
        chunks.append(chunk)


def _reap(pid: int) -> None:
    """Kill the child if it still runs, and wait for it (no zombie)."""
    with contextlib.suppress(ProcessLookupError, ChildProcessError):
        done, _ = os.waitpid(pid, os.WNOHANG)
        if done == 0:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)


def _run_xacro(path: Path, args: dict[str, str], package_dirs: tuple[Path, ...]) -> str:
    import xacro
    from xacro import substitution_args

    def find(package: str) -> str:
        found = find_package(package, package_dirs, near=path)
        if found is None:
            raise _PackageNotFound(package)
        return str(found)

    original_abs_filename = xacro.abs_filename_spec

    def abs_filename_spec(spec: str) -> str:
        if spec.startswith("package://"):
            package = _package_name(spec)
            rest = spec[len("package://"):].lstrip("/")[len(package):]
            return find(package) + rest
        return original_abs_filename(spec)

    with contextlib.ExitStack() as stack:
        stack.enter_context(_patched(substitution_args, "_eval_find", find))
        stack.enter_context(_patched(substitution_args._eval_dict, "find", find, item=True))
        stack.enter_context(_patched(xacro, "abs_filename_spec", abs_filename_spec))
        stack.enter_context(contextlib.redirect_stderr(io.StringIO()))
        stack.enter_context(contextlib.redirect_stdout(io.StringIO()))
        n_includes = len(xacro.all_includes)
        try:
            doc = xacro.process_file(str(path), mappings=args)
        except Exception as e:
            current = (xacro.filestack or [None])[-1]
            message = _xacro_message(e, path, current) + _empty_args_hint(path, args)
            raise DescriptionError(str(path), [("xacro", message)]) from e
        finally:
            del xacro.all_includes[n_includes:]
    # process_file prepends a 4-comment banner naming the input path: drop it so the text, and
    # its sha256, depend on the description only.
    for node in list(doc.childNodes)[:4]:
        if node.nodeType == node.COMMENT_NODE:
            doc.removeChild(node)
    return doc.toxml()


@contextlib.contextmanager
def _patched(target, name: str, value, *, item: bool = False):
    old = target[name] if item else getattr(target, name)
    if item:
        target[name] = value
    else:
        setattr(target, name, value)
    try:
        yield
    finally:
        if item:
            target[name] = old
        else:
            setattr(target, name, old)


def _xacro_message(error: Exception, path: Path, current: str | None) -> str:
    from xml.parsers.expat import ExpatError

    from xacro import XacroException
    from xacro.substitution_args import ArgException

    cause = error
    while isinstance(cause, XacroException) and cause.exc is not None:
        cause = cause.exc
    text = " ".join(str(error).split())
    if isinstance(cause, _PackageNotFound):
        text = (f'$(find {cause.package}): package "{cause.package}" not found in package_dirs, '
                "ROS_PACKAGE_PATH or the folders above the file; pass package_dirs=[DIR] "
                "(the package folder or the folder holding it)")
    elif isinstance(cause, ArgException):
        text += f"; pass xacro_args={{'{cause}': 'value'}} or declare <xacro:arg name=\"{cause}\" " \
                "default=\"...\"/>"
    elif isinstance(error, ExpatError):
        text = f"not well-formed XML: {text}; fix the XML syntax"
    elif isinstance(cause, OSError):
        package = _enclosing_package(cause.filename)
        if package is not None:  # the package was found: the path inside it is wrong
            name = _package_xml_name(package) or package.name
            text = (f"cannot read {cause.filename}: {cause.strerror}; package {name} (at "
                    f"{package}) has no such file; fix the include's path inside the package")
        else:
            text = (f"cannot read {cause.filename}: {cause.strerror}; fix the include filename "
                    "(use $(find pkg)/... for files of other packages)")
    elif isinstance(cause, NameError):
        text += '; define it with <xacro:property name="..." value="..."/> or fix the typo'
    elif "unknown macro" in text:
        text += "; define the macro or include the file that defines it"
    else:
        text += "; fix the xacro source"
    if current and Path(current).resolve() != path.resolve():
        text += f" (in {current})"
    return text


def _empty_args_hint(path: Path, args: Mapping[str, str]) -> str:
    """Name the arguments of the top file left at an empty default: the likely cause."""
    try:
        source = etree.parse(str(path), etree.XMLParser(resolve_entities=False, no_network=True))
    except (OSError, etree.XMLSyntaxError):
        return ""
    empty = [el.get("name") for el in source.iter(etree.Element)
             if local_name(el) == "xacro:arg" and el.get("name") and el.get("default") == ""
             and not args.get(el.get("name"))]
    if not empty:
        return ""
    names = ", ".join(empty[:5])
    return (f"; the xacro argument{'s' * (len(empty) > 1)} {names} {'are' if len(empty) > 1 else 'is'} "
            f"empty (the default): pass xacro_args={{'{empty[0]}': 'value'}}")


def _enclosing_package(filename) -> Path | None:
    """The nearest folder above ``filename`` holding a package.xml, if any."""
    if not filename:
        return None
    for parent in Path(str(filename)).absolute().parents:
        if (parent / "package.xml").is_file():
            return parent
    return None


def _xacro_source_lines(path: Path, expanded) -> dict[tuple[str, str], int]:
    """Lines of the top xacro file where expanded links and joints are written literally."""
    try:
        source = etree.parse(str(path), etree.XMLParser(resolve_entities=False, no_network=True))
    except (OSError, etree.XMLSyntaxError):
        return {}
    lines: dict[tuple[str, str], int] = {}
    for el in source.iter(etree.Element):
        tag, name = local_name(el), el.get("name", "")
        parent = el.getparent()
        if tag in ("link", "joint") and (tag, name) in expanded and parent is not None \
                and local_name(parent) not in ("transmission", "gazebo"):
            lines.setdefault((tag, name), el.sourceline)
    return lines
