"""The plan memo: a warm plan composes nothing and equals the plan composed from scratch; a record that
does not match its checksum is ignored; a changed conf file is a different record."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hydra import compose

import repro.plan as plan_mod
import repro.plan_memo as memo_mod
from repro.errors import UserError
from repro.plan import Plan, _Composer, make_plan
from repro.plan_memo import PlanMemo, memo_name

pytestmark = pytest.mark.usefixtures("hydra_context")


def _plan(tmp_path: Path, *overrides: str) -> Plan:
    args = [*overrides, f"cache_dir={tmp_path / 'cache'}"]
    return make_plan(compose(config_name="config", overrides=args), list(overrides))


def _summary(plan: Plan) -> dict:
    return {rid: (run.role, run.kind, run.experiment, dict(run.config), run.cache_key(), run.overrides)
            for rid, run in plan.runs.items()}


@pytest.mark.parametrize("key", ["veldpaus1996", "raouf2013"])
def test_warm_plan_composes_nothing_and_equals_the_fresh_one(tmp_path: Path, key: str,
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    overrides = (f"paper={key}", "sensitivity=true")
    fresh = _plan(tmp_path, *overrides)
    assert list((tmp_path / "cache" / "plans").glob("*.json")), "the memo was written"

    def no_compose(*args: object, **kwargs: object) -> None:
        raise AssertionError("a warm plan composed a config")

    monkeypatch.setattr(plan_mod, "compose", no_compose)
    warm = _plan(tmp_path, *overrides)
    assert _summary(warm) == _summary(fresh)
    assert warm.declared == fresh.declared
    assert {c: (p.runs, p.controls, p.alternatives) for c, p in warm.judged.items()} == \
        {c: (p.runs, p.controls, p.alternatives) for c, p in fresh.judged.items()}
    # the typed config a run is built from and the plain one it now gets hold the same values
    run = next(iter(warm.runs.values()))
    assert run.cfg.sim.duration == run.config["sim"]["duration"]


def test_a_failed_composition_fails_the_same_way_from_the_memo(tmp_path: Path) -> None:
    """An override list that does not compose is recorded with its error: the warm plan raises the same
    UserError (an alternative reading about a part another experiment lacks relies on it)."""
    fresh = _plan(tmp_path, "paper=veldpaus1996")
    memo = PlanMemo(tmp_path / "cache")
    messages = []
    for _ in range(2):
        composer = _Composer("veldpaus1996", fresh.experiments, [], 10**9, None, memo)
        with pytest.raises(UserError) as err:
            composer.record("fig3", ("controller.no_such_key=1",), "paper.assumptions.a.alternatives.b")
        composer.save()
        messages.append(str(err.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("paper.assumptions.a.alternatives.b: ") and "no_such_key" in messages[0]


def test_a_record_is_verified_on_read(tmp_path: Path) -> None:
    memo = PlanMemo(tmp_path)
    memo.save("r", {"a": {"config": {"x": 1.0}, "key": "k"}})
    assert memo.load("r") == {"a": {"config": {"x": 1.0}, "key": "k"}}
    path = tmp_path / "plans" / "r.json"
    data = json.loads(path.read_text())
    data["entries"]["a"]["config"]["x"] = 2.0  # an edited record
    path.write_text(json.dumps(data))
    assert memo.load("r") == {}
    path.write_text(path.read_text()[:20])  # a truncated one
    assert memo.load("r") == {}
    assert memo.load("absent") == {}


def test_the_record_name_follows_the_conf_files(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Any change under conf/ is a new record (Hydra composes from those files)."""
    conf = tmp_path / "conf"
    (conf / "paper").mkdir(parents=True)
    (conf / "paper" / "x.yaml").write_text("a: 1\n")
    monkeypatch.setattr(memo_mod, "CONF_DIR", conf)
    memo_mod.conf_digest.cache_clear()
    try:
        before = memo_name("runs", "x", [])
        (conf / "paper" / "x.yaml").write_text("a: 2\n")
        memo_mod.conf_digest.cache_clear()
        assert memo_name("runs", "x", []) != before
        assert memo_name("runs", "x", ["model.k=1"]) != memo_name("runs", "x", [])
    finally:
        memo_mod.conf_digest.cache_clear()


def test_top_config_is_composed_once(tmp_path: Path) -> None:
    memo = PlanMemo(tmp_path)
    calls = []

    def composed(overrides: list[str]) -> dict:
        calls.append(overrides)
        return {"paper": {"key": overrides[0]}}

    assert memo.top_config(["paper=a"], composed) == {"paper": {"key": "paper=a"}}
    assert memo.top_config(["paper=a"], composed) == {"paper": {"key": "paper=a"}}
    assert memo.top_config(["paper=b"], composed) == {"paper": {"key": "paper=b"}}
    assert calls == [["paper=a"], ["paper=b"]]
