"""Metrics specific to raouf2013 (critical weights of the output redefinition)."""

from __future__ import annotations

from typing import Mapping

from repro.metrics import Experiment, Scalar, metric, need
from repro.results import Result


@metric("scalar_gap")
def scalar_gap(results: Mapping[str, Result], experiment: Experiment, a: Scalar, b: Scalar) -> float:
    """|scalar a - scalar b| of one experiment (e.g. the critical weight found from the eigenvalues
    against its closed form M44 / (beta2 M42))."""
    s = need(results, experiment).scalars
    return abs(float(s[a]) - float(s[b]))
