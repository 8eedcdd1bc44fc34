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


def _run(name: str, e: list[float], diverged: float) -> Result:
    t = [0.01 * k for k in range(len(e))]
    return Result(name, pd.DataFrame({"t": t, "e_r1": e, "e_r2": [0.0] * len(e)}), {"diverged": diverged})


def test_tracking_lost_relative_to_the_reference_run() -> None:
    from repro.papers.raouf2013.metrics import tracking_lost
    ref = _run("ref", [0.0, 1e-3, -2e-3], 0.0)
    args = {"reference": "ref", "signals": ["e_r1", "e_r2"], "factor": 10.0}
    assert tracking_lost({"ref": ref, "a": _run("a", [0.0, 5e-3, -1.9e-2], 0.0)}, experiment="a", **args) == 0.0
    assert tracking_lost({"ref": ref, "a": _run("a", [0.0, 2e-3, -0.5], 0.0)}, experiment="a", **args) == 1.0
    # a run that left the divergence bound counts as lost even when its recorded samples are small
    assert tracking_lost({"ref": ref, "a": _run("a", [0.0, 1e-4], 1.0)}, experiment="a", **args) == 1.0
    # a faster motion raises the reference too: the same errors are then not a loss of tracking
    fast = _run("ref", [0.0, 0.06], 0.0)
    assert tracking_lost({"ref": fast, "a": _run("a", [0.0, 0.07], 0.0)}, experiment="a", **args) == 0.0


def test_tracking_bracket_needs_both_sides() -> None:
    from repro.papers.raouf2013.metrics import tracking_bracket
    ref = _run("ref", [0.0, 1e-3], 0.0)
    good, lost, diverged = _run("s", [0.0, 2e-3], 0.0), _run("u", [0.0, 0.3], 0.0), _run("u", [0.0], 1.0)
    args = {"stable": "s", "unstable": "u", "reference": "ref", "signals": ["e_r1"], "factor": 10.0}
    assert tracking_bracket({"ref": ref, "s": good, "u": diverged}, **args) == 1.0
    assert tracking_bracket({"ref": ref, "s": good, "u": lost}, **args) == 1.0
    assert tracking_bracket({"ref": ref, "s": good, "u": good}, **args) == 0.0       # both track: no bracket
    assert tracking_bracket({"ref": ref, "s": diverged, "u": diverged}, **args) == 0.0  # both lost
    failed = Result("u", pd.DataFrame({"t": [0.0]}), {}, status="failed")
    with pytest.raises(MissingResult):
        tracking_bracket({"ref": ref, "s": good, "u": failed}, **args)
