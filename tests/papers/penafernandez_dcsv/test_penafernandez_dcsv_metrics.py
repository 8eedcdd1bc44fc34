"""Metrics of penafernandez_dcsv on hand-made Results."""

from __future__ import annotations

import pandas as pd
import pytest

from repro.metrics import MissingResult
from repro.papers.penafernandez_dcsv.metrics import scalar_ratio, scalar_scaled
from repro.results import Result


def _res(name: str, value: float, status: str = "ok") -> Result:
    return Result(name, pd.DataFrame({"t": [0.0]}), {"error_rms": value}, status)


def test_ratio_and_scaled() -> None:
    results = {"a": _res("a", 2.0), "b": _res("b", 8.0)}
    assert scalar_ratio(results, "a", "b", "error_rms") == pytest.approx(0.25)
    assert scalar_scaled(results, "b", "error_rms", scale=1000.0) == pytest.approx(8000.0)


def test_zero_denominator_and_missing_run() -> None:
    with pytest.raises(ValueError, match="zero"):
        scalar_ratio({"a": _res("a", 1.0), "b": _res("b", 0.0)}, "a", "b", "error_rms")
    with pytest.raises(MissingResult):
        scalar_ratio({"a": _res("a", 1.0), "b": _res("b", 1.0, "diverged")}, "a", "b", "error_rms")


def _run(name: str, qs: list[list[float]], qds: list[list[float]]) -> Result:
    cols: dict[str, list[float]] = {"t": [0.01 * k for k in range(len(qs))]}
    for i in range(7):
        cols[f"q{i + 1}"] = [q[i] for q in qs]
        cols[f"qd{i + 1}"] = [qd[i] for qd in qds]
    return Result(name, pd.DataFrame(cols), {}, "ok")


def test_printed_formula_is_zero_up_to_rounding() -> None:
    """The printed A(q) is a projector onto the complement of range(S_b) applied to S_b: zero for an
    invertible J_b, so in floating point only rounding is left (far below the rates); NaN at q = 0."""
    import numpy as np

    from repro.papers.penafernandez_dcsv.metrics import printed_constraint_violation
    from repro.models.ur5_flexible import UR5Flexible

    model = UR5Flexible()
    q = np.array([0.3, -0.8, 1.2, -0.5, 0.9, 0.4, 0.3])  # cond(J_b) moderate
    qd = np.array([0.5, -0.2, 0.7, 0.1, -0.3, 0.2, 0.5])
    assert printed_constraint_violation(model, q, qd) < 1e-12
    assert np.isnan(printed_constraint_violation(model, np.zeros(7), qd))  # J_b singular at q = 0
    # not yet measurably away from it: cond(J_b) ~ 1e17 > 1/eps, left out too
    assert np.isnan(printed_constraint_violation(model, np.array([0, 0, 1e-18, 0, -5e-19, 0, 0.0]), qd))


def test_printed_violation_series_marks_singular_samples_and_grows_with_cond() -> None:
    import numpy as np

    from repro.papers.penafernandez_dcsv.metrics import printed_violation_series

    regular = [0.3, -0.8, 1.2, -0.5, 0.9, 0.4, 0.3]
    rates = [0.5, -0.2, 0.7, 0.1, -0.3, 0.2, 0.5]
    v = printed_violation_series(_run("a", [[0.0] * 7, regular], [rates, rates]))
    assert np.isnan(v[0]) and 0.0 <= v[1] < 1e-12
    near = [0.3, -0.8, 1e-6, -0.5, 0.9, 0.4, 0.3]  # elbow almost stretched: cond(J_b) ~ 1e6
    near_value = printed_violation_series(_run("c", [near], [rates]))[0]
    assert near_value > 1e3 * max(v[1], 1e-300)  # the rounding grows with cond(J_b)


def test_printed_violation_reads_the_stored_precision() -> None:
    """The same values from a Result in memory and from its copy with 10 significant digits."""
    from repro.papers.penafernandez_dcsv.metrics import printed_violation_series

    q = [0.3, -0.8, 1e-4 + 1.234567890123e-13, -0.5, 0.9, 0.4, 0.3]
    rates = [0.5, -0.2, 0.7, 0.1, -0.3, 0.2, 0.5]
    stored = [float(f"{v:.10g}") for v in q]
    a = printed_violation_series(_run("a", [q], [rates]))
    b = printed_violation_series(_run("b", [stored], [rates]))
    assert a[0] == b[0]
