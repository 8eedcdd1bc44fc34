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
