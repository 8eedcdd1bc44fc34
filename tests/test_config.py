"""Config composition: the paper composes, experiments re-compose, bad input is refused by name."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from hydra import compose, initialize_config_dir
from hydra.errors import HydraException
from omegaconf import DictConfig
from omegaconf.errors import OmegaConfBaseException

from repro.cli import CONF_DIR
from repro.config.schema import register
from repro.experiments import build
from repro.errors import UserError
from repro.plan import make_plan, merge_overrides, user_overrides


@pytest.fixture(autouse=True)
def hydra_context() -> Iterator[None]:
    """An initialised Hydra with the project's config folder and schemas."""
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        yield


def cfg(*overrides: str) -> DictConfig:
    """The composed top-level config."""
    return compose(config_name="config", overrides=list(overrides))


def test_paper_composes_with_all_groups() -> None:
    """The default paper selects model, controller, integrator and trajectory, all buildable."""
    c = cfg("paper=veldpaus1996")
    assert c.paper.key == "veldpaus1996"
    assert set(c.paper.experiments) == {"fig3", "fig4", "fig5", "fig6", "floquet", "floquet_simulated", "fig7",
                                          "fig7_projected", "fig8", "fig4_kp_x10"}
    assert set(c.paper.figures) == {"fig3", "fig4", "fig5", "fig6", "floquet", "floquet_simulated", "fig7",
                                      "fig7_projected", "fig8"}
    model = build(c.model)
    assert model.k == pytest.approx(460.0)  # "0.46 N/mm" at the rims (NOTES.md sec. 3)
    assert build(c.integrator).dt == pytest.approx(0.01)


def test_experiment_overrides_then_command_line() -> None:
    """An experiment's overrides apply, and a command-line override of the same key wins."""
    base = cfg("paper=veldpaus1996")
    # the experiments' own runs (a negative control's overrides come after the command line's)
    planned = {k: r for k, r in make_plan(base, ["integrator.dt=0.005", "model.k=1.0"]).runs.items()
               if r.role == "experiment"}
    assert planned["fig5"].cfg.integrator._target_.endswith("AdaptiveRK")
    assert planned["fig3"].cfg.integrator._target_.endswith("Euler")
    assert all(p.cfg.integrator.dt == 0.005 for p in planned.values() if p.kind == "simulate")
    assert all(p.cfg.model.k == 1.0 for p in planned.values())
    assert planned["fig8"].cfg.sim.duration == 40.0
    swapped = make_plan(base, ["integrator=rk4"]).runs
    assert all(p.cfg.integrator._target_.endswith("RK4") for p in swapped.values()
               if p.role == "experiment" and p.kind == "simulate")


def test_merge_overrides_later_wins_and_hydra_keys_are_dropped() -> None:
    """Overrides merge by key; hydra.*, experiment and results_dir do not shape experiments."""
    assert merge_overrides(["a=1", "b=2"], ["a=3"]) == ["b=2", "a=3"]
    assert user_overrides(["hydra/launcher=joblib", "experiment=fig3", "results_dir=/x", "model.k=2"]) \
        == ["model.k=2"]


def test_unknown_key_is_refused_naming_it() -> None:
    """A key that the schema does not have is refused."""
    with pytest.raises((HydraException, OmegaConfBaseException), match="foo"):
        cfg("model.foo=1")


def test_wrong_type_is_refused_naming_the_key() -> None:
    """A value of the wrong type is refused with the key."""
    with pytest.raises((HydraException, OmegaConfBaseException), match="model.k"):
        cfg("model.k=abc")


def test_unknown_paper_lists_what_exists() -> None:
    """An unknown paper lists the available ones."""
    with pytest.raises(HydraException, match="veldpaus1996"):
        cfg("paper=nope")


def test_unknown_experiment_lists_what_exists() -> None:
    """An unknown experiment id lists the paper's experiments."""
    with pytest.raises(UserError, match="fig3, fig4"):
        make_plan(cfg("experiment=fig99"), [])


@pytest.mark.parametrize("override, key", [
    ("model.k=-1", "model.k"),
    ("model.m_t=0", "model.m_t"),
    ("integrator.dt=0", "integrator.dt"),
    ("integrator.dt=-0.01", "integrator.dt"),
    ("controller.Lambda=[1,2,3]", "controller.Lambda"),
    ("controller.K_D=[1,-1,1]", "controller.K_D"),
    ("controller.reference=foo", "controller.reference"),
    ("trajectory.radius=0", "trajectory.radius"),
    ("sim.duration=0", "sim.duration"),
])
def test_meaningless_values_name_the_key(override: str, key: str) -> None:
    """Physically meaningless values fail before any work, naming the key."""
    with pytest.raises(UserError, match=key.replace(".", r"\.")):
        make_plan(cfg("experiment=fig3", override), [override])
