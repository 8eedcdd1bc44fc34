"""Metrics specific to Tenbult (1993): settled parameter estimates and the smoothness of their paths."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from repro.metrics import Experiment, Experiments, Signals, Signal, MissingResult, metric, need
from repro.metrics.common import norm_of, window
from repro.results import Result


def _sum_of(res: Result, signals: Sequence[str]) -> np.ndarray:
    return sum(res.data[s].to_numpy() for s in signals)


@metric("final_mean")
def final_mean(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
               t_min: float | None = None) -> float:
    """Mean over [t_min, end] of the sum of ``signals`` (e.g. p3_hat + p4_hat)."""
    res = need(results, experiment)
    return float(np.mean(_sum_of(res, signals)[window(res, t_min)]))


@metric("final_relative_error")
def final_relative_error(results: Mapping[str, Result], experiment: Experiment, signal: Signal, true: float,
                         t_min: float | None = None) -> float:
    """|mean over [t_min, end] of ``signal`` - true| / |true|."""
    res = need(results, experiment)
    return float(abs(np.mean(res.data[signal].to_numpy()[window(res, t_min)]) - true) / abs(true))


@metric("estimate_variation_ratio")
def estimate_variation_ratio(results: Mapping[str, Result], numerator: Experiment, denominator: Experiment,
                             signals: Signals = ("p1_hat", "p2_hat", "p3_hat", "p4_hat"),
                             t_min: float | None = None, t_max: float | None = None) -> float:
    """Total variation sum_i int |p^_i'| dt of the estimates of one run over that of another (< 1: the
    numerator's estimates are smoother)."""
    def tv(name: str) -> float:
        res = need(results, name)
        mask = window(res, t_min, t_max)
        return float(sum(np.sum(np.abs(np.diff(res.data[s].to_numpy()[mask]))) for s in signals))
    return tv(numerator) / tv(denominator)


@metric("estimate_error_ratio")
def estimate_error_ratio(results: Mapping[str, Result], numerator: Experiment, denominator: Experiment,
                         true: Sequence[float], at: float,
                         signals: Signals = ("p1_hat", "p2_hat", "p3_hat", "p4_hat")) -> float:
    """||p^(at) - p|| of one run over that of another (< 1: the numerator has converged further)."""
    def err(name: str) -> float:
        res = need(results, name)
        i = int(np.argmin(np.abs(res.data["t"].to_numpy() - at)))
        return float(np.linalg.norm([res.data[s].to_numpy()[i] - p for s, p in zip(signals, true)]))
    return err(numerator) / err(denominator)


@metric("settling_time")
def settling_time(results: Mapping[str, Result], experiment: Experiment, fraction: float = 0.05,
                  signals: Signals = ("p1_hat", "p2_hat", "p3_hat", "p4_hat"),
                  true: Sequence[float] | None = None) -> float:
    """Time [s] after which the estimate vector stays within ``fraction`` of its reference: the last t
    with ||p^(t) - r|| > fraction ||r||, r the final value p^(T) or, given ``true``, the true p (the end
    time when it never gets there)."""
    res = need(results, experiment)
    p = np.column_stack([res.data[s].to_numpy() for s in signals])
    ref = p[-1] if true is None else np.asarray(true, dtype=float)
    dist = np.linalg.norm(p - ref, axis=1)
    outside = np.nonzero(dist > fraction * np.linalg.norm(ref))[0]
    t = res.data["t"].to_numpy()
    return float(t[outside[-1]]) if outside.size else float(t[0])


@metric("settling_time_ratio")
def settling_time_ratio(results: Mapping[str, Result], numerator: Experiment, denominator: Experiment,
                        fraction: float = 0.05, true: Sequence[float] | None = None) -> float:
    """settling_time of one run over that of another (< 1: the numerator converges faster)."""
    return (settling_time(results, numerator, fraction, true=true)
            / max(settling_time(results, denominator, fraction, true=true), 1e-12))


@metric("fraction_within")
def fraction_within(results: Mapping[str, Result], experiments: Experiments, signals: Signals,
                    bound: float) -> float:
    """Fraction of ``experiments`` (e.g. realisations of the measurement noise) that ran to their end
    with max_t ||signals|| <= ``bound``; a run that diverged counts as outside. MissingResult when a run
    is absent (a partial run does not judge the claim)."""
    inside = 0
    for name in experiments:
        res = results.get(name)
        if res is None:
            raise MissingResult(f"experiment {name!r} has no result")
        if res.ok and float(np.max(norm_of(res, signals))) <= bound:
            inside += 1
    return inside / len(experiments)


def _tail(res: Result, last: float) -> np.ndarray:
    """Mask of the samples in the last ``last`` seconds of a run (the late part of a panel, whatever the
    run length: the same claim reads 15-20 s of a 20 s run and 45-50 s of a 50 s one)."""
    t = res.data["t"].to_numpy()
    return window(res, float(t[-1]) - last)


@metric("tail_mean")
def tail_mean(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
              last: float = 5.0) -> float:
    """Mean over the last ``last`` seconds of the sum of ``signals``: the settled estimate, e.g. of
    p3 + p4 (sec. 3.2.1, "the total constant inertia (p(3) + p(4) = 20) is estimated correctly")."""
    res = need(results, experiment)
    return float(np.mean(_sum_of(res, signals)[_tail(res, last)]))


@metric("tail_relative_error")
def tail_relative_error(results: Mapping[str, Result], experiment: Experiment, signal: Signal, true: float,
                        last: float = 10.0) -> float:
    """|mean over the last ``last`` seconds of ``signal`` - true| / |true| (e.g. p^4 against p4 = 5,
    (3.2))."""
    res = need(results, experiment)
    return float(abs(np.mean(res.data[signal].to_numpy()[_tail(res, last)]) - true) / abs(true))


@metric("max_abs_spread")
def max_abs_spread(results: Mapping[str, Result], experiments: Experiments, signals: Signals,
                   t_min: float | None = None, t_max: float | None = None) -> float:
    """Largest over smallest, across ``experiments`` (e.g. the k sweep of sec. 3.2.1), of max ||signals||
    in the window: 1 when the error range is the same for every run, >= 1 always."""
    peaks = [float(np.max(norm_of(need(results, e), signals)[window(need(results, e), t_min, t_max)]))
             for e in experiments]
    return max(peaks) / min(peaks)


@metric("peak_abs")
def peak_abs(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
             t_min: float | None = None, t_max: float | None = None) -> float:
    """max over the window and over ``signals`` of |signal| (each signal against a printed axis, not the
    norm): e.g. the largest estimate |p^_i| against fig. 16's estimate axis (-20..40)."""
    res = need(results, experiment)
    mask = window(res, t_min, t_max)
    return float(max(np.max(np.abs(res.data[s].to_numpy()[mask])) for s in signals))


@metric("max_estimate_variation_ratio")
def max_estimate_variation_ratio(results: Mapping[str, Result], pairs: Sequence[Sequence[str]],
                                 signals: Signals = ("p1_hat", "p2_hat", "p3_hat", "p4_hat"),
                                 t_min: float | None = None, t_max: float | None = None) -> float:
    """The largest of estimate_variation_ratio over (numerator, denominator) pairs: < 1 when the
    numerator is the smoother in every pair (e.g. composite over direct in figs. 10 and 11, sec. 3.2.2:
    "Both figures show that the application of a composite adaptation algorithm results in a smoother
    behaviour of the parameter vector")."""
    return max(estimate_variation_ratio(results, num, den, signals, t_min, t_max) for num, den in pairs)


@metric("max_estimate_error_ratio")
def max_estimate_error_ratio(results: Mapping[str, Result], numerator: Experiment, denominator: Experiment,
                             true: Sequence[float], times: Sequence[float],
                             signals: Signals = ("p1_hat", "p2_hat", "p3_hat", "p4_hat")) -> float:
    """The largest, over fixed ``times``, of ||p^(t) - p|| of one run over that of another: < 1 when the
    numerator is closer to the true p at every one of them ("faster parameter convergence", sec. 3.2.2,
    read as the parameter error at the panels' ticks rather than at one instant)."""
    return max(estimate_error_ratio(results, numerator, denominator, true, t, signals) for t in times)


@metric("max_pairwise_estimate_error_ratio")
def max_pairwise_estimate_error_ratio(results: Mapping[str, Result], pairs: Sequence[Sequence[str]],
                                      true: Sequence[float], times: Sequence[float],
                                      signals: Signals = ("p1_hat", "p2_hat", "p3_hat", "p4_hat")) -> float:
    """The largest of max_estimate_error_ratio over (numerator, denominator) pairs: < 1 when, in every
    pair, the numerator's ||p^(t) - p|| is the smaller at every one of the fixed ``times`` (composite
    over direct at equal gains in figs. 10 and 11, sec. 3.2.2: "faster parameter convergence")."""
    return max(max_estimate_error_ratio(results, num, den, true, times, signals) for num, den in pairs)
