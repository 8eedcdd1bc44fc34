"""Claims: the paper's checkable statements (papers/<key>/claims.yaml, DESIGN.md "Claims")."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Mapping

import yaml

from repro.metrics import MissingResult, compute
from repro.results import Result

_REQUIRED = ("id", "figure", "statement", "source")


@dataclass(frozen=True)
class Control:
    """A negative control of a claim: a plausible wrong reading under which the claim must fail.

    ``overrides`` are Hydra overrides applied on top of each of the claim's experiments (as on the
    command line); ``why`` says in one line which reading it stands for."""

    id: str
    overrides: tuple[str, ...]
    why: str


@dataclass(frozen=True)
class Claim:
    """One claim as declared in claims.yaml (DESIGN.md, "Claims")."""

    id: str
    figure: str
    statement: str
    source: str
    experiments: tuple[str, ...] = ()  # the experiments the metric reads, named explicitly
    metric: str | None = None
    args: dict[str, Any] = field(default_factory=dict)
    paper: Any = None
    unit: str = ""
    tolerance: dict[str, Any] = field(default_factory=dict)
    kind: str = "reproduction"  # or "check": true by construction of our inputs, or a numerics check
    controls: tuple[Control, ...] = ()
    status: str | None = None  # "not-reproducible" for claims the simulation cannot test
    reason: str = ""
    note: str = ""  # shown in the report (the cause, when the claim fails)


KINDS = ("reproduction", "check")


def _controls(path: Path, cid: str, items: Any) -> tuple[Control, ...]:
    if items is None:
        return ()
    if not isinstance(items, list):
        raise ValueError(f"{path}: claim {cid!r}: controls must be a list of {{id, overrides, why}}")
    out = []
    for item in items:
        if not isinstance(item, dict) or set(item) - {"id", "overrides", "why"} or "id" not in item:
            raise ValueError(f"{path}: claim {cid!r}: a control is {{id, overrides, why}}, got {item!r}")
        overrides = item.get("overrides") or []
        if not isinstance(overrides, list) or not overrides or not all(isinstance(o, str) for o in overrides):
            raise ValueError(f"{path}: claim {cid!r}: control {item['id']!r} needs a non-empty list of "
                             "override strings")
        out.append(Control(str(item["id"]), tuple(overrides), str(item.get("why", ""))))
    ids = [c.id for c in out]
    if len(set(ids)) != len(ids):
        raise ValueError(f"{path}: claim {cid!r}: duplicate control ids")
    return tuple(out)


def load_claims(path: Path) -> list[Claim]:
    """Read and check claims.yaml."""
    # libyaml's parser where PyYAML has it (10x faster on the ~25 kB claims files; the same constructors)
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    items = yaml.load(Path(path).read_text(), Loader=loader) or []
    claims = []
    for i, item in enumerate(items):
        missing = [k for k in _REQUIRED if k not in item]
        if missing:
            raise ValueError(f"{path}: claim #{i + 1} lacks {missing}")
        cid = item["id"]
        if item.get("status") != "not-reproducible" and not item.get("metric"):
            raise ValueError(f"{path}: claim {cid!r} needs a metric or status: not-reproducible")
        unknown = set(item) - {f.name for f in fields(Claim)}
        if unknown:
            raise ValueError(f"{path}: claim {cid!r} has unknown fields {sorted(unknown)}")
        if item.get("kind", "reproduction") not in KINDS:
            raise ValueError(f"{path}: claim {cid!r}: kind must be one of {KINDS}, got {item['kind']!r}")
        experiments = item.get("experiments", [])
        if not isinstance(experiments, list) or not all(isinstance(e, str) for e in experiments):
            raise ValueError(f"{path}: claim {cid!r}: experiments must be a list of experiment ids")
        claims.append(Claim(**{**item, "experiments": tuple(experiments),
                               "controls": _controls(path, cid, item.get("controls"))}))
    ids = [c.id for c in claims]
    if len(set(ids)) != len(ids):
        raise ValueError(f"{path}: duplicate claim ids")
    return claims


def within(value: float, paper: Any, tolerance: Mapping[str, Any]) -> bool:
    """Does ``value`` meet the tolerance: ``abs``, ``rel`` (around ``paper``) or ``range`` [lo, hi]?"""
    if not math.isfinite(value):
        return False
    if "range" in tolerance:
        lo, hi = tolerance["range"]
        return bool((lo is None or value >= lo) and (hi is None or value <= hi))
    if "abs" in tolerance:
        return bool(abs(value - float(paper)) <= float(tolerance["abs"]))
    if "rel" in tolerance:
        return bool(abs(value - float(paper)) <= float(tolerance["rel"]) * abs(float(paper)))
    raise ValueError(f"tolerance needs abs, rel or range, got {dict(tolerance)}")


def describe_tolerance(tolerance: Mapping[str, Any]) -> str:
    """Short text of a tolerance for tables."""
    if "range" in tolerance:
        lo, hi = tolerance["range"]
        return f"[{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"
    if "abs" in tolerance:
        return f"± {tolerance['abs']}"
    if "rel" in tolerance:
        return f"± {100 * float(tolerance['rel']):g} %"
    return ""


def evaluate(claim: Claim, results: Mapping[str, Result]) -> dict[str, Any]:
    """The metrics.json entry of one claim: value, paper, tolerance, status, note."""
    entry: dict[str, Any] = {"value": None, "paper": claim.paper, "unit": claim.unit,
                             "tolerance": claim.tolerance, "figure": claim.figure,
                             "statement": claim.statement, "source": claim.source}
    if claim.status == "not-reproducible":
        return {**entry, "status": "not-reproducible", "note": claim.reason}
    try:
        value = compute(claim.metric or "", results, claim.args)
    except (MissingResult, ValueError, KeyError) as exc:
        return {**entry, "status": "fail", "note": f"not evaluated: {exc}"}
    ok = within(value, claim.paper, claim.tolerance)
    return {**entry, "value": value, "status": "pass" if ok else "fail", "note": claim.note}
