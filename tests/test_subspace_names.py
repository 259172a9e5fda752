"""``basis`` and ``show --modes`` name the isotypic subspaces of TqQ_js as ``decompose`` does.

The world reading (``harmonic.readings``: how the feet move) is the name; the symmetry pattern
(``reps.modes``) stays beside it (``symmetry_pattern`` in JSON). Representations that are not the
joint space keep their symmetry patterns.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.harmonic.decompose import decompose_trajectory
from morphoid.harmonic.readings import subspace_readings
from morphoid.io.spec import matching_robot
from morphoid.reps.modes import describe_modes
from morphoid.symmetry.group import SymmetryGroup

ROOT = Path(__file__).resolve().parents[1]
SPECS = {name: ROOT / "robot_specs" / f"{name}.symmetry.yaml" for name in ("solo12", "bolt", "anymal")}
runner = CliRunner()


@pytest.mark.parametrize("name", sorted(SPECS))
def test_basis_names_are_decomposes(name, tmp_path):
    spec = SPECS[name]
    group = SymmetryGroup.load(spec)
    robot = matching_robot(group, None)
    rng = np.random.default_rng(2)
    analysis = decompose_trajectory(group, robot, q=rng.uniform(-1, 1, (20, robot.n_js)),
                                    v=rng.normal(size=(20, robot.n_js)), dt=0.01)
    result = runner.invoke(app, ["basis", str(spec), "--format", "json"])
    assert result.exit_code == 0, result.output
    rows = json.loads(result.stdout)["subspaces"]
    assert [r["description"] for r in rows] == list(analysis.descriptions)
    assert [r["symmetry_pattern"] for r in rows] == list(analysis.technical)
    assert [r["world_motion"] for r in rows] == [dict(r.axes) for r in analysis.readings]
    table = runner.invoke(app, ["basis", str(spec)])
    assert table.exit_code == 0
    flat = " ".join(table.output.replace("│", " ").split())
    for words in (*analysis.technical, "what the robot does (world) / symmetry pattern"):
        assert all(w in flat for w in words.split()), words
    assert "first line: how the branch ends (feet) move in the world" in table.output


def test_other_representations_keep_their_symmetry_patterns():
    result = runner.invoke(app, ["basis", str(SPECS["solo12"]), "--rep", "legs*R3", "--format", "json"])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["descriptions"] == "symmetry pattern"
    assert all(r["description"] == r["symmetry_pattern"] and "world_motion" not in r for r in doc["subspaces"])
    joint = json.loads(runner.invoke(app, ["basis", str(SPECS["solo12"]), "--rep", "Q_js", "--format", "json"]).stdout)
    assert joint["descriptions"] == "world motion of the branch ends"  # Q_js's linear part is TqQ_js


def test_show_modes_panels_are_named_by_the_world_reading(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    from morphoid.show import scene

    drawn = []
    monkeypatch.setattr(scene, "render", lambda picture, path: drawn.append(picture) or Path(path))
    result = runner.invoke(app, ["show", str(SPECS["solo12"]), "--modes", "-o", str(tmp_path / "modes.png")])
    assert result.exit_code == 0, result.output
    group = SymmetryGroup.load(SPECS["solo12"])
    robot = matching_robot(group, None)
    readings = subspace_readings(group, robot)
    rep = group.rep("TqQ_js")
    technical = [m.summary for m in describe_modes(group, rep, rep.isotypic_decomposition())]
    (picture,) = drawn
    for panel, reading, pattern in zip(picture.panels, readings, technical, strict=True):
        assert " ".join(panel.subtitle.split()) == reading.summary  # fits in three lines
        assert reading.summary != pattern and reading.technical == pattern
    assert "diagonal pairs in phase (trot-like)" in picture.panels[1].subtitle.replace("\n", " ")
