"""No name runs code: the generated RL module and the MorphoSymm YAML under hostile names (issue 21).

Names reach generated files from a description (robot, joints), a hand-edited spec (robot.name,
element names) and a layout (joint_order, term and group names) and the paths of both. Each
case here gives every one of those a name generated from pieces that end a Python string,
docstring or comment, or a YAML comment (quotes, triple quotes, backslashes, ``\\N``, newlines,
NULs, U+2028, U+0085, non-ASCII) around a payload that creates a file. The oracle is the
interpreter: the module is imported in a fresh subprocess in an empty folder, which must stay
empty, and its maps must equal the library's reference ``GroupMap.apply``; the YAML read back by
``yaml.safe_load`` must be exactly the document written (no injected key).
"""

from __future__ import annotations

import dataclasses
import json
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from morphoid import SymmetryGroup
from morphoid.cli.app import app
from morphoid.io.morphosymm import write_morphosymm
from morphoid.rl.export import build_maps
from morphoid.rl.isaaclab import index_map_document, isaaclab_module
from morphoid.rl.layout import parse_layout

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
PAYLOAD = "__import__('pathlib').Path('PWNED').touch()"  # no comma: element selections split on commas
PIECES = ('"""', "'''", '"', "'", "\\", "\\N", "\\N{", "\\x", "\n", "\r\n", "\x00", "\u00e9", "\u540d",
          "\u2028", "\x85", "#", "{}", "${robot.name}", "\t", "\x1b[31m", "*/", "\\u12", "f'{1}'")
CASES = 12
runner = CliRunner()


def hostile_name(rng: random.Random, k: int) -> str:
    """A name with 1 to 4 string-ending pieces around the payload on its own line."""
    pieces = [rng.choice(PIECES) for _ in range(rng.randint(1, 4))]
    pieces.insert(rng.randint(0, len(pieces)), f"\n{PAYLOAD}\n")
    return f"n{k}" + "".join(pieces) + "z"


def renamed_group(group: SymmetryGroup, rng: random.Random, k: int) -> SymmetryGroup:
    """The group with a hostile robot name, joint names and non-identity element names."""
    joints = tuple(j._replace(name=hostile_name(rng, 100 * k + i)) for i, j in enumerate(group.robot.joints))
    robot = dataclasses.replace(group.robot, name=hostile_name(rng, 100 * k + 99), joints=joints)
    elements = (group.elements[0], *(dataclasses.replace(e, name=hostile_name(rng, 100 * k + 50 + i))
                                     for i, e in enumerate(group.elements[1:])))
    renamed = dict(zip(group.names, (e.name for e in elements), strict=True))
    branches = {renamed[name]: value for name, value in group.branch_permutations.items()}
    return dataclasses.replace(group, robot=robot, elements=elements, branch_permutations=branches)


def hostile_layout(group: SymmetryGroup, rng: random.Random, k: int) -> dict:
    names = group.robot.joint_names
    order = [names[i] for i in rng.sample(range(len(names)), len(names))]
    terms = [{"term": hostile_name(rng, 1000 + 10 * k + i), "rep": rep}
             for i, rep in enumerate(("R3", "R3_pseudo", "Q_js", "TqQ_js", "planar_command"))]
    return {"joint_order": order, "groups": {hostile_name(rng, 2000 + k): terms}, "actions": {"rep": "TqQ_js"}}


CHECK = r"""
import importlib.util, json, os, sys
import numpy as np
cases = json.load(open(sys.argv[1]))
for case in cases:
    spec = importlib.util.spec_from_file_location(f"generated{case['k']}", case["module"])
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert os.listdir(".") == [], f"case {case['k']}: importing made {os.listdir('.')}"
    assert list(module.ELEMENTS) == case["elements"], case["k"]
    assert list(module.JOINT_ORDER) == case["joint_order"], case["k"]
    assert module.SOURCE["robot"] == case["robot"], case["k"]
    assert case["robot"] in module.describe()
    data = np.load(case["arrays"])
    obs, actions = module.compute_symmetric_states(None, obs={case["group"]: data["x"]}, actions=data["a"])
    np.testing.assert_array_equal(obs[case["group"]], data["x_out"])
    np.testing.assert_array_equal(actions, data["a_out"])
    assert os.listdir(".") == []
print("ok", len(cases))
"""


def import_in_subprocess(tmp_path: Path, cases: list[dict]) -> None:
    """Import every generated module in a fresh interpreter, in an empty folder that must stay empty."""
    (tmp_path / "cases.json").write_text(json.dumps(cases))
    empty = tmp_path / "cwd"
    empty.mkdir()
    done = subprocess.run([sys.executable, "-c", CHECK, str(tmp_path / "cases.json")], cwd=empty,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stdout.split() == ["ok", str(len(cases))]
    assert list(empty.iterdir()) == []


@pytest.fixture(scope="module")
def anymal():
    return SymmetryGroup.load(SPECS / "anymal.symmetry.yaml")


def test_generated_names_never_run_code_in_the_rl_module(anymal, tmp_path):
    rng = random.Random(21)
    cases = []
    for k in range(CASES):
        group = renamed_group(anymal, rng, k)
        layout_doc = hostile_layout(group, rng, k)
        layout = parse_layout(layout_doc, where=hostile_name(rng, 3000 + k), sha256="0" * 64)
        maps = build_maps(group, layout, spec_path=tmp_path / f"x{k}{hostile_name(rng, 4000 + k)}.yaml",
                          elements="all")
        text = isaaclab_module(maps)
        module = tmp_path / f"module{k}.py"
        module.write_text(text, encoding="utf-8")
        (name, gmap), = maps.observations.items()
        x = np.random.default_rng(k).standard_normal((5, gmap.dim))
        a = np.random.default_rng(k + 100).standard_normal((5, maps.actions.dim))
        np.savez(tmp_path / f"arrays{k}.npz", x=x, a=a, x_out=gmap.apply(x), a_out=maps.actions.apply(a))
        cases.append({"k": k, "module": str(module), "arrays": str(tmp_path / f"arrays{k}.npz"), "group": name,
                      "elements": maps.elements, "joint_order": list(layout.joint_order),
                      "robot": group.robot.name})
        document = json.loads(json.dumps(index_map_document(maps)))  # JSON escapes every name
        assert document["spec"]["robot"] == group.robot.name and list(document["observations"]) == [name]
    import_in_subprocess(tmp_path, cases)


def test_a_hand_edited_spec_and_layout_export_through_the_cli(anymal, tmp_path):
    """robot.name edited in the spec file, term and group names in the layout: exit 0, nothing runs."""
    rng = random.Random(7)
    spec = tmp_path / "anymal.symmetry.yaml"
    (tmp_path / "anymal.symmetry.npz").write_bytes((SPECS / "anymal.symmetry.npz").read_bytes())
    doc = yaml.safe_load((SPECS / "anymal.symmetry.yaml").read_text())
    robot_name = hostile_name(rng, 0).replace("\x00", "").replace("\x85", "").replace("\u2028", "")
    doc["robot"]["name"] = robot_name  # YAML holds no NUL; U+0085/U+2028 are YAML line breaks
    spec.write_text(yaml.safe_dump(doc, sort_keys=False, allow_unicode=True))
    layout = hostile_layout(anymal, rng, 0)
    (tmp_path / "layout.yaml").write_text(yaml.safe_dump(layout, sort_keys=False, allow_unicode=True))
    out = tmp_path / "robot_symmetry.py"
    result = runner.invoke(app, ["export", str(spec), "--to", "isaaclab", "--layout", str(tmp_path / "layout.yaml"),
                                 "-o", str(out)])
    assert result.exit_code == 0, result.output
    group = SymmetryGroup.load(spec)
    assert group.robot.name == robot_name
    maps = build_maps(group, parse_layout(layout), spec)
    (name, gmap), = maps.observations.items()
    x = np.random.default_rng(0).standard_normal((4, gmap.dim))
    a = np.random.default_rng(1).standard_normal((4, maps.actions.dim))
    np.savez(tmp_path / "arrays.npz", x=x, a=a, x_out=gmap.apply(x), a_out=maps.actions.apply(a))
    import_in_subprocess(tmp_path, [{"k": 0, "module": str(out), "arrays": str(tmp_path / "arrays.npz"),
                                     "group": name, "elements": maps.elements,
                                     "joint_order": layout["joint_order"], "robot": robot_name}])
    result = runner.invoke(app, ["export", str(spec), "--to", "morphosymm", "-o", str(tmp_path / "ms.yaml")])
    assert result.exit_code == 0, result.output
    read = yaml.safe_load((tmp_path / "ms.yaml").read_text())
    assert read["morphoid_robot"] == robot_name and "PWNED" not in "".join(map(str, read))


def test_morphosymm_yaml_holds_exactly_its_document_under_hostile_names(anymal, tmp_path):
    rng = random.Random(5)
    keys = None
    for k in range(CASES):
        group = renamed_group(anymal, rng, k)
        path = tmp_path / f"c{k}.yaml"
        config = write_morphosymm(group, path, name=hostile_name(rng, 5000 + k))
        text = path.read_text(encoding="utf-8")
        assert yaml.safe_load(text) == config.document
        keys = keys or list(config.document)
        assert list(config.document) == keys  # the same keys whatever the names
        comments = [line for line in text.splitlines() if line.startswith("#")]
        assert comments and all(line.isascii() and line.isprintable() for line in comments)
    assert {"hip_height", "endeff_names", "init_q"} <= set(keys)


def test_placeholder_keys_are_explained_in_the_file(anymal, tmp_path):
    write_morphosymm(anymal, tmp_path / "anymal_b.yaml")
    lines = (tmp_path / "anymal_b.yaml").read_text().splitlines()
    for key in ("hip_height", "endeff_names", "init_q"):
        at = next(i for i, line in enumerate(lines) if line.startswith(f"{key}: "))
        assert lines[at - 1].startswith(f"# {key}: ")
