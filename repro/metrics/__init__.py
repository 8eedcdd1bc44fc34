"""Named metric functions: claims.yaml names them, they compute a number from Results.

A metric is ``fn(results: Mapping[str, Result], **args) -> float`` registered with ``@metric``. Its
arguments that name experiments, data columns or scalars are annotated with :data:`Experiment`,
:data:`Experiments`, :data:`Signal`, :data:`Signals` or :data:`Scalar`, so the plan stage can check a
claim's arguments against the experiments it names and the signals those experiments declare, before any
work. The generic metrics are in ``repro.metrics.common``; a paper's own are in
``repro.papers.<key>.metrics`` (``repro.registry.load`` imports them all).
"""

from __future__ import annotations

import inspect
import typing
from dataclasses import dataclass
from typing import Annotated, Any, Callable, Mapping, Sequence

from repro.results import Result

MetricFn = Callable[..., float]
_METRICS: dict[str, MetricFn] = {}

#: argument annotations that say what a metric argument names
Experiment = Annotated[str, "experiment"]
Experiments = Annotated[Sequence[str], "experiments"]
Signal = Annotated[str, "signal"]
Signals = Annotated[Sequence[str], "signals"]
Scalar = Annotated[str, "scalar"]
_ROLES = ("experiment", "experiments", "signal", "signals", "scalar")


class MissingResult(LookupError):
    """A metric needs an experiment that has no usable Result."""


def metric(name: str) -> Callable[[MetricFn], MetricFn]:
    """Register ``fn`` under ``name``."""
    def register(fn: MetricFn) -> MetricFn:
        if name in _METRICS and _METRICS[name] is not fn:
            raise ValueError(f"metric {name!r} registered twice")
        _METRICS[name] = fn
        return fn
    return register


def registry() -> dict[str, MetricFn]:
    """All metrics by name (the generic ones and every paper's)."""
    from repro.registry import load  # the registry imports this package's modules

    load()
    return dict(_METRICS)


def _role(annotation: Any) -> str | None:
    if typing.get_origin(annotation) is Annotated:
        for extra in annotation.__metadata__:
            if extra in _ROLES:
                return str(extra)
    return None


@dataclass(frozen=True)
class MetricInputs:
    """What a claim's metric reads: experiment ids, data columns and scalar names from its arguments."""

    experiments: tuple[str, ...]
    signals: tuple[str, ...]
    scalars: tuple[str, ...]


def metric_inputs(name: str, args: Mapping[str, Any]) -> MetricInputs:
    """The experiments, signals and scalars a metric call reads (from its annotated parameters and
    their defaults); ValueError for an unknown metric or argument."""
    metrics = registry()
    if name not in metrics:
        raise ValueError(f"unknown metric {name!r}; known: {', '.join(sorted(metrics))}")
    fn = metrics[name]
    sig = inspect.signature(fn)
    params = list(sig.parameters.values())[1:]
    accepts_any = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params)
    known = {p.name for p in params}
    unknown = set(args) - known
    if unknown and not accepts_any:
        raise ValueError(f"metric {name!r} has no argument {sorted(unknown)}; it takes {sorted(known)}")
    try:
        sig.bind(None, **dict(args))
    except TypeError as exc:
        raise ValueError(f"metric {name!r}: {exc}") from None
    hints = typing.get_type_hints(fn, include_extras=True)
    found: dict[str, list[str]] = {"experiment": [], "signal": [], "scalar": []}
    for p in params:
        role = _role(hints.get(p.name))
        if role is None:
            continue
        value = args.get(p.name, p.default)
        if value is inspect.Parameter.empty or value is None:
            continue
        values = [value] if isinstance(value, str) else list(value)
        found[role.rstrip("s")].extend(str(v) for v in values)
    return MetricInputs(tuple(found["experiment"]), tuple(found["signal"]), tuple(found["scalar"]))


def need(results: Mapping[str, Result], experiment: str, diverged_ok: bool = False) -> Result:
    """The Result of ``experiment``; MissingResult when it is absent or did not run to its end (a run that
    diverged as its experiment expects is usable: its data end where it diverged; ``diverged_ok`` accepts
    any divergence, for a metric that judges whether a run diverged)."""
    res = results.get(experiment)
    if res is None:
        raise MissingResult(f"experiment {experiment!r} has no result")
    if not (res.usable or (diverged_ok and res.status == "diverged")):
        raise MissingResult(f"experiment {experiment!r} is {res.status}: {res.message}")
    return res


def compute(name: str, results: Mapping[str, Result], args: Mapping[str, Any]) -> float:
    """Evaluate the metric ``name``; KeyError listing the known metrics when it does not exist."""
    metrics = registry()
    if name not in metrics:
        raise KeyError(f"unknown metric {name!r}; known: {', '.join(sorted(metrics))}")
    return float(metrics[name](results, **dict(args)))
