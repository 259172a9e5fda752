import doctest
import importlib.metadata
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import morphoid
from morphoid import _version

# What ``import morphoid`` offers, each as the object of the module that defines it (the README's
# Python API and the package docstring use these names). Written out here, not read from
# morphoid/__init__.py, so an export bound to the wrong object fails.
EXPORTS = {
    "DescriptionError": "morphoid.errors",
    "IsotypicBasis": "morphoid.algebra.isotypic",
    "MorphoidError": "morphoid.errors",
    "Representation": "morphoid.reps.representations",
    "RobotNotFound": "morphoid.errors",
    "SpecError": "morphoid.errors",
    "SymmetryGroup": "morphoid.symmetry.group",
    "UnsupportedDescription": "morphoid.errors",
    "augment": "morphoid.augmentation",
    "check_robot": "morphoid.check.gate",
    "decompose_trajectory": "morphoid.harmonic.decompose",
    "describe_modes": "morphoid.reps.modes",
    "find_symmetries": "morphoid.symmetry.identify",
    "identify": "morphoid.symmetry.identify",
    "isotypic_decomposition": "morphoid",  # a wrapper taking a Representation or plain matrices
    "load_robot": "morphoid.robot.load",
    "orbit": "morphoid.augmentation",
    "representation": "morphoid.reps.representations",
}
# Loaded on first use: identification needs none of them (PEP 562 in morphoid/__init__.py).
LAZY_MODULES = ("morphoid.reps.representations", "morphoid.algebra.isotypic", "morphoid.augmentation",
                "morphoid.check.gate", "morphoid.harmonic.decompose", "morphoid.reps.modes")


def _python(code: str) -> object:
    """Run ``code`` in a fresh interpreter; it prints one JSON value, returned here."""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return json.loads(out.splitlines()[-1])


def test_package_docstring_examples_run():
    result = doctest.testmod(morphoid)
    assert result.attempted >= 4 and result.failed == 0


def test_identify_does_not_import_the_heavy_optional_modules():
    """A whole identification (pinocchio, verification, group) without scipy.linalg or matplotlib."""
    code = ("import json, sys, morphoid; group = morphoid.identify('solo12'); "
            "print(json.dumps([group.label, 'scipy.linalg' in sys.modules, 'matplotlib' in sys.modules]))")
    assert _python(code) == ["C2xC2xC2", False, False]


def test_importing_morphoid_leaves_the_lazy_modules_unloaded():
    code = f"import json, sys, morphoid; print(json.dumps([m for m in {LAZY_MODULES!r} if m in sys.modules]))"
    assert _python(code) == []


def test_exports_are_the_documented_objects():
    """In a fresh interpreter, each export twice: ``morphoid.augmentation`` stays the function after its
    first use imported the submodule of the same name."""
    code = ("import json, morphoid; print(json.dumps([[n, getattr(getattr(morphoid, n), '__module__', None), "
            "getattr(getattr(morphoid, n), '__qualname__', None)] for n in 2 * morphoid.__all__]))")
    expected = [[name, EXPORTS.get(name), name if name in EXPORTS else None] for name in morphoid.__all__]
    assert _python(code) == 2 * expected
    assert sorted(morphoid.__all__) == morphoid.__all__ == sorted([*EXPORTS, "DEFAULT_TOL"])
    assert morphoid.DEFAULT_TOL == 7e-2  # the default tolerance the README and --help name
    for error in ("DescriptionError", "RobotNotFound", "SpecError", "UnsupportedDescription"):
        assert issubclass(getattr(morphoid, error), morphoid.MorphoidError)


def test_unknown_attribute_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no_such_export"):
        morphoid.no_such_export  # noqa: B018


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


def test_the_augment_function_is_not_shadowed_by_a_submodule():
    """Importing the application's module first (as the CLI does) leaves ``morphoid.augment`` the function."""
    code = ("import json, morphoid.augmentation, morphoid.check.gate, morphoid.harmonic.decompose, morphoid; "
            "print(json.dumps([type(getattr(morphoid, n)).__name__ for n in ('augment', 'check_robot', "
            "'decompose_trajectory')]))")
    assert _python(code) == ["function", "function", "function"]


def test_isotypic_decomposition_takes_a_representation_a_name_or_matrices():
    group = morphoid.SymmetryGroup.load(Path(__file__).resolve().parents[1] / "robot_specs" / "solo12.symmetry.yaml")
    rep = group.rep("TqQ_js")
    bases = [morphoid.isotypic_decomposition(rep), morphoid.isotypic_decomposition(rep, group),
             morphoid.isotypic_decomposition("TqQ_js", group), morphoid.isotypic_decomposition(rep.matrices, group),
             morphoid.isotypic_decomposition(rep.matrices, group.finite_group)]
    for basis in bases:
        T = basis.T
        assert np.allclose(T @ T.T, np.eye(12), atol=1e-12)
        assert np.array_equal(T, bases[0].T)
        blocks = np.cumsum([0] + [s.dim for s in basis.subspaces])
        for matrix in rep.matrices:  # block diagonal in the basis: nothing couples two subspaces
            A = T @ matrix @ T.T
            for a, b in zip(blocks[:-1], blocks[1:]):
                assert np.allclose(np.delete(A[a:b], np.s_[a:b], axis=1), 0, atol=1e-12)
    with pytest.raises(morphoid.MorphoidError, match="with their group"):
        morphoid.isotypic_decomposition("TqQ_js")
    with pytest.raises(morphoid.MorphoidError, match="needs a SymmetryGroup"):
        morphoid.isotypic_decomposition("TqQ_js", group.finite_group)


def test_an_unknown_element_name_is_a_morphoid_error_listing_the_names():
    group = morphoid.SymmetryGroup.load(Path(__file__).resolve().parents[1] / "robot_specs" / "solo12.symmetry.yaml")
    with pytest.raises(morphoid.MorphoidError, match=r"no element bad in solo12's group; elements: e, s_xy") as info:
        group.element("bad")
    assert "gravity" not in str(info.value)  # one name, not a selection
