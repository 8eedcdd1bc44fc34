"""Structured-config schemas: every group option is checked against a dataclass in Hydra's ConfigStore.

The schema of a buildable class (a model, controller, integrator or trajectory) is made from the class's
own dataclass fields, so the class is the single place where a parameter, its type and its default live.
A wrong key or a value of the wrong type is then refused by OmegaConf with a message naming the key; a
physically meaningless value is refused by the class itself (``__post_init__``), also naming the key.
"""

from __future__ import annotations

import dataclasses
import importlib
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

import yaml
from hydra.core.config_store import ConfigStore

from repro.plant import PlantEffects

#: fields a builder passes at build time, never from the config
_RUNTIME_FIELDS = frozenset({"model", "trajectory"})


def _schema_type(annotation: Any) -> Any:
    """The OmegaConf-checkable type for a field annotation (tuples become lists)."""
    origin = typing.get_origin(annotation)
    if origin in (tuple, list):
        args = [a for a in typing.get_args(annotation) if a is not Ellipsis]
        inner = args[0] if args and all(a is args[0] for a in args) and args[0] in (int, float, str,
                                                                                       bool) else Any
        return list[inner]  # type: ignore[valid-type]
    if annotation in (int, float, str, bool):
        return annotation
    args = typing.get_args(annotation)
    if origin in (typing.Union, types.UnionType) and len(args) == 2 and type(None) in args:
        inner = next(a for a in args if a is not type(None))
        if inner in (int, float, str, bool):
            return Optional[inner]  # a value or null (``float | None``)
    return Any


def schema_for(cls: type, name: str) -> type:
    """A dataclass with ``_target_`` and the init fields of the dataclass ``cls``."""
    hints = typing.get_type_hints(cls)
    specs: list[tuple[str, Any, Any]] = [("_target_", str, field(default=f"{cls.__module__}.{cls.__name__}"))]
    for f in dataclasses.fields(cls):
        if not f.init or f.name in _RUNTIME_FIELDS or f.name.startswith("_"):
            continue
        default = f.default
        if isinstance(default, tuple):
            default = list(default)
        typ = _schema_type(hints.get(f.name, Any))
        if isinstance(default, list):
            specs.append((f.name, typ, field(default_factory=lambda d=default: list(d))))
        else:
            specs.append((f.name, typ, field(default=default)))
    return dataclasses.make_dataclass(name, specs)


@dataclass
class SimConf:
    """How a simulation experiment starts and how long it runs."""

    duration: float = 8.0  # [s]
    t0: float = 0.0  # [s]
    initial: str = "desired"  # "desired" (on the desired motion) or "given" (q0, qd0 below)
    q0: Optional[list[float]] = None  # [rad] motor coordinates when initial = "given"
    qd0: Optional[list[float]] = None  # [rad/s]
    p0: Optional[list[float]] = None  # end-effector coordinates (instead of q0) when initial = "given"
    pd0: Optional[list[float]] = None


#: the plant effects of an experiment (noise, saturation, friction; all off by default): ``plant.*``
PlantConf = schema_for(PlantEffects, "PlantConf")


@dataclass
class ExperimentConf:
    """One experiment of a paper (repro.plan expands bases and grids).

    ``base`` names an experiment whose kind, overrides and expectation this one starts from (its own
    overrides apply on top, key by key); ``grid`` maps override keys to value lists and expands to one run
    per combination, with ids from the ``id`` template (``"sweep_k{model.k}"``; default
    ``<name>_<value>...``), and the experiment's name stands for the set; ``abstract`` experiments are
    only bases; ``expect: diverged`` says the run's point is to diverge.
    """

    kind: Optional[str] = None  # a registered experiment kind; default: the base's, else "simulate"
    overrides: list[str] = field(default_factory=list)
    description: str = ""
    base: Optional[str] = None
    grid: dict[str, list[Any]] = field(default_factory=dict)
    id: Optional[str] = None
    expect: Optional[str] = None  # "ok" (default) or "diverged"
    abstract: bool = False


@dataclass
class PaperConf:
    """A paper: experiments and figures (figures are free-form panel declarations)."""

    key: str = "???"
    title: str = ""
    citation: str = ""
    experiments: dict[str, ExperimentConf] = field(default_factory=dict)
    figures: dict[str, Any] = field(default_factory=dict)
    #: unprinted or ambiguous inputs (DESIGN.md, "Assumptions"): id -> {text, reading, why, alternatives}
    assumptions: dict[str, Any] = field(default_factory=dict)
    #: "<assumption>/<alternative>": a more accurate integration under which every other alternative
    #: reading is run too (a cell whose status differs between the two is decided by the integration)
    integration_check: Optional[str] = None


@dataclass
class RootConf:
    """The top-level config."""

    paper: PaperConf = field(default_factory=PaperConf)
    model: Any = None
    controller: Any = None
    integrator: Any = None
    trajectory: Any = None
    sim: SimConf = field(default_factory=SimConf)
    plant: Any = field(default_factory=PlantConf)  # repro.plant.PlantEffects; defaults: the bare model
    experiment: Optional[str] = None  # one experiment id, or null for all
    results_dir: str = "results"
    cache: bool = True  # reuse a Result whose configuration, code and dependencies are unchanged
    cache_dir: str = ".repro-cache"
    sensitivity: bool = False  # rerun the claims under every declared alternative reading (SENSITIVITY.md)
    jobs: int = 0  # experiments run in parallel processes; 0: one per core
    max_samples: int = 2_000_000  # refuse an experiment longer than this many samples (sim.duration/dt)


#: the groups whose options are built with ``_target_``
GROUPS = ("model", "controller", "integrator", "trajectory")
CONF_DIR = Path(__file__).resolve().parents[2] / "conf"


def buildable(conf_dir: Path = CONF_DIR) -> dict[str, dict[str, type]]:
    """group -> {option: class} for every ``conf/<group>/<option>.yaml`` with a ``_target_``.

    A group option's schema is made from its target class, so adding a model, controller, integrator or
    trajectory needs only its module and its yaml (which starts with
    ``defaults: [/schema/<group>/<option>@_here_, _self_]``).
    """
    found: dict[str, dict[str, type]] = {}
    for group in GROUPS:
        for path in sorted((conf_dir / group).glob("*.yaml")):
            target = (yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)) or {}).get(
                "_target_")
            if not target:
                continue
            module, _, name = str(target).rpartition(".")
            found.setdefault(group, {})[path.stem] = getattr(importlib.import_module(module), name)
    return found


_registered = False


def register() -> None:
    """Store the root schema and one schema per buildable group option (idempotent)."""
    global _registered
    if _registered:
        return
    cs = ConfigStore.instance()
    cs.store(name="root_schema", node=RootConf)
    for group, options in buildable().items():
        for name, cls in options.items():
            cs.store(group=f"schema/{group}", name=name, node=schema_for(cls, f"{cls.__name__}Conf"))
    _registered = True


__all__ = ["buildable", "ExperimentConf", "PaperConf", "PlantConf", "RootConf", "SimConf", "register",
           "schema_for"]
