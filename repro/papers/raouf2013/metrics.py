"""Metrics specific to raouf2013 (critical weights of the output redefinition)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from repro.metrics import Experiment, Scalar, Signals, metric, need
from repro.results import Result


@metric("scalar_gap")
def scalar_gap(results: Mapping[str, Result], experiment: Experiment, a: Scalar, b: Scalar) -> float:
    """|scalar a - scalar b| of one experiment (e.g. the critical weight found from the eigenvalues
    against its closed form M44 / (beta2 M42))."""
    s = need(results, experiment).scalars
    return abs(float(s[a]) - float(s[b]))



def _peak(res: Result, signals: Sequence[str]) -> float:
    """Largest |signal| over the run, over all ``signals``."""
    return float(max(np.nanmax(np.abs(res.data[s].to_numpy())) for s in signals))


def _lost(res: Result, reference: Result, signals: Sequence[str], factor: float) -> bool:
    """True when the run left the divergence bound (``scalars.diverged``) or its largest |signal| is more
    than ``factor`` times that of the ``reference`` run (the same motion at the paper's weights)."""
    if float(res.scalars.get("diverged", 0.0)) == 1.0:
        return True
    return _peak(res, signals) > factor * _peak(reference, signals)


@metric("tracking_lost")
def tracking_lost(results: Mapping[str, Result], experiment: Experiment, reference: Experiment, signals: Signals,
                  factor: float = 10.0) -> float:
    """1.0 when the run ``experiment`` diverged or its largest |signal| exceeds ``factor`` times that of
    the run ``reference`` (the same motion at the paper's weights alpha = (0.8, 0.9)), else 0.0.

    ``experiment`` is a ``simulate_unstable`` run (its status says whether it diverged, and so does
    ``scalars.diverged``).
    Used for a weight above the paper's critical value, where props. 3-5 (internal dynamics (25), (34))
    imply the loop cannot track. Relative to the reference run, so that a faster motion, which raises
    every error, is not taken for instability."""
    ref = need(results, reference)
    return 1.0 if _lost(need(results, experiment, diverged_ok=True), ref, signals, float(factor)) else 0.0


@metric("tracking_bracket")
def tracking_bracket(results: Mapping[str, Result], stable: Experiment, unstable: Experiment, reference: Experiment,
                     signals: Signals, factor: float = 10.0) -> float:
    """1.0 when the run ``stable`` tracks (no divergence, largest |signal| within ``factor`` times that of
    the ``reference`` run) and the run ``unstable`` does not, else 0.0: a bracket of a critical weight in
    simulation (props. 3-5: the internal dynamics (25), (34) are stable below the critical weight and
    unstable above it)."""
    ref = need(results, reference)
    below = _lost(need(results, stable, diverged_ok=True), ref, signals, float(factor))
    above = _lost(need(results, unstable, diverged_ok=True), ref, signals, float(factor))
    return 1.0 if (not below and above) else 0.0
