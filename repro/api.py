"""The Python entry point: the CLI's own path (compose, plan, run, report) for notebooks and scripts.

(``list_papers``/``list_experiments``, not ``papers``/``experiments``: those names are the subpackage
``repro.papers`` and the module ``repro.experiments``, which would shadow functions of the same name.)

    import repro
    repro.list_papers()                                   # ['fat2010', 'penafernandez_dcsv', ...]
    repro.list_experiments("veldpaus1996")                # {'fig3': 'Euler at 100 Hz, ...', ...}
    out = repro.run("veldpaus1996", experiment="fig4", overrides=["model.k=1.0"])
    out.results["fig4"].data                         # the time series (pandas), .scalars, .status
    out.claims["fig4_circle_radius"]                 # value, paper, tolerance, status, weak, depends_on
    out.figures["fig4"]                              # a matplotlib Figure
    out.exit_code                                    # what `repro` would exit with

Bad input raises :class:`repro.errors.UserError` (the CLI's exit status 2) with the same message; the
other exit statuses are in ``exit_code``. Nothing needs ``sys.argv`` or a change of working directory.
With ``results_dir=None`` the report is written to a temporary folder (``out.folder``) and the
repository's ``results/`` is untouched.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import HydraException
from omegaconf.errors import OmegaConfBaseException

from repro import report
from repro.cache import ResultCache
from repro.config.schema import CONF_DIR, register
from repro.errors import UserError
from repro.plan import expand_experiments, make_plan
from repro.plotting import KEEP_FIGURES
from repro.preflight import hydra_message
from repro.results import Result
from repro.runner import execute


@dataclass(frozen=True)
class Reproduction:
    """What one paper run gave: Results, claim verdicts, figures, the folder written and the exit code."""

    key: str
    results: dict[str, Result]  # experiment id -> Result (the runs of the experiments, not the controls)
    claims: dict[str, dict[str, Any]]  # claim id -> its metrics.json entry
    figures: dict[str, Any]  # figure id -> matplotlib Figure
    folder: Path
    exit_code: int


def list_papers() -> list[str]:
    """The paper keys."""
    return sorted(p.stem for p in (CONF_DIR / "paper").glob("*.yaml") if p.stem != "all")


def _compose(overrides: list[str]) -> Any:
    register()
    if GlobalHydra.instance().is_initialized():
        GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        try:
            return compose(config_name="config", overrides=overrides)
        except (HydraException, OmegaConfBaseException) as exc:
            raise UserError(hydra_message(exc)) from None


def list_experiments(key: str) -> dict[str, str]:
    """The experiments of a paper (bases and grids expanded): id -> description."""
    if key not in list_papers():
        raise UserError(f"unknown paper {key!r}; known: {', '.join(list_papers())}")
    exps, _ = expand_experiments(_compose([f"paper={key}"]).paper)
    return {name: e.description for name, e in exps.items()}


def run(key: str, experiment: str | None = None, overrides: Sequence[str] = (),
        results_dir: str | Path | None = None, cache: bool = True, cache_dir: str | Path = ".repro-cache",
        sensitivity: bool = False, jobs: int = 0) -> Reproduction:
    """Plan, run and report one paper exactly as ``repro paper=<key> ...`` does (module docstring)."""
    if key not in list_papers():
        raise UserError(f"unknown paper {key!r}; known: {', '.join(list_papers())}")
    folder = Path(results_dir) if results_dir is not None else Path(tempfile.mkdtemp(prefix="repro-"))
    task = [f"paper={key}", *overrides]
    settings = [f"results_dir={folder}", f"cache={str(cache).lower()}", f"cache_dir={cache_dir}",
                f"sensitivity={str(sensitivity).lower()}", f"jobs={jobs}"]
    if experiment is not None:
        settings.append(f"experiment={experiment}")
    register()
    if GlobalHydra.instance().is_initialized():
        GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        try:
            cfg = compose(config_name="config", overrides=[*task, *settings])
        except (HydraException, OmegaConfBaseException) as exc:
            raise UserError(hydra_message(exc)) from None
        plan = make_plan(cfg, task)
        store = ResultCache(Path(cache_dir)) if cache else None
        ran = execute(plan, store, jobs)
    kept: dict[str, Any] = {}
    token = KEEP_FIGURES.set(kept)
    try:
        outcome = report.write(plan, {k: v.result for k, v in ran.items()}, {k: v.source for k, v in ran.items()},
                               folder, "repro.run(" + ", ".join(repr(t) for t in task) + ")")
    finally:
        KEEP_FIGURES.reset(token)
    import json

    metrics = json.loads((outcome.folder / "metrics.json").read_text())
    results = {name: ran[name].result for name in plan.selected if name in ran}
    return Reproduction(key, results, metrics["claims"], kept, outcome.folder, outcome.exit_code)
