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
    result = _run(traj, "--spec", SOLO)
    assert result.exit_code == 0, result.output
    for text in (*DESCRIPTIONS, "share", "floating base", "cross terms", "total", "100.00%",
                 "C2xC2xC2 (order 8)", "integrated by trapezoid over t", "work [J]"):
        assert text in result.output


def test_json_summary_has_the_documented_fields(traj):
    result = _run(traj, "--spec", SOLO, "--format", "json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["samples"] == 200 and doc["total_kinetic_energy"] > 0
    assert [s["symmetry_pattern"] for s in doc["subspaces"]] == list(DESCRIPTIONS)
    for s in doc["subspaces"]:
        assert {"index", "irrep", "dim", "description", "kinetic_energy", "kinetic_energy_share", "power"} <= set(s)
    shares = sum(s["kinetic_energy_share"] for s in doc["subspaces"])
    shares += doc["floating_base"]["kinetic_energy_share"] + doc["cross_terms"]["kinetic_energy_share"]
    assert abs(shares - 1.0) < SUM_RTOL


def test_npz_output_round_trips_the_librarys_arrays(traj, tmp_path):
    out = tmp_path / "out.npz"
    result = _run(traj, "--spec", SOLO, "-o", out)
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
    assert arrays["symmetry_patterns"].tolist() == list(DESCRIPTIONS)
    assert arrays["kinetic_energy"].shape == (200, 4) and arrays["q_iso"].shape == (200, 12)


def test_plot_is_written(traj, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "energy.png"
    result = _run(traj, "--spec", SOLO, "--plot", out)
    assert result.exit_code == 0, result.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_csv_with_header_and_custom_keys(tmp_path):
    arrays = _solo_arrays(50)
    header = [f"pos_{i}" for i in range(12)] + [f"vel_{i}" for i in range(12)] + ["time"]
    values = np.column_stack([arrays["q"][:, 7:], arrays["v"][:, 6:], arrays["t"]])
    path = tmp_path / "traj.csv"
    np.savetxt(path, values, delimiter=",", header=",".join(header), comments="")
    result = _run(path, "--spec", SOLO, "--q", "pos", "--v", "vel", "--t", "time", "--format", "json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["samples"] == 50 and "floating_base" not in doc and doc["integration"] == "trapezoid over t"


def test_drop_nan_drops_and_says_so(tmp_path):
    arrays = _solo_arrays()
    arrays["v"][[3, 5], 0] = np.nan
    path = tmp_path / "traj.npz"
    np.savez(path, **arrays)
    result = _run(path, "--spec", SOLO, "--drop-nan")
    assert result.exit_code == 0, result.output
    assert "dropped 2 row(s) with NaN or inf (first: 3, 5)" in result.output


def test_identify_runs_first_without_a_spec(tmp_path):
    rng = np.random.default_rng(1)
    path = tmp_path / "bolt.npz"
    np.savez(path, q=rng.uniform(-1, 1, (30, 6)), v=rng.normal(size=(30, 6)))
    result = _run(path, "--robot", "bolt", "--format", "json")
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

    cases.append(([npz("dims", q=good["q"][:, :11], v=good["v"]), "--spec", SOLO],
                  "'q' has 11 columns; solo12 takes (T, 19): base position xyz, quaternion xyzw, then the 12 "
                  "joint positions in pinocchio order, or (T, 12): the joint positions alone"))
    nan = {k: x.copy() for k, x in good.items()}
    nan["q"][[4, 9], 8] = np.inf
    cases.append(([npz("nan", **nan), "--spec", SOLO],
                  "'q' has 2 row(s) with NaN or inf (first: 4, 9); clean them, or pass --drop-nan"))
    cases.append(([npz("keys", pos=good["q"], v=good["v"]), "--spec", SOLO],
                  "no array 'q' (arrays: pos, v); name yours with --q NAME"))
    cases.append(([npz("named", q=good["q"], v=good["v"]), "--spec", SOLO, "--tau", "torque"],
                  "no array 'torque' (arrays: q, v); name yours with --tau NAME"))
    cases.append(([npz("pickle", q=good["q"], v=np.array([object()], dtype=object)), "--spec", SOLO],
                  "holds a pickled object array, which morphoid never loads"))
    traj = npz("traj", **good)
    cases.append(([traj, "--spec", BOLT, "--robot", "solo12"],
                  "12 joints, the spec of bolt has 6; joint 6 (HL_HAA) is not in the spec"))
    cases.append(([traj, "--spec", SOLO, "--robot", edited_solo_urdf],
                  "differs from d200b04281c3... recorded in the spec of solo12"))
    cases.append(([traj], "give the symmetry spec with --spec SPEC.yaml, or the robot with --robot ROBOT"))
    cases.append(([traj, "--spec", SOLO, "-o", tmp_path / "out.csv"], "use -o OUT.npz"))
    cases.append(([traj, "--spec", SOLO, "--plot", tmp_path / "out.jpg"], "use a .png or .svg file name"))
    cases.append(([traj, "--spec", SOLO, "--trajectory-plot", tmp_path / "out.pdf"], "use a .png or .svg file name"))
    cases.append(([traj, "--spec", SOLO, "--t0", "5"],
                  "the window from 5 s to the end holds no sample of solo12's recording, which spans 0 s to 0.995 s"))
    return cases


CASES = ("dims", "nan", "keys", "named key", "pickle", "other robot", "edited urdf", "no spec", "-o suffix",
         "--plot suffix", "--trajectory-plot suffix", "empty window")


@pytest.mark.parametrize("case", slow_after(range(len(CASES)), fast=3), ids=CASES)
def test_bad_input_is_one_line_exit_2_and_no_output(tmp_path, edited_solo_urdf, case):
    args, words = _bad_inputs(tmp_path, edited_solo_urdf)[case]
    before = sorted(p.name for p in tmp_path.iterdir())
    outputs = [] if any(a in ("-o", "--plot", "--trajectory-plot") for a in args) else \
        ["-o", tmp_path / "out.npz", "--plot", tmp_path / "out.png", "--trajectory-plot", tmp_path / "q.png"]
    result = _run(*args, *outputs)
    assert result.exit_code == 2, result.output
    assert words in result.stderr, result.stderr
    assert result.stderr.count("\n") == 1 and result.stderr.startswith("morphoid: error: ")
    assert sorted(p.name for p in tmp_path.iterdir()) == before


@pytest.mark.slow
def test_installed_entry_point(traj):
    exe = [sys.executable, "-m", "morphoid.cli.app", "decompose", str(traj), "--spec", str(SOLO)]
    done = subprocess.run([*exe, "--format", "json"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["samples"] == 200
    bad = subprocess.run([*exe, "--q", "nope"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr



def test_spec_beside_data_is_dash_s_as_in_augment(traj):
    long, short = _run(traj, "--spec", SOLO, "--format", "json"), _run(traj, "-s", SOLO, "--format", "json")
    assert short.exit_code == 0, short.output
    assert json.loads(short.stdout) == json.loads(long.stdout)


# ----------------------------------------------------------------------------- issue 25, items 4-6
def _biped_limited(tmp_path):
    from urdf_factory import biped

    path = tmp_path / "biped_limited.urdf"
    path.write_text(biped(right_knee_limit=(-1.5, 2.0)))  # the mirror maps the left knee's range outside
    return path


def _biped_arrays(robot, n=60, seed=3):
    rng = np.random.default_rng(seed)
    return {"q": rng.uniform(-1, 1, (n, robot.n_js)), "v": rng.normal(size=(n, robot.n_js)), "dt": np.array(0.01)}


def test_elements_left_out_for_limits_are_used_and_named(tmp_path):
    """Kinetic energy does not see limits: the sagittal mirror, dropped for the knee's range, is used."""
    import morphoid

    urdf = _biped_limited(tmp_path)
    group = morphoid.identify(urdf)
    assert group.order == 1 and any(r.stage == "limits" and r.name == "s_xz" for r in group.rejected)
    spec = group.save(tmp_path / "biped.symmetry.yaml")
    traj = tmp_path / "walk.npz"
    np.savez(traj, **_biped_arrays(group.pinocchio_robot))
    wider = morphoid.identify(urdf, ignore_limits=True)
    expected = len(wider.rep("TqQ_js").isotypic_decomposition().subspaces)
    assert "s_xz" in wider.names and expected > 1
    for args in (("--robot", urdf), ("-s", spec)):
        result = _run(traj, *args, "--format", "json")
        assert result.exit_code == 0, result.output
        doc = json.loads(result.stdout)
        assert len(doc["subspaces"]) == expected
        assert any("s_xz" in note and "joint limits" in note for note in doc["notes"])
    result = _run(traj, "-s", spec, "-e", "e")  # the user's choice wins
    assert result.exit_code == 0, result.output


def test_continuous_joints_as_plain_angles(tmp_path):
    """One column per continuous joint gives the (cos, sin) file's energies, and says which it read."""
    from urdf_factory import slider_pair

    import morphoid

    urdf = tmp_path / "sliders.urdf"
    urdf.write_text(slider_pair())
    group = morphoid.identify(urdf)
    robot = group.pinocchio_robot
    rng = np.random.default_rng(5)
    angles = rng.uniform(-3, 3, (40, robot.n_js))
    pairs = []
    for k, j in enumerate(robot.joints):
        pairs += [np.cos(angles[:, k]), np.sin(angles[:, k])] if j.nq == 2 else [angles[:, k]]
    v = rng.normal(size=(40, robot.n_js))
    docs = {}
    for name, q in (("angles", angles), ("pairs", np.column_stack(pairs))):
        path = tmp_path / f"{name}.npz"
        np.savez(path, q=q, v=v, dt=0.01)
        result = _run(path, "--robot", urdf, "--format", "json")
        assert result.exit_code == 0, result.output
        docs[name] = json.loads(result.stdout)
    assert any("plain angles" in n for n in docs["angles"]["notes"])
    assert any("(cos, sin)" in n for n in docs["pairs"]["notes"])
    a, b = docs["angles"]["total_kinetic_energy"], docs["pairs"]["total_kinetic_energy"]
    assert abs(a - b) <= SUM_RTOL * b


def test_joints_mapped_by_name(tmp_path):
    """NPZ joint_names, CSV columns named after joints and --joint-order give pinocchio order's result."""
    robot = load_robot("solo12")
    names = [j.name for j in robot.joints]
    arrays = _solo_arrays(n=50)
    reference = tmp_path / "ordered.npz"
    np.savez(reference, **arrays)
    expected = json.loads(_run(reference, "-s", SOLO, "--format", "json").stdout)["total_kinetic_energy"]
    shuffled = np.random.default_rng(1).permutation(len(names))
    file_names = [names[i] for i in shuffled]
    q = np.concatenate([arrays["q"][:, :7], arrays["q"][:, 7:][:, shuffled]], axis=1)
    v = np.concatenate([arrays["v"][:, :6], arrays["v"][:, 6:][:, shuffled]], axis=1)
    by_array = tmp_path / "named.npz"
    np.savez(by_array, q=q, v=v, tau=arrays["tau"][:, shuffled], t=arrays["t"], joint_names=np.array(file_names))
    plain = tmp_path / "plain.npz"
    np.savez(plain, q=q, v=v, tau=arrays["tau"][:, shuffled], t=arrays["t"])
    csv = tmp_path / "named.csv"
    header = ["t", *(f"q_{n}" for n in reversed(names)), *(f"v_{n}" for n in names)]
    rows = np.column_stack([arrays["t"], arrays["q"][:, 7:][:, ::-1], arrays["v"][:, 6:]])
    csv.write_text(",".join(header) + "\n" + "\n".join(",".join(repr(float(x)) for x in r) for r in rows) + "\n")
    joint_space = tmp_path / "js.npz"
    np.savez(joint_space, q=arrays["q"][:, 7:], v=arrays["v"][:, 6:], t=arrays["t"])
    expected_js = json.loads(_run(joint_space, "-s", SOLO, "--format", "json").stdout)["total_kinetic_energy"]
    for args, total in (((by_array,), expected), ((plain, "--joint-order", ",".join(file_names)), expected),
                        ((csv,), expected_js)):
        result = _run(*args, "-s", SOLO, "--format", "json")
        assert result.exit_code == 0, result.output
        assert abs(json.loads(result.stdout)["total_kinetic_energy"] - total) <= SUM_RTOL * total
    for order, words in ((",".join(file_names[:-1]), "missing"), (",".join([*file_names[:-1], "tail"]), "tail")):
        result = _run(plain, "-s", SOLO, "--joint-order", order)
        assert result.exit_code == 2 and words in result.output and len(result.output.strip().splitlines()) == 1


def test_full_state_reports_joint_space_shares_and_named_units(traj):
    """Full state: shares of the joint-space kinetic energy (pinocchio's M_js) beside the total's; units named."""
    import pinocchio as pin

    arrays = dict(np.load(traj))
    robot = load_robot("solo12")
    data = robot.model.createData()
    joint_energy = []
    for q, v in zip(arrays["q"], arrays["v"]):
        M = pin.crba(robot.model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        joint_energy.append(0.5 * v[6:] @ M[6:, 6:] @ v[6:])
    expected = np.trapezoid(joint_energy, arrays["t"])
    doc = json.loads(_run(traj, "-s", SOLO, "--format", "json").stdout)
    assert abs(doc["joint_space"]["kinetic_energy"] - expected) <= SUM_RTOL * expected
    for s in doc["subspaces"]:
        assert abs(s["joint_space_share"] - s["kinetic_energy"] / expected) <= SUM_RTOL
    result = _run(traj, "-s", SOLO)
    assert result.exit_code == 0, result.output
    for text in ("joint share", "mean kinetic energy [J]", "energy over the window [J·s]", "joint-space kinetic energy"):
        assert text in result.output, text
    assert "[J s]" not in result.output


def test_impossible_inertias_are_refused_with_the_fix(tmp_path):
    """decompose needs M(q): the links with impossible inertias are named, and the fix is theirs."""
    from urdf_factory import biped

    text = biped()
    shin = text.index('<link name="left_thigh">')
    start = text.index("<inertia ", shin)
    end = text.index("/>", start) + 2
    urdf = tmp_path / "bad_inertia.urdf"
    urdf.write_text(text[:start] + '<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01"/>' + text[end:])
    traj = tmp_path / "walk.npz"
    np.savez(traj, q=np.zeros((5, 6)), v=np.ones((5, 6)), dt=0.01)
    result = _run(traj, "--robot", urdf)
    assert result.exit_code == 2
    line = result.output.strip()
    assert len(line.splitlines()) == 1 and "left_thigh" in line and "triangle inequality" in line
    assert "correct each named link's <inertia>" in line and "--kinematic-only analyses" not in line


def test_progress_on_a_terminal_counts_samples(tmp_path, monkeypatch):
    """On a terminal the bar counts the samples decomposed, ending at the recording's length."""
    import io

    from rich.console import Console

    from morphoid.cli import decompose_cmd

    n = decompose_cmd.PROGRESS_MIN_SAMPLES + 20_000
    rng = np.random.default_rng(5)
    path = tmp_path / "long.npz"
    np.savez(path, q=rng.uniform(-1, 1, (n, 12)), v=rng.normal(size=(n, 12)), dt=1e-3)
    screen = io.StringIO()
    monkeypatch.setattr("morphoid.cli.console.on_terminal", lambda: True)
    monkeypatch.setattr("morphoid.cli.console.Console",
                        lambda **options: Console(file=screen, force_terminal=True, width=120) if options.get("stderr")
                        else Console(**options))
    calls = []
    library = decompose_cmd.progress_bar

    def recording(*args, **options):  # the callback the library gets, wrapped to see its counts
        import contextlib

        @contextlib.contextmanager
        def bar():
            with library(*args, **options) as progress:
                yield lambda done, total: (calls.append((done, total)), progress(done, total))
        return bar()

    monkeypatch.setattr(decompose_cmd, "progress_bar", recording)
    result = _run(path, "--spec", SOLO)
    assert result.exit_code == 0, result.output
    assert calls[-1] == (n, n) and [d for d, _ in calls] == sorted(d for d, _ in calls)  # samples, in order
    assert f"{n:,}/{n:,} samples" in screen.getvalue()
