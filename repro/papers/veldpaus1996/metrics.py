"""Metrics specific to Veldpaus (1996)."""

from __future__ import annotations

from typing import Mapping

import numpy as np

from repro.metrics import Experiment, Signal, Signals, metric, need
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


@metric("input_fluctuation_quadrant_ratio")
def input_fluctuation_quadrant_ratio(results: Mapping[str, Result], experiment: Experiment,
                                     signals: Signals = ("u1", "u2"), t_min: float | None = None,
                                     x: Signal = "x_d", y: Signal = "y_d") -> float:
    """Sec. 5.4/5.5: "large fluctuating torques are needed if x is positive and y negative". The largest
    sample-to-sample change max_k |u_k - u_(k-1)| of any input (a held input jumps once per sample, so
    this is the size of its fluctuation) over the jumps from or to a sample with x > 0 and y < 0, divided
    by the same over the other jumps (> 1: the bursts are in that quadrant)."""
    res = need(results, experiment)
    mask = window(res, t_min)
    jumps = np.zeros(len(res.data))
    for s in signals:
        u = res.data[s].to_numpy()
        jumps = np.maximum(jumps, np.abs(np.diff(u, prepend=u[0])))
    quadrant = (res.data[x].to_numpy() > 0) & (res.data[y].to_numpy() < 0)
    quadrant[1:] |= quadrant[:-1]  # a jump belongs to the quadrant when either of its samples does
    inside, outside = jumps[mask & quadrant], jumps[mask & ~quadrant]
    if not inside.size or not outside.size:
        raise ValueError(f"{experiment!r}: the window has no samples inside or outside x > 0, y < 0")
    return float(np.max(inside) / np.max(outside))
