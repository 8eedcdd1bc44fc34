"""tenbult1993 end to end: every variant of the paper config runs (short), and the figure kinds draw."""

import numpy as np
import pandas as pd
import pytest
from hydra import compose, initialize_config_dir

from repro.config.schema import CONF_DIR, register
from repro.experiments import simulate
from repro.papers.tenbult1993.figures import compare_estimates, late_zoom, sweep_k, sweep_values
from repro.results import Result


def _experiment_cfg(name, *extra):
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        paper = compose(config_name="config", overrides=["paper=tenbult1993"])
        overrides = list(paper.paper.experiments[name].overrides)
        return compose(config_name="config", overrides=["paper=tenbult1993", *overrides, *extra])


# one experiment per variant: constant / time-varying Lambda, direct / composite, analytical / weak /
# numerical (Lagrange and filtered), continuous / sampled, noise + saturation, Coulomb friction
@pytest.mark.parametrize("name, extra", [
    ("fig3", ()), ("fig8", ()), ("fig12", ()), ("fig14", ()), ("fig15", ()),
    ("fig15", ("controller.numerical_method=filtered",)), ("fig16", ()), ("fig17", ()),
])
def test_each_variant_runs(name, extra):
    cfg = _experiment_cfg(name, "sim.duration=0.2", *extra)
    res = simulate(cfg, name)
    assert res.ok, res.message
    d = res.data
    assert np.all(np.isfinite(d[["e_s", "e_e", "u1", "u2", "p1_hat", "p4_hat"]].to_numpy()))
    if name == "fig16":
        assert np.all(np.abs(d["u1"]) <= 10.0) and np.all(np.abs(d["u2"]) <= 50.0)


def test_numerical_derivatives_follow_the_analytical_ones_when_sampled():
    """Lagrange (C.7) derivatives of the sampled q_ur agree with the analytical q_ur' to O(h^2)."""
    cfg = _experiment_cfg("fig15", "sim.duration=0.3")
    res = simulate(cfg, "fig15")
    d = res.data.iloc[5:]
    h = 0.01
    fd = np.gradient(res.data["q_ur"].to_numpy(), h)[5:-1]
    np.testing.assert_allclose(d["q_ur_dot"].to_numpy()[:-1], fd, atol=0.05 * (1 + np.abs(fd).max()))


def test_numerical_differentiation_needs_a_sampled_controller():
    cfg = _experiment_cfg("fig15", "sim.duration=0.1", "integrator=rk45", "integrator.hold=false")
    with pytest.raises(ValueError, match="integrator.hold=true"):
        simulate(cfg, "fig15")


def _result(name, k_like, k=10.0):
    t = np.linspace(0.0, 50.0, 501)
    e = 1e-3 * k_like * np.sin(t)
    data = pd.DataFrame({"t": t, "e_s": e, "e_e": -e, "p1_hat": 3.0 + 0 * t, "p2_hat": 3.0 + 0 * t,
                         "p3_hat": 15.0 + 0 * t, "p4_hat": 5.0 + 0 * t, "p34_hat": 20.0 + 0 * t})
    return Result(name, data, {"grid": {"model.k": k}}, "ok", "", 0.0, 50.0)


def test_sweep_figure_reads_every_experiment(tmp_path):
    results = {"b": _result("b", 2.0, 1e4), "a": _result("a", 1.0, 10.0)}
    spec = {"experiments": ["b", "a"], "t_min": 40.0, "title": "sweep"}
    rows = sweep_values(spec, results)
    assert [r["k"] for r in rows] == [10.0, 1e4]
    assert rows[1]["e_abs_max"] == pytest.approx(2 * rows[0]["e_abs_max"])
    assert rows[0]["p34"] == pytest.approx(20.0)
    notes = sweep_k(spec, results, tmp_path / "s.png")
    assert (tmp_path / "s.png").stat().st_size > 0 and "k = 10" in notes[0]
    compare_estimates({"experiments": ["a", "b"], "labels": ["x", "y"]}, results, tmp_path / "c.png")
    assert (tmp_path / "c.png").stat().st_size > 0
    clipped = compare_estimates({"experiments": ["a", "b"], "ylims": [None, None, None, [-1.0, 9.0]]},
                                results, tmp_path / "d.png")
    assert clipped == ["p4_hat axis clipped to [-1, 9]"]


def test_sweep_figure_reads_a_short_run_over_its_last_fifth(tmp_path):
    """A horizon shorter than t_min (sim.duration on the command line) still gives a figure, and says so."""
    short = _result("a", 1.0)
    short = Result("a", short.data[short.data["t"] <= 10.0].reset_index(drop=True), short.scalars, "ok", "",
                   0.0, 10.0)
    spec = {"experiments": ["a"], "t_min": 40.0}
    assert sweep_values(spec, {"a": short})[0]["t_from"] == pytest.approx(8.0)
    notes = sweep_k(spec, {"a": short}, tmp_path / "s.png")
    assert "last fifth" in notes[1] and (tmp_path / "s.png").stat().st_size > 0


def test_late_zoom_reads_the_window_only(tmp_path):
    t = np.linspace(0.0, 50.0, 2501)
    big_then_small = np.where(t < 10.0, 4.0, 1e-4) * np.sin(t)
    res = Result("a", pd.DataFrame({"t": t, "e_s": big_then_small, "e_e": 0.0 * t}), {}, "ok", "", 0.0, 50.0)
    short = Result("b", pd.DataFrame({"t": t[:1001], "e_s": big_then_small[:1001], "e_e": 0.0 * t[:1001]}),
                   {}, "ok", "", 0.0, 20.0)
    notes = late_zoom({"experiments": ["a", "b"]}, {"a": res, "b": short}, tmp_path / "z.png")
    assert (tmp_path / "z.png").stat().st_size > 0
    peak = float(notes[0].rsplit("= ", 1)[1])
    assert peak == pytest.approx(1e-4 * np.max(np.abs(np.sin(t[t >= 40.0]))), rel=1e-3)
    assert "before the zoom window" in notes[1]
