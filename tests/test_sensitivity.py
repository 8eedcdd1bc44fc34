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


def test_a_cell_the_integration_check_does_not_confirm_is_marked(tmp_path: Path) -> None:
    """With a paper's integration check, the header names it and a cell whose checked status differs says
    so (and is drawn in its own colour)."""
    import dataclasses

    from repro.plan import IntegrationCheck

    plan = dataclasses.replace(_plan(), integration_check=IntegrationCheck("tol", "tight", ("integrator.rtol=1e-9",)))
    cols, judged = columns(plan), sorted(plan.judged)
    claims = {cid: {"status": "pass", "value": 1.0} for cid in judged}
    claims[judged[0]]["alternatives"] = {
        cols[0]: {"status": "fail", "value": 2.0, "integration_check": {"status": "pass", "value": 0.5}}}
    write_sensitivity(plan, claims, tmp_path)
    text = (tmp_path / "SENSITIVITY.md").read_text()
    assert "`tol/tight`" in text and "`integrator.rtol=1e-9`" in text
    assert "**fail (2)**; **decided by the integration**: pass (0.5)" in text
    assert (tmp_path / "figures" / "sensitivity.png").read_bytes().startswith(b"\x89PNG")
