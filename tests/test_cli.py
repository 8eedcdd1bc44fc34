"""The ``repro`` command end to end, as a user runs it (a subprocess, a short horizon)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def repro(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    """Run the console entry point (with a cache of its own in the temporary results folder)."""
    extra = [f"cache_dir={a.split('=', 1)[1]}/cache" for a in args if a.startswith("results_dir=")]
    return subprocess.run([sys.executable, "-m", "repro.cli", *args, *extra], cwd=cwd,
                          capture_output=True, text=True, timeout=600)


@pytest.mark.slow
def test_whole_paper_short_horizon(tmp_path: Path) -> None:
    """Every experiment runs, every figure is drawn, metrics.json follows the contract."""
    out = repro("paper=veldpaus1996", "sim.duration=1.0", f"results_dir={tmp_path}")
    assert out.returncode in (0, 1), out.stderr  # 1: a claim failed on this short horizon
    folder = tmp_path / "veldpaus1996"
    metrics = json.loads((folder / "metrics.json").read_text())
    figures = ["fig3", "fig4", "fig5", "fig6", "fig7", "fig7_projected", "fig8", "floquet", "floquet_simulated"]
    assert sorted(metrics["figures"]) == sorted(figures)
    for fid in figures:
        assert (folder / "figures" / f"{fid}.png").stat().st_size > 10_000
    assert {e["status"] for e in metrics["experiments"].values()} == {"ok"}
    for name in metrics["experiments"]:
        assert (folder / "data" / f"{name}.csv.gz").exists() and (folder / "data" / f"{name}.json").exists()
        assert (folder / "config" / f"{name}.yaml").exists()
    claims = metrics["claims"]
    assert claims and all(v["status"] in {"pass", "fail", "not-reproducible"} for v in claims.values())
    for entry in claims.values():  # the DESIGN.md "Results" contract
        assert {"value", "paper", "tolerance", "status", "kind", "controls", "weak", "depends_on"} <= set(entry)
    assert set(metrics["assumptions"]) and {"figures", "experiments", "summary"} <= set(metrics)
    report = (folder / "REPORT.md").read_text()
    assert "## Claims" in report and "![fig3](figures/fig3.png)" in report
    assert metrics["provenance"]["commit"]


def test_one_experiment_keeps_the_rest(tmp_path: Path) -> None:
    """``experiment=fig3`` runs fig3 and draws only the figures that use it."""
    out = repro("experiment=fig3", "sim.duration=0.5", f"results_dir={tmp_path}")
    assert out.returncode in (0, 1), out.stderr
    metrics = json.loads((tmp_path / "veldpaus1996" / "metrics.json").read_text())
    assert list(metrics["experiments"]) == ["fig3"]
    assert metrics["figures"] == ["fig3"]
    out = repro("experiment=fig4", "sim.duration=0.5", f"results_dir={tmp_path}")
    metrics = json.loads((tmp_path / "veldpaus1996" / "metrics.json").read_text())
    assert set(metrics["experiments"]) == {"fig3", "fig4"}
    assert metrics["figures"] == ["fig3", "fig4"]


@pytest.mark.parametrize("args, needle", [
    (["paper=nope"], "veldpaus1996"),
    (["experiment=fig99"], "fig3, fig4"),
    (["model.k=-1"], "model.k"),
    (["model.foo=1"], "foo"),
    (["integrator.dt=0"], "integrator.dt"),
    (["integrator=nope"], "rk45"),
])
def test_bad_input_is_a_clear_error(tmp_path: Path, args: list[str], needle: str) -> None:
    """Bad input: non-zero exit, a message naming what is wrong or what exists, no traceback."""
    out = repro(*args, f"results_dir={tmp_path}")
    assert out.returncode != 0
    assert needle in out.stderr + out.stdout
    assert "Traceback" not in out.stderr + out.stdout
    assert not (tmp_path / "veldpaus1996").exists()


def test_multirun_sweep(tmp_path: Path) -> None:
    """A Hydra multirun over the stiffness runs one job per value, each with its own results."""
    out = repro("-m", "experiment=fig3", "model.k=0.2,5", "sim.duration=0.3",
                f"hydra.sweep.dir={tmp_path}", f"cache_dir={tmp_path}/cache")
    assert out.returncode in (0, 1), out.stderr  # 1: a claim failed on this short horizon, as a single run
    for job in ("0", "1"):
        metrics = json.loads((tmp_path / job / "results" / "veldpaus1996" / "metrics.json").read_text())
        assert metrics["experiments"]["fig3"]["status"] == "ok"
    table = (tmp_path / "sweep.csv").read_text().splitlines()
    assert len(table) == 3 and "model.k" in table[0] and "fig3_error_max" in table[0]
    assert table[1].split(",")[table[0].split(",").index("model.k")] == "0.2"
    assert (tmp_path / "sweep.png").exists()


def test_second_run_is_taken_from_the_cache(tmp_path: Path) -> None:
    """Nothing changed: nothing is re-simulated; one parameter changed: exactly that experiment runs."""
    args = ("experiment=fig3", "sim.duration=0.5", f"results_dir={tmp_path}")
    first = repro(*args)
    assert "fig3: ok" in first.stderr and "cached" not in first.stderr
    assert "figures: 1 drawn, 0 unchanged" in first.stderr, first.stderr
    png = tmp_path / "veldpaus1996" / "figures" / "fig3.png"
    drawn = png.read_bytes()
    second = repro(*args)
    assert "cached (key" in second.stderr, second.stderr
    assert "figures: 0 drawn, 1 unchanged" in second.stderr, second.stderr
    assert png.read_bytes() == drawn
    metrics = json.loads((tmp_path / "veldpaus1996" / "metrics.json").read_text())
    assert metrics["experiments"]["fig3"]["source"].startswith("cached")
    changed = repro(*args, "model.k=0.3")
    assert "config changed" in changed.stderr, changed.stderr
    assert "figures: 1 drawn, 0 unchanged" in changed.stderr, changed.stderr
    forced = repro(*args, "cache=false")
    assert "computed: cache=false" in forced.stderr


def test_unregistered_figure_kind_is_refused_before_work(tmp_path: Path) -> None:
    """A figure kind is a registered short name: a dotted path (or anything else) is refused at plan time
    with exit 2, naming the key and listing what is registered; nothing is simulated."""
    out = repro("paper=veldpaus1996", "experiment=fig3", "sim.duration=0.2",
                "+paper.figures.fig3.kind=json.loads", f"results_dir={tmp_path}")
    assert out.returncode == 2, out.stderr
    assert "paper.figures.fig3.kind" in out.stderr and "panels" in out.stderr
    assert not (tmp_path / "veldpaus1996").exists()

def test_all_papers_and_index(tmp_path: Path) -> None:
    """``paper=all`` runs every paper and writes results/README.md with one row per paper."""
    out = repro("paper=all", "sim.duration=0.3", f"results_dir={tmp_path}")
    assert out.returncode in (0, 1), out.stderr
    index = (tmp_path / "README.md").read_text()
    assert "| `veldpaus1996` |" in index and "(veldpaus1996/REPORT.md)" in index
    written = {p: p.stat().st_mtime_ns for p in tmp_path.rglob("*") if p.is_file() and "cache" not in p.parts}
    again = repro("paper=all", "sim.duration=0.3", f"results_dir={tmp_path}")
    assert again.returncode == out.returncode, again.stderr
    assert again.stderr.count(": unchanged (every input and Result as when it was written") == 5, again.stderr
    assert "no cache entry" not in again.stderr and "figures:" not in again.stderr
    assert {p: p.stat().st_mtime_ns for p in written} == written  # nothing rewritten, not even README.md
    (tmp_path / "raouf2013" / "REPORT.md").write_text("edited")  # a folder that is not as stamped
    edited = repro("paper=all", "sim.duration=0.3", f"results_dir={tmp_path}")
    assert edited.stderr.count(": unchanged (") == 4, edited.stderr
    assert "wrote " + str(tmp_path / "raouf2013") + "/REPORT.md" in edited.stderr, edited.stderr
    assert (tmp_path / "raouf2013" / "REPORT.md").read_text().startswith("# Reproduction report")
    bad = repro("paper=all", "experiment=fig3", f"results_dir={tmp_path}")
    assert bad.returncode == 2 and "paper=<key>" in bad.stderr


def test_start_up_imports_no_solver_or_plotting_library() -> None:
    """``import repro.cli`` and the registration of every buildable class's schema (what every command,
    and every warm run, pays) leave matplotlib, the ODE solvers, the optimisers and the interpolators
    (scipy.interpolate loads scipy.optimize: ~0.2 s) to their first use."""
    heavy = ("matplotlib", "scipy.integrate", "scipy.optimize", "scipy.interpolate", "cvxpy", "clarabel",
             "highspy", "PIL")
    code = ("import sys, repro.cli; from repro.config.schema import register; register(); "
            f"print(' '.join(m for m in {heavy!r} if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == []
