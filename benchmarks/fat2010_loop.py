"""Cost of the fat2010 closed loop (issue 20): the scalar routes of the FAT controller and the flexible-joint
arm against the general routes they stand in front of.

Run ``python benchmarks/fat2010_loop.py`` (writes ``benchmarks/fat2010_loop.md`` and ``.json``).

* Per call [us], the minimum over repeats of the mean of a batch (the machine is shared; the minimum is the
  least disturbed figure), at 20 random states: the controller's ``evaluate`` for each derivative source
  (scalar ``_evaluate_scalar`` against the general ``_solve``) and the arm's ``accelerations`` (the block
  solve by Cramer's rule against the mixin's ``M^-1 (H u - C q' - forces)`` with the Christoffel C).
* Closed loop: wall and CPU time of 10 s simulated of three fat2010 runs (``adaptive``: the differentiator;
  ``adaptive_estimated_rates``; ``adaptive_printed_kd_reduced``: the settings of conf/paper/fat2010.yaml,
  RK45 at rtol 1e-6 / atol 1e-9 without hold), once with each set of routes, the evaluations, the wall per
  simulated second and the largest state difference between the two.

``GeneralFAT`` and ``GeneralArm`` below put the general routes back; the desired joint motion
(``joint_reference``, in scalars since this change) and the trajectory are shared, so the "general" column
is faster than the code before the change (the paper runs of the report give those numbers).
OpenBLAS runs single-threaded unless ``OPENBLAS_NUM_THREADS`` is set.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy loads OpenBLAS (module docstring)

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
import timeit  # noqa: E402
from collections.abc import Callable  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from repro.controllers.base import ControlOutput  # noqa: E402
from repro.controllers.fat import FATAdaptive  # noqa: E402
from repro.integrators import AdaptiveRK  # noqa: E402
from repro.models.base import MechanicalModel  # noqa: E402
from repro.models.planar2_flexible_joint import Planar2FlexibleJoint  # noqa: E402
from repro.simulation import ClosedLoop  # noqa: E402
from repro.trajectories.circle import Circle  # noqa: E402

CIRCLE = Circle(radius=0.2, omega=2.0 * np.pi / 10.0, center=(0.8, 1.0), phase=0.228)  # circle_fat2010.yaml
Q0 = np.array([-0.184, 1.94, -0.184, 1.94])  # sec. 3, at rest
GAINS = {"K_d": (0.1, 0.1), "gamma_g": 2000.0, "period": 100.0}  # conf/controller/fat.yaml (the rest defaults)
RUNS = {"adaptive": {"derivative_source": "differentiator"},
        "adaptive_estimated_rates": {"derivative_source": "estimated", "gamma_g": 500.0},
        "adaptive_printed_kd_reduced": {"reference_model": "reduced", "gamma_g": 500.0}}


@dataclass(frozen=True)
class GeneralFAT(FATAdaptive):
    """The controller with ``evaluate`` by the general route ``_solve``."""

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        out = self._solve(t, q, qd, z)
        return ControlOutput(out["u"], out["z_dot"])


@dataclass(frozen=True)
class GeneralArm(Planar2FlexibleJoint):
    """The arm with the mixin's general forward dynamics."""

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        return MechanicalModel.accelerations(self, q, qd, u)


def per_call_us(fn: Callable[[], object], number: int = 100, repeat: int = 5) -> float:
    """Minimum over ``repeat`` batches of the mean time of one call [us]."""
    return 1e6 * min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def call_timings(n_states: int = 20) -> dict[str, dict[str, float]]:
    """Per-call times [us], general and scalar route, averaged over random states."""
    rng = np.random.default_rng(0)
    arm = Planar2FlexibleJoint()
    out = {}
    for name, extra in RUNS.items():
        ctrl = FATAdaptive(arm, CIRCLE, **{**GAINS, **extra})
        general = GeneralFAT(arm, CIRCLE, **{**GAINS, **extra})
        states = []
        for _ in range(n_states):
            t = float(rng.uniform(0.0, 10.0))
            q = Q0 + 0.05 * rng.standard_normal(4)
            states.append((t, q, rng.standard_normal(4), ctrl.initial_state(t, q, np.zeros(4))))
        t_old = float(np.mean([per_call_us(lambda s=s: general.evaluate(*s)) for s in states]))
        t_new = float(np.mean([per_call_us(lambda s=s: ctrl.evaluate(*s)) for s in states]))
        out[f"evaluate ({name})"] = {"general_us": t_old, "scalar_us": t_new, "speedup": t_old / t_new}
        print(f"evaluate ({name}): {t_old:.1f} -> {t_new:.1f} us", flush=True)
    states = [(rng.uniform(-3.0, 3.0, 4), rng.uniform(-3.0, 3.0, 4), rng.uniform(-20.0, 20.0, 2))
              for _ in range(n_states)]
    t_old = float(np.mean([per_call_us(lambda s=s: GeneralArm().accelerations(*s)) for s in states]))
    t_new = float(np.mean([per_call_us(lambda s=s: arm.accelerations(*s)) for s in states]))
    out["accelerations"] = {"general_us": t_old, "scalar_us": t_new, "speedup": t_old / t_new}
    print(f"accelerations: {t_old:.1f} -> {t_new:.1f} us", flush=True)
    return out


def closed_loop(extra: dict, general: bool) -> tuple[float, float, np.ndarray, int]:
    """(wall [s], CPU [s], states, evaluations) of 10 s simulated with the general or the scalar routes."""
    arm = GeneralArm() if general else Planar2FlexibleJoint()
    ctrl = (GeneralFAT if general else FATAdaptive)(arm, CIRCLE, **{**GAINS, **extra})
    loop = ClosedLoop(arm, ctrl)
    x0 = loop.initial_state(0.0, Q0, np.zeros(4))
    integrator = AdaptiveRK(dt=0.01, method="RK45", rtol=1e-6, atol=1e-9, hold=False, bound=1e6)
    start, cpu = time.perf_counter(), time.process_time()
    sol = integrator.integrate(loop, x0, 0.0, 10.0)
    return time.perf_counter() - start, time.process_time() - cpu, sol.x, int(sol.n_evaluations)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("fat2010_loop.md"))
    args = parser.parse_args()
    load0 = os.getloadavg()[0]
    calls = call_timings()
    runs = {}
    for name, extra in RUNS.items():
        wall_old, cpu_old, x_old, n_old = closed_loop(extra, general=True)
        wall_new, cpu_new, x_new, n_new = closed_loop(extra, general=False)
        m = min(len(x_old), len(x_new))
        diff = float(np.max(np.abs(x_new[:m] - x_old[:m])) / np.max(np.abs(x_old)))
        runs[name] = {"general_s": wall_old, "scalar_s": wall_new, "general_cpu_s": cpu_old, "scalar_cpu_s": cpu_new,
                      "speedup_cpu": cpu_old / cpu_new, "evaluations_general": n_old, "evaluations_scalar": n_new,
                      "scalar_wall_per_sim_s": wall_new / 10.0, "max_rel_state_difference": diff}
        print(f"{name}: {wall_old:.2f} -> {wall_new:.2f} s wall, {cpu_old:.2f} -> {cpu_new:.2f} s CPU, "
              f"max |dx|/max |x| = {diff:.2e}", flush=True)
    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    lines = ["# fat2010 closed loop: scalar routes against the general routes", "",
             f"`python benchmarks/fat2010_loop.py` on {platform.machine()} / Python {platform.python_version()}, "
             f"{stamp}, OpenBLAS threads {os.environ['OPENBLAS_NUM_THREADS']}, 1-minute load average "
             f"{load0:.2f} at the start and {os.getloadavg()[0]:.2f} at the end (2 cores, shared: the "
             "ratios are more telling than the absolute numbers).", "",
             "Per call, mean over 20 random states of the least disturbed batch [us]:", "",
             "| call | general [us] | scalar [us] | speed-up |", "|---|---|---|---|"]
    for name, r in calls.items():
        lines.append(f"| {name} | {r['general_us']:.1f} | {r['scalar_us']:.1f} | {r['speedup']:.1f} |")
    lines += ["", "Closed loop, 10 s simulated (RK45, rtol 1e-6, atol 1e-9, no hold):", "",
              "| run | general wall [s] | scalar wall [s] | general CPU [s] | scalar CPU [s] | CPU speed-up "
              "| scalar wall / simulated s | evaluations (general / scalar) "
              "| max abs state difference / max abs state |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name, r in runs.items():
        lines.append(f"| {name} | {r['general_s']:.2f} | {r['scalar_s']:.2f} | {r['general_cpu_s']:.2f} "
                     f"| {r['scalar_cpu_s']:.2f} | {r['speedup_cpu']:.1f} | {r['scalar_wall_per_sim_s']:.3f} "
                     f"| {r['evaluations_general']} / {r['evaluations_scalar']} "
                     f"| {r['max_rel_state_difference']:.1e} |")
    args.out.write_text("\n".join(lines) + "\n")
    args.out.with_suffix(".json").write_text(json.dumps(
        {"date": stamp, "machine": platform.machine(), "python": platform.python_version(),
         "openblas_threads": os.environ["OPENBLAS_NUM_THREADS"], "load_start": load0,
         "load_end": os.getloadavg()[0], "calls": calls, "closed_loop": runs}, indent=2) + "\n")
    print(f"wrote {args.out} and {args.out.with_suffix('.json')}")


if __name__ == "__main__":
    main()
