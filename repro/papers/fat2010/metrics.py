"""Metrics specific to fat2010 (FAT adaptive control of a flexible-joint arm)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from repro.metrics import Experiment, Experiments, Signals, metric, need
from repro.metrics.common import norm_of, signal_range_fraction_inside, window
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


@metric("min_fraction_inside_each")
def min_fraction_inside_each(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
                             ranges: Sequence[Sequence[float]]) -> float:
    """Smallest over ``signals`` of the fraction of samples inside that signal's [low, high].

    One value for a figure whose panels each print an axis range (fig. 5: the four elements of D^);
    1 when every panel's axis bounds its estimate."""
    if len(signals) != len(ranges):
        raise ValueError(f"min_fraction_inside_each needs one [low, high] per signal, got {len(signals)} "
                         f"signals and {len(ranges)} ranges")
    return min(signal_range_fraction_inside(results, experiment, s, float(lo), float(hi))
               for s, (lo, hi) in zip(signals, ranges))


@metric("max_of_minima")
def max_of_minima(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
                  t_min: float | None = None, t_max: float | None = None) -> float:
    """Largest over ``signals`` of each signal's minimum in the window: below a level iff every signal
    goes below it (fig. 5: both off-diagonal estimates D^12, D^21 dip below zero)."""
    res = need(results, experiment)
    mask = window(res, t_min, t_max)
    return float(max(np.min(res.data[s].to_numpy()[mask]) for s in signals))


@metric("relative_rms_error")
def relative_rms_error(results: Mapping[str, Result], experiment: Experiment, estimates: Signals,
                       truths: Signals, t_min: float | None = None, t_max: float | None = None) -> float:
    """sqrt(sum_i mean (est_i - true_i)^2 / sum_i mean true_i^2) over the window: 0 for an exact
    estimate, 1 for an estimate that stays at zero (the function approximation (20) of h, fig. 8)."""
    if len(estimates) != len(truths):
        raise ValueError("relative_rms_error needs as many estimates as truths")
    res = need(results, experiment)
    mask = window(res, t_min, t_max)
    num = sum(np.mean((res.data[a].to_numpy()[mask] - res.data[b].to_numpy()[mask]) ** 2)
              for a, b in zip(estimates, truths))
    den = sum(np.mean(res.data[b].to_numpy()[mask] ** 2) for b in truths)
    return float(np.sqrt(num / den))


@metric("initial_vector_error")
def initial_vector_error(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
                         target: Sequence[float], magnitude: bool = False) -> float:
    """max_i |x_i(0) - target_i| of the columns ``signals`` at the first sample; with ``magnitude``,
    max_i ||x_i(0)| - |target_i||, which ignores the signs (sec. 3's tau_r(0) = [-0.39, 0.72])."""
    if len(signals) != len(target):
        raise ValueError("initial_vector_error needs one target value per signal")
    res = need(results, experiment)
    x = np.array([res.data[s].to_numpy()[0] for s in signals], dtype=float)
    y = np.asarray(target, dtype=float)
    if magnitude:
        x, y = np.abs(x), np.abs(y)
    return float(np.max(np.abs(x - y)))


@metric("rms_ratio")
def rms_ratio(results: Mapping[str, Result], experiment: Experiment, estimates: Signals,
              truths: Signals, t_min: float | None = None, t_max: float | None = None) -> float:
    """RMS size of the estimates over that of the true values in the window (both summed over the
    columns): about 1 for an estimate of the size of what it approximates, 0 for one that stays at zero
    (fig. 8: h^ of (20) against h = J q'' + B q' of (4))."""
    if len(estimates) != len(truths):
        raise ValueError("rms_ratio needs as many estimates as truths")
    res = need(results, experiment)
    mask = window(res, t_min, t_max)
    num = sum(np.mean(res.data[a].to_numpy()[mask] ** 2) for a in estimates)
    den = sum(np.mean(res.data[b].to_numpy()[mask] ** 2) for b in truths)
    return float(np.sqrt(num / den))


@metric("late_error_ratio_to_best")
def late_error_ratio_to_best(results: Mapping[str, Result], experiments: Experiments, signals: Signals,
                             t_min: float | None = None, t_max: float | None = None) -> float:
    """max ||signals|| in the window of the first experiment over the smallest such value of the others
    (the K_d sweep: the printed K_d = 0.1, below the chapter's K_d > I/4, against the best K_d above it).
    A run without samples in the window (diverged before it) raises, as ``window`` does."""
    if len(experiments) < 2:
        raise ValueError("late_error_ratio_to_best needs the experiment to judge and at least one other")

    def peak(name: str) -> float:
        res = need(results, name)
        return float(np.max(norm_of(res, signals)[window(res, t_min, t_max)]))
    first, others = peak(experiments[0]), [peak(e) for e in experiments[1:]]
    return first / min(others)
