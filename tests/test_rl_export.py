"""``morphoid export --to isaaclab|index-map``: the generated rsl_rl symmetry module, with numpy.

Oracles: the hand-written ANYmal maps of Isaac Lab's velocity task (written out here from their
description, in the simulator's breadth-first joint order), ``morphoid augment`` field by field,
the group's Cayley table (a then b equals a.b; involutions), a terrain sampled before and after
the isometry (height scans), and the (cos, sin) form of continuous joints.
"""

from __future__ import annotations

import ast
import importlib.util
import itertools
import json
import sys
from pathlib import Path

import numpy as np
import pytest
import urdf_factory as factory
import yaml
from markers import slow_after
from typer.testing import CliRunner

from morphoid import SymmetryGroup, identify
from morphoid.augmentation import augment
from morphoid.cli.app import app
from morphoid.reps.representations import main_branch, restrict
from morphoid.rl.export import build_maps
from morphoid.rl.layout import parse_layout

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
runner = CliRunner()
EXACT = 1e-12  # gathers and sign flips are exact; dense 120 degree blocks round at 1e-16

ISSUE_LAYOUT = """\
joint_order: [LF_HAA, LH_HAA, RF_HAA, RH_HAA, LF_HFE, LH_HFE, RF_HFE, RH_HFE, LF_KFE, LH_KFE, RF_KFE, RH_KFE]
default_joint_pos: {LF_HFE: 0.4, LH_HFE: -0.4, RF_HFE: 0.4, RH_HFE: -0.4,
                    LF_KFE: -0.8, LH_KFE: 0.8, RF_KFE: -0.8, RH_KFE: 0.8}   # joint_pos terms are q - default
groups:
  policy:
    - {term: base_lin_vel, rep: R3}
    - {term: base_ang_vel, rep: R3_pseudo}
    - {term: projected_gravity, rep: R3}
    - {term: velocity_commands, rep: planar_command}        # (vx, vy, wz)
    - {term: joint_pos, rep: Q_js}                          # in joint_order, relative to default_joint_pos
    - {term: joint_vel, rep: TqQ_js}
    - {term: actions, rep: TqQ_js}
    - {term: height_scan, rep: grid, shape: [11, 17], axes: [y, x]}
actions: {rep: TqQ_js}
"""


def load_module(path: Path):
    """Import a generated file under a name of its own."""
    name = f"generated_{abs(hash(str(path)))}"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def export(tmp_path: Path, spec: Path, layout: str | dict, *extra: str, to: str = "isaaclab"):
    """Run the CLI; return (result, output path)."""
    layout_path = tmp_path / "layout.yaml"
    layout_path.write_text(layout if isinstance(layout, str) else yaml.safe_dump(layout, sort_keys=False))
    out = tmp_path / ("robot_symmetry.py" if to == "isaaclab" else "robot_symmetry.json")
    result = runner.invoke(app, ["export", str(spec), "--to", to, "--layout", str(layout_path), "-o", str(out),
                                 *extra])
    return result, out


def exported(tmp_path: Path, spec: Path, layout, *extra: str):
    result, out = export(tmp_path, spec, layout, *extra)
    assert result.exit_code == 0, result.output + str(result.exception)
    return load_module(out)


def blocks(module, x: np.ndarray, group="policy") -> np.ndarray:
    """``(|G|, N, D)``: the stacked output split per element."""
    out, _ = module.compute_symmetric_states(None, obs=x, obs_type=group)
    return out.reshape(len(module.ELEMENTS), len(x), -1)


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    """Specs of synthetic robots: a D3 tripod (120 degree rotations), a D4 star, sliders with wheels."""
    root = tmp_path_factory.mktemp("synthetic")
    out = {}
    for name, text in (("tripod", factory.star(3)), ("star4", factory.star(4)), ("sliders", factory.slider_pair())):
        group = identify(factory.write(root, name, text), samples=32)
        out[name] = group.save(root / f"{name}.symmetry.yaml")
    return out


# ----------------------------------------------------------------------------- ANYmal, by hand
LF, LH, RF, RH = [0, 4, 8], [1, 5, 9], [2, 6, 10], [3, 7, 11]


def hand_left_right_joints(j: np.ndarray) -> np.ndarray:
    out = np.empty_like(j)
    out[:, LF + LH], out[:, RF + RH] = j[:, RF + RH], j[:, LF + LH]
    out[:, [0, 1, 2, 3]] *= -1  # HAA
    return out


def hand_front_back_joints(j: np.ndarray) -> np.ndarray:
    out = np.empty_like(j)
    out[:, LF + RF], out[:, LH + RH] = j[:, LH + RH], j[:, LF + RF]
    out[:, 4:] *= -1  # HFE and KFE
    return out


def hand_obs(x: np.ndarray, which: str) -> np.ndarray:
    lr = which == "left_right"
    joints = hand_left_right_joints if lr else hand_front_back_joints
    out = x.copy()
    out[:, 0:3] *= [1, -1, 1] if lr else [-1, 1, 1]  # lin vel
    out[:, 3:6] *= [-1, 1, -1] if lr else [1, -1, -1]  # ang vel (a pseudo-vector)
    out[:, 6:9] *= [1, -1, 1] if lr else [-1, 1, 1]  # projected gravity
    out[:, 9:12] *= [1, -1, -1] if lr else [-1, 1, -1]  # (vx, vy, wz)
    for a in (12, 24, 36):
        out[:, a:a + 12] = joints(x[:, a:a + 12])
    scan = x[:, 48:235].reshape(-1, 11, 17)
    out[:, 48:235] = np.flip(scan, axis=1 if lr else 2).reshape(-1, 187)
    return out


def test_anymal_issue_layout_equals_the_hand_written_maps(tmp_path):
    module = exported(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT)
    assert module.ELEMENTS == ("e", "s_yz", "s_xz", "r180_z")
    x = np.random.default_rng(0).standard_normal((64, 235))
    out = blocks(module, x)
    left_right, front_back = module.ELEMENTS.index("s_xz"), module.ELEMENTS.index("s_yz")
    np.testing.assert_array_equal(out[0], x)
    np.testing.assert_array_equal(out[left_right], hand_obs(x, "left_right"))
    np.testing.assert_array_equal(out[front_back], hand_obs(x, "front_back"))
    np.testing.assert_array_equal(out[module.ELEMENTS.index("r180_z")],
                                  hand_obs(hand_obs(x, "left_right"), "front_back"))
    a = x[:, :12]
    _, actions = module.compute_symmetric_states(None, actions=a)
    actions = actions.reshape(4, len(a), 12)
    np.testing.assert_array_equal(actions[left_right], hand_left_right_joints(a))
    np.testing.assert_array_equal(actions[front_back], hand_front_back_joints(a))


def test_isaaclab_block_order_stacks_original_left_right_front_back_diagonal(tmp_path):
    """Isaac Lab's hand-written functions index blocks by position: 0 original, 1 left-right,
    2 front-back, 3 diagonal. Oracle: the hand-written maps, at those positions."""
    module = exported(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT, "--block-order", "isaaclab")
    assert module.ELEMENTS == ("e", "s_xz", "s_yz", "r180_z")
    assert [d.split(":")[0] for d in module.ELEMENT_DESCRIPTIONS] == list(module.ELEMENTS)
    x = np.random.default_rng(1).standard_normal((16, 235))
    out = blocks(module, x)
    np.testing.assert_array_equal(out[0], x)
    np.testing.assert_array_equal(out[1], hand_obs(x, "left_right"))
    np.testing.assert_array_equal(out[2], hand_obs(x, "front_back"))
    np.testing.assert_array_equal(out[3], hand_obs(hand_obs(x, "left_right"), "front_back"))
    _, actions = module.compute_symmetric_states(None, actions=x[:, :12])
    np.testing.assert_array_equal(actions.reshape(4, 16, 12)[1], hand_left_right_joints(x[:, :12]))
    result, out = export(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT, "--block-order", "isaaclab",
                         to="index-map")
    document = json.loads(out.read_text())
    assert [e["name"] for e in document["elements"]] == ["e", "s_xz", "s_yz", "r180_z"]
    assert refusal(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT, "--block-order", "nope").endswith(
        "expected one of spec, isaaclab")


def test_header_names_spec_elements_and_layout(tmp_path):
    spec = SPECS / "anymal.symmetry.yaml"
    result, out = export(tmp_path, spec, ISSUE_LAYOUT)
    text = out.read_text()
    import hashlib

    header = ast.get_docstring(ast.parse(text))
    assert "RslRlSymmetryCfg" in header and "describe()" in header  # names only in data (test_generated_code)
    module = load_module(out)
    assert module.SOURCE["spec_sha256"] == hashlib.sha256(spec.read_bytes()).hexdigest()
    assert module.SOURCE["layout_sha256"] == hashlib.sha256((tmp_path / "layout.yaml").read_bytes()).hexdigest()
    summary = module.describe()
    for name in ("s_yz: reflection through the yz-plane", "48:235 height_scan grid 11x17", module.SOURCE["spec_sha256"]):
        assert name in summary
    top_imports = [n for n in ast.parse(text).body if isinstance(n, (ast.Import, ast.ImportFrom))]
    assert [alias.name for n in top_imports for alias in n.names] == ["weakref", "numpy"]  # no torch at module level


def test_module_runs_with_torch_absent(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "torch", None)  # `import torch` raises ImportError
    module = exported(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT)
    x = np.random.default_rng(1).standard_normal((8, 235)).astype(np.float32)
    out, actions = module.compute_symmetric_states(None, obs=x, actions=x[:, :12])
    assert out.shape == (32, 235) and out.dtype == np.float32 and actions.shape == (32, 12)


def test_regex_default_pose_equals_the_explicit_one(tmp_path):
    regex = ISSUE_LAYOUT.replace(
        "default_joint_pos: {LF_HFE: 0.4, LH_HFE: -0.4, RF_HFE: 0.4, RH_HFE: -0.4,\n"
        "                    LF_KFE: -0.8, LH_KFE: 0.8, RF_KFE: -0.8, RH_KFE: 0.8}",
        'default_joint_pos: {".*HAA": 0.0, ".*F_HFE": 0.4, ".*H_HFE": -0.4, ".*F_KFE": -0.8, ".*H_KFE": 0.8}')
    assert regex != ISSUE_LAYOUT
    a = parse_layout(yaml.safe_load(ISSUE_LAYOUT)).default_joint_pos
    b = parse_layout(yaml.safe_load(regex)).default_joint_pos
    assert a == b


# ----------------------------------------------------------------------------- against augment
def shuffled_order(group: SymmetryGroup, seed: int) -> list[str]:
    """A simulator joint order that is not pinocchio's."""
    names = list(group.robot.joint_names)
    return [names[i] for i in np.random.default_rng(seed).permutation(len(names))]


def rich_layout(group: SymmetryGroup, order: list[str], default: dict | None = None) -> dict:
    terms = [{"term": "base_lin_vel", "rep": "R3"}, {"term": "base_ang_vel", "rep": "R3_pseudo", "history": 3},
             {"term": "base_quat", "rep": "quat"}, {"term": "joint_pos", "rep": "Q_js", "history": 2},
             {"term": "joint_vel", "rep": "TqQ_js"}, {"term": "lin_ang", "rep": "R3+R3_pseudo"}]
    if main_branch(group) is not None:
        terms += [{"term": "feet_pos", "rep": "legs*R3"}, {"term": "contact", "rep": "legs"}]
    layout = {"joint_order": order, "groups": {"policy": terms}, "actions": {"rep": "TqQ_js"}}
    if default is not None:
        layout["default_joint_pos"] = default
    return layout


def term_columns(module, term: str, group="policy") -> slice:
    start = 0
    for name, size in module.OBS_TERMS[group]:
        if name == term:
            return slice(start, start + size)
        start += size
    raise KeyError(term)


AUGMENTED = {"base_lin_vel": "R3", "base_ang_vel": "R3_pseudo", "base_quat": "quat", "joint_pos": "Q_js",
             "joint_vel": "TqQ_js", "lin_ang": "R3+R3_pseudo", "feet_pos": "legs*R3", "contact": "legs"}


@pytest.mark.parametrize("robot", slow_after(["anymal", "solo12", "talos", "tripod"]))
def test_equals_augment_field_by_field(robot, synthetic, tmp_path):
    """Every element (gravity-flipping ones too), random data, the simulator's joints shuffled."""
    spec = synthetic[robot] if robot in synthetic else SPECS / f"{robot}.symmetry.yaml"
    group = SymmetryGroup.load(spec)
    order = shuffled_order(group, 3)
    module = exported(tmp_path, spec, rich_layout(group, order), "--elements", "all")
    assert module.ELEMENTS == tuple(group.names)
    rng = np.random.default_rng(4)
    n = 16
    x = rng.standard_normal((n, sum(size for _, size in module.OBS_TERMS["policy"])))
    out = blocks(module, x)
    sim_to_spec = [order.index(name) for name in group.robot.joint_names]  # spec column -> sim column
    arrays, reorder = {}, {}
    for term, size in module.OBS_TERMS["policy"]:
        values = x[:, term_columns(module, term)]
        if term in ("joint_pos", "joint_vel"):
            frames = values.reshape(n, -1, len(order))[:, :, sim_to_spec]
            arrays[term] = frames if frames.shape[1] > 1 else frames[:, 0]
        else:
            arrays[term] = values.reshape(n, -1, size // 3 if term == "base_ang_vel" else size)
            arrays[term] = arrays[term] if term == "base_ang_vel" else arrays[term][:, 0]
        reorder[term] = sim_to_spec if term in ("joint_pos", "joint_vel") else None
    expected = augment(arrays, group, AUGMENTED, "all")
    for k in range(group.order):
        for term, _ in module.OBS_TERMS["policy"]:
            got = out[k][:, term_columns(module, term)].reshape(n, *arrays[term].shape[1:])
            if reorder[term] is not None:
                got = got[..., reorder[term]]
            want = expected[term][k * n:(k + 1) * n]
            np.testing.assert_allclose(got, want, atol=EXACT, err_msg=f"{robot} {group.names[k]} {term}")


def symmetric_pose(group: SymmetryGroup, seed: int) -> np.ndarray:
    """q0 = mean of g.q over the elements keeping gravity (a fixed point of each of them)."""
    q = np.random.default_rng(seed).uniform(-0.5, 0.5, len(group.robot.joints))
    rep = group.rep("Q_js")
    return np.mean([rep.act(g, q) for g, e in enumerate(group.elements) if e.keeps_gravity], axis=0)


def test_relative_joint_positions_equal_augment_of_the_absolute_ones(tmp_path):
    """x = q - q0 maps as augment maps q, then minus q0 (talos: its mirror has joint offsets)."""
    spec = SPECS / "talos.symmetry.yaml"
    group = SymmetryGroup.load(spec)
    q0 = symmetric_pose(group, 5)
    order = shuffled_order(group, 6)
    default = dict(zip(group.robot.joint_names, map(float, q0)))
    layout = {"joint_order": order, "default_joint_pos": default,
              "groups": {"policy": [{"term": "joint_pos", "rep": "Q_js"}]}}
    module = exported(tmp_path, spec, layout)
    x = np.random.default_rng(7).standard_normal((10, len(order)))
    out = blocks(module, x)
    sim_to_spec = [order.index(name) for name in group.robot.joint_names]
    q = x[:, sim_to_spec] + q0
    expected = augment({"q_js": q}, group, None, "all")["q_js"].reshape(group.order, 10, -1) - q0
    wrapped = np.angle(np.exp(1j * (out[:, :, sim_to_spec] - expected)))
    assert np.abs(wrapped).max() < 1e-9


def test_continuous_joints_map_as_one_angle(synthetic, tmp_path):
    """A wheel is one angle in a simulator; its image agrees with augment's (cos, sin) form."""
    spec = synthetic["sliders"]
    group = SymmetryGroup.load(spec)
    assert "continuous" in [j[1] for j in group.robot.joints]
    order = list(group.robot.joint_names)
    module = exported(tmp_path, spec, {"joint_order": order,
                                       "groups": {"policy": [{"term": "joint_pos", "rep": "Q_js"}]}}, "-e", "all")
    q = np.random.default_rng(8).uniform(-3, 3, (12, len(order)))
    out = blocks(module, q)
    cos_sin = []
    for (_, kind, _, _), value in zip(group.robot.joints, q.T):
        cos_sin += [np.cos(value), np.sin(value)] if kind == "continuous" else [value]
    expected = augment({"q_js": np.stack(cos_sin, axis=1)}, group, None, "all")["q_js"].reshape(group.order, 12, -1)
    for k in range(group.order):
        col = 0
        for j, (_, kind, _, _) in enumerate(group.robot.joints):
            if kind == "continuous":
                np.testing.assert_allclose([np.cos(out[k][:, j]), np.sin(out[k][:, j])],
                                           [expected[k][:, col], expected[k][:, col + 1]], atol=1e-12)
                col += 2
            else:
                np.testing.assert_allclose(out[k][:, j], expected[k][:, col], atol=1e-12)
                col += 1


# ----------------------------------------------------------------------------- group structure
@pytest.mark.parametrize("robot", slow_after(["anymal", "solo12", "tripod", "star4"], fast=2))
def test_composition_and_involutions(robot, synthetic, tmp_path):
    """Applying a, then b, equals applying b.a (the Cayley table); an involution applied twice is e."""
    spec = synthetic[robot] if robot in synthetic else SPECS / f"{robot}.symmetry.yaml"
    group = SymmetryGroup.load(spec)
    layout = rich_layout(group, shuffled_order(group, 9))
    layout["groups"]["policy"].append({"term": "command", "rep": "planar_command"})
    if robot != "tripod":  # a 120 degree turn does not map a square grid onto itself
        layout["groups"]["policy"].append({"term": "scan", "rep": "grid", "shape": [9, 9], "axes": ["x", "y"]})
    module = exported(tmp_path, spec, layout)
    assert all(group.element(n).keeps_gravity for n in module.ELEMENTS)
    assert_homomorphism(module, group, robot)


def assert_homomorphism(module, group: SymmetryGroup, robot: str) -> None:
    names = list(module.ELEMENTS)
    index = [group.names.index(n) for n in names]
    x = np.random.default_rng(10).standard_normal((6, sum(s for _, s in module.OBS_TERMS["policy"])))
    once = blocks(module, x)
    for a, b in itertools.product(range(len(names)), repeat=2):
        twice = blocks(module, once[a])[b]
        ba = names.index(group.names[group.cayley[index[b], index[a]]])
        np.testing.assert_allclose(twice, once[ba], atol=EXACT, err_msg=f"{robot}: {names[b]} after {names[a]}")
        if a == b and ba == 0:
            np.testing.assert_allclose(twice, x, atol=EXACT)


# ----------------------------------------------------------------------------- height scans
def terrain(p: np.ndarray) -> np.ndarray:
    """A smooth random terrain height [m] at horizontal points p (..., 2) [m]."""
    k = np.array([[1.3, -0.4], [0.2, 2.1], [-1.7, 0.9]])
    return np.sin(p @ k.T + [0.3, 1.1, -0.7]) @ [0.05, 0.03, 0.02] + 0.01 * p[..., 0] ** 3


@pytest.mark.parametrize(("robot", "shape", "axes"), [("anymal", (11, 17), ("y", "x")),
                                                     ("anymal", (17, 11), ("x", "y")),
                                                     ("star4", (9, 9), ("y", "x"))])
def test_height_scan_is_the_mirrored_terrain_sampled(robot, shape, axes, synthetic, tmp_path):
    """Heights of the terrain mapped by R_g, h(R^T p), sampled on the same grid."""
    spec = synthetic[robot] if robot in synthetic else SPECS / f"{robot}.symmetry.yaml"
    group = SymmetryGroup.load(spec)
    layout = {"joint_order": list(group.robot.joint_names),
              "groups": {"policy": [{"term": "scan", "rep": "grid", "shape": list(shape), "axes": list(axes)}]}}
    module = exported(tmp_path, spec, layout)
    resolution = 0.1
    cells = np.stack(np.meshgrid(*(np.arange(s) for s in shape), indexing="ij"), axis=-1)
    centred = (cells - (np.array(shape) - 1) / 2) * resolution
    points = centred[..., [axes.index("x"), axes.index("y")]]  # (rows, cols, 2) as (x, y)
    x = terrain(points).reshape(1, -1)
    out = blocks(module, x)
    for k, name in enumerate(module.ELEMENTS):
        R = group.element(name).R[:2, :2]
        np.testing.assert_allclose(out[k][0], terrain(points @ R).reshape(-1), atol=1e-12, err_msg=name)


# ----------------------------------------------------------------------------- index map
def test_index_map_holds_the_same_maps(tmp_path):
    spec = SPECS / "anymal.symmetry.yaml"
    (tmp_path / "py").mkdir()
    module = exported(tmp_path / "py", spec, ISSUE_LAYOUT)
    result, out = export(tmp_path, spec, ISSUE_LAYOUT, to="index-map")
    assert result.exit_code == 0, result.output
    doc = json.loads(out.read_text())
    assert [e["name"] for e in doc["elements"]] == list(module.ELEMENTS)
    x = np.random.default_rng(11).standard_normal((5, 235))
    expected = blocks(module, x)
    policy = doc["observations"]["policy"]
    assert policy["dim"] == 235 and policy["terms"][-1] == {
        "term": "height_scan", "rep": "grid", "start": 48, "stop": 235, "history": 1, "frame_dim": 187}
    for k, name in enumerate(module.ELEMENTS):
        m = policy["maps"][name]
        np.testing.assert_array_equal(np.array(m["sign"]) * x[:, m["index"]] + m["offset"], expected[k])
        assert m["flipped"] == [i for i, s in enumerate(m["sign"]) if s < 0]
    assert doc["actions"]["maps"]["s_xz"]["flipped"] == [0, 1, 2, 3]  # the HAA joints


# ----------------------------------------------------------------------------- runtime behaviour
def test_groups_mapping_critic_fallback_and_env_checks(tmp_path):
    module = exported(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT)
    x = np.random.default_rng(12).standard_normal((3, 235))
    mapped, _ = module.compute_symmetric_states(None, obs={"policy": x})
    np.testing.assert_array_equal(mapped["policy"], module.compute_symmetric_states(None, obs=x)[0])
    critic, _ = module.compute_symmetric_states(None, obs=x, obs_type="critic")  # Isaac Lab: critic = policy
    np.testing.assert_array_equal(critic, mapped["policy"])
    # older rsl_rl calls with keywords only and names the group by is_critic
    for is_critic in (False, True):
        older, _ = module.compute_symmetric_states(obs=x, actions=None, env=None, is_critic=is_critic)
        np.testing.assert_array_equal(older, mapped["policy"])
    # a group the layout lacks is repeated unmirrored, as Isaac Lab's own functions do, and said once
    with pytest.warns(UserWarning, match="'privileged' is not in the layout.*repeated unmirrored") as said:
        passed, _ = module.compute_symmetric_states(None, obs={"policy": x, "privileged": x[:, :7]})
        module.compute_symmetric_states(None, obs={"privileged": x[:, :7]})
    assert len([w for w in said if "'privileged'" in str(w.message)]) == 1  # once, whatever else warned
    np.testing.assert_array_equal(passed["privileged"], np.tile(x[:, :7], (4, 1)))
    np.testing.assert_array_equal(passed["policy"], mapped["policy"])
    with pytest.raises(ValueError, match=r"shape \(N, 235\)"):
        module.compute_symmetric_states(None, obs=x[:, :200])

    class Manager:
        active_terms = {"policy": [t for t, _ in module.OBS_TERMS["policy"]][:-1]}
        group_obs_term_dim = {"policy": [(s,) for _, s in module.OBS_TERMS["policy"]][:-1]}

    class FlatEnv:
        scene = {"robot": type("R", (), {"joint_names": list(module.JOINT_ORDER)})()}
        observation_manager = Manager()

    for _ in range(2):  # a term the layout has not: refused, and again on the next call
        with pytest.raises(ValueError, match="height_scan"):
            module.compute_symmetric_states(FlatEnv(), obs=x)
    Manager.active_terms = {"policy": [t for t, _ in module.OBS_TERMS["policy"]], "critic": ["other"]}
    Manager.group_obs_term_dim = {"policy": [(s,) for _, s in module.OBS_TERMS["policy"]], "critic": [(5,)]}
    checked, _ = module.compute_symmetric_states(FlatEnv(), obs=x)  # the critic group is not in the layout
    np.testing.assert_array_equal(checked, mapped["policy"])
    with pytest.warns(UserWarning, match="'critic' is not in the layout"):  # the env has a critic of its own
        critic, _ = module.compute_symmetric_states(FlatEnv(), obs=x[:, :5], obs_type="critic")
    np.testing.assert_array_equal(critic, np.tile(x[:, :5], (4, 1)))

    class Robot:
        joint_names = ["LF_HAA", "LF_HFE", "LF_KFE", "LH_HAA", "LH_HFE", "LH_KFE"]  # half the robot

    class Env:
        scene = {"robot": Robot()}

    for _ in range(2):
        with pytest.raises(ValueError, match=r"missing: \['RF_HAA'"):
            module.compute_symmetric_states(Env(), obs=x)
    # An env collected after its check leaves its id to the next object: a new env at that id is
    # checked anew (the entry of a dead env at the same id does not pass it).
    half = Env()
    stale = FlatEnv()
    module._CHECKED[id(half)] = (lambda: stale, *module._CHECKED[next(iter(module._CHECKED))][1:])
    with pytest.raises(ValueError, match=r"missing: \['RF_HAA'"):
        module.compute_symmetric_states(half, obs=x)


def test_the_simulators_joint_and_term_order_is_followed_at_the_first_call(tmp_path):
    """Oracle: a module generated for the simulator's own orders gives the same batches."""
    depth_first = ["LF_HAA", "LF_HFE", "LF_KFE", "LH_HAA", "LH_HFE", "LH_KFE",
                   "RF_HAA", "RF_HFE", "RF_KFE", "RH_HAA", "RH_HFE", "RH_KFE"]
    layout = yaml.safe_load(ISSUE_LAYOUT)
    for sub in "abc":
        (tmp_path / sub).mkdir()
    module = exported(tmp_path / "a", SPECS / "anymal.symmetry.yaml", layout)
    swapped_terms = [layout["groups"]["policy"][k] for k in (1, 0, 2, 3, 5, 4, 6, 7)]  # two pairs of terms
    native = exported(tmp_path / "b", SPECS / "anymal.symmetry.yaml",
                      {**layout, "joint_order": depth_first, "groups": {"policy": swapped_terms}})
    native_terms = native.OBS_TERMS["policy"]

    class Manager:
        active_terms = {"policy": [t for t, _ in native_terms]}
        group_obs_term_dim = {"policy": [(size,) for _, size in native_terms]}

    class Env:
        scene = {"robot": type("R", (), {"joint_names": depth_first})()}
        observation_manager = Manager()

    rng = np.random.default_rng(3)
    x, a = rng.standard_normal((5, 235)), rng.standard_normal((5, 12))
    env = Env()
    for _ in range(2):
        got = module.compute_symmetric_states(env, obs=x, actions=a)
        want = native.compute_symmetric_states(None, obs=x, actions=a)
        np.testing.assert_array_equal(got[0], want[0])
        np.testing.assert_array_equal(got[1], want[1])
    # the same module still maps batches in the layout's order without an env
    np.testing.assert_array_equal(module.compute_symmetric_states(None, obs=x)[0],
                                  exported(tmp_path / "c", SPECS / "anymal.symmetry.yaml", layout)
                                  .compute_symmetric_states(None, obs=x)[0])


# ----------------------------------------------------------------------------- refusals
def refusal(tmp_path, spec, layout, *extra, to="isaaclab") -> str:
    """The one stderr line of a refused export (in a fresh folder, so that no output may appear)."""
    folder = tmp_path / f"refused{len(list(tmp_path.glob('refused*')))}"
    folder.mkdir()
    result, out = export(folder, spec, layout, *extra, to=to)
    assert result.exit_code == 2, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("morphoid: error: "), result.stderr
    assert not out.exists()
    return lines[0]


def test_a_joint_missing_from_the_simulator_order_is_refused(tmp_path):
    layout = ISSUE_LAYOUT.replace("RH_KFE]", "]", 1).replace(", RH_KFE: 0.8", "")
    line = refusal(tmp_path, SPECS / "anymal.symmetry.yaml", layout)
    assert "joint_order lacks RH_KFE" in line and "layout.yaml" in line
    line = refusal(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT.replace("RH_KFE]", "RH_KFE, WHEEL]", 1))
    assert "WHEEL" in line and "not joints of anymal" in line
    line = refusal(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT.replace("RH_KFE]", "]", 1))
    assert "default_joint_pos/RH_KFE: matches no joint of joint_order (is it missing there?)" in line


def test_an_asymmetric_default_pose_is_refused_naming_the_joints(tmp_path):
    layout = ISSUE_LAYOUT.replace("LH_HFE: -0.4", "LH_HFE: -0.3")
    line = refusal(tmp_path, SPECS / "anymal.symmetry.yaml", layout)
    assert "default_joint_pos is not symmetric under s_yz" in line and "LH_HFE" in line and "LF_HFE" in line
    assert "LH_HFE is -0.3 but LF_HFE maps to -0.4" in line
    no_joint_pos = layout.replace("    - {term: joint_pos, rep: Q_js}", "")
    assert no_joint_pos != layout  # the actions, relative to the pose, still need it symmetric
    assert "default_joint_pos is not symmetric under s_yz" in refusal(tmp_path, SPECS / "anymal.symmetry.yaml",
                                                                       no_joint_pos)


@pytest.mark.parametrize(("robot", "change", "elements", "message"), slow_after([
    ("anymal", ("rep: R3}", "rep: R4}"), (), "unknown representation 'R4'"),
    ("anymal", ("shape: [11, 17], ", ""), (), "a grid needs shape"),
    ("anymal", ("rep: planar_command}", "rep: invariant}"), (), "needs size"),
    ("anymal", ("{term: actions, rep: TqQ_js}", "{term: actions, rep: TqQ_js, sizee: 3}"), (), "unknown key 'sizee'"),
    ("solo12", ("", ""), ("--elements", "all"), "turns the ground over"),
    ("solo12", ("", ""), ("--elements", "s_xz,s_yz"), "not closed"),
    ("tripod", ("", ""), (), "does not map the 11x17 grid onto itself"),
], fast=3))
def test_refusals_are_one_line(robot, change, elements, message, synthetic, tmp_path):
    spec = synthetic[robot] if robot in synthetic else SPECS / f"{robot}.symmetry.yaml"
    if robot == "anymal":
        layout = ISSUE_LAYOUT.replace(*change)
    else:
        group = SymmetryGroup.load(spec)
        layout = {"joint_order": list(group.robot.joint_names), "groups": {"policy": [
            {"term": "height_scan", "rep": "grid", "shape": [11, 17], "axes": ["y", "x"]}]}}
    assert message in refusal(tmp_path, spec, layout, *elements)


def test_usage_refusals(tmp_path):
    spec = SPECS / "anymal.symmetry.yaml"
    result = runner.invoke(app, ["export", str(spec), "--to", "isaaclab"])
    assert result.exit_code == 2 and "needs --layout" in result.stderr
    result = runner.invoke(app, ["export", str(spec), "--to", "morphosymm", "--layout", "x.yaml"])
    assert result.exit_code == 2 and "--layout is for --to isaaclab or index-map" in result.stderr
    (tmp_path / "layout.yaml").write_text(ISSUE_LAYOUT)
    result = runner.invoke(app, ["export", str(spec), "--to", "isaaclab", "--layout", str(tmp_path / "layout.yaml"),
                                 "-o", str(tmp_path / "x.json")])
    assert result.exit_code == 2 and "writes a .py file" in result.stderr
    assert "not valid YAML" in refusal(tmp_path, spec, "groups: [policy: {")
    result = runner.invoke(app, ["export", str(spec), "--to", "isaaclab", "--layout", str(tmp_path / "none.yaml")])
    assert result.exit_code == 2 and "no such layout file" in result.stderr


# ----------------------------------------------------------------------------- every legged robot
def legged_floating_specs() -> list[str]:
    names = []
    for path in sorted(SPECS.glob("*.symmetry.yaml")):
        doc = yaml.safe_load(path.read_text())
        legs = max((len(b["instances"]) for b in doc["branches"]), default=0)
        if doc["robot"]["base"] == "floating" and legs >= 2:
            names.append(path.name.removesuffix(".symmetry.yaml"))
    return names


LEGGED = legged_floating_specs()


def test_the_bundled_legged_robots_are_many():
    assert len(LEGGED) >= 25 and {"anymal", "solo12", "go2", "g1", "talos", "bolt"} <= set(LEGGED)


@pytest.mark.slow
@pytest.mark.parametrize("robot", LEGGED)
def test_every_bundled_legged_robot_exports(robot, tmp_path):
    """A layout from the robot's joints (sorted by name, a symmetric default pose), Isaac Lab's terms."""
    spec = SPECS / f"{robot}.symmetry.yaml"
    group = SymmetryGroup.load(spec)
    order = sorted(group.robot.joint_names)
    default = dict(zip(group.robot.joint_names, map(float, symmetric_pose(group, 13))))
    layout = {"joint_order": order, "default_joint_pos": default, "groups": {"policy": [
        {"term": "base_lin_vel", "rep": "R3"}, {"term": "base_ang_vel", "rep": "R3_pseudo"},
        {"term": "projected_gravity", "rep": "R3"}, {"term": "velocity_commands", "rep": "planar_command"},
        {"term": "joint_pos", "rep": "Q_js"}, {"term": "joint_vel", "rep": "TqQ_js"},
        {"term": "actions", "rep": "TqQ_js"}, {"term": "contact", "rep": "legs"},
        {"term": "height_scan", "rep": "grid", "shape": [11, 17], "axes": ["y", "x"]}]},
        "actions": {"rep": "TqQ_js"}}
    module = exported(tmp_path, spec, layout)
    assert module.ELEMENTS == tuple(e.name for e in group.elements if e.keeps_gravity)
    maps = build_maps(group, parse_layout(layout), spec)
    x = np.random.default_rng(14).standard_normal((4, maps.observations["policy"].dim))
    np.testing.assert_array_equal(blocks(module, x).reshape(-1, x.shape[1]), maps.observations["policy"].apply(x))
    assert_homomorphism(module, group, robot)
    gravity = np.tile([0.0, 0.0, -1.0], (1, 1))
    for k, name in enumerate(module.ELEMENTS):  # projected gravity stays -e_z under every exported element
        g_cols = slice(6, 9)
        x[:, g_cols] = gravity
        np.testing.assert_array_equal(blocks(module, x)[k][:, g_cols], np.tile(gravity, (4, 1)), err_msg=name)


# ----------------------------------------------------------------------------- layout options
def policy_layout(*terms, **top) -> dict:
    return {"joint_order": ISSUE_ORDER, "groups": {"policy": list(terms)}, **top}


ISSUE_ORDER = yaml.safe_load(ISSUE_LAYOUT)["joint_order"]


def test_a_joint_subset_maps_within_itself_and_must_be_closed(tmp_path):
    haa = ["RH_HAA", "LF_HAA", "LH_HAA", "RF_HAA"]
    spec = SPECS / "anymal.symmetry.yaml"
    full = exported(tmp_path, spec, policy_layout({"term": "v", "rep": "TqQ_js"}))
    (tmp_path / "sub").mkdir()
    sub = exported(tmp_path / "sub", spec, policy_layout({"term": "v", "rep": "TqQ_js", "joints": haa}))
    x = np.random.default_rng(15).standard_normal((5, 12))
    columns = [ISSUE_ORDER.index(n) for n in haa]
    np.testing.assert_array_equal(blocks(sub, x[:, columns]), blocks(full, x)[:, :, columns])
    line = refusal(tmp_path, spec, policy_layout({"term": "v", "rep": "TqQ_js", "joints": ["LF_HAA", "LH_HAA"]}))
    assert "element s_xz maps RF_HAA onto LF_HAA, but RF_HAA is not among the term's joints" in line


def test_leg_order_reorders_per_leg_terms(tmp_path):
    """Contact flags and feet positions in a simulator's foot order (here LF, RF, LH, RH)."""
    spec = SPECS / "anymal.symmetry.yaml"
    terms = ({"term": "contact", "rep": "legs"}, {"term": "feet", "rep": "legs*R3"})
    spec_order = exported(tmp_path, spec, policy_layout(*terms))
    (tmp_path / "b").mkdir()
    feet = ["LF_KFE", "RF_HAA", "LH_HFE", "RH_HAA"]  # any joint of a leg names it
    sim_order = exported(tmp_path / "b", spec, policy_layout(*terms, leg_order=feet))
    legs = [0, 2, 1, 3]  # spec instances LF, LH, RF, RH, in the order of `feet`
    columns = legs + [4 + 3 * leg + c for leg in legs for c in range(3)]
    x = np.random.default_rng(16).standard_normal((5, 16))
    reordered = np.empty_like(x)
    reordered[:, columns] = x  # sim column j holds spec column columns[j]
    np.testing.assert_array_equal(blocks(sim_order, x), blocks(spec_order, reordered)[:, :, columns])
    s_xz = sim_order.ELEMENTS.index("s_xz")
    np.testing.assert_array_equal(blocks(sim_order, x)[s_xz][:, :4], x[:, [1, 0, 3, 2]])  # LF<->RF, LH<->RH
    line = refusal(tmp_path, spec, policy_layout(*terms, leg_order=["LF_HAA", "LF_KFE", "LH_HAA", "RH_HAA"]))
    assert "leg_order must name one joint of each leg once" in line


def test_group_history_stacks_every_term_frame_by_frame(tmp_path):
    spec = SPECS / "anymal.symmetry.yaml"
    layout = {"joint_order": ISSUE_ORDER, "groups": {"policy": {"history": 3, "terms": [
        {"term": "w", "rep": "R3_pseudo"}, {"term": "q", "rep": "Q_js", "history": 2}]}}}
    module = exported(tmp_path, spec, layout)
    assert module.OBS_TERMS["policy"] == (("w", 9), ("q", 24))
    (tmp_path / "one").mkdir()
    single = exported(tmp_path / "one", spec, policy_layout({"term": "w", "rep": "R3_pseudo"},
                                                            {"term": "q", "rep": "Q_js"}))
    frames = np.random.default_rng(17).standard_normal((3, 4, 15))  # 3 frames of (w, q), 4 envs
    stacked = np.concatenate([frames[0, :, :3], frames[1, :, :3], frames[2, :, :3],
                              frames[0, :, 3:], frames[1, :, 3:]], axis=1)
    out = blocks(module, stacked)
    for f in range(3):
        np.testing.assert_array_equal(out[:, :, 3 * f:3 * f + 3], blocks(single, frames[f])[:, :, :3])
    for f in range(2):
        np.testing.assert_array_equal(out[:, :, 9 + 12 * f:21 + 12 * f], blocks(single, frames[f])[:, :, 3:])


# ----------------------------------------------------------------------------- the torch branch
FAKE_TORCH = '''
import numpy as np

long, float32, float64 = np.int64, np.float32, np.float64


class Tensor:
    """What the generated module uses of torch.Tensor, on numpy (views stay views)."""

    def __init__(self, a):
        self.a = a if isinstance(a, np.ndarray) else np.asarray(a)

    shape = property(lambda self: self.a.shape)
    ndim = property(lambda self: self.a.ndim)
    dtype = property(lambda self: self.a.dtype)
    device = property(lambda self: "cpu")

    def index_select(self, dim, index):
        return Tensor(np.take(self.a, index.a, axis=dim))

    def view(self, *shape):
        assert self.a.flags.c_contiguous, "torch's view needs a contiguous tensor"
        return Tensor(self.a.reshape(shape))

    def transpose(self, a, b):
        return Tensor(np.swapaxes(self.a, a, b))

    def reshape(self, *shape):
        return Tensor(self.a.reshape(shape))

    def clone(self):
        return Tensor(self.a.copy())

    def float(self):
        return Tensor(self.a.astype(np.float32))

    def __getitem__(self, key):
        return Tensor(self.a[_unwrap(key)])

    def __setitem__(self, key, value):
        self.a[_unwrap(key)] = value.a if isinstance(value, Tensor) else value

    def __mul__(self, other):
        return Tensor(self.a * other.a)

    def __add__(self, other):
        return Tensor(self.a + other.a)

    def __matmul__(self, other):
        return Tensor(self.a @ other.a)


def _unwrap(key):
    if isinstance(key, tuple):
        return tuple(_unwrap(k) for k in key)
    return key.a if isinstance(key, Tensor) else key


def is_floating_point(x):
    return x.a.dtype.kind == "f"


def as_tensor(a, dtype=None, device=None):
    return Tensor(np.array(a, dtype=dtype))
'''


@pytest.mark.parametrize("robot", ["anymal", "tripod"])
def test_the_torch_branch_equals_the_numpy_one(robot, synthetic, tmp_path, monkeypatch):
    """Torch is not installed here: a numpy-backed stand-in runs the branch's indexing and shapes."""
    import types

    fake = types.ModuleType("torch")
    exec(compile(FAKE_TORCH, "torch", "exec"), fake.__dict__)
    monkeypatch.setitem(sys.modules, "torch", fake)
    spec = synthetic[robot] if robot in synthetic else SPECS / f"{robot}.symmetry.yaml"
    group = SymmetryGroup.load(spec)
    layout = rich_layout(group, shuffled_order(group, 18))
    module = exported(tmp_path, spec, layout, "--elements", "all")
    x = np.random.default_rng(19).standard_normal((7, sum(s for _, s in module.OBS_TERMS["policy"])))
    a = x[:, :len(order := layout["joint_order"])]
    assert len(order) == len(group.robot.joints)
    obs_np, act_np = module.compute_symmetric_states(None, obs=x, actions=a)
    obs_t, act_t = module.compute_symmetric_states(None, obs=fake.Tensor(x), actions=fake.Tensor(a))
    assert isinstance(obs_t, fake.Tensor) and isinstance(act_t, fake.Tensor)
    np.testing.assert_allclose(obs_t.a, obs_np, atol=EXACT)
    np.testing.assert_allclose(act_t.a, act_np, atol=EXACT)


@pytest.mark.slow
def test_entry_point_exports_and_refuses(tmp_path):
    import subprocess

    spec, layout = SPECS / "anymal.symmetry.yaml", tmp_path / "layout.yaml"
    layout.write_text(ISSUE_LAYOUT)
    exe = [sys.executable, "-m", "morphoid.cli.app", "export", str(spec), "--layout", str(layout)]
    done = subprocess.run([*exe, "--to", "isaaclab", "-o", str(tmp_path / "s.py")], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0 and "elements e, s_yz, s_xz, r180_z; policy 235, actions 12" in done.stdout
    layout.write_text(ISSUE_LAYOUT.replace("LF_HAA, LH_HAA", "LH_HAA", 1))
    bad = subprocess.run([*exe, "--to", "index-map", "-o", str(tmp_path / "s.json")], capture_output=True,
                         text=True, timeout=120)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "joint_order lacks LF_HAA" in bad.stderr
    assert not (tmp_path / "s.json").exists()


@pytest.mark.parametrize("robot", ["solo12", "tripod"])
def test_planar_command_turns_as_a_velocity_and_a_yaw_rate(robot, synthetic, tmp_path):
    """(vx, vy, wz) maps as the linear velocity (vx, vy, 0) (R3) and the angular one (0, 0, wz) (R3_pseudo)."""
    spec = synthetic[robot] if robot in synthetic else SPECS / f"{robot}.symmetry.yaml"
    group = SymmetryGroup.load(spec)
    module = exported(tmp_path, spec, {"joint_order": list(group.robot.joint_names),
                                       "groups": {"policy": [{"term": "cmd", "rep": "planar_command"}]}},
                      "--elements", "all")
    command = np.random.default_rng(20).standard_normal((9, 3))
    out = blocks(module, command)
    n = len(command)
    lin = np.c_[command[:, :2], np.zeros(n)]
    ang = np.c_[np.zeros((n, 2)), command[:, 2]]
    expected = augment({"base_lin_vel": lin, "base_ang_vel": ang}, group, None, "all")
    for k in range(group.order):
        np.testing.assert_allclose(out[k][:, :2], expected["base_lin_vel"][k * n:(k + 1) * n, :2], atol=EXACT)
        np.testing.assert_allclose(out[k][:, 2], expected["base_ang_vel"][k * n:(k + 1) * n, 2], atol=EXACT)
        np.testing.assert_allclose(expected["base_lin_vel"][k * n:(k + 1) * n, 2], 0.0, atol=EXACT)  # stays planar


def test_the_readme_layout_is_the_issue_layout_and_exports(tmp_path):
    readme = (SPECS.parent / "README.md").read_text()
    section = readme.split("## RL training", 1)[1]
    block = section.split("```yaml\n", 1)[1].split("```", 1)[0]
    assert yaml.safe_load(block) == yaml.safe_load(ISSUE_LAYOUT)
    module = exported(tmp_path, SPECS / "anymal.symmetry.yaml", block)
    assert module.OBS_TERMS["policy"][-1] == ("height_scan", 187)


# ----------------------------------------------------------------------------- gait clock
GAITS = {  # each leg's phase offset in the gait [periods]
    "trot": {"LF_HAA": 0.0, "RH_HAA": 0.0, "RF_HAA": 0.5, "LH_HAA": 0.5},
    "pace": {"LF_HAA": 0.0, "LH_HAA": 0.0, "RF_HAA": 0.5, "RH_HAA": 0.5},
    "bound": {"LF_HAA": 0.0, "RF_HAA": 0.0, "LH_HAA": 0.5, "RH_HAA": 0.5},
    "pronk": {"LF_HAA": 0.0, "RF_HAA": 0.0, "LH_HAA": 0.0, "RH_HAA": 0.0},
}


def _contacts(clock: np.ndarray, offsets: list[float]) -> np.ndarray:
    """(N, legs): a foot is down in the first 60% of its own phase (an asymmetric duty factor)."""
    return ((clock[:, None] + np.asarray(offsets)[None]) % 1.0) < 0.6


def _clock_layout(gait: dict, encoding: str = "sin_cos") -> dict:
    order = list(SymmetryGroup.load(SPECS / "anymal.symmetry.yaml").robot.joint_names)
    term = {"term": "gait_clock", "rep": "clock", "phases": gait}
    if encoding != "sin_cos":
        term["encoding"] = encoding
    return {"joint_order": order, "groups": {"policy": [term, {"term": "foot_phase", "rep": "legs"}]},
            "leg_order": ["LF_HAA", "LH_HAA", "RF_HAA", "RH_HAA"]}


@pytest.mark.parametrize("gait", sorted(GAITS))
@pytest.mark.parametrize("encoding", ["sin_cos", "cos_sin"])
def test_a_gait_clock_shifts_as_the_legs_it_carries_step(gait, encoding):
    # Oracle: the image of a gait is leg pi(k) stepping as leg k did; the clock phi' whose contact
    # pattern is that image is found by search over 1/100 periods, never from the shift formula.
    group = SymmetryGroup.load(SPECS / "anymal.symmetry.yaml")
    legs = main_branch(group)
    layout = parse_layout(_clock_layout(GAITS[gait], encoding))
    maps = build_maps(group, layout)
    offsets = [GAITS[gait][group.robot.joint_names[root]] for root in legs.instances]
    clock = np.linspace(0.0, 1.0, 400, endpoint=False) + 0.0013
    sincos = np.column_stack([np.sin(2 * np.pi * clock), np.cos(2 * np.pi * clock)])
    per_leg = np.tile(clock[:, None], (1, 4))  # the foot_phase term, in leg_order, here equal
    x = np.column_stack([sincos if encoding == "sin_cos" else sincos[:, ::-1], per_leg])
    out = maps.observations["policy"].apply(x).reshape(len(maps.elements), len(clock), -1)
    for g, name in enumerate(maps.elements):
        carried = group.branch_permutations[name][legs.label]
        image = np.zeros_like(_contacts(clock, offsets))
        image[:, carried] = _contacts(clock, offsets)
        found = [s for s in np.arange(100) / 100 if np.array_equal(_contacts(clock + s, offsets), image)]
        assert found, (gait, name)
        # every shift within a sample spacing of the true one matches: their circular mean, to 1/100
        mean = np.angle(np.exp(2j * np.pi * np.array(found)).sum()) / (2 * np.pi)
        shifted = clock + np.round(mean * 100) / 100
        expected = np.column_stack([np.sin(2 * np.pi * shifted), np.cos(2 * np.pi * shifted)])
        got = out[g][:, :2] if encoding == "sin_cos" else out[g][:, 1::-1]
        np.testing.assert_allclose(got, expected, atol=1e-12)


def test_an_element_that_does_not_keep_the_gait_is_refused_naming_the_legs():
    # A lateral-sequence walk (LF 0, RH 1/4, RF 1/2, LH 3/4) is kept by the left-right mirror
    # (half a period) but not by the front-back one: LF onto LH shifts by 1/4, LH onto LF by 3/4.
    group = SymmetryGroup.load(SPECS / "anymal.symmetry.yaml")
    walk = {"LF_HAA": 0.0, "RH_HAA": 0.25, "RF_HAA": 0.5, "LH_HAA": 0.75}
    with pytest.raises(Exception, match=r"s_yz does not keep the gait of phases: it carries LF_HAA \(0\) onto "
                                        r"LH_HAA \(0.75\)"):
        build_maps(group, parse_layout(_clock_layout(walk)))
    kept = build_maps(restrict(group, ["e", "s_xz"]), parse_layout(_clock_layout(walk)))
    half = kept.observations["policy"].apply(np.array([[0.0, 1.0, 0, 0, 0, 0]]))[1]
    np.testing.assert_allclose(half[:2], [0.0, -1.0], atol=1e-12)


@pytest.mark.parametrize("phases, message", [
    (None, "a clock needs phases"),
    ({"LF_HAA": 0.0}, "phases must name one joint of each leg once"),
    ({"LF_HAA": 0, "LF_HFE": 0.5, "RF_HAA": 0, "RH_HAA": 0.5}, "phases must name one joint of each leg once"),
    ({"LF_HAA": float("nan"), "LH_HAA": 0, "RF_HAA": 0, "RH_HAA": 0}, "must be a finite number of periods"),
    ({"nope": 0.0}, "'nope', which is not in joint_order"),
])
def test_bad_clock_phases_are_one_clear_problem(tmp_path, phases, message):
    layout = _clock_layout(GAITS["trot"])
    term = layout["groups"]["policy"][0]
    if phases is None:
        del term["phases"]
    else:
        term["phases"] = phases
    result, out = export(tmp_path, SPECS / "anymal.symmetry.yaml", layout)
    assert result.exit_code == 2 and message in result.output and "Traceback" not in result.output
    assert not out.exists()


def test_the_generated_module_maps_a_clock_as_the_library(tmp_path):
    module = exported(tmp_path, SPECS / "anymal.symmetry.yaml", _clock_layout(GAITS["trot"]))
    x = np.array([[np.sin(0.3), np.cos(0.3), 0.1, 0.2, 0.3, 0.4]])
    got = blocks(module, x)
    maps = build_maps(SymmetryGroup.load(SPECS / "anymal.symmetry.yaml"), parse_layout(_clock_layout(GAITS["trot"])))
    assert list(module.ELEMENTS) == maps.elements
    np.testing.assert_allclose(got.reshape(-1, 6), maps.observations["policy"].apply(x), atol=1e-12)


def test_clock_phases_are_read_modulo_a_period_and_never_overflow(tmp_path):
    # 1.7e308 - (-1.7e308) overflows to inf, and inf % 1 is NaN: read modulo one period, no NaN
    # reaches the module; an int of 400 digits is a phase like any other, inf is refused.
    huge = {"LF_HAA": 1.7e308, "RH_HAA": 0, "RF_HAA": -1.7e308, "LH_HAA": 0.5}
    result, out = export(tmp_path, SPECS / "anymal.symmetry.yaml", _clock_layout(huge))
    if result.exit_code == 0:
        module = load_module(out)
        assert np.isfinite(blocks(module, np.array([[0.0, 1.0, 0, 0, 0, 0]]))).all()
    else:
        assert result.exit_code == 2 and "Traceback" not in result.output
    many = {"LF_HAA": 10**400, "RH_HAA": 0, "RF_HAA": 0.5, "LH_HAA": 0.5}
    assert parse_layout(_clock_layout(many)).groups["policy"][0].phases[0] == ("LF_HAA", 0.0)
    result, out = export(tmp_path, SPECS / "anymal.symmetry.yaml", _clock_layout({**many, "LF_HAA": float("inf")}))
    assert result.exit_code == 2 and "finite number of periods" in result.output


def test_a_checked_env_is_still_collected(tmp_path):
    import gc
    import weakref

    module = exported(tmp_path, SPECS / "anymal.symmetry.yaml", ISSUE_LAYOUT)

    class Env:
        scene = {"robot": type("R", (), {"joint_names": list(module.JOINT_ORDER)})()}

    env = Env()
    x = np.zeros((2, module.compute_symmetric_states(None, obs=np.zeros((1, 235)))[0].shape[1]))
    module.compute_symmetric_states(env, obs=x)
    assert id(env) in module._CHECKED
    alive = weakref.ref(env)
    del env
    gc.collect()
    assert alive() is None  # the module's record of the check does not keep the env
