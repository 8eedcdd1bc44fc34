"""CPU of veldpaus1996's plan with no table store (cache=false): the three periodic reference tables of
its plan (``repro.controllers.crctc.periodic_reference_table``) are solved in it, the critical path of a
cold ``repro paper=all``.

Run ``python benchmarks/veldpaus1996_plan.py --label NAME`` with the checkout to time on PYTHONPATH (e.g.
``PYTHONPATH=/work/main ... --label main``): ``make_plan`` for ``paper=veldpaus1996 cache=false`` in
``--repeats`` fresh processes (the tables are also kept per process, so a repeat in the same process
would not solve them), the least CPU and its wall time kept under the label in
``benchmarks/veldpaus1996_plan.json``; ``benchmarks/veldpaus1996_plan.md`` is rewritten from all labels
there. The machine is shared (2 cores): CPU time is the figure to compare, wall time depends on the load.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy loads OpenBLAS (as benchmarks/mpc.py)

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

HERE = Path(__file__).resolve().parent
TASK = ["paper=veldpaus1996"]


def one() -> dict[str, object]:
    """CPU and wall [s] of one make_plan in this process (imports not counted)."""
    from hydra import compose, initialize_config_dir

    import repro
    from repro.config.schema import CONF_DIR, register
    from repro.plan import make_plan

    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        cfg = compose(config_name="config", overrides=[*TASK, "cache=false"])
        cpu, wall = time.process_time(), time.perf_counter()
        plan = make_plan(cfg, TASK)
        cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    return {"cpu_s": cpu, "wall_s": wall, "runs": len(plan.runs), "repro": str(Path(repro.__file__).parent)}


def commit_of(package_dir: str) -> str:
    """The git commit of the checkout holding ``package_dir`` ("" outside git)."""
    done = subprocess.run(["git", "-C", package_dir, "rev-parse", "--short", "HEAD"], capture_output=True,
                          text=True, check=False)
    return done.stdout.strip()


def table(results: dict[str, dict[str, object]]) -> str:
    lines = ["# veldpaus1996: the plan with no table store (cache=false)", "",
             "`python benchmarks/veldpaus1996_plan.py --label NAME`, the checkout on PYTHONPATH; "
             "least CPU of the repeats, each in a fresh process (module docstring).", "",
             "| label | commit | CPU [s] | wall [s] | repeats (CPU [s]) | runs planned | load (1 min) | when (UTC) |",
             "|---|---|---|---|---|---|---|---|"]
    for label, r in results.items():
        cpus = ", ".join(f"{c:.2f}" for c in r["cpu_all_s"])
        lines.append(f"| {label} | {r['commit']} | {r['cpu_s']:.2f} | {r['wall_s']:.2f} | {cpus} | {r['runs']} "
                     f"| {r['load']:.2f} | {r['when']} |")
    labels = list(results)
    if len(labels) >= 2:
        first, last = results[labels[0]], results[labels[-1]]
        lines += ["", f"CPU {labels[0]} / {labels[-1]}: {first['cpu_s'] / last['cpu_s']:.2f}x."]
    lines += ["", f"{platform.machine()} / Python {platform.python_version()}, OpenBLAS threads "
              f"{os.environ['OPENBLAS_NUM_THREADS']}, 2 cores shared with other sessions.", ""]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--label", help="name of the checkout on PYTHONPATH (e.g. main, branch)")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--one", action="store_true", help="time one make_plan here, print JSON")
    args = parser.parse_args()
    if args.one:
        print(json.dumps(one()))
        return
    if not args.label:
        parser.error("--label is required")
    if args.repeats < 1:
        parser.error("--repeats must be >= 1")
    samples = []
    for _ in range(args.repeats):
        done = subprocess.run([sys.executable, __file__, "--one"], capture_output=True, text=True, check=True)
        samples.append(json.loads(done.stdout.strip().splitlines()[-1]))
        print(f"{args.label}: CPU {samples[-1]['cpu_s']:.2f} s, wall {samples[-1]['wall_s']:.2f} s", flush=True)
    best = min(samples, key=lambda s: s["cpu_s"])
    path = HERE / "veldpaus1996_plan.json"
    results = json.loads(path.read_text()) if path.exists() else {}
    results[args.label] = {"cpu_s": best["cpu_s"], "wall_s": best["wall_s"],
                           "cpu_all_s": [s["cpu_s"] for s in samples], "runs": best["runs"],
                           "commit": commit_of(str(best["repro"])), "load": os.getloadavg()[0],
                           "when": time.strftime("%Y-%m-%d %H:%M", time.gmtime())}
    path.write_text(json.dumps(results, indent=2) + "\n")
    (HERE / "veldpaus1996_plan.md").write_text(table(results))


if __name__ == "__main__":
    main()
