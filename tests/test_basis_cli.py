"""``morphoid basis`` and ``morphoid export --to morphosymm``.

The MorphoSymm export is checked the way MorphoSymm would use it: rebuild each generator's
matrix ``rho[i, perm[i]] = reflection[i]`` from the exported lists, centre joint positions at
``q_zero`` (MorphoSymm's ``center_state``: ``q_zero - q``, angle differences for continuous
joints), and compare with the spec's own affine action on random configurations.
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

import morphoid
from morphoid.cli.app import app
from morphoid.errors import ExportError, UnknownRepresentation
from morphoid.io.morphosymm import morphosymm_label, morphosymm_name
from morphoid.reps.fixed_point import joint_fixed_point
from morphoid.symmetry.action import joint_space_affine
from morphoid.symmetry.group import SymmetryGroup

runner = CliRunner()
EXACT = 1e-12
ANGLE_TOL = 1e-9


@pytest.fixture(scope="module")
def specs(tmp_path_factory, solo12_group):
    """Spec YAMLs (with their NPZ) of robots with offsets, continuous joints and reflections."""
    folder = tmp_path_factory.mktemp("specs")
    out = {}
    for name in ("solo12", "bolt", "kinova", "double_pendulum_continuous"):
        result = runner.invoke(app, ["identify", name, "-o", str(folder / f"{name}.symmetry.yaml")])
        assert result.exit_code == 0, result.output
        out[name] = folder / f"{name}.symmetry.yaml"
    return out


# ----------------------------------------------------------------------------- basis
def test_basis_table_shows_the_subspaces(specs):
    result = runner.invoke(app, ["basis", str(specs["solo12"])])
    assert result.exit_code == 0, result.output
    for text in ("TqQ_js (12 dims) of solo12", "C2xC2xC2 (order 8)", "A4", "A7",
                 "all legs synchronized", "diagonal legs synchronized", "validated"):
        assert text in result.output


def test_basis_json_for_the_k4_subgroup(specs):
    result = runner.invoke(app, ["basis", str(specs["solo12"]), "--format", "json",
                                 "--elements", "e,s_xz,s_yz,r180_z"])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["group"] == "C2xC2" and doc["order"] == 4 and doc["rep"] == "TqQ_js"
    assert [s["dim"] for s in doc["subspaces"]] == [3, 3, 3, 3]
    assert [s["symmetry_pattern"] for s in doc["subspaces"]] == [
        "all legs synchronized", "left and right legs synchronized",
        "front and back legs synchronized", "diagonal legs synchronized"]
    assert doc["descriptions"] == "world motion of the branch ends"
    # as decompose names them: the front/back mirror s_yz reverses fore-aft, so "all legs synchronized"
    # (every chi = +1) swings the front pair against the hind pair, a bound
    assert [s["world_motion"]["fore-aft"] for s in doc["subspaces"]] == [
        "front and hind pairs in phase (bound-like)", "all legs in phase (pronk-like)",
        "diagonal pairs in phase (trot-like)", "same-side pairs in phase (pace-like)"]
    assert max(doc["residuals"].values()) < 1e-10


@pytest.mark.parametrize("rep", ["Q_js", "legs*R3", "TqQ_js+TqQ_js+R3+R3_pseudo", "regular"])
def test_basis_of_other_representations(specs, rep):
    result = runner.invoke(app, ["basis", str(specs["solo12"]), "--rep", rep, "--format", "json"])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert sum(s["dim"] for s in doc["subspaces"]) == doc["dim"]
    assert doc["affine"] == (rep == "Q_js")


def one_error_line(result) -> str:
    """The single stderr line of a refused command (exit 2, in-process as from the console script)."""
    lines = result.stderr.splitlines()
    assert result.exit_code == 2 and len(lines) == 1 and lines[0].startswith("morphoid: error: "), result.output
    return lines[0]


def test_basis_errors_are_one_line_and_exit_2(specs):
    result = runner.invoke(app, ["basis", str(specs["solo12"]), "--rep", "torques"])
    with pytest.raises(UnknownRepresentation) as library:
        SymmetryGroup.load(specs["solo12"]).rep("torques")
    assert one_error_line(result) == f"morphoid: error: {library.value}"
    result = runner.invoke(app, ["basis", str(specs["solo12"]), "--elements", "e,s_xz,s_yz"])
    assert "add r180_z" in one_error_line(result)


def entry_point() -> list[str]:
    installed = Path(sys.executable).with_name("morphoid")
    return [str(installed)] if installed.exists() else [sys.executable, "-m", "morphoid.cli.app"]


@pytest.mark.slow
def test_installed_entry_point_maps_errors_to_exit_2(specs):
    ok = subprocess.run([*entry_point(), "basis", str(specs["bolt"]), "--format", "json"],
                        capture_output=True, text=True, check=False)
    assert ok.returncode == 0, ok.stderr
    assert json.loads(ok.stdout)["subspaces"][1]["symmetry_pattern"] == "left and right legs in anti-phase"
    bad = subprocess.run([*entry_point(), "basis", str(specs["bolt"]), "--rep", "torques"],
                         capture_output=True, text=True, check=False)
    assert bad.returncode == 2
    assert bad.stderr.count("\n") == 1 and "valid names" in bad.stderr and "TqQ_js" in bad.stderr


# ----------------------------------------------------------------------------- export
def centred(q_js: np.ndarray, q_zero_js: np.ndarray, joints) -> np.ndarray:
    """MorphoSymm's centre_state on the joint part: q_zero - q, per joint's manifold."""
    out, k = [], 0
    for _, kind, _, _ in joints:
        if kind == "continuous":
            t = np.arctan2(q_js[..., k + 1], q_js[..., k])
            t0 = np.arctan2(q_zero_js[k + 1], q_zero_js[k])
            out += [np.cos(t0 - t), np.sin(t0 - t)]
            k += 2
        else:
            out.append(q_zero_js[k] - q_js[..., k])
            k += 1
    return np.stack(out, axis=-1)


def random_q(joints, rng, n=32) -> np.ndarray:
    columns = []
    for _, kind, _, _ in joints:
        t = rng.uniform(-np.pi, np.pi, n)
        columns += [np.cos(t), np.sin(t)] if kind == "continuous" else [t]
    return np.column_stack(columns)


def generator_matrix(perm, reflection) -> np.ndarray:
    """MorphoSymm's gen_permutation_matrix: rho[i, perm[i]] = reflection[i]."""
    rho = np.zeros((len(perm), len(perm)))
    rho[np.arange(len(perm)), perm] = reflection
    return rho


@pytest.mark.parametrize("robot", ["solo12", "bolt", "kinova", "double_pendulum_continuous"])
def test_morphosymm_export_reproduces_the_joint_space_action(specs, robot, tmp_path):
    out = tmp_path / f"{robot}.yaml"
    result = runner.invoke(app, ["export", str(specs[robot]), "--to", "morphosymm", "-o", str(out), "-e", "all"])
    assert result.exit_code == 0, result.output
    config = yaml.safe_load(out.read_text())
    group = morphoid.SymmetryGroup.load(specs[robot])
    joints = group.robot.joints
    assert config["name"] == (morphosymm_name(robot) or robot)
    assert config["morphoid_robot"] == robot and len(config["morphoid_generators"]) == len(group.generators)
    assert config["defaults"] == ["base_robot", "_self_"]
    nq = sum(j[2] for j in joints)
    q_zero = np.array(config.get("q_zero", [0.0] * 6 + [1.0] + [0.0] * nq))
    assert len(q_zero) == 7 + nq
    q_zero_js = q_zero[7:]
    rng = np.random.default_rng(7)
    qs = random_q(joints, rng)
    periodic = np.array([k == "revolute" for _, k, nq_i, _ in joints for _ in range(nq_i)])
    for k, name in enumerate(config["morphoid_generators"]):
        action = group.element(name).action
        rho_v = generator_matrix(config["permutation_TqQ_js"][k], config["reflection_TqQ_js"][k])
        v = rng.normal(size=len(joints))
        assert np.allclose(rho_v @ v, action.sign * v[action.perm], atol=EXACT)
        rho_q = generator_matrix(config["permutation_Q_js"][k], config["reflection_Q_js"][k])
        A, b = joint_space_affine(joints, action)
        image = qs @ A.T + b  # the spec's action
        lhs, rhs = centred(image, q_zero_js, joints), centred(qs, q_zero_js, joints) @ rho_q.T
        diff = lhs - rhs
        diff[:, periodic] = (diff[:, periodic] + np.pi) % (2 * np.pi) - np.pi
        assert np.abs(diff).max() < ANGLE_TOL, name
    # The generators' matrices extend to a homomorphism of the spec's group (what MorphoSymm's
    # group_rep_from_gens assumes): words along the Cayley table give rho(gh) = rho(g) rho(h).
    gens = {name: generator_matrix(config["permutation_Q_js"][k], config["reflection_Q_js"][k])
            for k, name in enumerate(config["morphoid_generators"])}
    rho = {0: np.eye(nq)}
    frontier = [0]
    while frontier:
        g = frontier.pop(0)
        for name, m in gens.items():
            gh = int(group.cayley[g, group.names.index(name)])
            if gh not in rho:
                rho[gh] = rho[g] @ m
                frontier.append(gh)
    assert len(rho) == group.order
    for g in range(group.order):
        for h in range(group.order):
            assert np.array_equal(rho[int(group.cayley[g, h])], rho[g] @ rho[h])


def test_solo12_export_centres_the_hip_flexions_at_a_right_angle(specs, tmp_path):
    out = tmp_path / "solo.yaml"
    runner.invoke(app, ["export", str(specs["solo12"]), "--to", "morphosymm", "-o", str(out), "-e", "all"])
    config = yaml.safe_load(out.read_text())
    assert config["group_label"] == "DH2"
    hfe = np.array(config["q_zero"][7:])[1::3]
    assert np.allclose(np.abs(hfe), np.pi / 2)
    assert config["morphoid_generators"] == ["s_xz", "s_yz", "s_xy"]  # DH2's order
    assert config["permutation_kin_chain"][0] == [1, 0, 3, 2]  # s_xz swaps left and right
    assert config["permutation_kin_chain"][1] == [2, 3, 0, 1]  # s_yz swaps front and back


def test_export_default_output_and_unknown_format(specs):
    result = runner.invoke(app, ["export", str(specs["bolt"]), "--to", "morphosymm"])
    assert result.exit_code == 0, result.output
    assert specs["bolt"].with_name("bolt.yaml").is_file()  # the name MorphoSymm loads it by
    assert "load_symmetric_system(robot_name='bolt')" in " ".join(result.output.split())
    result = runner.invoke(app, ["export", str(specs["bolt"]), "--to", "escnn"])
    assert "valid formats: morphosymm" in one_error_line(result)


def test_offsets_no_zero_configuration_absorbs_are_refused():
    """A revolute joint turned by a half turn without reflection has no fixed point."""
    group = morphoid.identify("double_pendulum")
    s_xz = group.elements[1]
    turned = dataclasses.replace(s_xz, action=dataclasses.replace(
        s_xz.action, sign=np.array([1.0, -1.0]), offset=np.array([np.pi, 0.0])))
    broken = dataclasses.replace(group, elements=(group.elements[0], turned))
    with pytest.raises(ExportError, match="joint joint1: element s_xz"):
        joint_fixed_point(broken)


@pytest.mark.parametrize("label, expected", [("C2", "C2"), ("C3", "C3"), ("C2xC2", "K4"),
                                              ("C2xC2xC2", "DH2"), ("D2", "D4"), ("D3", None),
                                              ("D4xC2", None), ("C2xC4", None), ("C1", None)])
def test_morphosymm_group_labels(label, expected):
    assert morphosymm_label(label) == expected
