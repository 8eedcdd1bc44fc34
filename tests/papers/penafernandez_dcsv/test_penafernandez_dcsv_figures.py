"""penafernandez_dcsv's figure kinds on hand-made Results: files written, notes that say what is drawn."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from repro.papers.penafernandez_dcsv.figures import paths_3d, stick_figures, violation_panels
from repro.results import Result


def _run(name: str, scale: float) -> Result:
    t = np.round(np.arange(0.0, 2.0 + 1e-9, 0.01), 10)
    s = t / 2.0
    cols: dict[str, np.ndarray] = {"t": t}
    q = np.outer(s, [0.3, -0.8, 1.2, -0.5, 0.9, 0.4, 0.3])
    for i in range(7):
        cols[f"q{i + 1}"] = q[:, i]
        cols[f"qd{i + 1}"] = np.full_like(t, 0.1 * (i + 1))
    for i in range(7):
        for k, a in enumerate("XYZ"):
            cols[f"o{i}_{a}"] = 0.1 * i + 0.05 * k * s
    cols.update({"X": s, "Y": -s, "Z": 0.5 * s, "X_d": s, "Y_d": -s, "Z_d": 0.5 * s,
                 "e_pos": scale * np.sin(np.pi * s) ** 2, "violation": scale * (1.0 + s)})
    return Result(name, pd.DataFrame(cols), {}, "ok", "", 0.0, 2.0)


def test_fig6_log_axis_with_the_printed_formula(tmp_path: Path) -> None:
    results = {"a": _run("a", 1e-3), "b": _run("b", 1e-12)}
    spec = {"experiments": ["a", "b"], "panels": [{"experiments": ["a", "b"], "paper_scale": 1e-6}],
            "title": "fig6"}
    notes = violation_panels(spec, results, tmp_path / "fig6.png")
    assert (tmp_path / "fig6.png").stat().st_size > 0
    assert len(notes) == 2 and "printed-formula (rounding)" in notes[0]
    # the printed formula is zero in exact arithmetic: its drawn maximum is rounding, far below the rates
    assert float(notes[1].split("rounding) ")[1].split()[0]) < 1e-9


def test_fig5_and_stick_figures_at_milliseconds(tmp_path: Path) -> None:
    results = {"a": _run("a", 1e-3), "b": _run("b", 2e-3)}
    notes = paths_3d({"experiments": ["a", "b"], "start": [0, 0, 0], "end": [1, -1, 0.5]}, results,
                     tmp_path / "fig5.png")
    assert notes == ["a: max |p_d - p| = 1 mm", "b: max |p_d - p| = 2 mm"]
    assert stick_figures({"experiments": ["a"], "times_ms": [0.05, 175.5, 1716.0]}, results,
                         tmp_path / "fig3.png") == []
    # a printed time read as seconds would be outside the 2 s run: said in the notes
    outside = stick_figures({"experiments": ["a"], "times_ms": [1128.2e3]}, results, tmp_path / "bad.png")
    assert outside and "outside the run" in outside[0]
