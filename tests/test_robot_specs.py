"""robot_specs/ is generated: a fresh identification of every bundled robot must match it."""

import importlib.util
from pathlib import Path

import pytest
import yaml

from morphoid.io.spec import to_document
from morphoid.robot.bundled import bundled_robots
from morphoid.symmetry.group import SymmetryGroup

pytestmark = pytest.mark.slow  # identifies every bundled robot afresh

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("robot_specs_tool", ROOT / "tools" / "robot_specs.py")
tool = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(tool)


@pytest.mark.parametrize("name", sorted(bundled_robots()))
def test_committed_spec_matches_a_fresh_run(name, identified):
    path = ROOT / "robot_specs" / f"{name}.symmetry.yaml"
    assert path.exists(), f"run: python tools/robot_specs.py (no spec for {name})"
    problems = tool.drift(yaml.safe_load(path.read_text()), to_document(identified(name)))
    assert not problems, f"{name} drifted ({len(problems)}): {problems[:3]}; regenerate: python tools/robot_specs.py"


@pytest.mark.parametrize("path", sorted((ROOT / "robot_specs").glob("*.symmetry.yaml")), ids=lambda p: p.stem)
def test_committed_spec_loads_and_round_trips(path, tmp_path):
    group = SymmetryGroup.load(path)
    copy = tmp_path / path.name
    group.save(copy)
    assert yaml.safe_load(copy.read_text()) == yaml.safe_load(path.read_text())


def test_drift_is_detected():
    doc = yaml.safe_load((ROOT / "robot_specs" / "solo12.symmetry.yaml").read_text())
    changed = yaml.safe_load((ROOT / "robot_specs" / "solo12.symmetry.yaml").read_text())
    changed["group"]["elements"][1]["joint_space"]["sign"][0] *= -1
    changed["group"]["elements"][1]["residuals"]["com"] *= 1.01  # within the residual tolerance
    problems = tool.drift(doc, changed)
    assert len(problems) == 1 and "joint_space/sign/0" in problems[0]
