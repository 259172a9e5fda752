"""examples/: the Solo12 trot is physical, and the walk-through (every README command on its files) runs.

The walk-through's shell lines are run in-process (CliRunner), each with its exit code, in one
folder; the README's commands that read walk.npz, walk.csv, data.npz or anymal_b.yaml then run
there as written.
"""

from __future__ import annotations

import importlib.util
import json
import re
import shlex
import shutil
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.robot.load import load_robot

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
SAMPLES = 40  # 0.2 s of the trot: enough for a stance switch, cheap to identify and decompose
runner = CliRunner()
FOOT_SPEED_TOL = 1e-3  # [m/s] a standing foot's speed J(q) v: central differences leave O(dt^2) of it
GROUND_TOL = 1e-9  # [m] a foot on the ground is at z = 0 to the inverse kinematics' 1e-10 m
VELOCITY_RTOL = 0.05  # of max |v|: trapezoid steps, O(dt) where the swing's acceleration jumps
# Solo12's actuators: 12 A peak x 0.025 N m/A x 9:1 gear (Grimminger et al., RA-L 2020); the URDF's
# effort limits (1000) are placeholders
SOLO12_PEAK_TORQUE = 2.7  # [N m]
README_FILES = ("walk.npz", "walk.csv", "data.npz", "anymal_b.yaml", "solo12.symmetry.yaml",
                "anymal.symmetry.yaml", "anymal_layout.yaml")


def _make_gait():
    spec = importlib.util.spec_from_file_location("make_gait", EXAMPLES / "make_gait.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _commands(text: str) -> list[str]:
    """The shell commands of ``text``: comments and blank lines dropped, continuations joined."""
    text = re.sub(r"\\\n\s*", " ", text)
    lines = [line.split(" #")[0].strip() for line in text.splitlines()]
    return [line for line in lines if line and not line.startswith("#")]


def _run(command: str, folder: Path, examples: Path) -> None:
    """One line of the walk-through, in-process; its exit code must be 0."""
    command = command.replace('"$examples"', str(examples)).replace("$examples", str(examples))
    command = command.replace("${SAMPLES:-400}", str(SAMPLES))
    words = shlex.split(command)
    redirect = None
    if ">" in words:
        words, redirect = words[:words.index(">")], words[words.index(">") + 1]
    if words[0] == "python":
        assert words[1].endswith("make_gait.py"), command
        _make_gait().main(["-o", str(folder), *words[2:]])
        return
    if words[0] == "cp":
        shutil.copy(words[1], folder / words[2])
        return
    assert words[0] == "morphoid", command
    result = runner.invoke(app, words[1:])
    assert result.exit_code == 0, (command, result.output)
    if redirect is not None:
        (folder / redirect).write_text(result.stdout)


@pytest.fixture(scope="module")
def walked(tmp_path_factory):
    """The folder after the walk-through (its set-up lines are the script's own: set, mkdir, cd)."""
    folder = tmp_path_factory.mktemp("walkthrough")
    commands = _commands((EXAMPLES / "walkthrough.sh").read_text())
    setup = [c for c in commands if c.split()[0] in ("set", "mkdir", "cd") or c.startswith("examples=")]
    assert len(setup) == 4, setup
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(folder)
        for command in commands:
            if command not in setup:
                _run(command, folder, EXAMPLES)
    return folder


def test_the_walkthrough_is_a_bash_script_whose_lines_are_all_run():
    import subprocess

    script = EXAMPLES / "walkthrough.sh"
    assert subprocess.run(["bash", "-n", str(script)], capture_output=True, timeout=30).returncode == 0
    kinds = {c.split()[0] for c in _commands(script.read_text()) if not c.startswith("examples=")}
    assert kinds == {"set", "mkdir", "cd", "python", "cp", "morphoid"}  # what _run and the fixture know


def test_the_walkthrough_leaves_every_file_the_readme_names(walked):
    for name in README_FILES:
        assert (walked / name).is_file(), name
    assert (walked / "walk_energy.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((walked / "walk_summary.json").read_text())  # the CSV, read as the NPZ
    assert summary["samples"] == SAMPLES and len(summary["subspaces"]) == 4
    assert np.load(walked / "walk_iso.npz", allow_pickle=False)["kinetic_energy"].shape == (SAMPLES, 4)
    assert yaml.safe_load((walked / "anymal_b.yaml").read_text())["group_label"] == "K4"
    augmented = np.load(walked / "data_aug.npz", allow_pickle=False)
    assert len(augmented["element"]) == 4 * SAMPLES  # the four elements of Solo12 that keep gravity


def _readme_commands() -> list[str]:
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```bash\n(.*?)```", readme, flags=re.S)
    commands = [c for block in blocks for c in _commands(block)]
    return [c for c in commands if re.search(r"\b(walk\.npz|walk\.csv|data\.npz|anymal_b\.yaml)\b", c)
            and "go2" not in c]  # the MJCF lines read MuJoCo recordings of your own


def test_the_readme_commands_on_these_files_run_as_written(walked, monkeypatch):
    commands = _readme_commands()
    assert len(commands) >= 4, commands  # decompose (npz, csv), augment, check a MorphoSymm config
    monkeypatch.chdir(walked)
    for command in commands:
        result = runner.invoke(app, shlex.split(command)[1:])
        assert result.exit_code == 0, (command, result.output)


@pytest.fixture(scope="module")
def gait():
    module = _make_gait()
    return module, module.trot(SAMPLES, 0.005)


def test_the_trot_is_consistent_and_its_stance_feet_stay_put(gait):
    module, arrays = gait
    robot = load_robot("solo12")
    model, data = robot.model, robot.model.createData()
    q, v, t = arrays["q"], arrays["v"], arrays["t"]
    dt = t[1] - t[0]
    feet = [model.getFrameId(f) for f in module.FEET]
    heights, speeds = np.zeros((len(q), 4)), np.zeros((len(q), 4))
    for k in range(len(q)):
        pin.forwardKinematics(model, data, q[k], v[k])
        pin.updateFramePlacements(model, data)
        for i, foot in enumerate(feet):
            speeds[k, i] = np.linalg.norm(pin.getFrameVelocity(model, data, foot, pin.LOCAL_WORLD_ALIGNED).linear)
            heights[k, i] = data.oMf[foot].translation[2]
    # oracle: pinocchio's foot velocity J(q) v from the script's q and v. A foot on the ground at
    # k-1, k and k+1 stands (at a lift-off the central difference sees the swing's first sample).
    grounded = np.abs(heights) < GROUND_TOL
    standing = grounded[1:-1] & grounded[:-2] & grounded[2:]
    assert standing.sum(axis=1).min() >= 1 and grounded.sum(axis=1).min() == 2  # a trot: two feet down
    assert speeds[1:-1][standing].max() < FOOT_SPEED_TOL, speeds[1:-1][standing].max()
    assert speeds[~grounded].max() > module.SPEED  # a swing foot overtakes the base
    # v is dq/dt: the step from q_k to q_k+1 is the mean velocity times dt
    steps = np.array([pin.difference(model, q[k], q[k + 1]) / dt - 0.5 * (v[k] + v[k + 1]) for k in range(len(q) - 1)])
    assert np.abs(steps).max() < VELOCITY_RTOL * np.abs(v).max(), (np.abs(steps).max(), np.abs(v).max())


def test_the_trot_torques_are_within_solo12s_motors(gait):
    _, arrays = gait
    tau = arrays["tau"]
    assert tau.shape == (SAMPLES, 12) and np.all(np.isfinite(tau))
    assert np.abs(tau).max() <= SOLO12_PEAK_TORQUE, np.abs(tau).max(axis=0)
    assert np.abs(tau).max() > 0.1  # [N m]: the legs carry the body
