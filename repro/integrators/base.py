"""One interface for every integrator: a closed-loop ``System`` in, a sampled ``Solution`` out.

A system has a state x (plant and controller state together), an input u that the controller computes
from (t, x), and dynamics x' = f(t, x, u). An integrator samples the controller at the instants
t_k = t0 + k dt and either holds u over [t_k, t_k+1) (zero-order hold, a sampled controller) or, with
``hold=False``, recomputes u wherever it evaluates f (a continuous controller). Samples are returned at the
t_k. A state that stops being finite, or leaves ``bound``, ends the run as ``diverged`` at that time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Protocol

import numpy as np


Jacobian = Callable[[float, np.ndarray], np.ndarray]


class System(Protocol):
    """A closed loop: plant and controller state in one vector."""

    n_x: int
    n_u: int

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """The input the controller applies at (t, x)."""

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """x' for the input u."""

    def loop_dynamics(self, t: float, x: np.ndarray) -> np.ndarray:
        """x' with the input recomputed at (t, x): ``dynamics(t, x, control(t, x))`` (a continuous
        controller; a system may fuse the two calls, giving the same floats)."""

    def stiff_jacobian(self) -> Jacobian | None:
        """The stiff part of d x'/d x (for an implicit method's Newton iterations), or None."""

    def loop_jacobian(self) -> Jacobian | None:
        """d x'/d x with the input recomputed from x (a continuous controller), or the stiff part, or None."""


ProgressFn = Callable[[float], None]


class Integrator(Protocol):
    """What an experiment asks of an integrator (every ``conf/integrator/*.yaml`` builds one)."""

    dt: float  # [s] sample interval of the controller and of the logged samples
    hold: bool  # zero-order hold of the input over each sample interval

    def integrate(self, system: System, x0: np.ndarray, t0: float, t1: float,
                  progress: ProgressFn | None = None) -> "Solution":
        """Samples of the run from t0 to t1."""


@dataclass(frozen=True)
class Solution:
    """Samples of a run: ``t`` (N,), ``x`` (N, n_x), ``u`` (N, n_u) applied from t_k on."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    status: str  # "ok" or "diverged"
    t_end: float  # [s] last time reached
    message: str = ""
    n_evaluations: int = 0  # evaluations of the dynamics


def sample_times(t0: float, t1: float, dt: float) -> np.ndarray:
    """The sample instants t0, t0 + dt, ..., up to t1 (t1 included when it is a multiple)."""
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"integrator.dt must be finite and > 0, got {dt!r}")
    if not t1 > t0:
        raise ValueError(f"the end time {t1!r} must be after the start time {t0!r}")
    n = int(np.floor((t1 - t0) / dt + 1e-9))
    return t0 + dt * np.arange(n + 1)


def state_fault(x: np.ndarray, bound: float) -> str:
    """Why a state is not acceptable ("" when it is). One reduction: max |x| is NaN or infinite exactly
    when an entry is (the maximum propagates NaN)."""
    big = float(np.abs(x).max()) if x.size else 0.0
    if not math.isfinite(big):
        return "state is not finite"
    if big > bound:
        return f"state left the bound |x| <= {bound:g} (max |x| = {big:.3g})"
    return ""


class Recorder:
    """Collects samples and stops the run at the first faulty state."""

    def __init__(self, times: np.ndarray, n_x: int, n_u: int, bound: float) -> None:
        self.times = times
        self.x = np.full((len(times), n_x), np.nan)
        self.u = np.full((len(times), n_u), np.nan)
        self.bound = bound
        self.count = 0
        self.message = ""
        self.n_evaluations = 0

    def record(self, x: np.ndarray, u: np.ndarray) -> bool:
        """Store sample ``count``; False (and a message) when the state is faulty."""
        fault = state_fault(x, self.bound)
        if fault:
            self.message = f"t = {self.times[self.count]:.4g} s: {fault}"
            return False
        self.x[self.count] = x
        self.u[self.count] = u
        self.count += 1
        return True

    def fail(self, message: str) -> None:
        """Stop with a message (an integrator that could not continue)."""
        self.message = message

    def solution(self) -> Solution:
        """The samples recorded so far."""
        n = self.count
        ok = n == len(self.times) and not self.message
        t_end = float(self.times[n - 1]) if n else float(self.times[0])
        return Solution(self.times[:n].copy(), self.x[:n].copy(), self.u[:n].copy(),
                        "ok" if ok else "diverged", t_end, self.message, self.n_evaluations)
