"""Benchmark: the 4-job sweep of ``benchmarks/run.py`` alone, serial and on 2 joblib or fork workers (not a test).

    python benchmarks/sweep.py [repeats]

Each repeat runs the sweep serially (Hydra's basic launcher), then on 2 joblib workers and on 2 workers of
repro's fork launcher, with the cache off, as ``run.py``'s ``run_sweep`` does; it records each run's wall
time, the CPU time of its processes (the launcher's workers included: on a shared machine the wall time
follows the other load, the CPU time much less) and the 1-minute load average before and after. Writes
``benchmarks/sweep.md`` (the table) and ``benchmarks/sweep.json`` (the same numbers).
"""

from __future__ import annotations

import json
import os
import resource
import sys
from datetime import datetime, timezone
from statistics import median

from run import ROOT, SWEEP, run_sweep

LAUNCHERS = {"serial": [], "joblib_2": ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"],
             "fork_2": ["hydra/launcher=fork", "hydra.launcher.n_jobs=2"]}


def timed(launcher: list[str]) -> dict[str, float]:
    """One sweep: wall seconds, CPU seconds of its processes, the load before and after."""
    load = os.getloadavg()[0]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = run_sweep(launcher)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": round(wall, 2), "cpu_s": round(cpu, 2), "load_before": round(load, 2),
            "load_after": round(os.getloadavg()[0], 2)}


def main() -> None:
    """Run the repeats (module docstring); write benchmarks/sweep.md and benchmarks/sweep.json."""
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 2
    runs: list[dict] = []
    for rep in range(repeats):
        for name, launcher in LAUNCHERS.items():
            runs.append({"repeat": rep, "launcher": name, **timed(launcher)})
            print(json.dumps(runs[-1]), flush=True)
    best = {name: median(r["wall_s"] for r in runs if r["launcher"] == name) for name in LAUNCHERS}
    record = {"date": f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M UTC}", "cores": os.cpu_count(),
              "overrides": list(SWEEP), "runs": runs, "median_wall_s": best,
              "speed_up_of_medians": round(best["serial"] / best["joblib_2"], 3),
              "speed_up_of_medians_fork": round(best["serial"] / best["fork_2"], 3)}
    lines = ["# Sweep benchmark", "", f"{record['date']}, {record['cores']} cores; `{' '.join(SWEEP)}`, "
             "cache off (`python benchmarks/sweep.py`).", "",
             "| repeat | launcher | wall [s] | CPU [s] | load before | load after |", "|---|---|---|---|---|---|"]
    lines += [f"| {r['repeat']} | {r['launcher']} | {r['wall_s']:.1f} | {r['cpu_s']:.1f} | {r['load_before']:.2f} | "
              f"{r['load_after']:.2f} |" for r in runs]
    lines += ["", f"Median wall: serial {best['serial']:.1f} s, joblib 2 workers {best['joblib_2']:.1f} s "
              f"({record['speed_up_of_medians']:.2f}x), fork 2 workers {best['fork_2']:.1f} s "
              f"({record['speed_up_of_medians_fork']:.2f}x)."]
    (ROOT / "benchmarks" / "sweep.md").write_text("\n".join(lines) + "\n")
    (ROOT / "benchmarks" / "sweep.json").write_text(json.dumps(record, indent=1) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
