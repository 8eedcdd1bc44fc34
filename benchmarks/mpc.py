"""Per-step cost of the penafernandez_dcsv LPV-MPC (aux16: N = N_p = 2; aux16N: N = 3, N_p = 5).

Run ``python benchmarks/mpc.py`` (writes ``benchmarks/mpc.md``). States are the samples of the aux02
CASE 2 closed loop (RK4, 10 ms); at each one the MPC problem is loaded and solved with Clarabel. Reported,
median and max over the steps [ms]:

* ``cvxpy solve``: wall time of ``problem.solve`` (parameter mapping + solver + unpacking);
* ``solver``: Clarabel's own ``solver_stats.solve_time``; their difference is cvxpy's overhead;
* ``step``: the whole controller step (model terms, vertex discretisation, Polya coefficient maps,
  solve, inner loop);
* ``rebuild``: constructing and solving the problem from scratch each step (no Parameters reuse).

The goal is a step well inside the 10 ms sample. The machine is shared: numbers vary with its load
(the 1-minute load average is written with the table).

OpenBLAS's threads contend for these small matrix products (on a loaded 2-core machine the step was
3-5x slower with the default threads), so this script runs single-threaded unless
``OPENBLAS_NUM_THREADS`` is set: ``OPENBLAS_NUM_THREADS=2 python benchmarks/mpc.py --append`` adds rows
with other threads. The variable must be set before numpy is imported, hence before the imports below.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy loads OpenBLAS (module docstring)

import argparse  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from repro.controllers.aux02 import Aux02  # noqa: E402
from repro.controllers.lpv_mpc import LPVMPC, PolyaLPVMPC  # noqa: E402
from repro.integrators import RK4  # noqa: E402
from repro.models.ur5_flexible import UR5Flexible  # noqa: E402
from repro.simulation import ClosedLoop  # noqa: E402
from repro.trajectories.line_se3 import LineSE3  # noqa: E402


def sample_states(model: UR5Flexible, trajectory: LineSE3) -> tuple[np.ndarray, np.ndarray]:
    """(t, x) of the aux02 CASE 2 run."""
    ctrl = Aux02(model, trajectory)
    loop = ClosedLoop(model, ctrl)
    sol = RK4(dt=0.01).integrate(loop, loop.initial_state(0.0, *ctrl.desired_state(0.0)), 0.0, 2.0)
    return sol.t, sol.x


def bench(horizon: int, polya_degree: int, t: np.ndarray, x: np.ndarray, n_rebuild: int) -> dict[str, float]:
    """Timings [ms] of one setting."""
    model, tr = UR5Flexible(), LineSE3()
    ctrl = LPVMPC(model, tr, horizon=horizon, polya_degree=polya_degree)
    n = model.n
    ctrl.evaluate(float(t[0]), x[0, :n], x[0, n:], np.zeros(0))  # first solve compiles the DPP map
    walls, solver, steps = [], [], []
    for tk, xk in zip(t[1:], x[1:]):
        start = time.perf_counter()
        ctrl.evaluate(float(tk), xk[:n], xk[n:], np.zeros(0))
        steps.append(time.perf_counter() - start)
        stats = ctrl.log[round(float(tk), 9)]
        walls.append(stats["wall"])
        solver.append(stats["solve_time"])
    rebuild = []
    mpc = ctrl.problem
    for k in np.linspace(1, len(t) - 1, n_rebuild).astype(int):
        d = ctrl.step_data(float(t[k]), x[k, :n], x[k, n:])
        A = [[v[0] for v in step] for step in d["steps"]]
        B = [[v[1] for v in step] for step in d["steps"]]
        e = [[v[2] for v in step] for step in d["steps"]]
        start = time.perf_counter()
        fresh = PolyaLPVMPC(mpc.n_z, mpc.n_v, mpc.nv, horizon, polya_degree,
                            np.array([*ctrl.q_xi, *ctrl.q_zeta, *ctrl.q_sigma]), [ctrl.r] * 3,
                            ctrl.terminal * np.array([*ctrl.q_xi, *ctrl.q_zeta, *ctrl.q_sigma]),
                            ctrl.v_max, (6, 7), tuple(ctrl.dcsv_radii), ctrl.dcsv_weight)
        fresh.set_step_parameters(A, B, e, *d["current"], d["z0"])
        fresh.solve()
        rebuild.append(time.perf_counter() - start)
    prob = mpc.problem
    data = prob.get_problem_data("CLARABEL")[0]
    ms = lambda v: (1e3 * float(np.median(v)), 1e3 * float(np.max(v)))  # noqa: E731
    return {"rows": data["A"].shape[0], "cols": data["A"].shape[1], "nnz": data["A"].nnz,
            "eq": int(data["dims"].zero), "n_steps": len(walls),
            "cvxpy": ms(walls), "solver": ms(solver), "overhead": ms(np.array(walls) - np.array(solver)),
            "step": ms(steps), "rebuild": ms(rebuild), "n_rebuild": n_rebuild}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("mpc.md"))
    parser.add_argument("--rebuild", type=int, default=10, help="steps timed with a rebuilt problem")
    parser.add_argument("--append", action="store_true", help="add rows to an existing table")
    args = parser.parse_args()
    threads = os.environ["OPENBLAS_NUM_THREADS"]
    t, x = sample_states(UR5Flexible(), LineSE3())
    lines = ["# LPV-MPC per-step times (penafernandez_dcsv)", "",
             f"`python benchmarks/mpc.py` on {platform.machine()} / Python {platform.python_version()}, "
             f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, 1-minute load average "
             f"{os.getloadavg()[0]:.2f} at the start (2 cores). States: the {len(t)} samples of the "
             "aux02 CASE 2 run; times in ms, median / max. The machine is shared (2 cores, other jobs "
             "running): numbers are upper bounds of an idle machine's.", "",
             "| setting | OpenBLAS threads | LP rows (equalities) x cols, nonzeros | cvxpy solve "
             "| Clarabel solve_time | cvxpy overhead | whole step | rebuild + solve |", "|---|---|---|---|---|---|---|---|"]
    if args.append and args.out.exists():
        lines = args.out.read_text().splitlines()[:-2]  # the table so far, without the closing note
    for name, N, Np in (("aux16 (N = 2, N_p = 2)", 2, 2), ("aux16N (N = 3, N_p = 5)", 3, 5)):
        r = bench(N, Np, t, x, args.rebuild)
        cell = lambda k: f"{r[k][0]:.2f} / {r[k][1]:.2f}"  # noqa: E731
        lines.append(f"| {name} | {threads} | {r['rows']} ({r['eq']}) x {r['cols']}, {r['nnz']} | {cell('cvxpy')} | {cell('solver')} | "
                     f"{cell('overhead')} | {cell('step')} | {cell('rebuild')} ({r['n_rebuild']} steps) |")
        print(lines[-1], flush=True)
    lines += ["", "Goal: a step well inside the 10 ms sample. `whole step` includes the model terms "
              "(M, C, J_b, the vertex discretisation by expm) and the Polya coefficient maps in numpy. "
              "Single-threaded OpenBLAS unless OPENBLAS_NUM_THREADS is set (OpenBLAS's threads contend for "
              "the small matrix products): `OPENBLAS_NUM_THREADS=2 python benchmarks/mpc.py --append` adds "
              f"rows with two threads. Load average at the end: {os.getloadavg()[0]:.2f}."]
    args.out.write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
