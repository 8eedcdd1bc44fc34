"""The sensitivity matrix: SENSITIVITY.md always, figures/sensitivity.png only when a cell was evaluated."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose

from repro.plan import Plan, make_plan
from repro.sensitivity import columns, write_sensitivity

pytestmark = pytest.mark.usefixtures("hydra_context")


def _plan() -> Plan:
    overrides = ["paper=veldpaus1996", "experiment=fig3", "sim.duration=0.3"]
    return make_plan(compose(config_name="config", overrides=overrides), overrides)


def test_no_figure_without_an_evaluated_cell_and_one_with(tmp_path: Path) -> None:
    plan = _plan()
    cols = columns(plan)
    judged = sorted(plan.judged)
    assert cols and judged
    claims = {cid: {"status": "pass", "value": 1.0} for cid in judged}
    png = tmp_path / "figures" / "sensitivity.png"
    png.parent.mkdir()
    png.write_bytes(b"stale")  # a figure left in a partial folder by an earlier run
    write_sensitivity(plan, claims, tmp_path)
    text = (tmp_path / "SENSITIVITY.md").read_text()
    assert "not evaluated" in text and "`figures/sensitivity.png` is not drawn" in text
    assert not png.exists()
    claims[judged[0]]["alternatives"] = {cols[0]: {"status": "fail", "value": 2.0}}
    write_sensitivity(plan, claims, tmp_path)
    text = (tmp_path / "SENSITIVITY.md").read_text()
    assert "**fail (2)**" in text and "is not drawn" not in text
    assert png.read_bytes().startswith(b"\x89PNG")
