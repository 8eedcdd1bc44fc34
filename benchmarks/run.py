"""Benchmark: wall time of each experiment and of whole papers, written as a table (not a test).

    python benchmarks/run.py [paper ...]      # default: every paper in conf/paper/

Each paper is run once through the ``repro`` command into a temporary folder, with an empty cache; the
table gives the command's wall time (start-up, composition and report included) and each experiment's own
wall time, simulated time and number of evaluations of the dynamics, as recorded in metrics.json and
data/; each paper is then rerun on the cache it filled (warm: nothing changed). ``repro paper=all`` is timed
warm on that cache and cold on an empty one. The MPC's time per step is a benchmark of its own: ``benchmarks/mpc.py``.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run_paper(key: str, cache_dir: Path | None = None) -> tuple[float, dict, Path]:
    """Run one paper (``key`` may be ``all``); (wall seconds, metrics, folder).

    Without ``cache_dir`` the cache is off (every experiment computed)."""
    out = Path(tempfile.mkdtemp(prefix="repro-bench-"))
    cache = [f"cache_dir={cache_dir}"] if cache_dir else ["cache=false"]
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "repro.cli", f"paper={key}", f"results_dir={out}",
                           *cache], cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if proc.returncode not in (0, 1, 3):  # 1: a claim failed, 3: an experiment not ok (both reported)
        raise SystemExit(f"{key}: repro failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    if key == "all":
        return wall, {}, out
    return wall, json.loads((out / key / "metrics.json").read_text()), out / key


SWEEP = ("experiment=fig5", "model.k=0.2,0.46,1,5")


def run_sweep(launcher: list[str]) -> float:
    """Wall time of a 4-job multirun with the given launcher overrides."""
    out = Path(tempfile.mkdtemp(prefix="repro-bench-sweep-"))
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "repro.cli", "-m", *launcher, *SWEEP,
                           f"hydra.sweep.dir={out}", "cache=false"], cwd=ROOT, capture_output=True,
                          text=True)
    if proc.returncode != 0:
        raise SystemExit(f"sweep failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return time.perf_counter() - start


def _machine() -> dict:
    return {"date": f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M UTC}",
            "processor": platform.processor() or platform.machine(), "python": platform.python_version(),
            "cores": os.cpu_count(), "openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "unset"),
            "load_1min": os.getloadavg()[0]}


def main(keys: list[str]) -> None:
    """Run the papers; write benchmarks/results.md (the table) and benchmarks/results.json (the same
    numbers for a script comparing two benchmarks)."""
    keys = keys or sorted(p.stem for p in (ROOT / "conf" / "paper").glob("*.yaml") if p.stem != "all")
    machine = _machine()
    lines = ["# Benchmark", "",
             f"{machine['date']}, {machine['processor']}, Python {machine['python']}, {machine['cores']} cores, "
             f"OPENBLAS_NUM_THREADS={machine['openblas_threads']}, load {machine['load_1min']:.2f} at the start; "
             "one run each (`python benchmarks/run.py`).", "",
             "MPC time per step: [mpc.md](mpc.md) (`python benchmarks/mpc.py`).", "",
             "| paper | experiment | status | simulated [s] | wall [s] | evaluations | wall per simulated s |",
             "|---|---|---|---|---|---|---|"]
    record: dict = {"machine": machine, "experiments": [], "papers": {}, "all": {}, "sweep": {}}
    cache_dir = Path(tempfile.mkdtemp(prefix="repro-bench-cache-"))
    for key in keys:
        wall, metrics, folder = run_paper(key, cache_dir)
        warm, _, _ = run_paper(key, cache_dir)
        record["papers"][key] = {"cold_s": round(wall, 2), "warm_s": round(warm, 2)}
        for name, e in metrics["experiments"].items():
            meta = json.loads((folder / "data" / f"{name}.json").read_text())
            evals = meta.get("scalars", {}).get("n_evaluations", "-")
            rate = e["wall_s"] / e["sim_s"] if e["sim_s"] else float("nan")
            record["experiments"].append({"paper": key, "experiment": name, "status": e["status"],
                                          "sim_s": e["sim_s"], "wall_s": e["wall_s"],
                                          "evaluations": evals, "wall_per_sim_s": rate})
            lines.append(f"| {key} | {name} | {e['status']} | {e['sim_s']:.3g} | {e['wall_s']:.2f} | "
                         f"{evals} | {rate:.3f} |")
    lines += ["", "| paper | `repro paper=<key>` cold [s] | warm, nothing changed [s] |", "|---|---|---|"]
    lines += [f"| {key} | {v['cold_s']:.1f} | {v['warm_s']:.1f} |" for key, v in record["papers"].items()]
    warm, _, _ = run_paper("all", cache_dir)
    cold_all, _, _ = run_paper("all", Path(tempfile.mkdtemp(prefix="repro-bench-cache-all-")))
    record["all"] = {"cold_s": round(cold_all, 2), "warm_s": round(warm, 2),
                     "cold_sum_of_papers_s": round(sum(v["cold_s"] for v in record["papers"].values()), 2)}
    lines += ["", "| `repro paper=all` | wall [s] |", "|---|---|",
              f"| cold (empty cache) | {cold_all:.1f} |",
              f"| cold, the papers one by one (sum of the above) | {record['all']['cold_sum_of_papers_s']:.1f} |",
              f"| warm (nothing changed) | {warm:.1f} |"]
    serial = run_sweep([])
    parallel = run_sweep(["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"])
    record["sweep"] = {"overrides": list(SWEEP), "serial_s": round(serial, 2), "joblib_2_s": round(parallel, 2),
                       "speed_up": round(serial / parallel, 3)}
    lines += ["", f"| sweep `{' '.join(SWEEP)}` (cache off) | wall [s] |", "|---|---|",
              f"| serial (basic launcher) | {serial:.1f} |", f"| joblib, 2 workers | {parallel:.1f} |",
              f"| speed-up | {serial / parallel:.2f} |"]
    record["machine"]["load_1min_end"] = os.getloadavg()[0]
    text = "\n".join(lines) + "\n"
    (ROOT / "benchmarks" / "results.md").write_text(text)
    (ROOT / "benchmarks" / "results.json").write_text(json.dumps(record, indent=1, default=str) + "\n")
    print(text)


if __name__ == "__main__":
    main(sys.argv[1:])
