"""The one version of morphoid: the installed distribution's, else the source tree's pyproject.toml.

``morphoid.__version__``, the ``generator`` written into every spec and the check reports all read
:data:`VERSION`, so a release bumps one line of pyproject.toml. Committed specs record
``generator: morphoid <version>``: a new version regenerates them (``tools/robot_specs.py``).
"""

from __future__ import annotations

import importlib.metadata
import re
from pathlib import Path

UNKNOWN = "0+unknown"  # neither installed nor in a source tree (e.g. a copied folder)
_PROJECT_VERSION = re.compile(r'^\[project\][^\[]*?^version\s*=\s*"([^"]+)"', re.M | re.S)


def installed_version() -> str:
    """The version of the installed ``morphoid`` distribution, else of the source tree, else UNKNOWN.

    The fallback reads ``version = "..."`` of the ``[project]`` table of the pyproject.toml beside
    the package, so a checkout run with ``PYTHONPATH`` and no metadata reports its own version.
    """
    try:
        return importlib.metadata.version("morphoid")
    except importlib.metadata.PackageNotFoundError:
        pass
    try:
        text = (Path(__file__).resolve().parent.parent / "pyproject.toml").read_text(encoding="utf-8")
    except OSError:
        return UNKNOWN
    match = _PROJECT_VERSION.search(text)
    return match.group(1) if match else UNKNOWN


VERSION = installed_version()
GENERATOR = f"morphoid {VERSION}"  # what specs, exports and reports record as their writer
