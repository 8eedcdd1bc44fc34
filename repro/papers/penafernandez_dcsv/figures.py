"""penafernandez_dcsv: the paper's figure kinds: ``paths_3d`` (fig. 5), ``violation_panels`` (fig. 6) and
``stick_figures`` (figs. 3, 4)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np

from repro.papers.penafernandez_dcsv.metrics import printed_violation_series
from repro.plotting import pyplot, save_figure, write_png
from repro.registry import figure_kind
from repro.results import Result


def _cube_limits(ax: Any, points: np.ndarray, margin: float = 0.08) -> None:
    """Equal scales on the three axes of a 3-D plot around ``points`` (k, 3)."""
    lo, hi = np.nanmin(points, axis=0), np.nanmax(points, axis=0)
    centre, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo)) * (1.0 + margin)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)


def _label(spec: Mapping[str, Any], exp: str) -> str:
    return str(dict(spec.get("labels", {})).get(exp, exp))


@figure_kind("paths_3d")
def paths_3d(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Fig. 5: the position error |p_d - p| of every run against time (the informative panel, large),
    with the end-effector paths in the world frame beside it (small: at millimetre errors the six
    paths and the target cannot be told apart at the path's 0.54 m scale)."""
    fig = pyplot().figure(figsize=(12.0, 5.0))
    grid = fig.add_gridspec(1, 3)
    ax2 = fig.add_subplot(grid[0, :2])
    ax = fig.add_subplot(grid[0, 2], projection="3d")
    notes: list[str] = []
    first = None
    for k, exp in enumerate(spec["experiments"]):
        res = results[exp]
        d = res.data
        first = d if first is None else first
        style = "-" if k % 2 == 0 else "--"
        ax.plot(d["X"], d["Y"], d["Z"], lw=0.9, ls=style, label=_label(spec, exp))
        ax2.plot(d["t"], 1000.0 * d["e_pos"], lw=1.3, ls=style, label=_label(spec, exp))
        notes.append(f"{exp}: max |p_d - p| = {1000.0 * d['e_pos'].max():.3g} mm")
        if not res.ok:
            notes.append(f"{exp} is {res.status} at t = {res.sim_s:.3g} s")
    if first is not None:
        ax.plot(first["X_d"], first["Y_d"], first["Z_d"], "k:", lw=0.9, label="Target")
        s, e = spec.get("start"), spec.get("end")
        if s is not None:
            ax.scatter(*s, marker="v", color="k", s=30, label=f"Start {tuple(s)}")
        if e is not None:
            ax.scatter(*e, marker="o", facecolors="none", edgecolors="k", s=40, label=f"End {tuple(e)}")
        _cube_limits(ax, np.vstack([first[["X_d", "Y_d", "Z_d"]].to_numpy()]
                                   + [results[x].data[["X", "Y", "Z"]].to_numpy() for x in spec["experiments"]]))
    ax.set_xlabel("X (m)", fontsize=7)
    ax.set_ylabel("Y (m)", fontsize=7)
    ax.set_zlabel("Z (m)", fontsize=7)
    ax.tick_params(labelsize=6)
    ax.set_title("paths (indistinguishable at mm errors)", fontsize=8)
    ax.legend(fontsize=5, loc="upper left")
    ax2.set_xlabel("Time [s]")
    ax2.set_ylabel("Position error |p_d - p| [mm]")
    ax2.set_title("position error (what tells the controllers apart)", fontsize=9)
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=8)
    save_figure(fig, spec, path)
    return notes


#: lower end of fig. 6's log axis [rad/s]: the physical mismatch starts from exactly 0 at rest, and
#: values below ~1e-16 rad/s are under the rounding of the rates themselves
_FLOOR = 1e-16


@figure_kind("violation_panels")
def violation_panels(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Fig. 6 on a log axis, one panel per group of runs (``panels: [[exp, ...]]``): the physical rate
    mismatch ||A^T(q) q'||_inf = |q1' - theta1'|/sqrt(2) (solid; the ``violation`` column) next to the
    printed A(q) evaluated literally in floating point (dashed; zero in exact arithmetic, so what is
    drawn is rounding: :func:`repro.papers.penafernandez_dcsv.metrics.printed_violation_series`; gaps
    where J_b is singular to working precision)."""
    panels = list(spec["panels"])
    fig, axes = pyplot().subplots(len(panels), 1, figsize=(7.5, 3.2 * len(panels)), squeeze=False)
    notes: list[str] = []
    for ax, panel in zip(axes[:, 0], panels):
        for k, exp in enumerate(panel["experiments"]):
            d = results[exp].data
            printed = printed_violation_series(results[exp])
            colour = f"C{k}"
            ax.semilogy(d["t"], d["violation"], color=colour, lw=1.2,
                        label=f"{_label(spec, exp)}: |q1' - theta1'|/sqrt(2)")
            ax.semilogy(d["t"], printed, color=colour, lw=1.0, ls="--",
                        label=f"{_label(spec, exp)}: printed A(q), floating point")
            notes.append(f"{exp}: max physical {d['violation'].max():.3g} rad/s, "
                         f"max printed-formula (rounding) {np.nanmax(printed):.3g} rad/s")
        scale = panel.get("paper_scale")
        if scale is not None:
            ax.axhline(float(scale), color="0.35", ls=":", lw=1.0, label=f"paper's scale {float(scale):.0e}")
        ax.set_ylim(bottom=_FLOOR)
        ax.set_xlabel("Time [s]")
        ax.set_ylabel("||A^T(q) q'||_inf [rad/s]")
        ax.set_title(panel.get("title", ""), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6, loc="center right")
    save_figure(fig, spec, path)
    return notes


@figure_kind("stick_figures")
def stick_figures(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Figs. 3, 4: the arm as a stick figure (frame origins) at the paper's snapshot times, with the
    path so far. ``times_ms``: the printed times read as milliseconds (the printed "s" cannot be
    seconds: up to 1716 on a 0-2 s run), each drawn at the nearest sample of our run."""
    res = results[spec["experiments"][0]]
    d = res.data
    times = [float(v) for v in spec["times_ms"]]
    fig = pyplot().figure(figsize=(2.6 * len(times), 3.0))
    t = d["t"].to_numpy()
    every = np.vstack([d[[f"o{i}_{a}" for a in "XYZ"]].to_numpy() for i in range(7)])
    notes: list[str] = []
    for j, t_ms in enumerate(times):
        k = int(np.argmin(np.abs(t - 1e-3 * t_ms)))
        if abs(t[k] - 1e-3 * t_ms) > 0.5 * float(np.min(np.diff(t))) + 1e-12:
            notes.append(f"printed {t_ms:g} ms is outside the run (drawn at t = {t[k]:.3g} s)")
        ax = fig.add_subplot(1, len(times), j + 1, projection="3d")
        pts = np.array([[d[f"o{i}_{a}"].iloc[k] for a in "XYZ"] for i in range(7)])
        ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "-o", color="C0", ms=2.5, lw=2.0)
        ax.plot(d["X"].iloc[:k + 1], d["Y"].iloc[:k + 1], d["Z"].iloc[:k + 1], color="C3", lw=1.0)
        ax.plot(d["X_d"], d["Y_d"], d["Z_d"], "k--", lw=0.6)
        ax.set_title(f"printed {t_ms:g} ms\n(sample t = {t[k]:.2f} s)", fontsize=7)
        _cube_limits(ax, every)
        ax.tick_params(labelsize=5)
    fig.suptitle(spec.get("title", ""), fontsize=9)
    fig.tight_layout()
    write_png(fig, path, dpi=110)
    pyplot().close(fig)
    return notes + ([] if res.ok else [f"the run is {res.status} at t = {res.sim_s:.3g} s"])
