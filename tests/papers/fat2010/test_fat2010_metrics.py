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


def test_fig5_and_fig8_metrics(results):
    from repro.papers.fat2010.metrics import max_of_minima, min_fraction_inside_each, relative_rms_error

    # b = -2 everywhere: inside [-3, -1] always, inside [0, 1] never; a = sin t inside [-1, 1] always
    assert min_fraction_inside_each(results, "run", ["a", "b"], [[-1.0, 1.0], [-3.0, -1.0]]) == 1.0
    assert min_fraction_inside_each(results, "run", ["a", "b"], [[-1.0, 1.0], [0.0, 1.0]]) == 0.0
    with pytest.raises(ValueError):
        min_fraction_inside_each(results, "run", ["a", "b"], [[-1.0, 1.0]])
    # min sin t on [0, 10] is about -1, min b = -2: the larger minimum is sin's
    assert max_of_minima(results, "run", ["a", "b"]) == pytest.approx(-1.0, abs=2e-3)
    assert max_of_minima(results, "run", ["a"], t_max=1.0) == pytest.approx(0.0)
    # an estimate at zero has relative error 1; the truth itself 0; half the truth 0.5
    data = results["run"].data.assign(zero=0.0, half=0.5 * results["run"].data["a"])
    res = {"run": Result("run", data)}
    assert relative_rms_error(res, "run", ["zero"], ["a"]) == pytest.approx(1.0)
    assert relative_rms_error(res, "run", ["a"], ["a"]) == 0.0
    assert relative_rms_error(res, "run", ["half", "zero"], ["a", "b"]) == pytest.approx(
        np.sqrt((np.mean((0.5 * data["a"]) ** 2) + 4.0) / (np.mean(data["a"] ** 2) + 4.0)))


def test_initial_vector_error(results):
    from repro.papers.fat2010.metrics import initial_vector_error

    # e_x(0) = 0.5, b(0) = -2
    assert initial_vector_error(results, "run", ["e_x", "b"], [0.5, -2.0]) == 0.0
    assert initial_vector_error(results, "run", ["e_x", "b"], [-0.5, 2.0]) == pytest.approx(4.0)
    assert initial_vector_error(results, "run", ["e_x", "b"], [-0.5, 2.0], magnitude=True) == 0.0
    assert initial_vector_error(results, "run", ["e_x", "b"], [0.4, 2.1], magnitude=True) == pytest.approx(0.1)


def test_rms_ratio(results):
    from repro.papers.fat2010.metrics import rms_ratio

    data = results["run"].data.assign(zero=0.0, half=0.5 * results["run"].data["a"])
    res = {"run": Result("run", data)}
    assert rms_ratio(res, "run", ["half"], ["a"]) == pytest.approx(0.5)
    assert rms_ratio(res, "run", ["zero"], ["a"]) == 0.0
    assert rms_ratio(res, "run", ["b", "half"], ["b", "a"], t_min=2.0) == pytest.approx(np.sqrt(
        (4.0 + np.mean((0.5 * data["a"][data["t"] >= 2.0]) ** 2)) / (4.0 + np.mean(data["a"][data["t"] >= 2.0] ** 2))))


def test_late_error_ratio_to_best():
    from repro.papers.fat2010.metrics import late_error_ratio_to_best
    t = np.linspace(0.0, 10.0, 101)
    runs = {name: Result(name, pd.DataFrame({"t": t, "e_x": level + 0.0 * t, "e_y": 0.0 * t}))
            for name, level in (("kd0.1", 0.03), ("kd1", 0.01), ("kd5", 0.02))}
    assert late_error_ratio_to_best(runs, ["kd0.1", "kd1", "kd5"], ["e_x", "e_y"], t_min=8.0) == pytest.approx(3.0)
    short = {**runs, "kd0.1": Result("kd0.1", pd.DataFrame({"t": t[:50], "e_x": t[:50], "e_y": t[:50]}))}
    with pytest.raises(ValueError, match="no samples"):
        late_error_ratio_to_best(short, ["kd0.1", "kd1"], ["e_x", "e_y"], t_min=8.0)
    with pytest.raises(ValueError):
        late_error_ratio_to_best(runs, ["kd0.1"], ["e_x"])
