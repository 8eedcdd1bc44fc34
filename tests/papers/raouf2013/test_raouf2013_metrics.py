"""raouf2013 metrics."""

from __future__ import annotations

import pandas as pd
import pytest

from repro.metrics import MissingResult
from repro.papers.raouf2013.metrics import scalar_gap
from repro.results import Result


def test_scalar_gap() -> None:
    res = Result("stability", pd.DataFrame({"t": [0.0]}), {"a": 0.93, "b": 0.92})
    assert scalar_gap({"stability": res}, experiment="stability", a="a", b="b") == pytest.approx(0.01)
    assert scalar_gap({"stability": res}, experiment="stability", a="b", b="a") == pytest.approx(0.01)
    bad = Result("stability", pd.DataFrame({"t": [0.0]}), {}, status="diverged")
    with pytest.raises(MissingResult):
        scalar_gap({"stability": bad}, experiment="stability", a="a", b="b")
