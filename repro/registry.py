"""Registries of experiment kinds and figure kinds, by short name.

A paper config names kinds (``kind: reference_floquet``, a figure's ``kind: floquet``); only what is
registered here can be named, so a config cannot reach an arbitrary function. Kinds register with the
decorators below; :func:`load` imports the modules that define them (the generic ones and every paper
package under ``repro.papers``), once, when a run or a test asks for the registry.

An experiment kind declares what its Result carries: ``declare(cfg)`` gives the data columns and
scalars for a composed experiment config without running it, so the plan stage can check every figure
and claim against them before any work.
"""

from __future__ import annotations

import importlib
import importlib.util
import pkgutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Protocol

from omegaconf import DictConfig

from repro.integrators.base import ProgressFn
from repro.results import Result

#: the generic modules that register kinds and metrics (paper packages are found under repro.papers)
_GENERIC = ("repro.experiments", "repro.plotting", "repro.metrics.common")
#: the modules of a paper package that may register kinds and metrics
_PAPER_MODULES = ("kinds", "figures", "metrics")


@dataclass(frozen=True)
class Declared:
    """What a Result of an experiment carries: data column names and scalar names."""

    columns: frozenset[str]
    scalars: frozenset[str] = frozenset()


class RunFn(Protocol):
    """An experiment kind: a composed experiment config in, a Result out."""

    def __call__(self, cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result: ...


DeclareFn = Callable[[DictConfig], Declared]
FigureFn = Callable[[Mapping[str, Any], Mapping[str, Result], Path], list[str]]


@dataclass(frozen=True)
class ExperimentKind:
    """A registered experiment kind: ``run`` makes the Result, ``declare`` says what it will carry (and
    builds every part of the experiment, so that a bad value fails at plan time)."""

    name: str
    run: RunFn
    declare: DeclareFn


@dataclass(frozen=True)
class FigureKind:
    """A registered figure kind: ``draw(spec, results, path)`` writes the figure and returns its notes;
    ``reads(spec)`` names the data columns it reads (None: it may read any column)."""

    name: str
    draw: FigureFn
    reads: Callable[[Mapping[str, Any]], frozenset[str]] | None = None


_EXPERIMENT_KINDS: dict[str, ExperimentKind] = {}
_FIGURE_KINDS: dict[str, FigureKind] = {}


def experiment_kind(name: str, declare: DeclareFn) -> Callable[[RunFn], RunFn]:
    """Register the decorated function as the experiment kind ``name``."""
    def register(fn: RunFn) -> RunFn:
        if name in _EXPERIMENT_KINDS and _EXPERIMENT_KINDS[name].run is not fn:
            raise ValueError(f"experiment kind {name!r} registered twice")
        _EXPERIMENT_KINDS[name] = ExperimentKind(name, fn, declare)
        return fn
    return register


def figure_kind(name: str, reads: Callable[[Mapping[str, Any]], frozenset[str]] | None = None
                ) -> Callable[[FigureFn], FigureFn]:
    """Register the decorated function as the figure kind ``name``."""
    def register(fn: FigureFn) -> FigureFn:
        if name in _FIGURE_KINDS and _FIGURE_KINDS[name].draw is not fn:
            raise ValueError(f"figure kind {name!r} registered twice")
        _FIGURE_KINDS[name] = FigureKind(name, fn, reads)
        return fn
    return register


_loaded = False


def load() -> None:
    """Import every module that registers kinds or metrics (idempotent)."""
    global _loaded
    if _loaded:
        return
    for module in _GENERIC:
        importlib.import_module(module)
    papers = importlib.import_module("repro.papers")
    for info in pkgutil.iter_modules(papers.__path__):
        if not info.ispkg:
            continue
        for sub in _PAPER_MODULES:
            name = f"repro.papers.{info.name}.{sub}"
            if importlib.util.find_spec(name) is not None:
                importlib.import_module(name)
    _loaded = True


def experiment_kinds() -> dict[str, ExperimentKind]:
    """Every registered experiment kind by name."""
    load()
    return dict(_EXPERIMENT_KINDS)


def figure_kinds() -> dict[str, FigureKind]:
    """Every registered figure kind by name."""
    load()
    return dict(_FIGURE_KINDS)


def get_experiment_kind(name: str) -> ExperimentKind:
    """The experiment kind ``name``; KeyError listing the registered ones."""
    kinds = experiment_kinds()
    if name not in kinds:
        raise KeyError(f"unknown experiment kind {name!r}; registered: {', '.join(sorted(kinds))}")
    return kinds[name]


def get_figure_kind(name: str) -> FigureKind:
    """The figure kind ``name``; KeyError listing the registered ones."""
    kinds = figure_kinds()
    if name not in kinds:
        raise KeyError(f"unknown figure kind {name!r}; registered: {', '.join(sorted(kinds))}")
    return kinds[name]
