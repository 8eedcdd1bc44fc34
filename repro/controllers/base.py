"""What the closed loop asks of a controller.

A controller may carry a state z of its own (a reference equation, adaptive parameters, filters); the
integrator integrates it together with the plant state. ``evaluate`` returns the input and z' from one
computation; ``signals`` returns the quantities worth logging at one sample (pure, read after the run).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class ControlOutput:
    """Input u (m,) and controller state derivative z' (n_z,)."""

    u: np.ndarray
    z_dot: np.ndarray


class Controller(Protocol):
    """Interface of a control law with optional internal state."""

    n_z: int
    #: True when the law differentiates its samples (it must be sampled: ``integrator.hold=true``)
    needs_hold: bool

    def sample(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> None:
        """Take the measurement of a sample instant (a sampled differentiator); most laws ignore it."""

    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """z(t0) for a run starting at (q0, qd0)."""

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """u and z' at one instant."""

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """Named scalars to log at one sample."""

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Motor coordinates and velocities (q, q') on the desired motion at time t."""


@runtime_checkable
class FloatLaw(Protocol):
    """A continuous law written on Python floats, a pure function of (t, q, q', z) (the closed loop's float
    route: one conversion of the state per evaluation, ``sample`` not called, as a law that does not need
    the hold keeps no samples); ``evaluate`` gives the same floats as arrays."""

    def evaluate_floats(self, t: float, q: list[float], qd: list[float],
                        z: list[float]) -> tuple[list[float], list[float]]:
        """(u, z') at one instant, as lists of floats."""


@runtime_checkable
class BatchedLaw(Protocol):
    """A continuous law without controller state that evaluates its torques on a stack of states at one
    time (an implicit solver's finite-difference Jacobian: all columns in one call)."""

    def batched_torques(self, t: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """The inputs at the states (m, n), (m, n_u)."""


@runtime_checkable
class BatchedSignals(Protocol):
    """A controller that gives its logged signals at every sample of a run in one call, on arrays (the
    per-sample ``signals`` cost more than some runs' integration)."""

    def signals_batch(self, t: np.ndarray, q: np.ndarray, qd: np.ndarray,
                      z: np.ndarray) -> dict[str, np.ndarray]:
        """``signals`` at the samples ``t`` (N,) with the states q, q' (N, n) and z (N, n_z): the same names,
        one array (N,) each, equal to ``signals`` sample by sample."""


class ContinuousLaw:
    """Mixin of the laws that need no sampling: ``needs_hold`` False, ``sample`` ignores samples."""

    needs_hold = False

    def sample(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> None:
        """A continuous law keeps no samples."""
