"""penafernandez_dcsv: the paper's own experiment kinds (CASE 1's stiff spring is integrated by the
shared AdaptiveRK with an implicit method under a hold, repro.integrators).

* ``simulate_dcsv`` -- the ``simulate`` kind plus the paper's signals: the end-effector path in the
  world frame of the scene, the kinematic-constraint violation ||A^T(q) q'||_inf of fig. 6 and, for the
  MPC, its per-step solve statistics.
* ``polya_example`` -- Theorem 1 and step P3 on polynomials with known answers.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import pandas as pd
from omegaconf import DictConfig

from repro.analysis.polya import polya_coefficients, polya_degree, powers_reznick_bound
from repro.controllers.lpv_mpc import LPVMPC
from repro.experiments import declare_closed_loop, run_closed_loop
from repro.integrators.base import ProgressFn, Solution
from repro.models.ur5_flexible import UR5Flexible
from repro.registry import Declared, experiment_kind
from repro.results import Result
from repro.simulation import ClosedLoop
from repro.trajectories.line_se3 import LineSE3


def _world_frames(model: UR5Flexible, trajectory: LineSE3, q: np.ndarray) -> np.ndarray:
    """Base origin and the six DH frame origins in the world frame of the scene, (7, 3) [m]."""
    origins = np.vstack([np.zeros(3), [T[:3, 3] for T in model.forward_kinematics(q)]])
    return trajectory.to_world(origins)


def _declare_dcsv(cfg: DictConfig) -> Declared:
    return declare_closed_loop(cfg, extra=_dcsv_signals)


@experiment_kind("simulate_dcsv", declare=_declare_dcsv)
def simulate_dcsv(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """The ``simulate`` kind plus the paper's signals (module docstring).

    Extra columns: ``X, Y, Z`` (end effector, world frame), ``X_d, Y_d, Z_d`` (target), ``e_pos``
    (distance between them) [m], ``violation`` = ||A^T(q) q'||_inf [rad/s] (fig. 6), and the frame
    origins ``o{i}_{X,Y,Z}`` (i = 0..6) for the stick figures. Scalars: tracking error (max, RMS, at the
    end), maximum violation, and the MPC's per-step times (median and max of the cvxpy call, of the
    solver alone and of the whole controller step, the first solve apart: it compiles the DPP problem)
    when the controller is the MPC.
    """
    return run_closed_loop(cfg, name, progress, extra=_dcsv_signals)


def _dcsv_signals(loop: ClosedLoop, trajectory: LineSE3, sol: Solution) -> tuple[pd.DataFrame, dict[str, Any]]:
    """The columns and scalars of :func:`simulate_dcsv` from a finished run."""
    model, controller = loop.model, loop.controller
    n = model.n
    extra: dict[str, list[float]] = {}
    for t, x in zip(sol.t, sol.x):
        q, qd = x[:n], x[n:2 * n]
        frames = _world_frames(model, trajectory, q)
        target = trajectory.to_world(trajectory(t)[0])
        row = {"X": frames[6, 0], "Y": frames[6, 1], "Z": frames[6, 2], "X_d": target[0], "Y_d": target[1],
               "Z_d": target[2], "e_pos": float(np.linalg.norm(frames[6] - target)),
               "violation": model.constraint_violation(q, qd)}
        for i in range(7):
            for k, axis in enumerate("XYZ"):
                row[f"o{i}_{axis}"] = frames[i, k]
        for key, v in row.items():
            extra.setdefault(key, []).append(float(v))
    columns = pd.DataFrame(extra)
    e = columns["e_pos"].to_numpy()
    scalars: dict[str, Any] = {"error_max": float(e.max()), "error_rms": float(np.sqrt(np.mean(e**2))),
                               "error_end": float(e[-1]), "violation_max": float(columns["violation"].max())}
    if isinstance(controller, LPVMPC) and controller.log:
        stats = list(controller.log.values())
        scalars["mpc_first_wall"] = float(stats[0]["wall"])  # includes building the solver object (once)
        stats = stats[1:] or stats
        for key in ("wall", "solve_time", "step_wall"):
            vals = np.array([s[key] for s in stats], dtype=float)
            scalars[f"mpc_{key}_median"] = float(np.median(vals))
            scalars[f"mpc_{key}_max"] = float(np.max(vals))
        scalars["mpc_v_saturated_fraction"] = float(np.mean([s["v_norm"] >= 0.999 * controller.v_max
                                                             for s in stats]))
        scalars["rho_bounds"] = list(controller.rho_bounds)
        if all("highs_rel_diff" in st for st in stats):
            scalars["mpc_highs_rel_diff_max"] = float(max(st["highs_rel_diff"] for st in stats))
    return columns, scalars


_POLYA_SCALARS = frozenset({"polya_degree_a", "reznick_bound_a", "bound_minus_degree_a", "certificate_b",
                            "max_degree"})


@experiment_kind("polya_example", declare=lambda cfg: Declared(
    frozenset({"t", "N", "min_coefficient_a", "min_coefficient_b"}), _POLYA_SCALARS))
def polya_example(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """Theorem 1 and step P3 on polynomials with known answers (no simulation).

    ``p_a = theta_1^2 - theta_1 theta_2 + theta_2^2`` (min 1/4 at the centre, a negative coefficient):
    Polya degree and the Powers-Reznick bound of P3; ``p_b = (theta_1 - theta_2)^2 - 0.01`` (negative
    at the centre): no certificate up to ``max_degree``.
    """
    start = time.perf_counter()
    p_a = {(2, 0): 1.0, (1, 1): -1.0, (0, 2): 1.0}
    p_b = {(2, 0): 0.99, (1, 1): -2.02, (0, 2): 0.99}
    max_degree = 60
    deg_a = polya_degree(p_a, strict=True, max_degree=max_degree)
    bound_a = powers_reznick_bound(p_a, minimum=0.25)
    deg_b = polya_degree(p_b, strict=False, max_degree=max_degree)
    rows = [{"N": N, "min_coefficient_a": min(polya_coefficients(p_a, N).values()),
             "min_coefficient_b": min(polya_coefficients(p_b, N).values())} for N in range(0, 11)]
    scalars = {"polya_degree_a": deg_a, "reznick_bound_a": bound_a,
               "bound_minus_degree_a": bound_a - (deg_a if deg_a is not None else np.inf),
               "certificate_b": 0 if deg_b is None else 1, "max_degree": max_degree}
    return Result(name, pd.DataFrame(rows).assign(t=lambda d: d["N"].astype(float))[
        ["t", "N", "min_coefficient_a", "min_coefficient_b"]], scalars, "ok", "",
        time.perf_counter() - start, 0.0)
