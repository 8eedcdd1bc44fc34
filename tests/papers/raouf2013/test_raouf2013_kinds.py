"""raouf2013's own pieces: the analysis experiments, the paper config."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from hydra import compose, initialize_config_dir
from numpy.testing import assert_allclose
from omegaconf import DictConfig

from repro.cli import CONF_DIR
from repro.config.schema import register
from repro.experiments import build
from repro.integrators import AdaptiveRK
from repro.papers.raouf2013.kinds import nyquist_diagram, sector_analysis, stability


@pytest.fixture()
def hydra_context() -> Iterator[None]:
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        yield


def paper_cfg(*overrides: str) -> DictConfig:
    return compose(config_name="config", overrides=["paper=raouf2013", *overrides])


def test_paper_config_composes(hydra_context: None) -> None:
    c = paper_cfg()
    assert set(c.paper.experiments) == {"fig8", "exact", "radau", "damping", "alpha2_above", "stability", "nyquist",
                                        "closed_loop", "alpha2_0p91", "alpha2_0p93", "alpha1_0p90", "alpha1_1p03",
                                        "alpha1_1p10", "floquet", "sector"}
    assert {"fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11", "floquet", "sector"} <= set(c.paper.figures)
    integrator = build(c.integrator)
    assert isinstance(integrator, AdaptiveRK) and integrator.method == "LSODA" and not integrator.hold
    assert build(c.trajectory).period == pytest.approx(4.0)
    # the rigidity sweep of the issue: one number for both links
    assert build(paper_cfg("model.EI=5").model).EI == (5.0, 5.0)


def test_stability_experiment(hydra_context: None) -> None:
    res = stability(paper_cfg(), "stability")
    s = res.scalars
    assert res.ok
    assert_allclose(s["alpha2_c"], s["alpha2_c_formula"], atol=1e-9)
    assert_allclose(s["alpha1_c"], s["alpha1_c_formula"], atol=1e-9)
    assert s["alpha1_c_min_along"] <= s["alpha1_c"] <= s["alpha1_c_max_along"] + 1e-12
    assert 0.9 < s["alpha2_c"] < 1.0
    # below the critical weight both eigenvalues have negative real parts, above it one is positive
    d = res.data
    below, above = d["alpha"] < s["alpha2_c"] - 1e-3, d["alpha"] > s["alpha2_c"] + 1e-3
    assert (d.loc[below, "link2_eig2_re"] < 0).all() and (d.loc[above, "link2_eig2_re"] > 0).all()


def test_nyquist_experiment(hydra_context: None) -> None:
    res = nyquist_diagram(paper_cfg("controller.alpha2=0.8"), "nyquist")
    assert res.scalars["alpha2"] == pytest.approx(0.8)
    assert_allclose(res.scalars["static_gain"], res.scalars["expected_static_gain"], rtol=1e-10)


def test_closed_loop_tracks_below_and_diverges_above_the_critical_weight(hydra_context: None) -> None:
    """alpha2 = 0.9: the paper's laws track (joint errors well inside fig. 11's axes); alpha2 = 0.95 >
    alpha2_c: the run diverges within milliseconds (the fast closed-loop pole crosses to the right)."""
    from repro.experiments import simulate
    from repro.papers.raouf2013.kinds import simulate_unstable

    ok = simulate(paper_cfg("sim.duration=0.6", "integrator.dt=0.02"), "fig8")
    assert ok.status == "ok"
    assert ok.data["e_r1"].abs().max() < 5e-3 and ok.data["e_r2"].abs().max() < 5e-3
    bad = simulate_unstable(paper_cfg("sim.duration=0.2", "controller.alpha2=0.95"), "alpha2_above")
    assert bad.status == "diverged" and bad.scalars["diverged"] == 1.0 and bad.scalars["t_diverged"] < 0.05


def test_figure_kinds_draw_from_results(hydra_context: None, tmp_path) -> None:
    """fig6 and fig7 are drawn from the analysis Results alone; their notes carry the critical weights."""
    from repro.papers.raouf2013.figures import eigenvalues, nyquist_and_eigenvalues

    results = {"stability": stability(paper_cfg(), "stability"),
               "nyquist": nyquist_diagram(paper_cfg(), "nyquist")}
    notes6 = nyquist_and_eigenvalues({"experiments": ["nyquist", "stability"], "paper_alpha_c": 0.92,
                                      "paper_ylim": [0.0, 2500.0]}, results, tmp_path / "f6.png")
    notes7 = eigenvalues({"experiments": ["stability"], "link": 1, "paper_ylim": [-500.0, 2000.0]}, results,
                         tmp_path / "f7.png")
    assert (tmp_path / "f6.png").stat().st_size > 0 and (tmp_path / "f7.png").stat().st_size > 0
    assert f"{results['stability'].scalars['alpha2_c']:.6f}" in notes6[1]
    assert f"{results['stability'].scalars['alpha1_c']:.6f}" in notes7[1]
    # the paper's format: link 2's |lambda| reaches the printed 2500 1/s just below the singular weight,
    # link 1's nowhere in [0, 1]
    assert "reaches the top of the printed axis at alpha2 = 0.92" in notes6[0]
    assert "nowhere in [0, 1]" in notes7[0]


def test_stability_modulus_is_sqrt_k_over_m(hydra_context: None) -> None:
    """Figs. 6b/7 in the paper's format: |lambda| of the complex pair is sqrt(K/m~) (product of the roots)."""
    d = stability(paper_cfg(), "stability").data
    for link in (1, 2):
        lam = d[f"link{link}_eig1_re"].to_numpy() + 1j * d[f"link{link}_eig1_im"].to_numpy()
        pair = np.abs(lam.imag) > 0
        assert pair.sum() > 100
        assert_allclose(np.abs(lam[pair]), d[f"link{link}_sqrt_k_over_m"].to_numpy()[pair], rtol=1e-9)


def test_sector_experiment(hydra_context: None) -> None:
    s = sector_analysis(paper_cfg(), "sector").scalars
    assert s["harmonic_residual"] < 1e-10
    assert 0.5 < s["sector_ratio_max"] <= 1.0
    assert_allclose(s["small_gain_margin"], s["inv_hinf_G"] / s["k_paper"], rtol=1e-12)
    assert_allclose(s["small_gain_margin"], 1.0 / 0.015885, rtol=2e-3)  # regression
    assert sector_analysis(paper_cfg("model.zeta=[0.0,0.0]"), "sector").scalars["small_gain_margin"] == 0.0


@pytest.mark.slow
def test_rigid_arm_control_is_converged_under_radau(hydra_context: None) -> None:
    """The rigid_arm control (EI = 1e4) of e_r1_bound / e_r2_bound is integrated with Radau: at the paper's
    tolerances its largest joint errors agree with a 1000 x tighter integration to 1 %, so the value the
    control reports is the arm's, not the solver's (LSODA at rtol 1e-6 reports 3.6 x and 28 x the
    converged e_r1, e_r2: its own noise; NOTES.md, "Negative controls"). The whole 4 s run (e_r2, 2e-7 rad,
    agrees to 2.5 % only over its first 1.5 s)."""
    from repro.experiments import simulate

    rigid = ("model.EI=1.0e4", "integrator.method=Radau")
    paper = simulate(paper_cfg(*rigid), "fig8")
    tight = simulate(paper_cfg(*rigid, "integrator.rtol=1e-9", "integrator.atol=1e-12"), "fig8")
    assert paper.status == tight.status == "ok"
    for signal in ("e_r1", "e_r2"):
        assert_allclose(paper.data[signal].abs().max(), tight.data[signal].abs().max(), rtol=1e-2)
    assert tight.data["e_r1"].abs().max() < 1e-5  # far below the claim's range [5e-4, 5e-3]: fails
