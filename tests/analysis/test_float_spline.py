"""Tests for repro.analysis.float_spline: a PPoly on floats against scipy's evaluation, to the bit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from repro.analysis.float_spline import FloatPPoly


@pytest.mark.parametrize("bc_type", ["periodic", "not-a-knot"])
def test_float_ppoly_is_scipy_to_the_bit(bc_type: str) -> None:
    """FloatPPoly gives the floats of scipy's CubicSpline (vector values) at random points, at every
    breakpoint (the half-open intervals, the last one closed) and at the ends; a periodic spline also
    beyond its period, as scipy's periodic extrapolation maps it."""
    rng = np.random.default_rng(71)
    t = np.linspace(0.0, 2.0, 201)
    y = rng.standard_normal((t.size, 3))
    y[-1] = y[0]
    spline = CubicSpline(t, y, bc_type=bc_type)
    table = FloatPPoly.of(spline)
    points = [*rng.uniform(0.0, 2.0, 2000).tolist(), *t.tolist(), float(np.nextafter(2.0, 0.0)), 5e-324]
    if bc_type == "periodic":
        points += rng.uniform(-6.0, 40.0, 500).tolist()
    for p in points:
        assert table(p) == spline(p).tolist(), p


def test_float_ppoly_outside_raises() -> None:
    """A point outside a non-periodic spline's breakpoints is refused (no extrapolation on floats)."""
    table = FloatPPoly.of(CubicSpline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0]))
    with pytest.raises(ValueError, match="outside"):
        table(2.5)
