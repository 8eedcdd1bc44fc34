"""Fixed-step explicit integrators: Euler (order 1) and classical Runge-Kutta (order 4)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from repro.integrators.base import ProgressFn, Recorder, Solution, System, sample_times


def _checked(dt: float, bound: float) -> None:
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"integrator.dt must be finite and > 0, got {dt!r}")
    if not bound > 0:
        raise ValueError(f"integrator.bound must be > 0, got {bound!r}")


def _field(system: System, hold: bool, u_k: np.ndarray) -> Callable[[float, np.ndarray], np.ndarray]:
    if hold:
        return lambda t, x: system.dynamics(t, x, u_k)
    return system.loop_dynamics


def _run(system: System, x0: np.ndarray, t0: float, t1: float, dt: float, bound: float,
         step: Callable[[Callable[[float, np.ndarray], np.ndarray], float, np.ndarray, float], np.ndarray],
         evaluations: int, hold: bool, progress: ProgressFn | None) -> Solution:
    times = sample_times(t0, t1, dt)
    rec = Recorder(times, system.n_x, system.n_u, bound)
    x = np.array(x0, dtype=float)
    for k, t in enumerate(times):
        u = np.asarray(system.control(t, x), dtype=float)
        if not rec.record(x, u) or k == len(times) - 1:
            break
        x = step(_field(system, hold, u), t, x, times[k + 1] - t)
        rec.n_evaluations += evaluations
        if progress is not None:
            progress(float(times[k + 1]))
    return rec.solution()


def _euler_step(f: Callable[[float, np.ndarray], np.ndarray], t: float, x: np.ndarray,
                h: float) -> np.ndarray:
    return x + h * f(t, x)


def _rk4_step(f: Callable[[float, np.ndarray], np.ndarray], t: float, x: np.ndarray,
              h: float) -> np.ndarray:
    k1 = f(t, x)
    k2 = f(t + 0.5 * h, x + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, x + 0.5 * h * k2)
    k4 = f(t + h, x + h * k3)
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


@dataclass(frozen=True)
class Euler:
    """Explicit Euler x_{k+1} = x_k + dt f(t_k, x_k, u_k): the controller is sampled at 1/dt by nature."""

    dt: float = 0.01  # [s] step = sample time (100 Hz in Veldpaus 1996)
    bound: float = 1e6  # divergence bound on max |x|

    def __post_init__(self) -> None:
        _checked(self.dt, self.bound)

    def integrate(self, system: System, x0: np.ndarray, t0: float, t1: float,
                  progress: ProgressFn | None = None) -> Solution:
        """Integrate from t0 to t1, sampling at the steps."""
        return _run(system, x0, t0, t1, self.dt, self.bound, _euler_step, 1, True, progress)


@dataclass(frozen=True)
class RK4:
    """Classical fourth-order Runge-Kutta with a fixed step.

    ``hold=True`` keeps the input computed at t_k over the step (a sampled controller, zero-order hold);
    ``hold=False`` recomputes it at every stage (a continuous controller).
    """

    dt: float = 0.01  # [s]
    hold: bool = True
    bound: float = 1e6

    def __post_init__(self) -> None:
        _checked(self.dt, self.bound)

    def integrate(self, system: System, x0: np.ndarray, t0: float, t1: float,
                  progress: ProgressFn | None = None) -> Solution:
        """Integrate from t0 to t1, sampling at the steps."""
        return _run(system, x0, t0, t1, self.dt, self.bound, _rk4_step, 4, self.hold, progress)
