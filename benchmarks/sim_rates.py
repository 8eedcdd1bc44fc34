"""Benchmark: each simulation's CPU per simulated second, alone in one process (not a test).

    PYTHONPATH=<checkout> python benchmarks/sim_rates.py [--repeat N] [--paper KEY ...]

``benchmarks/run.py`` reports each experiment's wall time inside a cold ``repro paper=all``: two workers
and the collecting process on two cores, beside whatever else the machine runs, so its "wall per
simulated second" measures the sharing as well as the simulation. This one computes every experiment
of every paper (its own runs, not the controls or the alternative readings) one after another in this
process with the cache off, and keeps the least process CPU of ``--repeat`` computations: the cost of the
simulation itself, building its model and controller included. A run is 10x faster than real time when
its CPU per simulated second is at most 0.1, 100x at 0.01. Beside it, the integration's own CPU (the
integrator's ``integrate``, the loop's evaluations and the per-step control included; building the model,
controller and reference tables and logging the signals left out), which tells a run whose set-up is its
whole cost. Runs that simulate nothing (analyses) are listed without a rate; runs that stop early (a
divergence they are meant to show) are rated on the time they reached.

Writes ``benchmarks/sim_rates.md`` and ``benchmarks/sim_rates.json``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy loads OpenBLAS (as benchmarks/mpc.py)

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
from dataclasses import asdict, dataclass  # noqa: E402
from datetime import datetime, timezone  # noqa: E402
from pathlib import Path  # noqa: E402

HERE = Path(__file__).resolve().parent
PAPERS = ["fat2010", "penafernandez_dcsv", "raouf2013", "tenbult1993", "veldpaus1996"]


@dataclass(frozen=True)
class Rate:
    """One experiment's cost: the least process CPU [s] of its computations and the time it simulated [s]."""

    paper: str
    experiment: str
    status: str
    cpu_s: float
    sim_s: float
    integration_cpu_s: float  # [s] of cpu_s, in the integrator (0 for an analysis)

    @property
    def cpu_per_sim_s(self) -> float | None:
        """CPU per simulated second, None for an analysis (nothing simulated)."""
        return self.cpu_s / self.sim_s if self.sim_s > 0 else None

    @property
    def integration_per_sim_s(self) -> float | None:
        """The integration's CPU per simulated second, None for an analysis."""
        return self.integration_cpu_s / self.sim_s if self.sim_s > 0 else None


class _TimedIntegrator:
    """An integrator whose ``integrate`` adds its process CPU to ``clock[0]`` (everything else delegated)."""

    def __init__(self, inner: object, clock: list[float]) -> None:
        self._inner, self._clock = inner, clock

    def integrate(self, *args: object, **kwargs: object) -> object:
        start = time.process_time()
        try:
            return self._inner.integrate(*args, **kwargs)  # type: ignore[attr-defined]
        finally:
            self._clock[0] += time.process_time() - start

    def __getattr__(self, name: str) -> object:
        return getattr(self._inner, name)


def measure(keys: list[str], repeat: int) -> list[Rate]:
    """Every experiment of the papers ``keys``, computed ``repeat`` times (the least CPU kept)."""
    from hydra import compose, initialize_config_dir

    import repro  # noqa: F401 - registers the experiment kinds and metrics, as the CLI does
    from repro import experiments
    from repro.config.schema import CONF_DIR, register
    from repro.plan import make_plan
    from repro.runner import run_one

    register()
    clock = [0.0]
    prepare = experiments.prepare

    def timed_prepare(cfg: object) -> object:  # every closed-loop kind builds its parts here
        prep = prepare(cfg)  # type: ignore[arg-type]
        return dataclasses.replace(prep, integrator=_TimedIntegrator(prep.integrator, clock))

    experiments.prepare = timed_prepare  # type: ignore[assignment] - this process only, for the timing
    rows: list[Rate] = []
    for key in keys:
        task = [f"paper={key}"]
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
            plan = make_plan(compose(config_name="config", overrides=[*task, "cache=false"]), task)
        for run in (r for r in plan.compute if r.role == "experiment"):
            best, best_integration = float("inf"), 0.0
            for _ in range(max(repeat, 1)):
                clock[0] = 0.0
                start = time.process_time()
                res = run_one(run)
                spent = time.process_time() - start
                if spent < best:
                    best, best_integration = spent, clock[0]
            rows.append(Rate(key, run.id, res.status, best, res.sim_s, best_integration))
            print(f"{key}/{run.id}: {best:.2f} s CPU ({best_integration:.2f} s integrating) for {res.sim_s:g} s",
                  flush=True)
    return rows


def write(rows: list[Rate], repeat: int) -> None:
    """sim_rates.md and sim_rates.json."""
    rates = [r.cpu_per_sim_s for r in rows if r.cpu_per_sim_s is not None]
    fast10, fast100 = sum(v <= 0.1 for v in rates), sum(v <= 0.01 for v in rates)
    own = [r.integration_per_sim_s for r in rows if r.integration_per_sim_s is not None]
    own10, own100 = sum(v <= 0.1 for v in own), sum(v <= 0.01 for v in own)
    machine = {"date": f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M UTC}", "python": platform.python_version(),
               "processor": platform.processor() or platform.machine(), "cores": os.cpu_count(),
               "load_1min_at_end": os.getloadavg()[0]}
    runs = [{**asdict(r), "cpu_s": round(r.cpu_s, 3), "integration_cpu_s": round(r.integration_cpu_s, 3),
             "cpu_per_sim_s": r.cpu_per_sim_s, "integration_per_sim_s": r.integration_per_sim_s} for r in rows]
    (HERE / "sim_rates.json").write_text(json.dumps({"machine": machine, "repeat": repeat, "runs": runs},
                                                    indent=1) + "\n")
    lines = ["# Simulations: CPU per simulated second, each alone", "",
             f"{machine['date']}, {machine['processor']}, Python {machine['python']}, {machine['cores']} cores, "
             f"load {machine['load_1min_at_end']:.2f} at the end; the least process CPU of {repeat} "
             "computation(s) of each experiment, one after another in one process, cache off "
             "(`python benchmarks/sim_rates.py`). Wall times inside a cold `paper=all` are in `results.md`.", "",
             f"{len(rates)} experiments simulate: {fast10} at least 10x faster than real time (CPU per "
             f"simulated s <= 0.1), {fast100} at least 100x (<= 0.01); by the integration's own CPU (set-up and "
             f"logging left out) {own10} and {own100}.", "",
             "| paper | experiment | status | simulated [s] | CPU [s] | of it integrating [s] | CPU per simulated s "
             "| integrating per simulated s |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        rate = "-" if r.cpu_per_sim_s is None else f"{r.cpu_per_sim_s:.3f}"
        rate_own = "-" if r.integration_per_sim_s is None else f"{r.integration_per_sim_s:.3f}"
        lines.append(f"| {r.paper} | {r.experiment} | {r.status} | {r.sim_s:g} | {r.cpu_s:.2f} | "
                     f"{r.integration_cpu_s:.2f} | {rate} | {rate_own} |")
    (HERE / "sim_rates.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines[:6]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="computations of each experiment (least CPU kept)")
    parser.add_argument("--paper", nargs="*", default=PAPERS, help="the papers (default: all five)")
    args = parser.parse_args()
    write(measure(list(args.paper), args.repeat), args.repeat)


if __name__ == "__main__":
    main()
