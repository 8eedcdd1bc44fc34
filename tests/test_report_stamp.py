"""Report stamps: a folder is current only while its inputs, its Results' presence and its files are as
stamped; any change of one (a claim's tolerance, the command line, a missing Result, an edited file) is
a rewrite."""

from __future__ import annotations

import shutil
from pathlib import Path

import pandas as pd
import pytest
from hydra import compose

import repro.report_stamp as stamp_mod
from repro.cache import ResultCache
from repro.plan import ROOT, Plan, make_plan
from repro.report_stamp import ReportStamps
from repro.results import Result

pytestmark = pytest.mark.usefixtures("hydra_context")


def _plan(tmp_path: Path, *overrides: str) -> Plan:
    args = [*overrides, f"cache_dir={tmp_path / 'cache'}"]
    return make_plan(compose(config_name="config", overrides=args), list(overrides))


def _fill(cache: ResultCache, plan: Plan) -> None:
    for run in plan.compute:
        cache.put(f"{plan.key}/{run.id}", run.cache_key(),
                  Result(run.experiment, pd.DataFrame({"t": [0.0, 1.0]}), {}, "ok", "", 0.0, 1.0))


def _folder(tmp_path: Path) -> Path:
    folder = tmp_path / "results" / "veldpaus1996"
    (folder / "figures").mkdir(parents=True)
    (folder / "REPORT.md").write_text("# Reproduction report: x\n")
    (folder / "figures" / "fig3.png").write_bytes(b"png")
    return folder


OUTCOME = {"experiments_not_ok": [], "claims_failed": ["a"], "counts": {}, "figures_failed": [], "figures": []}


def test_current_only_while_everything_is_as_stamped(tmp_path: Path) -> None:
    plan = _plan(tmp_path, "paper=veldpaus1996")
    cache, stamps = ResultCache(tmp_path / "cache"), ReportStamps(tmp_path / "cache")
    folder = _folder(tmp_path)
    command = "repro paper=veldpaus1996"
    assert stamps.current(plan, command, cache, folder) is None  # never stamped
    _fill(cache, plan)
    stamps.record(plan, command, cache, folder, OUTCOME)
    stamp = stamps.current(plan, command, cache, folder)
    assert stamp is not None and stamp.outcome == OUTCOME
    assert stamps.current(plan, "repro paper=veldpaus1996 model.k=460", cache, folder) is None  # another command
    assert stamps.current(plan, "repro paper=veldpaus1996 jobs=1", cache, folder) is not None  # no input
    (folder / "figures" / "fig3.png").write_bytes(b"edited")
    assert stamps.current(plan, command, cache, folder) is None  # an edited file
    (folder / "figures" / "fig3.png").write_bytes(b"png")
    assert stamps.current(plan, command, cache, folder) is not None
    (folder / "extra.txt").write_text("x")
    assert stamps.current(plan, command, cache, folder) is None  # an added file
    (folder / "extra.txt").unlink()
    first = plan.compute[0]
    entry = cache.root / first.cache_key().value[:2] / first.cache_key().value
    shutil.rmtree(entry)
    assert stamps.current(plan, command, cache, folder) is None  # a Result the run needs is gone


def test_an_alternative_result_arriving_in_the_cache_is_a_rewrite(tmp_path: Path) -> None:
    """Without sensitivity=true the alternatives' Results are read when the cache has them: one more
    there changes what the report says (its sensitivity matrix), so the folder is not current."""
    plan = _plan(tmp_path, "paper=veldpaus1996")
    cache, stamps = ResultCache(tmp_path / "cache"), ReportStamps(tmp_path / "cache")
    folder = _folder(tmp_path)
    _fill(cache, plan)
    stamps.record(plan, "c", cache, folder, OUTCOME)
    alt = plan.lookup_only[0]
    cache.put(f"veldpaus1996/{alt.id}", alt.cache_key(),
              Result(alt.experiment, pd.DataFrame({"t": [0.0]}), {}, "ok", "", 0.0, 0.0))
    assert stamps.current(plan, "c", cache, folder) is None


def test_a_changed_claim_changes_only_that_papers_inputs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A claim's tolerance is in papers/<key>/claims.yaml: that paper's inputs digest changes, another
    paper's does not."""
    veld, raouf = _plan(tmp_path, "paper=veldpaus1996"), _plan(tmp_path, "paper=raouf2013")
    before = {p.key: stamp_mod.inputs_digest(p, "c", {}) for p in (veld, raouf)}
    copy = tmp_path / "root"
    for key in ("veldpaus1996", "raouf2013"):
        shutil.copytree(ROOT / "papers" / key, copy / "papers" / key)
    claims = copy / "papers" / "veldpaus1996" / "claims.yaml"
    claims.write_text(claims.read_text().replace("rel: 0.5", "rel: 0.6", 1))
    monkeypatch.setattr(stamp_mod, "ROOT", copy)
    after = {p.key: stamp_mod.inputs_digest(p, "c", {}) for p in (veld, raouf)}
    assert after["veldpaus1996"] != before["veldpaus1996"]
    assert after["raouf2013"] == before["raouf2013"]


def test_partial_runs_are_never_current(tmp_path: Path) -> None:
    plan = _plan(tmp_path, "paper=veldpaus1996", "experiment=fig3")
    cache, stamps = ResultCache(tmp_path / "cache"), ReportStamps(tmp_path / "cache")
    folder = _folder(tmp_path)
    _fill(cache, plan)
    stamps.record(plan, "c", cache, folder, OUTCOME)
    assert stamps.current(plan, "c", cache, folder) is None
