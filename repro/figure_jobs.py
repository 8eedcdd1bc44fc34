"""Drawing a paper's figures, in parallel processes when there are several to draw.

Each figure is drawn from its own runs' Results by its figure kind and written to its path; the figures
are independent, so they are drawn in worker processes (forked on Linux), one per core by default, each
returning the figure's notes. A figure that cannot be drawn is reported by its error, never raised: the
other figures are still drawn. Drawing is deterministic (the same Results give the same bytes), so a
figure drawn in a worker is the one drawn in this process.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

from repro.registry import get_figure_kind
from repro.results import Result
from repro.runner import ignore_sigint


@dataclass(frozen=True)
class FigureJob:
    """One figure to draw: its id, its declaration, the Results it reads and the PNG to write."""

    figure: str
    spec: Mapping[str, Any]
    runs: Mapping[str, Result]
    dest: Path


def draw_one(job: FigureJob) -> tuple[bool, list[str]]:
    """(True, the figure's notes) when drawn, else (False, ["not drawn: <error>"])."""
    try:
        return True, list(get_figure_kind(str(job.spec.get("kind", "panels"))).draw(job.spec, job.runs, job.dest))
    except Exception as exc:  # noqa: BLE001 - a figure that cannot be drawn is reported
        return False, [f"not drawn: {type(exc).__name__}: {exc}"]


def workers_for(jobs: int, n: int) -> int:
    """Processes for ``n`` figures: ``jobs`` (0: one per core), never more than there are figures."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(jobs if jobs > 0 else cores, n))


def draw_figures(todo: Sequence[FigureJob], jobs: int = 1) -> dict[str, tuple[bool, list[str]]]:
    """Draw every job (module docstring): figure id -> (drawn, notes)."""
    workers = workers_for(jobs, len(todo))
    if workers <= 1:
        return {job.figure: draw_one(job) for job in todo}
    context = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    # the longest first, so that no worker is left with a long figure at the end: a figure's cost grows
    # with the samples it plots
    order = sorted(todo, key=lambda job: -sum(int(r.data.size) for r in job.runs.values()))
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=ignore_sigint)
    try:
        outcomes = dict(zip((job.figure for job in order), pool.map(draw_one, order)))
    except BaseException:
        # Ctrl-C (or a failure here): stop the workers now rather than wait for their figures
        for process in list(getattr(pool, "_processes", {}).values()):
            process.terminate()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown()
    return {job.figure: outcomes[job.figure] for job in todo}

