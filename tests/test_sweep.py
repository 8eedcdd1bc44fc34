"""The multirun gatherer on a hand-made sweep folder; the launcher's workers stopped at a sweep's end."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from repro.sweep import gather, release_joblib_workers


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


JOBLIB = "hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher"


def _gone(pid: int) -> bool:
    """The process has exited (no longer there, or a zombie not yet reaped)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().split(") ")[1].startswith("Z")
    except (OSError, IndexError):
        return True


def test_joblib_workers_are_stopped_when_the_sweep_ends() -> None:
    """The joblib launcher's idle workers (loky keeps them for a next call) are stopped at the sweep's
    end, so that the command's exit does not wait for them; another launcher's end leaves them."""
    joblib = pytest.importorskip("joblib")
    pids = set(joblib.Parallel(n_jobs=2, backend="loky")(joblib.delayed(os.getpid)() for _ in range(4)))
    assert os.getpid() not in pids and pids
    release_joblib_workers(OmegaConf.create({"_target_": "hydra._internal.core_plugins.basic_launcher."
                                                          "BasicLauncher"}))
    release_joblib_workers(OmegaConf.create({"_target_": JOBLIB, "n_jobs": 1}))
    time.sleep(0.5)
    assert not any(_gone(pid) for pid in pids)
    release_joblib_workers(OmegaConf.create({"_target_": JOBLIB, "n_jobs": 2}))
    deadline = time.monotonic() + 30
    while not all(_gone(pid) for pid in pids):
        assert time.monotonic() < deadline, "the workers were not stopped"
        time.sleep(0.05)
