"""The multirun gatherer on a hand-made sweep folder."""

from __future__ import annotations

import json
from pathlib import Path

from repro.sweep import gather


def make_job(root: Path, num: int, k: float, value: float | None, status: str = "ok") -> None:
    """A job folder as Hydra and repro leave it."""
    job = root / str(num)
    (job / ".hydra").mkdir(parents=True)
    (job / ".hydra" / "overrides.yaml").write_text(f"- experiment=fig3\n- model.k={k}\n")
    if value is None:
        return
    folder = job / "results" / "veldpaus1996"
    folder.mkdir(parents=True)
    metrics = {"claims": {"c1": {"value": value, "status": "pass"}}, "figures": ["fig3"],
               "experiments": {"fig3": {"status": status}}}
    (folder / "metrics.json").write_text(json.dumps(metrics))


def test_gather_table_and_plot(tmp_path: Path) -> None:
    """One row per job, the swept key as a column, failures marked, and a plot."""
    make_job(tmp_path, 0, 0.2, 1.0)
    make_job(tmp_path, 1, 5.0, 2.0, status="diverged")
    make_job(tmp_path, 2, 1.0, None)
    table = gather(tmp_path, ["model.k"])
    assert list(table["model.k"]) == [0.2, 5.0, 1.0]
    assert list(table["status"]) == ["ok", "experiment not ok", "no result"]
    assert (tmp_path / "sweep.csv").exists() and (tmp_path / "sweep.png").exists()
