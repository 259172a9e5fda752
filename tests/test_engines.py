"""Folders and globs of recordings, file by file, serially or on Dask (a local two-worker cluster).

Oracle: the single-file augmentation of each recording, and the serial run's outputs (the Dask
run must write the same arrays, in the same order, whichever worker took which file).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from morphoid import SymmetryGroup
from morphoid.augmentation import augment, augment_recordings
from morphoid.cli.app import app
from morphoid.errors import DataError
from morphoid.io.arrays import load_arrays
from morphoid.io.engines import map_files, recordings

SOLO = Path(__file__).resolve().parents[1] / "robot_specs" / "solo12.symmetry.yaml"


def _folder(tmp_path: Path, n: int = 3) -> Path:
    folder = tmp_path / "runs"
    folder.mkdir()
    rng = np.random.default_rng(0)
    for k in range(n):
        rows = 20 + 5 * k
        np.savez(folder / f"run{k}.npz", q_js=rng.uniform(-1, 1, (rows, 12)), v_js=rng.normal(size=(rows, 12)))
    (folder / "notes.txt").write_text("not a recording")
    return folder


def test_each_file_is_augmented_as_alone(tmp_path):
    folder = _folder(tmp_path)
    group = SymmetryGroup.load(SOLO)
    results = augment_recordings(recordings(folder), SOLO, tmp_path / "out")
    assert [Path(r[0]).name for r in results] == ["run0.npz", "run1.npz", "run2.npz"]
    for source, written, n_in, n_out in results:
        alone = augment(load_arrays(source), group, elements="gravity")
        got = load_arrays(written)
        assert n_out == 4 * n_in
        for key in ("q_js", "v_js", "element"):
            np.testing.assert_array_equal(got[key], alone[key])


def test_a_dask_cluster_of_two_workers_gives_the_serial_outputs(tmp_path):
    pytest.importorskip("dask.bag")
    distributed = pytest.importorskip("distributed")
    folder = _folder(tmp_path, 4)
    serial = augment_recordings(recordings(folder), SOLO, tmp_path / "serial")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        parallel = augment_recordings(recordings(folder), SOLO, tmp_path / "dask", engine="dask")
    assert [(r[0], r[2], r[3]) for r in parallel] == [(r[0], r[2], r[3]) for r in serial]
    for a, b in zip(serial, parallel):
        x, y = load_arrays(a[1]), load_arrays(b[1])
        assert sorted(x) == sorted(y)
        for key in x:
            np.testing.assert_array_equal(x[key], y[key])


def test_batch_refusals_and_the_command(tmp_path):
    with pytest.raises(DataError, match="matching no recording"):
        recordings(tmp_path)
    with pytest.raises(DataError, match="engine 'spark'"):
        map_files(str, [1], engine="spark")
    folder = _folder(tmp_path, 2)
    result = CliRunner().invoke(app, ["augment", str(folder), "-s", str(SOLO)])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in (tmp_path / "runs_augmented").iterdir()) == ["run0.augmented.npz",
                                                                                "run1.augmented.npz"]
    pattern = CliRunner().invoke(app, ["augment", str(folder / "run*.npz"), "-s", str(SOLO)])
    assert pattern.exit_code == 2 and "-o FOLDER" in pattern.output
    single = CliRunner().invoke(app, ["augment", str(folder / "run0.npz"), "-s", str(SOLO), "--engine", "dask"])
    assert single.exit_code == 2 and "folder or glob" in single.output


def test_a_batch_output_folder_may_end_with_a_slash(tmp_path):
    # README: morphoid augment "logs/**/*.bag" -s SPEC -o out/ ; the slash names the folder it means
    import subprocess
    import sys

    folder = _folder(tmp_path, 2)
    run = subprocess.run([sys.executable, "-m", "morphoid", "augment", str(folder / "run*.npz"), "-s", str(SOLO),
                          "-o", f"{tmp_path / 'out'}/"], capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["run0.augmented.npz", "run1.augmented.npz"]
    single = subprocess.run([sys.executable, "-m", "morphoid", "augment", str(folder / "run0.npz"), "-s", str(SOLO),
                             "-o", f"{tmp_path / 'one'}/"], capture_output=True, text=True, cwd=tmp_path)
    assert single.returncode == 2 and "names a folder" in single.stderr


def test_a_refused_recording_of_a_batch_is_named(tmp_path):
    folder = _folder(tmp_path, 2)
    np.savez(folder / "run9.npz", q_js=np.zeros((5, 3)))  # three joints: not Solo12's
    result = CliRunner().invoke(app, ["augment", str(folder), "-s", str(SOLO)])
    assert result.exit_code == 2
    assert f"{folder / 'run9.npz'}: " in result.output and "Traceback" not in result.output


def test_a_missing_recording_or_package_folder_is_one_line(tmp_path):
    missing = CliRunner().invoke(app, ["augment", str(tmp_path / "towel_dataset"), "-s", str(SOLO),
                                       "--cameras", "drop"])
    assert missing.exit_code == 2 and "no such file or folder" in missing.output
    package = CliRunner().invoke(app, ["identify", "solo12", "--package-dir", str(tmp_path / "nope"),
                                       "-o", str(tmp_path / "s.yaml")])
    assert package.exit_code == 2 and "--package-dir" in package.output and "no such folder" in package.output
    assert not (tmp_path / "s.yaml").exists()


def test_a_folder_of_subfolders_says_to_quote_a_recursive_glob(tmp_path):
    folder = _folder(tmp_path, 1)
    nested = tmp_path / "logs" / "day1"
    nested.mkdir(parents=True)
    (folder / "run0.npz").rename(nested / "run0.npz")
    with pytest.raises(DataError, match=r"in subfolders: quote a recursive glob, e.g. '.*logs/\*\*/\*\.npz'"):
        recordings(tmp_path / "logs")
    assert recordings(str(tmp_path / "logs" / "**" / "*.npz")) == [nested / "run0.npz"]


def test_a_batch_output_folder_may_end_with_a_slash_whatever_the_order_of_options(tmp_path):
    import subprocess
    import sys

    folder = _folder(tmp_path, 1)
    run = subprocess.run([sys.executable, "-m", "morphoid", "augment", "-s", str(SOLO), "-o", f"{tmp_path / 'outb'}/",
                          str(folder / "run*.npz")], capture_output=True, text=True, cwd=tmp_path,
                         env={**__import__("os").environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])})
    assert run.returncode == 0, run.stderr
    assert [p.name for p in (tmp_path / "outb").iterdir()] == ["run0.augmented.npz"]
