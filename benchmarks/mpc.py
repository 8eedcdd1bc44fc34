"""Per-step cost of the penafernandez_dcsv LPV-MPC (aux16: N = N_p = 2; aux16N: N = 3, N_p = 5), per solver.

Run ``python benchmarks/mpc.py`` (writes ``benchmarks/mpc.md`` and ``benchmarks/mpc.json``). States are
the samples of the aux02 CASE 2 closed loop (RK4, 10 ms). At each one, one controller per solver
(``controller.solver`` = clarabel, highs, cvxpy) does its step, in turn, so that all see the same load.
Reported, median and max over the steps [ms]:

* ``solve``: :meth:`PolyaLPVMPC.solve` (LP data from the compiled map + the solver call + unpacking;
  for cvxpy: parameter values + ``problem.solve``);
* ``solver``: the solver call alone (Clarabel's ``solve``, HiGHS's ``run``; for the cvxpy path
  Clarabel's own ``solve_time``, which also counts the one-off setup of its solver object, ~0.4-0.9 ms);
* ``step``: the whole controller step (:meth:`LPVMPC.evaluate` without the cross-check: model terms,
  vertex discretisation, Polya coefficient maps, solve, law (1));
* ``clarabel, new solver each step``: the same LP with a new Clarabel solver object per step instead of
  updating its data in place (solve only).

A second table splits the step (the same states, each part timed alone): law (2)'s task state, the inner
loop (1) (model terms M, C, g, J_b and its rate), one zero-order-hold discretisation (expm; a step has 3,
or 3-5 with N = 3 when the horizon crosses a simplex node), the rest of ``step_data``, the Polya
coefficient maps (``set_step_parameters``), the LP data map (``lp_data``).

The machine is shared (2 cores, other jobs running): numbers vary with its load (the 1-minute load
average is written with the tables); maxima are mostly the scheduler's. OpenBLAS's threads contend for
these small matrix products, so this script runs single-threaded unless ``OPENBLAS_NUM_THREADS`` is set.
The variable must be set before numpy is imported, hence before the imports below.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy loads OpenBLAS (module docstring)

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any, Callable  # noqa: E402

import numpy as np  # noqa: E402

from repro.analysis.compiled_lp import ClarabelLP  # noqa: E402
from repro.analysis.lpv import discretize  # noqa: E402
from repro.controllers.aux02 import Aux02, auxiliary_law, inner_loop, task_state  # noqa: E402
from repro.controllers.lpv_mpc import LPVMPC, SOLVERS, PolyaLPVMPC, ur5_error_model  # noqa: E402
from repro.integrators import RK4  # noqa: E402
from repro.models.ur5_flexible import UR5Flexible  # noqa: E402
from repro.simulation import ClosedLoop  # noqa: E402
from repro.trajectories.line_se3 import LineSE3  # noqa: E402

SETTINGS = (("aux16", 2, 2), ("aux16N", 3, 5))


def sample_states(model: UR5Flexible, trajectory: LineSE3) -> tuple[np.ndarray, np.ndarray]:
    """(t, x) of the aux02 CASE 2 run."""
    ctrl = Aux02(model, trajectory)
    loop = ClosedLoop(model, ctrl)
    sol = RK4(dt=0.01).integrate(loop, loop.initial_state(0.0, *ctrl.desired_state(0.0)), 0.0, 2.0)
    return sol.t, sol.x


def stats(values: list[float]) -> dict[str, float]:
    """Median and max [ms] of times [s]."""
    return {"median": 1e3 * float(np.median(values)), "max": 1e3 * float(np.max(values))}


def timed(store: dict[str, list[float]], key: str, fn: Callable[..., Any], *args: Any) -> Any:
    start = time.perf_counter()
    out = fn(*args)
    store.setdefault(key, []).append(time.perf_counter() - start)
    return out


def bench(horizon: int, polya_degree: int, t: np.ndarray, x: np.ndarray) -> dict[str, Any]:
    """Timings of one setting, every solver, and the split of the step."""
    model, tr = UR5Flexible(), LineSE3()
    start = time.perf_counter()
    ctrls = {name: LPVMPC(model, tr, horizon=horizon, polya_degree=polya_degree, solver=name) for name in SOLVERS}
    build = (time.perf_counter() - start) / len(SOLVERS)
    n = model.n
    for ctrl in ctrls.values():  # first step: solver objects created (Clarabel's symbolic factorisation)
        ctrl.evaluate(float(t[0]), x[0, :n], x[0, n:], np.zeros(0))
    rebuilt = ClarabelLP(update=False)
    times: dict[str, dict[str, list[float]]] = {name: {} for name in (*SOLVERS, "clarabel_rebuild")}
    iters: dict[str, list[float]] = {name: [] for name in SOLVERS}
    split: dict[str, list[float]] = {}
    ref = ctrls["clarabel"]
    for tk, xk in zip(t[1:], x[1:]):
        tk, q, qd = float(tk), xk[:n], xk[n:]
        for name, ctrl in ctrls.items():
            timed(times[name], "step", ctrl.evaluate, tk, q, qd, np.zeros(0))
            s = ctrl.log[round(tk, 9)]
            times[name].setdefault("solve", []).append(s["wall"])
            times[name].setdefault("solver", []).append(s["solve_time"])
            iters[name].append(s["iterations"])
        sol = timed(times["clarabel_rebuild"], "solve", rebuilt.solve, ref.problem.lp_data())
        times["clarabel_rebuild"].setdefault("solver", []).append(sol.solve_time)
        # the split of the step, each part alone on the same state
        st = timed(split, "task_state", task_state, model, tr, ref._R_d, tk, q, qd)  # type: ignore[attr-defined]
        eta = auxiliary_law(st, ref.K_p, ref.K_d)
        timed(split, "inner_loop", inner_loop, model, q, qd, st.J_b, eta, ref.damping)
        cont = ur5_error_model(model.K, model.C, model.J_m, ref.K_p, ref.K_d, *ref._nodes[0], 1.0)  # type: ignore
        timed(split, "discretize", discretize, *cont, ref.sample_time)
        d = timed(split, "step_data", ref.step_data, tk, q, qd)
        A, B, e = ([[v[k] for v in step] for step in d["steps"]] for k in range(3))
        timed(split, "polya_maps", ref.problem.set_step_parameters, A, B, e, *d["current"], d["z0"])
        timed(split, "lp_data", ref.problem.lp_data)
    lp = ref.problem.lp_data()
    start = time.perf_counter()
    PolyaLPVMPC(8, 3, 2, horizon, polya_degree, np.ones(8), np.ones(3), np.ones(8), 1.0, (6, 7), (5.0, 5.0), 100.0)
    compile_s = time.perf_counter() - start
    return {"N": horizon, "N_p": polya_degree, "n_steps": len(t) - 1,
            "lp": {"rows": lp.shape[0], "equalities": lp.n_eq, "cols": lp.shape[1], "nnz": len(lp.values)},
            "build_controller_s": build, "build_lp_s": compile_s,
            "solvers": {name: {key: stats(v) for key, v in times[name].items()}
                        | ({"iterations": {"median": float(np.median(iters[name])),
                                           "max": float(np.max(iters[name]))}} if name in iters else {})
                        for name in times},
            "split": {key: stats(v) for key, v in split.items()}}


def cell(r: dict[str, float] | None) -> str:
    return "" if r is None else f"{r['median']:.2f} / {r['max']:.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("mpc.md"))
    args = parser.parse_args()
    threads = os.environ["OPENBLAS_NUM_THREADS"]
    load_start = os.getloadavg()[0]
    t, x = sample_states(UR5Flexible(), LineSE3())
    results = {name: bench(N, Np, t, x) for name, N, Np in SETTINGS}
    load_end = os.getloadavg()[0]
    meta = {"machine": platform.machine(), "processor": platform.processor(), "cpus": os.cpu_count(),
            "python": platform.python_version(), "openblas_threads": threads,
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "load_average_1min": {"start": load_start, "end": load_end}, "states": len(t)}
    args.out.with_suffix(".json").write_text(json.dumps({"meta": meta, "settings": results}, indent=1) + "\n")
    lines = ["# LPV-MPC per-step times (penafernandez_dcsv)", "",
             f"`python benchmarks/mpc.py` on {meta['machine']} / Python {meta['python']}, {meta['date']}, "
             f"OpenBLAS threads {threads}, 1-minute load average {load_start:.2f} at the start and "
             f"{load_end:.2f} at the end ({meta['cpus']} cores, shared with other jobs: maxima are mostly the "
             f"scheduler's). States: the {len(t)} samples of the aux02 CASE 2 run; the three controllers step "
             "in turn on each. Times in ms, median / max. Raw numbers: `mpc.json`.", "",
             "| setting | LP rows (equalities) x cols, nonzeros | solver | solve | of it the solver call | "
             "iterations | whole step |", "|---|---|---|---|---|---|---|"]
    labels = {"clarabel": "clarabel (default)", "highs": "highs (warm start)", "cvxpy": "cvxpy (old path)",
              "clarabel_rebuild": "clarabel, new solver each step"}
    for name, r in results.items():
        lp = r["lp"]
        size = f"{lp['rows']} ({lp['equalities']}) x {lp['cols']}, {lp['nnz']}"
        for solver, label in labels.items():
            s = r["solvers"][solver]
            it = s.get("iterations")
            its = "" if it is None else f"{it['median']:.0f} / {it['max']:.0f}"
            lines.append(f"| {name} (N = {r['N']}, N_p = {r['N_p']}) | {size} | {label} | {cell(s['solve'])} | "
                         f"{cell(s['solver'])} | {its} | {cell(s.get('step'))} |")
            print(lines[-1], flush=True)
    lines += ["", "Split of the step (each part alone, same states; ms, median / max):", "",
              "| setting | task state (2) | inner loop (1) | one discretisation (expm) | step_data (all of it) "
              "| Polya maps | LP data map |", "|---|---|---|---|---|---|---|"]
    for name, r in results.items():
        sp = r["split"]
        lines.append(f"| {name} | {cell(sp['task_state'])} | {cell(sp['inner_loop'])} | {cell(sp['discretize'])} | "
                     f"{cell(sp['step_data'])} | {cell(sp['polya_maps'])} | {cell(sp['lp_data'])} |")
        print(lines[-1], flush=True)
    lines += ["", "Building the LP once (cvxpy problem + DPP compilation of the parameter map): "
              + ", ".join(f"{name} {1e3 * r['build_lp_s']:.0f} ms" for name, r in results.items()) + "."]
    args.out.write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out} and {args.out.with_suffix('.json')}")


if __name__ == "__main__":
    main()
