"""Metrics specific to raouf2013 (critical weights of the output redefinition)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from repro.metrics import metric, need
from repro.results import Result


@metric("scalar_gap")
def scalar_gap(results: Mapping[str, Result], experiment: str, a: str, b: str) -> float:
    """|scalar a - scalar b| of one experiment (e.g. the critical weight found from the eigenvalues
    against its closed form M44 / (beta2 M42))."""
    s = need(results, experiment).scalars
    return abs(float(s[a]) - float(s[b]))



def _lost(res: Result, signals: Sequence[str], bound: float) -> bool:
    """True when the run left the divergence bound (``scalars.diverged``) or some |signal| exceeds bound."""
    if float(res.scalars.get("diverged", 0.0)) == 1.0:
        return True
    d = res.data
    return bool(any(np.nanmax(np.abs(d[s].to_numpy())) > bound for s in signals))


@metric("tracking_lost")
def tracking_lost(results: Mapping[str, Result], experiment: str, signals: Sequence[str],
                  bound: float) -> float:
    """1.0 when the run diverged or one of |signals| exceeded ``bound`` (the loop lost tracking), else 0.0.

    The run is a ``simulate_unstable`` experiment (its Result is ``ok`` and carries ``scalars.diverged``).
    Used for a weight above the paper's critical value, which props. 3-5 (internal dynamics (25), (34))
    imply cannot be tracked."""
    return 1.0 if _lost(need(results, experiment), signals, float(bound)) else 0.0


@metric("tracking_bracket")
def tracking_bracket(results: Mapping[str, Result], stable: str, unstable: str, signals: Sequence[str],
                     bound: float) -> float:
    """1.0 when the run ``stable`` kept every |signal| within ``bound`` without diverging and the run
    ``unstable`` diverged or exceeded it, else 0.0: a bracket of a critical weight in simulation (props.
    3-5: the internal dynamics (25), (34) are stable below the critical weight, unstable above it)."""
    below = _lost(need(results, stable), signals, float(bound))
    above = _lost(need(results, unstable), signals, float(bound))
    return 1.0 if (not below and above) else 0.0
