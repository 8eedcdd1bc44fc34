"""Tests for repro.claims: tolerances, loading claims.yaml, evaluating claims on hand-made Results."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest
import yaml
from numpy.testing import assert_allclose

from repro.claims import Claim, describe_tolerance, evaluate, load_claims, within
from repro.metrics import registry
from repro.results import Result

ROOT = Path(__file__).resolve().parents[1]
CLAIMS = ROOT / "papers" / "veldpaus1996" / "claims.yaml"


# --------------------------------------------------------------------------------------------------
# within / describe_tolerance
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("value, expected", [
    (5.0, True), (5.4, True), (4.6, True), (5.5, True), (4.5, True), (5.6, False), (4.4, False),
])
def test_within_abs(value: float, expected: bool) -> None:
    """abs: |value - paper| <= abs (boundary included)."""
    assert within(value, 5.0, {"abs": 0.5}) is expected


@pytest.mark.parametrize("value, paper, expected", [
    (7.4, 5.0, True), (2.6, 5.0, True), (7.6, 5.0, False), (2.4, 5.0, False),
    (-7.4, -5.0, True), (-7.6, -5.0, False), (0.0, 0.0, True), (1e-12, 0.0, False),
])
def test_within_rel(value: float, paper: float, expected: bool) -> None:
    """rel: |value - paper| <= rel |paper| (also for a negative paper value)."""
    assert within(value, paper, {"rel": 0.5}) is expected


@pytest.mark.parametrize("value, rng, expected", [
    (1.0, [0.8, 1.25], True), (0.8, [0.8, 1.25], True), (1.25, [0.8, 1.25], True),
    (0.79, [0.8, 1.25], False), (1.26, [0.8, 1.25], False),
    (1.0, [1.0, None], True), (1e12, [1.0, None], True), (0.999, [1.0, None], False),
    (-1e12, [None, 0.2], True), (0.2, [None, 0.2], True), (0.21, [None, 0.2], False),
    (123.0, [None, None], True),
])
def test_within_range(value: float, rng: list[float | None], expected: bool) -> None:
    """range [lo, hi] inclusive; None is an open end."""
    assert within(value, "> 1", {"range": rng}) is expected


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("tol", [{"abs": 1e9}, {"rel": 1e9}, {"range": [None, None]}, {"range": [1.0, None]},
                                 {"range": [None, 1.0]}])
def test_within_non_finite_fails(value: float, tol: dict[str, Any]) -> None:
    """A non-finite value never meets a tolerance, however wide."""
    assert within(value, 1.0, tol) is False


def test_within_numpy_value() -> None:
    """numpy floats work like Python floats (the result is truthy; it may be a numpy bool)."""
    assert bool(within(np.float64(1.1), 1.0, {"abs": 0.2})) is True
    assert bool(within(np.float64(1.3), 1.0, {"abs": 0.2})) is False


def test_within_without_tolerance_raises() -> None:
    """A tolerance with none of abs / rel / range is a ValueError."""
    with pytest.raises(ValueError, match="abs, rel or range"):
        within(1.0, 1.0, {})


@pytest.mark.parametrize("tol, text", [
    ({"abs": 0.25}, "± 0.25"),
    ({"rel": 0.1}, "± 10 %"),
    ({"rel": 0.5}, "± 50 %"),
    ({"range": [0.8, 1.25]}, "[0.8, 1.25]"),
    ({"range": [1.0, None]}, "[1.0, inf]"),
    ({"range": [None, 0.2]}, "[-inf, 0.2]"),
    ({}, ""),
])
def test_describe_tolerance(tol: dict[str, Any], text: str) -> None:
    """Short texts for the report tables."""
    assert describe_tolerance(tol) == text


# --------------------------------------------------------------------------------------------------
# load_claims
# --------------------------------------------------------------------------------------------------


def test_load_paper_claims() -> None:
    """claims.yaml loads; ids are unique; every claim is measurable or not-reproducible with a reason."""
    claims = load_claims(CLAIMS)
    assert len(claims) > 0
    assert len({c.id for c in claims}) == len(claims)
    metrics = registry()
    for c in claims:
        assert isinstance(c, Claim)
        if c.status == "not-reproducible":
            assert c.reason.strip(), c.id
        else:
            assert c.metric in metrics, c.id


def test_paper_claim_tolerances_are_usable() -> None:
    """Every measurable claim has an abs / rel / range tolerance, with a numeric paper value for abs / rel."""
    for c in load_claims(CLAIMS):
        if c.status == "not-reproducible":
            continue
        keys = set(c.tolerance) & {"abs", "rel", "range"}
        assert len(keys) == 1, c.id
        if "range" in keys:
            lo, hi = c.tolerance["range"]
            assert lo is None or hi is None or lo <= hi, c.id
        else:
            assert isinstance(c.paper, (int, float)), c.id
        # a finite value can be checked without error
        within(0.0, c.paper, c.tolerance)
        assert describe_tolerance(c.tolerance)


def test_paper_claim_experiments() -> None:
    """Claim.experiments are the ones claims.yaml names (signal lists are not experiments)."""
    by_id = {c.id: c for c in load_claims(CLAIMS)}
    assert by_id["fig3_error_max"].experiments == ("fig3",)
    assert by_id["fig5_rk_does_not_improve"].experiments == ("fig5", "fig3")
    assert by_id["fig6_like_fig4"].experiments == ("fig6", "fig4")
    assert by_id["fig4_y_over_x_error"].experiments == ("fig4", "fig6")


def claim_item(**overrides: Any) -> dict[str, Any]:
    """A valid claims.yaml entry."""
    item: dict[str, Any] = {"id": "c1", "figure": "fig3", "statement": "s", "source": "sec. 1",
                            "metric": "max_abs", "args": {"experiment": "fig3", "signals": ["e_x"]},
                            "paper": 1.0, "unit": "m", "tolerance": {"abs": 0.1}}
    item.update(overrides)
    return item


def write_claims(path: Path, items: list[dict[str, Any]]) -> Path:
    """Write items as a claims.yaml."""
    path.write_text(yaml.safe_dump(items, sort_keys=False))
    return path


def test_load_valid_temporary_file(tmp_path: Path) -> None:
    """A hand-written file loads field by field."""
    items = [claim_item(), claim_item(id="c2", metric=None, status="not-reproducible", reason="no data")]
    claims = load_claims(write_claims(tmp_path / "claims.yaml", items))
    assert [c.id for c in claims] == ["c1", "c2"]
    assert claims[0].tolerance == {"abs": 0.1} and claims[0].args["signals"] == ["e_x"]
    assert claims[1].status == "not-reproducible" and claims[1].reason == "no data"


def test_load_empty_file(tmp_path: Path) -> None:
    """An empty file has no claims."""
    (tmp_path / "claims.yaml").write_text("")
    assert load_claims(tmp_path / "claims.yaml") == []


@pytest.mark.parametrize("missing", ["id", "figure", "statement", "source"])
def test_load_missing_field(tmp_path: Path, missing: str) -> None:
    """A claim lacking a required field is a ValueError naming it."""
    item = claim_item()
    del item[missing]
    path = write_claims(tmp_path / "claims.yaml", [claim_item(id="ok"), item])
    with pytest.raises(ValueError, match=missing):
        load_claims(path)


def test_load_missing_metric(tmp_path: Path) -> None:
    """A claim without a metric that is not declared not-reproducible is a ValueError."""
    item = claim_item()
    del item["metric"]
    with pytest.raises(ValueError, match="metric"):
        load_claims(write_claims(tmp_path / "claims.yaml", [item]))


def test_load_duplicate_id(tmp_path: Path) -> None:
    """Two claims with the same id are a ValueError."""
    path = write_claims(tmp_path / "claims.yaml", [claim_item(), claim_item(figure="fig4")])
    with pytest.raises(ValueError, match="duplicate"):
        load_claims(path)


# --------------------------------------------------------------------------------------------------
# evaluate
# --------------------------------------------------------------------------------------------------


def fig3_result(amplitude: float, status: str = "ok") -> Result:
    """e_x = amplitude sin(pi t), e_y = 0 on 0..8 s (max |e| = amplitude, at t = 0.5 + k)."""
    t = 0.01 * np.arange(801)
    data = pd.DataFrame({"t": t, "e_x": amplitude * np.sin(np.pi * t), "e_y": np.zeros_like(t)})
    return Result("fig3", data, status=status, message="" if status == "ok" else "left the bound")


def error_claim(**overrides: Any) -> Claim:
    """'max tracking error of 5 mm' with a 50 % tolerance, as in claims.yaml."""
    fields: dict[str, Any] = dict(id="fig3_error_max", figure="fig3", statement="max error 5 mm",
                                  source="sec. 5.2", metric="max_abs",
                                  args={"experiment": "fig3", "signals": ["e_x", "e_y"], "scale": 1000.0},
                                  paper=5.0, unit="mm", tolerance={"rel": 0.5}, note="a note")
    fields.update(overrides)
    return Claim(**fields)


def test_evaluate_pass() -> None:
    """A 4 mm error is within 5 mm +- 50 %: pass, with the value and the claim's fields."""
    entry = evaluate(error_claim(), {"fig3": fig3_result(0.004)})
    assert entry["status"] == "pass"
    assert_allclose(entry["value"], 4.0, rtol=1e-9)
    assert entry["paper"] == 5.0 and entry["unit"] == "mm" and entry["tolerance"] == {"rel": 0.5}
    assert entry["figure"] == "fig3" and entry["source"] == "sec. 5.2"
    assert entry["statement"] == "max error 5 mm" and entry["note"] == "a note"


def test_evaluate_fail() -> None:
    """A 9 mm error is outside 5 mm +- 50 %: fail, still with the value."""
    entry = evaluate(error_claim(), {"fig3": fig3_result(0.009)})
    assert entry["status"] == "fail"
    assert_allclose(entry["value"], 9.0, rtol=1e-9)


def test_evaluate_range_open_end() -> None:
    """A range claim with an open upper end passes for a large value."""
    claim = error_claim(paper="> 1", tolerance={"range": [1.0, None]})
    assert evaluate(claim, {"fig3": fig3_result(0.5)})["status"] == "pass"
    assert evaluate(claim, {"fig3": fig3_result(0.0005)})["status"] == "fail"


def test_evaluate_missing_experiment() -> None:
    """No Result for the experiment: fail, no value, a 'not evaluated' note naming it."""
    entry = evaluate(error_claim(), {})
    assert entry["status"] == "fail"
    assert entry["value"] is None
    assert entry["note"].startswith("not evaluated")
    assert "fig3" in entry["note"]


def test_evaluate_diverged_experiment() -> None:
    """A diverged Result is not measured: fail with a 'not evaluated' note giving the status."""
    entry = evaluate(error_claim(), {"fig3": fig3_result(0.004, status="diverged")})
    assert entry["status"] == "fail" and entry["value"] is None
    assert entry["note"].startswith("not evaluated") and "diverged" in entry["note"]


def test_evaluate_not_reproducible() -> None:
    """A not-reproducible claim is reported as such with its reason, without computing anything."""
    claim = error_claim(metric=None, args={}, status="not-reproducible", reason="the scan lost the gains")
    entry = evaluate(claim, {})
    assert entry["status"] == "not-reproducible"
    assert entry["note"] == "the scan lost the gains"
    assert entry["value"] is None


def test_evaluate_paper_claim_on_hand_made_result() -> None:
    """The paper's own fig3_error_max claim passes on a 5 mm error and fails on a 10 mm one."""
    claim = {c.id: c for c in load_claims(CLAIMS)}["fig3_error_max"]
    assert evaluate(claim, {"fig3": fig3_result(0.005)})["status"] == "pass"
    assert evaluate(claim, {"fig3": fig3_result(0.010)})["status"] == "fail"


def test_claims_name_their_experiments(tmp_path: Path) -> None:
    """experiments is read from claims.yaml as given; a non-list is refused."""
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump([claim_item(experiments=["fig3", "fig4"])]))
    assert load_claims(path)[0].experiments == ("fig3", "fig4")
    path.write_text(yaml.safe_dump([claim_item(experiments="fig3")]))
    with pytest.raises(ValueError, match="experiments must be a list"):
        load_claims(path)