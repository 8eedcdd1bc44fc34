"""tenbult1993: figure kinds that read several experiments.

* :func:`compare_estimates` (figs. 10, 11) -- the parameter estimates of two runs (direct and composite
  adaptation) on one panel per parameter, with the true values dashed.
* :func:`late_zoom` (figs. 5, 7, 9, 13) -- the tracking errors over the late window of the paper's zoom
  panels (40-50 s), each run on its own scale.
* :func:`sweep_k` (sec. 3.2.1) -- the range of the tracking errors after the transient, and the settled
  estimate of p3 + p4, against the spring constant k, one experiment per k.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from repro.metrics.common import window
from repro.plotting import pyplot, save_figure
from repro.registry import figure_kind
from repro.results import Result

#: the true parameters (3.2) [kg, kg m, kg m^2, kg m^2]
P_TRUE = (3.0, 3.0, 15.0, 5.0)
_NAMES = ("p1_hat", "p2_hat", "p3_hat", "p4_hat")


@figure_kind("compare_estimates", reads=lambda spec: frozenset({"t", *_NAMES}))
def compare_estimates(spec: Mapping[str, Any], results: Mapping[str, Result], path: Any) -> list[str]:
    """p^1..p^4 of the experiments of ``spec["experiments"]`` (labelled by ``spec["labels"]``); an
    optional ``ylims`` (one [lo, hi] or null per parameter) clips a panel, and the caption says so."""
    names = list(spec["experiments"])
    labels = list(spec.get("labels", names))
    ylims = list(spec.get("ylims") or [None] * len(_NAMES))
    fig, axes = pyplot().subplots(2, 2, figsize=(10.4, 6.4), squeeze=False)
    notes: list[str] = []
    for ax, sig, p, ylim in zip(axes.flat, _NAMES, P_TRUE, ylims):
        for name, label in zip(names, labels):
            res = results[name]
            ax.plot(res.data["t"], res.data[sig], lw=1.1, label=label)
        ax.axhline(p, ls="--", color="0.4", lw=0.9, label=f"true {p:g}")
        if ylim is not None:
            ax.set_ylim(float(ylim[0]), float(ylim[1]))
            notes.append(f"{sig} axis clipped to [{float(ylim[0]):g}, {float(ylim[1]):g}]")
        ax.set_xlabel("Time [s]")
        ax.set_ylabel(f"{sig} (estimate of p{sig[1]})")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    for name in names:
        if not results[name].ok:
            notes.append(f"{name} is {results[name].status} at t = {results[name].sim_s:.3g} s")
    save_figure(fig, spec, path)
    return notes


@figure_kind("late_zoom", reads=lambda spec: frozenset({"t", "e_s", "e_e"}))
def late_zoom(spec: Mapping[str, Any], results: Mapping[str, Result], path: Any) -> list[str]:
    """e_s and e_e of each experiment of ``spec["experiments"]`` over [``t_min``, ``t_max``] (the zoom
    panels the paper prints beside figs. 5, 7, 9 and 13 read 40-50 s), one panel per run, on the data's
    own scale (drawn over the whole run, a 1e-4 late error would be flat under the -5 .. 5 transient)."""
    names = list(spec["experiments"])
    labels = list(spec.get("labels", names))
    t_min, t_max = float(spec.get("t_min", 40.0)), float(spec.get("t_max", 50.0))
    cols = 2 if len(names) > 1 else 1
    rows = int(np.ceil(len(names) / cols))
    fig, axes = pyplot().subplots(rows, cols, figsize=(10.4, 3.2 * rows), squeeze=False)
    notes: list[str] = []
    for ax, name, label in zip(axes.flat, names, labels):
        res = results[name]
        t = res.data["t"].to_numpy()
        if t[-1] < t_min:
            notes.append(f"{name} ends at t = {t[-1]:.3g} s, before the zoom window")
            continue
        mask = window(res, t_min, t_max)
        for sig in ("e_s", "e_e"):
            ax.plot(t[mask], res.data[sig].to_numpy()[mask], lw=1.1, label=sig)
        peak = float(np.max(np.hypot(res.data["e_s"].to_numpy()[mask], res.data["e_e"].to_numpy()[mask])))
        notes.append(f"{name}: max |e| over {t_min:g}-{t_max:g} s = {peak:.3g}")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("Time [s]")
        ax.set_ylabel("Tracking error [m, rad]")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(names):]:
        ax.set_visible(False)
    save_figure(fig, spec, path)
    return notes


def sweep_values(spec: Mapping[str, Any], results: Mapping[str, Result]) -> list[dict[str, float]]:
    """Per run of the sweep (a grid over ``model.k``: each Result carries its k in ``scalars["grid"]``):
    k, the range [min, max] of e_s and e_e and max |e| over
    [t_min, end], and the mean of p^3 + p^4 there. A run that ends before t_min (a short horizon set on
    the command line) is read over its last fifth instead, and ``t_from`` says so."""
    t_min = float(spec.get("t_min", 40.0))
    rows = []
    for name in spec["experiments"]:
        res = results[name]
        k = res.scalars["grid"]["model.k"]
        t_end = float(res.data["t"].iloc[-1])
        t_from = t_min if t_end > t_min else 0.8 * t_end
        mask = window(res, t_from)
        e = np.column_stack([res.data["e_s"].to_numpy()[mask], res.data["e_e"].to_numpy()[mask]])
        rows.append({"k": float(k), "t_from": t_from, "e_min": float(e.min()), "e_max": float(e.max()),
                     "e_abs_max": float(np.max(np.hypot(e[:, 0], e[:, 1]))),
                     "p34": float(np.mean(res.data["p34_hat"].to_numpy()[mask]))})
    return sorted(rows, key=lambda r: r["k"])


def _sweep_reads(spec: Mapping[str, Any]) -> frozenset[str]:
    return frozenset({"t", "e_s", "e_e", "p34_hat"})


@figure_kind("sweep_k", reads=_sweep_reads)
def sweep_k(spec: Mapping[str, Any], results: Mapping[str, Result], path: Any) -> list[str]:
    """The sec. 3.2.1 stiffness study: error range after the transient and p^3 + p^4 against k."""
    rows = sweep_values(spec, results)
    k = np.array([r["k"] for r in rows])
    fig, (ax1, ax2) = pyplot().subplots(1, 2, figsize=(10.4, 4.0))
    ax1.fill_between(k, [r["e_min"] for r in rows], [r["e_max"] for r in rows], alpha=0.3,
                     label="range of e_s, e_e")
    ax1.plot(k, [r["e_abs_max"] for r in rows], "o-", label="max |e|")
    ax1.set_xscale("log")
    ax1.set_xlabel("Spring constant k [N m/rad]")
    ax1.set_ylabel(f"Tracking error for t >= {float(spec.get('t_min', 40.0)):g} s [m, rad]")
    ax1.grid(True, alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.plot(k, [r["p34"] for r in rows], "o-", label="p^3 + p^4 (mean after the transient)")
    ax2.axhline(P_TRUE[2] + P_TRUE[3], ls="--", color="0.4", label="true p3 + p4 = 20")
    ax2.set_xscale("log")
    ax2.set_xlabel("Spring constant k [N m/rad]")
    ax2.set_ylabel("Estimate of p3 + p4 [kg m^2]")
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=7)
    save_figure(fig, spec, path)
    notes = ["; ".join(f"k = {r['k']:g}: e in [{r['e_min']:.3g}, {r['e_max']:.3g}], p3+p4 = {r['p34']:.3g}"
                       for r in rows)]
    short = [r for r in rows if r["t_from"] != float(spec.get("t_min", 40.0))]
    if short:
        notes.append("runs shorter than t_min, read over their last fifth: "
                     + ", ".join(f"k = {r['k']:g} from t = {r['t_from']:.3g} s" for r in short))
    return notes
