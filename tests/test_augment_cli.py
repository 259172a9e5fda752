"""``morphoid augment``: exit codes, key lines, the written file, and bad input (one line, exit 2,
no file). The mathematics is in test_augment.py; here the file round-trips through the command.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from markers import slow_after
from typer.testing import CliRunner

from morphoid import SymmetryGroup
from morphoid.cli.app import app
from morphoid.io.arrays import load_arrays

runner = CliRunner()
SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
SOLO12 = str(SPECS / "solo12.symmetry.yaml")
N = 16


@pytest.fixture()
def dataset(tmp_path) -> Path:
    rng = np.random.default_rng(0)
    path = tmp_path / "walk.npz"
    np.savez(path, q_js=rng.uniform(-1, 1, (N, 12)), v_js=rng.normal(size=(N, 12)),
             base_ang_vel=rng.normal(size=(N, 3)), contact=rng.random((N, 4)) > 0.5,
             feet_pos=rng.normal(size=(N, 10, 12)), base_quat=rng.normal(size=(N, 4)), energy=rng.random(N))
    return path


def files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_augment_keeps_gravity_by_default(dataset, tmp_path):
    # Solo12's group has order 8; four elements turn gravity (the up/down mirror and its products)
    out = tmp_path / "aug_gravity.npz"
    result = runner.invoke(app, ["augment", str(dataset), "--spec", SOLO12, "--field", "base_quat=quat",
                                 "--field", "energy=invariant", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert f"solo12: {N} samples x 4 elements = {4 * N} samples" in result.output
    assert "left out s_xy, r180_x, r180_y, i: they turn gravity" in result.output
    augmented = load_arrays(out)
    group = SymmetryGroup.load(SOLO12)
    kept = [group.names[k] for k in sorted(set(augmented["element"].tolist()))]
    assert kept == ["e", "s_xz", "s_yz", "r180_z"]
    assert all(group.element(n).verification.preserves_gravity for n in kept)


def test_augment_writes_every_element(dataset, tmp_path):
    out = tmp_path / "aug.npz"
    result = runner.invoke(app, ["augment", str(dataset), "--spec", SOLO12, "--field", "base_quat=quat",
                                 "--field", "energy=invariant", "--elements", "all", "-o", str(out)])
    assert result.exit_code == 0, result.output
    for text in (f"solo12: {N} samples x 8 elements = {8 * N} samples", "contact", "legs (default)",
                 "legs*R3 (default)", "quat", "C2xC2xC2 (order 8)", "originals first", f"wrote {out}",
                 "warning: s_xy, r180_x, r180_y, i turn gravity"):
        assert text in result.output, text
    original, augmented = load_arrays(dataset), load_arrays(out)
    assert augmented["element"].tolist() == np.repeat(np.arange(8), N).tolist()
    assert augmented["element_names"].tolist() == SymmetryGroup.load(SOLO12).names
    assert augmented["feet_pos"].shape == (8 * N, 10, 12) and augmented["contact"].dtype == bool
    for name, x in original.items():
        np.testing.assert_array_equal(augmented[name][:N], x)


def test_augment_a_subset_from_csv(tmp_path):
    rng = np.random.default_rng(1)
    v, w = rng.normal(size=(5, 12)), rng.normal(size=(5, 3))
    header = ",".join([f"v_js_{i}" for i in range(12)] + [f"omega_{i}" for i in range(3)] + ["label"])
    rows = [",".join(repr(float(x)) for x in [*v[n], *w[n], float(n % 2)]) for n in range(5)]
    data = tmp_path / "imu.csv"
    data.write_text(header + "\n" + "\n".join(rows) + "\n")
    result = runner.invoke(app, ["augment", str(data), "-s", SOLO12, "-f", "omega=R3_pseudo", "-f", "label=invariant",
                                 "--elements", "s_xz"])
    assert result.exit_code == 0, result.output
    out = load_arrays(tmp_path / "imu.augmented.npz")
    assert out["element"].tolist() == [0] * 5 + [3] * 5
    np.testing.assert_array_equal(out["omega"][5:], w * [-1, 1, -1])  # s_xz: det R R = diag(-1, 1, -1)
    np.testing.assert_array_equal(out["label"], np.tile(np.arange(5) % 2, 2))


@pytest.mark.parametrize(("args", "message"), slow_after([
    ([], "no representation for base_quat (16, 4), energy (16,): map each with --field NAME=REP"),
    (["-f", "base_quat=quaternion", "-f", "energy=invariant"], "unknown representation 'quaternion'"),
    (["-f", "base_quat=R3", "-f", "energy=invariant"], "4 values per sample (shape (16, 4)) but R3 has dimension 3"),
    (["-f", "base_quat", "-f", "energy=invariant"], "expected NAME=REP"),
    (["-f", "base_quat=quat", "-f", "energy=invariant", "--elements", "s_zz"], "no element s_zz"),
    (["-f", "base_quat=quat", "-f", "energy=invariant", "-o", "{tmp}/out.h5"], "name it out.npz"),
], fast=3))
def test_bad_input_is_one_line_and_no_file(dataset, tmp_path, args, message):
    args = [a.format(tmp=tmp_path) for a in args]
    out = [] if "-o" in args else ["-o", str(tmp_path / "out.npz")]
    result = runner.invoke(app, ["augment", str(dataset), "-s", SOLO12, *args, *out])
    assert result.exit_code == 2, result.output
    assert message in result.stderr and result.stderr.count("\n") == 1, result.stderr
    assert files(tmp_path) == ["walk.npz"]


def test_pickled_and_missing_inputs(tmp_path):
    pickled = tmp_path / "pickled.npz"
    np.savez(pickled, q_js=np.array([{"q": 1}, None], dtype=object))
    result = runner.invoke(app, ["augment", str(pickled), "-s", SOLO12, "-o", str(tmp_path / "out.npz")])
    assert result.exit_code == 2 and "pickled object array" in result.stderr
    result = runner.invoke(app, ["augment", str(tmp_path / "nope.npz"), "-s", SOLO12])
    assert result.exit_code == 2 and "no such file" in result.stderr
    result = runner.invoke(app, ["augment", str(pickled), "-s", str(tmp_path / "nope.yaml")])
    assert result.exit_code == 2 and result.stderr.count("\n") == 1
    assert files(tmp_path) == ["pickled.npz"]


def test_nan_is_carried_not_a_crash(tmp_path):
    v = np.zeros((3, 12))
    v[0, 0] = np.nan
    data = tmp_path / "nan.npz"
    np.savez(data, v_js=v)
    result = runner.invoke(app, ["augment", str(data), "-s", SOLO12, "--elements", "all",
                                 "-o", str(tmp_path / "out.npz")])
    assert result.exit_code == 0, result.output
    assert np.isnan(load_arrays(tmp_path / "out.npz")["v_js"]).sum() == 8


@pytest.mark.slow
def test_installed_entry_point_augments(dataset, tmp_path):
    script = Path(sys.executable).with_name("morphoid")
    exe = [str(script)] if script.exists() else [sys.executable, "-m", "morphoid.cli.app"]
    out = tmp_path / "aug.npz"
    done = subprocess.run([*exe, "augment", str(dataset), "--spec", SOLO12, "--field", "base_quat=quat",
                           "--field", "energy=invariant", "--chunk", "3", "--elements", "all", "-o", str(out)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert f"wrote {out}" in done.stdout
    assert load_arrays(out)["q_js"].shape == (8 * N, 12)
    bad = subprocess.run([*exe, "augment", str(dataset), "--spec", SOLO12, "-o", str(tmp_path / "x.npz")],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr
    assert not (tmp_path / "x.npz").exists()


def test_scalars_and_joint_names_pass_through(tmp_path):
    """decompose's file (a scalar dt, joint_names) is augmented: metadata copied, joints mapped by name."""
    group = SymmetryGroup.load(SOLO12)
    names = [j[0] for j in group.robot.joints]
    rng = np.random.default_rng(4)
    q_js, v_js = rng.uniform(-1, 1, (6, 12)), rng.normal(size=(6, 12))
    ordered, shuffled = tmp_path / "ordered.npz", tmp_path / "shuffled.npz"
    np.savez(ordered, q_js=q_js, v_js=v_js)
    perm = rng.permutation(12)
    np.savez(shuffled, q_js=q_js[:, perm], v_js=v_js[:, perm], dt=np.array(0.002),
             joint_names=np.array([names[i] for i in perm]))
    outputs = {}
    for path in (ordered, shuffled):
        out = tmp_path / f"{path.stem}.aug.npz"
        result = runner.invoke(app, ["augment", str(path), "-s", SOLO12, "-o", str(out)])
        assert result.exit_code == 0, result.output
        outputs[path.stem] = load_arrays(out)
    assert float(outputs["shuffled"]["dt"]) == 0.002 and outputs["shuffled"]["dt"].shape == ()
    assert outputs["shuffled"]["joint_names"].tolist() == names
    for key in ("q_js", "v_js"):
        np.testing.assert_array_equal(outputs["shuffled"][key], outputs["ordered"][key])
    np.savez(shuffled, q_js=q_js, v_js=v_js, joint_names=np.array([*names[:-1], "tail"]))
    result = runner.invoke(app, ["augment", str(shuffled), "-s", SOLO12, "-o", str(tmp_path / "bad.npz")])
    assert result.exit_code == 2 and "tail" in result.output and len(result.output.strip().splitlines()) == 1
    assert not (tmp_path / "bad.npz").exists()
