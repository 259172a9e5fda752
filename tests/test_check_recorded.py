"""The check of an unchanged description (issue 26): the recorded verification stands, and says so.

A URDF or xacro whose expanded text has the sha256 its unedited spec records (``document_sha256``
matches the spec's content), checked by the morphoid version that wrote it, with the spec's own
settings, is not identified again. The oracle is the full check (``recheck=True``): the same
verdict, group and elements. Anything else — another text, an edited spec, another version,
another tolerance — is identified again.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import urdf_factory
import yaml
from markers import slow_after
from typer.testing import CliRunner

import morphoid.check.gate as gate
from morphoid._version import GENERATOR
from morphoid.check.gate import check_robot
from morphoid.cli.app import app
from morphoid.io.spec import document_sha256, to_document
from morphoid.symmetry.group import UNVERIFIED, SymmetryGroup
from morphoid.symmetry.identify import identify

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
runner = CliRunner()


@pytest.mark.parametrize("name", slow_after(["solo12", "ur5", "talos", "anymal", "bolt", "hyq", "a1"], fast=2))
def test_an_unchanged_bundled_robot_passes_on_its_record_as_the_full_check_does(name):
    recorded = check_robot(name, SPECS / f"{name}.symmetry.yaml")
    full = check_robot(name, SPECS / f"{name}.symmetry.yaml", recheck=True)
    assert recorded.recorded and not full.recorded
    assert recorded.holds == full.holds and recorded.findings == full.findings == ()
    assert (recorded.label, recorded.order, recorded.point_group, recorded.tol, recorded.path) == (
        full.label, full.order, full.point_group, full.tol, full.path)
    assert [(e.name, e.status, e.recorded_worst) for e in recorded.elements] == [
        (e.name, e.status, e.recorded_worst) for e in full.elements]


def test_the_digest_reads_back_as_written_for_every_committed_spec():
    """The spec writer's digest is the reader's: committed specs load as unedited, by this version."""
    paths = sorted(SPECS.rglob("*.symmetry.yaml"))
    assert paths and all(SymmetryGroup.load(p).written_by == GENERATOR for p in paths)


@pytest.fixture
def biped_pair(tmp_path):
    path = urdf_factory.write(tmp_path, "biped", urdf_factory.biped(pelvis_com_y=1e-3))
    group = identify(path)
    group.save(tmp_path / "biped.symmetry.yaml")
    return path, tmp_path / "biped.symmetry.yaml"


def test_anything_but_an_unchanged_pair_is_identified_again(biped_pair, tmp_path, monkeypatch):
    path, spec_path = biped_pair
    assert check_robot(path, spec_path).recorded
    assert not check_robot(path, spec_path, tol=0.05).recorded  # not the recorded tolerance
    assert not check_robot(path, spec_path, samples=16).recorded
    assert not check_robot(path, spec_path, geometry=True).recorded
    path.write_text(path.read_text() + "<!-- reviewed -->\n")  # another text: another sha256
    assert not check_robot(path, spec_path).recorded
    path.write_text(path.read_text().replace("<!-- reviewed -->\n", ""))
    assert check_robot(path, spec_path).recorded
    monkeypatch.setattr(gate, "GENERATOR", "morphoid 99.0")  # another morphoid
    assert not check_robot(path, spec_path).recorded


def test_an_edited_spec_is_checked_in_full_and_the_edit_found(biped_pair):
    """A recorded fingerprint lowered by hand no longer matches the digest: the regression shows."""
    path, spec_path = biped_pair
    doc = yaml.safe_load(spec_path.read_text())
    element = doc["group"]["elements"][1]
    pair, values = next((k, v) for k, v in element["link_residuals"].items() if any(v))
    element["link_residuals"][pair] = [0.0] * len(values)
    spec_path.write_text(yaml.safe_dump(doc, sort_keys=False))
    assert SymmetryGroup.load(spec_path).written_by == UNVERIFIED
    result = check_robot(path, spec_path)
    assert not result.recorded and not result.holds
    assert {f.rule.name for f in result.errors} == {"asymmetry-increased"}


@pytest.mark.parametrize("edit", ["drop the digest", "a key JSON cannot write", "load and save"])
def test_an_edited_spec_never_passes_on_its_record(biped_pair, edit):
    """No digest, a digest that cannot be computed, or a library re-save of an edited spec: re-identified."""
    path, spec_path = biped_pair
    doc = yaml.safe_load(spec_path.read_text())
    doc["identification"]["tol"] = 1e-6  # an edit that a full check finds (every element breaks it)
    edited = spec_path.parent / "edited.symmetry.yaml"  # beside the NPZ its artifacts name
    if edit == "drop the digest":
        del doc["document_sha256"]
    elif edit == "a key JSON cannot write":
        doc["group"]["elements"][0]["residuals"][1] = 0.0
    edited.write_text(yaml.safe_dump(doc, sort_keys=False))
    if edit == "load and save":
        SymmetryGroup.load(edited).save(edited)
    assert SymmetryGroup.load(edited).written_by == UNVERIFIED
    assert not check_robot(path, edited).recorded


def test_the_document_digest_leaves_out_itself_and_the_npz_entry(biped_pair):
    _, spec_path = biped_pair
    doc = yaml.safe_load(spec_path.read_text())
    assert doc["document_sha256"] == document_sha256(doc) == document_sha256(
        {**doc, "artifacts": {}, "document_sha256": "0" * 64})
    assert document_sha256({**doc, "generator": "morphoid 99.0"}) != doc["document_sha256"]
    assert to_document(SymmetryGroup.load(spec_path))["document_sha256"] == doc["document_sha256"]


def test_the_command_says_which_descriptions_passed_on_their_record(biped_pair):
    path, spec_path = biped_pair
    recorded = runner.invoke(app, ["check", str(path), "--spec", str(spec_path)])
    assert recorded.exit_code == 0, recorded.output
    assert "not identified again" in recorded.output and "--recheck" in recorded.output
    full = runner.invoke(app, ["check", str(path), "--spec", str(spec_path), "--recheck"])
    assert full.exit_code == 0 and "not identified again" not in full.output
    report = runner.invoke(app, ["check", str(path), "--spec", str(spec_path), "--format", "json"])
    assert '"recorded": true' in report.output
