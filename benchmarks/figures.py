"""Benchmark: the CPU of drawing every figure of every paper, one after another in one process (not a test).

    PYTHONPATH=<checkout> python benchmarks/figures.py [--label NAME] [--repeat N] [--paper KEY ...]

Each paper is planned as ``repro paper=<key> cache=false`` does, and each of its figures is drawn by its
figure kind (``repro.figure_jobs.draw_one``, what the report calls) from the committed Results of
``results/<key>/data`` into a temporary folder; the least process CPU of ``--repeat`` drawings is kept
per figure (the machine is shared: CPU, not wall time, is the figure to compare). Writes
``benchmarks/figures_<label>.json`` (per figure: paper, id, CPU [s]) and prints a table per paper; with
``--compare BEFORE AFTER`` writes ``benchmarks/figures_<before>_<after>.md``, the two side by side.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy loads OpenBLAS (as benchmarks/mpc.py)

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from datetime import datetime, timezone  # noqa: E402
from pathlib import Path  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def draw_all(keys: list[str], repeat: int) -> list[dict[str, object]]:
    """Per figure of the papers ``keys``: the least CPU [s] of ``repeat`` drawings, and whether it drew."""
    from hydra import compose, initialize_config_dir

    import repro  # noqa: F401 - registers the figure kinds, as the CLI does
    from repro.committed import load_committed
    from repro.config.schema import CONF_DIR, register
    from repro.figure_jobs import FigureJob, draw_one
    from repro.plan import make_plan

    register()
    rows: list[dict[str, object]] = []
    with tempfile.TemporaryDirectory(prefix="repro-bench-figures-") as out:
        for key in keys:
            task = [f"paper={key}"]
            with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
                plan = make_plan(compose(config_name="config", overrides=[*task, "cache=false"]), task)
            folder = ROOT / "results" / key
            for fid, spec in plan.figures.items():
                names = spec["experiments"] + [r for p in spec.get("panels") or [] for r in p.get("runs") or []]
                runs = {n: load_committed(folder, n) for n in dict.fromkeys(names)}
                if any(r is None or r.data.empty for r in runs.values()):
                    rows.append({"paper": key, "figure": fid, "cpu_s": None, "drawn": False})
                    continue
                job = FigureJob(fid, dict(spec), runs, Path(out) / f"{key}_{fid}.png")
                best, drawn = float("inf"), False
                for _ in range(repeat):
                    start = time.process_time()
                    drawn, _notes = draw_one(job)
                    best = min(best, time.process_time() - start)
                rows.append({"paper": key, "figure": fid, "cpu_s": round(best, 4), "drawn": drawn})
    return rows


def compare(before: str, after: str) -> None:
    """benchmarks/figures_<before>_<after>.md: the two labels' CPU per paper and in all."""
    a, b = (json.loads((HERE / f"figures_{label}.json").read_text()) for label in (before, after))
    per: dict[str, list[float]] = {}
    for label, record in ((0, a), (1, b)):
        for row in record["figures"]:
            if row["cpu_s"] is not None:
                per.setdefault(str(row["paper"]), [0.0, 0.0])[label] += float(row["cpu_s"])
    lines = [f"# Figures: {before} against {after}", "",
             f"{a['machine']['date']} ({before}), {b['machine']['date']} ({after}); least CPU of "
             f"{a['repeat']} / {b['repeat']} drawings per figure, from the committed data "
             "(`python benchmarks/figures.py`).", "",
             f"| paper | figures | {before} CPU [s] | {after} CPU [s] | ratio |", "|---|---|---|---|---|"]
    for paper, (x, y) in sorted(per.items()):
        n = sum(1 for row in b["figures"] if row["paper"] == paper and row["cpu_s"] is not None)
        lines.append(f"| {paper} | {n} | {x:.2f} | {y:.2f} | {x / y:.2f} |")
    tx, ty = sum(v[0] for v in per.values()), sum(v[1] for v in per.values())
    lines.append(f"| all | {sum(1 for row in b['figures'] if row['cpu_s'] is not None)} | {tx:.2f} | {ty:.2f} | "
                 f"{tx / ty:.2f} |")
    path = HERE / f"figures_{before}_{after}.md"
    path.write_text("\n".join(lines) + "\n")
    print(path.read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--label", default="now", help="suffix of the JSON file (e.g. before, after)")
    parser.add_argument("--repeat", type=int, default=2, help="drawings per figure; the least CPU is kept")
    parser.add_argument("--paper", nargs="*", default=None, help="paper keys (default: every paper)")
    parser.add_argument("--compare", nargs=2, metavar=("BEFORE", "AFTER"), help="labels of two JSON files")
    args = parser.parse_args()
    if args.compare:
        compare(*args.compare)
        return
    keys = args.paper or sorted(p.stem for p in (ROOT / "conf" / "paper").glob("*.yaml") if p.stem != "all")
    rows = draw_all(keys, max(1, args.repeat))
    record = {"machine": {"date": f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M UTC}",
                          "python": platform.python_version(), "cores": os.cpu_count(),
                          "load_1min": os.getloadavg()[0]},
              "repeat": max(1, args.repeat), "figures": rows}
    (HERE / f"figures_{args.label}.json").write_text(json.dumps(record, indent=1) + "\n")
    for key in keys:
        mine = [r for r in rows if r["paper"] == key and r["cpu_s"] is not None]
        total = sum(float(r["cpu_s"]) for r in mine)
        print(f"{key:20s} {len(mine):3d} figures  {total:6.2f} s CPU  (max {max(float(r['cpu_s']) for r in mine):.2f} s)")


if __name__ == "__main__":
    main()
