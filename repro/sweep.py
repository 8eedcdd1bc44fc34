"""Gather a Hydra multirun: one table and one plot per sweep (a Hydra callback).

At the end of a multirun, ``GatherSweep`` reads every job's overrides (``<job>/.hydra/overrides.yaml``)
and results (``<job>/results/<paper>/metrics.json``, or the folder named in ``<job>/results_dir.txt``
when the sweep was given a ``results_dir``) and writes into Hydra's ``hydra.sweep.dir``:

- ``sweep.csv``: one row per job: its overrides (one column per swept key), each claim's value, the
  experiments' status, and the job's status (``ok``, ``claims failed``, ``experiment not ok``, ``no result``);
- ``sweep.png``: each claim value against the swept parameter (the first numeric swept key).

Jobs that failed are listed on stderr.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402
from hydra.experimental.callback import Callback  # noqa: E402
from omegaconf import DictConfig  # noqa: E402


RESULTS_POINTER = "results_dir.txt"  # in each job folder: where the job wrote its results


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
    pointer = job / RESULTS_POINTER
    folder = Path(pointer.read_text().strip()) if pointer.exists() else job / "results"
    found = sorted(folder.glob("*/metrics.json"))
    if not found:
        row["status"] = "no result"
        return row
    statuses = []
    for path in found:
        metrics = json.loads(path.read_text())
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
    return row


def gather(sweep_dir: Path, swept: list[str]) -> pd.DataFrame:
    """Write sweep.csv and sweep.png for the jobs under ``sweep_dir``; the table."""
    jobs = sorted((p for p in sweep_dir.iterdir() if p.is_dir() and p.name.isdigit()), key=lambda p: int(p.name))
    table = pd.DataFrame([job_row(j) for j in jobs])
    table.to_csv(sweep_dir / "sweep.csv", index=False)
    numeric = [k for k in swept if k in table and pd.api.types.is_numeric_dtype(table[k])]
    claims = [c for c in table.columns if c not in {"job", "status", "why", *swept}
              and not c.endswith(".status")
              and c not in {"experiment", "paper"} and pd.api.types.is_numeric_dtype(table[c])]
    if numeric and claims and len(table) > 1:
        x = numeric[0]
        ncols = min(3, len(claims))
        nrows = -(-len(claims) // ncols)
        fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.0 * nrows), squeeze=False)
        order = table.sort_values(x)
        for ax, c in zip(axes.flat, claims):
            ax.plot(order[x], order[c], "o-")
            ax.set_xlabel(x)
            ax.set_title(c, fontsize=8)
            ax.grid(True, alpha=0.3)
        for ax in list(axes.flat)[len(claims):]:
            ax.set_visible(False)
        fig.tight_layout()
        fig.savefig(sweep_dir / "sweep.png", dpi=100)
        plt.close(fig)
    return table


class GatherSweep(Callback):
    """Hydra callback: gather the jobs' results when a multirun ends.

    When a job has an experiment that diverged or failed, or no result at all, the jobs are listed with
    the reason and the multirun exits with status 1 (after every job has run).
    """

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        """Write sweep.csv / sweep.png and list the jobs that did not succeed."""
        sweep_dir = Path(str(config.hydra.sweep.dir))
        swept = [str(o).partition("=")[0] for o in config.hydra.overrides.task if "," in str(o)]
        table = gather(sweep_dir, swept)
        print(f"[repro] sweep: {len(table)} job(s) gathered in {sweep_dir}/sweep.csv", file=sys.stderr)
        bad = table[table["status"].isin(["experiment not ok", "no result"])]
        for _, row in bad.iterrows():
            why = row.get("why") if isinstance(row.get("why"), str) else ""
            print(f"[repro] sweep: job {row['job']} {row['status']}" + (f": {why}" if why else ""),
                  file=sys.stderr)
        if len(bad):
            raise SystemExit(1)
