"""The report in two steps (``report.writing``): the figures drawn elsewhere give the folder ``write``
gives, and a report closed before its figures are drawn leaves the folder as it was."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose

from repro import report
from repro.figure_jobs import draw_one
from repro.plan import Plan, make_plan
from repro.runner import execute

pytestmark = pytest.mark.usefixtures("hydra_context")


def _plan() -> Plan:
    overrides = ["paper=veldpaus1996", "experiment=fig3", "sim.duration=0.3"]
    return make_plan(compose(config_name="config", overrides=overrides), overrides)


def _files(folder: Path) -> dict[str, bytes]:
    skip = ("metrics.json", "REPORT.md")  # they carry the date and the commit
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name not in skip}


def test_figures_drawn_elsewhere_give_the_folder_of_write(tmp_path: Path) -> None:
    plan = _plan()
    ran = execute(plan, None, jobs=1)
    results = {k: v.result for k, v in ran.items()}
    sources = {k: v.source for k, v in ran.items()}
    one = report.write(plan, results, sources, tmp_path / "one", "test")
    steps = report.writing(plan, results, sources, tmp_path / "two", "test")
    todo = next(steps)
    assert todo and all(job.dest.parent.parent.name.startswith(f".{plan.key}.new-") for job in todo)
    two = report.finish(steps, {job.figure: draw_one(job) for job in reversed(todo)})
    assert two.counts == one.counts and two.claims_failed == one.claims_failed
    assert _files(tmp_path / "one" / plan.key) == _files(tmp_path / "two" / plan.key)


def test_a_report_closed_before_its_figures_leaves_the_folder_as_it_was(tmp_path: Path) -> None:
    plan = _plan()
    ran = execute(plan, None, jobs=1)
    results = {k: v.result for k, v in ran.items()}
    sources = {k: v.source for k, v in ran.items()}
    report.write(plan, results, sources, tmp_path, "first")
    before = _files(tmp_path / plan.key)
    steps = report.writing(plan, results, sources, tmp_path, "second")
    next(steps)
    steps.close()  # what repro.cli.run_all does on Ctrl-C or a failure before the figures are back
    assert _files(tmp_path / plan.key) == before
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(f".{plan.key}.new-")] == []
