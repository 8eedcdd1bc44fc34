"""raouf2013's figure kinds: ``triangle`` (fig. 5), ``nyquist_eigenvalues`` (fig. 6: Nyquist + eigenvalues of link 2),
``eigenvalues`` (one link, fig. 7), ``closed_loop_figure`` (the closed-loop check), ``floquet_figure`` (the
time-varying internal dynamics)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np

from repro.plotting import pyplot, save_figure
from repro.registry import figure_kind
from repro.results import Result


def _eigen_axes(ax: Any, res: Result, link: int, paper_alpha_c: float | None) -> list[str]:
    d, s = res.data, res.scalars
    a = d["alpha"].to_numpy()
    for j in (1, 2):
        ax.plot(a, d[f"link{link}_eig{j}_re"], lw=1.2, label=f"Re eigenvalue {j}")
    ax.plot(a, np.abs(d[f"link{link}_eig1_im"]), ":", color="0.4", lw=1.0, label="|Im| (both)")
    a_c = float(s[f"alpha{link}_c"])
    ax.axvline(a_c, color="C3", lw=0.9, label=f"critical alpha{link} = {a_c:.4f} (ours)")
    if paper_alpha_c is not None:
        ax.axvline(paper_alpha_c, color="C2", ls="--", lw=0.9, label=f"paper: {paper_alpha_c:g}")
    ax.axvline(float(s[f"alpha{link}_used"]), color="0.5", ls="-.", lw=0.9,
               label=f"alpha{link} used = {float(s[f'alpha{link}_used']):g}")
    ax.axvspan(1.0, a[-1], color="0.92", zorder=0)
    ax.set_yscale("symlog", linthresh=10.0)
    ax.set_xlabel(f"alpha{link} [-]  (grey: outside the paper's range 0 <= alpha < 1)")
    ax.set_ylabel("Eigenvalue [1/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    return [f"link {link}: critical alpha from the eigenvalues {a_c:.6f}, closed form "
            f"M_ff/(beta M_fr) = {float(s[f'alpha{link}_c_formula']):.6f}; along the desired motion the closed "
            f"form spans [{float(s[f'alpha{link}_c_min_along']):.4f}, {float(s[f'alpha{link}_c_max_along']):.4f}]"]


def _paper_format_axes(ax: Any, res: Result, link: int, paper_alpha_c: float | None,
                       paper_ylim: tuple[float, float]) -> list[str]:
    """The paper's format of figs. 6b, 7: linear axes, alpha in [0, 1], the printed eigenvalue range. The
    printed range fits the modulus |lambda| = sqrt(K/m~) of the complex pair (drawn from the mass matrix,
    dashed), not the real part -D/(2 m~), which stays within about a hundred 1/s while the pair is complex."""
    d = res.data
    a = d["alpha"].to_numpy()
    inside = a <= 1.0
    ev = [d[f"link{link}_eig{j}_re"].to_numpy() + 1j * d[f"link{link}_eig{j}_im"].to_numpy() for j in (1, 2)]
    for j, e in enumerate(ev, start=1):
        ax.plot(a[inside], np.abs(e)[inside], lw=1.4, label=f"|eigenvalue {j}|")
        ax.plot(a[inside], e.real[inside], lw=1.0, alpha=0.8, label=f"Re eigenvalue {j}")
    root = d[f"link{link}_sqrt_k_over_m"].to_numpy()
    ax.plot(a[inside], root[inside], "k--", lw=0.9, label="sqrt(K / |m~|) (mass matrix)")
    if paper_alpha_c is not None:
        ax.axvline(paper_alpha_c, color="C2", ls="--", lw=0.9, label=f"paper: {paper_alpha_c:g}")
    ax.set_xlim(0.0, 1.0)
    ax.set_ylim(*paper_ylim)
    ax.set_xlabel(f"alpha{link} [-]")
    ax.set_ylabel("Eigenvalue [1/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    complex_pair = np.abs(ev[0].imag) > 0
    gap = float(np.max(np.abs(np.abs(ev[0]) - root)[complex_pair & inside] / root[complex_pair & inside]))
    modulus = np.maximum(np.abs(ev[0]), np.abs(ev[1]))[inside]
    top = np.flatnonzero(modulus >= paper_ylim[1])
    reach = f"at alpha{link} = {a[inside][top[0]]:.3f}" if top.size else "nowhere in [0, 1]"
    re_pair = ev[0].real[complex_pair & inside]
    return [f"link {link}, paper's format (linear, alpha in [0, 1], eigenvalue axis {paper_ylim[0]:g}..{paper_ylim[1]:g}): "
            f"|lambda| = sqrt(K/m~) to {gap:.1e} (relative) wherever the pair is complex; |lambda| reaches the "
            f"top of the printed axis {reach}; where the pair is complex its real part spans "
            f"[{float(re_pair.min()):.1f}, {float(re_pair.max()):.1f}] 1/s"]


@figure_kind("eigenvalues")
def eigenvalues(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Eigenvalues of the linear internal dynamics of one link against its weight (fig. 7 / 6b): (a) the
    paper's format (``paper_ylim``), (b) ours over [0, 2] on a symmetric log scale."""
    res = results[spec["experiments"][0]]
    link = int(spec.get("link", 1))
    fig, (ax1, ax2) = pyplot().subplots(1, 2, figsize=(11.0, 4.4))
    ax1.set_title("(a) the paper's format", fontsize=9)
    notes = _paper_format_axes(ax1, res, link, spec.get("paper_alpha_c"), tuple(spec["paper_ylim"]))
    ax2.set_title("(b) real parts over [0, 2], symmetric log scale", fontsize=9)
    notes += _eigen_axes(ax2, res, link, spec.get("paper_alpha_c"))
    save_figure(fig, spec, path)
    return notes


@figure_kind("nyquist_eigenvalues")
def nyquist_and_eigenvalues(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """(a) Nyquist diagram of the link-2 linear part, (b) its eigenvalues against alpha2 in the paper's
    format (``paper_ylim``), (c) the same over [0, 2] on a symmetric log scale."""
    nyq, stab = results[spec["experiments"][0]], results[spec["experiments"][1]]
    fig, (ax1, ax3, ax2) = pyplot().subplots(1, 3, figsize=(15.0, 4.4))
    d = nyq.data
    ax1.plot(d["G_re"], d["G_im"], lw=1.2, label="G(j omega), omega >= 0")
    ax1.plot(d["G_re"], -d["G_im"], "--", lw=0.8, color="0.5", label="omega < 0")
    ax1.plot([nyq.scalars["static_gain"]], [0.0], "o", ms=4, color="C3", label="omega = 0")
    ax1.axvline(0.0, color="k", lw=0.6)
    ax1.set_xlabel("Real axis")
    ax1.set_ylabel("Imaginary axis")
    ax1.set_title(f"(a) Nyquist, alpha2 = {nyq.scalars['alpha2']:g}", fontsize=9)
    ax1.grid(True, alpha=0.3)
    ax1.legend(fontsize=7)
    ax3.set_title("(b) eigenvalues of A_f0 against alpha2, the paper's format", fontsize=9)
    notes = _paper_format_axes(ax3, stab, 2, spec.get("paper_alpha_c"), tuple(spec["paper_ylim"]))
    ax2.set_title("(c) real parts over [0, 2], symmetric log scale", fontsize=9)
    notes += _eigen_axes(ax2, stab, 2, spec.get("paper_alpha_c"))
    save_figure(fig, spec, path)
    s = nyq.scalars
    notes.append(f"Nyquist: static gain {s['static_gain']:.4g}, Re G in [{s['min_re']:.3g}, {s['max_re']:.3g}] "
                 f"(the paper's axes: Re in [-2e-3, 8e-3], Im in [-1.5e-3, 1.5e-3])")
    return notes


@figure_kind("floquet_figure")
def floquet_figure(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Largest Floquet exponent of the periodic A_f(t) against each weight, beside the frozen-time
    eigenvalues' largest real part (worst instant of the period and time mean)."""
    res = results[spec["experiments"][0]]
    d, s = res.data, res.scalars
    fig, axes = pyplot().subplots(1, 2, figsize=(11.0, 4.2))
    notes = []
    for ax, link in zip(axes, (1, 2)):
        a = d["alpha"].to_numpy()
        ax.plot(a, d[f"link{link}_floquet_max"], "o-", ms=3, lw=1.2, label="largest Floquet exponent log|mu|/T")
        ax.plot(a, d[f"link{link}_frozen_mean"], "--", lw=1.0, label="frozen-time max Re, mean over t")
        ax.plot(a, d[f"link{link}_frozen_worst"], ":", lw=1.0, label="frozen-time max Re, worst t")
        a_c = float(s[f"alpha{link}_c_floquet"])
        ax.axvline(a_c, color="C3", lw=0.9, label=f"Floquet-unstable from {a_c:.4f}")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_yscale("symlog", linthresh=0.1)
        ax.set_xlabel(f"alpha{link} [-]")
        ax.set_ylabel("exponent, real part [1/s]")
        ax.set_title(f"link {link}", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
        notes.append(
            f"link {link} at alpha{link} = {float(s[f'alpha{link}_used']):g}: largest Floquet exponent "
            f"{float(s[f'alpha{link}_floquet_used']):.6g} 1/s, frozen-time max Re {float(s[f'alpha{link}_frozen_mean_used']):.6g} "
            f"(mean over t) / {float(s[f'alpha{link}_frozen_worst_used']):.6g} (worst t); max |Delta(t)| / |A_f0| = "
            f"{float(s[f'alpha{link}_delta_rel_max']):.3g} (periodic: it does not tend to 0)")
    save_figure(fig, spec, path)
    return notes


@figure_kind("sector_figure")
def sector_figure(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """a(t), b(t) and |a| + |b| of psi (47)-(52) along the motion, with the sector gain k."""
    res = results[spec["experiments"][0]]
    d, s = res.data, res.scalars
    fig, ax = pyplot().subplots(figsize=(7.0, 4.2))
    ax.plot(d["t"], d["a"], lw=1.2, label="a(t), coefficient of sin q_r2 [N m]")
    ax.plot(d["t"], d["b"], lw=1.2, label="b(t), coefficient of cos q_r2 [N m]")
    ax.plot(d["t"], d["k_t"], "k", lw=1.0, label="|a(t)| + |b(t)|")
    ax.axhline(float(s["k_paper"]), color="C3", ls="--", lw=0.9, label=f"k = sup(|a| + |b|) = {float(s['k_paper']):.3g}")
    ax.set_xlabel("Time [s]")
    ax.set_ylabel("[N m]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    save_figure(fig, spec, path)
    return [f"sector (52): -k y^2 <= y psi <= k y^2 with k = {float(s['k_paper']):.4g} N m/rad (sqrt(a^2 + b^2): "
            f"{float(s['k_tight']):.4g}), {float(s['k_paper']) / float(s['K_f2']):.2e} of K_f2; 1 / sup |G(jw)| at alpha2 = "
            f"{float(s['alpha2']):g}: {float(s['inv_hinf_G']):.4g} N m/rad; margin 1 / (k sup|G|) = "
            f"{float(s['small_gain_margin']):.4g} (> 1: the circle criterion for the symmetric sector holds); "
            f"largest |psi| / (k |y|) {float(s['sector_ratio_max']):.4f}"]


@figure_kind("triangle")
def triangle(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Fig. 5: (a) the desired path Y_d against X_d with its vertices, (b) x_d(t), y_d(t)."""
    d = results[spec["experiments"][0]].data
    fig, (ax1, ax2) = pyplot().subplots(1, 2, figsize=(10.4, 3.8))
    ax1.plot(d["x_d"], d["y_d"], lw=1.4, label="desired path")
    ax1.plot(d["x_d"].iloc[:1], d["y_d"].iloc[:1], "o", color="C3", ms=5, label="start (t = 0)")
    ax1.set_xlim(0.29, 0.41)
    ax1.set_ylim(0.29, 0.41)
    ax1.set_aspect("equal")
    ax1.set_xlabel("X_d [m]")
    ax1.set_ylabel("Y_d [m]")
    ax1.grid(True, alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.plot(d["t"], d["x_d"], label="x_d(t)")
    ax2.plot(d["t"], d["y_d"], label="y_d(t)")
    ax2.set_ylim(0.3, 0.4)
    ax2.set_xlabel("Time [s]")
    ax2.set_ylabel("X(t), Y(t) [m]")
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=7)
    save_figure(fig, spec, path)
    return ["axes as printed (0.3-0.4 m), widened by 0.01 m in (a) so that the edges on x = 0.3 and y = 0.3 "
            "are not hidden by the frame"]


@figure_kind("closed_loop_figure")
def closed_loop_figure(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Largest real part of the closed-loop eigenvalues against each weight (hierarchical and exact)."""
    res = results[spec["experiments"][0]]
    d, s = res.data, res.scalars
    fig, axes = pyplot().subplots(1, 2, figsize=(11.0, 4.2))
    notes = []
    for ax, link in zip(axes, (1, 2)):
        for coupling, style in (("hierarchical", "-"), ("exact", "--")):
            ax.plot(d["alpha"], d[f"link{link}_{coupling}_max_re"], style, marker=".", lw=1.1,
                    label=f"{coupling} law")
        a_c = float(s[f"alpha{link}_c_closed_loop"])
        ax.axvline(a_c, color="C3", lw=0.9, label=f"hierarchical loop unstable from {a_c:.4f}")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_yscale("symlog", linthresh=1.0)
        other = s["alpha_used"][2 - link]
        ax.set_xlabel(f"alpha{link} [-] (alpha{3 - link} = {other:g})")
        ax.set_ylabel("max Re of the 8 closed-loop eigenvalues [1/s]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
        notes.append(f"link {link}: the hierarchical closed loop turns unstable at alpha{link} = {a_c:.5f}")
    save_figure(fig, spec, path)
    return notes

