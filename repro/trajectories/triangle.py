"""Triangular workspace trajectory of raouf2013 (fig. 5): x, y in [0.3, 0.4] m, traced in 4 s.

The paper prints neither the vertices nor the timing law (papers/raouf2013/NOTES.md, "Triangle"). Chosen:
the right triangle A = (0.3, 0.3) -> B = (0.4, 0.3) -> C = (0.3, 0.4) -> A, each edge in a third of the
period, with the 9th-degree rest-to-rest law

    s(tau) = tau^5 (126 - 420 tau + 540 tau^2 - 315 tau^3 + 70 tau^4),    tau = (t - t_k) / T_edge,

whose first four derivatives vanish at both ends. The path is therefore C^4 in time (it stops at every
vertex), and so are the virtual coordinates Q(t) of its rigid inverse kinematics; the quasi-static flexible
coordinates, which depend on Q'', stay C^2 (their rates are finite). The motion repeats with the period.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import polynomial as P

from repro.models.base import require_positive

#: coefficients (increasing powers) of the rest-to-rest law s(tau), s(0) = 0, s(1) = 1
_S = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 126.0, -420.0, 540.0, -315.0, 70.0])
_S_DERIVS = [_S] + [P.polyder(_S, k) for k in range(1, 5)]
#: the same coefficients as Python floats, highest power first (Horner's order)
_S_HORNER = tuple(tuple(float(v) for v in c[::-1]) for c in _S_DERIVS)


def timing_law(tau: float, order: int = 0) -> float:
    """d^order s / d tau^order of the 9th-degree rest-to-rest law at tau in [0, 1] (order 0..4).

    Horner's scheme on floats, the operations of ``numpy.polynomial.polynomial.polyval`` in its order
    (the same float, tested), without its per-call array overhead (the law is evaluated at every step of
    a simulation)."""
    if not 0 <= order <= 4:
        raise ValueError(f"timing_law order must be in 0..4, got {order}")
    tau = float(tau)
    coefficients = _S_HORNER[order]
    value = coefficients[0] + tau * 0.0
    for c in coefficients[1:]:
        value = c + value * tau
    return value


@dataclass(frozen=True)
class Triangle:
    """Closed polygon through ``vertices``, one edge per ``period / n_vertices``, rest at every vertex."""

    vertices: tuple[tuple[float, float], ...] = ((0.3, 0.3), (0.4, 0.3), (0.3, 0.4))  # [m]
    period: float = 4.0  # [s] time to trace the whole triangle once

    def __post_init__(self) -> None:
        require_positive("trajectory.period", float(self.period))
        try:
            verts = tuple(tuple(float(c) for c in v) for v in self.vertices)
        except (TypeError, ValueError):
            raise ValueError(f"trajectory.vertices must be points [x, y] of numbers, got "
                             f"{self.vertices!r}") from None
        if len(verts) < 3 or any(len(v) != 2 for v in verts):
            raise ValueError(f"trajectory.vertices needs at least 3 points [x, y], got {self.vertices!r}")
        if not np.all(np.isfinite(np.array(verts))):
            raise ValueError(f"trajectory.vertices must be finite, got {self.vertices!r}")
        object.__setattr__(self, "vertices", verts)
        object.__setattr__(self, "period", float(self.period))

    @property
    def edge_time(self) -> float:
        """Duration of one edge [s]."""
        return self.period / len(self.vertices)

    def derivatives(self, t: float, order: int = 2) -> np.ndarray:
        """(order + 1, 2): row k is d^k/dt^k [x_d, y_d] at t (k <= 4)."""
        t_mod = float(t) % self.period
        n = len(self.vertices)
        k = min(int(t_mod // self.edge_time), n - 1)
        tau = (t_mod - k * self.edge_time) / self.edge_time
        a = np.array(self.vertices[k])
        d = np.array(self.vertices[(k + 1) % n]) - a
        rows = [a + timing_law(tau, 0) * d]
        rows += [timing_law(tau, i) / self.edge_time**i * d for i in range(1, order + 1)]
        return np.array(rows)

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired tip position, velocity and acceleration at t [m, m/s, m/s^2]."""
        rows = self.derivatives(t, 2)
        return rows[0], rows[1], rows[2]


__all__ = ["Triangle", "timing_law"]
