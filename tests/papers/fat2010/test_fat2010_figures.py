"""fat2010's figure kinds on hand-made results: the data on their own scale, the printed range marked."""

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from repro.papers.fat2010.figures import estimates_on_own_scale, sweep_kd  # noqa: E402
from repro.plotting import KEEP_FIGURES  # noqa: E402
from repro.results import Result  # noqa: E402


def test_fig5_panel_is_not_clipped_to_the_printed_axis(tmp_path):
    """The true D11 reaches 0.829 above the printed 0..0.8 axis: the panel's y range covers it and the
    caption says where the data lie against the printed range."""
    t = np.linspace(0.0, 10.0, 51)
    data = pd.DataFrame({"t": t, "D11_hat": 0.5 + 0.0 * t, "D11": 0.46 + 0.369 * np.sin(np.pi * t / 20.0)})
    spec = {"experiments": ["run"], "title": "fig5", "panels": [
        {"y": "D11_hat", "ref": "D11", "ylabel": "D11", "paper_range": [0.0, 0.8]}]}
    kept: dict = {}
    token = KEEP_FIGURES.set(kept)
    try:
        notes = estimates_on_own_scale(spec, {"run": Result("run", data)}, tmp_path / "fig5.png")
    finally:
        KEEP_FIGURES.reset(token)
    ax = kept["fig5"].axes[0]
    lo, hi = ax.get_ylim()
    assert hi > data["D11"].max() > 0.8 and lo < 0.46
    assert (tmp_path / "fig5.png").exists()
    assert "[0, 0.8]" in notes[0] and "0.829" in notes[0]


def test_sweep_figure_reads_the_grid_value(tmp_path):
    t = np.linspace(0.0, 10.0, 51)
    runs = {f"kd{k:g}": Result(f"kd{k:g}", pd.DataFrame({"t": t, "e_x": 0.1 * np.exp(-k * t) + 1e-3, "e_y": 0 * t}),
                               {"grid": {"controller.K_d": k}}) for k in (0.1, 0.25, 5.0)}
    kept: dict = {}
    token = KEEP_FIGURES.set(kept)
    try:
        sweep_kd({"experiments": list(runs), "title": "sweep"}, runs, tmp_path / "sweep.png")
    finally:
        KEEP_FIGURES.reset(token)
    labels = [line.get_label() for line in kept["sweep"].axes[0].get_lines()]
    assert any("0.1 I (below" in s for s in labels) and any("0.25 I (at" in s for s in labels)
    assert any("5 I (above" in s for s in labels)
