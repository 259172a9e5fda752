"""Every dependency pyproject.toml declares is imported by something, and no floor is missing.

``pip install morphoid`` must bring in only what runs: each core dependency and each runtime
extra is imported by some module of morphoid (read from the source with ast, lazy imports
inside functions included); each test-extra entry by morphoid or the tests, except the tools
the test command and CI run as programs (pytest-xdist's ``-n``, ruff, mypy). The oracle is the source
text, not an import at run time, so a dependency used on one code path only still counts.
"""

import ast
import re
import sys
from pathlib import Path

import pytest

if sys.version_info < (3, 11):
    pytest.skip("tomllib is Python 3.11+", allow_module_level=True)
import tomllib

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
# distribution name -> the top-level module it installs, where the two differ
IMPORT_NAME = {"pin": "pinocchio", "pyyaml": "yaml", "example-robot-data": "example_robot_data"}
# run as programs, never imported: where each one is used
PROGRAMS = {"pytest-xdist": ("README.md", "-n 2"), "ruff": (".ci/run", "ruff check"), "mypy": (".ci/run", "mypy")}


def _distribution(requirement: str) -> str:
    return re.match(r"[A-Za-z0-9][A-Za-z0-9._-]*", requirement).group(0).lower()


def _imports(folder: Path) -> set[str]:
    out = set()
    for path in folder.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                out |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                out.add(node.module.split(".")[0])
            elif (isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", "")) in
                  ("import_module", "importorskip") and node.args and isinstance(node.args[0], ast.Constant)):
                out.add(str(node.args[0].value).split(".")[0])
    return out


def _module(distribution: str) -> str:
    return IMPORT_NAME.get(distribution, distribution.replace("-", "_"))


PACKAGE_IMPORTS = _imports(ROOT / "morphoid")
TEST_IMPORTS = _imports(ROOT / "tests")
EXTRAS = PYPROJECT["project"]["optional-dependencies"]
RUNTIME = [(r, "core") for r in PYPROJECT["project"]["dependencies"]] + [
    (r, extra) for extra, reqs in EXTRAS.items() if extra != "test" for r in reqs]


@pytest.mark.parametrize("requirement,where", RUNTIME, ids=lambda x: str(x))
def test_every_runtime_dependency_is_imported_by_morphoid(requirement, where):
    module = _module(_distribution(requirement))
    assert module in PACKAGE_IMPORTS, (f"{requirement} ({where}) is declared but no module of morphoid imports "
                                       f"{module}: drop it or give it its job")


@pytest.mark.parametrize("requirement", EXTRAS["test"])
def test_every_test_dependency_is_used(requirement):
    distribution = _distribution(requirement)
    if distribution in PROGRAMS:
        file, usage = PROGRAMS[distribution]
        assert usage in (ROOT / file).read_text(), f"{requirement} is declared for {usage!r} in {file}, which is gone"
        return
    assert _module(distribution) in PACKAGE_IMPORTS | TEST_IMPORTS, f"{requirement} is declared for the tests; none imports it"


@pytest.mark.parametrize("requirement", [r for r, _ in RUNTIME] + EXTRAS["test"])
def test_every_dependency_has_a_floor(requirement):
    assert ">=" in requirement, f"{requirement}: declare the lowest version that works (tools/lowest_constraints.py pins it)"


def test_the_scan_sees_imports():
    # the oracle itself: modules morphoid certainly imports, at top level and inside functions
    assert {"numpy", "pinocchio", "yaml", "lxml", "xacro", "example_robot_data", "threadpoolctl"} <= PACKAGE_IMPORTS
    assert "yourdfpy" not in PACKAGE_IMPORTS and "trimesh" not in PACKAGE_IMPORTS


def _lowest_tool():
    import importlib.util

    spec = importlib.util.spec_from_file_location("lowest_constraints", ROOT / "tools" / "lowest_constraints.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_lowest_constraints_pin_every_declared_floor(tmp_path):
    tool = _lowest_tool()
    out = tmp_path / "lowest.txt"
    assert tool.main(["-o", str(out)]) == 0
    pins = dict(line.split("==") for line in out.read_text().splitlines() if not line.startswith("#"))
    for requirement in [r for r, _ in RUNTIME] + EXTRAS["test"]:
        floor = re.search(r">=\s*([^,;\s]+)", requirement).group(1)
        assert pins[_distribution(requirement)] == floor, requirement
    assert pins["dask"] == "2024.1" and "[" not in out.read_text()  # extras of a requirement are not constraints


def test_a_requirement_without_a_floor_is_named(tmp_path, capsys):
    pyproject = tmp_path / "pyproject.toml"
    pyproject.write_text('[project]\ndependencies = ["numpy>=2.2", "rich", "typer<1"]\n'
                         '[project.optional-dependencies]\nplot = ["matplotlib>=3.9"]\n')
    tool = _lowest_tool()
    assert tool.main(["--pyproject", str(pyproject)]) == 1
    assert "for rich; typer<1" in capsys.readouterr().err
    assert tool.main(["--pyproject", str(pyproject), "--extras", "plot", "-o", str(tmp_path / "c.txt")]) == 1
    pyproject.write_text('[project]\ndependencies = ["numpy>=2.2,<3", "pin >= 4.0 ; python_version >= \'3.10\'"]\n')
    assert tool.main(["--pyproject", str(pyproject), "-o", str(tmp_path / "c.txt")]) == 0
    assert (tmp_path / "c.txt").read_text().splitlines()[1:] == ["numpy==2.2", "pin==4.0"]
