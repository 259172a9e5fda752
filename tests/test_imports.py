"""Which modules a URDF identification imports (issue 26): the line on import time, held by module set.

Imports are a third of ``morphoid identify``'s process time on a quadruped, so the readers and
checkers a URDF run does not use are imported where they are used. The oracle is the
interpreter's own record, ``python -X importtime``, of one whole command; no time is compared.
"""

from __future__ import annotations

import subprocess
import sys

import urdf_factory

# never needed to identify a URDF and write its spec
NOT_IMPORTED = (
    "morphoid.robot.mjcf",  # the MJCF reader and its expansion and checks
    "morphoid.robot.mjcf_expand",
    "morphoid.robot.mjcf_validation",
    "jsonschema",  # the spec is checked by the compiled schema; jsonschema only words a refusal
    "numpy.ma",  # numpy.unique's first call imports it
    "morphoid.check.gate",  # the check command's, imported by its help text before
    "xml.etree.ElementTree",  # JUnit reports
    "scipy",
    "matplotlib",
)


def imported_modules(argv: list[str]) -> set[str]:
    """Every module ``python -X importtime -m morphoid ARGV`` imports (the run must succeed)."""
    run = subprocess.run([sys.executable, "-X", "importtime", "-m", "morphoid", *argv], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr[-2000:]
    return {line.split("|")[2].strip() for line in run.stderr.splitlines()
            if line.startswith("import time:") and "self [us]" not in line}


def test_a_urdf_identification_imports_no_other_reader_nor_jsonschema(tmp_path):
    path = urdf_factory.write(tmp_path, "biped", urdf_factory.biped())
    modules = imported_modules(["identify", str(path), "-o", str(tmp_path / "biped.symmetry.yaml"),
                                "--samples", "8"])
    assert (tmp_path / "biped.symmetry.yaml").is_file()
    assert {"morphoid.symmetry.identify", "morphoid.io.spec", "morphoid.robot.validation"} <= modules
    assert sorted(m for m in modules if m.split(".")[0] in {"scipy", "matplotlib"} or m in NOT_IMPORTED) == []


def test_a_refused_spec_still_words_its_problem_with_jsonschema(tmp_path):
    """The other side of the lazy import: jsonschema is there when a spec is refused."""
    spec = tmp_path / "bad.symmetry.yaml"
    spec.write_text("schema_version: 1\ngenerator: x\n")
    run = subprocess.run([sys.executable, "-m", "morphoid", "basis", str(spec)], capture_output=True, text=True)
    assert run.returncode == 2
    assert "'robot' is a required property" in run.stderr
