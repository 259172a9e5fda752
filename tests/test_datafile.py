import numpy as np
import pytest

from morphoid.errors import DataError
from morphoid.io.arrays import finite_rows, load_arrays, require, save_arrays


def test_npz_round_trip(tmp_path):
    path = save_arrays(tmp_path / "a.npz", {"q": np.arange(6.0).reshape(3, 2), "t": np.arange(3.0)})
    arrays = load_arrays(path)
    assert np.array_equal(arrays["q"], np.arange(6.0).reshape(3, 2)) and arrays["t"].shape == (3,)
    assert not list(tmp_path.glob(".a.npz*"))


def test_pickled_npz_is_refused(tmp_path):
    path = tmp_path / "p.npz"
    np.savez(path, q=np.array([{"a": 1}], dtype=object))
    with pytest.raises(DataError, match="pickled object array"):
        load_arrays(path)


def test_csv_columns_group_into_arrays(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("t,q_0,q_1,v[0],v[1]\n0,1,2,3,4\n0.1,5,6,7,8\n")
    arrays = load_arrays(path)
    assert arrays["t"].tolist() == [0, 0.1]
    assert arrays["q"].tolist() == [[1, 2], [5, 6]] and arrays["v"].shape == (2, 2)


@pytest.mark.parametrize("text, message", [("1,2\n3,4\n", "header"), ("a,b\n1,x\n", "row 2"), ("", "empty")])
def test_bad_csv(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(DataError, match=message):
        load_arrays(path)


def test_missing_key_and_nan_rows(tmp_path):
    with pytest.raises(DataError, match=r"no array 'v'.*name yours with TrajectoryKeys\(v=NAME\)$"):
        require({"q": np.zeros(2)}, "v", "f.npz", "TrajectoryKeys(v=NAME)")
    x = np.ones((5, 2))
    x[1, 0] = np.nan
    x[3, 1] = np.inf
    with pytest.raises(DataError, match="2 row.*first: 1, 3.*pass drop_nan=True"):
        finite_rows(x, "q", "f.npz", drop=False)
    assert finite_rows(x, "q", "f.npz", drop=True).tolist() == [True, False, True, False, True]


def test_missing_and_unknown_files(tmp_path):
    with pytest.raises(DataError, match="no such file"):
        load_arrays(tmp_path / "nope.npz")
    (tmp_path / "x.txt").write_text("1")
    with pytest.raises(DataError, match="unsupported file type"):
        load_arrays(tmp_path / "x.txt")
