"""veldpaus1996's own figure kind: the Floquet multipliers of the reference equation."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np

from repro.plotting import pyplot, save_figure
from repro.registry import figure_kind
from repro.results import Result


@figure_kind("floquet", reads=lambda spec: frozenset({"t", "mu1_re", "mu1_im", "mu2_re", "mu2_im"}))
def floquet_figure(spec: Mapping[str, Any], results: Mapping[str, Result], path: Path) -> list[str]:
    """Eigenvalues of Phi(t, 0) over one period in the complex plane, and their moduli against t."""
    res = results[spec["experiments"][0]]
    d = res.data
    fig, (ax1, ax2) = pyplot().subplots(1, 2, figsize=(10.4, 4.2))
    phi = np.linspace(0, 2 * np.pi, 400)
    ax1.plot(np.cos(phi), np.sin(phi), color="0.6", lw=0.8, label="unit circle")
    for i in (1, 2):
        ax1.plot(d[f"mu{i}_re"], d[f"mu{i}_im"], lw=1.2, label=f"eigenvalue {i} of Phi(t, 0)")
    mu_re, mu_im = res.scalars["multipliers_re"], res.scalars["multipliers_im"]
    ax1.plot(mu_re, mu_im, "k*", ms=10, label="multipliers (t = T)")
    ax1.plot([1.0], [0.0], "r+", ms=12, label="1 (the paper's value)")
    ax1.set_aspect("equal")
    ax1.set_xlabel("Re")
    ax1.set_ylabel("Im")
    ax1.grid(True, alpha=0.3)
    ax1.legend(fontsize=7, loc="lower left")
    moduli = [np.hypot(d[f"mu{i}_re"], d[f"mu{i}_im"]) for i in (1, 2)]
    for i, mod in zip((1, 2), moduli):
        ax2.plot(d["t"], mod, label=f"|eigenvalue {i}|")
    if min(float(np.min(mod)) for mod in moduli) < 1e-2:  # a dissipative map: decades, not a line at 0
        ax2.set_yscale("log")
    ax2.set_xlabel("Time [s]")
    ax2.set_ylabel("Modulus [-]")
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=7)
    save_figure(fig, spec, path)
    mods = ", ".join(f"{abs(complex(a, b)):.6f}" for a, b in zip(mu_re, mu_im))
    vals = ", ".join(f"{a:.4f}{b:+.4f}i" for a, b in zip(mu_re, mu_im))
    return [f"multipliers {vals}; moduli {mods}"]


