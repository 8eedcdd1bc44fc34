"""Experiment configs -> Results: compose each experiment, validate it, run it, keep going on failure.

Each experiment of a paper is the top-level config re-composed with the experiment's own overrides
(``paper.experiments.<id>.overrides``) followed by the command line's overrides, so ``integrator=rk4`` or
``model.k=1.0`` on the command line applies to every experiment that is run.
"""

from __future__ import annotations

import dataclasses
import sys
import time
import traceback
from dataclasses import dataclass
from typing import Any, Callable, Iterable

import pandas as pd
from hydra import compose
from hydra.errors import HydraException, InstantiationException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from repro.cache import CacheKey, ResultCache
from repro.errors import UserError
from repro.experiments import build, kind_function
from repro.results import Result

#: command-line keys that select what to run or where to write, not what an experiment is
_RUN_KEYS = ("experiment", "results_dir", "cache", "cache_dir")


def override_key(override: str) -> str:
    """The key of a Hydra override string (``+a.b=1`` -> ``a.b``)."""
    return override.split("=", 1)[0].lstrip("+~")


def merge_overrides(first: Iterable[str], then: Iterable[str]) -> list[str]:
    """Overrides with the later ones replacing earlier ones of the same key, order kept."""
    merged: dict[str, str] = {}
    for o in list(first) + list(then):
        merged.pop(override_key(o), None)
        merged[override_key(o)] = o
    return list(merged.values())


def user_overrides(task_overrides: Iterable[str]) -> list[str]:
    """The command-line overrides that shape experiments (not hydra.*, experiment, results_dir)."""
    return [o for o in task_overrides
            if not override_key(o).startswith("hydra") and override_key(o) not in _RUN_KEYS]


def select_experiments(cfg: DictConfig) -> list[str]:
    """The experiment ids to run: all of the paper's, or the one named by ``experiment``."""
    names = list(cfg.paper.experiments.keys())
    if cfg.experiment is None:
        return names
    if cfg.experiment not in names:
        raise UserError(f"unknown experiment {cfg.experiment!r} for paper {cfg.paper.key!r}; "
                        f"it has: {', '.join(names)}")
    return [str(cfg.experiment)]


def _cause(exc: BaseException) -> str:
    while isinstance(exc, InstantiationException) and exc.__cause__ is not None:
        exc = exc.__cause__
    return str(exc)


def compose_experiment(paper_key: str, name: str, spec: DictConfig, overrides: list[str]) -> DictConfig:
    """The fully composed config of one experiment."""
    merged = merge_overrides([f"paper={paper_key}", *spec.overrides], overrides)
    try:
        return compose(config_name="config", overrides=merged)
    except (HydraException, OmegaConfBaseException) as exc:
        raise UserError(f"experiment {name!r}: {exc}") from None


def validate(cfg: DictConfig, name: str) -> None:
    """Build every part of an experiment once so that bad values fail before any work."""
    try:
        kind_function(str(cfg.paper.experiments[name].kind))
    except KeyError as exc:
        raise UserError(f"experiment {name!r}: {exc.args[0]}") from None
    try:
        for group in ("model", "trajectory", "integrator"):
            if cfg.get(group) is not None:
                build(cfg[group])
        if cfg.get("controller") is not None and cfg.paper.experiments[name].kind == "simulate":
            build(cfg.controller, model=build(cfg.model), trajectory=build(cfg.trajectory))
    except (InstantiationException, ValueError, TypeError) as exc:
        raise UserError(f"experiment {name!r}: {_cause(exc)}") from None
    duration = cfg.sim.duration
    if not duration > 0:
        raise UserError(f"experiment {name!r}: sim.duration must be > 0, got {duration}")


@dataclass(frozen=True)
class Planned:
    """An experiment ready to run."""

    name: str
    kind: str
    cfg: DictConfig


def plan(cfg: DictConfig, task_overrides: Iterable[str]) -> list[Planned]:
    """Compose and validate every selected experiment (all input errors surface here)."""
    extra = user_overrides(task_overrides)
    planned = []
    for name in select_experiments(cfg):
        spec = cfg.paper.experiments[name]
        exp_cfg = compose_experiment(str(cfg.paper.key), name, spec, extra)
        validate(exp_cfg, name)
        planned.append(Planned(name, str(spec.kind), exp_cfg))
    return planned


def run_one(item: Planned, progress: Callable[[str, float], None] | None = None) -> Result:
    """Run one experiment; an exception becomes a ``failed`` Result (the others still run)."""
    start = time.perf_counter()
    report = None if progress is None else (lambda t: progress(item.name, t))
    try:
        return kind_function(item.kind)(item.cfg, item.name, report)
    except Exception as exc:  # noqa: BLE001 - recorded, and the paper's other experiments go on
        print(f"[repro] experiment {item.name} failed: {exc}\n{traceback.format_exc(limit=4)}",
              file=sys.stderr)
        return Result(item.name, pd.DataFrame({"t": []}), {}, "failed", f"{type(exc).__name__}: {exc}",
                      time.perf_counter() - start, 0.0)


def resolved_config(item: Planned) -> dict[str, Any]:
    """The experiment's resolved config without the paper's figure declarations."""
    data = OmegaConf.to_container(item.cfg, resolve=True)
    assert isinstance(data, dict)
    paper = data.pop("paper", {})
    data["overrides"] = list(paper.get("experiments", {}).get(item.name, {}).get("overrides", []))
    for key in _RUN_KEYS:
        data.pop(key, None)
    return data


def run_cached(item: Planned, cache: ResultCache | None, paper: str,
               progress: Callable[[str, float], None] | None = None) -> tuple[Result, str]:
    """Run one experiment unless the cache holds its Result; (Result, where it came from and why)."""
    if cache is None:
        return run_one(item, progress), "computed: cache=false"
    key = CacheKey.of(item.name, resolved_config(item))
    scope = f"{paper}/{item.name}"
    found = cache.get(scope, key)
    if found.result is not None:
        return dataclasses.replace(found.result, experiment=item.name), found.reason
    result = run_one(item, progress)
    cache.put(scope, key, result)
    return result, found.reason
