"""Cost of the UR5 model terms (penafernandez_dcsv): the Newton-Euler / composite-rigid-body routes
against the reference routes they replaced (issue 20, "model terms").

Run ``python benchmarks/model_terms.py`` (writes ``benchmarks/model_terms.md`` and ``.json``).

* Per call [us], the minimum over repeats of the mean of a batch (the machine is shared; the minimum is
  the least disturbed figure), at 20 random states: ``M`` (CRBA against the centre-of-mass Jacobian
  formula), ``C q' + g`` (RNEA against the Christoffel C from complex-step dM/dq plus g from the Jacobians),
  ``J_b' q'`` (forward recursion against a central difference of J_b with step 1e-6, as aux02 had it),
  ``accelerations`` (CRBA and RNEA on Python floats, link by link, and a Cholesky solve -- the array route's
  single kinematics pass before that -- against M^-1 (H u - C q' - forces) with the complex-step C) and
  aux02's ``inner_loop``.
* Closed loop: wall time of the aux02 runs of penafernandez_dcsv (2 s; CASE 2 with RK4 at 10 ms, CASE 1
  with Radau per sample, as in conf/paper/penafernandez_dcsv.yaml), with each set of routes, and the largest
  difference between the two trajectories.

``ReferenceRoutes`` below is the model with the reference routes put back in place of the fast ones;
everything else (controller, integrator, trajectory) is shared. OpenBLAS runs single-threaded unless
``OPENBLAS_NUM_THREADS`` is set (see benchmarks/mpc.py).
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
from omegaconf import OmegaConf  # noqa: E402

from repro.controllers.aux02 import Aux02, body_jacobian, inner_loop  # noqa: E402
from repro.integrators import RK4, AdaptiveRK  # noqa: E402
from repro.models.base import MechanicalModel  # noqa: E402
from repro.models.ur5_flexible import UR5Flexible  # noqa: E402
from repro.simulation import ClosedLoop  # noqa: E402
from repro.trajectories.line_se3 import LineSE3  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class ReferenceRoutes(UR5Flexible):
    """UR5Flexible with the routes used before the Newton-Euler pass: M from the centre-of-mass Jacobians,
    C q' from the Christoffel symbols of complex-step dM/dq, g from the Jacobians, J_b' q' by a central
    difference of J_b along q' (step 1e-6), the generic forward dynamics of MechanicalModel."""

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        M = np.zeros((7, 7))
        M[:6, :6] = self._link_mass_matrix(self._links(q)[None, :])[0]
        M[6, 6] = self.J_m
        return M

    def gravity(self, q: np.ndarray) -> np.ndarray:
        Jv = self._jacobians(self._links(q)[None, :])[2]
        return self.g * np.einsum("i,ij->j", self._m, Jv[0, :, :, 2])

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        return MechanicalModel.accelerations(self, q, qd, u)

    def link_bias_torques(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        qd = np.asarray(qd, float)
        rigid_qd = np.concatenate([qd[:6], [qd[0]]])
        return self.coriolis_matrix(q, rigid_qd)[:6, :6] @ qd[:6] + self.gravity(q)

    def body_jacobian_rate(self, q: np.ndarray, qd: np.ndarray, step: float = 1e-6) -> np.ndarray:
        links, rates = np.asarray(q, float)[:6], np.asarray(qd, float)[:6]
        speed = float(np.linalg.norm(rates))
        if speed == 0.0:
            return np.zeros(6)
        h = step / speed
        return (body_jacobian(self, links + h * rates) - body_jacobian(self, links - h * rates)) @ rates / (2 * h)


def per_call_us(fn: Callable[[], object], number: int = 200, repeat: int = 7) -> float:
    """Minimum over ``repeat`` batches of the mean time of one call [us]."""
    return 1e6 * min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def term_timings(n_states: int = 20) -> dict[str, dict[str, float]]:
    """Per-call times [us] of each term, old (reference) and new, averaged over random states."""
    rng = np.random.default_rng(0)
    new, old = UR5Flexible(), ReferenceRoutes()
    states = [(rng.uniform(-np.pi, np.pi, 7), rng.uniform(-2.0, 2.0, 7), rng.uniform(-5.0, 5.0, 6),
               rng.uniform(-1.0, 1.0, 6)) for _ in range(n_states)]
    terms: dict[str, Callable[[UR5Flexible, tuple], Callable[[], object]]] = {
        "M": lambda m, s: lambda: m.mass_matrix(s[0]),
        "C q' + g": lambda m, s: lambda: m.link_bias_torques(s[0], s[1]),
        "J_b' q'": lambda m, s: lambda: m.body_jacobian_rate(s[0], s[1]),
        "accelerations": lambda m, s: lambda: m.accelerations(s[0], s[1], s[2]),
        "inner_loop": lambda m, s: lambda: inner_loop(m, s[0], s[1], body_jacobian(m, s[0]), s[3], 0.05),
    }
    out = {}
    for name, make in terms.items():
        t_old = float(np.mean([per_call_us(make(old, s), number=50, repeat=3) for s in states]))
        t_new = float(np.mean([per_call_us(make(new, s), number=50, repeat=3) for s in states]))
        out[name] = {"old_us": t_old, "new_us": t_new, "speedup": t_old / t_new}
        print(f"{name}: {t_old:.1f} -> {t_new:.1f} us", flush=True)
    return out


def trajectory() -> LineSE3:
    """The path of conf/trajectory/line_se3.yaml (penafernandez_dcsv sec. V)."""
    cfg = OmegaConf.to_container(OmegaConf.load(ROOT / "conf" / "trajectory" / "line_se3.yaml"))
    assert isinstance(cfg, dict)
    return LineSE3(**{k: v for k, v in cfg.items() if k not in ("defaults", "_target_")})


def closed_loop(case: str, model_cls: type[UR5Flexible]) -> tuple[float, np.ndarray, int]:
    """(wall [s], states, model evaluations) of the aux02 run of ``case`` with the given routes."""
    K, C, integrator = {"CASE 1": (1.0e11, 1.0e4, AdaptiveRK(dt=0.01, method="Radau", rtol=1e-5, atol=1e-8)),
                        "CASE 2": (9.025, 6.650, RK4(dt=0.01))}[case]
    model = model_cls(K=K, C=C)
    ctrl = Aux02(model, trajectory())
    loop = ClosedLoop(model, ctrl)
    x0 = loop.initial_state(0.0, *ctrl.desired_state(0.0))
    start = time.perf_counter()
    sol = integrator.integrate(loop, x0, 0.0, 2.0)
    return time.perf_counter() - start, sol.x, int(sol.n_evaluations)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("model_terms.md"))
    args = parser.parse_args()
    load0 = os.getloadavg()[0]
    terms = term_timings()
    runs = {}
    for case in ("CASE 2", "CASE 1"):
        wall_old, x_old, n_old = closed_loop(case, ReferenceRoutes)
        wall_new, x_new, n_new = closed_loop(case, UR5Flexible)
        diff = float(np.max(np.abs(x_new - x_old)) / np.max(np.abs(x_old)))
        runs[case] = {"old_s": wall_old, "new_s": wall_new, "speedup": wall_old / wall_new,
                      "evaluations_old": n_old, "evaluations_new": n_new, "max_rel_state_difference": diff}
        print(f"{case}: {wall_old:.2f} -> {wall_new:.2f} s, max |dx|/max |x| = {diff:.2e}", flush=True)
    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    lines = ["# UR5 model terms: Newton-Euler and composite-rigid-body routes against the reference routes", "",
             f"`python benchmarks/model_terms.py` on {platform.machine()} / Python {platform.python_version()}, "
             f"{stamp}, OpenBLAS threads {os.environ['OPENBLAS_NUM_THREADS']}, 1-minute load average "
             f"{load0:.2f} at the start and {os.getloadavg()[0]:.2f} at the end (2 cores, shared: the "
             "ratios are more telling than the absolute numbers).", "",
             "Per call, mean over 20 random states of the least disturbed batch [us]:", "",
             "| term | reference route | new route | reference [us] | new [us] | speed-up |",
             "|---|---|---|---|---|---|"]
    routes = {"M": ("centre-of-mass Jacobians", "CRBA"),
              "C q' + g": ("Christoffel C (complex-step dM) + Jacobian g", "RNEA at q'' = 0"),
              "J_b' q'": ("central difference of J_b, step 1e-6", "RNEA forward recursion"),
              "accelerations": ("M^-1 (H u - C q' - forces), complex-step C", "CRBA + RNEA on floats, Cholesky"),
              "inner_loop": ("aux02 (1) with the reference terms", "aux02 (1) with the new terms")}
    for name, r in terms.items():
        lines.append(f"| {name} | {routes[name][0]} | {routes[name][1]} | {r['old_us']:.1f} | {r['new_us']:.1f} "
                     f"| {r['speedup']:.1f} |")
    lines += ["", "aux02 closed loop, 2 s simulated (penafernandez_dcsv's aux02_case1/aux02_case2 settings), wall [s]:",
              "", "| run | reference [s] | new [s] | speed-up | model evaluations (ref / new) "
              "| max abs state difference / max abs state |", "|---|---|---|---|---|---|"]
    for case, r in runs.items():
        lines.append(f"| aux02 {case} | {r['old_s']:.2f} | {r['new_s']:.2f} | {r['speedup']:.1f} "
                     f"| {r['evaluations_old']} / {r['evaluations_new']} | {r['max_rel_state_difference']:.1e} |")
    args.out.write_text("\n".join(lines) + "\n")
    args.out.with_suffix(".json").write_text(json.dumps(
        {"date": stamp, "machine": platform.machine(), "python": platform.python_version(),
         "openblas_threads": os.environ["OPENBLAS_NUM_THREADS"], "load_start": load0,
         "load_end": os.getloadavg()[0], "terms": terms, "closed_loop": runs}, indent=2) + "\n")
    print(f"wrote {args.out} and {args.out.with_suffix('.json')}")


if __name__ == "__main__":
    main()
