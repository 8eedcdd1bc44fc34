"""Benchmark: the CPU time of every run of one paper, computed in one process (not a test).

    PYTHONPATH=<checkout> python benchmarks/runs_cpu.py tenbult1993 [--only fig12 ...] [--label after]
        [--repeat 3]

Plans the paper as ``repro paper=<key>`` does (its experiments and their controls; no alternatives) and
computes each distinct run (by content address) once, without the cache, timing it with
``time.process_time`` (the CPU of this process: a wall clock on a machine shared with other jobs
measures the others too) and ``time.perf_counter``. Figures and reports are not drawn. Run it under the
checkout to measure (PYTHONPATH), e.g. once on main and once on a branch, with the same ``--only``.

With ``--repeat N`` each run is computed N times and the least CPU is kept (every time is written too):
on a machine shared with other jobs the least is the closest to the run's own cost. ``--append`` adds the
times to those already in the label's file, so that two checkouts can be measured in turns (before, after,
before, after) under the same changing load.

Writes ``benchmarks/runs_<key>_<label>.json`` (per run: id, CPU and wall seconds, simulated seconds,
evaluations of the dynamics, status) and prints a table, slowest first.

    python benchmarks/runs_cpu.py tenbult1993 --compare before after

writes ``benchmarks/runs_<key>_<before>_<after>.md``: the two files' runs side by side with the ratio.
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
    parser.add_argument("--repeat", type=int, default=1,
                        help="compute each run this many times and keep the least CPU (a shared machine)")
    parser.add_argument("--append", action="store_true",
                        help="add the times to those of the label's existing file (interleaved checkouts)")
    parser.add_argument("--compare", nargs=2, metavar=("BEFORE", "AFTER"), help="labels of two JSON files")
    args = parser.parse_args()
    if args.compare:
        compare(args.paper, *args.compare)
        return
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
        times = []
        for _ in range(max(args.repeat, 1)):
            cpu, wall = time.process_time(), time.perf_counter()
            res = run_one(run)
            times.append((time.process_time() - cpu, time.perf_counter() - wall))
        cpu_s, wall_s = min(times)
        rows.append({"run": run.id, "cpu_s": round(cpu_s, 3), "wall_s": round(wall_s, 3),
                     "cpu_all_s": [round(c, 3) for c, _ in times], "sim_s": res.sim_s,
                     "evaluations": res.scalars.get("n_evaluations"), "status": res.status})
        print(f"{run.id}: {rows[-1]['cpu_s']:.2f} s CPU", file=sys.stderr, flush=True)
    path = ROOT / "benchmarks" / f"runs_{args.paper}_{args.label}.json"
    if args.append and path.exists():
        rows = appended(json.loads(path.read_text())["runs"], rows)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    out = {"paper": args.paper, "label": args.label,
           "date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "machine": {"platform": platform.platform(), "python": platform.python_version(),
                       "cores": os.cpu_count(), "load_at_end": load},
           "total_cpu_s": round(sum(r["cpu_s"] for r in rows), 2), "runs": rows}
    path.write_text(json.dumps(out, indent=1) + "\n")
    print("| run | CPU [s] | wall [s] | simulated [s] | evaluations |\n|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: -r["cpu_s"]):
        print(f"| {r['run']} | {r['cpu_s']:.2f} | {r['wall_s']:.2f} | {r['sim_s']:g} | {r['evaluations']} |")
    print(f"\ntotal CPU {out['total_cpu_s']} s over {len(rows)} runs; wrote {path}")


def appended(old: list[dict], new: list[dict]) -> list[dict]:
    """The runs of an earlier file with the new times added (the least CPU and wall kept), and the new runs."""
    fresh = {r["run"]: r for r in new}
    rows = []
    for r in old:
        n = fresh.pop(r["run"], None)
        if n is not None:
            r = {**n, "cpu_s": min(r["cpu_s"], n["cpu_s"]), "wall_s": min(r["wall_s"], n["wall_s"]),
                 "cpu_all_s": r.get("cpu_all_s", [r["cpu_s"]]) + n["cpu_all_s"]}
        rows.append(r)
    return rows + list(fresh.values())


def compare(paper: str, before: str, after: str) -> None:
    """The runs of two benchmark files side by side (CPU seconds and their ratio), slowest first."""
    a, b = (json.loads((ROOT / "benchmarks" / f"runs_{paper}_{x}.json").read_text()) for x in (before, after))
    new = {r["run"]: r for r in b["runs"]}
    lines = [f"# {paper}: CPU per run, {before} ({a['date']}) against {after} ({b['date']})", "",
             "`python benchmarks/runs_cpu.py` (process CPU of each run, the least of its computations, listed as "
             "`cpu_all_s` in the JSON files; cache off; figures and "
             f"reports not drawn). Load average at the end: {a['machine']['load_at_end']:.1f} ({before}), "
             f"{b['machine']['load_at_end']:.1f} ({after}) on {b['machine']['cores']} cores.", "",
             f"| run | evaluations | {before} CPU [s] | {after} CPU [s] | speed-up |", "|---|---|---|---|---|"]
    for r in sorted(a["runs"], key=lambda r: -r["cpu_s"]):
        n = new.get(r["run"])
        if n is None:
            continue
        ratio = r["cpu_s"] / n["cpu_s"] if n["cpu_s"] > 0 else float("nan")
        lines.append(f"| {r['run']} | {r['evaluations']} | {r['cpu_s']:.2f} | {n['cpu_s']:.2f} | {ratio:.1f}x |")
    ta = sum(r["cpu_s"] for r in a["runs"] if r["run"] in new)
    tb = sum(new[r["run"]]["cpu_s"] for r in a["runs"] if r["run"] in new)
    lines += ["", f"total: {ta:.1f} s -> {tb:.1f} s CPU ({ta / tb:.1f}x) over {len(new)} runs"]
    path = ROOT / "benchmarks" / f"runs_{paper}_{before}_{after}.md"
    path.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
