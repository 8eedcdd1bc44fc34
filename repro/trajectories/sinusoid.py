"""Sinusoidal joint-space trajectory for the RT-robot (Tenbult 1993; eq. 3.3 is lost, the chapter 4 form).

    q_sd(t) = offset_s + A_s sin(w_s t),   q_ed(t) = offset_e + A_e sin(w_e t)

``joint(t, order)`` gives the desired link coordinates [q_sd, q_ed] and their time derivatives up to
``order`` (the adaptive CTCRC needs up to the fourth). ``__call__`` returns the pipeline's (pos, vel, acc)
in the RT-robot's *output* space [x, y] = q_sd [cos q_ed, sin q_ed], so that the generic columns x_d, y_d,
e_x, e_y of ``repro.experiments.signals_frame`` (which compares ``model.output(q)`` with
``trajectory(t)[0]``) are correct; the joint-space errors are logged by the controller (e_s, e_e).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from repro.models.base import require_positive


@lru_cache(maxsize=64)
def _sin_coefficients(A_s: float, w_s: float, A_e: float, w_e: float,
                      order: int) -> tuple[tuple[float, float, float, float], ...]:
    """(A_s w_s^i, i pi/2, A_e w_e^i, i pi/2), i = 0..order: d^i/dt^i A sin(w t) = A w^i sin(w t + i pi/2)."""
    return tuple((A_s * w_s**i, i * math.pi / 2.0, A_e * w_e**i, i * math.pi / 2.0) for i in range(order + 1))


@dataclass(frozen=True)
class Sinusoid:
    """q_sd = offset_s + A_s sin(w_s t) [m], q_ed = offset_e + A_e sin(w_e t) [rad]."""

    A_s: float = 0.5  # [m] amplitude of the translation q_s
    w_s: float = 2.0  # [rad/s] angular frequency of q_s
    offset_s: float = 1.0  # [m] mean radial position of the payload
    A_e: float = 1.0  # [rad] amplitude of the rotation q_e
    w_e: float = 2.0  # [rad/s] angular frequency of q_e
    offset_e: float = 0.0  # [rad] mean rotation angle

    def __post_init__(self) -> None:
        for name in ("A_s", "w_s", "A_e", "w_e"):
            require_positive(f"trajectory.{name}", float(getattr(self, name)), allow_zero=True)
        for name in ("A_s", "w_s", "offset_s", "A_e", "w_e", "offset_e"):
            v = float(getattr(self, name))
            if not np.isfinite(v):
                raise ValueError(f"trajectory.{name} must be finite, got {v!r}")
            object.__setattr__(self, name, v)

    @property
    def period(self) -> float:
        """Common period when w_s / w_e is rational with small terms, else the q_e period [s]."""
        return 2.0 * np.pi / self.w_e if self.w_e > 0 else 2.0 * np.pi / max(self.w_s, 1e-12)

    def joint(self, t: float, order: int = 2) -> np.ndarray:
        """(order + 1, 2): row i is d^i/dt^i [q_sd, q_ed] at t."""
        return np.array(self.joint_rows(t, order))

    def joint_rows(self, t: float, order: int = 2) -> list[list[float]]:
        """``joint(t, order)`` as nested lists of floats (row i: d^i/dt^i [q_sd, q_ed]), by ``math.sin``:
        the controller asks for them at every evaluation, where numpy's per-call overhead on scalars
        dominated."""
        ws, we = self.w_s * t, self.w_e * t
        rows = [[a * math.sin(ws + pa), b * math.sin(we + pb)]
                for a, pa, b, pb in _sin_coefficients(self.A_s, self.w_s, self.A_e, self.w_e, order)]
        rows[0][0] += self.offset_s
        rows[0][1] += self.offset_e
        return rows

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired output [x, y] = q_sd [cos q_ed, sin q_ed] with its velocity and acceleration."""
        (r, th), (rd, thd), (rdd, thdd) = self.joint_rows(t, 2)
        c, s = math.cos(th), math.sin(th)
        pos = np.array([r * c, r * s])
        vel = np.array([rd * c - r * s * thd, rd * s + r * c * thd])
        acc = np.array([rdd * c - 2 * rd * s * thd - r * c * thd**2 - r * s * thdd,
                        rdd * s + 2 * rd * c * thd - r * s * thd**2 + r * c * thdd])
        return pos, vel, acc
