"""Metrics specific to fat2010 (FAT adaptive control of a flexible-joint arm)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from repro.metrics import Experiment, Signals, metric, need
from repro.metrics.common import norm_of, window
from repro.results import Result


@metric("settling_time_norm")
def settling_time_norm(results: Mapping[str, Result], experiment: Experiment, signals: Signals = ("e_x", "e_y"),
                  threshold: float = 0.01) -> float:
    """First time [s] after which the norm of ``signals`` stays below ``threshold`` (inf if never)."""
    res = need(results, experiment)
    t = res.data["t"].to_numpy()
    err = norm_of(res, signals)
    above = np.nonzero(err >= threshold)[0]
    if above.size == 0:
        return float(t[0])
    if above[-1] == t.size - 1:
        return float("inf")
    return float(t[above[-1] + 1])
