"""The Python API is the CLI's own path: the same plan, runs, report and errors."""

from __future__ import annotations

from pathlib import Path

import pytest

import repro
from repro.errors import UserError


def test_lists_papers_and_experiments() -> None:
    assert repro.list_papers() == ["fat2010", "penafernandez_dcsv", "raouf2013", "tenbult1993", "veldpaus1996"]
    exps = repro.list_experiments("tenbult1993")
    assert "sweep_k100" in exps and "_continuous" not in exps
    with pytest.raises(UserError, match="unknown paper"):
        repro.list_experiments("nope")


def test_run_one_experiment_returns_data_verdicts_and_figures(tmp_path: Path) -> None:
    """One experiment with an override: its DataFrame, its claims' entries, its figure as a Figure; the
    report folder is the one asked for and holds what the CLI writes."""
    out = repro.run("veldpaus1996", experiment="fig3", overrides=["sim.duration=2.0", "model.k=0.5"],
                    results_dir=tmp_path, cache_dir=tmp_path / "cache")
    res = out.results["fig3"]
    assert res.status == "ok" and res.data["t"].iloc[-1] == pytest.approx(2.0)
    assert {"e_x", "e_y", "u1", "u2"} <= set(res.data.columns)
    assert out.claims["fig3_error_max"]["evaluated"] is True
    assert all(not e["evaluated"] for cid, e in out.claims.items() if cid.startswith("fig8"))
    assert hasattr(out.figures["fig3"], "savefig")
    assert (tmp_path / "veldpaus1996" / "REPORT.md").exists() and out.folder == tmp_path / "veldpaus1996"
    assert out.exit_code in (0, 1)


def test_bad_input_raises_the_clis_error(tmp_path: Path) -> None:
    with pytest.raises(UserError, match="model.k"):
        repro.run("veldpaus1996", experiment="fig3", overrides=["model.k=abc"], results_dir=tmp_path)
    with pytest.raises(UserError, match="sim.duration"):
        repro.run("veldpaus1996", experiment="fig3", overrides=["sim.duration=inf"], results_dir=tmp_path)
