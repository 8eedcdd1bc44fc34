"""raouf2013's own experiment kinds: the stability analyses and the run that must diverge.

The paper's hierarchical laws (26), (35) neglect the other link's flexible acceleration; the closed loop
then has a very fast, well-damped real mode (about -1.9e4 1/s at alpha = (0.8, 0.9)), which an explicit
Runge-Kutta method can only follow with steps below ~0.1 ms: the paper config integrates with
``integrator=lsoda`` (``repro.integrators.AdaptiveRK`` with scipy's LSODA, Radau as a check).

* ``stability`` (eigenvalues of the linear internal dynamics against alpha for both links and the
  critical weights, figs. 6b, 7), ``nyquist_diagram`` (fig. 6a), ``closed_loop`` (the whole loop
  linearised against each weight): analyses, no simulation;
* ``floquet`` (the Floquet exponents of the time-varying internal dynamics A_f(t) along the periodic
  reference against each weight, beside the frozen-time eigenvalues: ``repro.papers.raouf2013.time_varying``);
* ``sector`` (the non-linearity psi of prop. 4 along the motion, its sector bounds (51)-(52) and the
  small-gain form of the circle criterion: ``repro.papers.raouf2013.sector``);
* ``simulate_unstable`` (a closed-loop run that the paper implies must diverge: its status is what
  happened, ``diverged`` when it did, and the experiment declares ``expect: diverged``).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Any

import numpy as np
import pandas as pd
from omegaconf import DictConfig

from repro.analysis.internal_dynamics import (closed_loop_eigenvalues, critical_alpha,
                                              critical_alpha_coupled, first_unstable,
                                              internal_eigenvalues, nyquist, singular_alpha,
                                              weighted_mass)
from repro.controllers.output_redefinition import OutputRedefinition
from repro.experiments import build, declare_closed_loop, required, run_closed_loop
from repro.integrators.base import ProgressFn
from repro.models.two_flexible_link import TwoFlexibleLink
from repro.registry import Declared, experiment_kind
from repro.papers.raouf2013.sector import inverse_hinf_second_order, psi, row_terms, sector_along
from repro.papers.raouf2013.time_varying import (desired_joint_motion, floquet_along, paper_matrix,
                                                  periodic_internal_dynamics)
from repro.results import Result
from repro.simulation import ClosedLoop
from repro.trajectories.virtual_space import quasi_static_reference


def _built(cfg: DictConfig) -> None:
    """Build model, trajectory and controller (bad values fail at plan time)."""
    model = build(required(cfg, "model"))
    build(required(cfg, "controller"), model=model, trajectory=build(required(cfg, "trajectory")))


def _static(columns: list[str], scalars: list[str]) -> Any:
    def declare(cfg: DictConfig) -> Declared:
        _built(cfg)
        return Declared(frozenset(columns), frozenset(scalars))
    return declare


_LINKS = (1, 2)
_STABILITY_COLUMNS = (["alpha"] + [f"link{k}_eig{j}_{p}" for k in _LINKS for j in (1, 2) for p in ("re", "im")]
                      + [f"link{k}_sqrt_k_over_m" for k in _LINKS])
_STABILITY_SCALARS = ["q_eval"] + [f"alpha{k}_{s}" for k in _LINKS for s in (
    "c", "c_formula", "c_gap", "c_min_along", "c_max_along", "used", "c_coupled", "c_slope",
    "c_slope_min_along", "c_slope_max_along")]
_NYQUIST_SCALARS = ["alpha2", "static_gain", "min_re", "max_re", "min_im", "expected_static_gain"]
_CLOSED_COLUMNS = ["alpha"] + [f"link{k}_{c}_max_re" for k in _LINKS for c in ("hierarchical", "exact")]
_CLOSED_SCALARS = ["alpha_used"] + [f"alpha{k}_c_closed_loop" for k in _LINKS]
_FLOQUET_GRID = np.linspace(0.0, 1.8, 37)
_FLOQUET_COLUMNS = ["alpha"] + [f"link{k}_{c}" for k in _LINKS for c in (
    "floquet_max", "frozen_worst", "frozen_mean")]
_FLOQUET_SCALARS = [f"alpha{k}_{c}" for k in _LINKS for c in (
    "c_floquet", "used", "floquet_used", "floquet_sum_used", "mean_trace_used", "frozen_worst_used",
    "frozen_mean_used", "delta_rel_max")] + ["floquet_max_used"]
_SECTOR_COLUMNS = ["t", "a", "b", "k_t", "theta_d"]
_SECTOR_SCALARS = ["alpha2", "k_paper", "k_tight", "inv_hinf_G", "small_gain_margin", "small_gain_margin_tight",
                   "sector_ratio_max", "harmonic_residual", "K_f2"]
_UNSTABLE_SCALARS = ("diverged", "t_diverged", "max_abs_q_f2", "growth_q_f2")


def _configuration_path(cfg: DictConfig, model: TwoFlexibleLink, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Times and joint coordinates q_d(t) = [q_rd, q_fd] of the quasi-static reference over one period
    (grid step ``dt`` [s])."""
    trajectory = build(cfg.trajectory)
    ref = quasi_static_reference(model, trajectory, dt, int(cfg.controller.elbow))
    t = ref.t_grid
    q = np.array([np.concatenate([p.q_r, p.q_f]) for p in (ref(tk) for tk in t)])
    return t, q


@experiment_kind("stability", declare=_static(_STABILITY_COLUMNS, _STABILITY_SCALARS))
def stability(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """Eigenvalues of the linear internal dynamics against alpha, both links (figs. 6b, 7).

    Evaluated at the start of the desired motion (the first vertex of the triangle, q_f = 0); the
    critical weights are found from the eigenvalues (bisection) and compared with the closed forms
    M44/(beta2 M42), M33/(beta1 M31); their range along the desired motion is also stored, and the
    critical weight of the coupled 4 x 4 linear part (the other link's weight as configured).
    """
    start = time.perf_counter()
    model = build(cfg.model)
    _, q_path = _configuration_path(cfg, model, 0.02)
    q0 = q_path[0]
    alphas = np.linspace(0.0, 2.0, 2001)
    data: dict[str, Any] = {"alpha": alphas}
    scalars: dict[str, Any] = {"q_eval": q0.tolist()}
    for link in (1, 2):
        ev = internal_eigenvalues(model, q0, link, alphas)
        for j in range(2):
            data[f"link{link}_eig{j + 1}_re"] = ev[:, j].real
            data[f"link{link}_eig{j + 1}_im"] = ev[:, j].imag
        # sqrt(K / |m~|) from the mass matrix alone (the modulus of a complex pair: |lambda|^2 = K / m~)
        k_f = model.stiffness_matrix()[link + 1, link + 1]
        data[f"link{link}_sqrt_k_over_m"] = np.sqrt(k_f / np.abs([weighted_mass(model, q0, link, a) for a in alphas]))
        a_c = critical_alpha(model, q0, link)
        formula = singular_alpha(model, q0, link)
        along = np.array([singular_alpha(model, qk, link) for qk in q_path])
        scalars[f"alpha{link}_c"] = a_c
        scalars[f"alpha{link}_c_formula"] = formula
        scalars[f"alpha{link}_c_gap"] = abs(a_c - formula)
        scalars[f"alpha{link}_c_min_along"] = float(along.min())
        scalars[f"alpha{link}_c_max_along"] = float(along.max())
        scalars[f"alpha{link}_used"] = float(cfg.controller[f"alpha{link}"])
        other = float(cfg.controller[f"alpha{3 - link}"])
        scalars[f"alpha{link}_c_coupled"] = critical_alpha_coupled(model, q0, link, other)
        # the same test if the output weighted the tip *slope* phi'(L) q_f instead of beta q_f (a reading
        # of "the link's extremity angle" in (8)); reported, not used
        slope = model.modes[link - 1].dphi_L / model.beta[link - 1]
        slope_along = along / slope
        scalars[f"alpha{link}_c_slope"] = float(formula / slope)
        scalars[f"alpha{link}_c_slope_min_along"] = float(slope_along.min())
        scalars[f"alpha{link}_c_slope_max_along"] = float(slope_along.max())
    if progress is not None:
        progress(1.0)
    return Result(name, pd.DataFrame(data), scalars, "ok", "", time.perf_counter() - start, 0.0)


@experiment_kind("nyquist_diagram", declare=_static(["omega", "G_re", "G_im"], _NYQUIST_SCALARS))
def nyquist_diagram(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """G(j omega) of fig. 6a for link 2 at the configured alpha2 (start of the desired motion)."""
    start = time.perf_counter()
    model = build(cfg.model)
    _, q_path = _configuration_path(cfg, model, float(build(cfg.trajectory).period) / 8)
    alpha2 = float(cfg.controller.alpha2)
    omega = np.concatenate([[0.0], np.logspace(-1, 5, 3000)])
    G = nyquist(model, q_path[0], alpha2, omega)
    data = pd.DataFrame({"omega": omega, "G_re": G.real, "G_im": G.imag})
    k_f = model.stiffness_matrix()[3, 3]
    scalars = {"alpha2": alpha2, "static_gain": float(G[0].real), "min_re": float(G.real.min()),
               "max_re": float(G.real.max()), "min_im": float(G.imag.min()),
               "expected_static_gain": float(alpha2 * model.beta[1] / k_f)}
    return Result(name, data, scalars, "ok", "", time.perf_counter() - start, 0.0)


def _closed_loop_max_re(base: OutputRedefinition, t0: float, alphas: tuple[float, float], coupling: str) -> float:
    """Largest real part of the closed-loop eigenvalues at rest at the start of the desired motion, for
    the controller ``base`` with other weights and coupling."""
    controller = dataclasses.replace(base, alpha1=float(alphas[0]), alpha2=float(alphas[1]), coupling=coupling)
    loop = ClosedLoop(controller.model, controller)
    q0, qd0 = controller.desired_state(t0)
    try:
        ev = closed_loop_eigenvalues(loop, t0, np.concatenate([q0, qd0]))
    except ZeroDivisionError:
        return float("inf")
    return float(np.max(ev.real)) if np.all(np.isfinite(ev)) else float("inf")


@experiment_kind("closed_loop", declare=_static(_CLOSED_COLUMNS, _CLOSED_SCALARS))
def closed_loop(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """The whole closed loop linearised at rest at the start of the triangle, against each weight.

    For link i, alpha_i sweeps [0, 1.8] with the other weight as configured; stored: the largest real
    part of the 8 closed-loop eigenvalues for the paper's hierarchical laws and for the exact MIMO law,
    and the weight where the hierarchical closed loop turns unstable (bisection to 1e-5).
    """
    start = time.perf_counter()
    model = build(cfg.model)
    base = build(cfg.controller, model=model, trajectory=build(cfg.trajectory))
    t0 = float(cfg.sim.t0)
    used = (float(base.alpha1), float(base.alpha2))
    grid = np.linspace(0.0, 1.8, 37)
    data: dict[str, Any] = {"alpha": grid}
    scalars: dict[str, Any] = {"alpha_used": list(used)}
    for link in (1, 2):
        def with_alpha(a: float) -> tuple[float, float]:
            return (a, used[1]) if link == 1 else (used[0], a)
        for coupling in ("hierarchical", "exact"):
            data[f"link{link}_{coupling}_max_re"] = [_closed_loop_max_re(base, t0, with_alpha(a), coupling)
                                                     for a in grid]
        scalars[f"alpha{link}_c_closed_loop"] = first_unstable(
            lambda a: _closed_loop_max_re(base, t0, with_alpha(a), "hierarchical") > 0, grid, 1e-5,
            flags=[m > 0 for m in data[f"link{link}_hierarchical_max_re"]])
        if progress is not None:
            progress(float(link))
    return Result(name, pd.DataFrame(data), scalars, "ok", "", time.perf_counter() - start, 0.0)


def _floquet_point(model: TwoFlexibleLink, motion: Any, link: int, alpha: float) -> tuple[float, float, float]:
    """(largest Floquet exponent, worst and mean frozen-time max Re eigenvalue) of A_f(t) at one weight
    [1/s]; +inf for all three where m~(t) changes sign along the motion (A_f(t) passes through the singular
    weight of prop. 1, and the linear internal dynamics are not defined there)."""
    dyn = periodic_internal_dynamics(model, motion, link, alpha)
    f, r = (2, 0) if link == 1 else (3, 1)
    masses = model.mass_matrices(motion.q)
    m_t = masses[:, f, f] - alpha * model.beta[link - 1] * masses[:, f, r]
    if m_t.min() <= 0.0 <= m_t.max():
        return float("inf"), float("inf"), float("inf")
    frozen = dyn.frozen_max_re()
    try:
        largest = floquet_along(dyn).largest
    except (ValueError, np.linalg.LinAlgError):
        # a step's transition matrix leaves the floating-point range only by growing: just above the
        # singular weight, where an exponent is of order 1e4 1/s and more
        largest = float("inf")
    return largest, float(frozen.max()), float(np.mean(frozen[:-1]))


@experiment_kind("floquet", declare=_static(_FLOQUET_COLUMNS, _FLOQUET_SCALARS))
def floquet_analysis(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """Floquet exponents of the time-varying internal dynamics A_f(t) (49), (58) along the periodic
    reference, against each weight (the other at its configured value does not enter: each link's
    internal dynamics hold the other link on its desired motion), beside the frozen-time eigenvalues
    (worst instant and time mean), the critical weight from the Floquet exponents (bisection to 1e-4), and
    at the configured weights: the exponents' sum against the mean trace (Liouville's formula, a numerics
    check) and the largest relative size of Delta(t) = A_f(t) - A_f0 (53), (59) over the period."""
    start = time.perf_counter()
    model = build(cfg.model)
    ref = quasi_static_reference(model, build(cfg.trajectory), float(cfg.controller.dt_reference),
                                 int(cfg.controller.elbow))
    motion = desired_joint_motion(ref, 800)
    grid = _FLOQUET_GRID
    data: dict[str, Any] = {"alpha": grid}
    scalars: dict[str, Any] = {}
    largest_used = []
    for link in _LINKS:
        points = [_floquet_point(model, motion, link, float(a)) for a in grid]
        for j, col in enumerate(("floquet_max", "frozen_worst", "frozen_mean")):
            data[f"link{link}_{col}"] = [p[j] for p in points]
        scalars[f"alpha{link}_c_floquet"] = first_unstable(
            lambda a: _floquet_point(model, motion, link, a)[0] > 0.0, grid, 1e-4, flags=[p[0] > 0.0 for p in points])
        used = float(cfg.controller[f"alpha{link}"])
        dyn = periodic_internal_dynamics(model, motion, link, used)
        exps = floquet_along(dyn)
        frozen = dyn.frozen_max_re()
        A0 = paper_matrix(model, motion.q[0], link, used)
        scalars.update({
            f"alpha{link}_used": used, f"alpha{link}_floquet_used": exps.largest,
            f"alpha{link}_floquet_sum_used": float(np.sum(exps.exponents)),
            f"alpha{link}_mean_trace_used": dyn.mean_trace(),
            f"alpha{link}_frozen_worst_used": float(frozen.max()),
            f"alpha{link}_frozen_mean_used": float(np.mean(frozen[:-1])),
            f"alpha{link}_delta_rel_max": float(max(np.linalg.norm(Ak - A0) for Ak in dyn.A) / np.linalg.norm(A0))})
        largest_used.append(exps.largest)
        if progress is not None:
            progress(link / 2.0)
    scalars["floquet_max_used"] = float(max(largest_used))
    return Result(name, pd.DataFrame(data), scalars, "ok", "", time.perf_counter() - start, 0.0)


@experiment_kind("sector", declare=_static(_SECTOR_COLUMNS, _SECTOR_SCALARS))
def sector_analysis(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """psi(t, y) of prop. 4 along the desired motion: the harmonic coefficients a(t), b(t) of (47)-(48),
    the sector gain k of (52), 1 / sup |G(jw)| of the link-2 linear part at the configured alpha2 (start of
    the motion, fig. 6a; 0 when G is unstable or undamped), the margin 1 / (k sup |G|) (> 1: the circle
    criterion for the symmetric sector holds; finite where sup |G| is not, so that it survives storage), the largest
    |psi| / (k |y|) over the motion and |y| <= 0.5 rad (<= 1 by (51)), and the largest residual of the
    first-harmonic form of g at other angles (the structure (48) assumes)."""
    start = time.perf_counter()
    model = build(cfg.model)
    ref = quasi_static_reference(model, build(cfg.trajectory), float(cfg.controller.dt_reference),
                                 int(cfg.controller.elbow))
    motion = desired_joint_motion(ref, 800)
    sec = sector_along(model, motion.t, motion.q, motion.qd, motion.qdd)
    k_t = np.abs(sec.a) + np.abs(sec.b)
    y = np.linspace(-0.5, 0.5, 201)
    y = y[y != 0.0]
    ratio = max(float(np.max(np.abs(psi(a, b, th, y)) / (sec.k_paper * np.abs(y))))
                for a, b, th in zip(sec.a, sec.b, sec.theta_d))
    residual = 0.0
    for k in range(0, len(motion.t), 40):
        q, qd, qdd = motion.q[k], motion.qd[k], motion.qdd[k]
        e = 0.5 * (row_terms(model, q, qd, qdd, float(q[3])) + row_terms(model, q, qd, qdd, float(q[3]) + np.pi))
        for th in (0.3, 1.7, -2.5):
            residual = max(residual, abs(row_terms(model, q, qd, qdd, th)
                                         - (sec.a[k] * np.sin(th) + sec.b[k] * np.cos(th) + e)))
    alpha2 = float(cfg.controller.alpha2)
    m_t = weighted_mass(model, motion.q[0], 2, alpha2)
    k_f, d_f = model.stiffness_matrix()[3, 3], model.damping_matrix()[3, 3]
    inv_hinf = inverse_hinf_second_order(alpha2 * float(model.beta[1]), m_t, d_f, k_f) if m_t > 0 else 0.0
    scalars = {"alpha2": alpha2, "k_paper": sec.k_paper, "k_tight": sec.k_tight, "inv_hinf_G": inv_hinf,
               "small_gain_margin": inv_hinf / sec.k_paper, "small_gain_margin_tight": inv_hinf / sec.k_tight,
               "sector_ratio_max": ratio, "harmonic_residual": residual, "K_f2": float(k_f)}
    data = pd.DataFrame({"t": sec.t, "a": sec.a, "b": sec.b, "k_t": k_t, "theta_d": sec.theta_d})
    if progress is not None:
        progress(1.0)
    return Result(name, data, scalars, "ok", "", time.perf_counter() - start, 0.0)


def _declare_unstable(cfg: DictConfig) -> Declared:
    declared = declare_closed_loop(cfg)
    return Declared(declared.columns, declared.scalars | frozenset(_UNSTABLE_SCALARS))


@experiment_kind("simulate_unstable", declare=_declare_unstable)
def simulate_unstable(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """A closed-loop run expected to diverge (alpha above the critical weight).

    The status is what happened (``diverged`` at t when the state left its bound); the scalars
    ``diverged`` (1 or 0), ``t_diverged`` [s] and the growth of |q_f2| say so for the claims (the data
    end where it diverged).
    """
    res = run_closed_loop(cfg, name, progress)
    if res.status == "failed":
        return res
    d = res.data
    qf2 = np.abs(d["q4"].to_numpy()) if "q4" in d else np.zeros(1)
    early = float(np.max(qf2[: max(len(qf2) // 10, 2)]))
    scalars = {**res.scalars, "diverged": 1.0 if res.status == "diverged" else 0.0,
               "t_diverged": float(res.sim_s) if res.status == "diverged" else float("nan"),
               "max_abs_q_f2": float(np.max(qf2)), "growth_q_f2": float(np.max(qf2) / max(early, 1e-300))}
    return dataclasses.replace(res, scalars=scalars)
