"""The plan stage: every bad input is refused before any work, naming the key; bases and grids expand;
claims and figures are checked against what the experiments declare."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from hydra import compose, initialize_config_dir
from omegaconf import DictConfig, OmegaConf

from repro.cli import CONF_DIR
from repro.config.schema import PaperConf, register
from repro.errors import UserError
from repro.plan import expand_experiments, expand_ids, make_plan


@pytest.fixture(autouse=True)
def hydra_context() -> Iterator[None]:
    """An initialised Hydra with the project's config folder and schemas."""
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        yield


def cfg(*overrides: str) -> DictConfig:
    """The composed top-level config."""
    return compose(config_name="config", overrides=list(overrides))


def plan_of(*overrides: str):  # noqa: ANN201 - a Plan
    """make_plan with the overrides both composed and passed as the command line."""
    return make_plan(cfg(*overrides), list(overrides))


@pytest.mark.parametrize("overrides, key", [
    (("paper=penafernandez_dcsv", "experiment=aux16_case2", "controller.horizon=-1"), "horizon"),
    (("paper=fat2010", "experiment=known", "controller.Lambda=[-1,-1]"), "Lambda"),
    (("paper=raouf2013", "experiment=alpha2_above", "controller.alpha1=-5"), "alpha1"),
    (("paper=raouf2013", "experiment=stability", "controller.alpha1=-5"), "alpha1"),
    (("paper=veldpaus1996", "experiment=fig3", "sim.duration=inf"), "sim.duration"),
    (("paper=veldpaus1996", "experiment=fig3", "integrator.dt=1e-12"), "max_samples"),
    (("paper=veldpaus1996", "experiment=fig3", "sim.initial=sideways"), "sim.initial"),
    (("paper=veldpaus1996", "experiment=fig3", "sim.initial=given"), "sim.q0"),
    (("paper=veldpaus1996", "experiment=fig4", "sim.p0=[0,0]"), "sim.p0"),
    (("paper=veldpaus1996", "experiment=fig3", "model=rt_robot"), "fig3"),
    (("paper=veldpaus1996", "experiment=fig3", "~model"), "model is required"),
    (("paper=tenbult1993", "experiment=fig4", "sim.initial=given", "sim.p0=[0,0,0]"), "sim.p0"),
])
def test_bad_input_is_refused_at_plan_time(overrides: tuple[str, ...], key: str) -> None:
    """Each of these reached the simulation before the plan stage; now each is a one-line UserError."""
    with pytest.raises(UserError, match=key) as info:
        plan_of(*overrides)
    assert "\n" not in str(info.value)


def test_a_work_bound_can_be_raised() -> None:
    """max_samples bounds sim.duration / integrator.dt; raising it accepts the same run."""
    with pytest.raises(UserError, match="max_samples"):
        plan_of("experiment=fig3", "sim.duration=100", "max_samples=1000")
    assert plan_of("experiment=fig3", "sim.duration=100", "max_samples=20000").selected == ("fig3",)


def test_unknown_signal_of_a_figure_is_refused() -> None:
    """A figure panel that names a column no experiment declares is refused, naming the figure."""
    with pytest.raises(UserError, match=r"paper\.figures\.fig3.*no_such_signal"):
        plan_of("experiment=fig3", "paper.figures.fig3.panels.0.y=[no_such_signal]")


def test_unknown_experiment_kind_is_refused() -> None:
    """A kind is a registered short name, never an import path."""
    with pytest.raises(UserError, match="registered"):
        plan_of("experiment=fig3", "paper.experiments.fig3.kind=os.system")


def _paper(experiments: dict) -> DictConfig:
    return OmegaConf.merge(OmegaConf.structured(PaperConf), {"key": "x", "experiments": experiments})


def test_bases_and_grids_expand() -> None:
    """A base's overrides come first (its key replaced by the child's), a grid gives one run per value,
    ids from the template, and the grid's name stands for its runs."""
    paper = _paper({
        "_b": {"abstract": True, "overrides": ["a=1", "b=2"]},
        "one": {"base": "_b", "overrides": ["b=3"], "expect": "diverged"},
        "sw": {"base": "one", "grid": {"k": [10.0, 100.0]}, "id": "sw{k}", "expect": "ok"},
        "pair": {"grid": {"k": [1, 2], "s": ["u", "v"]}},
    })
    exps, grids = expand_experiments(paper)
    assert "_b" not in exps
    assert exps["one"].overrides == ("a=1", "b=3") and exps["one"].expect == "diverged"
    assert grids["sw"] == ["sw10", "sw100"]
    assert exps["sw100"].overrides == ("a=1", "b=3", "k=100") and exps["sw100"].grid == (("k", 100.0),)
    assert exps["sw10"].expect == "ok"
    assert grids["pair"] == ["pair_1_u", "pair_1_v", "pair_2_u", "pair_2_v"]
    assert expand_ids(["one", "sw"], exps, grids, "x") == ["one", "sw10", "sw100"]
    with pytest.raises(UserError, match="unknown experiment 'nope'"):
        expand_ids(["nope"], exps, grids, "claim")


def test_base_cycles_and_unknown_bases_are_refused() -> None:
    with pytest.raises(UserError, match="cycle"):
        expand_experiments(_paper({"a": {"base": "b"}, "b": {"base": "a"}}))
    with pytest.raises(UserError, match="unknown experiment 'c'"):
        expand_experiments(_paper({"a": {"base": "c"}}))
    with pytest.raises(UserError, match="expect"):
        expand_experiments(_paper({"a": {"expect": "maybe"}}))


def test_tenbult_seed_and_k_runs_are_grids() -> None:
    """The noise realisations and the stiffness sweep are grids (no hand-written copies)."""
    exps, grids = expand_experiments(cfg("paper=tenbult1993").paper)
    assert grids["fig16_seed"] == ["fig16_seed2", "fig16_seed3", "fig16_seed4", "fig16_seed5"]
    assert grids["sweep_k"] == ["sweep_k10", "sweep_k100", "sweep_k1000", "sweep_k10000", "sweep_k100000"]
    assert "plant.noise_seed=3" in exps["fig16_seed3"].overrides
    assert exps["fig16"].expect == "ok" and exps["fig16_seed3"].expect == "ok"  # bounded on the chosen trajectory


def test_tenbult_integration_tolerance_alternatives_follow_each_experiment() -> None:
    """The declared integration tolerance: ``atol_is_tol`` sets each adaptive experiment's atol to null
    (AdaptiveRK then takes its own rtol: 1e-4 for fig4, 1e-3 for fig5), ``tight`` sets 1e-7 / 1e-9; the
    fixed-step RK4 experiments have no tolerance and keep their own runs; the copy's values equal Hydra's
    compose of the merged overrides."""
    from repro.plan import _Composer

    plan = plan_of("paper=tenbult1993", "sensitivity=true")
    tol = {"fig4": 1e-4, "fig5": 1e-3, "fig8": 1e-4, "fig9": 1e-3}
    for name, rtol in tol.items():
        loose = plan.runs[f"{name}@alt:integration_tolerance/atol_is_tol"].cfg["integrator"]
        tight = plan.runs[f"{name}@alt:integration_tolerance/tight"].cfg["integrator"]
        assert plan.runs[name].cfg["integrator"]["atol"] == 1e-6
        assert (loose["rtol"], loose["atol"]) == (rtol, None), name
        assert (tight["rtol"], tight["atol"]) == (1e-7, 1e-9), name
    assert not [r for r in plan.runs if r.startswith(("fig14@", "fig15@", "fig16@"))
                and "integration_tolerance" in r]
    cplan = plan.judged["lagrange_fairly_bad"]  # a fig15 (RK4) claim: its alternative runs are its own
    assert set(cplan.alternatives[("integration_tolerance", "tight")].values()) == set(cplan.runs.values())
    assert plan.integration_check is not None and plan.integration_check.id == "integration_tolerance/tight"
    # every other alternative is run under the check too: the reading's overrides, then the check's
    cp = plan.judged["fig5_error_after_transient"]
    run = plan.runs[cp.checked[("trajectory", "w2")]["fig5"]]
    assert run.id == "fig5@alt:trajectory/w2+integration_tolerance/tight"
    assert (run.cfg["integrator"]["rtol"], run.cfg["trajectory"]["w_s"]) == (1e-7, 2.0)
    # a reading that leaves fig5 as it is (its Gamma is already 10): the check's own run of fig5
    cp = plan.judged["fig5_p3_plus_p4"]
    assert cp.alternatives[("composite_gain", "equal_gain_10")] == {"fig5": "fig5"}
    assert cp.checked[("composite_gain", "equal_gain_10")] == {"fig5": "fig5@alt:integration_tolerance/tight"}
    assert not [k for k in cp.checked if k[0] == "integration_tolerance"]  # the check's own assumption
    assert cplan.checked[("trajectory", "w2")] == cplan.alternatives[("trajectory", "w2")]  # RK4: no tolerance
    composer = _Composer("tenbult1993", plan.experiments, [], 10**9)
    more = ("integrator.atol=null",)
    fast = OmegaConf.to_container(composer.compose("fig5", more), resolve=True)
    full = OmegaConf.to_container(composer._compose("fig5", more), resolve=True)
    full.pop("paper")
    assert fast == full and fast["integrator"]["atol"] is None


def test_a_plan_from_resolved_plain_data_equals_one_from_the_composed_config() -> None:
    """``paper=all`` plans each paper from its composed config kept as resolved plain data (the plan
    memo's top config, and a plan sent back from a worker process): every run, every claim's alternative
    and checked runs are the same as from Hydra's composed config (an override string holding an
    interpolation would be resolved a second time there)."""
    import json

    from repro.config.data import from_data

    task = ["paper=tenbult1993", "sensitivity=true"]
    direct = plan_of(*task)
    data = json.loads(json.dumps(OmegaConf.to_container(cfg(*task), resolve=True)))
    via = make_plan(from_data(data), task)  # as repro.cli._paper_config makes it from the plan memo
    assert {k: r.cache_key() for k, r in via.runs.items()} == {k: r.cache_key() for k, r in direct.runs.items()}
    for cid, cp in direct.judged.items():
        assert via.judged[cid].alternatives == cp.alternatives and via.judged[cid].checked == cp.checked, cid


def test_an_integration_check_must_name_a_declared_alternative() -> None:
    with pytest.raises(UserError, match="paper.integration_check: 'integration_tolerance/loose'"):
        plan_of("paper=tenbult1993", "paper.integration_check=integration_tolerance/loose")
    assert plan_of("paper=veldpaus1996", "experiment=fig3").integration_check is None


def test_partial_plan_judges_only_claims_whose_experiments_all_run() -> None:
    """experiment=fig3 judges the fig3 claims; a claim over fig5 and fig3 is left to the full run."""
    plan = plan_of("paper=veldpaus1996", "experiment=fig3")
    assert plan.selected == ("fig3",)
    assert all(set(c.runs) == {"fig3"} for c in plan.judged.values())
    assert "fig3_error_max" in plan.judged and "fig5_rk_does_not_improve" not in plan.judged
    assert set(plan.figures) == {"fig3"}


def test_a_plan_made_in_a_worker_process_comes_back_whole() -> None:
    """paper=all plans in worker processes: a Plan pickles (its paper node as plain data, the typed
    config nodes do not pickle) and comes back with the same runs, keys, claims and paper text."""
    import pickle

    plan = plan_of("paper=tenbult1993", "sim.duration=0.3")
    back = pickle.loads(pickle.dumps(plan))
    assert OmegaConf.get_type(plan.paper) is PaperConf  # the typed node, which does not pickle as is
    assert OmegaConf.to_container(back.paper) == OmegaConf.to_container(plan.paper, resolve=True)
    assert back.paper.title == plan.paper.title and list(back.paper.figures) == list(plan.paper.figures)
    assert {k: r.cache_key() for k, r in back.runs.items()} == {k: r.cache_key() for k, r in plan.runs.items()}
    assert back.claims == plan.claims and back.declared == plan.declared and back.figures == plan.figures
    assert [r.id for r in back.compute] == [r.id for r in plan.compute]


def test_value_overrides_on_a_copy_equal_a_full_composition() -> None:
    """Controls and alternatives set values on a copy of the experiment's composed config; for every one
    of veldpaus1996 and raouf2013 that equals Hydra's compose of the merged override list."""
    from repro.plan import _Composer, _is_value

    for key in ("veldpaus1996", "raouf2013"):
        base = cfg(f"paper={key}")
        plan = make_plan(base, [f"paper={key}"])
        composer = _Composer(key, plan.experiments, [], 10**9)
        checked = 0
        for run in plan.runs.values():
            if run.role == "experiment":
                continue
            more = tuple(o for c in plan.claims for ctl in c.controls
                         if run.id.endswith(f"@control:{ctl.id}") for o in ctl.overrides) or tuple(
                o for a in plan.assumptions for alt, ovs in a.alternatives
                if run.id.endswith(f"@alt:{a.id}/{alt}") for o in ovs)
            if not more or not all(map(_is_value, more)):
                continue
            fast = OmegaConf.to_container(composer.compose(run.experiment, more), resolve=True)
            full = OmegaConf.to_container(composer._compose(run.experiment, more), resolve=True)
            full.pop("paper")
            assert fast == full, (key, run.id)
            checked += 1
        assert checked > 5, key


def test_split_composition_equals_hydra_for_every_experiment() -> None:
    """Each experiment's config is Hydra's composition of its group choices with its value overrides set
    on a copy; for every experiment of every paper (and an override that adds a key) that equals Hydra's
    compose of the whole merged override list."""
    from repro.plan import _Composer

    for key in ("veldpaus1996", "tenbult1993", "raouf2013", "fat2010", "penafernandez_dcsv"):
        plan = make_plan(cfg(f"paper={key}"), [f"paper={key}"])
        composer = _Composer(key, plan.experiments, ["model.k=1.0"] if key == "veldpaus1996" else [],
                             10**9)
        for name in plan.experiments:
            fast = OmegaConf.to_container(composer.compose(name), resolve=True)
            full = OmegaConf.to_container(composer._compose(name, ()), resolve=True)
            assert full.pop("paper")["key"] == key and "paper" not in fast  # the Plan's, not a run's
            assert fast == full, (key, name)
        assert len(composer._groups) < len(plan.experiments), key  # shared group compositions
