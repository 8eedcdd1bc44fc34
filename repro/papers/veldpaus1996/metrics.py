"""Metrics specific to Veldpaus (1996)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from repro.metrics import Experiment, Signals, metric, need
from repro.metrics.common import norm_of, window
from repro.results import Result


@metric("error_ratio_negative_positive_x")
def error_ratio_negative_positive_x(results: Mapping[str, Result], experiment: Experiment,
                                    signals: Signals = ("e_x", "e_y"),
                                    t_min: float | None = None) -> float:
    """max tracking error where x_d < 0 over the max where x_d > 0 (> 1: larger for negative x)."""
    res = need(results, experiment)
    mask = window(res, t_min)
    err = norm_of(res, signals)[mask]
    xd = res.data["x_d"].to_numpy()[mask]
    return float(np.max(err[xd < 0]) / np.max(err[xd > 0]))


@metric("floquet_max_distance_from_one")
def floquet_max_distance_from_one(results: Mapping[str, Result], experiment: Experiment = "floquet") -> float:
    """max_i |mu_i - 1| over the Floquet multipliers."""
    s = need(results, experiment).scalars
    mu = np.asarray(s["multipliers_re"]) + 1j * np.asarray(s["multipliers_im"])
    return float(np.max(np.abs(mu - 1.0)))


@metric("floquet_max_modulus_deviation")
def floquet_max_modulus_deviation(results: Mapping[str, Result], experiment: Experiment = "floquet") -> float:
    """max_i | |mu_i| - 1 |: zero on the edge of stability."""
    s = need(results, experiment).scalars
    return float(np.max(np.abs(np.asarray(s["multipliers_abs"]) - 1.0)))
