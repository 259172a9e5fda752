"""Hostile input, one mechanism at a time (the fuzz run in test_fuzz.py covers the commands)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tracemalloc
from pathlib import Path

import numpy as np
import pytest
import urdf_factory

from morphoid.errors import DataError, DescriptionError, LimitError, OutputError, SpecError, shorten
from morphoid.io.arrays import load_arrays, npy_header
from morphoid.io.atomic import atomic_open, atomic_write, check_output
from morphoid.io.spec import load_spec


# --------------------------------------------------------------------------- output paths
def test_outputs_that_are_not_regular_files_are_refused(tmp_path):
    (tmp_path / "folder").mkdir()
    os.mkfifo(tmp_path / "pipe")
    (tmp_path / "file").write_text("x")
    for path, words in [(tmp_path / "folder", "is a folder"), (tmp_path / "pipe", "FIFO"),
                        ("/dev/null", "device node|under /dev"), ("/proc/self/out.yaml", "under /proc"),
                        (tmp_path / "file" / "x.yaml", "is not a folder|Not a directory")]:
        with pytest.raises(OutputError, match=words):
            check_output(path)
    assert check_output(tmp_path / "new" / "x.yaml") == tmp_path / "new" / "x.yaml"


def test_atomic_write_keeps_the_old_file_and_leaves_no_temporary_file(tmp_path):
    target = tmp_path / "spec.yaml"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_open(target) as handle:
        handle.write(b"half")
        raise RuntimeError("failed mid-way")
    assert target.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["spec.yaml"]
    atomic_write(tmp_path / "made" / "x.txt", "new")  # missing folders are created, as documented
    assert (tmp_path / "made" / "x.txt").read_text() == "new"


def test_a_device_is_never_replaced(tmp_path):
    os.mkfifo(tmp_path / "out.yaml")
    with pytest.raises(OutputError):
        atomic_write(tmp_path / "out.yaml", "x")
    assert (tmp_path / "out.yaml").is_fifo() and len(list(tmp_path.iterdir())) == 1


# --------------------------------------------------------------------------- messages
def test_echoed_names_are_cut_and_messages_are_one_line():
    error = SpecError("robot.urdf: link " + "x" * 5_000_000 + " is wrong;\nfix it")
    text = str(error)
    assert "\n" not in text and len(text) < 400
    assert text.startswith("robot.urdf: link xxx") and text.endswith("fix it")
    assert len(shorten("word " * 10_000)) <= 1500


# --------------------------------------------------------------------------- specs
@pytest.fixture(scope="module")
def spec(tmp_path_factory):
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.identify import find_symmetries

    folder = tmp_path_factory.mktemp("spec")
    urdf = urdf_factory.write(folder, "biped", urdf_factory.biped())
    group, _ = find_symmetries(load_robot(urdf), samples=8)
    from morphoid.io.artifacts import write_artifacts

    write_artifacts(group, folder / "biped.symmetry.yaml")
    return folder / "biped.symmetry.yaml"


def _edited(spec, tmp_path, edit):
    import yaml

    shutil.copy(spec.with_suffix(".npz"), tmp_path / spec.with_suffix(".npz").name)
    doc = yaml.safe_load(spec.read_text())
    edit(doc)
    path = tmp_path / spec.name
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.mark.parametrize(("edit", "words"), [
    (lambda d: d["group"]["elements"][1].__setitem__("R", [[2.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]), "not orthogonal"),
    (lambda d: d["group"]["elements"][1]["R"][0].__setitem__(0, 1e300), "magnitude"),
    (lambda d: d["identification"].__setitem__("tol", float("nan")), "is nan"),
    (lambda d: d["identification"].__setitem__("tol", -1.0), "tol"),
    (lambda d: d["identification"].__setitem__("samples", 10**40), "samples"),
    (lambda d: d["artifacts"]["representations"].__setitem__("file", "../../../../etc/passwd"), "not a file name"),
    (lambda d: d["artifacts"]["representations"].__setitem__("file", "/dev/zero"), "not a file name"),
    (lambda d: d["artifacts"]["representations"].__setitem__("sha256", "0" * 64), "sha256"),
    (lambda d: d["joints"][0].__setitem__("name", "renamed"), "not in joints"),
])
def test_every_read_verifies_the_spec_and_its_npz(spec, tmp_path, edit, words):
    with pytest.raises(SpecError, match=words):
        load_spec(_edited(spec, tmp_path, edit))


def test_an_npz_that_is_not_a_regular_file_is_refused_without_reading(spec, tmp_path):
    path = _edited(spec, tmp_path, lambda d: None)
    (tmp_path / spec.with_suffix(".npz").name).unlink()
    os.mkfifo(tmp_path / spec.with_suffix(".npz").name)  # reading it would block for ever
    with pytest.raises(SpecError, match="not a regular file"):
        load_spec(path)


def test_a_binary_spec_is_one_clear_error(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_bytes(bytes(range(256)))
    with pytest.raises(SpecError, match="not a text file"):
        load_spec(path)


# --------------------------------------------------------------------------- data
def test_declared_npy_size_is_checked_before_allocating(tmp_path):
    import io

    buffer = io.BytesIO()
    np.lib.format.write_array_header_1_0(buffer, {"descr": "<f8", "fortran_order": False,
                                                  "shape": (10**12, 18)})
    data = buffer.getvalue() + bytes(64)
    tracemalloc.start()
    with pytest.raises(DataError, match="truncated or corrupt"):
        npy_header(io.BytesIO(data), len(data), "q.npy")
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 10**7


@pytest.mark.parametrize(("content", "words"), [
    (b"", "0 bytes"),
    (b"q_0,q_1\n", "no data rows"),
    ("q_0\n1\ncaf\xe9\n".encode("latin-1"), "not UTF-8"),
    (b"q_0\n" + b"1" * 2_000_000 + b"\n", "not a CSV file"),
    (b"q_0\n1\x00\n", "row 2|not a CSV file"),
])
def test_csv_problems_name_the_file(tmp_path, content, words):
    path = tmp_path / "t.csv"
    path.write_bytes(content)
    with pytest.raises(DataError, match=words) as error:
        load_arrays(path)
    assert str(path) in str(error.value)


def test_arrays_must_be_non_empty_real_numbers(tmp_path):
    from morphoid.io.arrays import require

    for arrays, words in [({"q": np.array(["a", "b"])}, "strings"), ({"q": np.zeros((0, 3))}, "empty"),
                          ({"q": np.zeros(3, dtype=complex)}, "complex"), ({}, "holds no arrays")]:
        np.savez(tmp_path / "d.npz", **arrays)
        with pytest.raises(DataError, match=words):
            require(load_arrays(tmp_path / "d.npz"), "q", tmp_path / "d.npz", "--q-key")


def test_dt_must_be_one_positive_number():
    from morphoid.io.trajectory import _time_step

    assert _time_step(np.array(0.01), "dt", "t.npz") == 0.01
    for bad in (np.full(50, 0.01), np.array(-1.0), np.array(np.nan), np.zeros(0)):
        with pytest.raises(DataError, match="one positive time step"):
            _time_step(bad, "dt", "t.npz")


# --------------------------------------------------------------------------- size and time limits
def test_descriptions_over_the_joint_limit_are_refused_before_pinocchio():
    from morphoid.robot.validation import MAX_JOINTS, validate_urdf

    text = urdf_factory.chain_text(MAX_JOINTS + 1)
    problems = validate_urdf(text, "big.urdf")
    assert len(problems) == 1 and f"limit of {MAX_JOINTS} joints" in problems[0].message


@pytest.mark.slow
def test_a_ring_of_64_identical_legs_is_refused_with_the_limit(tmp_path):
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.candidates import MAX_IDENTICAL_BRANCHES
    from morphoid.symmetry.identify import find_symmetries

    robot = load_robot(urdf_factory.write(tmp_path, "ring", urdf_factory.star(64, radius=0.5)))
    with pytest.raises(LimitError, match=f"64 identical branches.*limit of {MAX_IDENTICAL_BRANCHES}"):
        find_symmetries(robot, samples=4)


def test_runaway_xacro_is_stopped_at_the_time_limit(tmp_path, monkeypatch):
    import morphoid.robot.description as description
    from morphoid.robot.load import load_robot

    monkeypatch.setattr(description, "XACRO_TIME_LIMIT", 1.0)
    path = tmp_path / "bomb.urdf.xacro"
    path.write_text('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                    '<xacro:property name="p" value="${9**9**9}"/><link name="l${p}"/></robot>')
    with pytest.raises(DescriptionError, match="1 s limit"):
        load_robot(path)


def test_runaway_xacro_output_is_stopped_at_the_size_limit(tmp_path, monkeypatch):
    import morphoid.robot.description as description
    from morphoid.robot.load import load_robot

    monkeypatch.setattr(description, "XACRO_OUTPUT_LIMIT", 100_000)
    path = tmp_path / "big.urdf.xacro"
    path.write_text('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                    '<xacro:macro name="m" params="n"><xacro:if value="${n > 0}"><link name="l${n}_'
                    + "x" * 2000 + '"/><xacro:m n="${n-1}"/></xacro:if></xacro:macro><xacro:m n="100"/>'
                    '</robot>')
    with pytest.raises(DescriptionError, match="MB limit"):
        load_robot(path)


# --------------------------------------------------------------------------- a robot without mass
MASSLESS_ON_WORLD = ('<robot name="massless"><link name="world"/><joint name="fix" type="fixed">'
                     '<parent link="world"/><child link="base"/></joint><link name="base"/></robot>')


def test_a_massless_fixed_robot_has_finite_residuals_and_no_warning(tmp_path):
    """No body carries mass: nothing moves and there is no CoM (pinocchio's centerOfMass divides
    by the zero mass), so every residual is 0, not NaN, and identify writes its spec."""
    import warnings

    from typer.testing import CliRunner

    from morphoid.cli.app import app
    from morphoid.symmetry.identify import identify

    path = tmp_path / "massless.urdf"
    path.write_text(MASSLESS_ON_WORLD)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        group = identify(path)
    assert [e.verification.residuals["com"] for e in group.elements] == [0.0] * group.order
    assert all(np.isfinite(list(e.verification.residuals.values())).all() for e in group.elements)
    result = CliRunner().invoke(app, ["identify", str(path), "-o", str(tmp_path / "massless.symmetry.yaml")])
    assert result.exit_code == 0, result.output
    assert load_spec(tmp_path / "massless.symmetry.yaml").order == group.order


# --------------------------------------------------------------------------- the installed entry point
def _morphoid(*args, cwd):
    exe = shutil.which("morphoid")
    command = [exe] if exe else [sys.executable, "-m", "morphoid.cli.app"]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    return subprocess.run([*command, *args], cwd=cwd, capture_output=True, text=True, timeout=300, env=env)


@pytest.mark.slow
def test_a_5000_link_chain_is_refused_not_a_crash(tmp_path):
    (tmp_path / "chain.urdf").write_text(urdf_factory.chain_text(4999))
    result = _morphoid("identify", "chain.urdf", "-o", "out.yaml", cwd=tmp_path)
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and "chain.urdf" in result.stderr and "limit" in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["chain.urdf"]


@pytest.mark.slow
def test_usage_errors_are_one_line_with_exit_code_2(tmp_path):
    result = _morphoid("identify", "robot.urdf", "--tol", "abc", cwd=tmp_path)
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert result.stderr.startswith("morphoid: error: ") and "--tol" in result.stderr


@pytest.mark.slow
def test_check_still_writes_its_report_when_a_description_is_unreadable(tmp_path):
    urdf_factory.write(tmp_path, "good", urdf_factory.biped())
    (tmp_path / "bad.urdf").write_text("<robot")
    result = _morphoid("check", "good.urdf", "bad.urdf", "--min-order", "1", "--format", "json",
                       "-o", "report.json", cwd=tmp_path)
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and "bad.urdf" in result.stderr
    import json

    report = json.loads((tmp_path / "report.json").read_text())
    assert "bad.urdf" in json.dumps(report) and "good" in json.dumps(report)


# ------------------------------------------------ an element edited consistently-looking
SOLO12 = Path(__file__).resolve().parents[1] / "robot_specs" / "solo12.symmetry.yaml"


def _solo12_edited(tmp_path, edit):
    return _edited(SOLO12, tmp_path, edit)


def _element(doc, name):
    return next(e for e in doc["group"]["elements"] if e["name"] == name)


def test_another_elements_rotation_in_the_yaml_is_refused(tmp_path):
    """s_xz given s_yz's R: orthogonal, schema-valid, hash of the NPZ right, but not the NPZ's R."""
    def edit(doc):
        _element(doc, "s_xz")["R"] = [row[:] for row in _element(doc, "s_yz")["R"]]

    with pytest.raises(SpecError, match="R of element 's_xz' differs"):
        load_spec(_solo12_edited(tmp_path, edit))


def test_a_flipped_sign_in_the_yaml_is_refused(tmp_path):
    def edit(doc):
        sign = _element(doc, "s_xz")["joint_space"]["sign"]
        sign[0] = -sign[0]

    with pytest.raises(SpecError, match="rep_TqQ_js of element 's_xz' differs"):
        load_spec(_solo12_edited(tmp_path, edit))


def test_elements_that_break_the_group_law_are_refused():
    """A YAML whose NPZ was rebuilt from it would agree with it: the Cayley table still catches the edit."""
    import yaml

    from morphoid.io.spec import _check_composition, from_document

    doc = yaml.safe_load(SOLO12.read_text())
    _check_composition(from_document(doc, "as written"), "as written")
    sign = _element(doc, "s_xz")["joint_space"]["sign"]
    sign[0] = -sign[0]
    with pytest.raises(SpecError, match="s_xz .* do not compose"):
        _check_composition(from_document(doc, "edited"), "edited")
    _element(doc, "s_xz")["joint_space"]["sign"][0] *= -1
    _element(doc, "s_xz")["R"] = [row[:] for row in _element(doc, "s_yz")["R"]]
    with pytest.raises(SpecError, match="R do not compose"):
        _check_composition(from_document(doc, "edited"), "edited")


@pytest.mark.slow
def test_every_committed_spec_satisfies_the_group_law():
    for path in sorted(SOLO12.parent.glob("**/*.symmetry.yaml")):
        load_spec(path)
