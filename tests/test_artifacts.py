"""SPEC.npz: written beside SPEC.yaml, referenced by name and sha256, loaded without pickles.

Oracles: the arrays read back from the file (not the code's objects) must form an orthogonal
representation with a valid isotypic basis; the YAML round-trips through SymmetryGroup; any
change to the NPZ's bytes is caught by the hash.
"""

from __future__ import annotations

import hashlib
import io
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

import morphoid
from morphoid.cli.app import app
from morphoid.errors import MorphoidError
from morphoid.io.arrays import npz_bytes
from morphoid.io.artifacts import ARTIFACT_KEY, ArtifactError, artifact_arrays, load_artifacts
from morphoid.io.spec import save_spec

DECOMPOSITION_TOL = 1e-10
EXACT = 1e-12
ROOT = Path(__file__).resolve().parents[1]
SPECS = sorted((ROOT / "robot_specs").glob("*.symmetry.yaml"))
WITH_NPZ = [p for p in SPECS if f"\n  {ARTIFACT_KEY}:" in p.read_text()]  # YAML references one


@pytest.fixture()
def solo_spec(tmp_path, solo12_group):
    yaml_path = tmp_path / "solo12.symmetry.yaml"
    return save_spec(solo12_group, yaml_path), yaml_path


def check_arrays(arrays: dict, atol: float = DECOMPOSITION_TOL) -> None:
    """Validate the file's own arrays: homomorphism, orthogonal T, block-diagonal blocks."""
    table = arrays["cayley"]
    for name in ("Q_js", "TqQ_js"):
        rep, T, dims = arrays[f"rep_{name}"], arrays[f"T_{name}"], arrays[f"dims_{name}"]
        assert np.abs(rep[table] - np.einsum("gij,hjk->ghik", rep, rep)).max(initial=0) < atol
        assert np.abs(T @ T.T - np.eye(len(T))).max(initial=0) < atol
        stops = np.cumsum(dims)
        in_basis = T @ rep @ T.T
        for start, stop in zip(stops - dims, stops):
            in_basis[:, start:stop, start:stop] = 0.0
        assert np.abs(in_basis).max(initial=0) < atol
        assert int(dims.sum()) == rep.shape[1] == len(arrays[f"coordinates_{name}"])
        assert len(arrays[f"irreps_{name}"]) == len(dims) == len(arrays[f"descriptions_{name}"])


def test_save_puts_the_npz_beside_the_yaml(solo_spec):
    group, yaml_path = solo_spec
    npz_path = yaml_path.with_name("solo12.symmetry.npz")
    assert sorted(p.name for p in yaml_path.parent.iterdir()) == [npz_path.name, yaml_path.name]
    entry = yaml.safe_load(yaml_path.read_text())["artifacts"][ARTIFACT_KEY]
    assert entry == {"file": npz_path.name,
                     "sha256": hashlib.sha256(npz_path.read_bytes()).hexdigest()}
    assert group.artifacts[ARTIFACT_KEY] == entry
    assert morphoid.SymmetryGroup.load(yaml_path).artifacts == group.artifacts


def test_npz_holds_the_issue_arrays_and_they_validate(solo_spec):
    group, yaml_path = solo_spec
    arrays = load_artifacts(yaml_path)
    n, order = 12, group.order
    assert arrays["rep_Q_js"].shape == arrays["rep_TqQ_js"].shape == (order, n, n)
    assert arrays["offset_Q_js"].shape == (order, n)
    assert arrays["T_TqQ_js"].shape == (n, n) and arrays["dims_TqQ_js"].tolist() == [3, 3, 3, 3]
    assert list(arrays["element_names"]) == group.names
    for g, e in enumerate(group.elements):  # order of group.elements, spec conventions
        v = np.arange(n, dtype=float)
        assert np.array_equal(arrays["rep_TqQ_js"][g] @ v, e.action.sign * v[e.action.perm])
        turns = (arrays["offset_Q_js"][g] - e.action.offset) / (2 * np.pi)  # angles: modulo 2 pi
        assert np.allclose(turns, np.round(turns), atol=1e-12)
    check_arrays(arrays)
    assert list(arrays["irreps_TqQ_js"]) == ["A4", "A5", "A6", "A7"]
    assert "all legs synchronized" in list(arrays["descriptions_TqQ_js"])
    for name, dim in zip(arrays["irrep_names"], arrays["irrep_dims"]):
        assert arrays[f"irrep_{name}"].shape == (order, dim, dim)


def test_npz_arrays_load_without_pickle(solo_spec):
    _, yaml_path = solo_spec
    with np.load(yaml_path.with_suffix(".npz"), allow_pickle=False) as archive:
        assert all(archive[name].dtype != object for name in archive.files)


def test_npz_bytes_are_reproducible(solo12_group, tmp_path):
    first = npz_bytes(artifact_arrays(solo12_group))
    assert first == npz_bytes(artifact_arrays(solo12_group))
    again = save_spec(solo12_group, tmp_path / "again.yaml")
    assert again.artifacts[ARTIFACT_KEY]["sha256"] == hashlib.sha256(first).hexdigest()


def test_round_trip_through_the_yaml_alone(solo_spec, tmp_path):
    """A group loaded from YAML (no pinocchio model) writes the same NPZ."""
    group, yaml_path = solo_spec
    loaded = morphoid.SymmetryGroup.load(yaml_path)
    assert loaded.pinocchio_robot is None
    rewritten = save_spec(loaded, tmp_path / "copy" / "solo12.symmetry.yaml")
    assert rewritten.artifacts[ARTIFACT_KEY]["sha256"] == group.artifacts[ARTIFACT_KEY]["sha256"]


def test_a_tampered_npz_is_refused(solo_spec):
    _, yaml_path = solo_spec
    npz_path = yaml_path.with_suffix(".npz")
    arrays = dict(np.load(npz_path, allow_pickle=False))
    arrays["T_TqQ_js"] = arrays["T_TqQ_js"][::-1]
    np.savez(npz_path, **arrays)
    with pytest.raises(ArtifactError) as error:
        load_artifacts(yaml_path)
    message = str(error.value)
    assert isinstance(error.value, MorphoidError) and "\n" not in message
    assert "sha256" in message and npz_path.name in message and "morphoid identify" in message


def test_a_pickled_npz_is_refused_even_with_a_matching_hash(solo_spec):
    _, yaml_path = solo_spec
    npz_path = yaml_path.with_suffix(".npz")
    buffer = io.BytesIO()
    np.savez(buffer, evil=np.array([{"a": 1}], dtype=object))
    npz_path.write_bytes(buffer.getvalue())
    doc = yaml.safe_load(yaml_path.read_text())
    doc["artifacts"][ARTIFACT_KEY]["sha256"] = hashlib.sha256(buffer.getvalue()).hexdigest()
    yaml_path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ArtifactError, match="not an NPZ of plain arrays"):
        load_artifacts(yaml_path)


def test_missing_npz_or_entry_is_a_clear_error(solo_spec, tmp_path):
    _, yaml_path = solo_spec
    bare = tmp_path / "bare.yaml"
    doc = yaml.safe_load(yaml_path.read_text())
    del doc["artifacts"]  # a YAML-only spec, as a Python save wrote before the NPZ came with it
    bare.write_text(yaml.safe_dump(doc))
    with pytest.raises(ArtifactError, match=f"no artifacts.{ARTIFACT_KEY} entry"):
        load_artifacts(bare)
    yaml_path.with_suffix(".npz").unlink()
    with pytest.raises(ArtifactError, match="cannot read the NPZ"):
        load_artifacts(yaml_path)


def test_identify_writes_the_npz(tmp_path):
    out = tmp_path / "bolt.symmetry.yaml"
    result = CliRunner().invoke(app, ["identify", "bolt", "-o", str(out)])
    assert result.exit_code == 0, result.output
    arrays = load_artifacts(out)
    check_arrays(arrays)
    assert list(arrays["descriptions_TqQ_js"]) == ["left and right legs synchronized",
                                                   "left and right legs in anti-phase"]


@pytest.mark.slow
@pytest.mark.skipif(not WITH_NPZ, reason="no robot_specs/*.symmetry.npz yet")
@pytest.mark.parametrize("path", WITH_NPZ, ids=[p.name.split(".")[0] for p in WITH_NPZ])
def test_every_committed_npz_matches_its_spec(path):
    arrays = load_artifacts(path)
    check_arrays(arrays)
    group = morphoid.SymmetryGroup.load(path)
    for name in ("Q_js", "TqQ_js"):
        assert np.abs(arrays[f"rep_{name}"] - group.rep(name).matrices).max(initial=0) < EXACT
