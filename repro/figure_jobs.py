"""Drawing a paper's figures, in parallel processes when there are several to draw.

Each figure is drawn from its own runs' Results by its figure kind and written to its path; the figures
are independent, so they are drawn in worker processes (forked on Linux), one per core by default, each
returning the figure's notes. A figure that cannot be drawn is reported by its error, never raised: the
other figures are still drawn. Drawing is deterministic (the same Results give the same bytes), so a
figure drawn in a worker is the one drawn in this process.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

from repro.registry import get_figure_kind
from repro.results import Result
from repro.runner import jobs_for, worker_pool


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


def longest_first(todo: Sequence[FigureJob]) -> list[FigureJob]:
    """The jobs in the order to hand them to workers: the longest first, so that no worker is left with
    a long figure at the end (a figure's cost grows with the samples it plots)."""
    return sorted(todo, key=lambda job: -sum(int(r.data.size) for r in job.runs.values()))


def draw_figures(todo: Sequence[FigureJob], jobs: int = 1) -> dict[str, tuple[bool, list[str]]]:
    """Draw every job (module docstring): figure id -> (drawn, notes)."""
    workers = jobs_for(jobs, len(todo))
    if workers <= 1:
        return {job.figure: draw_one(job) for job in todo}
    order = longest_first(todo)
    with worker_pool(workers) as pool:
        outcomes = dict(zip((job.figure for job in order), pool.map(draw_one, order)))
    return {job.figure: outcomes[job.figure] for job in todo}

