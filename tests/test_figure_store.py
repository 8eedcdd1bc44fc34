"""The figure store: content addresses, intact round trips, damaged entries are misses."""

from __future__ import annotations

from pathlib import Path

from repro.cache import CacheKey
from repro.figure_store import FigureStore, figure_key

_RUN = CacheKey("c" * 64, "d" * 64, "e" * 64)


def _png(path: Path, payload: bytes = b"\x89PNG fake image bytes") -> Path:
    path.write_bytes(payload)
    return path


def test_key_follows_spec_runs_and_id() -> None:
    spec = {"experiments": ["fig3"], "title": "Fig. 3"}
    base = figure_key("fig3", spec, {"fig3": _RUN})
    assert base == figure_key("fig3", dict(spec), {"fig3": _RUN})
    assert base != figure_key("fig4", spec, {"fig3": _RUN})
    assert base != figure_key("fig3", {**spec, "title": "Fig. 3 (b)"}, {"fig3": _RUN})
    other = CacheKey("c" * 63 + "0", "d" * 64, "e" * 64)
    assert base != figure_key("fig3", spec, {"fig3": other})


def test_round_trip_copies_the_figure_and_its_notes(tmp_path: Path) -> None:
    store = FigureStore.beside(tmp_path / "cache")
    drawn = _png(tmp_path / "drawn.png")
    dest = tmp_path / "out.png"
    assert store.get("ab" * 32, dest) is None and not dest.exists()
    store.put("ab" * 32, drawn, ["axis follows our data"])
    assert store.get("ab" * 32, dest) == ["axis follows our data"]
    assert dest.read_bytes() == drawn.read_bytes()


def test_damaged_entry_is_a_miss(tmp_path: Path) -> None:
    store = FigureStore(tmp_path / "figures")
    store.put("cd" * 32, _png(tmp_path / "drawn.png"), [])
    png = next((tmp_path / "figures").rglob("*.png"))
    png.write_bytes(png.read_bytes()[:-3])  # truncated
    dest = _png(tmp_path / "old.png", b"previous")
    assert store.get("cd" * 32, dest) is None
    assert dest.read_bytes() == b"previous"  # untouched
    record = next((tmp_path / "figures").rglob("*.json"))
    record.write_text("{not json")
    assert store.get("cd" * 32, dest) is None
