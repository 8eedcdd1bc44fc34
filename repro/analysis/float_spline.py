"""A piecewise polynomial (scipy's ``PPoly``, e.g. a ``CubicSpline``) evaluated at one point on Python floats.

A law that reads a tabulated reference at every evaluation of the loop (the periodic flexible reference of
Veldpaus 1996, sec. 8.2) spends most of the spline's time in scipy's array handling for one point. ``FloatPPoly``
keeps the breakpoints and coefficients as floats and evaluates them as scipy's ``_ppoly.evaluate`` does:
the interval i with x[i] <= t < x[i+1] (the last one closed), s = t - x[i], and
sum_m c[k - m] s^m accumulated from m = 0 with s^m by repeated products, so that the floats are scipy's
to the bit (tested); a periodic spline first maps t to x[0] + (t - x[0]) mod (x[-1] - x[0]).
"""

from __future__ import annotations

from bisect import bisect_right
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class FloatPPoly:
    """The pieces of a one-dimensional ``PPoly`` with vector values, on floats."""

    x: tuple[float, ...]  # breakpoints, ascending
    c: tuple[tuple[tuple[float, ...], ...], ...]  # c[i][j]: piece i, value j, coefficients highest power first
    periodic: bool  # extrapolate="periodic"

    @classmethod
    def of(cls, pp: Any) -> FloatPPoly:
        """The float pieces of a scipy ``PPoly`` (``CubicSpline``) of shape (k + 1, pieces, values)."""
        c = pp.c.reshape(pp.c.shape[0], pp.c.shape[1], -1)
        pieces = tuple(tuple(tuple(c[:, i, j].tolist()) for j in range(c.shape[2])) for i in range(c.shape[1]))
        return cls(tuple(pp.x.tolist()), pieces, pp.extrapolate == "periodic")

    def __call__(self, t: float) -> list[float]:
        """The values at t (inside the breakpoints, or any t for a periodic spline)."""
        x = self.x
        if self.periodic:
            t = x[0] + (t - x[0]) % (x[-1] - x[0])
        if not x[0] <= t <= x[-1]:
            raise ValueError(f"t = {t} outside the spline's breakpoints [{x[0]}, {x[-1]}]")
        i = len(x) - 2 if t == x[-1] else bisect_right(x, t) - 1
        s = t - x[i]
        out = []
        for coeffs in self.c[i]:
            res, z = 0.0, 1.0
            for m in range(len(coeffs)):
                res = res + coeffs[-1 - m] * z
                z *= s
            out.append(res)
        return out


__all__ = ["FloatPPoly"]
