"""The error contract on hostile input: a seeded fuzz run over every command (issue 14).

Every case of :mod:`fuzz_cases` runs the real entry point (``morphoid.cli.app.main``) in a fresh copy of
a base folder. Bad input must end with exit code 2 and one stderr line ``morphoid: error: ...``
naming the culprit, and leave the folder exactly as it was (no new or temporary file, nothing
replaced, FIFOs and folders still what they were); valid input must exit 0. ``FUZZ_SEED`` and
``FUZZ_CASES`` change the seed and the number of random mutations (defaults 14 and 120).

``python tests/test_fuzz.py`` prints the counts per category.
"""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import signal
import stat
import sys
import tempfile
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import fuzz_cases  # noqa: E402
from fuzz_cases import CATEGORIES, Case  # noqa: E402

pytestmark = pytest.mark.slow  # the seeded fuzz run over every command

CASE_TIME_LIMIT = 120  # [s] per case: a hang is a failure, not a stuck suite
MAX_LINE = 2000  # characters of the one error line


def run(argv: list[str], cwd: Path) -> tuple[int, str, str]:
    """Run ``morphoid ARGV`` in-process in ``cwd``: (exit code, stdout, stderr)."""
    from morphoid.cli.app import main

    out, err = io.StringIO(), io.StringIO()
    old_argv, old_cwd = sys.argv, os.getcwd()

    def hang(signum, frame):
        raise TimeoutError(f"morphoid {' '.join(argv)[:200]} ran past {CASE_TIME_LIMIT} s")

    previous = signal.signal(signal.SIGALRM, hang)
    signal.alarm(CASE_TIME_LIMIT)
    code = 0
    saved_fd = os.dup(2)  # C++ libraries (urdfdom) write to file descriptor 2 directly
    with tempfile.TemporaryFile() as native:
        try:
            sys.argv = ["morphoid", *argv]
            os.chdir(cwd)
            os.dup2(native.fileno(), 2)
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                try:
                    main()
                except SystemExit as e:
                    code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        finally:
            os.dup2(saved_fd, 2)
            os.close(saved_fd)
            signal.alarm(0)
            signal.signal(signal.SIGALRM, previous)
            sys.argv = old_argv
            os.chdir(old_cwd)
        native.seek(0)
        native_text = native.read().decode("utf-8", "replace")
    return code, out.getvalue(), native_text + err.getvalue()


def snapshot(folder: Path) -> dict[str, object]:
    """Every entry under ``folder``: file bytes, or the kind of a non-regular file."""
    found: dict[str, object] = {}
    for path in sorted(folder.rglob("*")):
        mode = path.lstat().st_mode
        key = str(path.relative_to(folder))
        found[key] = path.read_bytes() if stat.S_ISREG(mode) else stat.S_IFMT(mode)
    return found


def prepare(case: Case, base: Path, folder: Path) -> None:
    """A fresh copy of the base folder with the case's files written, deleted or set up."""
    shutil.copytree(base, folder)
    for name, data in case.files.items():
        path = folder / name
        if data is None:
            path.unlink(missing_ok=True)
        else:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)
    if case.setup is not None:
        case.setup(folder)


def run_signalled(argv: list[str], cwd: Path, signum: int) -> tuple[int, str, str]:
    """Run ``morphoid ARGV`` as a process; send ``signum`` once its temporary output file exists."""
    import subprocess
    import time

    child = subprocess.Popen([sys.executable, "-m", "morphoid", *argv], cwd=cwd, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + CASE_TIME_LIMIT
    while not list(cwd.rglob(".*.tmp")) and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    if child.poll() is None:
        child.send_signal(signum)
    try:
        out, err = child.communicate(timeout=CASE_TIME_LIMIT)
    except subprocess.TimeoutExpired as e:
        child.kill()
        raise TimeoutError(f"morphoid {' '.join(argv)[:200]} ran past {CASE_TIME_LIMIT} s after the signal") from e
    return child.returncode, out, err


def violations(case: Case, base: Path, folder: Path) -> list[str]:
    """Run one case; what it did against the contract (empty if it met it)."""
    prepare(case, base, folder)
    before = snapshot(folder)
    try:
        if case.signal is not None:
            code, _, err = run_signalled(case.argv, folder, case.signal)
        else:
            code, _, err = run(case.argv, folder)
    except TimeoutError as e:
        return [f"hang: {e}"]
    after = snapshot(folder)
    if case.signal is not None:  # a signalled run: the shell's exit code for it, nothing left behind
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        problems = [] if code == 128 + case.signal else [f"exit {code}, not {128 + case.signal}: {err[:300]!r}"]
        return problems + ([f"left the folder changed: {changed[:5]}"] if changed else [])
    lines = err.splitlines()
    problems = []
    error_form = (code == 2 and len(lines) == 1 and lines[0].startswith("morphoid: error: ")
                  and len(lines[0]) <= MAX_LINE)
    if case.expect == "ok" and code != 0:
        problems.append(f"valid input: exit {code}: {err[:300]!r}")
    if case.expect == "error" and not error_form:
        problems.append(f"exit {code}, {len(lines)} stderr line(s): {err[:300]!r}")
    if case.expect == "either" and code != 0 and not error_form:
        problems.append(f"exit {code}, {len(lines)} stderr line(s): {err[:300]!r}")
    if error_form and case.culprit is not None and case.culprit not in lines[0]:
        problems.append(f"the error does not name {case.culprit!r}: {lines[0][:300]!r}")
    if "Traceback" in err or "internal error" in err:
        problems.append("traceback or internal error")
    if code != 0:
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        if changed:
            problems.append(f"left the folder changed: {changed[:5]}")
    if case.forbidden is not None and case.forbidden in err:
        problems.append(f"the output echoes {case.forbidden!r}")
    if case.after is not None and not problems:
        problems += case.after(folder)
    return problems


@pytest.fixture(scope="module")
def base(tmp_path_factory, monkeypatch_module):
    folder = tmp_path_factory.mktemp("fuzz") / "base"
    fuzz_cases.make_base(folder, run)
    return folder


@pytest.fixture(scope="module")
def monkeypatch_module():
    with pytest.MonkeyPatch.context() as mp:
        import morphoid.robot.description as description

        mp.setattr(description, "XACRO_TIME_LIMIT", 3.0)  # the runaway cases, quickly
        mp.setenv("COLUMNS", "160")
        yield mp


@pytest.fixture(scope="module")
def cases(base):
    seed = int(os.environ.get("FUZZ_SEED", "14"))
    count = int(os.environ.get("FUZZ_CASES", "120"))
    return fuzz_cases.generate(base, seed=seed, random_cases=count)


@pytest.mark.parametrize("category", CATEGORIES)
def test_error_contract(category, cases, base, tmp_path):
    """Every case of the category meets the contract; the failures are listed together."""
    chosen = [c for c in cases if c.category == category]
    assert chosen
    failures = []
    for k, case in enumerate(chosen):
        problems = violations(case, base, tmp_path / f"case{k}")
        if problems:
            failures.append(f"{case}: {'; '.join(problems)}")
    assert not failures, f"{len(failures)} of {len(chosen)} {category} cases broke the contract:\n" + "\n".join(failures)


def test_generator_is_seeded(base):
    """The same seed gives the same cases; another seed other random mutations."""
    names = [str(c) for c in fuzz_cases.generate(base, seed=3, random_cases=30)]
    assert names == [str(c) for c in fuzz_cases.generate(base, seed=3, random_cases=30)]
    assert names != [str(c) for c in fuzz_cases.generate(base, seed=4, random_cases=30)]


def main() -> None:
    """Print, per category, how many cases meet the contract, and list the others."""
    import time

    import morphoid.robot.description as description

    description.XACRO_TIME_LIMIT = 3.0
    seed = int(os.environ.get("FUZZ_SEED", "14"))
    count = int(os.environ.get("FUZZ_CASES", "120"))
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "base"
        fuzz_cases.make_base(base, run)
        all_cases = fuzz_cases.generate(base, seed=seed, random_cases=count)
        start, total, passed = time.time(), 0, 0
        for category in CATEGORIES:
            chosen = [c for c in all_cases if c.category == category]
            ok = 0
            for k, case in enumerate(chosen):
                problems = violations(case, base, Path(tmp) / f"{category}{k}")
                ok += not problems
                if problems:
                    print(f"  FAIL {case}: {'; '.join(problems)[:400]}")
            print(f"{category}: {ok}/{len(chosen)} meet the contract")
            total, passed = total + len(chosen), passed + ok
        print(f"all: {passed}/{total} in {time.time() - start:.0f} s (seed {seed})")


if __name__ == "__main__":
    main()
