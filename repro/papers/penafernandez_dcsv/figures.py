"""penafernandez_dcsv: the paper's figure kinds: ``paths_3d`` (fig. 5), ``violation_panels`` (fig. 6) and
``stick_figures`` (figs. 3, 4)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from repro.plotting import save_figure  # noqa: E402
from repro.registry import figure_kind  # noqa: E402
from repro.results import Result  # noqa: E402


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
    """Fig. 5: end-effector paths of the runs in the world frame, with the target and its ends."""
    fig = plt.figure(figsize=(11.0, 5.0))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    notes: list[str] = []
    first = None
    for exp in spec["experiments"]:
        res = results[exp]
        d = res.data
        first = d if first is None else first
        ax.plot(d["X"], d["Y"], d["Z"], lw=1.1, label=_label(spec, exp))
        ax2.plot(d["t"], 1000.0 * d["e_pos"], lw=1.1, label=_label(spec, exp))
        if not res.ok:
            notes.append(f"{exp} is {res.status} at t = {res.sim_s:.3g} s")
    if first is not None:
        ax.plot(first["X_d"], first["Y_d"], first["Z_d"], "k--", lw=0.9, label="Target")
        s, e = spec.get("start"), spec.get("end")
        if s is not None:
            ax.scatter(*s, marker="v", color="k", s=30, label=f"Start {tuple(s)}")
        if e is not None:
            ax.scatter(*e, marker="o", facecolors="none", edgecolors="k", s=40, label=f"End {tuple(e)}")
        _cube_limits(ax, np.vstack([first[["X_d", "Y_d", "Z_d"]].to_numpy()]
                                   + [results[x].data[["X", "Y", "Z"]].to_numpy() for x in spec["experiments"]]))
    ax.set_xlabel("X (m)")
    ax.set_ylabel("Y (m)")
    ax.set_zlabel("Z (m)")
    ax.legend(fontsize=6, loc="upper left")
    ax2.set_xlabel("Time [s]")
    ax2.set_ylabel("Position error |p_d - p| [mm]")
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=7)
    save_figure(fig, spec, path)
    return notes


@figure_kind("violation_panels")
def violation_panels(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Fig. 6: ||A^T(q) q'||_inf against time, one panel per group of runs (``panels: [[exp, ...]]``)."""
    panels = list(spec["panels"])
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.0, 2.8 * len(panels)), squeeze=False)
    notes: list[str] = []
    for ax, panel in zip(axes[:, 0], panels):
        for exp in panel["experiments"]:
            d = results[exp].data
            ax.plot(d["t"], d["violation"], lw=1.1, label=_label(spec, exp))
            notes.append(f"{exp}: max ||A^T q'||_inf = {d['violation'].max():.3g} rad/s")
        ax.set_xlabel("Time [s]")
        ax.set_ylabel("||A^T(q) q'||_inf [rad/s]")
        ax.set_title(panel.get("title", ""), fontsize=9)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    save_figure(fig, spec, path)
    return notes


@figure_kind("stick_figures")
def stick_figures(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Figs. 3, 4: the arm as a stick figure (frame origins) at the listed times, with the path so far."""
    res = results[spec["experiments"][0]]
    d = res.data
    times = list(spec["times"])
    fig = plt.figure(figsize=(2.6 * len(times), 3.0))
    t = d["t"].to_numpy()
    every = np.vstack([d[[f"o{i}_{a}" for a in "XYZ"]].to_numpy() for i in range(7)])
    for j, tj in enumerate(times):
        k = int(np.argmin(np.abs(t - float(tj))))
        ax = fig.add_subplot(1, len(times), j + 1, projection="3d")
        pts = np.array([[d[f"o{i}_{a}"].iloc[k] for a in "XYZ"] for i in range(7)])
        ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "-o", color="C0", ms=2.5, lw=2.0)
        ax.plot(d["X"].iloc[:k + 1], d["Y"].iloc[:k + 1], d["Z"].iloc[:k + 1], color="C3", lw=1.0)
        ax.plot(d["X_d"], d["Y_d"], d["Z_d"], "k--", lw=0.6)
        ax.set_title(f"t = {t[k]:.2f} s", fontsize=8)
        _cube_limits(ax, every)
        ax.tick_params(labelsize=5)
    fig.suptitle(spec.get("title", ""), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [] if res.ok else [f"the run is {res.status} at t = {res.sim_s:.3g} s"]
