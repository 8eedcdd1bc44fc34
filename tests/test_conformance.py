"""One conformance suite over every plugin: every model yaml, every controller yaml, every paper's
experiments, claims, figures, controls and assumptions (the shape of benchopt's ``benchopt test``)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import yaml
from hydra import compose, initialize_config_dir
from numpy.testing import assert_allclose

from repro.claims import load_claims
from repro.cli import CONF_DIR
from repro.config.schema import register
from repro.experiments import build
from repro.metrics import registry
from repro.plan import expand_experiments, load_assumptions, make_plan
from repro.registry import experiment_kinds, figure_kinds

ROOT = CONF_DIR.parent
PAPERS = sorted(p.stem for p in (CONF_DIR / "paper").glob("*.yaml") if p.stem != "all")
MODELS = sorted(p.stem for p in (CONF_DIR / "model").glob("*.yaml"))
CONTROLLERS = sorted(p.stem for p in (CONF_DIR / "controller").glob("*.yaml"))


@pytest.fixture(autouse=True)
def hydra_context() -> Iterator[None]:
    """An initialised Hydra with the project's config folder and schemas."""
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        yield


#: options a paper uses through its own kind rather than by name (fat2010's simulate_known)
_USED_THROUGH_A_KIND = {("controller", "known_robot"): "fat2010"}


def _paper_of(group: str, option: str) -> str:
    """A paper whose experiments use this group option (its default, or an experiment's override)."""
    if (group, option) in _USED_THROUGH_A_KIND:
        return _USED_THROUGH_A_KIND[(group, option)]
    for key in PAPERS:
        text = (CONF_DIR / "paper" / f"{key}.yaml").read_text()
        if f"/{group}: {option}" in text or f"{group}={option}" in text:
            return key
    raise AssertionError(f"no paper uses {group}={option}")


@pytest.mark.parametrize("name", MODELS)
def test_model_contract(name: str) -> None:
    """M symmetric positive definite, d/dt M - 2 C skew-symmetric (d/dt M by central differences along
    q'), forces and H of the right shapes, and the forward dynamics solve M q'' + C q' + forces = H u."""
    model = build(compose(config_name="config", overrides=[f"paper={_paper_of('model', name)}",
                                                          f"model={name}"]).model)
    rng = np.random.default_rng(7)
    n, m = int(model.n), int(model.m)
    for _ in range(3):
        q, qd, u = 0.3 * rng.normal(size=n), rng.normal(size=n), rng.normal(size=m)
        M = model.mass_matrix(q)
        assert M.shape == (n, n)
        assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())
        assert np.linalg.eigvalsh(M).min() > 0
        h = 1e-6
        Mdot = (model.mass_matrix(q + h * qd) - model.mass_matrix(q - h * qd)) / (2 * h)
        N = Mdot - 2 * model.coriolis_matrix(q, qd)
        assert_allclose(N + N.T, 0.0, atol=1e-5 * max(1.0, np.abs(Mdot).max()))
        assert model.forces(q, qd).shape == (n,)
        H = model.input_matrix(q)
        assert H.shape == (n, m)
        qdd = model.accelerations(q, qd, u)
        residual = M @ qdd + model.coriolis_matrix(q, qd) @ qd + model.forces(q, qd) - H @ u
        assert_allclose(residual, 0.0, atol=1e-8 * max(1.0, np.abs(H @ u).max()))
        assert len(model.output(q)) == len(model.output_names)
        assert isinstance(model.signals(q, qd), dict)


@pytest.mark.parametrize("name", CONTROLLERS)
def test_controller_contract(name: str) -> None:
    """Every controller yaml is used by some paper, builds there, and meets the Controller protocol."""
    key = _paper_of("controller", name)
    cfg = compose(config_name="config", overrides=[f"paper={key}", f"controller={name}"])
    exps, _ = expand_experiments(cfg.paper)
    model = build(cfg.model)
    controller = build(cfg.controller, model=model, trajectory=build(cfg.trajectory))
    for attr in ("n_z", "needs_hold", "initial_state", "evaluate", "signals", "desired_state", "sample"):
        assert hasattr(controller, attr), attr
    assert isinstance(controller.needs_hold, bool)
    assert exps


@pytest.mark.parametrize("key", PAPERS)
def test_paper_plans(key: str) -> None:
    """The whole paper plans: every experiment builds, every claim, figure and control resolves against
    what the experiments declare."""
    plan = make_plan(compose(config_name="config", overrides=[f"paper={key}"]), [f"paper={key}"])
    assert plan.selected and plan.judged
    assert set(plan.figures) == {str(f) for f in plan.paper.figures}


@pytest.mark.parametrize("key", PAPERS)
def test_paper_claims_assumptions_and_kinds_conform(key: str) -> None:
    """Issue 14's conformance: each reproduction claim has a control, each assumption an alternative;
    every metric, experiment kind and figure kind a paper names is registered."""
    cfg = compose(config_name="config", overrides=[f"paper={key}"])
    claims = load_claims(ROOT / "papers" / key / "claims.yaml")
    for c in claims:
        if c.status == "not-reproducible":
            assert c.reason, c.id
            continue
        assert c.metric in registry(), c.id
        assert c.experiments, c.id
        if c.kind == "reproduction":
            assert c.controls, f"{key}: reproduction claim {c.id} has no negative control"
            assert all(ctl.why for ctl in c.controls), c.id
    assumptions = load_assumptions(cfg.paper)
    assert assumptions, f"{key} declares no assumption"
    for a in assumptions:
        assert a.alternatives and a.text and a.reading and a.why, a.id
    exps, _ = expand_experiments(cfg.paper)
    assert {e.kind for e in exps.values()} <= set(experiment_kinds())
    raw = yaml.safe_load((CONF_DIR / "paper" / f"{key}.yaml").read_text())["paper"]["figures"]
    assert {str(f.get("kind", "panels")) for f in raw.values()} <= set(figure_kinds())


def test_weak_passes_are_reported_apart_never_as_reproduced() -> None:
    """A pass that also passes under every control is weak: the committed summary never counts it as
    reproduced, and REPORT.md marks it "pass (weak)". (Issue 14 aimed at no more than a tenth weak per
    paper; the second passes of tenbult1993 (4 of 24: the saturation never acts on the chosen trajectory)
    and penafernandez_dcsv (3 of 11: the MPC's gains are the horizon's, not the polytope's) found more, and
    they are reported, not hidden.)"""
    import json

    for key in PAPERS:
        metrics = json.loads((ROOT / "results" / key / "metrics.json").read_text())
        report = (ROOT / "results" / key / "REPORT.md").read_text()
        claims = metrics["claims"]
        passing = [c for c in claims.values() if c.get("kind") == "reproduction" and c["status"] == "pass"
                   and c.get("evaluated", True)]
        weak = [cid for cid, c in claims.items() if c.get("weak")]
        assert all(claims[cid]["status"] == "pass" and claims[cid]["kind"] == "reproduction" for cid in weak)
        assert metrics["summary"]["weak"] == len(weak), key
        assert metrics["summary"]["reproduced"] == len(passing) - len(weak), key
        for cid in weak:
            row = next(line for line in report.splitlines() if line.startswith(f"| `{cid}` |"))
            assert "pass (weak)" in row, (key, cid)


def test_every_model_and_controller_yaml_has_a_module() -> None:
    """Each group option's _target_ exists (registration would fail otherwise)."""
    for group in ("model", "controller", "integrator", "trajectory"):
        for path in (CONF_DIR / group).glob("*.yaml"):
            assert "_target_" in yaml.safe_load(Path(path).read_text()), path
