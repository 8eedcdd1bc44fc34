"""veldpaus1996 metrics added for issue 14 (and the generic ones they use: max_error_ratio, diverged)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from repro.metrics import MissingResult, compute
from repro.metrics.common import diverged, max_error_ratio
from repro.papers.veldpaus1996.metrics import input_fluctuation_quadrant_ratio
from repro.results import Result


def _circle_run(name: str = "fig5", burst: float = 0.0, burst_quadrant: tuple[int, int] = (1, -1)) -> Result:
    """A 4 s run on the circle x_d = 0.1 cos(pi t), y_d = 0.1 sin(pi t) with smooth inputs, plus an
    alternating burst of size ``burst`` on u1 where sign(x_d), sign(y_d) == ``burst_quadrant``."""
    t = np.arange(0.0, 4.0 + 1e-9, 0.01)
    xd, yd = 0.1 * np.cos(np.pi * t), 0.1 * np.sin(np.pi * t)
    u1 = 0.3 * np.sin(np.pi * t)
    u2 = 0.2 * np.cos(np.pi * t)
    inq = (np.sign(xd) == burst_quadrant[0]) & (np.sign(yd) == burst_quadrant[1])
    u1 = u1 + burst * inq * (-1.0) ** np.arange(len(t))
    data = pd.DataFrame({"t": t, "x_d": xd, "y_d": yd, "u1": u1, "u2": u2,
                         "e_x": 0.01 * np.cos(t), "e_y": 0.002 * np.sin(t)})
    return Result(name, data, {})


def test_input_fluctuation_quadrant_ratio_smooth_is_about_one() -> None:
    """Smooth inputs: the largest step is about the same in every quadrant (ratio near 1, not >> 1)."""
    value = input_fluctuation_quadrant_ratio({"fig5": _circle_run()}, experiment="fig5", t_min=0.0)
    assert 0.5 < value < 1.5


def test_input_fluctuation_quadrant_ratio_sees_a_burst_in_x_positive_y_negative() -> None:
    """A +-1 N m chatter in x > 0, y < 0 gives a large ratio; the same chatter elsewhere a small one."""
    inside = input_fluctuation_quadrant_ratio({"fig5": _circle_run(burst=1.0)}, experiment="fig5")
    elsewhere = input_fluctuation_quadrant_ratio({"fig5": _circle_run(burst=1.0, burst_quadrant=(-1, 1))},
                                                 experiment="fig5")
    assert inside > 50.0
    assert elsewhere < 0.05


def test_input_fluctuation_quadrant_ratio_window_without_quadrant_raises() -> None:
    """A window that never enters the quadrant cannot judge the claim."""
    res = _circle_run()
    short = Result("fig5", res.data[res.data.t <= 1.0].reset_index(drop=True), {})
    with pytest.raises(ValueError, match="x > 0, y < 0"):
        input_fluctuation_quadrant_ratio({"fig5": short}, experiment="fig5")


def test_max_error_ratio_is_the_worse_of_the_runs() -> None:
    """The statement holds for both runs only if it holds for the worse one."""
    a = _circle_run("fig4")
    b = Result("fig6", a.data.assign(e_y=3.0 * a.data.e_y), {})
    results = {"fig4": a, "fig6": b}
    one = max_error_ratio(results, experiments=["fig4"], numerator=["e_y"], denominator=["e_x"])
    both = max_error_ratio(results, experiments=["fig4", "fig6"], numerator=["e_y"], denominator=["e_x"])
    assert one == pytest.approx(0.2, rel=1e-3)
    assert both == pytest.approx(3.0 * one)
    assert compute("max_error_ratio", results, {"experiments": ["fig6", "fig4"], "numerator": ["e_y"],
                                                "denominator": ["e_x"]}) == pytest.approx(both)


def test_diverged() -> None:
    """1 for a diverged run, 0 for one that ran to its end; absent or failed runs do not judge."""
    ok = _circle_run("fig4_kp_x10")
    bad = Result("fig4_kp_x10", ok.data.iloc[:10], {}, status="diverged", message="t = 0.1 s: bound")
    assert diverged({"fig4_kp_x10": ok}, experiment="fig4_kp_x10") == 0.0
    assert diverged({"fig4_kp_x10": bad}, experiment="fig4_kp_x10") == 1.0
    with pytest.raises(MissingResult):
        diverged({}, experiment="fig4_kp_x10")
    failed = Result("fig4_kp_x10", ok.data.iloc[:1], {}, status="failed", message="boom")
    with pytest.raises(MissingResult):
        diverged({"fig4_kp_x10": failed}, experiment="fig4_kp_x10")
