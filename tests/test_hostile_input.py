"""Hostile input, one mechanism at a time (the fuzz run in test_fuzz.py covers the commands)."""

from __future__ import annotations

import os
import shutil
import signal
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
    from morphoid.io.spec import save_spec

    save_spec(group, folder / "biped.symmetry.yaml")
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
            require(load_arrays(tmp_path / "d.npz"), "q", tmp_path / "d.npz", "--q")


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


def test_output_names_longer_than_the_file_system_takes_are_refused(tmp_path):
    for path in (tmp_path / ("a" * 300 + ".yaml"), tmp_path / ("b" * 256) / "x.yaml", tmp_path / ("\u00e9" * 128)):
        with pytest.raises(OutputError, match="longer than the file system takes"):
            atomic_write(path, "x")
    assert list(tmp_path.iterdir()) == []
    atomic_write(tmp_path / ("c" * 255), "x")  # the limit itself is a valid name


# --------------------------------------------------------------------------- layouts (issue 21)
def _pattern_corpus(seed: int, n: int) -> list[str]:
    """Random patterns of the supported subset: atoms, nested groups, quantifiers, alternation."""
    import random

    rng = random.Random(seed)
    atoms = ["a", "b", "_", ".", "[ab]", "[^a]", r"\d", r"\w", r"\.", "[A-Z_]", "[a-c]", "(a|b)", "(?:ab|a)", "(a|)"]
    quantifiers = ["", "", "*", "+", "?", "{2}", "{1,3}", "{0,}", "*?", "+?"]

    def pattern(depth: int) -> str:
        parts = []
        for _ in range(rng.randint(1, 3)):
            atom = rng.choice(atoms) if depth or rng.random() < 0.7 else f"({pattern(depth + 1)})"
            parts.append(atom + rng.choice(quantifiers))
        text = "".join(parts)
        return f"{text}|{pattern(depth + 1)}" if not depth and rng.random() < 0.2 else text

    return [pattern(0) for _ in range(n)]


def test_layout_patterns_match_as_re_fullmatch_does():
    """The oracle is Python's re: every generated pattern of the subset, on generated names."""
    import random
    import re

    from morphoid.rl.patterns import compile_pattern

    rng = random.Random(3)
    names = ["".join(rng.choice("ab_x1.AZc") for _ in range(rng.randint(0, 6))) for _ in range(40)]
    checked = 0
    for text in _pattern_corpus(8, 200):
        oracle, ours = re.compile(text), compile_pattern(text)
        for name in names:
            assert ours.fullmatch(name) == bool(oracle.fullmatch(name)), (text, name)
            checked += 1
    assert checked == 8000


@pytest.mark.parametrize("text", [r"(a|a)+$", r"(a+)+b", r"(.*a){12}", ".*" * 60 + "b", r"(\w|\d)*_(x+x+)+y"])
def test_backtracking_patterns_finish_on_long_names(text):
    """Patterns that take re exponential or high-polynomial time run once per character here."""
    from morphoid.rl.patterns import compile_pattern

    assert not compile_pattern(text).fullmatch("a" * 3000 + "!")


@pytest.mark.parametrize(("text", "words"), [
    (r"(a)\1", "not supported"), (r"(?=a)a", "look-arounds"), ("a**", "two quantifiers"), ("[z-a]", "not a range"),
    ("x{100}", "counts from 0 to 64"), ("(a", "never closed"), ("a)", "unbalanced"), ("a" * 600, "over the limit"),
    ("(x{64}){64}" * 8, "steps"),
])
def test_unsupported_or_malformed_patterns_are_refused(text, words):
    from morphoid.rl.patterns import PatternError, compile_pattern

    with pytest.raises(PatternError, match=words):
        compile_pattern(text)


def _layout(tmp_path, doc) -> Path:
    import yaml

    path = tmp_path / "layout.yaml"
    path.write_text(doc if isinstance(doc, str) else yaml.safe_dump(doc))
    return path


ORDER = ["j0", "j1"]


@pytest.mark.parametrize(("doc", "words"), [
    ({"joint_order": ORDER, "groups": {"p": [{"term": "h", "rep": "grid", "shape": [20000, 20000], "axes": ["y", "x"]}]}},
     "20000x20000 grid"),
    ({"joint_order": ORDER, "groups": {"p": [{"term": "w", "rep": "R3", "history": 10**9}]}}, "history: 1000000000"),
    ({"joint_order": ORDER, "groups": {"p": {"history": 10**40, "terms": [{"term": "w", "rep": "R3"}]}}},
     "a number this large"),
    ({"joint_order": ORDER, "groups": {"p": [{"term": "i", "rep": "invariant", "size": 2**62}]}}, "size"),
    ({"joint_order": [f"j{k}" for k in range(100_000)], "groups": {"p": [{"term": "w", "rep": "R3"}]}},
     "100000 names"),
    ({"joint_order": ORDER, "groups": {f"g{k}": [{"term": "w", "rep": "R3"}] for k in range(100)}}, "100 groups"),
    ({"joint_order": ORDER, "groups": {"p": [{"term": f"t{k}", "rep": "R3"} for k in range(300)]}}, "300 terms"),
    ({"joint_order": ORDER, "default_joint_pos": {"(j|j)+$": 0.1}, "groups": {"p": [{"term": "w", "rep": "R3"}]}},
     "matches no joint"),
    ({"joint_order": ORDER, "default_joint_pos": {r"(j)\1": 0.1}, "groups": {"p": [{"term": "w", "rep": "R3"}]}},
     "not supported"),
    ("a: " + "[" * 5000 + "]" * 5000, "nested too deeply|not valid YAML"),
    ("history: " + "9" * 5000, "not a YAML text layout"),
])
def test_layout_sizes_are_refused_in_one_line(tmp_path, doc, words):
    from morphoid.errors import LayoutError
    from morphoid.rl.layout import load_layout

    with pytest.raises(LayoutError, match=words) as caught:
        load_layout(_layout(tmp_path, doc))
    assert "\n" not in str(caught.value) and str(caught.value).startswith(str(tmp_path / "layout.yaml"))


def test_a_layout_that_is_no_regular_file_is_refused_without_reading(tmp_path):
    from morphoid.errors import LayoutError
    from morphoid.rl.layout import load_layout

    os.mkfifo(tmp_path / "fifo.yaml")  # reading it would block for ever
    for path in (tmp_path / "fifo.yaml", tmp_path):
        with pytest.raises(LayoutError, match="not a regular file"):
            load_layout(path)


def test_the_group_dimension_limit_is_enforced_when_building_maps(tmp_path):
    from morphoid import SymmetryGroup
    from morphoid.errors import ExportError
    from morphoid.rl.export import build_maps
    from morphoid.rl.layout import parse_layout

    group = SymmetryGroup.load(Path(__file__).resolve().parents[1] / "robot_specs" / "anymal.symmetry.yaml")
    terms = [{"term": "scan", "rep": "grid", "shape": [64, 64], "axes": ["y", "x"]},
             {"term": "w", "rep": "R3", "history": 2}]
    layout = parse_layout({"joint_order": group.robot.joint_names, "groups": {"policy": terms}})
    with pytest.raises(ExportError, match="groups/policy/1 .w.: the group reaches 4102 values"):
        build_maps(group, layout)
    layout = parse_layout({"joint_order": group.robot.joint_names, "groups": {"policy": terms[:1]}})
    maps = build_maps(group, layout)  # 4096 cells: kept as permutations, not 4096 x 4096 matrices
    scan = np.random.default_rng(0).standard_normal((3, 4096))
    flipped = maps.observations["policy"].apply(scan).reshape(maps.group.order, 3, 64, 64)
    for k, element in enumerate(maps.group.elements):  # a reflection of the ground flips the grid's axes
        R = np.asarray(element.R)
        expect = scan.reshape(3, 64, 64)[:, :: int(R[1, 1]), :: int(R[0, 0])]
        np.testing.assert_array_equal(flipped[k], expect)


# --------------------------------------------------------------------------- MorphoSymm configs (issue 21)
JOINTS = [("a", "revolute", 1, 1), ("b", "revolute", 1, 1)]
CONFIG = {"name": "x", "group_label": "C2", "permutation_Q_js": [[1, 0]], "reflection_Q_js": [[-1, -1]],
          "q_zero": [0, 0, 0, 0, 0, 0, 1, 0.5, 0.5]}


def _config_with(**changes) -> dict:
    return {**CONFIG, **changes}


@pytest.mark.parametrize(("changes", "words"), [
    ({"permutation_Q_js": [[float("nan"), 0]]}, r"permutation_Q_js\[0\]\[0\]: nan is not a whole number"),
    ({"permutation_Q_js": [[1e300, 0]]}, r"\[0\]\[0\]: 1e\+300 is not a whole number"),
    ({"permutation_Q_js": [[10**30, 0]]}, "an integer this large is not"),
    ({"permutation_Q_js": [[1.9, 0.2]]}, r"1.9 is not a whole number from 0 to 1 \(an index; a fraction"),
    ({"permutation_Q_js": [[True, 0]]}, "True is not a whole number"),
    ({"reflection_Q_js": [[-1.5, 1]]}, r"reflection_Q_js\[0\]\[0\]: -1.5 is not 1 or -1"),
    ({"q_zero": [0, 0, 0, 0, 0, 0, 1, float("nan"), 0]}, r"q_zero\[7\] = nan: not a finite number"),
    ({"q_zero": [0, 0, 0, 0, 0, 0, 1, 1e300, 0]}, r"q_zero\[7\]"),
    ({"q_zero": [0, 0, 0, 0, 0, 0, 1, "1e999*np.pi", 0]}, r"q_zero\[7\]"),
    ({"group_label": "C" + "9" * 30}, "at most 16"),
    ({"group_label": "C1000000"}, "C1000000: a rotation by 360/n deg moves n identical branches"),
    ({"group_label": "C" + "9" * 6000}, "not a label MorphoSymm knows"),
])
def test_config_numbers_are_refused_not_truncated(changes, words):
    from morphoid.errors import ConfigError
    from morphoid.io.morphosymm import read_config

    with pytest.raises(ConfigError, match=words):
        read_config(_config_with(**changes), "cfg.yaml", JOINTS)


def test_whole_numbers_written_as_floats_read_as_they_are():
    from morphoid.io.morphosymm import read_config

    config = read_config(_config_with(permutation_Q_js=[[1.0, 0.0]], reflection_Q_js=[[-1.0, -1]]), "c.yaml", JOINTS)
    assert config.entries[0].perm.tolist() == [1, 0] and config.entries[0].sign.tolist() == [-1, -1]


def _yaml_file(path: Path, doc: dict) -> Path:
    import yaml

    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.mark.parametrize(("parent", "words"), [
    ("../outside/secret", "not a config name"), ("/abs/outside/secret", "not a config name"),
    ("sub/../../outside/secret", "not a config name"), ("link", "resolves outside the config's folder"),
])
def test_defaults_stay_inside_the_configs_folder_and_echo_nothing(tmp_path, parent, words):
    from morphoid.errors import ConfigError
    from morphoid.io.morphosymm import read_config_document

    secret = _yaml_file(tmp_path / "outside" / "secret.yaml", {"group_label": "TOPSECRET-VALUE"})
    (tmp_path / "cfg").mkdir()
    (tmp_path / "cfg" / "link.yaml").symlink_to(secret)
    path = _yaml_file(tmp_path / "cfg" / "robot.yaml", _config_with(defaults=[parent.replace("/abs", str(tmp_path))]))
    with pytest.raises(ConfigError, match=words) as caught:
        read_config_document(path)
    assert "TOPSECRET" not in str(caught.value)


def test_a_defaults_graph_reads_each_file_once_within_its_limits(tmp_path, monkeypatch):
    """Eight files each naming the next twelve times (12^8 paths): nine reads; a deeper chain is refused."""
    import morphoid.io.morphosymm as morphosymm
    from morphoid.errors import ConfigError

    reads = []
    original = morphosymm._read_yaml_mapping
    monkeypatch.setattr(morphosymm, "_read_yaml_mapping", lambda p: reads.append(p) or original(p))
    for k in range(7):
        _yaml_file(tmp_path / f"f{k}.yaml", {"defaults": [f"f{k + 1}"] * 12, f"key{k}": k})
    _yaml_file(tmp_path / "f7.yaml", {"defaults": ["f0", "top"], "key7": 7})  # cycles back: read once
    top = _yaml_file(tmp_path / "top.yaml", _config_with(defaults=["f0", "_self_"]))
    merged = morphosymm.read_config_document(top)
    assert len(reads) == 9 and all(merged[f"key{k}"] == k for k in range(8)) and merged["group_label"] == "C2"
    for k in range(9, 12):
        _yaml_file(tmp_path / f"g{k}.yaml", {"defaults": [f"g{k + 1}"]})
    _yaml_file(tmp_path / "g8.yaml", {"defaults": ["g9"]})
    _yaml_file(tmp_path / "g12.yaml", {"x": 1})
    for k in range(8):
        _yaml_file(tmp_path / f"g{k}.yaml", {"defaults": [f"g{k + 1}"]})
    with pytest.raises(ConfigError, match="more than 8 levels"):
        morphosymm.read_config_document(_yaml_file(tmp_path / "deep.yaml", _config_with(defaults=["g0"])))


def test_a_config_that_is_no_regular_file_is_refused_without_reading(tmp_path):
    from morphoid.errors import ConfigError
    from morphoid.io.morphosymm import read_config_document

    os.mkfifo(tmp_path / "robot.yaml")
    with pytest.raises(ConfigError, match="not a regular file"):
        read_config_document(tmp_path / "robot.yaml")


# --------------------------------------------------------------------------- -o naming an input (issue 21)
def _cli(argv: list[str]):
    from typer.testing import CliRunner

    from morphoid.cli.app import app

    return CliRunner().invoke(app, argv)


def test_an_output_naming_an_input_is_refused_and_the_input_kept(spec, tmp_path):
    folder = tmp_path / "w"
    shutil.copytree(spec.parent, folder)
    spec = folder / spec.name
    npz = spec.with_suffix(".npz")
    np.savez(folder / "data.npz", q_js=np.zeros((4, 6)))
    np.savez(folder / "traj.npz", q=np.zeros((4, 6)), v=np.zeros((4, 6)), dt=np.array(0.01))
    (folder / "layout.yaml").write_text("joint_order: []\ngroups: {p: [{term: w, rep: R3}]}\n")
    os.link(folder / "biped.urdf", folder / "hard.yaml")  # the same file under another name
    (folder / "sym.yaml").symlink_to(folder / "biped.urdf")
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    cases = [
        (["identify", str(folder / "biped.urdf"), "-o", str(folder / "hard.yaml")], "the description"),
        (["identify", str(folder / "biped.urdf"), "-o", str(folder / "sym.yaml")], "the description"),
        (["check", str(folder / "biped.urdf"), "--spec", str(spec), "-o", str(folder / "biped.urdf")], "the description"),
        (["check", str(folder / "biped.urdf"), "--spec", str(spec), "-o", str(spec)], "the spec"),
        (["augment", str(folder / "data.npz"), "-s", str(spec), "-o", str(folder / "data.npz")], "the dataset"),
        (["augment", str(folder / "data.npz"), "-s", str(spec), "-o", str(npz)], "the spec's NPZ"),
        (["decompose", str(folder / "traj.npz"), "--spec", str(spec), "-o", str(folder / "traj.npz")], "the trajectory"),
        (["decompose", str(folder / "traj.npz"), "--spec", str(spec), "-o", str(npz)], "the spec's NPZ"),
        (["export", str(spec), "--to", "isaaclab", "--layout", str(folder / "layout.yaml"), "-o",
          str(folder / "layout.py")], None),  # not an input: refused for its suffix only if wrong
        (["export", str(spec), "--to", "index-map", "--layout", str(folder / "layout.yaml"), "-o",
          str(folder / "layout.json")], None),
        (["export", str(spec), "--to", "morphosymm", "-o", str(spec)], "the spec"),
    ]
    (folder / "layout.json").symlink_to(folder / "layout.yaml")
    (folder / "layout.py").symlink_to(folder / "layout.yaml")
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    for argv, role in cases:
        result = _cli(argv)
        assert result.exit_code == 2, (argv, result.output)
        assert (role or "the layout") in result.output and "this command reads" in result.output, result.output
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before


# --------------------------------------------------------------------------- signals (issue 21)
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_a_terminated_augment_leaves_no_temporary_file(spec, tmp_path, signum):
    """A real augment process, signalled while its temporary file grows: exit 128 + n, nothing left."""
    import time

    folder = tmp_path / "w"
    shutil.copytree(spec.parent, folder)
    rng = np.random.default_rng(0)
    np.savez(folder / "data.npz", q_js=rng.normal(size=(40_000, 6)), v_js=rng.normal(size=(40_000, 6)))
    before = sorted(p.name for p in folder.iterdir())
    child = subprocess.Popen([sys.executable, "-m", "morphoid", "augment", "data.npz", "-s", spec.name,
                              "-o", "out.npz", "--chunk", "1"], cwd=folder,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while not list(folder.glob(".out.npz.*.tmp")) and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert child.poll() is None, "augment ended before its temporary file appeared: make the data larger"
    child.send_signal(signum)
    _, err = child.communicate(timeout=120)
    assert child.returncode == 128 + signum, err
    assert sorted(p.name for p in folder.iterdir()) == before, err
