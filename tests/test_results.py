"""Tests for repro.results: storage round trip, atomic folder swap, JSON conversion."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose
from pandas.testing import assert_frame_equal

from repro.results import AtomicFolder, Result, load_result, save_result, to_json


def sample_result(status: str = "ok") -> Result:
    """A Result with seeded random series and assorted scalars."""
    rng = np.random.default_rng(7)
    t = 0.01 * np.arange(200)
    data = pd.DataFrame({"t": t, "x": rng.normal(size=t.size), "y": 1e-6 * rng.normal(size=t.size),
                         "e_x": 1e3 * rng.normal(size=t.size)})
    scalars = {"period": 2.0, "n": 3, "mu": [1.0, 0.5], "name": "floquet",
               "np_float": np.float64(0.25), "np_int": np.int64(4), "flag": np.bool_(True)}
    return Result("fig3", data, scalars, status, "stopped at t = 1.99 s" if status != "ok" else "",
                  wall_s=1.2345, sim_s=1.99)


def leftovers(parent: Path, name: str) -> list[str]:
    """Hidden temporary folders of AtomicFolder beside ``name`` (its lock file stays, by design)."""
    return sorted(p.name for p in parent.iterdir()
                  if p.name.startswith(f".{name}.") and p.name != f".{name}.lock")


# --------------------------------------------------------------------------------------------------
# save_result / load_result
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("status", ["ok", "diverged", "failed"])
def test_round_trip(tmp_path: Path, status: str) -> None:
    """Saved and loaded data are equal to the last bit, dtypes and column order kept; scalars and
    status survive."""
    res = sample_result(status)
    save_result(res, tmp_path)
    assert (tmp_path / "data" / "fig3.npz").is_file()
    assert (tmp_path / "data" / "fig3.json").is_file()
    back = load_result(tmp_path, "fig3")
    assert back is not None
    assert back.experiment == "fig3"
    assert_frame_equal(back.data, res.data, check_exact=True)
    assert back.scalars == {"period": 2.0, "n": 3, "mu": [1.0, 0.5], "name": "floquet",
                            "np_float": 0.25, "np_int": 4, "flag": True}
    assert back.status == status
    assert back.ok == (status == "ok")
    assert back.message == res.message
    assert_allclose(back.wall_s, 1.2345, rtol=0, atol=1e-3)  # stored rounded to ms
    assert_allclose(back.sim_s, 1.99, rtol=0, atol=1e-6)


def test_round_trip_keeps_integer_boolean_and_non_finite_columns(tmp_path: Path) -> None:
    """An integer and a boolean column come back as such, NaN and infinities as themselves, an empty
    frame as an empty frame."""
    data = pd.DataFrame({"t": [0.0, 0.5, 1.0], "k": np.array([1, 2, 3], dtype=np.int64),
                         "on": [True, False, True], "x": [np.nan, np.inf, -0.0]})
    save_result(Result("e", data), tmp_path)
    back = load_result(tmp_path, "e")
    assert back is not None
    assert_frame_equal(back.data, data, check_exact=True)
    assert np.signbit(back.data["x"].iloc[2])
    save_result(Result("none", pd.DataFrame()), tmp_path)
    empty = load_result(tmp_path, "none")
    assert empty is not None and empty.data.empty


@pytest.mark.parametrize("data, message", [
    pytest.param(pd.DataFrame({"t": [0.0], "label": ["a"]}), "column 'label' is object, not numeric", id="text"),
    pytest.param(pd.DataFrame([[0.0, 1.0]], columns=["t", "t"]), "duplicate column names", id="duplicate"),
])
def test_save_refuses_what_the_format_cannot_hold(tmp_path: Path, data: pd.DataFrame, message: str) -> None:
    """A text column (it would need pickle) or two columns of one name: ValueError, nothing written."""
    with pytest.raises(ValueError, match=message):
        save_result(Result("e", data), tmp_path)
    assert not (tmp_path / "data").exists()


def test_round_trip_non_finite_scalars_read_back_as_the_same_floats(tmp_path: Path) -> None:
    """A Result's non-finite scalars read back as the same floats (a claim reading an infinite value from
    the cache must not get None); standard JSON (metrics.json) keeps null."""
    res = Result("e", pd.DataFrame({"t": [0.0, 1.0]}), {"bad": float("nan"), "big": np.inf,
                                                         "list": [1.0, -np.inf]})
    save_result(res, tmp_path)
    back = load_result(tmp_path, "e")
    assert back is not None
    assert np.isnan(back.scalars["bad"]) and back.scalars["big"] == np.inf
    assert back.scalars["list"] == [1.0, -np.inf]
    assert json.loads(to_json({"v": np.inf})) == {"v": None}


def test_load_missing(tmp_path: Path) -> None:
    """No stored files: None."""
    assert load_result(tmp_path, "fig3") is None


def test_load_missing_arrays(tmp_path: Path) -> None:
    """A metadata file without its arrays: None."""
    save_result(sample_result(), tmp_path)
    (tmp_path / "data" / "fig3.npz").unlink()
    assert load_result(tmp_path, "fig3") is None


def test_load_missing_json(tmp_path: Path) -> None:
    """Arrays without their metadata file: None."""
    save_result(sample_result(), tmp_path)
    (tmp_path / "data" / "fig3.json").unlink()
    assert load_result(tmp_path, "fig3") is None


@pytest.mark.parametrize("text", [
    pytest.param('{"experiment": "fig3", "scal', id="truncated"),
    pytest.param("", id="empty"),
    pytest.param(b"\xff\xfe\x00garbage", id="binary"),
])
def test_load_corrupt_json(tmp_path: Path, text: str | bytes) -> None:
    """A truncated, empty or non-UTF-8 metadata file: None."""
    save_result(sample_result(), tmp_path)
    meta = tmp_path / "data" / "fig3.json"
    if isinstance(text, bytes):
        meta.write_bytes(text)
    else:
        meta.write_text(text)
    assert load_result(tmp_path, "fig3") is None


@pytest.mark.parametrize("text", ["null", "[1, 2]", "3", '{"experiment": "fig3"}',
                                  '{"columns": ["t", "x"]}'])
def test_load_json_not_a_result(tmp_path: Path, text: str) -> None:
    """A metadata file that is valid JSON but not an object, or names no columns or other columns than
    the arrays hold: None."""
    save_result(sample_result(), tmp_path)
    (tmp_path / "data" / "fig3.json").write_text(text)
    assert load_result(tmp_path, "fig3") is None


@pytest.mark.parametrize("content", [b"", b"PK\x03\x04 cut short", b"not a zip file at all"])
def test_load_corrupt_arrays(tmp_path: Path, content: bytes) -> None:
    """An empty, cut or foreign arrays file (an interrupted write): None."""
    save_result(sample_result(), tmp_path)
    (tmp_path / "data" / "fig3.npz").write_bytes(content)
    assert load_result(tmp_path, "fig3") is None


def test_load_refuses_pickled_arrays(tmp_path: Path) -> None:
    """An arrays file holding a pickled object is not unpickled: None."""
    save_result(sample_result(), tmp_path)
    columns = json.loads((tmp_path / "data" / "fig3.json").read_text())["columns"]
    with open(tmp_path / "data" / "fig3.npz", "wb") as fh:
        np.savez(fh, **{f"c{i}": np.array([object()] * 2, dtype=object) for i in range(len(columns))})
    assert load_result(tmp_path, "fig3") is None


def test_summary() -> None:
    """summary() is the metrics.json entry, times rounded."""
    res = Result("e", pd.DataFrame({"t": [0.0]}), status="diverged", message="m",
                 wall_s=1.23456, sim_s=0.1234567)
    assert res.summary() == {"status": "diverged", "expect": "ok", "wall_s": 1.235, "sim_s": 0.123457,
                             "message": "m"}
    assert not res.ok and not res.usable and not res.as_expected
    expected = Result("e", pd.DataFrame({"t": [0.0]}), status="diverged", expect="diverged")
    assert expected.usable and expected.as_expected


# --------------------------------------------------------------------------------------------------
# AtomicFolder
# --------------------------------------------------------------------------------------------------


def write_old(target: Path) -> None:
    """Old content: a.txt and sub/b.txt."""
    (target / "sub").mkdir(parents=True)
    (target / "a.txt").write_text("old a")
    (target / "sub" / "b.txt").write_text("old b")


def test_atomic_creates_new_folder(tmp_path: Path) -> None:
    """A target that does not exist yet is created with the new content."""
    target = tmp_path / "results" / "run"
    with AtomicFolder(target) as tmp:
        assert tmp != target and tmp.parent == target.parent
        (tmp / "c.txt").write_text("new")
    assert sorted(p.name for p in target.iterdir()) == ["c.txt"]
    assert leftovers(target.parent, "run") == []


def test_atomic_swap_replaces_content(tmp_path: Path) -> None:
    """After a normal exit the target holds exactly the new content; no temporary folders remain."""
    target = tmp_path / "run"
    write_old(target)
    with AtomicFolder(target) as tmp:
        assert list(tmp.iterdir()) == []
        (tmp / "c.txt").write_text("new c")
        # old content is still in place while writing
        assert (target / "a.txt").read_text() == "old a"
    assert sorted(p.name for p in target.iterdir()) == ["c.txt"]
    assert (target / "c.txt").read_text() == "new c"
    assert leftovers(tmp_path, "run") == []


@pytest.mark.parametrize("keep", [False, True])
def test_atomic_exception_keeps_old(tmp_path: Path, keep: bool) -> None:
    """An exception inside the block propagates, leaves the old content whole and removes the temp folder."""
    target = tmp_path / "run"
    write_old(target)
    with pytest.raises(RuntimeError, match="interrupted"):
        with AtomicFolder(target, keep=keep) as tmp:
            (tmp / "a.txt").write_text("half-written")
            (tmp / "c.txt").write_text("new")
            raise RuntimeError("interrupted")
    assert sorted(p.name for p in target.iterdir()) == ["a.txt", "sub"]
    assert (target / "a.txt").read_text() == "old a"
    assert (target / "sub" / "b.txt").read_text() == "old b"
    assert sorted(p.name for p in tmp_path.iterdir()) == [".run.lock", "run"]


def test_atomic_exception_without_old_leaves_nothing(tmp_path: Path) -> None:
    """An exception when there was no old content leaves no target and no temporary folder."""
    target = tmp_path / "run"
    with pytest.raises(ValueError):
        with AtomicFolder(target) as tmp:
            (tmp / "x").write_text("x")
            raise ValueError("stop")
    assert [p.name for p in tmp_path.iterdir()] == [".run.lock"]


def test_atomic_keep_starts_from_copy(tmp_path: Path) -> None:
    """keep=True: the temporary folder starts as a copy; updates and additions are swapped in."""
    target = tmp_path / "run"
    write_old(target)
    with AtomicFolder(target, keep=True) as tmp:
        assert (tmp / "a.txt").read_text() == "old a"
        assert (tmp / "sub" / "b.txt").read_text() == "old b"
        (tmp / "a.txt").write_text("new a")
        (tmp / "c.txt").write_text("new c")
        assert (target / "a.txt").read_text() == "old a"  # the copy is independent
    assert (target / "a.txt").read_text() == "new a"
    assert (target / "sub" / "b.txt").read_text() == "old b"
    assert (target / "c.txt").read_text() == "new c"
    assert leftovers(tmp_path, "run") == []


def test_atomic_keep_without_old(tmp_path: Path) -> None:
    """keep=True with no existing target starts empty."""
    target = tmp_path / "run"
    with AtomicFolder(target, keep=True) as tmp:
        assert list(tmp.iterdir()) == []
        (tmp / "c.txt").write_text("c")
    assert sorted(p.name for p in target.iterdir()) == ["c.txt"]


def test_atomic_with_save_result(tmp_path: Path) -> None:
    """save_result into an AtomicFolder, then load from the swapped-in target."""
    target = tmp_path / "out"
    with AtomicFolder(target) as tmp:
        save_result(sample_result(), tmp)
    back = load_result(target, "fig3")
    assert back is not None and back.ok


# --------------------------------------------------------------------------------------------------
# to_json
# --------------------------------------------------------------------------------------------------


def _strict_loads(text: str) -> object:
    """json.loads that rejects NaN / Infinity literals (which are not JSON)."""
    def reject(name: str) -> None:
        raise ValueError(f"non-standard JSON constant {name}")
    return json.loads(text, parse_constant=reject)


def test_to_json_numpy_and_non_finite() -> None:
    """numpy scalars and arrays become plain JSON; nan / inf / -inf become null."""
    value = {
        "f64": np.float64(1.5), "f32": np.float32(0.25), "i64": np.int64(-3), "i32": np.int32(7),
        "b": np.bool_(False), "arr": np.array([1.0, np.nan, 3.0]), "iarr": np.arange(3),
        "nested": {"inf": float("inf"), "ninf": -np.inf, "list": [np.float64(np.nan), 2]},
        "tuple": (1, np.float64(2.0)), 5: "int key", "s": "text", "none": None, "py": True,
    }
    text = to_json(value)
    assert text.endswith("\n")
    back = _strict_loads(text)
    assert back == {
        "f64": 1.5, "f32": 0.25, "i64": -3, "i32": 7, "b": False, "arr": [1.0, None, 3.0],
        "iarr": [0, 1, 2], "nested": {"inf": None, "ninf": None, "list": [None, 2]},
        "tuple": [1, 2.0], "5": "int key", "s": "text", "none": None, "py": True,
    }


def test_to_json_2d_array() -> None:
    """A 2-D array becomes nested lists."""
    back = _strict_loads(to_json({"m": np.eye(2)}))
    assert back == {"m": [[1.0, 0.0], [0.0, 1.0]]}


def test_to_json_plain_nan() -> None:
    """A bare non-finite float is null."""
    assert _strict_loads(to_json(float("nan"))) is None
    assert math.isclose(_strict_loads(to_json(2.5)), 2.5)  # type: ignore[arg-type]


def test_to_json_zero_dim_array() -> None:
    """A 0-d numpy array is a number."""
    assert _strict_loads(to_json({"v": np.asarray(1.5), "n": np.asarray(np.nan)})) == {"v": 1.5, "n": None}
