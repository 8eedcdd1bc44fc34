"""Cost of raouf2013's slowest analyses and runs against the routes they replaced (issue 20, "raouf2013").

Run ``python benchmarks/raouf2013.py`` (writes ``benchmarks/raouf2013.md`` and ``.json``).

* Floquet, per weight [ms] (the ``floquet`` experiment computes ~90 weights per run): A_f(t) on the 801
  instants of the period one instant per call (the former loop's pattern; the single-state code it called
  is gone, so this is the stacked code with one row, a lower bound on the former cost) against all instants
  in one stacked call (``internal_matrices_along``), and the monodromy by the former route (the renormalised product of the
  DOP853 transition matrices of 40 segments, rtol 1e-9, the spline called at every right-hand side)
  against the fourth-order Magnus product on the spline's knots (``floquet_along``), with the largest
  exponents of both.
* Closed loop, 4 s simulated with the paper's LSODA settings (rtol 1e-6, atol 1e-9, samples every 10 ms):
  fig8 (EI = 10) and the rigid_arm control (EI = 1e4), with LSODA's own column-by-column differences
  against ``ClosedLoop.loop_jacobian`` (all columns in one stacked evaluation): wall, right-hand sides,
  Jacobians, and the largest state difference between the two.

The machine is shared (2 cores): the 1-minute load average is written with the tables; the ratios are
more telling than the absolute numbers. OpenBLAS runs single-threaded unless ``OPENBLAS_NUM_THREADS`` is
set (see benchmarks/mpc.py).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy loads OpenBLAS (module docstring)

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from repro.controllers.output_redefinition import OutputRedefinition  # noqa: E402
from repro.integrators.base import Jacobian  # noqa: E402
from repro.models.two_flexible_link import TwoFlexibleLink  # noqa: E402
from repro.papers.raouf2013.time_varying import (PeriodicInternalDynamics, desired_joint_motion,  # noqa: E402
                                                  floquet_along, floquet_along_segments,
                                                  internal_matrices_along)
from repro.simulation import ClosedLoop  # noqa: E402
from repro.trajectories.triangle import Triangle  # noqa: E402
from repro.trajectories.virtual_space import quasi_static_reference  # noqa: E402

WEIGHTS = ((2, 0.5), (2, 0.9), (2, 0.92), (1, 0.8))


def timed(fn: Callable[[], object]) -> tuple[float, object]:
    """(wall [s], value) of one call."""
    start = time.perf_counter()
    value = fn()
    return time.perf_counter() - start, value


def floquet_timings() -> dict[str, dict[str, float]]:
    model = TwoFlexibleLink()
    motion = desired_joint_motion(quasi_static_reference(model, Triangle(), 0.005, 1), 800)
    out = {}
    for link, alpha in WEIGHTS:
        t_a_old, A_old = timed(lambda: np.array([
            internal_matrices_along(model, link, alpha, q, qd, qdd)[0]
            for q, qd, qdd in zip(motion.q, motion.qd, motion.qdd)]))
        t_a_new, A_new = timed(lambda: internal_matrices_along(model, link, alpha, motion.q, motion.qd, motion.qdd))
        A = np.array(A_new)
        A[-1] = A[0]
        dyn = PeriodicInternalDynamics(t=motion.t, A=A, period=motion.period)
        t_m_old, e_old = timed(lambda: floquet_along_segments(dyn).exponents)
        t_m_new, e_new = timed(lambda: floquet_along(dyn).exponents)
        name = f"link {link}, alpha = {alpha}"
        out[name] = {"A_old_ms": 1e3 * t_a_old, "A_new_ms": 1e3 * t_a_new,
                     "A_max_rel_difference": float(np.max(np.abs(np.asarray(A_old) - np.asarray(A_new)))
                                                   / np.max(np.abs(A_new))),
                     "monodromy_old_ms": 1e3 * t_m_old, "monodromy_new_ms": 1e3 * t_m_new,
                     "largest_old": float(np.asarray(e_old)[0]), "largest_new": float(np.asarray(e_new)[0])}
        print(f"{name}: A {1e3 * t_a_old:.0f} -> {1e3 * t_a_new:.0f} ms, monodromy {1e3 * t_m_old:.0f} -> "
              f"{1e3 * t_m_new:.1f} ms", flush=True)
    return out


class OwnDifferences(ClosedLoop):
    """The loop with no Jacobian of its own: LSODA differentiates column by column (the former route)."""

    def loop_jacobian(self) -> Jacobian | None:
        return None


def closed_loop(EI: float, loop_cls: type[ClosedLoop]) -> dict[str, object]:
    """Wall, evaluations and samples of 4 s of the fig8 loop with the paper's LSODA settings."""
    model = TwoFlexibleLink(EI=EI)
    ctrl = OutputRedefinition(model, Triangle())
    loop = loop_cls(model, ctrl)
    x0 = loop.initial_state(0.0, *ctrl.desired_state(0.0))
    jac = loop.loop_jacobian()
    times = np.linspace(0.0, 4.0, 401)

    def f(t: float, x: np.ndarray) -> np.ndarray:
        return loop.dynamics(t, x, loop.control(t, x))

    wall, sol = timed(lambda: solve_ivp(f, (0.0, 4.0), x0, method="LSODA", rtol=1e-6, atol=1e-9, t_eval=times,
                                        **({} if jac is None else {"jac": jac})))
    return {"wall_s": wall, "nfev": int(sol.nfev), "njev": int(sol.njev), "x": sol.y}  # type: ignore[attr-defined]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("raouf2013.md"))
    args = parser.parse_args()
    load0 = os.getloadavg()[0]
    floq = floquet_timings()
    runs = {}
    for name, EI in (("fig8 (EI = 10)", 10.0), ("rigid_arm (EI = 1e4)", 1.0e4)):
        old, new = closed_loop(EI, OwnDifferences), closed_loop(EI, ClosedLoop)
        x_old, x_new = np.asarray(old.pop("x")), np.asarray(new.pop("x"))
        diff = float(np.max(np.abs(x_new - x_old)) / np.max(np.abs(x_old)))
        runs[name] = {"old": old, "new": new, "speedup": float(old["wall_s"]) / float(new["wall_s"]),  # type: ignore[arg-type]
                      "max_rel_state_difference": diff}
        print(f"{name}: {old['wall_s']:.2f} -> {new['wall_s']:.2f} s, max |dx|/max |x| = {diff:.2e}", flush=True)
    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    lines = ["# raouf2013: Floquet analysis and the stiff closed loop against the former routes", "",
             f"`python benchmarks/raouf2013.py` on {platform.machine()} / Python {platform.python_version()}, "
             f"{stamp}, OpenBLAS threads {os.environ['OPENBLAS_NUM_THREADS']}, 1-minute load average "
             f"{load0:.2f} at the start and {os.getloadavg()[0]:.2f} at the end (2 cores, shared).", "",
             "Floquet, one weight (the experiment computes ~90 per run), wall [ms]:", "",
             "| weight | A_f(t), per instant | A_f(t), stacked | max rel. difference of A_f "
             "| monodromy, DOP853 segments | monodromy, Magnus | largest exponent, old / new [1/s] |",
             "|---|---|---|---|---|---|---|"]
    for name, r in floq.items():
        lines.append(f"| {name} | {r['A_old_ms']:.0f} | {r['A_new_ms']:.0f} | {r['A_max_rel_difference']:.1e} "
                     f"| {r['monodromy_old_ms']:.0f} | {r['monodromy_new_ms']:.1f} "
                     f"| {r['largest_old']:.10g} / {r['largest_new']:.10g} |")
    lines += ["", "Closed loop, 4 s simulated, LSODA rtol 1e-6, atol 1e-9 (the paper's settings):", "",
              "| run | LSODA's differences [s] | loop_jacobian [s] | speed-up | right-hand sides (old / new) "
              "| Jacobians (old / new) | max abs state difference / max abs state |", "|---|---|---|---|---|---|---|"]
    for name, r in runs.items():
        o, n = r["old"], r["new"]
        lines.append(f"| {name} | {o['wall_s']:.2f} | {n['wall_s']:.2f} | {r['speedup']:.1f} | {o['nfev']} / "
                     f"{n['nfev']} | {o['njev']} / {n['njev']} | {r['max_rel_state_difference']:.1e} |")
    args.out.write_text("\n".join(lines) + "\n")
    args.out.with_suffix(".json").write_text(json.dumps(
        {"date": stamp, "machine": platform.machine(), "python": platform.python_version(),
         "openblas_threads": os.environ["OPENBLAS_NUM_THREADS"], "load_start": load0,
         "load_end": os.getloadavg()[0], "floquet": floq, "closed_loop": runs}, indent=2) + "\n")
    print(f"wrote {args.out} and {args.out.with_suffix('.json')}")


if __name__ == "__main__":
    main()
