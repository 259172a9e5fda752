"""``morphoid decompose``: outputs, round trips, and one-line refusals of bad input (exit code 2)."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from markers import slow_after
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.harmonic.decompose import decompose_trajectory, saved_basis
from morphoid.io.artifacts import load_artifacts
from morphoid.robot.bundled import bundled_robots
from morphoid.robot.load import load_robot
from morphoid.symmetry.group import SymmetryGroup

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[1]
SOLO = ROOT / "robot_specs" / "solo12.symmetry.yaml"
BOLT = ROOT / "robot_specs" / "bolt.symmetry.yaml"
SUM_RTOL = 1e-9
DESCRIPTIONS = ("diagonal legs synchronized", "front and back legs synchronized",
                "left and right legs synchronized", "all legs synchronized")


def _solo_arrays(n=200, seed=0):
    rng = np.random.default_rng(seed)
    q = np.zeros((n, 19))
    q[:, 6] = 1.0
    q[:, 7:] = rng.uniform(-1, 1, (n, 12))
    return {"q": q, "v": rng.normal(size=(n, 18)), "tau": rng.normal(size=(n, 12)), "t": np.arange(n) * 0.005}


@pytest.fixture
def traj(tmp_path):
    path = tmp_path / "traj.npz"
    np.savez(path, **_solo_arrays())
    return path


def _run(*args):
    return runner.invoke(app, ["decompose", *[str(a) for a in args]])


def test_table_names_every_subspace_and_its_share(traj):
    result = _run(traj, "--symmetry", SOLO)
    assert result.exit_code == 0, result.output
    for text in (*DESCRIPTIONS, "share", "floating base", "cross terms", "total", "100.00%",
                 "C2xC2xC2 (order 8)", "integrated by trapezoid over t", "work [J]"):
        assert text in result.output


def test_json_summary_has_the_documented_fields(traj):
    result = _run(traj, "--symmetry", SOLO, "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["samples"] == 200 and doc["total_kinetic_energy"] > 0
    assert [s["description"] for s in doc["subspaces"]] == list(DESCRIPTIONS)
    for s in doc["subspaces"]:
        assert {"index", "irrep", "dim", "description", "kinetic_energy", "kinetic_energy_share", "power"} <= set(s)
    shares = sum(s["kinetic_energy_share"] for s in doc["subspaces"])
    shares += doc["floating_base"]["kinetic_energy_share"] + doc["cross_terms"]["kinetic_energy_share"]
    assert abs(shares - 1.0) < SUM_RTOL


def test_npz_output_round_trips_the_librarys_arrays(traj, tmp_path):
    out = tmp_path / "out.npz"
    result = _run(traj, "--symmetry", SOLO, "-o", out)
    assert result.exit_code == 0, result.output
    assert f"wrote {out}" in result.output
    with np.load(out, allow_pickle=False) as saved:
        arrays = {k: saved[k] for k in saved.files}
    group = SymmetryGroup.load(SOLO)
    basis, descriptions = saved_basis(load_artifacts(SOLO))
    expected = decompose_trajectory(group, load_robot("solo12"), **dict(np.load(traj)), basis=basis,
                                    descriptions=descriptions).arrays()
    assert set(arrays) == set(expected)
    for key, x in expected.items():
        assert np.array_equal(arrays[key], x), key
    assert arrays["descriptions"].tolist() == list(DESCRIPTIONS)
    assert arrays["kinetic_energy"].shape == (200, 4) and arrays["q_iso"].shape == (200, 12)


def test_plot_is_written(traj, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "energy.png"
    result = _run(traj, "--symmetry", SOLO, "--plot", out)
    assert result.exit_code == 0, result.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_csv_with_header_and_custom_keys(tmp_path):
    arrays = _solo_arrays(50)
    header = [f"pos_{i}" for i in range(12)] + [f"vel_{i}" for i in range(12)] + ["time"]
    values = np.column_stack([arrays["q"][:, 7:], arrays["v"][:, 6:], arrays["t"]])
    path = tmp_path / "traj.csv"
    np.savetxt(path, values, delimiter=",", header=",".join(header), comments="")
    result = _run(path, "--symmetry", SOLO, "--q-key", "pos", "--v-key", "vel", "--t-key", "time", "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["samples"] == 50 and "floating_base" not in doc and doc["integration"] == "trapezoid over t"


def test_drop_nan_drops_and_says_so(tmp_path):
    arrays = _solo_arrays()
    arrays["v"][[3, 5], 0] = np.nan
    path = tmp_path / "traj.npz"
    np.savez(path, **arrays)
    result = _run(path, "--symmetry", SOLO, "--drop-nan")
    assert result.exit_code == 0, result.output
    assert "dropped 2 row(s) with NaN or inf (first: 3, 5)" in result.output


def test_identify_runs_first_without_a_spec(tmp_path):
    rng = np.random.default_rng(1)
    path = tmp_path / "bolt.npz"
    np.savez(path, q=rng.uniform(-1, 1, (30, 6)), v=rng.normal(size=(30, 6)))
    result = _run(path, "--robot", "bolt", "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["group"].startswith("C2 (order 2)") and len(doc["subspaces"]) == 2


@pytest.fixture
def edited_solo_urdf(tmp_path):
    """Solo12 with its base 1 g heavier: the same joints, another URDF (and sha256)."""
    text = bundled_robots()["solo12"].path.read_text()
    masses = re.findall(r'<mass value="([^"]+)"', text)
    edited = text.replace(f'<mass value="{masses[0]}"', f'<mass value="{float(masses[0]) + 0.001}"', 1)
    path = tmp_path / "solo12_edited.urdf"
    path.write_text(edited)
    return path


def _bad_inputs(tmp_path, edited_solo_urdf):
    """(arguments, expected words) for each refusal; every file it makes is in tmp_path."""
    good = _solo_arrays()
    cases = []

    def npz(name, **arrays):
        path = tmp_path / f"{name}.npz"
        np.savez(path, **arrays)
        return path

    cases.append(([npz("dims", q=good["q"][:, :11], v=good["v"]), "--symmetry", SOLO],
                  "'q' has 11 columns; solo12 takes (T, 19): base position xyz, quaternion xyzw, then the 12 "
                  "joint positions in pinocchio order, or (T, 12): the joint positions alone"))
    nan = {k: x.copy() for k, x in good.items()}
    nan["q"][[4, 9], 8] = np.inf
    cases.append(([npz("nan", **nan), "--symmetry", SOLO],
                  "'q' has 2 row(s) with NaN or inf (first: 4, 9); clean them, or pass --drop-nan"))
    cases.append(([npz("keys", pos=good["q"], v=good["v"]), "--symmetry", SOLO],
                  "no array 'q' (arrays: pos, v); name yours with --q-key NAME"))
    cases.append(([npz("named", q=good["q"], v=good["v"]), "--symmetry", SOLO, "--tau-key", "torque"],
                  "no array 'torque' (arrays: q, v); name yours with --tau-key NAME"))
    cases.append(([npz("pickle", q=good["q"], v=np.array([object()], dtype=object)), "--symmetry", SOLO],
                  "holds a pickled object array, which morphoid never loads"))
    traj = npz("traj", **good)
    cases.append(([traj, "--symmetry", BOLT, "--robot", "solo12"],
                  "12 joints, the spec of bolt has 6; joint 6 (HL_HAA) is not in the spec"))
    cases.append(([traj, "--symmetry", SOLO, "--robot", edited_solo_urdf],
                  "differs from d200b04281c3... recorded in the spec of solo12"))
    cases.append(([traj], "give the symmetry spec with --spec SPEC.yaml, or the robot with --robot ROBOT"))
    cases.append(([traj, "--symmetry", SOLO, "-o", tmp_path / "out.csv"], "use -o OUT.npz"))
    cases.append(([traj, "--symmetry", SOLO, "--plot", tmp_path / "out.jpg"], "use a .png or .svg file name"))
    return cases


CASES = ("dims", "nan", "keys", "named key", "pickle", "other robot", "edited urdf", "no spec", "-o suffix",
         "--plot suffix")


@pytest.mark.parametrize("case", slow_after(range(len(CASES)), fast=3), ids=CASES)
def test_bad_input_is_one_line_exit_2_and_no_output(tmp_path, edited_solo_urdf, case):
    args, words = _bad_inputs(tmp_path, edited_solo_urdf)[case]
    before = sorted(p.name for p in tmp_path.iterdir())
    outputs = [] if any(a in ("-o", "--plot") for a in args) else \
        ["-o", tmp_path / "out.npz", "--plot", tmp_path / "out.png"]
    result = _run(*args, *outputs)
    assert result.exit_code == 2, result.output
    assert words in result.stderr, result.stderr
    assert result.stderr.count("\n") == 1 and result.stderr.startswith("morphoid: error: ")
    assert sorted(p.name for p in tmp_path.iterdir()) == before


@pytest.mark.slow
def test_installed_entry_point(traj):
    exe = [sys.executable, "-m", "morphoid.cli.app", "decompose", str(traj), "--symmetry", str(SOLO)]
    done = subprocess.run([*exe, "--json"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["samples"] == 200
    bad = subprocess.run([*exe, "--q-key", "nope"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr



def test_spec_beside_data_is_dash_s_as_in_augment(traj):
    long, short = _run(traj, "--symmetry", SOLO, "--json"), _run(traj, "-s", SOLO, "--json")
    assert short.exit_code == 0, short.output
    assert json.loads(short.stdout) == json.loads(long.stdout)
