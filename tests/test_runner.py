"""The run stage: the runs of several papers in one pool give what each paper's runs give alone, in one
process (bit for bit), and a content address shared by runs is computed once."""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Iterator
from pathlib import Path

import pandas as pd
import pytest
from hydra import compose, initialize_config_dir

from repro.cache import ResultCache
from repro.cli import CONF_DIR
from repro.config.schema import register
from repro.plan import Plan, make_plan
from repro.runner import FollowUp, _compute, _Task, _WorkQueue, execute, execute_all

_SHORT = {"veldpaus1996": ("experiment=fig3", "sim.duration=0.3"),
          "tenbult1993": ("experiment=fig1", "sim.duration=0.3")}


@pytest.fixture(autouse=True)
def hydra_context() -> Iterator[None]:
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        yield


def _plan(key: str) -> Plan:
    overrides = [f"paper={key}", *_SHORT[key]]
    return make_plan(compose(config_name="config", overrides=overrides), overrides)


def test_one_pool_for_several_papers_equals_each_alone(tmp_path: Path) -> None:
    plans = [_plan(key) for key in _SHORT]
    seen: list[str] = []
    together = execute_all(plans, None, jobs=2, done=lambda rid, *_: seen.append(rid))
    assert sorted(seen) == sorted(f"{p.key}/{r.id}" for p in plans for r in p.compute)
    for plan, ran in zip(plans, together):
        alone = execute(plan, None, jobs=1)
        assert set(ran) == set(alone) == {r.id for r in plan.compute}
        for rid, got in ran.items():
            assert got.result.status == alone[rid].result.status
            pd.testing.assert_frame_equal(got.result.data, alone[rid].result.data, check_exact=True)
    cache = ResultCache(tmp_path / "cache")
    first = execute_all(plans, cache, jobs=2)
    again = execute_all(plans, cache, jobs=2)
    for a, b in zip(first, again):
        assert all(v.source.startswith("cached") for v in b.values())
        for rid in a:
            pd.testing.assert_frame_equal(a[rid].result.data, b[rid].result.data, check_exact=True)


def test_the_cache_index_is_written_when_the_runs_end(tmp_path: Path) -> None:
    """execute_all writes the cache's index records when it returns (they are written in batches), so a
    later process's miss names what changed."""
    plan = _plan("veldpaus1996")
    execute_all([plan], ResultCache(tmp_path / "cache"), jobs=1)
    later = ResultCache(tmp_path / "cache")
    run = plan.compute[0]
    changed = dataclasses.replace(run.cache_key(), code="other")
    assert later.get(f"veldpaus1996/{run.id}", changed).reason == "computed: code changed"


def _square(x: int) -> int:
    return x * x


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_plan_done_is_handed_over_at_once_and_its_follow_up_computed(jobs: int) -> None:
    """plan_finished: called once for every plan, after its last run's done line, with that plan's
    complete runs (what execute_all returns for it); its follow-up's tasks are computed (in the workers,
    or in this process with jobs=1) and ``then`` gets their results in the order of the tasks, before
    execute_all returns."""
    plans = [_plan(key) for key in _SHORT]
    events: list[tuple[str, str]] = []
    handed: dict[int, dict] = {}
    followed: dict[int, list] = {}

    def finished(i: int, ran: dict) -> FollowUp:
        events.append(("plan", plans[i].key))
        handed[i] = dict(ran)
        return FollowUp(tuple(functools.partial(_square, k) for k in range(5)),
                        lambda out, i=i: followed.setdefault(i, out))

    out = execute_all(plans, None, jobs=jobs, done=lambda rid, *_: events.append(("run", rid.split("/")[0])),
                      plan_finished=finished)
    assert sorted(handed) == sorted(followed) == list(range(len(plans)))
    assert all(result == [k * k for k in range(5)] for result in followed.values())
    for i, ran in handed.items():
        assert ran.keys() == out[i].keys() == {r.id for r in plans[i].compute}
        position = events.index(("plan", plans[i].key))
        assert all(e != ("run", plans[i].key) for e in events[position:])  # after its last run
    assert execute_all(plans, None, jobs=jobs, plan_finished=lambda i, ran: None)  # no follow-up: nothing more


def test_a_plan_the_cache_holds_is_handed_over_before_any_run(tmp_path: Path) -> None:
    plans = [_plan(key) for key in _SHORT]
    cache = ResultCache(tmp_path / "cache")
    execute_all(plans[:1], cache, jobs=1)  # the first plan's runs are now in the cache
    events: list[str] = []
    execute_all(plans, cache, jobs=2, done=lambda rid, res, source, *_: events.append(source),
                plan_finished=lambda i, ran: events.append(f"plan {i}"))
    assert events.index("plan 0") < min(k for k, e in enumerate(events) if not e.startswith(("cached", "plan")))


def test_follow_up_tasks_pass_the_queued_runs() -> None:
    """The work queue hands out every task of a follow-up before the runs still queued, in order, and
    calls ``then`` once, when the last task is done (at once for a follow-up without tasks)."""
    queue = _WorkQueue()
    queue.runs.extend([(0, "run a"), (0, "run b")])  # type: ignore[list-item]
    assert queue.next() == (0, "run a")
    got: list[list] = []
    queue.follow(FollowUp((functools.partial(_square, 2), functools.partial(_square, 3)), got.append))
    first, second = queue.next(), queue.next()
    assert isinstance(first, _Task) and isinstance(second, _Task)
    assert queue.next() == (0, "run b")
    queue.task_done(second, second.task())
    assert got == []
    queue.task_done(first, first.task())
    assert got == [[4, 9]]
    queue.follow(FollowUp((), got.append))
    assert got == [[4, 9], []] and queue.next() is None


def test_a_shared_content_address_is_computed_once() -> None:
    plan = _plan("veldpaus1996")
    twice = [plan, plan]  # the same runs twice: every content address is shared by two runs
    sources: list[str] = []
    out = execute_all(twice, None, jobs=1, done=lambda rid, res, source, *_: sources.append(source))
    assert out[0].keys() == out[1].keys()
    assert len(sources) == 2 * len(plan.compute)
    for rid in out[0]:
        assert out[0][rid].result.wall_s == out[1][rid].result.wall_s  # one computation, two runs


def test_workers_never_exceed_the_work() -> None:
    """jobs_for (runs, plans and figures): the request, one per core for 0, never more than the work."""
    from repro.runner import jobs_for

    assert jobs_for(4, 2) == 2
    assert jobs_for(1, 10) == 1
    assert jobs_for(0, 1) == 1
    assert jobs_for(3, 0) == 1
    assert 1 <= jobs_for(0, 1000) <= 1000


def test_a_follow_ups_tasks_in_this_process_or_in_a_pool_give_the_same_results() -> None:
    """With one worker for the runs (jobs=1, or a single run), a follow-up's several tasks are computed in
    this process (jobs=1) or in a pool of their own (jobs=2): the same results, in the order of the tasks."""
    follow = FollowUp(tuple(functools.partial(_square, k) for k in range(4)), lambda out: None)
    tasks = [_Task(follow, k) for k in range(4)]
    assert _compute(tasks, 1) == _compute(tasks, 2) == [0, 1, 4, 9]
