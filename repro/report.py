"""The report stage: a Plan and its Results -> results/<key>/ (REPORT.md, metrics.json, figures/, data/,
config/, SENSITIVITY.md).

Reads the Plan and the Results only. The folder is replaced atomically. A partial run (one experiment)
keeps what the folder holds for the rest: it redraws the figures whose runs it has (the other runs from
the committed data), re-evaluates the claims whose experiments all ran, and keeps the other claims'
entries marked "not evaluated in this run" (they do not count toward the exit status).
"""

from __future__ import annotations

import json
import platform
import subprocess
from dataclasses import dataclass
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any, Generator, Iterable, Mapping

import yaml

from repro.cache import dependency_versions
from repro.claims import describe_tolerance
from repro.committed import load_committed, save_committed
from repro.errors import EXIT_CLAIMS_DIFFER, EXIT_EXPERIMENT_FAILED, EXIT_OK
from repro.figure_jobs import FigureJob, draw_figures
from repro.figure_store import FigureStore, figure_key
from repro.metrics import metric_inputs
from repro.plan import Plan
from repro.plotting import KEEP_FIGURES
from repro.results import AtomicFolder, Result, to_json
from repro.sensitivity import write_sensitivity
from repro.verdicts import CHECK, NOT_EVALUATED, Counts, assumption_table, counts, judge_all

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Outcome:
    """What a paper run produced: what the exit status answers for, and the folder written."""

    folder: Path
    experiments_not_ok: list[str]  # experiments that did not end as they declare
    claims_failed: list[str]  # claims evaluated in this run that fail
    counts: Counts
    figures_failed: tuple[str, ...] = ()
    figures_reused: tuple[str, ...] = ()  # copied from the figure store, not drawn

    @property
    def exit_code(self) -> int:
        """0 when every experiment ran as expected and no claim evaluated failed; 1 when a claim failed
        (the run itself completed), 3 when an experiment diverged or failed unexpectedly or a figure
        could not be drawn (2, bad input, is raised before any work)."""
        if self.experiments_not_ok or self.figures_failed:
            return EXIT_EXPERIMENT_FAILED
        return EXIT_CLAIMS_DIFFER if self.claims_failed else EXIT_OK


def outcome_record(outcome: Outcome, figures: Iterable[str]) -> dict[str, Any]:
    """An Outcome as plain data (kept with a folder's stamp, :mod:`repro.report_stamp`); ``figures``
    the figures the folder holds, which a run that finds the folder current reuses."""
    return {"experiments_not_ok": list(outcome.experiments_not_ok), "claims_failed": list(outcome.claims_failed),
            "counts": outcome.counts.as_dict(), "figures_failed": list(outcome.figures_failed),
            "figures": sorted(set(figures) - set(outcome.figures_failed))}


def outcome_of(folder: Path, record: Mapping[str, Any]) -> Outcome | None:
    """The Outcome :func:`outcome_record` kept (None when the record does not read as one)."""
    try:
        return Outcome(Path(folder), [str(x) for x in record["experiments_not_ok"]],
                       [str(x) for x in record["claims_failed"]], Counts(**record["counts"]),
                       tuple(str(x) for x in record["figures_failed"]), tuple(str(x) for x in record["figures"]))
    except (KeyError, TypeError):
        return None


def git_commit() -> str:
    """The commit the code came from (``+dirty`` when the work tree has changes), or ``unknown``."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                              check=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "repro", "conf", "papers"],
                               cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def environment() -> dict[str, str]:
    """The platform, the processor, Python and the versions of the numerical dependencies."""
    return {"platform": platform.platform(), **dependency_versions(), "matplotlib": _version("matplotlib")}


def _version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return "not installed"


def notes_section(key: str, heading: str) -> str:
    """The text of one '## heading' section of papers/<key>/NOTES.md ('' when absent)."""
    path = ROOT / "papers" / key / "NOTES.md"
    if not path.exists():
        return ""
    out, inside = [], False
    for line in path.read_text().splitlines():
        if line.startswith("## "):
            inside = line[3:].strip().lower() == heading.lower()
            continue
        if inside:
            out.append(line)
    return "\n".join(out).strip()


def fmt(value: Any) -> str:
    """A value for a table cell."""
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.4g}"
    return cell(str(value))


def cell(text: str) -> str:
    """Text safe inside a Markdown table cell."""
    return text.replace("|", "\\|").replace("\n", " ")


def _read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def committed_columns(plan: Plan) -> dict[str, set[str] | None]:
    """Per experiment, the columns its figures and claims read (None: a figure may read any)."""
    out: dict[str, set[str] | None] = {name: {"t"} for name in plan.experiments}
    for fid, spec in plan.figures.items():
        reads = plan.figure_reads.get(fid)
        for name in spec["experiments"] + [r for p in spec.get("panels") or [] for r in p.get("runs") or []]:
            if reads is None or out.get(name) is None:
                out[name] = None
            else:
                out[name] |= set(reads)
    for cplan in plan.judged.values():
        inputs = metric_inputs(str(cplan.claim.metric), cplan.claim.args)
        for name in cplan.runs:
            if out.get(name) is not None:
                out[name] |= set(inputs.signals)
    return out


def write(plan: Plan, ran: Mapping[str, Result], sources: Mapping[str, str], results_dir: Path,
          command: str, figures: FigureStore | None = None, jobs: int = 1) -> Outcome:
    """Write the paper's results folder (module docstring); a figure whose content address is in
    ``figures`` is copied from there instead of drawn, the others are drawn in ``jobs`` processes
    (:func:`repro.figure_jobs.draw_figures`; 0: one per core; in this process when the caller keeps the
    figure objects, ``KEEP_FIGURES``)."""
    steps = writing(plan, ran, sources, results_dir, command, figures)
    todo = next(steps)
    return finish(steps, draw_figures(todo, 1 if KEEP_FIGURES.get() is not None else jobs))


def finish(steps: Generator[list[FigureJob], Mapping[str, tuple[bool, list[str]]], Outcome],
           drawn: Mapping[str, tuple[bool, list[str]]]) -> Outcome:
    """The rest of :func:`writing` once its figures are drawn (``drawn``: figure id -> (drawn, notes))."""
    try:
        steps.send(drawn)
    except StopIteration as stop:
        return stop.value
    raise RuntimeError("report.writing went on after its figures were drawn")


def writing(plan: Plan, ran: Mapping[str, Result], sources: Mapping[str, str], results_dir: Path,
            command: str, figures: FigureStore | None = None
            ) -> Generator[list[FigureJob], Mapping[str, tuple[bool, list[str]]], Outcome]:
    """:func:`write` in two steps, for a caller that draws the figures elsewhere (``repro.cli.run_all``:
    in the workers that still run other papers): it yields the figures to draw (their PNGs go into the
    folder being written), is sent what :func:`repro.figure_jobs.draw_one` gave for each (figure id ->
    (drawn, notes)) and returns the Outcome; closed before that, it leaves the folder as it was."""
    folder = Path(results_dir) / plan.key
    baseline = {name: ran[name] for name in plan.selected if name in ran}
    with AtomicFolder(folder, keep=plan.partial) as tmp:
        old = _read_json(tmp / "metrics.json") if plan.partial else {}
        columns = committed_columns(plan)
        for name, res in baseline.items():
            save_committed(res, tmp, columns.get(name))
        drawable: dict[str, Result] = dict(baseline)
        for name in plan.experiments:
            if name not in drawable:
                stored = load_committed(tmp, name)
                if stored is not None:
                    drawable[name] = stored
        (tmp / "figures").mkdir(exist_ok=True)
        captions: dict[str, list[str]] = dict(old.get("figure_notes", {}))
        figures_failed: list[str] = []
        reused: list[str] = []
        keep = KEEP_FIGURES.get() is not None
        todo: list[FigureJob] = []
        found: dict[str, tuple[str, list[str]]] = {}  # figure -> ("missing" | "reused", captions)
        keys: dict[str, str] = {}
        for fid, spec in plan.figures.items():
            names = spec["experiments"] + [r for p in spec.get("panels") or [] for r in p.get("runs") or []]
            missing = [n for n in names if n not in drawable or drawable[n].data.empty]
            if missing:
                found[fid] = ("missing", [f"not drawn: no data for {', '.join(missing)}"])
                (tmp / "figures" / f"{fid}.png").unlink(missing_ok=True)
                continue
            dest = tmp / "figures" / f"{fid}.png"
            # only figures of runs with a content address (this run's, not the committed data) are kept
            # and only when the caller does not want the figure objects themselves (repro.api)
            fkey = figure_key(fid, spec, {n: plan.runs[n].cache_key() for n in names}) \
                if figures is not None and not keep and all(n in baseline for n in names) else None
            stored = figures.get(fkey, dest) if figures is not None and fkey is not None else None
            if stored is not None:
                found[fid] = ("reused", stored)
                continue
            if fkey is not None:
                keys[fid] = fkey
            todo.append(FigureJob(fid, dict(spec), {n: drawable[n] for n in dict.fromkeys(names)}, dest))
        drawn = yield todo
        for fid in plan.figures:
            if fid in found:
                captions[fid] = found[fid][1]
                if found[fid][0] == "reused":
                    reused.append(fid)
                continue
            ok, notes = drawn[fid]
            captions[fid] = notes
            if not ok:
                figures_failed.append(fid)
            elif figures is not None and fid in keys:
                figures.put(keys[fid], tmp / "figures" / f"{fid}.png", notes)
        entries = judge_all(plan, ran)
        old_claims = old.get("claims", {})
        claims: dict[str, dict[str, Any]] = {}
        for claim in plan.claims:
            if claim.id in entries:
                claims[claim.id] = entries[claim.id]
            elif claim.id in old_claims:
                claims[claim.id] = {**old_claims[claim.id], "evaluated": False,
                                    "note": "not evaluated in this run (its experiments did not all run); "
                                            "the value is the folder's previous one"}
            else:
                claims[claim.id] = {"value": None, "paper": claim.paper, "unit": claim.unit,
                                    "tolerance": claim.tolerance, "figure": claim.figure,
                                    "statement": claim.statement, "source": claim.source,
                                    "status": "fail", "kind": claim.kind, "evaluated": False,
                                    "note": "not evaluated in this run", "controls": {}, "weak": False,
                                    "depends_on": NOT_EVALUATED}
        assumptions = assumption_table(plan, claims)
        total = counts(claims, len(plan.assumptions))
        old_experiments = old.get("experiments", {})
        experiments: dict[str, Any] = {}
        for name in plan.experiments:
            if name in baseline:
                experiments[name] = {**baseline[name].summary(), "source": sources.get(name, "")}
            elif name in old_experiments:
                experiments[name] = old_experiments[name]
        provenance = {"command": command, "commit": git_commit(),
                      "date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                      "environment": environment(), "sensitivity": plan.sensitivity}
        figures_written = sorted(p.stem for p in (tmp / "figures").glob("*.png") if p.stem != "sensitivity")
        metrics = {"claims": claims, "summary": total.as_dict(), "assumptions": assumptions,
                   "figures": figures_written, "experiments": experiments, "figure_notes": captions,
                   "provenance": provenance}
        (tmp / "metrics.json").write_text(to_json(metrics))
        (tmp / "config").mkdir(exist_ok=True)
        for name in baseline:
            (tmp / "config" / f"{name}.yaml").write_text(
                yaml.safe_dump(plan.runs[name].resolved(), sort_keys=False))
        if plan.assumptions and plan.judged:
            write_sensitivity(plan, claims, tmp, figures)
        (tmp / "REPORT.md").write_text(report_text(plan, claims, total, assumptions, captions, provenance,
                                                   experiments))
    not_ok = [n for n, r in baseline.items()
              if r.status == "failed" or (r.status == "diverged" and r.expect != "diverged")]
    failed = [cid for cid, e in claims.items() if e.get("evaluated") and e["status"] == "fail"]
    return Outcome(folder, not_ok, failed, total, tuple(figures_failed), tuple(reused))


def _tol(e: Mapping[str, Any]) -> str:
    return describe_tolerance(e.get("tolerance") or {})


def _unit(e: Mapping[str, Any]) -> str:
    return f" {e['unit']}" if e.get("unit") not in (None, "", "-") else ""


def _controls_cell(e: Mapping[str, Any]) -> str:
    controls = e.get("controls") or {}
    if not controls:
        return "none"
    values = e.get("control_values") or {}
    return "; ".join(f"{cid}: {s} ({fmt(values.get(cid))})" for cid, s in controls.items())


def _named(claims: str | list[str]) -> str:
    """A list of claim ids for a table cell ("none" when empty; "not evaluated" as it is)."""
    return claims if isinstance(claims, str) else (", ".join(claims) or "none")


def _depends_cell(e: Mapping[str, Any]) -> str:
    dep = e.get("depends_on")
    if dep == NOT_EVALUATED or dep is None:
        return NOT_EVALUATED
    decided = e.get("integration_decided") or []
    left = f"decided by the integration: {', '.join(decided)}" if decided else ""
    if not dep:
        return f"- ({left})" if left else "-"
    text = ", ".join(dep)
    rescued = e.get("rescued_by") or []
    notes = [f"passes under {', '.join(rescued)}"] if rescued else []
    if left:
        notes.append(left)
    return text + (f" ({'; '.join(notes)})" if notes else "")


def _verdict(e: Mapping[str, Any]) -> str:
    status = e["status"]
    if not e.get("evaluated", True):
        return f"{status} (not evaluated in this run)"
    if status == "pass" and e.get("weak"):
        return "**pass (weak)**"
    if status == "fail" and e.get("kind") != CHECK and e.get("depends_on_complete") and not e.get("rescued_by"):
        return "**fail (robust)**"
    return f"**{status}**"


def summary_line(c: Counts) -> str:
    """The counts in one line."""
    return (f"{c.reproduced} reproduced, {c.weak} weak, {c.fail_robust} fail (robust), {c.fail_depends} fail "
            f"(an alternative reading rescues), {c.fail_unknown} fail (sensitivity not evaluated or not "
            f"settled), "
            f"{c.not_reproducible} not reproducible; checks: {c.checks_pass} pass, {c.checks_fail} fail; "
            f"{c.assumptions} declared assumptions"
            + (f"; {c.not_evaluated} not evaluated in this run" if c.not_evaluated else ""))


def report_text(plan: Plan, claims: Mapping[str, Mapping[str, Any]], total: Counts,
                assumptions: Mapping[str, Any], captions: Mapping[str, list[str]],
                provenance: Mapping[str, Any], experiments: Mapping[str, Mapping[str, Any]]) -> str:
    """REPORT.md."""
    key, paper = plan.key, plan.paper
    lines = [f"# Reproduction report: {paper.title}", "", f"*{paper.citation}*", "",
             f"Regenerated by `{provenance['command']}` from commit `{provenance['commit']}` on "
             f"{provenance['date']}. Reproduction notes (derivations, every choice and why): "
             f"[papers/{key}/NOTES.md](../../papers/{key}/NOTES.md); claims: "
             f"[papers/{key}/claims.yaml](../../papers/{key}/claims.yaml).", ""]
    ok = sum(1 for e in experiments.values() if e.get("status") == e.get("expect", "ok"))
    lines += ["## Summary", "",
              f"- experiments: {ok} of {len(plan.experiments)} ended as they declare "
              f"({len(experiments)} with results)",
              f"- claims: {summary_line(total)}",
              "- a claim is *reproduced* when it passes and fails under at least one negative control (a "
              "plausible wrong reading); *weak* when it passes under every control too (it could not have "
              "failed); a failure is *robust* when no declared alternative reading of an unprinted input "
              "rescues it. Checks (true by construction of our inputs, or numerics) are not counted as "
              "reproduced." + ("" if plan.sensitivity else
                               " Sensitivity: this run reused cached alternative runs where it could "
                               "(`repro paper=" + key + " sensitivity=true` reruns them all)."), ""]
    lines += ["## Experiments", "", "| experiment | what | status | expected | simulated [s] | wall [s] | source "
              "| note |", "|---|---|---|---|---|---|---|---|"]
    for name, exp in plan.experiments.items():
        e = experiments.get(name)
        if e is None:
            lines.append(f"| {name} | {cell(exp.description)} | not run | {exp.expect} | - | - | | |")
            continue
        lines.append(f"| {name} | {cell(exp.description)} | {e['status']} | {e.get('expect', 'ok')} | "
                     f"{float(e.get('sim_s') or 0):.3g} | {float(e.get('wall_s') or 0):.2f} | "
                     f"{cell(str(e.get('source', '')))} | {cell(str(e.get('message', '')))} |")
    repro_rows = [(cid, e) for cid, e in claims.items() if e.get("kind", "reproduction") != CHECK
                  and e["status"] != "not-reproducible"]
    check_rows = [(cid, e) for cid, e in claims.items() if e.get("kind") == CHECK]
    nr_rows = [(cid, e) for cid, e in claims.items() if e["status"] == "not-reproducible"]
    lines += ["", "## Claims", "", "| claim | figure | the paper says | paper | ours | tolerance | verdict | "
              "negative controls (status, value) | depends on | note |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for cid, e in repro_rows:
        unit = _unit(e)
        lines.append(f"| `{cid}` | {e['figure']} | {cell(e['statement'])} | {fmt(e['paper'])}{unit} | "
                     f"{fmt(e['value'])}{unit} | {_tol(e)} | {_verdict(e)} | {cell(_controls_cell(e))} | "
                     f"{cell(_depends_cell(e))} | {cell(e.get('note') or '')} |")
    if check_rows:
        lines += ["", "### Checks", "", "True by construction of our own inputs, or numerics checks; not "
                  "counted as reproduced.", "",
                  "| check | figure | what | expected | ours | tolerance | status | note |",
                  "|---|---|---|---|---|---|---|---|"]
        for cid, e in check_rows:
            unit = _unit(e)
            lines.append(f"| `{cid}` | {e['figure']} | {cell(e['statement'])} | {fmt(e['paper'])}{unit} | "
                         f"{fmt(e['value'])}{unit} | {_tol(e)} | **{e['status']}** | {cell(e.get('note') or '')} |")
    if nr_rows:
        lines += ["", "### Not reproducible", "", "| claim | figure | the paper says | why |", "|---|---|---|---|"]
        for cid, e in nr_rows:
            lines.append(f"| `{cid}` | {e['figure']} | {cell(e['statement'])} | {cell(e.get('note') or '')} |")
    if plan.assumptions:
        lines += ["", "## Assumptions", "", "Inputs the text does not print, or prints ambiguously; the "
                  "reading used and the alternatives run ([SENSITIVITY.md](SENSITIVITY.md)).", "",
                  "| assumption | the text | reading | why | alternatives: claims whose status flips |",
                  "|---|---|---|---|---|"]
        for a in plan.assumptions:
            alts = assumptions.get(a.id, {}).get("alternatives", {})
            decided = assumptions.get(a.id, {}).get("integration_decided", {})
            flips = "; ".join(f"{alt}: {_named(v)}" + (f" (decided by the integration: {_named(decided[alt])})"
                                                        if isinstance(decided.get(alt), list) and decided[alt]
                                                        else "")
                              for alt, v in alts.items())
            lines.append(f"| `{a.id}` | {cell(a.text)} | {cell(a.reading)} | {cell(a.why)} | {cell(flips)} |")
    lines += ["", "## Figures", ""]
    for fid, spec in plan.paper.figures.items():
        lines += [f"### {fid}", "", f"{spec.get('title', '')}", ""]
        if fid in captions and not any(n.startswith("not drawn") for n in captions[fid]):
            lines.append(f"![{fid}](figures/{fid}.png)")
        for note in captions.get(str(fid), []):
            lines.append(f"- note: {note}")
        lines.append("")
    deviations = notes_section(key, "Deviations from the paper")
    if deviations:
        lines += ["## What differs from the paper, and why", "", deviations, ""]
    env = provenance["environment"]
    lines += ["## Environment", "", ", ".join(f"{k} {v}" for k, v in env.items()), "",
              "The resolved configuration of every experiment is in [config/](config/); the data every "
              "figure and claim reads, at the figures' resolution, in [data/](data/).", ""]
    return "\n".join(lines)


def write_index(results_dir: Path, keys: list[str]) -> Path:
    """results/README.md: per paper, the claim counts, a thumbnail of each figure and its verdicts."""
    lines = ["# Results", "", "Regenerated by `repro paper=all` (or one paper at a time with "
             "`repro paper=<key>`); each report lists its claims, their negative controls, the declared "
             "assumptions and what differs from the paper.", "",
             "| paper | reproduced | weak | fail (robust) | fail (an alternative rescues) | fail (not evaluated "
             "or not settled) | checks pass/fail | not reproducible | assumptions | experiments as declared | "
             "report |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    gallery: list[str] = []
    for key in keys:
        metrics = _read_json(results_dir / key / "metrics.json")
        if not metrics:
            lines.append(f"| {key} | not run | | | | | | | | | |")
            continue
        s = metrics.get("summary", {})
        exps = metrics.get("experiments", {})
        ok = sum(e.get("status") == e.get("expect", "ok") for e in exps.values())
        lines.append(f"| `{key}` | {s.get('reproduced', 0)} | {s.get('weak', 0)} | {s.get('fail_robust', 0)} | "
                     f"{s.get('fail_depends', 0)} | {s.get('fail_unknown', 0)} | {s.get('checks_pass', 0)}/"
                     f"{s.get('checks_fail', 0)} | {s.get('not_reproducible', 0)} | {s.get('assumptions', 0)} | "
                     f"{ok}/{len(exps)} | [REPORT.md]({key}/REPORT.md) |")
        gallery += ["", f"## {key}", "", _read_title(results_dir / key / "REPORT.md"), ""]
        by_figure: dict[str, list[str]] = {}
        for cid, e in metrics.get("claims", {}).items():
            mark = {"pass": "pass", "fail": "FAIL", "not-reproducible": "n/r"}.get(e.get("status"), "?")
            if e.get("status") == "pass" and e.get("weak"):
                mark = "weak"
            if e.get("kind") == CHECK:
                mark = f"check {mark}"
            by_figure.setdefault(str(e.get("figure")), []).append(f"`{cid}` {mark}")
        gallery += ["| figure | claims |", "|---|---|"]
        for fid in metrics.get("figures", []):
            thumb = f"<img src=\"{key}/figures/{fid}.png\" width=\"220\">"
            gallery.append(f"| {thumb}<br>{fid} | {'<br>'.join(by_figure.get(fid, [])) or '-'} |")
    path = results_dir / "README.md"
    results_dir.mkdir(parents=True, exist_ok=True)
    text = "\n".join(lines + ["", "# Gallery"] + gallery) + "\n"
    try:
        if path.read_text() == text:
            return path  # unchanged: not rewritten
    except (OSError, UnicodeDecodeError):
        pass
    tmp = path.with_name(".README.md.tmp")
    tmp.write_text(text)
    tmp.replace(path)
    return path


def _read_title(report_md: Path) -> str:
    try:
        first = report_md.read_text().splitlines()[0]
    except (OSError, IndexError):
        return ""
    return first.removeprefix("# Reproduction report: ")
