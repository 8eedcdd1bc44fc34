"""The checks before any work: a sweep's jobs are checked as Hydra's compose of each job would."""

from __future__ import annotations

import hydra
import pytest
from hydra import compose, initialize_config_dir
from hydra.errors import HydraException
from omegaconf.errors import OmegaConfBaseException

from repro.cli import CONF_DIR
from repro.config.schema import register
from repro.errors import UserError
from repro.preflight import check_overrides, hydra_message, jobs_to_check

SWEEPS = [
    ["experiment=fig5", "model.k=0.2,0.46,1,5", "cache=false"],
    ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2", "model.k=0.2,5"],
    ["model.k=0.2,abc"], ["model.k=abc,0.2"], ["model.kk=1,2"], ["model.k=1,2", "model.kk=3"],
    ["integrator=rk4,nosuch"], ["model.k=1,x", "integrator=rk4,euler"],
    ["integrator=rk4,euler", "integrator.dt=0.01,abc"], ["model.w=[1,2,3],abc"],
    ["model.w.0=1,x", "model.w=[1,2,3]"], ["model.k=1,2", "+model.k=3"], ["model.k=1,2", "~model.k"],
    ["sim={duration:1},{duration:x}"], ["cache=true,maybe"], ["model.k=1,null"], ["jobs=1,x"],
    ["model.k=1,2", "hydra.launcher.n_jobs=1,x"], ["paper=veldpaus1996,tenbult1993", "model.k=1,2"],
    ["controller.K_P=[1,2,3],[1,x,3]"], ["sim.duration=1,-1"],
]


def composed_in_full(overrides: list[str]) -> str:
    """The second route: every job composed by Hydra, the first refusal as check_overrides words it."""
    jobs = jobs_to_check(overrides, True)
    with initialize_config_dir(str(CONF_DIR), version_base=None):
        for job in jobs:
            try:
                compose(config_name="config", overrides=job, return_hydra_config=True)
            except (HydraException, OmegaConfBaseException) as exc:
                return (f"sweep job {' '.join(job)}: " if len(jobs) > 1 else "") + hydra_message(exc)
    return "ok"


def checked(overrides: list[str]) -> str:
    try:
        check_overrides(CONF_DIR, overrides, True)
    except UserError as exc:
        return str(exc)
    return "ok"


@pytest.mark.parametrize("overrides", SWEEPS, ids=" ".join)
def test_sweep_check_is_composition_of_every_job(overrides: list[str]) -> None:
    """The same jobs accepted, and the same job refused with the same message, as when every job is
    composed in full (sim.duration=-1 composes: the plan refuses it, in its own job)."""
    register()
    assert checked(overrides) == composed_in_full(overrides)


def test_a_value_sweep_is_composed_once(monkeypatch: pytest.MonkeyPatch) -> None:
    """The jobs of a sweep of plain values are one composition and the values applied to copies of it;
    a swept group (or a refused value) is composed job by job."""
    register()
    calls: list[list[str]] = []
    real = hydra.compose

    def counted(*args: object, **kwargs: object) -> object:
        calls.append(list(kwargs["overrides"]))  # type: ignore[arg-type]
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(hydra, "compose", counted)
    check_overrides(CONF_DIR, ["experiment=fig5", "model.k=0.2,0.46,1,5", "cache=false"], True)
    assert calls == [["experiment=fig5", "model.k=0.2", "cache=False"]]  # as Hydra's sweeper words it
    calls.clear()
    check_overrides(CONF_DIR, ["integrator=rk4,euler", "model.k=1,2"], True)
    assert calls == [["integrator=rk4", "model.k=1"], ["integrator=euler", "model.k=1"],
                     ["integrator=euler", "model.k=2"]]
