"""Issue 20 item 7: one default and one spelling across commands (decompose -e, --format, --q)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.robot.load import load_robot

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[1]
SOLO = ROOT / "robot_specs" / "solo12.symmetry.yaml"
ENERGY_RTOL = 1e-9  # sums of the same quadratic form in two bases: round-off only


@pytest.fixture(scope="module")
def solo_walk(tmp_path_factory):
    rng = np.random.default_rng(3)
    n = 40
    q = np.zeros((n, 19))
    q[:, 6] = 1.0
    q[:, 7:] = rng.uniform(-1, 1, (n, 12))
    v = rng.normal(size=(n, 18))
    path = tmp_path_factory.mktemp("walk") / "walk.npz"
    np.savez(path, pos=q, vel=v, dt=np.array(0.01))
    return path, q, v


def _joint_rep(name: str) -> np.ndarray:
    """rho(g) on joint velocities from the spec's perm and sign: (g.v)_i = sign_i v[perm_i]."""
    element = next(e for e in yaml.safe_load(SOLO.read_text())["group"]["elements"] if e["name"] == name)
    perm, sign = element["joint_space"]["perm"], element["joint_space"]["sign"]
    rho = np.zeros((len(perm), len(perm)))
    rho[np.arange(len(perm)), perm] = sign
    return rho


def test_decompose_elements_decomposes_under_the_subgroup(solo_walk):
    path, q, v = solo_walk
    result = runner.invoke(app, ["decompose", str(path), "-s", str(SOLO), "-e", "e,s_xz", "--q", "pos",
                                 "--v", "vel", "--format", "json"])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert [s["dim"] for s in doc["subspaces"]] == [6, 6]
    # oracle: the projectors (I +- rho(s_xz)) / 2 built from the spec's joint map, M from pinocchio
    model = load_robot("solo12").model
    data = model.createData()
    rho = _joint_rep("s_xz")
    energies = {+1: [], -1: []}
    for qi, vi in zip(q, v, strict=True):
        m_jj = pin.crba(model, data, qi)[6:, 6:]
        m_jj = np.triu(m_jj) + np.triu(m_jj, 1).T
        for sign in (+1, -1):
            part = 0.5 * (vi[6:] + sign * rho @ vi[6:])
            energies[sign].append(0.5 * part @ m_jj @ part)
    expected = sorted(0.01 * np.sum(energies[s]) for s in (+1, -1))  # with dt: dt * sum, as documented
    measured = sorted(s["kinetic_energy"] for s in doc["subspaces"])
    assert np.allclose(measured, expected, rtol=ENERGY_RTOL, atol=0)


def test_decompose_elements_refuses_a_set_that_is_not_a_subgroup(solo_walk):
    path, _, _ = solo_walk
    result = runner.invoke(app, ["decompose", str(path), "-s", str(SOLO), "-e", "s_xz,r180_z", "--q", "pos",
                                 "--v", "vel"])
    assert result.exit_code == 2 and "add s_yz" in result.stderr and result.stderr.count("\n") == 1


def test_decompose_names_arrays_with_the_configuration_spelling(solo_walk):
    path, _, _ = solo_walk
    result = runner.invoke(app, ["decompose", str(path), "-s", str(SOLO), "--v", "vel"])
    assert result.exit_code == 2
    assert result.stderr.endswith("name yours with --q NAME\n"), result.stderr


# ----------------------------------------------------------------------------- one default: gravity
GZ = np.array([0.0, 0.0, 1.0])
GRAVITY_ATOL = 1e-9  # R is orthogonal to 1e-12 in the spec; R e_z either is e_z or is >= sqrt(2) away


def _gravity_keeping_from_R(spec: Path) -> list[str]:
    """The oracle: the elements whose isometry maps the vertical onto itself, read off R alone."""
    elements = yaml.safe_load(spec.read_text())["group"]["elements"]
    return [e["name"] for e in elements if np.allclose(np.array(e["R"]) @ GZ, GZ, atol=GRAVITY_ATOL)]


def test_python_augment_defaults_to_the_gravity_keeping_elements():
    import warnings

    import morphoid

    group = morphoid.SymmetryGroup.load(SOLO)
    v = np.random.default_rng(0).normal(size=(5, 12))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the default warns about nothing
        out = morphoid.augment({"v_js": v}, group)
    used = [group.names[g] for g in dict.fromkeys(out["element"].tolist())]
    assert used == _gravity_keeping_from_R(SOLO) == ["e", "s_xz", "s_yz", "r180_z"]
    turning = [n for n in group.names if n not in used]
    with pytest.warns(morphoid.errors.GravityWarning, match=", ".join(turning) + " turn gravity"):
        every = morphoid.augment({"v_js": v}, group, elements="all")
    assert len(every["element"]) == group.order * 5



@pytest.fixture(scope="module")
def solo_layout(tmp_path_factory):
    from morphoid.symmetry.group import SymmetryGroup

    names = list(SymmetryGroup.load(SOLO).robot.joint_names)
    path = tmp_path_factory.mktemp("layout") / "layout.yaml"
    path.write_text(yaml.safe_dump({"joint_order": names, "groups": {"policy": [{"term": "joint_vel", "rep": "TqQ_js"}]},
                                    "actions": {"rep": "TqQ_js"}}))
    return path


def test_every_command_warns_in_the_same_words_when_elements_turn_gravity(tmp_path, solo_layout):
    data = tmp_path / "d.npz"
    np.savez(data, v_js=np.zeros((3, 12)))
    runs = {
        "augment": ["augment", str(data), "-s", str(SOLO), "-e", "all", "-o", str(tmp_path / "a.npz")],
        "morphosymm": ["export", str(SOLO), "--to", "morphosymm", "-e", "all", "-o", str(tmp_path / "s.yaml")],
        "isaaclab": ["export", str(SOLO), "--to", "isaaclab", "--layout", str(solo_layout), "-e", "all",
                     "-o", str(tmp_path / "s.py")],
        "index-map": ["export", str(SOLO), "--to", "index-map", "--layout", str(solo_layout), "-e", "all",
                      "-o", str(tmp_path / "s.json")],
    }
    warnings = {}
    for what, argv in runs.items():
        result = runner.invoke(app, argv)
        assert result.exit_code == 0, (what, result.output)
        warnings[what] = [w.split(" leaves them out")[0] for w in " ".join(result.stdout.split()).split("warning: ")[1:]]
        assert len(warnings[what]) == 1, (what, result.stdout)
    first = warnings["augment"][0]
    assert first.startswith("s_xy, r180_x, r180_y, i turn gravity (R g != g)")
    assert first.endswith("--elements gravity, the default,")
    assert all(lines == [first] for lines in warnings.values()), warnings


@pytest.mark.parametrize("to", ["morphosymm", "isaaclab"])
def test_exports_default_to_the_gravity_keeping_elements_and_say_what_they_leave_out(to, tmp_path, solo_layout):
    keep = _gravity_keeping_from_R(SOLO)
    argv = ["export", str(SOLO), "--to", to, "-o", str(tmp_path / ("s.yaml" if to == "morphosymm" else "s.py"))]
    if to != "morphosymm":
        argv[4:4] = ["--layout", str(solo_layout)]
    result = runner.invoke(app, argv)
    assert result.exit_code == 0, result.output
    text = " ".join(result.stdout.split())
    assert "warning:" not in text
    assert "note: left out s_xy, r180_x, r180_y, i: they turn gravity (R g != g)" in text
    assert "--elements all includes them" in text
    if to == "morphosymm":
        config = yaml.safe_load((tmp_path / "s.yaml").read_text())
        assert config["group_label"] == "K4" and set(config["morphoid_generators"]) <= set(keep)
    else:
        assert f"elements {', '.join(keep)};" in text


# ----------------------------------------------------------------------------- --expect-group by structure
# textbook orders and numbers of involutions, independent of morphoid's labelling
KLEIN = (4, 3)  # C2xC2: order 4, three elements of order 2
SYNONYMS = {
    KLEIN: ["K4", "k4", "V4", "C2v", "c2v", "D2", "C2h", "c2xc2", "C2 x C2", "C2xC2"],
    (8, 7): ["C2xC2xC2", "D2h", "DH2", "dh2", "c2xc2xc2"],
    (2, 1): ["C2", "Cs", "Ci", "cs", "D1", "Z2", "S2"],
    (8, 5): ["D4", "C4v", "D2d", "d4"],  # the dihedral group of order 8: four reflections and r^2
    (24, 9): ["S4", "Td", "O"],
    (12, 7): ["D6", "D3xC2", "C6v", "D3d", "D3h"],
    (6, 1): ["C6", "C2xC3", "S6", "C3h"],  # cyclic of order 6: one involution
}


@pytest.mark.parametrize(("signature", "name"), [(sig, n) for sig, names in SYNONYMS.items() for n in names])
def test_a_group_name_is_read_as_its_group(signature, name):
    from morphoid.algebra.group_names import group_structure, named_group

    group = named_group(name)
    assert (group.order, int((group.element_orders == 2).sum())) == signature
    assert len({group_structure(n) for n in SYNONYMS[signature]}) == 1


@pytest.mark.parametrize("label", ["K4", "C2v", "D2", "c2xc2"])
def test_check_expect_group_compares_by_structure(label):
    result = runner.invoke(app, ["check", "kinova", "--expect-group", label])  # kinova: C2xC2 (C2v)
    assert result.exit_code == 0, result.output
    assert "group-changed" not in result.output


def test_check_expect_group_names_the_structure_when_it_differs():
    result = runner.invoke(app, ["check", "kinova", "--expect-group", "D2h"])
    assert result.exit_code == 1
    assert "group-changed: group C2xC2 (order 4)" in result.output and "expected D2h (C2xC2xC2)" in result.output


@pytest.mark.parametrize("label", ["xyz", "C0", "Q12", "C2xfoo", "", "C241"])
def test_check_refuses_a_name_that_names_no_group(label):
    result = runner.invoke(app, ["check", "kinova", "--expect-group", label])
    assert result.exit_code == 2, result.output
    assert result.stderr.startswith(f"morphoid: error: --expect-group {label} names ") and result.stderr.count("\n") == 1
    assert result.stdout == ""
