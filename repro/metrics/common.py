"""Metrics that apply to any time-series Result (windows, maxima, ratios, path geometry)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from repro.metrics import Experiment, Experiments, MissingResult, Scalar, Signal, Signals, metric, need
from repro.results import Result


def window(res: Result, t_min: float | None = None, t_max: float | None = None) -> np.ndarray:
    """Boolean mask of the samples with t_min <= t <= t_max."""
    t = res.data["t"].to_numpy()
    mask = np.ones_like(t, dtype=bool)
    if t_min is not None:
        mask &= t >= t_min
    if t_max is not None:
        mask &= t <= t_max
    if not mask.any():
        raise ValueError(f"no samples of {res.experiment!r} in [{t_min}, {t_max}]")
    return mask


def norm_of(res: Result, signals: Sequence[str]) -> np.ndarray:
    """Euclidean norm over the named columns, per sample."""
    return np.sqrt(sum(res.data[s].to_numpy() ** 2 for s in signals))


@metric("max_abs")
def max_abs(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
            t_min: float | None = None, t_max: float | None = None, scale: float = 1.0) -> float:
    """max over the window of the norm of ``signals`` (times ``scale``)."""
    res = need(results, experiment)
    return scale * float(np.max(norm_of(res, signals)[window(res, t_min, t_max)]))


@metric("ratio_of_max_abs")
def ratio_of_max_abs(results: Mapping[str, Result], numerator: Experiment, denominator: Experiment,
                     signals: Signals, t_min: float | None = None,
                     t_max: float | None = None) -> float:
    """max|signals| of one experiment over that of another, on the same window."""
    return (max_abs(results, numerator, signals, t_min, t_max)
            / max_abs(results, denominator, signals, t_min, t_max))


@metric("decay_ratio")
def decay_ratio(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
                early: Sequence[float], late: Sequence[float]) -> float:
    """max|signals| in the late window over max|signals| in the early window (< 1: decaying)."""
    return (max_abs(results, experiment, signals, late[0], late[1])
            / max_abs(results, experiment, signals, early[0], early[1]))


def _distances(res: Result, point: Sequence[float], x: str, y: str, t_min: float | None,
               t_max: float | None) -> tuple[np.ndarray, np.ndarray]:
    """Times and distances of the path (x, y) to ``point`` in the window."""
    mask = window(res, t_min, t_max)
    dist = np.hypot(res.data[x].to_numpy() - point[0], res.data[y].to_numpy() - point[1])
    return res.data["t"].to_numpy()[mask], dist[mask]


@metric("closest_approach_time")
def closest_approach_time(results: Mapping[str, Result], experiment: Experiment, point: Sequence[float],
                          x: Signal = "x", y: Signal = "y", t_min: float | None = None,
                          t_max: float | None = None) -> float:
    """Time [s] at which the path (x, y) comes closest to ``point`` in the window."""
    t, dist = _distances(need(results, experiment), point, x, y, t_min, t_max)
    return float(t[np.argmin(dist)])


@metric("closest_approach_distance")
def closest_approach_distance(results: Mapping[str, Result], experiment: Experiment, point: Sequence[float],
                              x: Signal = "x", y: Signal = "y", t_min: float | None = None,
                              t_max: float | None = None) -> float:
    """Smallest distance [m] of the path (x, y) to ``point`` in the window."""
    _, dist = _distances(need(results, experiment), point, x, y, t_min, t_max)
    return float(np.min(dist))


def fit_circle(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """Least-squares (Kasa) circle through the points: centre (a, b) and radius R."""
    A = np.column_stack([2.0 * x, 2.0 * y, np.ones_like(x)])
    sol, *_ = np.linalg.lstsq(A, x**2 + y**2, rcond=None)
    a, b, c = sol
    return float(a), float(b), float(np.sqrt(c + a * a + b * b))


@metric("circle_fit")
def circle_fit(results: Mapping[str, Result], experiment: Experiment, quantity: str, x: Signal = "x",
               y: Signal = "y", t_min: float | None = None, t_max: float | None = None) -> float:
    """Centre ``center_x``/``center_y`` [m] or ``radius`` [m] of the circle fitted to the path."""
    res = need(results, experiment)
    mask = window(res, t_min, t_max)
    a, b, radius = fit_circle(res.data[x].to_numpy()[mask], res.data[y].to_numpy()[mask])
    values = {"center_x": a, "center_y": b, "radius": radius}
    if quantity not in values:
        raise ValueError(f"circle_fit quantity must be one of {sorted(values)}, got {quantity!r}")
    return values[quantity]


@metric("max_abs_each")
def max_abs_each(results: Mapping[str, Result], experiment: Experiment, signals: Signals,
                 t_min: float | None = None, t_max: float | None = None) -> float:
    """max over the window and over the named columns of |signal| (each column separately)."""
    res = need(results, experiment)
    mask = window(res, t_min, t_max)
    return float(np.max(np.abs(res.data[list(signals)].to_numpy()[mask])))


@metric("signal_range_fraction_inside")
def signal_range_fraction_inside(results: Mapping[str, Result], experiment: Experiment, signal: Signal,
                                 low: float, high: float) -> float:
    """Fraction of the samples of ``signal`` inside [low, high] (1: the printed axis range bounds it)."""
    v = need(results, experiment).data[signal].to_numpy()
    return float(np.mean((v >= low) & (v <= high)))


@metric("signal_min")
def signal_min(results: Mapping[str, Result], experiment: Experiment, signal: Signal) -> float:
    """Minimum of a column."""
    return float(np.min(need(results, experiment).data[signal].to_numpy()))


@metric("signal_max")
def signal_max(results: Mapping[str, Result], experiment: Experiment, signal: Signal) -> float:
    """Maximum of a column."""
    return float(np.max(need(results, experiment).data[signal].to_numpy()))


@metric("initial_value")
def initial_value(results: Mapping[str, Result], experiment: Experiment, signal: Signal) -> float:
    """Value of a column at the first sample."""
    return float(need(results, experiment).data[signal].to_numpy()[0])


@metric("rms_difference")
def rms_difference(results: Mapping[str, Result], a: Experiment, b: Experiment, signals: Signals,
                   t_min: float | None = None, t_max: float | None = None) -> float:
    """RMS over the window of the difference of ``signals`` between two experiments (same times)."""
    ra, rb = need(results, a), need(results, b)
    ma, mb = window(ra, t_min, t_max), window(rb, t_min, t_max)
    n = min(ma.sum(), mb.sum())
    diff = [ra.data[s].to_numpy()[ma][:n] - rb.data[s].to_numpy()[mb][:n] for s in signals]
    return float(np.sqrt(np.mean(sum(d**2 for d in diff))))


@metric("scalar")
def scalar(results: Mapping[str, Result], experiment: Experiment, name: Scalar, index: int | None = None) -> float:
    """A stored scalar of a Result (an entry of it when it is a list)."""
    value = need(results, experiment).scalars[name]
    return float(value[index] if index is not None else value)


@metric("error_ratio")
def error_ratio(results: Mapping[str, Result], experiment: Experiment, numerator: Signals,
                denominator: Signals, t_min: float | None = None,
                t_max: float | None = None) -> float:
    """max|numerator signals| over max|denominator signals| in one experiment's window."""
    return (max_abs(results, experiment, numerator, t_min, t_max)
            / max_abs(results, experiment, denominator, t_min, t_max))


@metric("max_error_ratio")
def max_error_ratio(results: Mapping[str, Result], experiments: Experiments, numerator: Signals,
                    denominator: Signals, t_min: float | None = None,
                    t_max: float | None = None) -> float:
    """The largest ``error_ratio`` over several experiments (one statement made of several runs, e.g.
    "again y is tracked while x is not": it holds only if it holds for each)."""
    return max(error_ratio(results, e, numerator, denominator, t_min, t_max) for e in experiments)


@metric("diverged")
def diverged(results: Mapping[str, Result], experiment: Experiment) -> float:
    """1.0 when ``experiment`` diverged (a state past the integrator's bound, NaN or inf), 0.0 when it
    ran to its end; MissingResult when it is absent or failed for another reason."""
    res = results.get(experiment)
    if res is None:
        raise MissingResult(f"experiment {experiment!r} has no result")
    if res.status == "diverged":
        return 1.0
    if res.ok:
        return 0.0
    raise MissingResult(f"experiment {experiment!r} is {res.status}: {res.message}")
