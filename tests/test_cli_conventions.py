"""The CLI convention (issues 10, 20): one spelling each, -h, --version, metavars, one error map.

Every command is run in-process with typer's CliRunner; one subprocess per case checks that the
console script (``python -m morphoid``) gives the same exit code and error line.
"""

from __future__ import annotations

import importlib.metadata
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import typer
import yaml
from markers import slow_after
from typer.testing import CliRunner

from morphoid.cli import app as app_module
from morphoid.cli.app import app
from morphoid.cli.console import progress_bar
from morphoid.cli.options import range_text
from morphoid.errors import UsageError
from morphoid.io.arrays import load_arrays
from morphoid.symmetry.element_selection import element_names

runner = CliRunner()
SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
SOLO12 = str(SPECS / "solo12.symmetry.yaml")
COMMANDS = ("identify", "robots", "basis", "export", "show", "augment", "check", "decompose")
# what Python or typer would show instead of plain words: types, range formulas, typer's {ARG}
PYTHON_TYPES = re.compile(r"<(list\[|int|str|path|float|bool|text)|int range|list\[|\bx[<>]=|<=x|[{}]")
ROOT = SPECS.parent


def console_script(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "morphoid", *args], capture_output=True, text=True, timeout=120)


@pytest.fixture()
def dataset(tmp_path) -> Path:
    rng = np.random.default_rng(1)
    path = tmp_path / "walk.npz"
    np.savez(path, q_js=rng.uniform(-1, 1, (8, 12)), v_js=rng.normal(size=(8, 12)))
    return path


def test_every_command_is_registered():
    assert sorted(c.name for c in app.registered_commands) == sorted(COMMANDS)


@pytest.mark.parametrize("command", ["", *COMMANDS])
def test_dash_h_is_help_and_metavars_are_readable(command):
    args = [command] if command else []
    short, long = runner.invoke(app, [*args, "-h"]), runner.invoke(app, [*args, "--help"])
    assert short.exit_code == 0 and long.exit_code == 0, short.output
    assert short.stdout == long.stdout and "Usage:" in short.stdout
    assert not PYTHON_TYPES.search(short.stdout), short.stdout


@pytest.mark.parametrize(("command", "arguments"), [
    ("identify", "ROBOT"), ("basis", "SPEC"), ("export", "SPEC"), ("show", "SPEC"), ("augment", "DATA"),
    ("check", "ROBOT..."), ("decompose", "TRAJ"), ("robots", ""),
])
def test_usage_lines_name_arguments_as_click_does(command, arguments):
    usage = runner.invoke(app, [command, "-h"], prog_name="morphoid").stdout.splitlines()[0]
    assert usage == f"Usage: morphoid {command} [OPTIONS] {arguments}".rstrip()


def test_number_ranges_read_as_words():
    assert "memory).  [at least 1]" in runner.invoke(app, ["augment", "-h"]).stdout
    assert (range_text(1, None), range_text(None, 2.5), range_text(1, 9), range_text(None, None)) == (
        "at least 1", "at most 2.5", "between 1 and 9", None)


def test_out_of_range_numbers_are_refused_in_one_line():
    result = runner.invoke(app, ["augment", "data.npz", "-s", "spec.yaml", "--chunk", "0"])
    assert result.exit_code == 2 and "--chunk 0: must be at least 1" in result.output


def _click_command(name: str):
    return typer.main.get_command(app).commands[name]


@pytest.mark.parametrize("command", COMMANDS)
def test_help_points_only_at_what_an_installed_user_has(command):
    # docs/ and tools/ are not in the wheel; the README is (the package description)
    texts = [p.help or "" for p in _click_command(command).params] + [_click_command(command).help or ""]
    assert not [t for t in texts if re.search(r"\b(docs|tools)/", t)], command
    for section in re.findall(r'README[^"]*"([^"]+)"', " ".join(texts)):
        assert f"## {section}\n" in (Path(__file__).resolve().parents[1] / "README.md").read_text(), section


@pytest.mark.parametrize("command", ["augment", "basis", "export", "show"])
def test_elements_help_names_both_keywords(command):
    (option,) = [p for p in _click_command(command).params if p.name == "elements"]
    assert re.search(r"\ball\b", option.help) and re.search(r"\bgravity\b", option.help), option.help


OLD_SPELLINGS = (("augment", "--symmetry"), ("decompose", "--symmetry"), ("check", "--expect"),
                 ("show", "--element"), ("basis", "--subgroup"), ("export", "--subgroup"),
                 ("identify", "--json"), ("basis", "--json"), ("decompose", "--json"),
                 ("decompose", "--q-key"), ("decompose", "--v-key"), ("decompose", "--tau-key"),
                 ("decompose", "--t-key"), ("decompose", "--dt-key"))


@pytest.mark.parametrize(("command", "old"), OLD_SPELLINGS)
def test_never_released_spellings_are_gone(command, old):
    params = [opt for p in _click_command(command).params for opt in (*p.opts, *p.secondary_opts)]
    assert old not in params
    assert not [p.name for p in _click_command(command).params if getattr(p, "hidden", False)]
    result = runner.invoke(app, [command, "x", old, "y"])
    # click's wording differs between releases: "No such option: --x" (typer's copy of click) or "No such option '--x'"
    assert result.exit_code == 2 and re.search(f"No such option(: {old}| '{old}')", result.stderr), result.output


def test_readme_names_no_old_spelling():
    readme = (ROOT / "README.md").read_text()
    assert "earlier spellings" not in readme
    for old in ("--symmetry", "--expect ", "--element ", "--subgroup", "--json", "-key"):
        assert old not in readme, old


def test_help_shows_one_spelling_each():
    helps = {c: runner.invoke(app, [c, "--help"]).stdout for c in COMMANDS}
    for command in ("augment", "decompose", "check"):
        assert "-s, --spec FILE" in helps[command]
    for command in ("augment", "basis", "decompose", "export", "show"):
        assert "-e, --elements NAMES" in helps[command], command
    for command in ("identify", "basis", "decompose", "check"):
        assert "--format FORMAT" in helps[command], command
    for command in ("identify", "check", "show", "decompose"):
        for option in ("--xacro-arg NAME:=VALUE", "--package-dir DIR", "--fixed-base"):
            assert option in helps[command], (command, option)
    assert "--q Q" in helps["show"] and "--q NAME" in helps["decompose"]


@pytest.mark.parametrize("command", [["identify", "bolt"], ["basis", SOLO12], ["decompose", "walk.npz", "-s", SOLO12],
                                     ["check", "bolt", "--min-order", "2"]])
def test_an_unknown_format_is_refused_in_one_line(command, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, [*command, "--format", "yaml"])
    assert result.exit_code == 2, result.output
    assert result.stderr.startswith("morphoid: error: --format yaml: unknown format; valid formats: text, json")
    assert result.stderr.count("\n") == 1 and list(tmp_path.iterdir()) == []


def test_version_is_the_distribution_version():
    result = runner.invoke(app, ["--version"])
    assert result.exit_code == 0
    assert result.stdout == f"morphoid {importlib.metadata.version('morphoid')}\n"


@pytest.mark.parametrize("spelling", [["--spec"], ["-s"]])
def test_augment_spec_spellings_write_the_same_file(dataset, tmp_path, spelling):
    out = tmp_path / f"aug{spelling[0]}.npz"
    result = runner.invoke(app, ["augment", str(dataset), *spelling, SOLO12, "-e", "e,s_xz", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert load_arrays(out)["element"].tolist() == [0] * 8 + [3] * 8  # e, s_xz in the group's indexing


def test_augment_without_a_spec_is_one_line():
    result = runner.invoke(app, ["augment", "walk.npz"])
    assert result.exit_code == 2 and result.stderr.startswith("morphoid: error: augment needs the spec")


@pytest.mark.parametrize("spelling", [["-e", "s_xz,r180_z"], ["--elements", "s_xz", "--elements", "r180_z"],
                                      ["-e", "s_xz", "--elements", "r180_z"]])
def test_basis_elements_spellings(spelling):
    result = runner.invoke(app, ["basis", SOLO12, *spelling, "--format", "json"])
    assert result.exit_code == 2  # {e, s_xz, r180_z} is not closed: s_xz r180_z = s_yz
    assert "add s_yz" in result.stderr
    closed = runner.invoke(app, ["basis", SOLO12, *[a.replace("r180_z", "s_yz,r180_z") for a in spelling], "--format", "json"])
    assert closed.exit_code == 0, closed.output
    assert yaml.safe_load(closed.stdout)["elements"] == ["e", "s_xz", "s_yz", "r180_z"]


def test_export_elements_and_subgroup_agree(tmp_path):
    written = []
    for k, spelling in enumerate((["-e", "e,s_xz"], ["--elements", "e", "--elements", "s_xz"], ["--elements", "s_xz"])):
        out = tmp_path / f"c2_{k}.yaml"
        result = runner.invoke(app, ["export", SOLO12, "--to", "morphosymm", *spelling, "-o", str(out)])
        assert result.exit_code == 0, result.output
        written.append(yaml.safe_load(out.read_text()))
    assert written[0]["group_label"] == "C2" and written[0] == written[1] == written[2]


@pytest.mark.parametrize("command", [
    ["basis", SOLO12, "-e", "s_zz"],
    ["export", SOLO12, "--to", "morphosymm", "-e", "s_zz", "-o", "x.yaml"],
    ["show", SOLO12, "-e", "s_zz", "-o", "x.png"],
    ["augment", "{data}", "-s", SOLO12, "-e", "s_zz", "-o", "x.npz"],
])
def test_one_unknown_element_error_everywhere(command, dataset, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, [a.replace("{data}", str(dataset)) for a in command])
    assert result.exit_code == 2, result.output
    assert result.stderr == ("morphoid: error: no element s_zz in solo12's group; elements: e, s_xy, r180_x, "
                             "s_xz, r180_y, s_yz, r180_z, i (or all, or gravity)\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["walk.npz"]


@pytest.mark.parametrize(("command", "folder"), [
    (["identify", "solo12"], "adir"),
    (["export", SOLO12, "--to", "morphosymm"], "adir.yaml"),
    (["show", SOLO12], "adir.png"),
    (["augment", "{data}", "-s", SOLO12], "adir.npz"),
    (["decompose", "{data}", "-s", SOLO12], "adir.npz"),
    (["check", "solo12", "-s", SOLO12], "adir"),
])
def test_a_folder_output_is_named_by_its_option(command, folder, dataset, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / folder).mkdir()
    result = runner.invoke(app, [*(a.replace("{data}", str(dataset)) for a in command), "-o", folder])
    assert result.exit_code == 2, result.output
    assert result.stderr.startswith(f"morphoid: error: -o {folder}: is a folder; ") and result.stderr.count("\n") == 1


EMPTY = "morphoid: error: the element selection {} names no element; give element names (e.g. e,s_xz), all or gravity\n"


@pytest.mark.parametrize(("command", "selection"), [
    (["basis", SOLO12, "-e"], ""),
    (["basis", SOLO12, "-e"], ","),
    (["basis", SOLO12, "--elements"], " "),
    (["export", SOLO12, "--to", "morphosymm", "-o", "x.yaml", "-e"], ""),
    (["show", SOLO12, "-o", "x.png", "-e"], ""),
    (["augment", "{data}", "-s", SOLO12, "-o", "x.npz", "-e"], ""),
])
def test_an_empty_element_selection_is_refused(command, selection, dataset, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, [*(a.replace("{data}", str(dataset)) for a in command), selection])
    assert result.exit_code == 2, result.output
    assert result.stderr == EMPTY.format(repr(selection)) and result.stdout == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["walk.npz"]


def test_no_selection_is_not_an_empty_one():
    assert element_names(None) == element_names([]) == []
    assert element_names(["", "s_xz,"]) == ["s_xz"]  # a stray empty item beside names is harmless
    with pytest.raises(UsageError, match="names no element"):
        element_names(["", ","])


ENTRY_POINT = ("import sys; from importlib.metadata import entry_points; "
               "(script,) = entry_points(group='console_scripts', name='morphoid'); "
               "sys.argv = ['morphoid']; script.load()()")


def test_no_arguments_prints_help_and_exits_0():
    inside = runner.invoke(app, [], prog_name="morphoid")
    module = console_script()
    script = subprocess.run([sys.executable, "-c", ENTRY_POINT], capture_output=True, text=True, timeout=120)
    assert inside.exit_code == module.returncode == script.returncode == 0, (module.stderr, script.stderr)
    assert inside.stderr == module.stderr == script.stderr == ""
    assert inside.stdout == runner.invoke(app, ["-h"], prog_name="morphoid").stdout
    assert script.stdout.startswith("Usage: morphoid [OPTIONS] COMMAND [ARGS]...")
    assert module.stdout.startswith("Usage: python -m morphoid [OPTIONS] COMMAND [ARGS]...")
    assert "Commands:" in module.stdout and "Commands:" in script.stdout


@pytest.mark.parametrize("args", slow_after([
    (["basis", SOLO12, "--rep", "torques"],),  # a library error in a command that had no wrapper
    (["basis", SOLO12, "--no-such-option"],),  # a click usage error
    (["export", SOLO12, "--to", "escnn"],),
    (["identify", "no_such_robot.urdf"],),
    (["identify", "solo12", "-o", "folder/"],),
    (["check", "solo12"],),  # nothing to check against
], fast=2))
def test_exit_codes_and_lines_are_the_same_in_process(args, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    inside = runner.invoke(app, args, prog_name="python -m morphoid")
    outside = console_script(*args)
    assert inside.exit_code == outside.returncode == 2, (inside.output, outside.stderr)
    assert inside.stderr == outside.stderr and inside.stderr.count("\n") == 1
    assert inside.stderr.startswith("morphoid: error: ") and "Traceback" not in inside.output
    assert inside.stdout == "" and not list(tmp_path.iterdir())


def test_python_dash_m_morphoid_runs():
    done = console_script("--version")
    assert done.returncode == 0 and done.stdout.startswith("morphoid ")


def test_commands_never_import_the_app():
    for path in Path(app_module.__file__).parent.glob("*.py"):
        if path.name != "app.py":
            assert "morphoid.cli.app" not in path.read_text(), path.name


def test_progress_bar_draws_nothing_when_piped():
    # pytest captures stdout/stderr, as a pipe does
    with progress_bar("working") as progress:
        assert progress is None


class FakeBar:
    """Stands in for rich's Progress: records what the CLI asks of it."""

    made: list = []

    def __init__(self, *columns, **options):
        self.calls = []
        FakeBar.made.append(self)

    def start(self):
        self.calls.append("start")

    def stop(self):
        self.calls.append("stop")

    def add_task(self, label, total):
        self.calls.append(("task", total))
        return 0

    def update(self, task, completed, total):
        self.calls.append((completed, total))


def test_progress_bar_appears_on_a_terminal_for_long_work_only(monkeypatch):
    monkeypatch.setattr("morphoid.cli.console.on_terminal", lambda: True)
    monkeypatch.setattr("rich.progress.Progress", FakeBar)
    FakeBar.made = []
    with progress_bar("working", minimum=10) as progress:
        progress(0, 5)
        progress(5, 5)
    with progress_bar("working", minimum=10) as progress:
        progress(0, 20)
        progress(20, 20)
    short, long = FakeBar.made
    assert short.calls == ["stop"]  # never started: a short task draws nothing
    assert long.calls == ["start", ("task", 20), (0, 20), (20, 20), "stop"]


def test_augment_reports_progress_block_by_block(dataset, tmp_path):
    from morphoid.augmentation import write_augmented
    from morphoid.symmetry.group import SymmetryGroup

    calls = []
    plan = write_augmented(tmp_path / "out.npz", dict(np.load(dataset)), SymmetryGroup.load(SOLO12),
                           elements="all", chunk=3, progress=lambda done, total: calls.append((done, total)))
    total = 8 * 8  # output samples (8 elements x 8 samples), as the summary counts them, not rows x arrays
    assert plan.n_out == total and {t for _, t in calls} == {total}
    done = [d for d, _ in calls]
    # two arrays written in turn, each in blocks of 3, 3, 2 rows per element: half a sample per row
    assert done == sorted(done) and done[-1] == total and len(done) == 2 * 8 * 3
    assert done[8 * 3 - 1] == total // 2
