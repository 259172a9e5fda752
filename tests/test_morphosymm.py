"""MorphoSymm interop, checked the way MorphoSymm uses a config (no MorphoSymm install needed).

The oracle is independent of morphoid.io.morphosymm: MorphoSymm's fixed generator isometries per
``group_label`` are written out below from its source (morpho-symm 0.1.10,
``utils/robot_utils.py``: ``generate_euclidean_space_representations`` on escnn's
``G.generators``), the joint action is MorphoSymm's (``center_state``: ``c = q_zero (-) q`` with
pinocchio's difference, ``c -> rho c``, uncentre), and pinocchio forward kinematics at random
configurations says whether the i-th entry really is the symmetry with the i-th isometry:
every frame of the mechanism (each actuated joint and the link it moves) must land on R times
a frame of the original configuration. Massless sensor frames fixed to the base (IMUs,
cameras) are not part of the mechanism and many are placed asymmetrically, so they are left out.
"""

from __future__ import annotations

import glob
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml
from markers import slow_after
from typer.testing import CliRunner

import morphoid
from morphoid.cli.app import app
from morphoid.errors import MorphoidError
from morphoid.io.morphosymm import CONVENTIONS, convention, morphosymm_config
from morphoid.robot.load import load_robot

runner = CliRunner()
SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
S_XZ, S_YZ, S_XY = np.diag([1.0, -1, 1]), np.diag([-1.0, 1, 1]), np.diag([1.0, 1, -1])
MORPHOSYMM_ISOMETRIES = {  # generator order of MorphoSymm's groups (see the module docstring)
    "C2": [S_XZ],  # CyclicGroup(2): irrep(0) + irrep(1) + trivial
    "K4": [S_XZ, S_YZ],  # Klein4: 'rectangle' + trivial, x and y swapped
    "D4": [np.diag([-1.0, -1, 1]), S_XZ],  # DihedralGroup(2): [rotation, reflection]
    "DH2": [S_XZ, S_YZ, S_XY],  # FullCylindricalDiscrete(2): hard-coded [hy, hx, hz]
}
EXACT_FK = 1e-7  # [m] per metre of robot size: exact elements agree to rounding
APPROX_FK = 0.1  # fraction of the robot's size: approximate elements (CAD offsets) stay below


def isometries(label: str) -> list[np.ndarray]:
    if label in MORPHOSYMM_ISOMETRIES:
        return MORPHOSYMM_ISOMETRIES[label]
    n = int(label[1:])  # C<n>: CyclicGroup(n), irrep(1) + trivial on element(1)
    c, s = np.cos(2 * np.pi / n), np.sin(2 * np.pi / n)
    return [np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])]


def generator_matrix(perm, reflection) -> np.ndarray:
    rho = np.zeros((len(perm), len(perm)))
    rho[np.arange(len(perm)), perm] = reflection
    return rho


def morphosymm_act(model, config, k, q):
    """MorphoSymm's g_k . q on pinocchio's q (joint part; the base stays where it is)."""
    nq_js = len(config["permutation_Q_js"][k])
    start = model.nq - nq_js
    neutral = pin.neutral(model)
    q_zero = neutral.copy()
    q_zero[start:] = np.array(config["q_zero"], dtype=float)[7:]
    d0 = pin.difference(model, neutral, q_zero)
    centred = pin.integrate(model, neutral, d0 - pin.difference(model, neutral, q))
    mapped = centred.copy()
    rho = generator_matrix(config["permutation_Q_js"][k], config["reflection_Q_js"][k])
    mapped[start:] = rho @ centred[start:]
    return pin.integrate(model, neutral, d0 - pin.difference(model, neutral, mapped))


def mechanism_frames(robot) -> list[int]:
    joints = {j.name for j in robot.joints}
    moved = {j.links[0] for j in robot.joints}
    return [i for i, f in enumerate(robot.model.frames)
            if (f.type == pin.FrameType.JOINT and f.name in joints)
            or (f.type == pin.FrameType.BODY and f.name in moved)]


def fk_errors(robot, config, k, rotations, samples=6, seed=0):
    """Worst distance [m] from R p_f(q) to the nearest frame at g_k.q, for each R in rotations."""
    model, data = robot.model, robot.model.createData()
    keep = mechanism_frames(robot)
    rng = np.random.default_rng(seed)
    lo = np.maximum(model.lowerPositionLimit, -3.0)
    hi = np.minimum(model.upperPositionLimit, 3.0)
    worst = np.zeros(len(rotations))
    for _ in range(samples):
        q = lo + (hi - lo) * rng.random(model.nq)
        q = pin.normalize(model, q)
        if robot.floating_base:
            q[:7] = [0, 0, 0, 0, 0, 0, 1]  # identity base: X_g X_B X_g^-1 is the identity too
        gq = morphosymm_act(model, config, k, q)
        pin.framesForwardKinematics(model, data, q)
        p = np.array([data.oMf[i].translation for i in keep])
        pin.framesForwardKinematics(model, data, gq)
        image = np.array([data.oMf[i].translation for i in keep])
        for r, R in enumerate(rotations):
            d = np.linalg.norm((p @ R.T)[:, None, :] - image[None, :, :], axis=2).min(axis=1)
            worst[r] = max(worst[r], d.max())
    return worst


def check_fk_pairing(group, config):
    """Every entry lands the frames on its own isometry, and on no other."""
    robot = load_robot(group.robot.name, fixed_base=group.robot.base == "fixed")
    label = config["group_label"]
    own = isometries(label)
    others = [e.R for e in group.elements[1:]]
    L = group.robot.length_scale
    for k, R in enumerate(own):
        wrong = [X for X in [*own, *others] if not np.allclose(X, R, atol=1e-6)]
        errors = fk_errors(robot, config, k, [R, *wrong])
        status = group.element(config["morphoid_generators"][k]).status
        bound = EXACT_FK * max(L, 1.0) if status == "exact" else APPROX_FK * L
        assert errors[0] <= bound, (group.robot.name, k, errors[0])
        assert np.all(errors[1:] > errors[0]), (group.robot.name, k, errors)
    return errors


@pytest.mark.parametrize("name, label", [("solo12", "DH2"), ("anymal", "K4"), ("bolt", "C2"),
                                         ("a1", "C2"), ("b1", "C2"), ("ur5", "C2"),
                                         ("kinova", "K4")])
def test_fk_pairs_every_entry_with_morphosymm_isometry(name, label):
    group = morphoid.SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")
    config = morphosymm_config(group).document
    assert config["group_label"] == label
    check_fk_pairing(group, config)


def test_morphoid_order_would_mispair_solo12_feet():
    """The pre-fix export wrote morphoid's generator order (s_xy first) for DH2, whose first
    generator is s_xz: MorphoSymm then applies the up/down mirror's entry as the sagittal one."""
    group = morphoid.SymmetryGroup.load(SPECS / "solo12.symmetry.yaml")
    config = morphosymm_config(group).document
    k = config["morphoid_generators"].index("s_xy")
    swapped = {**config, "permutation_Q_js": [config["permutation_Q_js"][k]],
               "reflection_Q_js": [config["reflection_Q_js"][k]]}
    right, wrong = fk_errors(load_robot("solo12"), swapped, 0, [S_XY, S_XZ])
    assert right < 1e-9 and wrong > 0.1  # [m]: the feet land tens of centimetres off


@pytest.mark.slow
def test_every_bundled_robot_exports_fully_a_subgroup_or_is_refused():
    full, partial, refused = [], [], []
    for path in sorted(glob.glob(str(SPECS / "*.symmetry.yaml"))):
        group = morphoid.SymmetryGroup.load(path)
        try:
            result = morphosymm_config(group)
        except MorphoidError as e:
            assert "\n" not in str(e) and group.robot.name in str(e)
            refused.append(group.robot.name)
            continue
        check_fk_pairing(result.plan.group, result.document)
        (partial if result.plan.left_out else full).append(group.robot.name)
        if result.plan.left_out:
            assert "left out" in result.notes[0]
    assert {"solo12", "solo8", "anymal", "kinova", "bolt", "a1", "b1"} <= set(full)
    assert {"ur5"} <= set(partial)
    assert {"hector", "iris", "panda", "pr2"} <= set(refused)


def test_convention_table_matches_the_independent_one():
    for label, rotations in MORPHOSYMM_ISOMETRIES.items():
        assert all(np.array_equal(a, b) for a, b in zip(CONVENTIONS[label].generators, rotations, strict=True))
    assert np.allclose(convention("C3").generators[0], isometries("C3")[0])
    assert convention("D8") is None and convention("DH4") is None and convention("C1") is None
    assert [CONVENTIONS[k].order for k in ("C2", "K4", "D4", "DH2")] == [2, 4, 4, 8]


# ----------------------------------------------------------------------------- audit
def export(spec: Path, out: Path, *extra: str):
    result = runner.invoke(app, ["export", str(spec), "--to", "morphosymm", "-o", str(out), *extra])
    assert result.exit_code == 0, result.output
    return yaml.safe_load(out.read_text())


@pytest.mark.parametrize("name", slow_after(["solo12", "anymal", "bolt", "a1"]))
def test_round_trip_export_then_audit_holds(name, tmp_path):
    out = tmp_path / f"{name}.yaml"
    export(SPECS / f"{name}.symmetry.yaml", out)
    result = runner.invoke(app, ["check", name, "--spec", str(out)])
    assert result.exit_code == 0, result.output
    assert "1 hold, 0 broken" in result.output


def test_a_wrong_sign_names_the_joint_and_the_corrected_entries(tmp_path):
    out = tmp_path / "anymal_b.yaml"
    config = export(SPECS / "anymal.symmetry.yaml", out)
    group = morphoid.SymmetryGroup.load(SPECS / "anymal.symmetry.yaml")
    joint = group.robot.joint_names.index("RH_KFE")
    right = list(config["reflection_TqQ_js"][1])
    config["reflection_TqQ_js"][1][joint] *= -1  # generator 2 of K4: s_yz
    config["reflection_Q_js"][1][joint] *= -1
    out.write_text(yaml.safe_dump(config))
    result = runner.invoke(app, ["check", "anymal", "--spec", str(out)])
    assert result.exit_code == 1, result.output
    text = " ".join(result.output.split())
    assert "s_yz (generator 2 of K4) does not hold" in text
    assert "joints with the wrong sign: RH_KFE" in text
    assert f"reflection_TqQ_js[1] = {right}" in text.replace("\n", "")


def test_entries_in_morphoid_order_are_caught(tmp_path):
    """The defect the export had: anymal's [s_yz, s_xz] under K4's [s_xz, s_yz]."""
    out = tmp_path / "anymal_b.yaml"
    config = export(SPECS / "anymal.symmetry.yaml", out)
    for key in ("permutation_Q_js", "reflection_Q_js", "permutation_TqQ_js", "reflection_TqQ_js"):
        config[key] = config[key][::-1]
    out.write_text(yaml.safe_dump(config))
    result = runner.invoke(app, ["check", "anymal", "--spec", str(out)])
    assert result.exit_code == 1, result.output
    assert "joints paired wrongly" in result.output


def wheeled_biped() -> str:
    """Pelvis, two legs (hip and knee about y), a wheel on each (continuous, axis +y on the left
    and -y on the right, so both roll forward with positive velocity): the pattern of wheeled
    bipeds whose hand-written configs keep the wheel velocity's sign under the mirror."""
    from tests.urdf_factory import _joint, _link, box_inertia

    s = '<robot name="wheeled_biped">\n'
    s += _link("pelvis", 3.0, (0, 0, 0.03), box_inertia(3.0, 0.15, 0.3, 0.1))
    for side, y in (("left", 1.0), ("right", -1.0)):
        s += _joint(f"{side}_hip", "revolute", "pelvis", f"{side}_thigh", (0.0, 0.1 * y, -0.05), axis=(0, 1, 0))
        s += _link(f"{side}_thigh", 0.5, (0.01, 0.01 * y, -0.1), box_inertia(0.5, 0.04, 0.04, 0.2))
        s += _joint(f"{side}_knee", "revolute", f"{side}_thigh", f"{side}_shin", (0, 0, -0.2), axis=(0, 1, 0))
        s += _link(f"{side}_shin", 0.3, (-0.01, 0.0, -0.1), box_inertia(0.3, 0.03, 0.03, 0.2))
        s += _joint(f"{side}_wheel", "continuous", f"{side}_shin", f"{side}_wheel_link", (0, 0.03 * y, -0.2),
                    axis=(0, int(y), 0))
        s += _link(f"{side}_wheel_link", 0.4, (0.0, 0.01 * y, 0.0), box_inertia(0.4, 0.1, 0.02, 0.1))
    return s + "</robot>\n"


def test_wheeled_biped_config_keeping_the_wheel_sign_is_corrected(tmp_path):
    urdf = tmp_path / "wheeled_biped.urdf"
    urdf.write_text(wheeled_biped())
    # joints (pinocchio order): left_hip, left_knee, left_wheel, right_hip, right_knee, right_wheel;
    # Q_js has (cos, sin) for each wheel: 8 coordinates
    config = {
        "defaults": ["base_robot", "_self_"], "name": "wheeled_biped", "group_label": "C2",
        "permutation_Q_js": [[4, 5, 6, 7, 0, 1, 2, 3]], "reflection_Q_js": [[1, 1, 1, 1, 1, 1, 1, 1]],
        "permutation_TqQ_js": [[3, 4, 5, 0, 1, 2]], "reflection_TqQ_js": [[1, 1, 1, 1, 1, 1]],
    }
    path = tmp_path / "wheeled_biped.yaml"
    path.write_text(yaml.safe_dump(config))
    result = runner.invoke(app, ["check", str(urdf), "--spec", str(path)])
    assert result.exit_code == 1, result.output
    text = " ".join(result.output.split())
    assert "joints with the wrong sign: left_wheel, right_wheel" in text
    assert "reflection_TqQ_js[0] = [1, 1, -1, 1, 1, -1]" in text
    assert "reflection_Q_js[0] = [1, 1, 1, -1, 1, 1, 1, -1]" in text
    # the corrected entries, written back, hold
    config["reflection_TqQ_js"] = [[1, 1, -1, 1, 1, -1]]
    config["reflection_Q_js"] = [[1, 1, 1, -1, 1, 1, 1, -1]]
    path.write_text(yaml.safe_dump(config))
    result = runner.invoke(app, ["check", str(urdf), "--spec", str(path)])
    assert result.exit_code == 0, result.output


@pytest.mark.parametrize("edit, message", slow_after([
    (lambda c: c.update(group_label="D8"), "group_label D8: not a group MorphoSymm builds"),
    (lambda c: c.update(permutation_TqQ_js=[[0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]]), "not a permutation"),
    (lambda c: c["reflection_TqQ_js"][0].__setitem__(0, 2), "reflection_TqQ_js[0][0]: 2 is not 1 or -1"),
    (lambda c: c.update(q_zero=[0.0] * 5), "q_zero: expected 7 + 12 entries"),
    (lambda c: c["q_zero"].__setitem__(8, "__import__('os')"), "q_zero[8]"),
    (lambda c: c.update(permutation_Q_js=[[1, 2]]), "permutation_Q_js[0]: expected 12 numbers"),
], fast=3))
def test_bad_configs_are_one_line_exit_2(edit, message, tmp_path):
    out = tmp_path / "bolt.yaml"
    config = export(SPECS / "solo12.symmetry.yaml", tmp_path / "solo.yaml")
    config["group_label"] = "C2"
    for key in ("permutation_Q_js", "reflection_Q_js", "permutation_TqQ_js", "reflection_TqQ_js"):
        config[key] = config[key][:1]
    edit(config)
    out.write_text(yaml.safe_dump(config))
    result = runner.invoke(app, ["check", "solo12", "--spec", str(out)])
    assert result.exit_code == 2, result.output
    assert message in result.output and "Traceback" not in result.output


def _a1_limits_ignored(tmp_path):
    """a1 with the elements that turn its thighs outside their ranges (C2h, not a MorphoSymm group)."""
    path = tmp_path / "a1_all.symmetry.yaml"
    morphoid.identify("a1", ignore_limits=True).save(path)
    return path


def test_subgroup_options_pick_what_is_exported(tmp_path):
    out = tmp_path / "solo.yaml"
    config = export(SPECS / "solo12.symmetry.yaml", out, "--elements", "gravity")
    assert config["group_label"] == "K4" and config["morphoid_generators"] == ["s_xz", "s_yz"]
    config = export(SPECS / "solo12.symmetry.yaml", out, "--elements", "e,s_xz", "--name", "solo_c2")
    assert config["group_label"] == "C2" and config["name"] == "solo_c2"
    result = runner.invoke(app, ["export", str(_a1_limits_ignored(tmp_path)), "--to", "morphosymm",
                                 "-o", str(out), "--elements", "e,s_xz,r180_y,i"])
    # the library error (ExportError), one line with exit code 2 in-process as from the console script
    assert result.exit_code == 2 and result.stderr.count("\n") == 1
    assert "the largest it can is C2: --elements e,s_xz" in result.stderr


def test_export_notes_what_was_left_out_and_refuses_without_joints(tmp_path):
    result = runner.invoke(app, ["export", str(_a1_limits_ignored(tmp_path)), "--to", "morphosymm",
                                 "-o", str(tmp_path / "a1.yaml"), "-e", "all"])
    assert result.exit_code == 0
    assert "left out r180_y, i" in " ".join(result.output.split())
    assert "Left out" in (tmp_path / "a1.yaml").read_text()
    out = tmp_path / "hector.yaml"
    result = runner.invoke(app, ["export", str(SPECS / "hector.symmetry.yaml"), "--to", "morphosymm",
                                 "-o", str(out)])
    assert result.exit_code == 2 and not out.exists()
    assert "hector has no joints" in result.stderr


@pytest.mark.slow
def test_refusal_is_one_line_and_exit_2_from_the_command_line(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "panda.yaml"
    done = subprocess.run([sys.executable, "-m", "morphoid.cli.app", "export", str(SPECS / "panda.symmetry.yaml"),
                           "--to", "morphosymm", "-o", str(out)], capture_output=True, text=True,
                          cwd=Path(__file__).resolve().parents[1])
    assert done.returncode == 2 and not out.exists()
    assert done.stderr.count("\n") == 1 and "r180_z" in done.stderr


@pytest.mark.parametrize("name", slow_after(["solo12", "anymal", "bolt", "kinova"]))
def test_npz_offsets_and_q_zero_agree_to_the_digit(name, tmp_path):
    """offset_Q_js[g] = (I - rep_Q_js[g]) q_zero exactly, not modulo 2 pi (Solo's hind hips)."""
    from morphoid.io.artifacts import load_artifacts
    from morphoid.io.spec import save_spec

    group = morphoid.SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")
    spec = tmp_path / f"{name}.symmetry.yaml"
    save_spec(group, spec)
    arrays = load_artifacts(spec)
    config = export(spec, tmp_path / "config.yaml", "-e", "all")  # q_zero of the whole group
    q_zero = np.array(config["q_zero"][7:])
    revolute = arrays["periodic_Q_js"] | ~np.array([k == "continuous" for _, k, nq, _ in group.robot.joints
                                                    for _ in range(nq)])
    for g in range(group.order):
        expected = (np.eye(len(q_zero)) - arrays["rep_Q_js"][g]) @ q_zero
        assert np.allclose(arrays["offset_Q_js"][g][revolute], expected[revolute], atol=1e-12, rtol=0)


def test_a_label_larger_than_the_robot_group_cannot_hold(tmp_path):
    """Bolt has only the sagittal mirror: a K4 config's s_yz entry is refuted by the dynamics."""
    out = tmp_path / "bolt.yaml"
    config = export(SPECS / "bolt.symmetry.yaml", out)
    config["group_label"] = "K4"
    for key in ("permutation_Q_js", "reflection_Q_js", "permutation_TqQ_js", "reflection_TqQ_js"):
        config[key] = [config[key][0], list(range(6)) if key.startswith("perm") else [1] * 6]
    out.write_text(yaml.safe_dump(config))
    result = runner.invoke(app, ["check", "bolt", "--spec", str(out)])
    assert result.exit_code == 1, result.output
    text = " ".join(result.output.split())
    assert "s_yz (generator 2 of K4) does not hold" in text and "K4 cannot hold" in text
