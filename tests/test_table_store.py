"""Tests for repro.table_store: a table computed once per content address, verified on read."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from repro.table_store import TABLES, TableStore, stored


class Counter:
    """A table computation that counts its calls."""

    def __init__(self, value: float) -> None:
        self.calls = 0
        self.value = value

    def __call__(self) -> np.ndarray:
        self.calls += 1
        return np.array([[0.0, self.value], [np.pi, np.nextafter(1.0, 2.0)]])


@pytest.fixture
def store(tmp_path: Path):  # noqa: ANN201
    token = TABLES.set(TableStore.beside(tmp_path))
    yield TableStore.beside(tmp_path)
    TABLES.reset(token)


def test_a_table_is_computed_once_and_read_back_bit_for_bit(store: TableStore) -> None:
    compute = Counter(1.0 / 3.0)
    first = stored("t", "inputs", compute)
    again = stored("t", "inputs", compute)
    assert compute.calls == 1
    assert_array_equal(again, first)
    assert again.tobytes() == compute().tobytes()
    assert len(list(store.root.rglob("*.npy"))) == 1


def test_other_inputs_or_name_are_other_tables(store: TableStore) -> None:
    compute = Counter(2.0)
    stored("t", "a", compute)
    stored("t", "b", compute)
    stored("u", "a", compute)
    assert compute.calls == 3
    assert TableStore.key("t", "a") != TableStore.key("t", "b") != TableStore.key("u", "a")


@pytest.mark.parametrize("damage", ["flip", "truncate", "garbage"])
def test_an_altered_file_is_recomputed(store: TableStore, damage: str) -> None:
    compute = Counter(5.0)
    stored("t", "x", compute)
    (path,) = store.root.rglob("*.npy")
    raw = path.read_bytes()
    path.write_bytes({"flip": raw[:-1] + bytes([raw[-1] ^ 1]), "truncate": raw[: len(raw) // 2],
                      "garbage": b"not a table"}[damage])
    assert store.get(TableStore.key("t", "x")) is None
    assert_array_equal(stored("t", "x", compute), compute())
    assert compute.calls == 3  # recomputed (and the second call above is the comparison's)
    assert store.get(TableStore.key("t", "x")) is not None  # and stored again


def test_without_a_store_every_call_computes(tmp_path: Path) -> None:
    assert TABLES.get() is None
    compute = Counter(1.0)
    stored("t", "x", compute)
    stored("t", "x", compute)
    assert compute.calls == 2


def test_an_unwritable_store_costs_only_the_saving(tmp_path: Path) -> None:
    (tmp_path / "tables").write_text("a file where the folder should be")
    token = TABLES.set(TableStore.beside(tmp_path))
    try:
        compute = Counter(1.0)
        assert_array_equal(stored("t", "x", compute), compute())
    finally:
        TABLES.reset(token)
