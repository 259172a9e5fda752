import doctest
import importlib.metadata
import subprocess
import sys
from pathlib import Path

import pytest

import morphoid
from morphoid import _version


def test_package_docstring_examples_run():
    result = doctest.testmod(morphoid)
    assert result.attempted >= 4 and result.failed == 0


def test_identify_does_not_import_the_heavy_optional_modules():
    code = "import sys, morphoid; morphoid.symmetry.identify; print('scipy.linalg' in sys.modules, 'matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


def test_lazy_exports_resolve():
    for name in morphoid.__all__:
        assert getattr(morphoid, name) is not None


def test_one_version_from_the_metadata_or_the_source_tree(monkeypatch):
    tomllib = pytest.importorskip("tomllib")  # the oracle: Python 3.11's TOML reader
    project = tomllib.loads((Path(_version.__file__).parents[1] / "pyproject.toml").read_text())["project"]
    assert morphoid.__version__ == _version.VERSION == project["version"]
    assert _version.GENERATOR == f"morphoid {project['version']}"

    def not_installed(name):
        raise importlib.metadata.PackageNotFoundError(name)

    monkeypatch.setattr(importlib.metadata, "version", not_installed)
    assert _version.installed_version() == project["version"]  # a checkout without metadata
    monkeypatch.setattr(_version, "__file__", "/nonexistent/morphoid/_version.py")
    assert _version.installed_version() == _version.UNKNOWN
