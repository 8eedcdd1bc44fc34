"""What a controller asks of a desired trajectory."""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Trajectory(Protocol):
    """A desired motion: the task-space point and its first two time derivatives at t."""

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(p_d, p_d', p_d'') at time t [s]."""
