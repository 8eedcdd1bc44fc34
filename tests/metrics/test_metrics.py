"""Tests for repro.metrics: hand-built Results with known answers."""

from __future__ import annotations

import inspect
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from numpy.testing import assert_allclose

from repro.metrics import MissingResult, compute, need, registry
from repro.metrics.common import (
    circle_fit,
    closest_approach_distance,
    closest_approach_time,
    decay_ratio,
    error_ratio,
    fit_circle,
    max_abs,
    norm_of,
    ratio_of_max_abs,
    rms_difference,
    scalar,
    window,
)
from repro.papers.veldpaus1996.metrics import (
    error_ratio_negative_positive_x,
    floquet_max_distance_from_one,
    floquet_max_modulus_deviation,
)
from repro.results import Result

ROOT = Path(__file__).resolve().parents[2]
CLAIMS = ROOT / "papers" / "veldpaus1996" / "claims.yaml"
DT = 0.01


def make(experiment: str, t: np.ndarray, **columns: np.ndarray) -> Result:
    """A Result with a ``t`` column and the given series; missing standard columns are zero."""
    data = {"t": t}
    for name in ("x", "y", "x_d", "y_d", "e_x", "e_y"):
        data[name] = columns.pop(name, np.zeros_like(t))
    data.update(columns)
    return Result(experiment, pd.DataFrame(data))


def grid(t0: float, t1: float, dt: float = DT) -> np.ndarray:
    """Sample times t0, t0 + dt, ..., t1."""
    n = int(round((t1 - t0) / dt))
    return t0 + dt * np.arange(n + 1)


# --------------------------------------------------------------------------------------------------
# Circle fit
# --------------------------------------------------------------------------------------------------


def test_fit_circle_exact() -> None:
    """Points on a circle give its centre and radius to round-off."""
    phi = np.linspace(0.0, 2.0 * np.pi, 200, endpoint=False)
    a, b, r = fit_circle(0.075 + 0.1 * np.cos(phi), -0.02 + 0.1 * np.sin(phi))
    assert_allclose([a, b, r], [0.075, -0.02, 0.1], rtol=0, atol=1e-12)


def test_fit_circle_exact_arc() -> None:
    """A quarter arc is enough for an exact circle."""
    phi = np.linspace(0.0, 0.5 * np.pi, 50)
    a, b, r = fit_circle(1.0 + 2.0 * np.cos(phi), 3.0 + 2.0 * np.sin(phi))
    assert_allclose([a, b, r], [1.0, 3.0, 2.0], rtol=0, atol=1e-10)


def test_fit_circle_noisy() -> None:
    """With sigma = 1e-3 noise on 2000 points of a full circle the fit is within 2e-4 of the truth."""
    rng = np.random.default_rng(1996)
    phi = rng.uniform(0.0, 2.0 * np.pi, 2000)
    x = 0.075 + 0.1 * np.cos(phi) + rng.normal(0.0, 1e-3, phi.size)
    y = 0.0 + 0.1 * np.sin(phi) + rng.normal(0.0, 1e-3, phi.size)
    a, b, r = fit_circle(x, y)
    assert_allclose([a, b, r], [0.075, 0.0, 0.1], rtol=0, atol=2e-4)


def circle_result() -> Result:
    """A path on a line until t = 4, then on the circle centre (0.075, 0), radius 0.1 (period 2 s)."""
    t = grid(0.0, 10.0)
    x = np.where(t < 4.0, -0.5 + 0.1 * t, 0.075 + 0.1 * np.cos(np.pi * t))
    y = np.where(t < 4.0, 0.3, 0.1 * np.sin(np.pi * t))
    return make("fig4", t, x=x, y=y)


@pytest.mark.parametrize("quantity, expected", [("radius", 0.1), ("center_x", 0.075), ("center_y", 0.0)])
def test_circle_fit_metric_uses_window(quantity: str, expected: float) -> None:
    """circle_fit over t >= 4 ignores the straight approach before it."""
    results = {"fig4": circle_result()}
    value = circle_fit(results, "fig4", quantity, t_min=4.0)
    assert_allclose(value, expected, rtol=0, atol=1e-10)


def test_circle_fit_without_window_is_spoiled() -> None:
    """Including the straight part changes the fit (the window matters)."""
    value = circle_fit({"fig4": circle_result()}, "fig4", "radius")
    assert abs(value - 0.1) > 1e-3


def test_circle_fit_bad_quantity() -> None:
    """An unknown quantity is a ValueError naming the choices."""
    with pytest.raises(ValueError, match="radius"):
        circle_fit({"fig4": circle_result()}, "fig4", "diameter")


# --------------------------------------------------------------------------------------------------
# Closest approach
# --------------------------------------------------------------------------------------------------


def line_result(t_c: float = 3.0, d: float = 0.004) -> Result:
    """A straight line x = -0.1 + 0.2 (t - t_c), y = d: passes (-0.1, 0) at distance d at t = t_c."""
    t = grid(0.0, 6.0)
    return make("fig4", t, x=-0.1 + 0.2 * (t - t_c), y=np.full_like(t, d))


def test_closest_approach_time_and_distance() -> None:
    """The closest point of a line to (-0.1, 0) is at t_c, distance d."""
    results = {"fig4": line_result()}
    assert_allclose(closest_approach_time(results, "fig4", [-0.1, 0.0], t_min=2.0, t_max=4.0),
                    3.0, rtol=0, atol=1e-9)
    assert_allclose(closest_approach_distance(results, "fig4", [-0.1, 0.0], t_min=2.0, t_max=4.0),
                    0.004, rtol=0, atol=1e-12)


def test_closest_approach_respects_window() -> None:
    """With the window ending at t = 2.5 the closest sample is the window's last one."""
    results = {"fig4": line_result()}
    t = closest_approach_time(results, "fig4", [-0.1, 0.0], t_min=1.0, t_max=2.5)
    d = closest_approach_distance(results, "fig4", [-0.1, 0.0], t_min=1.0, t_max=2.5)
    assert_allclose(t, 2.5, rtol=0, atol=1e-9)
    assert_allclose(d, np.hypot(0.2 * 0.5, 0.004), rtol=1e-9)


def test_closest_approach_other_columns() -> None:
    """x / y arguments select the columns used as the path."""
    t = grid(0.0, 4.0)
    res = make("e", t, x_d=t - 1.0, y_d=np.zeros_like(t))
    assert_allclose(closest_approach_time({"e": res}, "e", [0.0, 0.0], x="x_d", y="y_d"),
                    1.0, rtol=0, atol=1e-9)


# --------------------------------------------------------------------------------------------------
# Maxima, ratios, windows
# --------------------------------------------------------------------------------------------------


def ramp_result(name: str = "fig3") -> Result:
    """e_x = 3 t, e_y = 4 t on 0..10: the norm is 5 t."""
    t = grid(0.0, 10.0)
    return make(name, t, e_x=3.0 * t, e_y=4.0 * t)


def test_window_mask() -> None:
    """window() keeps t_min <= t <= t_max; an empty window is a ValueError."""
    res = ramp_result()
    mask = window(res, 2.0, 3.0)
    t = res.data["t"].to_numpy()
    assert_allclose(t[mask][[0, -1]], [2.0, 3.0], rtol=0, atol=1e-12)
    assert mask.sum() == 101
    assert window(res).all()
    with pytest.raises(ValueError, match="no samples"):
        window(res, 20.0, 30.0)


def test_norm_of() -> None:
    """norm_of is the Euclidean norm across the named columns."""
    assert_allclose(norm_of(ramp_result(), ["e_x", "e_y"]), 5.0 * grid(0.0, 10.0), rtol=1e-12, atol=0)


@pytest.mark.parametrize("t_min, t_max, expected", [
    (None, None, 50.0), (None, 3.0, 15.0), (2.0, 4.0, 20.0), (7.5, None, 50.0), (0.0, 0.0, 0.0),
])
def test_max_abs_windows(t_min: float | None, t_max: float | None, expected: float) -> None:
    """max of |(e_x, e_y)| = 5 t over the window is 5 t_max."""
    value = max_abs({"fig3": ramp_result()}, "fig3", ["e_x", "e_y"], t_min, t_max)
    assert_allclose(value, expected, rtol=1e-12, atol=1e-12)


def test_max_abs_scale_and_sign() -> None:
    """max_abs takes absolute values and multiplies by scale (e.g. m -> mm)."""
    t = grid(0.0, 2.0)
    res = make("e", t, e_x=-0.005 * np.sin(np.pi * t))
    assert_allclose(max_abs({"e": res}, "e", ["e_x"], scale=1000.0), 5.0, rtol=1e-9)


def test_decay_ratio_exponential() -> None:
    """For e^{-lambda t} the ratio is e^{-lambda (t_late - t_early)} (maxima at the window starts)."""
    lam = 0.3
    t = grid(0.0, 20.0)
    res = make("fig7", t, e_x=0.6 * np.exp(-lam * t), e_y=0.8 * np.exp(-lam * t))
    value = decay_ratio({"fig7": res}, "fig7", ["e_x", "e_y"], early=[2.0, 4.0], late=[6.0, 8.0])
    assert_allclose(value, np.exp(-lam * 4.0), rtol=1e-9)


def test_decay_ratio_periodic_is_one() -> None:
    """A periodic error whose windows each hold a full period has ratio 1."""
    t = grid(0.0, 8.0, 0.001)
    res = make("fig3", t, e_x=np.sin(np.pi * t + 0.3))
    value = decay_ratio({"fig3": res}, "fig3", ["e_x"], early=[2.0, 4.0], late=[6.0, 8.0])
    assert_allclose(value, 1.0, rtol=1e-6)


def test_ratio_of_max_abs() -> None:
    """Two experiments whose errors differ by a factor 2.5 give ratio 2.5."""
    a, b = ramp_result("fig5"), ramp_result("fig3")
    a.data[["e_x", "e_y"]] *= 2.5
    value = ratio_of_max_abs({"fig5": a, "fig3": b}, "fig5", "fig3", ["e_x", "e_y"], t_min=2.0)
    assert_allclose(value, 2.5, rtol=1e-12)


def test_error_ratio() -> None:
    """max|e_y| / max|e_x| within one experiment's window."""
    t = grid(0.0, 10.0)
    e_x = 0.01 * np.cos(t)
    e_y = np.where(t < 4.0, 1.0, 0.001 * np.sin(t))  # large transient before t = 4
    res = make("fig6", t, e_x=e_x, e_y=e_y)
    value = error_ratio({"fig6": res}, "fig6", ["e_y"], ["e_x"], t_min=4.0)
    assert_allclose(value, 0.1, rtol=1e-3)


def test_rms_difference() -> None:
    """Constant offsets (0.003, 0.004) in (x, y) have an RMS difference of 0.005."""
    t = grid(0.0, 5.0)
    a = make("fig6", t, x=np.cos(t) + 0.003, y=np.sin(t) + 0.004)
    b = make("fig4", t, x=np.cos(t), y=np.sin(t))
    results = {"fig6": a, "fig4": b}
    assert_allclose(rms_difference(results, "fig6", "fig4", ["x", "y"]), 0.005, rtol=1e-9)
    assert_allclose(rms_difference(results, "fig6", "fig4", ["x"]), 0.003, rtol=1e-9)


def test_scalar() -> None:
    """scalar reads a stored number or an entry of a stored list."""
    res = Result("floquet", pd.DataFrame({"t": [0.0]}), {"period": 2.0, "mu": [0.5, 1.5]})
    assert scalar({"floquet": res}, "floquet", "period") == 2.0
    assert scalar({"floquet": res}, "floquet", "mu", index=1) == 1.5


# --------------------------------------------------------------------------------------------------
# Veldpaus (1996) metrics
# --------------------------------------------------------------------------------------------------


def test_error_ratio_negative_positive_x() -> None:
    """Error 3 mm where x_d < 0 and 1 mm where x_d > 0 (after a large transient before t_min): ratio 3."""
    t = grid(0.0, 8.0)
    x_d = 0.1 * np.cos(np.pi * t)
    amp = np.where(x_d < 0, 0.003, 0.001)
    e_x = amp * np.abs(np.sin(2.0 * np.pi * t)) * 0.6
    e_y = amp * np.abs(np.sin(2.0 * np.pi * t)) * 0.8
    e_x = np.where((t < 2.0) & (x_d > 0), 1.0, e_x)  # transient at x_d > 0, excluded by t_min
    res = make("fig3", t, x_d=x_d, e_x=e_x, e_y=e_y)
    value = error_ratio_negative_positive_x({"fig3": res}, "fig3", t_min=2.0)
    assert_allclose(value, 3.0, rtol=1e-2)
    # without the window the transient at x_d > 0 dominates: ratio 0.003 / 1
    assert error_ratio_negative_positive_x({"fig3": res}, "fig3") < 0.01


def test_floquet_max_distance_from_one() -> None:
    """max |mu - 1| for mu = 1, 0.98 + 0.02 i, 1.01 is 0.02 sqrt 2."""
    res = Result("floquet", pd.DataFrame({"t": [0.0]}),
                 {"multipliers_re": [1.0, 0.98, 1.01], "multipliers_im": [0.0, 0.02, 0.0]})
    assert_allclose(floquet_max_distance_from_one({"floquet": res}), 0.02 * np.sqrt(2.0), rtol=1e-12)


def test_floquet_max_modulus_deviation() -> None:
    """max | |mu| - 1 | over the stored moduli."""
    res = Result("floquet", pd.DataFrame({"t": [0.0]}), {"multipliers_abs": [1.0 + 1e-7, 0.999, 1.0]})
    assert_allclose(floquet_max_modulus_deviation({"floquet": res}), 1e-3, rtol=1e-9)


def test_floquet_on_unit_circle_is_zero_deviation() -> None:
    """Multipliers e^{+- i 0.3} are on the unit circle: modulus deviation 0, distance |e^{0.3i} - 1|."""
    mu = np.exp(1j * np.array([0.3, -0.3]))
    res = Result("floquet", pd.DataFrame({"t": [0.0]}),
                 {"multipliers_re": mu.real.tolist(), "multipliers_im": mu.imag.tolist(),
                  "multipliers_abs": np.abs(mu).tolist()})
    results = {"floquet": res}
    assert_allclose(floquet_max_modulus_deviation(results), 0.0, rtol=0, atol=1e-15)
    assert_allclose(floquet_max_distance_from_one(results), 2.0 * np.sin(0.15), rtol=1e-12)


# --------------------------------------------------------------------------------------------------
# need / compute / registry
# --------------------------------------------------------------------------------------------------


def test_need_returns_ok_result() -> None:
    """need() hands back a result that ran to its end."""
    res = ramp_result()
    assert need({"fig3": res}, "fig3") is res


def test_need_missing_raises() -> None:
    """An absent experiment is a MissingResult naming it."""
    with pytest.raises(MissingResult, match="fig3"):
        need({}, "fig3")


@pytest.mark.parametrize("status", ["diverged", "failed"])
def test_need_not_ok_raises(status: str) -> None:
    """A diverged or failed result is a MissingResult with its status and message."""
    res = Result("fig3", pd.DataFrame({"t": [0.0]}), status=status, message="boom at t = 1")
    with pytest.raises(MissingResult, match=f"{status}.*boom"):
        need({"fig3": res}, "fig3")


def test_metrics_raise_missing_result() -> None:
    """Metrics go through need(): a diverged experiment is not measured."""
    res = Result("fig3", ramp_result().data, status="diverged")
    with pytest.raises(MissingResult):
        max_abs({"fig3": res}, "fig3", ["e_x"])
    with pytest.raises(MissingResult):
        compute("max_abs", {}, {"experiment": "fig3", "signals": ["e_x"]})


def test_compute_by_name() -> None:
    """compute() looks the metric up and returns a float."""
    value = compute("max_abs", {"fig3": ramp_result()}, {"experiment": "fig3", "signals": ["e_x", "e_y"],
                                                         "t_max": 2.0})
    assert isinstance(value, float)
    assert_allclose(value, 10.0, rtol=1e-12)


def test_compute_unknown_metric_lists_known() -> None:
    """An unknown name is a KeyError listing the registered metrics."""
    with pytest.raises(KeyError) as info:
        compute("no_such_metric", {}, {})
    text = str(info.value)
    assert "no_such_metric" in text
    for name in ("max_abs", "decay_ratio", "circle_fit", "floquet_max_modulus_deviation"):
        assert name in text


def test_registry_has_every_claimed_metric() -> None:
    """Every metric named in claims.yaml is registered, and its arguments fit its signature."""
    metrics = registry()
    items = yaml.safe_load(CLAIMS.read_text())
    named = [item for item in items if item.get("metric")]
    assert named
    for item in named:
        assert item["metric"] in metrics, item["id"]
        inspect.signature(metrics[item["metric"]]).bind({}, **item.get("args", {}))


def test_registry_is_a_copy() -> None:
    """registry() returns a fresh dict: changing it does not change the registry."""
    metrics = registry()
    metrics.pop("max_abs")
    assert "max_abs" in registry()
