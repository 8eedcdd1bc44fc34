"""fat2010: figure kinds of its own.

* :func:`estimates_on_own_scale` (fig. 5) -- each estimate against its true value on the data's own scale,
  with the printed axis range of that panel shaded (fig. 5's D11 axis, 0..0.8, is below the true D11 at the
  start of the circle, 0.829: a panel clipped to the printed axis would hide it).
* :func:`sweep_kd` (the K_d sweep, NOTES.md sec. 2c) -- the end-point error of each run of the sweep against
  time on a log scale, with the chapter's K_d > I/4 named in the legend.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from repro.metrics.common import norm_of
from repro.plotting import pyplot, save_figure
from repro.registry import figure_kind
from repro.results import Result


def _estimates_reads(spec: Mapping[str, Any]) -> frozenset[str]:
    return frozenset({"t", *(str(p["y"]) for p in spec["panels"]), *(str(p["ref"]) for p in spec["panels"])})


@figure_kind("estimates_on_own_scale", reads=_estimates_reads)
def estimates_on_own_scale(spec: Mapping[str, Any], results: Mapping[str, Result], path: Any) -> list[str]:
    """One panel per ``{y: estimate, ref: true value, ylabel, paper_range: [lo, hi]}`` of the first
    experiment; the y axis spans the data (estimate and true value), the printed range is shaded and its
    bounds dotted, and the caption gives, per panel, the data's span against the printed range."""
    res = results[str(spec["experiments"][0])]
    panels = list(spec["panels"])
    ncols = 2
    nrows = int(np.ceil(len(panels) / ncols))
    fig, axes = pyplot().subplots(nrows, ncols, figsize=(10.4, 3.6 * nrows), squeeze=False)
    notes: list[str] = []
    t = res.data["t"].to_numpy()
    for ax, panel in zip(axes.flat, panels):
        est, true = res.data[str(panel["y"])].to_numpy(), res.data[str(panel["ref"])].to_numpy()
        lo, hi = (float(v) for v in panel["paper_range"])
        ax.plot(t, est, lw=1.2, label=f"{panel['y']} (estimate)")
        ax.plot(t, true, "--", lw=0.9, label=f"{panel['ref']} (true)")
        d_lo, d_hi = float(min(est.min(), true.min())), float(max(est.max(), true.max()))
        span = max(d_hi - d_lo, 1e-12)
        ax.set_ylim(d_lo - 0.08 * span, d_hi + 0.08 * span)
        ax.axhspan(lo, hi, color="0.85", alpha=0.5, zorder=0, label=f"printed axis [{lo:g}, {hi:g}]")
        for bound in (lo, hi):
            ax.axhline(bound, color="0.35", ls=":", lw=1.0)
        ax.set_xlabel("Time [s]")
        ax.set_ylabel(str(panel.get("ylabel", panel["y"])))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
        notes.append(f"{panel['y']} spans [{est.min():.3g}, {est.max():.3g}], {panel['ref']} [{true.min():.3g}, "
                     f"{true.max():.3g}] against the printed axis [{lo:g}, {hi:g}] (shaded)")
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    if not res.ok:
        notes.append(f"{res.experiment} is {res.status} at t = {res.sim_s:.3g} s ({res.message})")
    save_figure(fig, spec, path)
    return notes


def _sweep_reads(spec: Mapping[str, Any]) -> frozenset[str]:
    return frozenset({"t", "e_x", "e_y"})


@figure_kind("sweep_kd", reads=_sweep_reads)
def sweep_kd(spec: Mapping[str, Any], results: Mapping[str, Result], path: Any) -> list[str]:
    """|e| of the end point against time for each run of the K_d sweep (each Result carries its K_d in
    ``scalars["grid"]``), log scale, with the 1 cm and 2 cm levels of the tracking readings dotted."""
    fig, ax = pyplot().subplots(figsize=(7.0, 4.2))
    notes: list[str] = []
    for name in spec["experiments"]:
        res = results[str(name)]
        kd = float(res.scalars["grid"]["controller.K_d"])
        err = norm_of(res, ("e_x", "e_y"))
        side = "above" if kd > 0.25 else ("at" if kd == 0.25 else "below")
        ax.plot(res.data["t"], err, lw=1.1, label=f"K_d = {kd:g} I ({side} the chapter's I/4)")
        if not res.ok:
            notes.append(f"{name} is {res.status} at t = {res.sim_s:.3g} s ({res.message})")
    for level in (0.01, 0.02):
        ax.axhline(level, color="0.35", ls=":", lw=1.0)
    ax.set_yscale("log")
    ax.set_xlabel("Time [s]")
    ax.set_ylabel("End-point error |e| [m]")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=7)
    save_figure(fig, spec, path)
    return notes
