"""fat2010's own experiment kind: the known-robot baseline (sec. 2.A) run from the FAT controller config.

The paper's experiments all compose ``controller=fat`` so that one command line such as
``repro paper=fat2010 controller.n_terms=11`` (or a sweep over it) is valid for every experiment. The
baseline experiments use the kind ``simulate_known``: it takes the keys the two
designs share (Lambda, K_d, omega_r, zeta_r, elbow) from ``cfg.controller`` and runs
``repro.controllers.known_robot.KnownRobot`` (eqs. 6-13) with them. A config whose controller already is
``KnownRobot`` (``repro paper=fat2010 controller=known_robot``) runs unchanged.
"""

from __future__ import annotations

from omegaconf import DictConfig, OmegaConf

from repro.experiments import declare_closed_loop, run_closed_loop
from repro.integrators.base import ProgressFn
from repro.registry import Declared, experiment_kind
from repro.results import Result

KNOWN_TARGET = "repro.controllers.known_robot.KnownRobot"
SHARED_KEYS = ("Lambda", "K_d", "omega_r", "zeta_r", "elbow")


def known_robot_config(cfg: DictConfig) -> DictConfig:
    """A copy of ``cfg`` whose controller is ``KnownRobot`` with the shared keys of ``cfg.controller``."""
    node = cfg.controller
    if node.get("_target_") == KNOWN_TARGET:
        return cfg
    missing = [k for k in SHARED_KEYS if k not in node]
    if missing:
        raise ValueError(f"controller needs {', '.join(missing)} for the known-robot baseline "
                         f"(controller._target_ = {node.get('_target_')!r})")
    known = OmegaConf.create({"_target_": KNOWN_TARGET,
                              **{k: OmegaConf.to_container(node, resolve=True)[k] for k in SHARED_KEYS}})
    out = OmegaConf.create(OmegaConf.to_container(cfg, resolve=True))
    out.controller = known
    return out


def _declare_known(cfg: DictConfig) -> Declared:
    return declare_closed_loop(known_robot_config(cfg))


@experiment_kind("simulate_known", declare=_declare_known)
def simulate_known(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """The ``simulate`` kind with the known-robot controller of sec. 2.A (module docstring)."""
    return run_closed_loop(known_robot_config(cfg), name, progress)
