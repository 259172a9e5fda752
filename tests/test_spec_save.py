"""One save, one load: ``SymmetryGroup.save`` writes SPEC.npz and SPEC.yaml as one transaction (issues 21, 22).

Oracles: the committed pairs, written by ``tools/robot_specs.py`` (a loaded spec saved elsewhere
must give the same NPZ bytes and the same YAML but for the NPZ's file name); the group a fresh
identification returns (its saved pair loads back to the same document); and the old files'
bytes, which a failed write (the kernel's ENOSPC from /dev/full, its per-file size limit, a
refused rename, Ctrl-C) must leave as they were, with no temporary file behind.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import morphoid
import morphoid.io.atomic as atomic
import morphoid.io.spec as spec_io
from morphoid.cli.app import app
from morphoid.errors import OutputError, SpecError
from morphoid.io.spec import to_document
from morphoid.symmetry.group import SymmetryGroup
from tests.markers import slow_after

ROOT = Path(__file__).resolve().parents[1]
COMMITTED = sorted((ROOT / "robot_specs").rglob("*.symmetry.yaml"))
# fast: a floating base with branches, a fixed base, an MJCF spec with ball joints; the rest slow
FIRST = ["solo12.symmetry.yaml", "ur5.symmetry.yaml", "cassie.symmetry.yaml"]
ORDERED = sorted(COMMITTED, key=lambda p: (p.name not in FIRST, FIRST.index(p.name) if p.name in FIRST else 0,
                                           str(p)))


def _npz_entry_text(yaml_path: Path) -> str:
    return f"{{file: {yaml_path.with_suffix('.npz').name},"


def _pair(yaml_path: Path) -> tuple[bytes, bytes]:
    return yaml_path.read_bytes(), yaml_path.with_suffix(".npz").read_bytes()


@pytest.mark.parametrize("path", slow_after(ORDERED, fast=3),
                         ids=[str(p.relative_to(ROOT / "robot_specs")).split(".")[0] for p in ORDERED])
def test_a_loaded_spec_saves_the_same_pair(path, tmp_path):
    """``SymmetryGroup.load(A).save(B)``: B's NPZ is A's to the byte, B's YAML names it, B loads back."""
    group = SymmetryGroup.load(path)
    copy = tmp_path / "copy.symmetry.yaml"
    assert group.save(copy) == copy
    assert sorted(p.name for p in tmp_path.iterdir()) == ["copy.symmetry.npz", "copy.symmetry.yaml"]
    assert copy.with_suffix(".npz").read_bytes() == path.with_suffix(".npz").read_bytes()
    assert _npz_entry_text(path) in path.read_text()
    assert copy.read_text() == path.read_text().replace(_npz_entry_text(path), _npz_entry_text(copy))
    again = SymmetryGroup.load(copy)
    assert to_document(again) == {**to_document(group), "artifacts": again.artifacts}


@pytest.fixture(scope="module")
def bolt_group():
    return morphoid.identify("bolt")


def test_a_freshly_identified_robot_saves_a_pair_that_loads_back(bolt_group, tmp_path):
    out = bolt_group.save(tmp_path / "bolt.symmetry.yaml")
    assert out.with_suffix(".npz").is_file()  # identify("bolt").save(path) wrote no NPZ before
    loaded = SymmetryGroup.load(out)
    assert to_document(loaded) == {**to_document(bolt_group), "artifacts": loaded.artifacts}
    assert loaded.artifacts["representations"]["file"] == "bolt.symmetry.npz"


def test_the_command_writes_what_the_library_saves(bolt_group, tmp_path):
    (tmp_path / "cli").mkdir()
    (tmp_path / "py").mkdir()
    result = CliRunner().invoke(app, ["identify", "bolt", "-o", str(tmp_path / "cli" / "bolt.symmetry.yaml")])
    assert result.exit_code == 0, result.output
    bolt_group.save(tmp_path / "py" / "bolt.symmetry.yaml")
    assert _pair(tmp_path / "cli" / "bolt.symmetry.yaml") == _pair(tmp_path / "py" / "bolt.symmetry.yaml")


@pytest.fixture()
def old_pair(tmp_path):
    """A committed pair saved to tmp_path/spec.symmetry.yaml, and its bytes."""
    path = SymmetryGroup.load(ROOT / "robot_specs" / "solo12.symmetry.yaml").save(tmp_path / "spec.symmetry.yaml")
    return path, _pair(path)


@pytest.fixture(scope="module")
def other_group():
    """What a save over the old pair would write: another robot's spec."""
    return SymmetryGroup.load(ROOT / "robot_specs" / "anymal.symmetry.yaml")


def _assert_untouched(path: Path, before: tuple[bytes, bytes]) -> None:
    assert _pair(path) == before
    assert sorted(p.name for p in path.parent.iterdir()) == [path.with_suffix(".npz").name, path.name]
    SymmetryGroup.load(path)


def _full_disk_for(suffix: str, monkeypatch) -> None:
    """Writes of the temporary file for ``suffix`` go to /dev/full (ENOSPC from the kernel)."""
    temporary = atomic._temporary

    def full(path, where):
        fd, name = temporary(path, where)
        if path.suffix == suffix:
            os.close(fd)
            fd = os.open("/dev/full", os.O_WRONLY)
        return fd, name

    monkeypatch.setattr(atomic, "_temporary", full)


@pytest.mark.parametrize("suffix", [".yaml", ".npz"])
def test_a_full_disk_leaves_the_old_pair(old_pair, other_group, suffix, monkeypatch):
    path, before = old_pair
    _full_disk_for(suffix, monkeypatch)
    with pytest.raises(OutputError, match="cannot be written .No space left on device.; free space"):
        other_group.save(path)
    _assert_untouched(path, before)


def test_a_failed_rename_puts_the_replaced_npz_back(old_pair, other_group, monkeypatch):
    path, before = old_pair
    replace = os.replace

    def refuse_yaml(src, dst):
        if Path(dst) == path:
            raise OSError(28, "No space left on device")
        replace(src, dst)

    monkeypatch.setattr(atomic.os, "replace", refuse_yaml)
    with pytest.raises(OutputError, match="cannot be written"):
        other_group.save(path)
    monkeypatch.undo()
    _assert_untouched(path, before)


def test_ctrl_c_while_writing_leaves_the_old_pair(old_pair, other_group, monkeypatch):
    path, before = old_pair
    publishable = atomic._publishable

    def interrupt_on_yaml(tmp):
        if ".yaml." in tmp:
            raise KeyboardInterrupt
        publishable(tmp)

    monkeypatch.setattr(atomic, "_publishable", interrupt_on_yaml)
    with pytest.raises(KeyboardInterrupt):
        other_group.save(path)
    _assert_untouched(path, before)


def test_a_refused_spec_writes_neither_file(old_pair, other_group, monkeypatch):
    import morphoid.io.spec as spec

    path, before = old_pair

    def invalid(group, where):
        raise SpecError(f"{where}: invalid")

    monkeypatch.setattr(spec, "spec_text", invalid)
    with pytest.raises(SpecError):
        other_group.save(path)
    _assert_untouched(path, before)


def test_a_file_size_limit_leaves_the_old_pair(old_pair):
    """The kernel refuses bolt's YAML (RLIMIT_FSIZE between its NPZ's size and its YAML's): EFBIG, exit 2."""
    path, before = old_pair
    new = ROOT / "robot_specs" / "bolt.symmetry.yaml"  # what identify bolt writes: NPZ 6 kB, YAML 17 kB
    limit = (new.stat().st_size + new.with_suffix(".npz").stat().st_size) // 2
    assert new.with_suffix(".npz").stat().st_size < limit < new.stat().st_size
    script = (
        "import resource, signal, sys\n"
        "signal.signal(signal.SIGXFSZ, signal.SIG_IGN)\n"
        f"resource.setrlimit(resource.RLIMIT_FSIZE, ({limit}, {limit}))\n"
        "from morphoid.cli.app import main\n"
        "sys.argv = ['morphoid', 'identify', 'bolt', '-o', sys.argv[1]]\n"
        "main()\n"
    )
    done = subprocess.run([sys.executable, "-c", script, str(path)], capture_output=True, text=True,
                          cwd=ROOT, timeout=300)
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and "File too large" in done.stderr and str(path) in done.stderr
    _assert_untouched(path, before)


# ----------------------------------------------------------------------------- libyaml's emitter
needs_libyaml = pytest.mark.skipif(spec_io._C_DUMPER is None, reason="PyYAML built without libyaml")


@needs_libyaml
def test_libyaml_writes_the_committed_bytes_of_every_spec(monkeypatch):
    """The oracle: PyYAML's pure-Python emitter, which wrote the committed specs."""
    import yaml

    for path in COMMITTED:
        text = path.read_text()
        doc = yaml.load(text, Loader=yaml.CSafeLoader)
        assert spec_io._writes_alike(doc), path.name  # so the C emitter writes it
        fast = spec_io.dump_yaml(doc)
        with monkeypatch.context() as m:
            m.setattr(spec_io, "_C_DUMPER", None)
            assert spec_io.dump_yaml(doc) == fast == text, path.name


_ASCII_TEXT = st.text(alphabet=st.characters(min_codepoint=0x20, max_codepoint=0x7E), max_size=160)


@needs_libyaml
@settings(max_examples=200, deadline=None)
@given(names=st.lists(_ASCII_TEXT, min_size=1, max_size=4), numbers=st.lists(st.floats(), max_size=5),
       allow_unicode=st.booleans())
def test_libyaml_and_pyyaml_write_the_same_bytes_for_printable_ascii(names, numbers, allow_unicode):
    """Quotes, colons, hashes, leading dashes, long words: the strings a spec may hold, any length."""
    doc = {"robot": {"name": names[0], "source": names[-1], "length_scale": 1.0}, "links": dict.fromkeys(names, 1.0),
           "joints": [{"name": n, "type": "revolute", "nq": 1, "nv": 1} for n in names],
           "rejected": [{"name": n, "reason": " ".join(names * 3), "residuals": dict.fromkeys(names, 0.5),
                         "R": [numbers, [1.0, 0.0]]} for n in names],
           "warnings": names}
    fast = spec_io.dump_yaml(doc, allow_unicode=allow_unicode)
    spec_io_c, spec_io._C_DUMPER = spec_io._C_DUMPER, None
    try:
        assert spec_io.dump_yaml(doc, allow_unicode=allow_unicode) == fast
    finally:
        spec_io._C_DUMPER = spec_io_c


def test_a_document_libyaml_writes_otherwise_keeps_the_python_emitter():
    assert spec_io._writes_alike({"a": ["b c", {"d": 1.5}]})
    assert not spec_io._writes_alike({"a": ["caf\u00e9"]}) and not spec_io._writes_alike({"line\nbreak": 1})
    assert not spec_io._writes_alike(["tab\there"]) and not spec_io._writes_alike({"": 1})
    assert spec_io._writes_alike({"k" * 100: 1}) and not spec_io._writes_alike({"k" * 101: 1})


def test_a_spec_with_number_and_word_keys_in_one_mapping_is_one_error(tmp_path):
    # the schema's errors are sorted by where they are: a path of ints and strs must not crash the sort
    import shutil

    import yaml

    from morphoid.errors import SpecError
    from morphoid.symmetry.group import SymmetryGroup

    source = Path(__file__).resolve().parents[1] / "robot_specs" / "solo12.symmetry.yaml"
    shutil.copy(source.with_suffix(".npz"), tmp_path / "solo12.symmetry.npz")
    doc = yaml.safe_load(source.read_text())
    doc["group"]["elements"][0]["residuals"].update({1: "bad", "zz": "bad"})
    (tmp_path / "solo12.symmetry.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(SpecError):
        SymmetryGroup.load(tmp_path / "solo12.symmetry.yaml")
