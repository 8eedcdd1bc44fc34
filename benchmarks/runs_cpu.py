"""Benchmark: the CPU time of every run of one paper, computed in one process (not a test).

    PYTHONPATH=<checkout> python benchmarks/runs_cpu.py tenbult1993 [--only fig12 ...] [--label after]

Plans the paper as ``repro paper=<key>`` does (its experiments and their controls; no alternatives) and
computes each distinct run (by content address) once, without the cache, timing it with
``time.process_time`` (the CPU of this process: a wall clock on a machine shared with other jobs
measures the others too) and ``time.perf_counter``. Figures and reports are not drawn. Run it under the
checkout to measure (PYTHONPATH), e.g. once on main and once on a branch, with the same ``--only``.

Writes ``benchmarks/runs_<key>_<label>.json`` (per run: id, CPU and wall seconds, simulated seconds,
evaluations of the dynamics, status) and prints a table, slowest first.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra

import repro  # noqa: F401 - registers the experiment kinds and metrics, as the CLI does
from repro.config.schema import CONF_DIR, register
from repro.plan import make_plan
from repro.runner import run_one

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paper")
    parser.add_argument("--only", nargs="*", default=None, help="run ids to time (default: every run)")
    parser.add_argument("--label", default="now", help="suffix of the JSON file (e.g. before, after)")
    args = parser.parse_args()
    register()
    if GlobalHydra.instance().is_initialized():
        GlobalHydra.instance().clear()
    task = [f"paper={args.paper}"]
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        cfg = compose(config_name="config", overrides=[*task, "cache=false"])
        plan = make_plan(cfg, task)
    rows, seen = [], set()
    for run in plan.compute:
        key = run.cache_key().value
        if key in seen or (args.only is not None and run.id not in args.only):
            continue
        seen.add(key)
        cpu, wall = time.process_time(), time.perf_counter()
        res = run_one(run)
        rows.append({"run": run.id, "cpu_s": round(time.process_time() - cpu, 3),
                     "wall_s": round(time.perf_counter() - wall, 3), "sim_s": res.sim_s,
                     "evaluations": res.scalars.get("n_evaluations"), "status": res.status})
        print(f"{run.id}: {rows[-1]['cpu_s']:.2f} s CPU", file=sys.stderr, flush=True)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    out = {"paper": args.paper, "label": args.label,
           "date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "machine": {"platform": platform.platform(), "python": platform.python_version(),
                       "cores": os.cpu_count(), "load_at_end": load},
           "total_cpu_s": round(sum(r["cpu_s"] for r in rows), 2), "runs": rows}
    path = ROOT / "benchmarks" / f"runs_{args.paper}_{args.label}.json"
    path.write_text(json.dumps(out, indent=1) + "\n")
    print(f"| run | CPU [s] | wall [s] | simulated [s] | evaluations |\n|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: -r["cpu_s"]):
        print(f"| {r['run']} | {r['cpu_s']:.2f} | {r['wall_s']:.2f} | {r['sim_s']:g} | {r['evaluations']} |")
    print(f"\ntotal CPU {out['total_cpu_s']} s over {len(rows)} runs; wrote {path}")


if __name__ == "__main__":
    main()
