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
