"""Verdicts under alternative readings and the paper's integration check (repro/verdicts.py): a cell whose
status the check does not confirm is decided by the integration, and neither flips nor rescues a claim."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any, Mapping

import pytest

from repro import verdicts
from repro.claims import Claim
from repro.plan import Assumption, ClaimPlan, IntegrationCheck
from repro.verdicts import NOT_EVALUATED, assumption_table, counts, judge, settled

CLAIM = Claim(id="c", figure="fig1", statement="s", source="sec. 1", experiments=("e",), metric="m")


def _fake_evaluate(claim: Claim, results: Mapping[str, Any]) -> dict[str, Any]:
    """A result here is "status:value" (the verdict logic is under test, not a metric)."""
    status, value = results["e"].split(":")
    return {"status": status, "value": float(value)}


@pytest.fixture(autouse=True)
def fake_metrics(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(verdicts, "evaluate", _fake_evaluate)


def _plan(**cells: tuple[str, str | None]) -> ClaimPlan:
    """A claim on experiment e: the alternative "a/<name>" gives cells[name][0], and its run under the
    integration check cells[name][1] (None: the alternative is not checked)."""
    cp = ClaimPlan(CLAIM, {"e": "e"})
    for name, (_, checked) in cells.items():
        cp.alternatives[("a", name)] = {"e": f"e@{name}"}
        if checked is not None:
            cp.checked[("a", name)] = {"e": f"e@{name}+check"}
    return cp


def _results(base: str, **cells: tuple[str, str | None]) -> dict[str, str]:
    out = {"e": base}
    for name, (alt, checked) in cells.items():
        out[f"e@{name}"] = alt
        if checked is not None:
            out[f"e@{name}+check"] = checked
    return out


def test_a_rescue_counts_only_when_the_check_confirms_it() -> None:
    cells = {"settled": ("pass:1", "pass:1.1"), "decided": ("pass:2", "fail:9"), "plain": ("fail:3", None)}
    e = judge(_plan(**cells), _results("fail:0", **cells))
    assert e["rescued_by"] == ["a/settled"]
    assert e["integration_decided"] == ["a/decided"]
    assert e["depends_on"] == ["a"]
    assert e["alternatives"]["a/decided"]["integration_check"] == {"status": "fail", "value": 9.0}
    assert "integration_check" not in e["alternatives"]["a/plain"]
    assert not e["depends_on_complete"]  # a decided cell: the failure is not robust
    assert counts({"c": {**e, "kind": "reproduction"}}, 1).fail_depends == 1


def test_a_flip_only_the_integration_makes_is_not_a_dependence() -> None:
    cells = {"decided": ("fail:1", "pass:2")}
    e = judge(_plan(**cells), _results("pass:0", **cells))
    assert e["depends_on"] == [] and e["integration_decided"] == ["a/decided"] and e["rescued_by"] == []
    cells = {"settled": ("fail:1", "fail:2")}
    e = judge(_plan(**cells), _results("pass:0", **cells))
    assert e["depends_on"] == ["a"] and e["integration_decided"] == []


def test_a_failure_that_only_an_undecided_cell_might_rescue_is_not_robust() -> None:
    cells = {"decided": ("pass:1", "fail:2"), "settled": ("fail:1", "fail:1")}
    e = {**judge(_plan(**cells), _results("fail:0", **cells)), "kind": "reproduction"}
    c = counts({"c": e}, 1)
    assert (c.fail_robust, c.fail_depends, c.fail_unknown) == (0, 0, 1)
    cells = {"settled": ("fail:1", "fail:1")}
    e = {**judge(_plan(**cells), _results("fail:0", **cells)), "kind": "reproduction"}
    assert counts({"c": e}, 1).fail_robust == 1


def test_a_missing_checked_run_leaves_the_dependence_not_evaluated() -> None:
    cells = {"x": ("pass:1", "pass:1")}
    results = _results("pass:0", **cells)
    del results["e@x+check"]
    e = judge(_plan(**cells), results)
    assert e["depends_on"] == NOT_EVALUATED and not e["depends_on_complete"]


def test_settled_without_a_check_and_with_one() -> None:
    assert settled({"status": "pass", "value": 1.0})
    assert settled({"status": "pass", "value": 1.0, "integration_check": {"status": "pass", "value": 2.0}})
    assert not settled({"status": "pass", "value": 1.0, "integration_check": {"status": "fail", "value": 2.0}})


def test_the_assumption_table_lists_settled_flips_and_decided_cells_apart() -> None:
    cells = {"settled": ("fail:1", "fail:1"), "decided": ("fail:1", "pass:1")}
    entry = judge(_plan(**cells), _results("pass:0", **cells))
    assumption = Assumption("a", "text", "reading", "why", (("settled", ("x=1",)), ("decided", ("x=2",))))
    check = IntegrationCheck("tol", "tight", ("integrator.rtol=1e-7",))
    plan = SimpleNamespace(assumptions=(assumption,), judged={"c": None}, integration_check=check)
    table = assumption_table(plan, {"c": entry})  # type: ignore[arg-type]
    assert table["a"]["alternatives"] == {"settled": ["c"], "decided": []}
    assert table["a"]["integration_decided"] == {"settled": [], "decided": ["c"]}
    plan.integration_check = None
    assert "integration_decided" not in assumption_table(plan, {"c": entry})["a"]  # type: ignore[arg-type]
