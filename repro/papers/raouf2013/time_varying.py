"""The time-varying internal dynamics of raouf2013 along the periodic reference, and their Floquet multipliers.

Props. 4-5 linearise the flexible error dynamics of each link along the desired motion, eqs. (49) and
(58)-(59): ``x_f' = A_f(t) x_f`` with ``A_f(t) = A_f0 + Delta(t)`` (53), (59), and argue that ``Delta(t) -> 0``
because the desired rates ``q_rd'``, ``q_rd''``, ``q_fd`` tend to zero, so that the stability of the constant
``A_f0`` decides. On the periodic triangle they do not tend to zero: ``A_f(t)`` is periodic, and its stability
is decided by the Floquet multipliers of its monodromy matrix (``repro.analysis.floquet``).

``A_f(t)`` is computed here from the model, not from the scanned coefficients of (47)-(48): the internal
dynamics of link i (eq. 25 for link 2, eq. 34 for link 1) with its output held on the desired motion
``y_di = q_rdi + alpha_i beta_i q_fdi`` and the other link on its desired motion are, in the row of ``q_fi``,

    (M_fifi - a_i M_firi) q_fi'' = -(M_firi y_di'' + M_fi,ro q_ro'' + M_fi,fo q_fo'' + [C(q, q') q']_fi
                                     + D_fi q_fi' + K_fi q_fi),     a_i = alpha_i beta_i,

at ``q_ri = y_di - a_i q_fi``, ``q_ri' = y_di' - a_i q_fi'`` (o: the other link, at its desired values). Its
Jacobian with respect to ``x = (q_fi, q_fi')`` at the desired ``(q_fdi, q_fdi')`` (central differences) is
``A_f(t)``; at rest (``q' = q'' = 0``) it reduces to the paper's ``A_f0 = [[0, 1], [-K/m~, -D/m~]]`` (tested).
All desired rates are those of the quasi-static reference (spline derivatives of ``q_fd``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from repro.analysis.floquet import floquet
from repro.analysis.magnus import magnus_monodromy
from repro.models.two_flexible_link import TwoFlexibleLink
from repro.trajectories.virtual_space import QuasiStaticReference

if TYPE_CHECKING:
    from scipy.interpolate import CubicSpline

#: (flexible, rigid) coordinate of each link in q = [q_r1, q_r2, q_f1, q_f2] (0-based)
_ROWS = {1: (2, 0), 2: (3, 1)}


@dataclass(frozen=True)
class DesiredJointMotion:
    """The desired joint motion over one period on a uniform grid (rows: time)."""

    t: np.ndarray  # [s] grid over [0, T], both ends included
    q: np.ndarray  # [rad, -] desired q_d(t) = [q_rd, q_fd] (eq. 18)
    qd: np.ndarray  # [rad/s, 1/s] its rate
    qdd: np.ndarray  # [rad/s^2, 1/s^2] its acceleration
    period: float  # [s]


def desired_joint_motion(reference: QuasiStaticReference, n: int) -> DesiredJointMotion:
    """q_d, q_d', q_d'' at ``n + 1`` equally spaced instants of one period (consistent rates: q_rd = Q_d -
    beta q_fd differentiated with the spline rates of q_fd)."""
    T = reference.period
    t = np.linspace(0.0, T, n + 1)
    beta = reference.model.beta
    rows = []
    for tk in t:
        p = reference(tk)
        rows.append((np.concatenate([p.q_r, p.q_f]), np.concatenate([p.Qd - beta * p.q_fd, p.q_fd]),
                     np.concatenate([p.Qdd - beta * p.q_fdd, p.q_fdd])))
    q, qd, qdd = (np.array([r[j] for r in rows]) for j in range(3))
    return DesiredJointMotion(t=t, q=q, qd=qd, qdd=qdd, period=T)


def internal_acceleration(model: TwoFlexibleLink, link: int, alpha: float, q_d: np.ndarray, qd_d: np.ndarray,
                          qdd_d: np.ndarray, x: np.ndarray) -> np.ndarray:
    """q_fi'' of the internal dynamics (25)/(34) of ``link`` at flexible states ``x = (q_fi, q_fi')`` (m, 2),
    with the output y_i and the other link on their desired motion ``q_d, qd_d, qdd_d`` (m, 4) (module
    docstring); all m states at once, (m,)."""
    f, r = _ROWS[link]
    a = alpha * float(model.beta[link - 1])
    q_d, qd_d, qdd_d, x = (np.asarray(v, dtype=float) for v in (q_d, qd_d, qdd_d, x))
    y, yd, ydd = (q_d[:, r] + a * q_d[:, f], qd_d[:, r] + a * qd_d[:, f], qdd_d[:, r] + a * qdd_d[:, f])
    q, qd = q_d.copy(), qd_d.copy()
    q[:, f], qd[:, f] = x[:, 0], x[:, 1]
    q[:, r], qd[:, r] = y - a * x[:, 0], yd - a * x[:, 1]
    M = model.mass_matrices(q)
    acc = qdd_d.copy()
    acc[:, r], acc[:, f] = ydd, 0.0  # the row below adds M_fr y'' and solves for q_f''; q_r'' = y'' - a q_f''
    k_f, d_f = model.stiffness_matrix()[f, f], model.damping_matrix()[f, f]
    rhs = (np.einsum("mj,mj->m", M[:, f], acc) + model.coriolis_forces(q, qd)[:, f]
           + k_f * q[:, f] + d_f * qd[:, f])
    return -rhs / (M[:, f, f] - a * M[:, f, r])


def internal_matrices_along(model: TwoFlexibleLink, link: int, alpha: float, q_d: np.ndarray, qd_d: np.ndarray,
                            qdd_d: np.ndarray, h: float = 1e-7) -> np.ndarray:
    """A_f(t) of (49)/(58) at m desired states (m, 4) -> (m, 2, 2): the Jacobian of (q_fi', q_fi'') at the
    desired flexible state (central differences, step ``h`` in modal units), all states and steps at once."""
    f, _ = _ROWS[link]
    q_d, qd_d, qdd_d = (np.atleast_2d(np.asarray(v, dtype=float)) for v in (q_d, qd_d, qdd_d))
    m = q_d.shape[0]
    x0 = np.stack([q_d[:, f], qd_d[:, f]], axis=1)
    steps = np.array([[h, 0.0], [-h, 0.0], [0.0, h], [0.0, -h]])  # +-h e_1, +-h e_2
    x = (x0[None, :, :] + steps[:, None, :]).reshape(-1, 2)
    acc = internal_acceleration(model, link, alpha, np.tile(q_d, (4, 1)), np.tile(qd_d, (4, 1)),
                                np.tile(qdd_d, (4, 1)), x).reshape(4, m)
    A = np.zeros((m, 2, 2))
    A[:, 0, 1] = 1.0
    A[:, 1, 0] = (acc[0] - acc[1]) / (2 * h)
    A[:, 1, 1] = (acc[2] - acc[3]) / (2 * h)
    return A


def internal_matrix_along(model: TwoFlexibleLink, link: int, alpha: float, q_d: np.ndarray, qd_d: np.ndarray,
                          qdd_d: np.ndarray, h: float = 1e-7) -> np.ndarray:
    """A_f(t) of (49)/(58) at one desired state (``internal_matrices_along`` of one row)."""
    return internal_matrices_along(model, link, alpha, q_d, qd_d, qdd_d, h)[0]


@dataclass(frozen=True)
class PeriodicInternalDynamics:
    """A_f(t) of one link on the grid of a ``DesiredJointMotion``, interpolated by a periodic spline."""

    t: np.ndarray  # [s] grid over [0, T], both ends included (A[0] == A[-1])
    A: np.ndarray  # (len(t), 2, 2) [1/s^2, 1/s]
    period: float  # [s]
    _spline: CubicSpline = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        from scipy.interpolate import CubicSpline  # on first use: it loads scipy.optimize (~0.2 s)

        object.__setattr__(self, "_spline", CubicSpline(self.t, self.A, axis=0, bc_type="periodic"))

    def __call__(self, t: float) -> np.ndarray:
        """A_f(t) (periodic extension)."""
        return np.asarray(self._spline(float(t) % self.period))

    def at(self, t: np.ndarray) -> np.ndarray:
        """A_f at an array of times (m,) -> (m, 2, 2) (periodic extension)."""
        return np.asarray(self._spline(np.asarray(t, dtype=float) % self.period))

    def frozen_max_re(self) -> np.ndarray:
        """Largest real part of the frozen-time eigenvalues of A_f(t) at each grid instant [1/s]."""
        return np.max(np.linalg.eigvals(self.A).real, axis=1)

    def mean_trace(self) -> float:
        """(1/T) int_0^T tr A_f(t) dt [1/s] (trapezoid on the periodic grid): by Liouville's formula the
        sum of the Floquet exponents, log(mu_1 mu_2) / T."""
        tr = np.trace(self.A, axis1=1, axis2=2)
        return float(np.mean(tr[:-1]))


def periodic_internal_dynamics(model: TwoFlexibleLink, motion: DesiredJointMotion, link: int,
                               alpha: float) -> PeriodicInternalDynamics:
    """A_f(t) of ``link`` at weight ``alpha`` on the grid of ``motion``."""
    A = internal_matrices_along(model, link, alpha, motion.q, motion.qd, motion.qdd)
    A[-1] = A[0]  # the grid's ends are the same instant of the periodic motion
    return PeriodicInternalDynamics(t=motion.t, A=A, period=motion.period)


@dataclass(frozen=True)
class FloquetExponents:
    """Floquet exponents log|mu| / T of a periodic 2 x 2 system (moduli of the multipliers in log form: at
    the paper's weights they are of order exp(-40) and above the singular weight of order exp(+900))."""

    exponents: np.ndarray  # [1/s] log|mu_j| / T, descending (-inf where a multiplier is lost to rounding)
    period: float  # [s]

    @property
    def largest(self) -> float:
        """The largest exponent [1/s]: < 0 asymptotically stable, > 0 unstable."""
        return float(self.exponents[0])


def floquet_along(dynamics: PeriodicInternalDynamics, substeps: int = 4) -> FloquetExponents:
    """Floquet exponents of x' = A_f(t) x over one period.

    The monodromy matrix is the fourth-order Magnus product (``repro.analysis.magnus``) with ``substeps``
    steps per interval of the spline's grid (the knots, where A_f(t) is not smooth), A_f(t) evaluated once
    at all the Gauss points. The product is renormalised with the logarithm of the scale kept, so that
    neither the decay of the damped mode (exp(-40) over a period at alpha2 = 0.9) nor the growth above the
    singular weight over- or underflows; an exponential integrator is exact for a constant A_f whatever its
    stiffness (near the singular weight an eigenvalue -D/m~ -> -inf). Agrees with the adaptive DOP853
    product of the transition matrices of 40 segments (rtol 1e-9) to about 1e-9 (tested)."""
    T = dynamics.period
    scaled = magnus_monodromy(dynamics.at, dynamics.t, substeps)
    with np.errstate(divide="ignore"):
        exps = (np.log(np.abs(np.linalg.eigvals(scaled.matrix))) + scaled.log_scale) / T
    return FloquetExponents(exponents=np.sort(exps)[::-1], period=T)


def floquet_along_segments(dynamics: PeriodicInternalDynamics, segments: int = 40) -> FloquetExponents:
    """The same exponents by the former, independent route: the renormalised product of the adaptive
    DOP853 transition matrices (rtol 1e-9, ``repro.analysis.floquet``) of ``segments`` equal parts of
    the period, A_f(t) from the spline at every right-hand side. Some 100 times slower than
    :func:`floquet_along`; the second route its tests and ``benchmarks/raouf2013.py`` compare it with."""
    T = dynamics.period
    h = T / segments
    P, log_scale = np.eye(2), 0.0
    for k in range(segments):
        P = floquet(dynamics, h, k * h, rtol=1e-9, atol=1e-14, method="DOP853").monodromy @ P
        norm = float(np.linalg.norm(P))
        P, log_scale = P / norm, log_scale + np.log(norm)
    exps = (np.log(np.abs(np.linalg.eigvals(P))) + log_scale) / T
    return FloquetExponents(exponents=np.sort(exps)[::-1], period=T)


def paper_matrix(model: TwoFlexibleLink, q: np.ndarray, link: int, alpha: float) -> np.ndarray:
    """The paper's constant A_f0 = [[0, 1], [-K/m~, -D/m~]] (53), (60) at q."""
    f, r = _ROWS[link]
    M = model.mass_matrix(np.asarray(q, dtype=float))
    m_t = M[f, f] - alpha * float(model.beta[link - 1]) * M[f, r]
    return np.array([[0.0, 1.0], [-model.stiffness_matrix()[f, f] / m_t, -model.damping_matrix()[f, f] / m_t]])


__all__ = ["DesiredJointMotion", "FloquetExponents", "PeriodicInternalDynamics", "desired_joint_motion",
           "floquet_along", "internal_acceleration", "internal_matrices_along", "internal_matrix_along", "paper_matrix",
           "periodic_internal_dynamics"]
