"""Figures from Results: the generic figure kind ``panels`` (time series, X-Y paths).

A figure declaration (paper config) names its experiments and its panels. A panel plots ``y`` signals
against time (``kind: timeseries``, the default) or one signal against another (``kind: xy``), with
dashed references (``ref``), a ``scale`` for the values, labels, a log axis (``log: true``), and the
paper's printed axis ranges (``paper_xlim``/``paper_ylim``). A panel reads the figure's first experiment,
or overlays several runs (``runs: [ids]``, each labelled by its id; a grid's name stands for its runs).

Printed ranges never flatten our data: the printed range is used as the axis only when our data fill a
fair part of it (:data:`FILL`); otherwise the axis follows our data, the printed range is marked by
dotted lines where it is in view, and the figure's notes say so. A paper's own figure kinds live in
``repro.papers.<key>.figures``.
"""

from __future__ import annotations

import io
from contextvars import ContextVar
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Any, Callable, Iterable, Mapping

import numpy as np

from repro.registry import figure_kind
from repro.results import Result

_LABELS = {"x": "x", "y": "y", "x_d": "x_d", "y_d": "y_d", "e_x": "e_x = x_d - x",
           "e_y": "e_y = y_d - y", "u1": "u1 (motor 1)", "u2": "u2 (motor 2)"}


@lru_cache(maxsize=1)
def pyplot() -> ModuleType:
    """``matplotlib.pyplot`` on the Agg backend, imported on first use: a run that draws nothing (a warm
    run, a sweep job's plan) does not pay matplotlib's import (~0.5 s)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


#: when set (repro.api), the figures written are kept open here by file stem instead of being closed
KEEP_FIGURES: ContextVar[dict[str, Any] | None] = ContextVar("KEEP_FIGURES", default=None)


#: zlib's level for the figures' PNGs (6, its default: level 9 takes 8 x the time for 10 % less)
PNG_COMPRESS_LEVEL = 6


def write_png(fig: Any, path: Path, dpi: int = 110) -> None:
    """Write ``fig`` as a PNG of at most 256 colours (line plots lose nothing visible; the committed
    figures are a third of the size of matplotlib's true-colour PNGs). Deterministic: the same drawing
    gives the same bytes. Pillow is matplotlib's own dependency.

    The drawing reaches Pillow as raw RGBA pixels (no true-colour PNG encoded and decoded on the way:
    ~0.1 s a figure); the pixels are those of matplotlib's PNG. The palette is Pillow's fast octree
    (white and black come out as 254 and 1 of 255; a pixel's colour within 12-46 of 255, against 44-117
    for median cut, the mean 1-4 against 0.1-0.3, measured on the 62 figures) and zlib's default level:
    16 ms a figure against 108 ms for median cut with ``optimize``, and files 8-18 % smaller."""
    from PIL import Image  # matplotlib's own dependency, loaded with it

    buffer = io.BytesIO()
    fig.savefig(buffer, format="rgba", dpi=dpi)
    height, width = fig.canvas.buffer_rgba().shape[:2]  # the canvas savefig drew on, (rows, columns, 4)
    if len(buffer.getbuffer()) != 4 * width * height:
        raise RuntimeError(f"{path.name}: {len(buffer.getbuffer())} bytes of RGBA for a {width} x {height} canvas")
    image = Image.frombuffer("RGBA", (width, height), buffer.getbuffer(), "raw", "RGBA", 0, 1)
    palette_png(image.convert("RGB")).save(path, format="PNG", compress_level=PNG_COMPRESS_LEVEL)


def palette_png(image: Any) -> Any:
    """An RGB image reduced to a palette of at most 256 colours (Pillow's fast octree)."""
    from PIL import Image

    return image.quantize(256, method=Image.Quantize.FASTOCTREE)


def save_figure(fig: Any, spec: Mapping[str, Any], path: Path) -> None:
    """Title ``fig`` with the spec's ``title``, lay it out, write it to ``path`` (110 dpi) and close it
    (or hand it to the caller that asked to keep the figures): the common end of every figure kind."""
    fig.suptitle(spec.get("title", ""), fontsize=10)
    fig.tight_layout()
    # tight_layout leaves a placeholder layout engine behind, for which savefig draws the whole figure once
    # more before drawing it to the canvas (a tenth of a figure's CPU); the layout is done: no engine
    fig.set_layout_engine(None)
    write_png(fig, path, dpi=110)
    kept = KEEP_FIGURES.get()
    if kept is None:
        pyplot().close(fig)
    else:
        kept[Path(path).stem] = fig


#: the printed range is the axis only when our data span at least this fraction of it
FILL = 0.25
#: the margin, as a fraction of our data's span, kept between data and an axis at the printed range
MARGIN = 0.03


def _finite(values: np.ndarray) -> np.ndarray:
    return values[np.isfinite(values)]


def _apply_limits(ax: Any, axis: str, limits: Any, values: np.ndarray, notes: list[str],
                  where: str) -> None:
    """The printed range as the axis when our data fill it; else our own scale with the range marked."""
    if limits is None:
        return
    lo, hi = float(limits[0]), float(limits[1])
    finite = _finite(values)
    if finite.size == 0:
        return
    d_lo, d_hi = float(finite.min()), float(finite.max())
    pad = 0.05 * (hi - lo)
    inside = d_lo >= lo - pad and d_hi <= hi + pad
    if inside and (d_hi - d_lo) >= FILL * (hi - lo):
        # data reaching a printed bound keep a margin of MARGIN of their span: a curve is never drawn on
        # the frame (fig7's circle at the printed x = 0.1 m); data inside the range leave it as printed
        margin = MARGIN * (d_hi - d_lo)
        (ax.set_xlim if axis == "x" else ax.set_ylim)(min(lo, d_lo - margin), max(hi, d_hi + margin))
        return
    line = ax.axvline if axis == "x" else ax.axhline
    span = max(d_hi - d_lo, 1e-300)
    view = (d_lo - 0.08 * span, d_hi + 0.08 * span)
    for bound in (lo, hi):
        if view[0] <= bound <= view[1]:
            line(bound, color="0.35", ls=":", lw=1.0)
    if not ax.get_yscale() == "log" or axis == "x":
        (ax.set_xlim if axis == "x" else ax.set_ylim)(*view)
    if inside:
        notes.append(f"{where}: our {axis} data span [{d_lo:.3g}, {d_hi:.3g}], a small part of the paper's "
                     f"printed axis [{lo:g}, {hi:g}]; drawn on our own scale (printed bounds dotted where "
                     "in view)")
    else:
        notes.append(f"{where}: our {axis} data span [{d_lo:.3g}, {d_hi:.3g}], outside the paper's printed "
                     f"axis [{lo:g}, {hi:g}]; drawn on our own scale (printed bounds dotted where in view)")


def _runs(panel: Mapping[str, Any], first: str) -> list[str]:
    return [str(r) for r in panel.get("runs") or [first]]


def _label(name: str, run: str, several: bool) -> str:
    text = _LABELS.get(name, name)
    return f"{run}: {text}" if several else text


def _timeseries(ax: Any, panel: Mapping[str, Any], results: Mapping[str, Result], first: str,
                notes: list[str], where: str) -> None:
    scale = float(panel.get("scale", 1.0))
    runs = _runs(panel, first)
    several = len(runs) > 1
    if panel.get("log"):
        ax.set_yscale("log")
    values = []
    for run in runs:
        res = results[run]
        t = res.data["t"].to_numpy()
        for name in panel["y"]:
            v = scale * res.data[name].to_numpy()
            if panel.get("log"):
                v = np.abs(v)
            values.append(v)
            ax.plot(t, v, label=_label(name, run, several), lw=1.2)
        for name in panel.get("ref", []) or []:
            ax.plot(t, scale * res.data[name].to_numpy(), "--", lw=0.9, label=_label(name, run, several))
    ax.set_xlabel(panel.get("xlabel", "Time [s]"))
    ax.set_ylabel(panel.get("ylabel", ""))
    if values:
        _apply_limits(ax, "y", panel.get("paper_ylim"), np.concatenate(values), notes, where)
    if panel.get("xlim"):
        ax.set_xlim(*panel["xlim"])
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")


def _xy(ax: Any, panel: Mapping[str, Any], results: Mapping[str, Result], first: str,
        notes: list[str], where: str) -> None:
    runs = _runs(panel, first)
    several = len(runs) > 1
    xs, ys = [], []
    for k, run in enumerate(runs):
        res = results[run]
        x, y = res.data[panel["x"]].to_numpy(), res.data[panel["y"]].to_numpy()
        ref = panel.get("ref")
        if ref and k == 0:
            ax.plot(res.data[ref[0]], res.data[ref[1]], "--", color="0.4", lw=0.9, label="desired")
        ax.plot(x, y, lw=1.2, label=run if several else "actual")
        ax.plot(x[:1], y[:1], "o", ms=4, color="C3", label="start" if k == 0 else None)
        xs.append(x)
        ys.append(y)
    ax.set_xlabel(panel.get("xlabel", panel["x"]))
    ax.set_ylabel(panel.get("ylabel", panel["y"]))
    _apply_limits(ax, "x", panel.get("paper_xlim"), np.concatenate(xs), notes, where)
    _apply_limits(ax, "y", panel.get("paper_ylim"), np.concatenate(ys), notes, where)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")


_PANELS: dict[str, Callable[..., None]] = {"timeseries": _timeseries, "xy": _xy}


def panel_signals(panels: Iterable[Mapping[str, Any]]) -> frozenset[str]:
    """The data columns a list of panels reads."""
    names: set[str] = {"t"}
    for panel in panels:
        kind = panel.get("kind", "timeseries")
        if kind not in _PANELS:
            raise ValueError(f"unknown panel kind {kind!r}; known: {sorted(_PANELS)}")
        if kind == "xy":
            names.update([str(panel["x"]), str(panel["y"])])
        else:
            names.update(str(s) for s in panel["y"])
        names.update(str(s) for s in panel.get("ref") or [])
    return frozenset(names)


def panel_runs(spec: Mapping[str, Any]) -> list[str]:
    """Every run a panel figure reads: its experiments and the panels' overlaid runs."""
    runs = [str(e) for e in spec["experiments"]]
    for panel in spec.get("panels") or []:
        runs.extend(str(r) for r in panel.get("runs") or [] if str(r) not in runs)
    return runs


def _panels_reads(spec: Mapping[str, Any]) -> frozenset[str]:
    return panel_signals(spec.get("panels") or [])


@figure_kind("panels", reads=_panels_reads)
def panels_figure(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Draw a panel figure; returns the notes for its caption."""
    first = str(spec["experiments"][0])
    panels = list(spec["panels"])
    ncols = 2 if len(panels) > 1 else 1
    nrows = int(np.ceil(len(panels) / ncols))
    fig, axes = pyplot().subplots(nrows, ncols, figsize=(5.2 * ncols, 3.6 * nrows), squeeze=False)
    notes: list[str] = []
    for i, (ax, panel) in enumerate(zip(axes.flat, panels)):
        _PANELS[panel.get("kind", "timeseries")](ax, panel, results, first, notes, f"panel {i + 1}")
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    for run in panel_runs(spec):
        res = results[run]
        if not res.ok:
            notes.append(f"{run} is {res.status} at t = {res.sim_s:.3g} s ({res.message})")
    save_figure(fig, spec, path)
    return notes
