"""Circular task-space trajectory (Veldpaus 1996, sec. 5.1: radius 0.1 m, pi rad/s)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro.models.base import require_positive


@dataclass(frozen=True)
class Circle:
    """x_d = c_x + R cos(w t + phase), y_d = c_y + R sin(w t + phase), with two time derivatives."""

    radius: float = 0.1  # [m]
    omega: float = np.pi  # [rad/s] angular velocity; period 2 pi / omega
    center: tuple[float, float] = (0.0, 0.0)  # [m]
    phase: float = 0.0  # [rad]

    def __post_init__(self) -> None:
        require_positive("trajectory.radius", float(self.radius))
        require_positive("trajectory.omega", float(self.omega))
        if len(self.center) != 2:
            raise ValueError(f"trajectory.center must have 2 entries, got {list(self.center)}")
        object.__setattr__(self, "center", tuple(float(c) for c in self.center))

    @property
    def period(self) -> float:
        """T = 2 pi / omega [s]."""
        return 2.0 * np.pi / self.omega

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired position, velocity and acceleration at time t [m, m/s, m/s^2]."""
        a = float(self.omega * t + self.phase)
        c, s = math.cos(a), math.sin(a)  # the values of np.cos, np.sin on a scalar, without the ufunc call
        R, w = self.radius, self.omega
        pos = np.array([self.center[0] + R * c, self.center[1] + R * s])
        vel = np.array([-R * w * s, R * w * c])
        acc = np.array([-R * w * w * c, -R * w * w * s])
        return pos, vel, acc
