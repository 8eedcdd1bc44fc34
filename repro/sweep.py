"""Gather a Hydra multirun: one table and one plot per sweep (a Hydra callback).

At the end of a multirun, ``GatherSweep`` reads every job's overrides (``<job>/.hydra/overrides.yaml``)
and results (``<job>/results/<paper>/metrics.json``, or the folder named in ``<job>/results_dir.txt``
when the sweep was given a ``results_dir``) and writes into Hydra's ``hydra.sweep.dir``:

- ``sweep.csv``: one row per job: its overrides (one column per swept key), each claim's value, the
  experiments' status, the job's status (``ok``, ``claims failed``, ``bad input``, ``experiment not ok``,
  ``internal error``, ``no result``), why, and its exit status;
- ``sweep.png``: each claim value against the swept parameter (the first numeric swept key).

Each job records its exit status and reason in ``<job>/status.json`` (a refused or crashed job has no
results but still a row). Jobs that did not succeed are listed on stderr, and the sweep exits with the
worst job's status (the single-run codes).
"""

from __future__ import annotations

import json
import sys
from contextvars import ContextVar
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
import yaml
from hydra.experimental.callback import Callback
from omegaconf import DictConfig

from repro.errors import (EXIT_BAD_INPUT, EXIT_CLAIMS_DIFFER, EXIT_EXPERIMENT_FAILED,
                          EXIT_INTERNAL, EXIT_OK, STATUS)
from repro.plotting import pyplot, write_png


RESULTS_POINTER = "results_dir.txt"  # in each job folder: where the job wrote its results
JOB_STATUS = "status.json"  # in each job folder: the job's exit status and, when it did not finish, why

#: a job without a status file and without results (killed, or its launcher failed) counts as failed
_NO_RESULT_CODE = EXIT_EXPERIMENT_FAILED


def write_job_status(job_dir: Path, code: int, reason: str = "") -> None:
    """Record a job's exit status and reason in its folder for the gatherer (best effort)."""
    try:
        job_dir.mkdir(parents=True, exist_ok=True)
        tmp = job_dir / f".{JOB_STATUS}.tmp"
        tmp.write_text(json.dumps({"exit_code": int(code), "status": STATUS.get(code, f"exit {code}"),
                                   "reason": reason}) + "\n")
        tmp.replace(job_dir / JOB_STATUS)
    except OSError as exc:
        print(f"[repro] warning: cannot write {job_dir / JOB_STATUS}: {exc}", file=sys.stderr)


def read_job_status(job: Path) -> dict[str, Any] | None:
    """A job's recorded status (None when it wrote none)."""
    try:
        data = json.loads((job / JOB_STATUS).read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) and isinstance(data.get("exit_code"), int) else None


def _value(text: str) -> Any:
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError:
        return text


def job_row(job: Path) -> dict[str, Any]:
    """One job's overrides, claim values and status."""
    row: dict[str, Any] = {"job": job.name}
    try:
        overrides = yaml.safe_load((job / ".hydra" / "overrides.yaml").read_text()) or []
    except OSError:
        overrides = []
    for o in overrides:
        key, _, value = str(o).partition("=")
        row[key.lstrip("+~")] = _value(value)
    recorded = read_job_status(job)
    if recorded is not None and recorded["exit_code"] in (EXIT_BAD_INPUT, EXIT_INTERNAL):
        # refused or crashed before writing results: its reason (old results in its folder are not its)
        row["status"] = STATUS.get(recorded["exit_code"], f"exit {recorded['exit_code']}")
        row["why"] = str(recorded.get("reason") or "")
        row["exit_code"] = recorded["exit_code"]
        return row
    pointer = job / RESULTS_POINTER
    folder = Path(pointer.read_text().strip()) if pointer.exists() else job / "results"
    found = sorted(folder.glob("*/metrics.json"))
    if not found:
        row["status"] = "no result"
        row["why"] = str((recorded or {}).get("reason") or "no status and no results (killed?)")
        row["exit_code"] = _NO_RESULT_CODE
        return row
    statuses = []
    for path in found:
        try:
            metrics = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            row["status"], row["why"], row["exit_code"] = "no result", f"{path}: {exc}", _NO_RESULT_CODE
            return row
        for cid, entry in metrics.get("claims", {}).items():
            if entry.get("evaluated", True):
                row[cid] = entry.get("value")
                statuses.append(entry["status"])
        reasons = []
        for name, e in metrics.get("experiments", {}).items():
            row[f"{name}.status"] = e.get("status")
            statuses.append("experiment not ok" if e.get("status") != "ok" else "ok")
            if e.get("status") != "ok":
                reasons.append(f"{name} {e.get('status')}: {e.get('message', '')}")
        row["why"] = "; ".join(reasons)
    if "experiment not ok" in statuses:
        row["status"] = "experiment not ok"
    elif "fail" in statuses:
        row["status"] = "claims failed"
    else:
        row["status"] = "ok"
    derived = {"ok": EXIT_OK, "claims failed": EXIT_CLAIMS_DIFFER}.get(row["status"], EXIT_EXPERIMENT_FAILED)
    # the job's own exit status when it recorded one (it knows which experiments were expected to diverge)
    if recorded is not None:
        row["exit_code"] = recorded["exit_code"]
        row["status"] = STATUS.get(recorded["exit_code"], row["status"])
    else:
        row["exit_code"] = derived
    return row


def gather(sweep_dir: Path, swept: list[str]) -> pd.DataFrame:
    """Write sweep.csv and sweep.png for the jobs under ``sweep_dir``; the table (sweep.csv is written
    whatever the jobs did: a job that could not be read is a row with its reason)."""
    jobs = sorted((p for p in sweep_dir.iterdir() if p.is_dir() and p.name.isdigit()), key=lambda p: int(p.name))
    rows = []
    for j in jobs:
        try:
            rows.append(job_row(j))
        except Exception as exc:  # noqa: BLE001 - one unreadable job must not lose the table
            rows.append({"job": j.name, "status": "no result", "why": f"{type(exc).__name__}: {exc}",
                         "exit_code": _NO_RESULT_CODE})
    table = pd.DataFrame(rows, columns=None if rows else ["job", "status", "why", "exit_code"])
    table.to_csv(sweep_dir / "sweep.csv", index=False)
    numeric = [k for k in swept if k in table and pd.api.types.is_numeric_dtype(table[k])]
    claims = [c for c in table.columns if c not in {"job", "status", "why", "exit_code", *swept}
              and not c.endswith(".status")
              and c not in {"experiment", "paper"} and pd.api.types.is_numeric_dtype(table[c])]
    if numeric and claims and len(table) > 1:
        try:
            _plot(table, numeric[0], claims, sweep_dir / "sweep.png")
        except Exception as exc:  # noqa: BLE001 - the table is the result; the plot is a view of it
            print(f"[repro] warning: sweep.png not drawn: {type(exc).__name__}: {exc}", file=sys.stderr)
    return table


def _plot(table: pd.DataFrame, x: str, claims: list[str], path: Path) -> None:
    """Each claim value against the swept parameter ``x``."""
    ncols = min(3, len(claims))
    nrows = -(-len(claims) // ncols)
    fig, axes = pyplot().subplots(nrows, ncols, figsize=(4.2 * ncols, 3.0 * nrows), squeeze=False)
    order = table.sort_values(x)
    for ax, c in zip(axes.flat, claims):
        ax.plot(order[x], order[c], "o-")
        ax.set_xlabel(x)
        ax.set_title(c, fontsize=8)
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[len(claims):]:
        ax.set_visible(False)
    fig.tight_layout()
    write_png(fig, path, dpi=100)
    pyplot().close(fig)


def sweep_exit_code(table: pd.DataFrame) -> int:
    """The worst job's exit status (1 claims failed < 2 bad input < 3 experiment not ok < 4 internal)."""
    if table.empty or "exit_code" not in table:
        return EXIT_OK
    return int(max(int(c) for c in table["exit_code"].fillna(_NO_RESULT_CODE)))


@dataclass(frozen=True)
class Sweep:
    """A multirun under way: its folder and its swept keys."""

    folder: Path
    swept: tuple[str, ...]

    @staticmethod
    def of(config: DictConfig) -> "Sweep":
        return Sweep(Path(str(config.hydra.sweep.dir)),
                     tuple(str(o).partition("=")[0].lstrip("+~") for o in config.hydra.overrides.task
                           if "," in str(o)))


#: the multirun this process launched, from its start (so that an interrupted sweep is still gathered)
RUNNING: ContextVar[Sweep | None] = ContextVar("RUNNING", default=None)


def gather_interrupted() -> int | None:
    """After Ctrl-C in a multirun: write sweep.csv / sweep.png for the jobs that finished (a job cut
    short is a row "no result"); the number of rows, or None when no multirun was under way."""
    sweep = RUNNING.get()
    if sweep is None or not sweep.folder.is_dir():
        return None
    return len(gather(sweep.folder, list(sweep.swept)))


def release_joblib_workers(launcher: DictConfig) -> None:
    """When the sweep's jobs ran on the joblib launcher's worker processes: stop them now that every job
    has returned. loky keeps its workers for a next call, and this process's exit otherwise waits for
    them to end (0.4-0.7 s with a job's modules loaded, after the gather). They are idle, and a job's
    files, logs and messages are written and flushed before it returns. Nothing for another launcher, nor
    for ``n_jobs=1`` (joblib runs the jobs in this process then)."""
    if not str(launcher.get("_target_", "")).endswith(".JoblibLauncher") or launcher.get("n_jobs") == 1:
        return
    if "joblib.externals.loky.reusable_executor" not in sys.modules:  # no loky worker was started
        return
    from joblib.externals.loky import get_reusable_executor

    get_reusable_executor(reuse=True).shutdown(wait=False, kill_workers=True)


class GatherSweep(Callback):
    """Hydra callback: gather the jobs' results when a multirun ends (or, through
    :func:`gather_interrupted`, when it is interrupted).

    Every job that did not succeed is listed with its reason, and the multirun exits with the worst
    job's status, as a single run would (after every job has run).
    """

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        """Remember the sweep, for :func:`gather_interrupted`."""
        RUNNING.set(Sweep.of(config))

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        """Stop the launcher's idle workers (:func:`release_joblib_workers`), write sweep.csv / sweep.png,
        list the jobs that did not succeed, exit with the worst status."""
        sweep = Sweep.of(config)
        RUNNING.set(None)
        release_joblib_workers(config.hydra.launcher)
        sweep_dir = sweep.folder
        table = gather(sweep_dir, list(sweep.swept))
        print(f"[repro] sweep: {len(table)} job(s) gathered in {sweep_dir}/sweep.csv", file=sys.stderr)
        for _, row in table.iterrows():
            if row.get("status") == "ok":
                continue
            why = row.get("why") if isinstance(row.get("why"), str) else ""
            print(f"[repro] sweep: job {row['job']} {row['status']}" + (f": {why}" if why else ""),
                  file=sys.stderr)
        code = sweep_exit_code(table)
        if code:
            raise SystemExit(code)
