"""Tests for repro.figure_jobs: figures drawn in worker processes are the figures drawn in this one."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro.figure_jobs import FigureJob, draw_figures
from repro.results import Result


def _result(scale: float) -> Result:
    t = np.linspace(0.0, 2.0, 401)
    return Result("run", pd.DataFrame({"t": t, "x": scale * np.sin(3.0 * t), "y": scale * np.cos(t)}))


def _jobs(folder) -> list[FigureJob]:  # noqa: ANN001
    runs = {"a": _result(1.0), "b": _result(2.0), "c": _result(0.5)}
    spec = {"experiments": ["a"], "title": "t", "panels": [{"y": ["x", "y"]}]}
    jobs = [FigureJob(f"fig_{name}", {**spec, "experiments": [name]}, {name: res}, folder / f"fig_{name}.png")
            for name, res in runs.items()]
    bad = {"experiments": ["a"], "panels": [{"y": ["no_such_signal"]}]}
    return jobs + [FigureJob("fig_bad", bad, {"a": runs["a"]}, folder / "fig_bad.png")]


def test_parallel_drawing_gives_the_serial_bytes_and_notes(tmp_path) -> None:  # noqa: ANN001
    (tmp_path / "serial").mkdir()
    (tmp_path / "parallel").mkdir()
    serial = draw_figures(_jobs(tmp_path / "serial"), jobs=1)
    parallel = draw_figures(_jobs(tmp_path / "parallel"), jobs=2)
    assert list(parallel) == list(serial) == ["fig_a", "fig_b", "fig_c", "fig_bad"]  # the jobs' order
    assert parallel == serial
    for name in ("fig_a", "fig_b", "fig_c"):
        assert serial[name][0]
        assert (tmp_path / "serial" / f"{name}.png").read_bytes() == \
            (tmp_path / "parallel" / f"{name}.png").read_bytes()
    # a figure that cannot be drawn is reported, and the others are drawn all the same
    ok, notes = parallel["fig_bad"]
    assert not ok and notes[0].startswith("not drawn: ") and "no_such_signal" in notes[0]
    assert (tmp_path / "serial" / "fig_a.png").read_bytes() != (tmp_path / "serial" / "fig_b.png").read_bytes()
