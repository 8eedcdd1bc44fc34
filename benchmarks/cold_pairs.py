"""Benchmark: cold ``repro paper=all`` of two checkouts, in turns (not a test).

    python benchmarks/cold_pairs.py BEFORE_CHECKOUT AFTER_CHECKOUT [--pairs N] [--label NAME]

Each pair runs ``python -m repro.cli paper=all`` from an empty cache into a temporary folder, first with
the BEFORE checkout on PYTHONPATH (e.g. a ``git worktree`` of an earlier commit), then with AFTER, and
records each run's wall time, the CPU of its processes (workers included) and the 1-minute load before
and after. Taken in turns, the two see the same changing load of a shared machine; the medians are
compared. Writes ``benchmarks/cold_pairs_<label>.md`` and ``.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path
from statistics import median

HERE = Path(__file__).resolve().parent


def cold(checkout: Path) -> dict[str, float]:
    """One cold paper=all of ``checkout``: wall and CPU seconds, load before and after."""
    out = Path(tempfile.mkdtemp(prefix="repro-bench-cold-"))
    env = {**os.environ, "PYTHONPATH": str(checkout), "OPENBLAS_NUM_THREADS": "1"}
    load = os.getloadavg()[0]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "repro.cli", "paper=all", f"cache_dir={out / 'cache'}",
                           f"results_dir={out / 'results'}"], cwd=checkout, env=env, capture_output=True,
                          text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    shutil.rmtree(out, ignore_errors=True)
    if proc.returncode not in (0, 1):  # 1: some claim differs from the paper (the papers' own verdicts)
        raise SystemExit(f"{checkout}: paper=all exited {proc.returncode}:\n{proc.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": round(wall, 2), "cpu_s": round(cpu, 2), "load_before": round(load, 2),
            "load_after": round(os.getloadavg()[0], 2)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--pairs", type=int, default=2)
    parser.add_argument("--label", default="now")
    args = parser.parse_args()
    names = {"before": args.before.resolve(), "after": args.after.resolve()}
    rows = []
    for pair in range(args.pairs):
        for name, checkout in names.items():
            rows.append({"pair": pair, "checkout": name, **cold(checkout)})
            print(rows[-1], flush=True)
    med = {name: {k: median(float(r[k]) for r in rows if r["checkout"] == name) for k in ("wall_s", "cpu_s")}
           for name in names}
    commits = {name: subprocess.run(["git", "-C", str(path), "rev-parse", "--short", "HEAD"], capture_output=True,
                                    text=True).stdout.strip() for name, path in names.items()}
    record = {"date": f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M UTC}", "cores": os.cpu_count(),
              "commits": commits, "runs": rows, "median": med}
    (HERE / f"cold_pairs_{args.label}.json").write_text(json.dumps(record, indent=1) + "\n")
    lines = ["# Cold `repro paper=all`, two checkouts in turns", "",
             f"{record['date']}, {record['cores']} cores; before = {commits['before']}, after = {commits['after']} "
             "(`python benchmarks/cold_pairs.py`).", "",
             "| pair | checkout | wall [s] | CPU [s] | load before | load after |", "|---|---|---|---|---|---|"]
    lines += [f"| {r['pair']} | {r['checkout']} | {r['wall_s']} | {r['cpu_s']} | {r['load_before']} | {r['load_after']} |"
              for r in rows]
    b, a = med["before"], med["after"]
    lines += ["", f"Median wall: before {b['wall_s']:.1f} s, after {a['wall_s']:.1f} s ({b['wall_s'] / a['wall_s']:.2f}x); "
              f"median CPU: before {b['cpu_s']:.1f} s, after {a['cpu_s']:.1f} s."]
    (HERE / f"cold_pairs_{args.label}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
