"""Benchmark: wall time of each experiment, of whole papers cold and warm, and of a sweep (not a test).

    python benchmarks/run.py

``repro paper=all`` is run once into a temporary folder with an empty cache (cold); the table gives each
experiment's own wall time, simulated time and number of evaluations of the dynamics, as recorded in
metrics.json and data/. Then, on the cache and the folders it filled:

* ``repro paper=all`` again (warm, nothing changed: every folder is current and left alone);
* ``repro paper=<key>`` for each paper (warm);
* ``repro paper=all`` after one claim's tolerance changed (in a copy of the tree, so the repository is
  not edited; the copy's code, configs and cache are the same): only that paper's report is rewritten;
* a 4-job sweep, serial, on 2 joblib workers and on 2 workers of the fork launcher (cache off).

Writes ``benchmarks/results.md`` (the tables) and ``benchmarks/results.json`` (the same numbers, for a
script comparing two benchmarks). The MPC's time per step is ``benchmarks/mpc.py``'s, the UR5 model
terms' ``benchmarks/model_terms.py``'s.
"""

from __future__ import annotations

import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run_paper(key: str, cache_dir: Path, out: Path, cwd: Path = ROOT) -> tuple[float, str]:
    """Run one paper (``key`` may be ``all``) into ``out``; (wall seconds, stderr)."""
    env = {**os.environ, "PYTHONPATH": str(cwd)}
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "repro.cli", f"paper={key}", f"results_dir={out}",
                           f"cache_dir={cache_dir}"], cwd=cwd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - start
    if proc.returncode not in (0, 1, 3):  # 1: a claim failed, 3: an experiment not ok (both reported)
        raise SystemExit(f"{key}: repro failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return wall, proc.stderr


def unchanged(stderr: str) -> int:
    """How many folders the run found current (left alone)."""
    return stderr.count(": unchanged (every input and Result as when it was written")


def tree_copy() -> Path:
    """The repository's code, configs and papers in a temporary folder (no results, caches, .git)."""
    copy = Path(tempfile.mkdtemp(prefix="repro-bench-tree-")) / "repro"
    shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns(
        ".git", "results", ".repro-cache", "outputs", "multirun", ".ci-venv", "*.egg-info", "__pycache__"))
    # compiled as the user's checkout is (the first import of a fresh copy compiles every module, ~1 s)
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(copy / "repro")], check=True)
    return copy


def change_a_tolerance(tree: Path, key: str) -> str:
    """Widen the first relative tolerance of ``key``'s claims in ``tree`` by 20 %; the line changed."""
    path = tree / "papers" / key / "claims.yaml"
    lines = path.read_text().splitlines(keepends=True)
    for i, line in enumerate(lines):
        found = re.search(r"\brel: *([0-9.eE+-]+)", line)
        if found:
            value = float(found.group(1))
            lines[i] = line[:found.start(1)] + repr(round(value * 1.2, 12)) + line[found.end(1):]
            path.write_text("".join(lines))
            return lines[i].strip()
    raise SystemExit(f"{key}: no relative tolerance to change")


SWEEP = ("experiment=fig5", "model.k=0.2,0.46,1,5")


def run_sweep(launcher: list[str]) -> float:
    """Wall time of a 4-job multirun with the given launcher overrides."""
    out = Path(tempfile.mkdtemp(prefix="repro-bench-sweep-"))
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "repro.cli", "-m", *launcher, *SWEEP,
                           f"hydra.sweep.dir={out}", "cache=false"], cwd=ROOT, capture_output=True,
                          text=True)
    if proc.returncode not in (0, 1, 3):  # a sweep exits with its worst job's status (1: a claim failed)
        raise SystemExit(f"sweep failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return time.perf_counter() - start


def _machine() -> dict:
    return {"date": f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M UTC}",
            "processor": platform.processor() or platform.machine(), "python": platform.python_version(),
            "cores": os.cpu_count(), "openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "unset"),
            "load_1min": os.getloadavg()[0]}


def main() -> None:
    """Run the benchmark (module docstring); write benchmarks/results.md and benchmarks/results.json."""
    keys = sorted(p.stem for p in (ROOT / "conf" / "paper").glob("*.yaml") if p.stem != "all")
    machine = _machine()
    lines = ["# Benchmark", "",
             f"{machine['date']}, {machine['processor']}, Python {machine['python']}, {machine['cores']} cores, "
             f"OPENBLAS_NUM_THREADS={machine['openblas_threads']}, load {machine['load_1min']:.2f} at the start; "
             "one run each (`python benchmarks/run.py`).", "",
             "MPC time per step: [mpc.md](mpc.md) (`python benchmarks/mpc.py`); the UR5's model terms: "
             "[model_terms.md](model_terms.md).", "",
             "| paper | experiment | status | simulated [s] | wall [s] | evaluations | wall per simulated s |",
             "|---|---|---|---|---|---|---|"]
    record: dict = {"machine": machine, "experiments": [], "papers": {}, "all": {}, "sweep": {}}
    cache_dir = Path(tempfile.mkdtemp(prefix="repro-bench-cache-"))
    out = Path(tempfile.mkdtemp(prefix="repro-bench-out-"))
    cold_all, _ = run_paper("all", cache_dir, out)
    print(f"paper=all cold: {cold_all:.1f} s", flush=True)
    for key in keys:
        metrics = json.loads((out / key / "metrics.json").read_text())
        for name, e in metrics["experiments"].items():
            meta = json.loads((out / key / "data" / f"{name}.json").read_text())
            evals = meta.get("scalars", {}).get("n_evaluations", "-")
            rate = e["wall_s"] / e["sim_s"] if e["sim_s"] else float("nan")
            record["experiments"].append({"paper": key, "experiment": name, "status": e["status"],
                                          "sim_s": e["sim_s"], "wall_s": e["wall_s"],
                                          "evaluations": evals, "wall_per_sim_s": rate})
            lines.append(f"| {key} | {name} | {e['status']} | {e['sim_s']:.3g} | {e['wall_s']:.2f} | "
                         f"{evals} | {rate:.3f} |")
    warm_all, err = run_paper("all", cache_dir, out)
    warm_current = unchanged(err)
    print(f"paper=all warm: {warm_all:.2f} s, {warm_current} folders left alone", flush=True)
    for key in keys:
        warm, err = run_paper(key, cache_dir, out)
        record["papers"][key] = {"warm_s": round(warm, 2), "left_alone": unchanged(err) == 1}
    tree = tree_copy()
    changed_line = change_a_tolerance(tree, keys[-1])
    tol_all, err = run_paper("all", cache_dir, out, cwd=tree)
    print(f"paper=all after a tolerance change: {tol_all:.2f} s, {unchanged(err)} left alone", flush=True)
    shutil.rmtree(tree.parent, ignore_errors=True)
    record["all"] = {"cold_s": round(cold_all, 2), "warm_s": round(warm_all, 2), "warm_left_alone": warm_current,
                     "tolerance_changed_s": round(tol_all, 2), "tolerance_changed_left_alone": unchanged(err),
                     "tolerance_changed": f"{keys[-1]}: {changed_line}"}
    lines += ["", "| `repro paper=<key>`, warm (nothing changed) | wall [s] | folder left alone |", "|---|---|---|"]
    lines += [f"| {key} | {v['warm_s']:.2f} | {'yes' if v['left_alone'] else 'no'} |"
              for key, v in record["papers"].items()]
    lines += ["", "| `repro paper=all` | wall [s] | folders left alone |", "|---|---|---|",
              f"| cold (empty cache) | {cold_all:.1f} | - |",
              f"| warm (nothing changed) | {warm_all:.2f} | {warm_current} of {len(keys)} |",
              f"| one claim's tolerance changed ({keys[-1]}: `{changed_line}`) | {tol_all:.2f} | "
              f"{record['all']['tolerance_changed_left_alone']} of {len(keys)} |"]
    serial = run_sweep([])
    parallel = run_sweep(["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"])
    forked = run_sweep(["hydra/launcher=fork", "hydra.launcher.n_jobs=2"])
    record["sweep"] = {"overrides": list(SWEEP), "serial_s": round(serial, 2), "joblib_2_s": round(parallel, 2),
                       "speed_up": round(serial / parallel, 3), "fork_2_s": round(forked, 2),
                       "speed_up_fork": round(serial / forked, 3)}
    lines += ["", f"| sweep `{' '.join(SWEEP)}` (cache off) | wall [s] | speed-up |", "|---|---|---|",
              f"| serial (basic launcher) | {serial:.1f} | - |",
              f"| joblib, 2 workers | {parallel:.1f} | {serial / parallel:.2f} |",
              f"| fork (repro's launcher), 2 workers | {forked:.1f} | {serial / forked:.2f} |"]
    record["machine"]["load_1min_end"] = os.getloadavg()[0]
    text = "\n".join(lines) + "\n"
    (ROOT / "benchmarks" / "results.md").write_text(text)
    (ROOT / "benchmarks" / "results.json").write_text(json.dumps(record, indent=1, default=str) + "\n")
    print(text)


if __name__ == "__main__":
    main()
