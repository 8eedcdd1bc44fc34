"""Verdicts: each claim judged on its runs, under each negative control and each alternative reading.

Reads Results only. A reproduction claim that passes under all its controls is *weak* (it could not
have failed); a claim whose status flips under some alternative reading of an unprinted input *depends
on* that assumption; a failure that no alternative rescues is a robust disagreement with the paper.
When an alternative's runs are not at hand (a run without ``sensitivity=true`` whose alternative runs
are not in the cache), ``depends_on`` is "not evaluated", never empty.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from repro.claims import Claim, evaluate
from repro.plan import ClaimPlan, Plan
from repro.results import Result

REPRODUCTION, CHECK = "reproduction", "check"
NOT_EVALUATED = "not evaluated"


def _results(mapping: Mapping[str, str], results: Mapping[str, Result]) -> dict[str, Result] | None:
    """experiment -> Result for a run mapping; None when a run is missing."""
    out = {}
    for name, run_id in mapping.items():
        if run_id not in results:
            return None
        out[name] = results[run_id]
    return out


def judge(cplan: ClaimPlan, results: Mapping[str, Result]) -> dict[str, Any]:
    """The metrics.json entry of one claim (DESIGN.md, "Results")."""
    claim = cplan.claim
    base = _results(cplan.runs, results)
    entry = evaluate(claim, base or {})
    entry["kind"] = claim.kind
    entry["experiments"] = list(cplan.runs)
    controls: dict[str, str] = {}
    control_values: dict[str, Any] = {}
    for cid, mapping in cplan.controls.items():
        res = _results(mapping, results)
        if res is None:
            controls[cid] = "not run"
            continue
        judged = evaluate(claim, res)
        controls[cid] = judged["status"]
        control_values[cid] = judged["value"]
    entry["controls"] = controls
    entry["control_values"] = control_values
    entry["control_why"] = {c.id: c.why for c in claim.controls}
    if claim.kind == REPRODUCTION and entry["status"] == "pass":
        entry["weak"] = not controls or all(s == "pass" for s in controls.values())
    else:
        entry["weak"] = False
    flips: dict[str, dict[str, Any]] = {}
    missing = False
    for (aid, alt), mapping in cplan.alternatives.items():
        res = _results(mapping, results)
        if res is None:
            missing = True
            continue
        judged = evaluate(claim, res)
        cell: dict[str, Any] = {"status": judged["status"], "value": judged["value"]}
        if (aid, alt) in cplan.checked:
            checked = _results(cplan.checked[(aid, alt)], results)
            if checked is None:
                missing = True
            else:
                again = evaluate(claim, checked)
                cell["integration_check"] = {"status": again["status"], "value": again["value"]}
        flips[f"{aid}/{alt}"] = cell
    entry["alternatives"] = flips
    # a cell is settled when the integration check (if any) gives it the same status; only settled cells
    # say what a reading does to the claim, the others are decided by the integration
    decided = sorted(k for k, v in flips.items() if not settled(v))
    flipped = sorted({k.split("/")[0] for k, v in flips.items() if settled(v) and v["status"] != entry["status"]})
    entry["depends_on"] = NOT_EVALUATED if missing and not flipped else flipped
    entry["integration_decided"] = decided
    entry["rescued_by"] = sorted(k for k, v in flips.items()
                                 if entry["status"] == "fail" and v["status"] == "pass" and settled(v))
    # robust needs alternatives, all evaluated, and none left to the integration that might rescue it
    entry["depends_on_complete"] = not missing and bool(cplan.alternatives) and not decided
    entry["evaluated"] = True
    return entry


def settled(cell: Mapping[str, Any]) -> bool:
    """Whether an alternative's cell has the same status under the paper's integration check (True when
    it has no check)."""
    check = cell.get("integration_check")
    return check is None or check["status"] == cell["status"]


def not_reproducible(claim: Claim) -> dict[str, Any]:
    """The entry of a claim the simulation cannot test."""
    entry = evaluate(claim, {})
    entry.update({"kind": claim.kind, "experiments": list(claim.experiments), "controls": {},
                  "control_values": {}, "weak": False, "alternatives": {}, "depends_on": [],
                  "integration_decided": [], "depends_on_complete": True, "rescued_by": [], "evaluated": True})
    return entry


def judge_all(plan: Plan, results: Mapping[str, Result]) -> dict[str, dict[str, Any]]:
    """Entries of every claim this run can judge (the others are left to the caller)."""
    out = {}
    for claim in plan.claims:
        if claim.status == "not-reproducible":
            out[claim.id] = not_reproducible(claim)
        elif claim.id in plan.judged:
            out[claim.id] = judge(plan.judged[claim.id], results)
    return out


@dataclass(frozen=True)
class Counts:
    """What the claims table means, per paper (REPORT.md's summary, results/README.md)."""

    reproduced: int  # reproduction claims that pass and are not weak
    weak: int  # reproduction claims that pass under every control too
    checks_pass: int
    checks_fail: int
    fail_robust: int  # reproduction claims that fail under every declared alternative reading (>= 1)
    fail_depends: int  # reproduction claims that some alternative reading rescues
    fail_unknown: int  # failures whose sensitivity was not evaluated, or that no alternative touches
    not_reproducible: int
    not_evaluated: int  # claims this (partial) run did not evaluate
    assumptions: int

    def as_dict(self) -> dict[str, int]:
        """For metrics.json."""
        return dict(self.__dict__)


def counts(entries: Mapping[str, Mapping[str, Any]], n_assumptions: int) -> Counts:
    """The counts of a claims table."""
    c = dict(reproduced=0, weak=0, checks_pass=0, checks_fail=0, fail_robust=0, fail_depends=0,
             fail_unknown=0, not_reproducible=0, not_evaluated=0)
    for e in entries.values():
        if not e.get("evaluated", True):
            c["not_evaluated"] += 1
        elif e["status"] == "not-reproducible":
            c["not_reproducible"] += 1
        elif e.get("kind") == CHECK:
            c["checks_pass" if e["status"] == "pass" else "checks_fail"] += 1
        elif e["status"] == "pass":
            c["weak" if e.get("weak") else "reproduced"] += 1
        elif e.get("rescued_by"):
            c["fail_depends"] += 1
        elif e.get("depends_on_complete", False):
            c["fail_robust"] += 1
        else:
            c["fail_unknown"] += 1
    return Counts(**c, assumptions=n_assumptions)


def assumption_table(plan: Plan, entries: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
    """metrics.json ``assumptions``: id -> {reading, alternatives: {alt -> claims whose status flips,
    or "not evaluated"}}; with an integration check, the flips are the settled ones and
    ``integration_decided`` (alt -> claims whose cell the integration decides) is added."""
    out: dict[str, Any] = {}
    judged = [(cid, e) for cid, e in entries.items() if e.get("evaluated", True) and cid in plan.judged]
    for a in plan.assumptions:
        alts: dict[str, Any] = {}
        decided: dict[str, Any] = {}
        for alt, _ in a.alternatives:
            key = f"{a.id}/{alt}"
            if any(key not in e["alternatives"] for _, e in judged):
                alts[alt] = decided[alt] = NOT_EVALUATED
                continue
            cells = [(cid, e["status"], e["alternatives"][key]) for cid, e in judged]
            alts[alt] = sorted(cid for cid, base, v in cells if settled(v) and v["status"] != base)
            decided[alt] = sorted(cid for cid, _, v in cells if not settled(v))
        out[a.id] = {"reading": a.reading, "alternatives": alts}
        if plan.integration_check is not None and a.id != plan.integration_check.assumption:
            out[a.id]["integration_decided"] = decided
    return out
