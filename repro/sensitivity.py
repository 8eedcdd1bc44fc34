"""SENSITIVITY.md and figures/sensitivity.png: every claim under every alternative reading of every
declared assumption, one assumption at a time (Issue "Verdicts a reviewer can trust", item 4).

Reads the claims' entries only (their ``alternatives``: "assumption/alternative" -> status and value).
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from repro.cache import canonical, code_digest
from repro.figure_store import FigureStore
from repro.plan import Plan
from repro.plotting import pyplot, write_png
from repro.verdicts import settled

_CODE = {"pass": 2, "fail": 0, "not run": 1}
_DECIDED = 3  # a cell whose status the paper's integration check does not confirm


def _colormap(colours: list[str]) -> Any:
    """A discrete colormap (matplotlib imported when a matrix is drawn)."""
    from matplotlib.colors import ListedColormap

    return ListedColormap(colours)


def columns(plan: Plan) -> list[str]:
    """The "assumption/alternative" columns of the matrix."""
    return [f"{a.id}/{alt}" for a in plan.assumptions for alt, _ in a.alternatives]


def _fmt(value: Any) -> str:
    return "-" if value is None else (f"{value:.4g}" if isinstance(value, float) else str(value))


def write_sensitivity(plan: Plan, claims: Mapping[str, Mapping[str, Any]], folder: Path,
                      figures: FigureStore | None = None) -> None:
    """Write SENSITIVITY.md and figures/sensitivity.png under ``folder`` (the figure copied from
    ``figures`` when one was drawn before from the same matrix; no figure when no cell was evaluated)."""
    cols = columns(plan)
    rows = [cid for cid in claims if cid in plan.judged and claims[cid].get("evaluated", True)]
    lines = [f"# Sensitivity: {plan.paper.title}", "",
             "Each claim under each alternative reading of a declared assumption (one assumption at a time; "
             "the readings are in REPORT.md, \"Assumptions\", and `conf/paper/" + plan.key + ".yaml`). A cell "
             "is the status and value under that reading; **bold** marks a status that differs from the "
             "reading used. A failing claim that no column turns into a pass is a robust disagreement with "
             "the paper; one that some column rescues depends on that assumption.", ""]
    check = plan.integration_check
    if check is not None:
        lines += [f"Every cell is also run under `{check.id}` (the paper's integration check: "
                  f"{', '.join(f'`{o}`' for o in check.overrides)}). A cell marked **decided by the integration** "
                  "has another status there (given after it): that status is decided by the integration's error, "
                  "not by the reading, and it is left out of the claim's \"depends on\" and \"rescued by\".", ""]
    if not plan.sensitivity:
        lines += ["This file was written by a run without `sensitivity=true`: cells whose runs were not in "
                  "the cache are \"not evaluated\".", ""]
    lines += ["| claim | used | " + " | ".join(f"`{c}`" for c in cols) + " |",
              "|---|---|" + "---|" * len(cols)]
    matrix = np.full((len(rows), len(cols)), 1.0)
    evaluated = False  # any cell
    for i, cid in enumerate(rows):
        e = claims[cid]
        cells = []
        for j, col in enumerate(cols):
            alt = (e.get("alternatives") or {}).get(col)
            if alt is None:
                cells.append("not evaluated")
                continue
            evaluated = True
            text = f"{alt['status']} ({_fmt(alt['value'])})"
            text = f"**{text}**" if alt["status"] != e["status"] else text
            if not settled(alt):
                again = alt["integration_check"]
                text += f"; **decided by the integration**: {again['status']} ({_fmt(again['value'])})"
            cells.append(text)
            matrix[i, j] = _CODE.get(alt["status"], 1) if settled(alt) else _DECIDED
        lines.append(f"| `{cid}` | {e['status']} ({_fmt(e.get('value'))}) | " + " | ".join(cells) + " |")
    if not evaluated:
        lines += ["", "No cell was evaluated, so `figures/sensitivity.png` is not drawn."]
    (folder / "SENSITIVITY.md").write_text("\n".join(lines) + "\n")
    dest = folder / "figures" / "sensitivity.png"
    if not evaluated:
        # no cell evaluated (a run without sensitivity=true and no alternative run in the cache): an
        # all-grey matrix would say nothing, and it cost ~0.3 s of every such run (every sweep job)
        dest.unlink(missing_ok=True)
        return
    flips = [[_cell_status((claims[cid].get("alternatives") or {}).get(col)) for col in cols] for cid in rows]
    key = hashlib.sha256(canonical({"rows": rows, "cols": cols, "matrix": matrix.tolist(), "flips": flips,
                                    "base": [claims[cid]["status"] for cid in rows],
                                    "code": code_digest()}).encode()).hexdigest()
    dest.parent.mkdir(exist_ok=True)
    if figures is not None and figures.get(key, dest) is not None:
        return
    label = max(len(r) for r in rows)
    fig, ax = pyplot().subplots(figsize=(2.5 + 0.08 * label + 0.5 * len(cols),
                                    2.4 + 0.26 * len(rows) + 0.07 * max(len(c) for c in cols)))
    ax.imshow(matrix, cmap=_colormap(["#d9534f", "#dddddd", "#5cb85c", "#f0ad4e"]), vmin=0, vmax=3,
              aspect="auto")
    for i, cid in enumerate(rows):
        base = claims[cid]["status"]
        for j, col in enumerate(cols):
            alt = (claims[cid].get("alternatives") or {}).get(col)
            if alt is not None and alt["status"] != base and settled(alt):
                ax.text(j, i, "flip", ha="center", va="center", fontsize=6)
    ax.set_xticks(range(len(cols)), cols, rotation=60, ha="right", fontsize=7)
    ax.set_yticks(range(len(rows)), rows, fontsize=7)
    decided = ", amber decided by the integration" if plan.integration_check is not None else ""
    ax.set_title(f"claims under alternative readings (green pass, red fail, grey not evaluated{decided})",
                 fontsize=8)
    fig.tight_layout()
    write_png(fig, dest, dpi=100)
    pyplot().close(fig)
    if figures is not None:
        figures.put(key, dest, [])


def _cell_status(cell: Mapping[str, Any] | None) -> str | None:
    """What a cell shows in the figure: its status, or "decided" (the integration check disagrees)."""
    if cell is None:
        return None
    return cell["status"] if settled(cell) else "decided"
