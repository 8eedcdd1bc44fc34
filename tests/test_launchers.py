"""Hydra launchers on a tiny sweep: joblib and repro's fork launcher in parallel, submitit locally, the
Slurm preset composes."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]


def sweep(tmp_path: Path, *launcher: str) -> subprocess.CompletedProcess[str]:
    """A two-job sweep of fig3 on a short horizon."""
    return subprocess.run([sys.executable, "-m", "repro.cli", "-m", *launcher, "experiment=fig3",
                           "model.k=0.2,5", "sim.duration=0.3", f"hydra.sweep.dir={tmp_path}",
                           f"cache_dir={tmp_path}/cache"], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)


def gathered(tmp_path: Path) -> list[str]:
    """The rows of sweep.csv."""
    return (tmp_path / "sweep.csv").read_text().splitlines()


@pytest.mark.parametrize("launcher", [
    ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"],
    ["hydra/launcher=submitit_local", "hydra.launcher.timeout_min=5"],
    ["hydra/launcher=fork", "hydra.launcher.n_jobs=2"],
])
def test_launcher_runs_and_gathers(tmp_path: Path, launcher: list[str]) -> None:
    """Every job runs under the launcher and the gatherer finds all of them."""
    plugin = {"joblib": "hydra_joblib_launcher", "submitit_local": "hydra_submitit_launcher",
              "fork": "repro_launcher"}[launcher[0].split("=")[1]]
    pytest.importorskip("hydra_plugins." + plugin)
    out = sweep(tmp_path, *launcher)
    assert out.returncode in (0, 1), out.stderr[-2000:]  # 1: a claim failed on this short horizon
    rows = gathered(tmp_path)
    assert len(rows) == 3 and all(r.endswith(",ok") or "claims failed" in r for r in rows[1:])


def test_fork_launcher_gives_the_serial_sweep(tmp_path: Path) -> None:
    """hydra/launcher=fork: the jobs' gathered values are the serial (basic launcher) sweep's, to the digit,
    and each job's REPORT.md is its own (no state of one forked job leaks into another's)."""
    serial = sweep(tmp_path / "serial")
    forked = sweep(tmp_path / "fork", "hydra/launcher=fork", "hydra.launcher.n_jobs=2")
    assert forked.returncode == serial.returncode, forked.stderr[-2000:]
    assert "on 2 forked workers" in forked.stdout + forked.stderr
    assert [r.replace(str(tmp_path / "fork"), "") for r in gathered(tmp_path / "fork")] == \
        [r.replace(str(tmp_path / "serial"), "") for r in gathered(tmp_path / "serial")]  # (each its cache_dir)
    for job, k in (("0", 0.2), ("1", 5.0)):
        config = tmp_path / "fork" / job / "results" / "veldpaus1996" / "config" / "fig3.yaml"
        assert yaml.safe_load(config.read_text())["model"]["k"] == k


def test_fork_launcher_refuses_a_bad_worker_count(tmp_path: Path) -> None:
    """A worker count that is no whole number >= 0 is bad input: exit 2 with the key, before any job."""
    out = sweep(tmp_path, "hydra/launcher=fork", "hydra.launcher.n_jobs=-1")
    assert out.returncode == 2 and "hydra.launcher.n_jobs must be a whole number >= 0" in out.stderr
    assert not (tmp_path / "0").exists()


@pytest.mark.parametrize("launcher", [[], ["hydra/launcher=fork", "hydra.launcher.n_jobs=2"]])
def test_failed_job_does_not_stop_the_others(tmp_path: Path, launcher: list[str]) -> None:
    """A job that diverges is listed with its reason, the others run, the sweep exits 3 (as a single
    run whose experiment diverged). (The torsional 4600 N/m with a raised gain: Euler at 100 Hz leaves the
    state bound at 1.58 s; at 4600 N/m alone the rigid transverse runs away without leaving it.)"""
    out = subprocess.run([sys.executable, "-m", "repro.cli", "-m", *launcher, "experiment=fig3",
                          "model.k=460,4600", "controller.K_P=[1000,1000,2]", "sim.duration=2",
                          f"hydra.sweep.dir={tmp_path}",
                          "cache=false"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert out.returncode == 3, out.stderr[-2000:]
    assert "job 1 experiment not ok: fig3 diverged" in out.stderr
    rows = gathered(tmp_path)
    assert len(rows) == 3 and ",ok," in rows[1] + "," and "diverged" in rows[2]


def test_sweep_with_a_results_dir_keeps_each_job(tmp_path: Path) -> None:
    """With results_dir given, each job writes <results_dir>/<job number>/ and the gatherer finds it."""
    out = subprocess.run([sys.executable, "-m", "repro.cli", "-m", "experiment=fig3", "model.k=0.2,5",
                          "sim.duration=0.3", f"hydra.sweep.dir={tmp_path}/sweep",
                          f"results_dir={tmp_path}/res", f"cache_dir={tmp_path}/cache"],
                         cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert out.returncode in (0, 1), out.stderr[-2000:]  # 1: a claim failed on this short horizon
    for job in ("0", "1"):
        assert (tmp_path / "res" / job / "veldpaus1996" / "metrics.json").exists()
    rows = gathered(tmp_path / "sweep")
    assert len(rows) == 3 and not any("no result" in r for r in rows)
    ks = sorted(r.split(",")[rows[0].split(",").index("model.k")] for r in rows[1:])
    assert [float(k) for k in ks] == [0.2, 5.0]


def test_slurm_preset_composes() -> None:
    """The Slurm preset resolves on top of submitit's launcher config."""
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    out = subprocess.run([sys.executable, "-m", "repro.cli", "hydra/launcher=slurm",
                          "hydra.launcher.partition=test", "--cfg", "hydra", "-p", "hydra.launcher"],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "SlurmLauncher" in out.stdout and "partition: test" in out.stdout
