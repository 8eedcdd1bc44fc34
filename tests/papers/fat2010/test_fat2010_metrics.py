"""Metrics of fat2010 on hand-made results with known answers."""

import numpy as np
import pandas as pd
import pytest

from repro.metrics.common import (initial_value, max_abs_each, signal_max, signal_min,
                                  signal_range_fraction_inside)
from repro.papers.fat2010.metrics import settling_time_norm as settling_time
from repro.results import Result


@pytest.fixture()
def results():
    t = np.linspace(0.0, 10.0, 101)
    e = 0.5 * np.exp(-t)  # below 0.01 from t > ln(50) = 3.912 s
    data = pd.DataFrame({"t": t, "e_x": e, "e_y": 0.0 * t, "a": np.sin(t), "b": -2.0 + 0.0 * t})
    return {"run": Result("run", data)}


def test_settling_time(results):
    assert settling_time(results, "run", threshold=0.01) == pytest.approx(4.0)
    assert settling_time(results, "run", threshold=1.0) == 0.0
    assert settling_time(results, "run", threshold=1e-9) == float("inf")


def test_ranges_and_values(results):
    assert max_abs_each(results, "run", ["a", "b"]) == 2.0
    assert max_abs_each(results, "run", ["e_x"], t_min=5.0) == pytest.approx(0.5 * np.exp(-5.0))
    assert signal_min(results, "run", "a") == pytest.approx(-1.0, abs=2e-3)
    assert signal_max(results, "run", "a") == pytest.approx(1.0, abs=2e-3)
    assert initial_value(results, "run", "e_x") == 0.5
    assert signal_range_fraction_inside(results, "run", "a", 0.0, 2.0) == pytest.approx(
        np.mean(np.sin(np.linspace(0.0, 10.0, 101)) >= 0.0))
