"""Metrics of penafernandez_dcsv: ratios of the scalars of two runs (tracking error, violation)."""

from __future__ import annotations

from typing import Mapping

from repro.metrics import Experiment, Scalar, metric, need
from repro.results import Result


@metric("scalar_ratio")
def scalar_ratio(results: Mapping[str, Result], numerator: Experiment, denominator: Experiment, name: Scalar) -> float:
    """``scalars[name]`` of one experiment over that of another."""
    num = float(need(results, numerator).scalars[name])
    den = float(need(results, denominator).scalars[name])
    if den == 0.0:
        raise ValueError(f"scalar {name!r} of {denominator!r} is zero")
    return num / den


@metric("scalar_scaled")
def scalar_scaled(results: Mapping[str, Result], experiment: Experiment, name: Scalar, scale: float = 1.0) -> float:
    """``scale * scalars[name]`` of one experiment."""
    return scale * float(need(results, experiment).scalars[name])
