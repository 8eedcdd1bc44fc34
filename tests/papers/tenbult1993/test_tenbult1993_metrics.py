"""Metrics of Tenbult (1993): settling time of the estimates and its ratio."""

import numpy as np
import pandas as pd
import pytest

from repro.metrics import MissingResult
from repro.papers.tenbult1993.metrics import final_mean, fraction_within, settling_time, settling_time_ratio
from repro.results import Result


def _res(name, tau):
    t = np.linspace(0.0, 50.0, 5001)
    p = {f"p{i}_hat": v * (1.0 - np.exp(-t / tau)) for i, v in zip(range(1, 5), (3.0, 3.0, 15.0, 5.0))}
    return Result(name, pd.DataFrame({"t": t, **p}), {}, "ok", "", 0.0, 50.0)


def test_settling_time_of_a_first_order_approach():
    """||p(t) - p(T)|| = ||p|| (e^{-t/tau} - e^{-T/tau}) stays below 5 % ||p(T)|| after ~tau ln 20."""
    res = {"a": _res("a", 2.0), "b": _res("b", 4.0)}
    expected = -2.0 * np.log(0.05 * (1 - np.exp(-25.0)) + np.exp(-25.0))
    assert settling_time(res, "a") == pytest.approx(expected, abs=0.011)
    assert settling_time_ratio(res, "a", "b") == pytest.approx(0.5, rel=0.01)
    assert final_mean(res, "a", ["p3_hat", "p4_hat"], t_min=40.0) == pytest.approx(20.0, rel=1e-6)


def test_settling_time_to_the_true_values():
    res = {"a": _res("a", 2.0)}
    assert settling_time(res, "a", true=[3.0, 3.0, 15.0, 5.0]) == pytest.approx(2.0 * np.log(20.0), abs=0.011)
    assert settling_time(res, "a", true=[30.0, 3.0, 15.0, 5.0]) == pytest.approx(50.0)  # never within


def test_fraction_within_counts_diverged_runs_as_outside():
    t = np.linspace(0.0, 1.0, 11)
    def run(name, amp, status="ok"):
        return Result(name, pd.DataFrame({"t": t, "e_s": amp * np.sin(t), "e_e": amp * np.cos(t)}), {},
                      status, "", 0.0, 1.0)
    res = {"a": run("a", 0.01), "b": run("b", 0.05), "c": run("c", 0.01, "diverged"), "d": run("d", 0.03)}
    assert fraction_within(res, ["a", "b", "c", "d"], ["e_s", "e_e"], 0.04) == pytest.approx(0.5)
    assert fraction_within(res, ["a"], ["e_s", "e_e"], 0.01 + 1e-12) == 1.0  # the norm, not each signal
    with pytest.raises(MissingResult):
        fraction_within(res, ["a", "x"], ["e_s", "e_e"], 0.04)


def test_tail_metrics_read_the_last_seconds_whatever_the_run_length():
    from repro.papers.tenbult1993.metrics import tail_mean, tail_relative_error
    short = _res("a", 2.0)
    t = short.data["t"].to_numpy()
    assert tail_mean({"a": short}, "a", ["p3_hat", "p4_hat"], last=5.0) == pytest.approx(
        np.mean(20.0 * (1.0 - np.exp(-t[t >= 45.0] / 2.0))))
    ramp = Result("r", pd.DataFrame({"t": t, "p4_hat": t / 10.0}), {}, "ok", "", 0.0, 50.0)
    # mean of t/10 over 40..50 s is 4.5: 10 % below p4 = 5
    assert tail_relative_error({"r": ramp}, "r", "p4_hat", 5.0, last=10.0) == pytest.approx(0.1, rel=1e-3)


def test_max_abs_spread_and_peak_abs():
    from repro.papers.tenbult1993.metrics import max_abs_spread, peak_abs
    t = np.linspace(0.0, 50.0, 501)
    def run(name, amp):
        return Result(name, pd.DataFrame({"t": t, "e_s": amp * np.sin(t), "e_e": amp * np.cos(t),
                                          "p4_hat": -amp * t}), {}, "ok", "", 0.0, 50.0)
    res = {"a": run("a", 1e-3), "b": run("b", 4e-3), "c": run("c", 2e-3)}
    assert max_abs_spread(res, ["a", "b", "c"], ["e_s", "e_e"], t_min=40.0) == pytest.approx(4.0, rel=1e-6)
    assert max_abs_spread(res, ["a"], ["e_s", "e_e"]) == pytest.approx(1.0)
    assert peak_abs(res, "b", ["e_s", "p4_hat"]) == pytest.approx(0.2, rel=1e-6)  # |-4e-3 * 50|
    assert peak_abs(res, "b", ["e_s"], t_max=1.0) == pytest.approx(4e-3 * np.sin(1.0), rel=1e-6)  # t = 1 is a sample


def test_max_estimate_variation_ratio_is_the_worst_pair():
    from repro.papers.tenbult1993.metrics import estimate_variation_ratio, max_estimate_variation_ratio
    res = {"a": _res("a", 2.0), "b": _res("b", 4.0), "c": _res("c", 8.0)}
    # each run's estimates rise monotonically from 0 towards p: total variation = sum_i p_i (1 - e^{-50/tau})
    pairs = [["a", "b"], ["b", "c"]]
    expected = max(estimate_variation_ratio(res, "a", "b"), estimate_variation_ratio(res, "b", "c"))
    assert max_estimate_variation_ratio(res, pairs) == pytest.approx(expected)
    tv = lambda tau: 26.0 * (1.0 - np.exp(-50.0 / tau))
    assert max_estimate_variation_ratio(res, pairs) == pytest.approx(tv(4.0) / tv(8.0), rel=1e-9)


def test_max_estimate_error_ratio_over_fixed_times():
    from repro.papers.tenbult1993.metrics import max_estimate_error_ratio
    res = {"a": _res("a", 2.0), "b": _res("b", 4.0)}
    true = [3.0, 3.0, 15.0, 5.0]
    # ||p^(t) - p|| = ||p|| e^{-t/tau}: the ratio e^{-t/2} / e^{-t/4} = e^{-t/4} is largest at the first time
    assert max_estimate_error_ratio(res, "a", "b", true, [10.0, 20.0]) == pytest.approx(np.exp(-2.5), rel=1e-6)
    assert max_estimate_error_ratio(res, "b", "a", true, [10.0, 20.0]) == pytest.approx(np.exp(5.0), rel=1e-6)


def test_max_pairwise_estimate_error_ratio_is_the_worst_pair_and_time():
    from repro.papers.tenbult1993.metrics import max_pairwise_estimate_error_ratio
    res = {"a": _res("a", 2.0), "b": _res("b", 4.0), "c": _res("c", 8.0)}
    true = [3.0, 3.0, 15.0, 5.0]
    # ratio e^{-t/tau_a + t/tau_b}: a/b gives e^{-t/4}, b/c gives e^{-t/8}; the worst is b/c at t = 10
    got = max_pairwise_estimate_error_ratio(res, [["a", "b"], ["b", "c"]], true, [10.0, 20.0])
    assert got == pytest.approx(np.exp(-10.0 / 8.0), rel=1e-6)
    assert max_pairwise_estimate_error_ratio(res, [["a", "a"]], true, [10.0]) == pytest.approx(1.0)
