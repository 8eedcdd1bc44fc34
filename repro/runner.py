"""The run stage: a Plan's runs -> Results, taken from the cache where it holds them, the others computed
in parallel processes (one per core by default, ``jobs=``), every run independent and deterministic.

A run that raises becomes a ``failed`` Result (the others still run). Runs with the same content address
(the same resolved config) are computed once.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import os
import signal
import sys
import time
import traceback
from collections import deque
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Callable, Iterator, Sequence

import pandas as pd

from repro.cache import ResultCache
from repro.plan import Plan, Run
from repro.registry import get_experiment_kind
from repro.results import Result

#: (run id, simulated time reached) of the experiment in progress
ProgressFn = Callable[[str, float], None]
#: (run id, Result, source, done, total) when a run has finished
DoneFn = Callable[[str, Result, str, int, int], None]


@dataclass(frozen=True)
class Ran:
    """A run's Result and where it came from (computed, or cached, and why)."""

    result: Result
    source: str


@dataclass(frozen=True)
class FollowUp:
    """What a plan asks for once its last run has finished (:func:`execute_all`): ``tasks``, calls without
    arguments that pickle (e.g. ``functools.partial`` of a module-level function), computed in the
    workers before any run still queued; then ``then(their results, in the order of tasks)``, in this
    process. A paper's figures and its report (``repro.cli.run_all``)."""

    tasks: Sequence[Callable[[], Any]]
    then: Callable[[list[Any]], None]


#: (index of a plan, its runs) when its last run has finished -> its follow-up, if any (:func:`execute_all`)
PlanFinishedFn = Callable[[int, dict[str, Ran]], FollowUp | None]


def run_one(run: Run, progress: ProgressFn | None = None) -> Result:
    """Run one experiment; an exception becomes a ``failed`` Result."""
    start = time.perf_counter()
    report = None if progress is None else (lambda t: progress(run.id, t))
    try:
        res = get_experiment_kind(run.kind).run(run.cfg, run.experiment, report)
    except Exception as exc:  # noqa: BLE001 - recorded, and the paper's other experiments go on
        print(f"[repro] {run.id} failed: {exc}\n{traceback.format_exc(limit=4)}", file=sys.stderr)
        res = Result(run.experiment, pd.DataFrame({"t": []}), {}, "failed", f"{type(exc).__name__}: {exc}",
                     time.perf_counter() - start, 0.0)
    return _finish(run, res)


def _finish(run: Run, res: Result) -> Result:
    """The Result as this run's: its id, its expectation and its grid values."""
    scalars = dict(res.scalars)
    if run.grid:
        scalars["grid"] = {k: v for k, v in run.grid}
    return dataclasses.replace(res, experiment=run.experiment, expect=run.expect, scalars=scalars)


def _child(run: Run) -> Result:
    return run_one(run)


def _call(task: Callable[[], Any]) -> Any:
    return task()


def jobs_for(requested: int, n_runs: int) -> int:
    """Worker processes: ``requested`` (0: one per core), never more than there are runs."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(requested if requested > 0 else cores, n_runs))


def execute(plan: Plan, cache: ResultCache | None, jobs: int = 0, progress: ProgressFn | None = None,
            done: DoneFn | None = None) -> dict[str, Ran]:
    """Every run of the plan: from the cache, or computed (module docstring)."""
    return execute_all([plan], cache, jobs, progress, done)[0]


def execute_all(plans: Sequence[Plan], cache: ResultCache | None, jobs: int = 0,
                progress: ProgressFn | None = None, done: DoneFn | None = None,
                plan_finished: PlanFinishedFn | None = None) -> list[dict[str, Ran]]:
    """The runs of several plans (``paper=all``) in one pool of workers, so that no core waits for the
    slowest run of one paper while another paper's runs queue; per plan, what :func:`execute` returns.
    With more than one plan, ``done`` and ``progress`` name a run ``<paper>/<run id>``.

    ``plan_finished(i, ran)`` is called in this process once for every plan ``i``, as soon as its last
    run has finished (``ran``: what this function returns for it; at once for a plan the cache holds
    entirely). The tasks of the ``FollowUp`` it returns are computed in the same workers, ahead of the
    runs still queued, while the workers go on with the other plans' runs; its ``then`` is called when
    they are done. Everything has run, follow-ups included, when this function returns. With one worker
    (``jobs=1``, or a single run) the runs and the tasks are computed in this process, in turn."""
    try:
        return _execute_all(plans, cache, jobs, progress, done, plan_finished)
    finally:  # the cache's index records, however this ends (a failure, Ctrl-C)
        if cache is not None:
            cache.flush()


def _execute_all(plans: Sequence[Plan], cache: ResultCache | None, jobs: int,
                 progress: ProgressFn | None, done: DoneFn | None,
                 plan_finished: PlanFinishedFn | None) -> list[dict[str, Ran]]:
    """:func:`execute_all`'s work."""
    outs: list[dict[str, Ran]] = [{} for _ in plans]
    many = len(plans) > 1

    def label(i: int, run: Run) -> str:
        return f"{plans[i].key}/{run.id}" if many else run.id

    for i, plan in enumerate(plans):
        for run in plan.lookup_only:
            if cache is not None:
                found = cache.get(_scope(plan, run), run.cache_key())
                if found.result is not None:
                    outs[i][run.id] = Ran(_finish(run, found.result), found.reason)
    total = sum(len(plan.compute) for plan in plans)
    count = 0
    reasons: dict[tuple[int, str], str] = {}
    todo: dict[str, list[tuple[int, Run]]] = {}  # content address -> the runs that share it

    left = [len(plan.compute) for plan in plans]  # per plan, its runs not yet finished
    queue = _WorkQueue()

    def finished(i: int, run: Run, ran: Ran) -> None:
        nonlocal count
        outs[i][run.id] = ran
        count += 1
        left[i] -= 1
        if done is not None:
            done(label(i, run), ran.result, ran.source, count, total)
        if left[i] == 0:
            hand_over(i)

    def hand_over(i: int) -> None:
        follow = plan_finished(i, outs[i]) if plan_finished is not None else None
        if follow is not None:
            queue.follow(follow)

    for i, plan in enumerate(plans):
        for run in plan.compute:
            found = cache.get(_scope(plan, run), run.cache_key()) if cache is not None else None
            if found is not None and found.result is not None:
                finished(i, run, Ran(_finish(run, found.result), found.reason))
                continue
            reasons[(i, run.id)] = found.reason if found is not None else "computed: cache=false"
            todo.setdefault(run.cache_key().value, []).append((i, run))
        if not plan.compute:
            hand_over(i)

    def store(i: int, run: Run, res: Result) -> None:
        if cache is not None:
            cache.put(_scope(plans[i], run), run.cache_key(), res)
        for j, other in todo[run.cache_key().value]:
            finished(j, other, Ran(_finish(other, res), reasons[(j, other.id)]))

    # the experiments and their controls of every plan first, the alternative readings after them: a run
    # stopped part-way has every verdict's own runs, and the sensitivity matrix fills in from the cache
    rank = {"experiment": 0, "control": 1, "alternative": 2}
    first = sorted((group[0] for group in todo.values()), key=lambda item: rank.get(item[1].role, 3))
    queue.runs.extend(first)
    workers = jobs_for(jobs, len(first))
    if workers <= 1:
        while True:
            tasks = queue.take_tasks()
            if tasks:  # a follow-up's tasks (a paper's figures): in processes of their own when several
                for task, result in zip(tasks, _compute(tasks, jobs)):
                    queue.task_done(task, result)
                continue
            if not queue.runs:
                return outs
            i, run = queue.runs.popleft()
            report = None if progress is None else (lambda rid, t, i=i, run=run: progress(label(i, run), t))
            store(i, run, run_one(run, report))
    with worker_pool(workers) as pool:
        # at most 2 x workers calls submitted at a time, the rest queued here: the pool hands its workers
        # calls in the order submitted, so a follow-up's tasks wait behind at most ``workers`` queued runs
        # (and the workers never wait for this process to submit while it writes a report)
        running: dict[Future[Any], _Task | tuple[int, Run]] = {}

        def top_up() -> None:
            while len(running) < 2 * workers and (item := queue.next()) is not None:
                running[pool.submit(_call, item.task) if isinstance(item, _Task)
                        else pool.submit(_child, item[1])] = item

        top_up()
        while running:
            ready, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in ready:
                item = running.pop(future)
                if isinstance(item, _Task):
                    queue.task_done(item, future.result())
                else:
                    store(*item, future.result())
            top_up()
    return outs


@dataclass(frozen=True)
class _Task:
    """Task ``index`` of a follow-up."""

    follow: FollowUp
    index: int

    @property
    def task(self) -> Callable[[], Any]:
        """The call to compute (it pickles; the follow-up's ``then`` need not)."""
        return self.follow.tasks[self.index]


def _compute(tasks: Sequence[_Task], jobs: int) -> list[Any]:
    """The tasks' results, in this process or, when there are several, in ``jobs`` processes."""
    workers = jobs_for(jobs, len(tasks))
    if workers <= 1:
        return [task.task() for task in tasks]
    with worker_pool(workers) as pool:
        return list(pool.map(_call, [task.task for task in tasks]))


class _WorkQueue:
    """What :func:`execute_all` computes next: the tasks of the follow-ups handed over so far, in the
    order they were handed over, before the runs (``runs``: (plan index, run), in their order); a
    follow-up's ``then`` once its last task is done (at once for one without tasks)."""

    def __init__(self) -> None:
        self.runs: deque[tuple[int, Run]] = deque()
        self._tasks: deque[_Task] = deque()
        self._results: dict[int, list[Any]] = {}  # id of a follow-up -> its results so far, by index
        self._open: dict[int, int] = {}  # id of a follow-up -> its tasks not yet done

    def follow(self, follow: FollowUp) -> None:
        if not follow.tasks:
            follow.then([])
            return
        self._results[id(follow)] = [None] * len(follow.tasks)
        self._open[id(follow)] = len(follow.tasks)
        self._tasks.extend(_Task(follow, k) for k in range(len(follow.tasks)))

    def take_tasks(self) -> list[_Task]:
        """Every task queued so far (they are then computed by the caller)."""
        tasks = list(self._tasks)
        self._tasks.clear()
        return tasks

    def next(self) -> _Task | tuple[int, Run] | None:
        if self._tasks:
            return self._tasks.popleft()
        return self.runs.popleft() if self.runs else None

    def task_done(self, task: _Task, result: Any) -> None:
        key = id(task.follow)
        self._results[key][task.index] = result
        self._open[key] -= 1
        if self._open[key] == 0:
            results = self._results.pop(key)
            del self._open[key]
            task.follow.then(results)


@contextmanager
def worker_pool(workers: int) -> Iterator[ProcessPoolExecutor]:
    """Worker processes (forked on Linux) that leave Ctrl-C to this process: on Ctrl-C, or any failure
    while the pool is in use, they are stopped at once rather than waited for (one line, no traceback
    per worker). Used by the runs, the plans of ``paper=all`` and the figures."""
    context = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_ignore_sigint)
    try:
        yield pool
    except BaseException:
        for process in list(getattr(pool, "_processes", {}).values()):
            process.terminate()
        pool.shutdown(wait=True, cancel_futures=True)  # the workers are gone: this returns at once
        raise
    pool.shutdown()


def _ignore_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _scope(plan: Plan, run: Run) -> str:
    return f"{plan.key}/{run.id}"
