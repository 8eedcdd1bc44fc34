"""FAT-based adaptive controller of a flexible-joint robot with unknown link dynamics (fat2010, sec. 2.B).

D(q), C(q, q') and g(q) are unknown (J, B, K of the actuators are known, as the model matching of
(16) needs J_t and B_t); q'' is not measured, so h = J q'' + B q' is unknown too. Each element of D, C, g
and h is written, as a function of time, in the Fourier basis of ``repro.analysis.fourier`` (eq. 20)::

    D_ij = w_Dij^T z(t) + eps,   C_ij = w_Cij^T z(t) + eps,   g_i = w_gi^T z(t) + eps,   h_i = w_hi^T z(t) + eps

Desired transmission torque (14) and control (16)::

    tau_d = g^ + D^ v' + C^ v - K_d s,         u = Theta x_p + Psi tau_dd + h^

with the chapter's reference model (7) ``J_r tau_r'' + B_r tau_r' + K_r tau_r = K_r tau_dd``,
``tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d'')`` (``reference_model="full"``, the default). The
derivatives of tau_d need q'' and q''': they are computed from eq. (3) with the estimates D^, C^, g^ and the
measured tau, tau' (no acceleration is measured; papers/fat2010/NOTES.md sec. 2a). ``"reduced"`` drops
them (``tau_dd = tau_d``: tau_r is a filter of tau_d, the earlier realisation). Error dynamics (17)-(18):
``e_m' = A_m e_m + B_p (h^ - h)`` in both.

Update law (25), derived from the Lyapunov-like function (23) (papers/fat2010/NOTES.md, sec. 3)::

    V = 1/2 s^T D s + 1/2 e_m^T P e_m + 1/2 sum tr(W~^T Q W~),     A_m^T P + P A_m = -Q_m

    w_Dij' = -gamma_D (z s_i v'_j + sigma w_Dij)      w_Cij' = -gamma_C (z s_i v_j + sigma w_Cij)
    w_gi'  = -gamma_g (z s_i + sigma w_gi)            w_hi'  = -gamma_h (z b_i + sigma w_hi)

with ``b = B_p^T P e_m`` (the output ``C_m e_m`` of (19) with ``C_m = B_p^T P``, which makes
``C_m (sI - A_m)^-1 B_p`` SPR) and ``gamma = Q^-1``. Along the closed loop, with eps = 0::

    V' = -s^T K_d s - 1/2 e_m^T Q_m e_m + s^T (tau - tau_d) - sigma sum w~^T w^        (26)

(``lyapunov_rate_terms`` evaluates the right-hand side; the tests check it against dV/dt).

Controller state z = [tau_r (2), tau_r' (2), W_D (2x2xb), W_C (2x2xb), W_g (2xb), W_h (2xb)],
b = n_terms, so n_z = 4 + 12 n_terms. With ``derivative_source="estimated"`` or ``"plant"`` the full
reference model needs no further state: tau_d' and tau_d'' are functions of (t, q, q', tau, tau', W) (the
weights' rates are the update law); ``"differentiator"`` appends its scaled state eta (3x2),
n_z = 10 + 12 n_terms.

``evaluate`` (the simulation's call) computes u and z' in scalars for the two links (``_evaluate_scalar``:
one product for all twelve estimates, one for the rank-one weight rates, one 8 x 12 product for (16), b and
the reference model; the estimated rates from ``W z``, ``W z'``, ``W z''``); ``_solve`` is the general route
of the same equations (used for the oracle source ``"plant"``, the logged signals and V), and the tests hold
the two equal to rounding.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.linalg import solve_continuous_lyapunov

from repro.analysis.fourier import FourierBasis, _check_n_terms, _check_period, fourier_basis_derivative
from repro.controllers.base import ContinuousLaw, ControlOutput
from repro.controllers.known_robot import (diag_gain, joint_desired_state, joint_reference,
                                           joint_reference_rates, joint_reference_rates_scalars,
                                           joint_reference_scalars, matching_matrices, positive)

_NAMES = ("D", "C", "g", "h")


@dataclass(frozen=True)
class _ScalarGains:
    """The constants of ``FATAdaptive._evaluate_scalar`` (2 links), computed once.

    ``L`` maps ``[x_p (4), x_m (4), tau_dd (2), h^ (2)]`` to ``[u (16), b = C_m e_m (19), x_m' (9)]``:
    rows ``[Theta, 0, Psi, I]``, ``[C_m, -C_m, 0, 0]``, ``[0, A_m, B_m, 0]``.
    """

    lam: tuple[float, float]  # diagonal of Lambda
    kd: tuple[float, float]  # diagonal of K_d
    K: tuple[float, float]  # joint stiffnesses (tau = K (theta - q))
    L: np.ndarray  # (8, 12), see above
    neg_gamma: np.ndarray  # (12, 1): -gamma of each weight row (D11, D12, D21, D22, C.., g1, g2, h1, h2)
    sigma: float
    c_rate: float  # 2 zeta_r / omega_r (K_r^-1 B_r)
    omega_r2: float  # omega_r^2 (K_r, J_r = I)
    w_f: float  # differentiator bandwidth
    n_terms: int
    n_z: int
    full: bool  # reference_model == "full"
    differentiator: bool  # the full model with derivative_source == "differentiator"


@dataclass(frozen=True)
class FATAdaptive(ContinuousLaw):
    """Sec. 2.B FAT-based adaptive controller (eqs. 14, 16, 20, 23, 25).

    Parameters
    ----------
    model
        The plant; the controller uses only its J, B, K (actuators) and its kinematics (inverse
        kinematics of the desired end point). The true D, C, g, h are used in ``signals`` only.
    trajectory
        End-point ``t -> (pos, vel, acc)``.
    Lambda, K_d
        Diagonals of Lambda [1/s] and K_d [N m s/rad] (paper: diag(5, 5), diag(0.1, 0.1); the default
        K_d = diag(5, 5) is our deviation, papers/fat2010/NOTES.md sec. 5).
    omega_r, zeta_r
        Reference model: J_r = I, B_r = 2 zeta_r omega_r I, K_r = omega_r^2 I.
    n_terms, period
        Fourier basis: odd number of terms (paper: 41) and base period [s].
    gamma_D, gamma_C, gamma_g, gamma_h
        Adaptation rates Q^-1 (scalar multiples of I) of the four approximations.
    sigma
        Sigma-modification (Remark 1) [1/s ...], the same for all weights.
    q_m
        Q_m = q_m I in the Lyapunov equation of P.
    D0
        Initial estimate of D as a constant [kg m^2] (diagonal entries; the other weights start at 0).
    reference_model
        ``"reduced"``: ``tau_r'' + B_r tau_r' + K_r tau_r = K_r tau_d``, a filter of tau_d.
        ``"full"`` (default): the chapter's (7), ``J_r tau_r'' + B_r tau_r' + K_r tau_r = K_r tau_dd`` with
        ``tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d'')`` in (9) and (16), so tau_r - tau_d decays
        by the homogeneous reference dynamics (NOTES.md sec. 2a).
    derivative_source
        Where the full model's tau_d', tau_d'' come from: ``"differentiator"`` (a third-order linear
        differentiator of the computed tau_d, bandwidth ``differentiator_bandwidth``; realisable, 6 more
        states), ``"estimated"`` (q'', q''' from D^, C^, g^ in eq. 3; realisable) or ``"plant"`` (q'', q'''
        of the true D, C, g: a diagnostic oracle). Ignored by ``"reduced"``.
    differentiator_bandwidth
        w_f [rad/s] of the differentiator, whose error dynamics have the triple pole -w_f
        (papers/fat2010/NOTES.md sec. 2b).
    """

    model: Any
    trajectory: Any
    Lambda: Any = (5.0, 5.0)
    K_d: Any = (5.0, 5.0)
    omega_r: float = 150.0
    zeta_r: float = 1.0
    n_terms: int = 41
    period: float = 100.0
    gamma_D: float = 0.1
    gamma_C: float = 0.1
    gamma_g: float = 500.0
    gamma_h: float = 1.0e-4
    sigma: float = 0.001
    q_m: float = 1.0
    D0: Any = (0.5, 0.1)
    elbow: int = 1
    reference_model: str = "full"
    derivative_source: str = "estimated"
    differentiator_bandwidth: float = 600.0
    _lam: np.ndarray = field(init=False, repr=False)
    _kd: np.ndarray = field(init=False, repr=False)
    _mm: dict = field(init=False, repr=False)
    _P: np.ndarray = field(init=False, repr=False)
    _gam: dict = field(init=False, repr=False)
    _basis: FourierBasis = field(init=False, repr=False)
    _scalar: _ScalarGains = field(init=False, repr=False)
    _gamma_rows: tuple = field(init=False, repr=False)  # gamma of the weight rows D11..D22, C11..C22, g1, g2

    def __post_init__(self) -> None:
        object.__setattr__(self, "_lam", diag_gain("Lambda", self.Lambda, 2))
        object.__setattr__(self, "_kd", diag_gain("K_d", self.K_d, 2))
        w = positive("omega_r", self.omega_r)
        zt = positive("zeta_r", self.zeta_r)
        _check_n_terms(self.n_terms)
        _check_period(self.period)
        object.__setattr__(self, "_gam", {nm: positive(f"gamma_{nm}", getattr(self, f"gamma_{nm}"))
                                          for nm in _NAMES})
        positive("sigma", self.sigma, allow_zero=True)
        qm = positive("q_m", self.q_m)
        try:
            d0 = np.array(self.D0, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"controller.D0 must be numbers, got {self.D0!r}") from None
        if d0.shape != (2,) or not np.all(np.isfinite(d0)) or np.any(d0 < 0):
            raise ValueError(f"controller.D0 needs 2 finite entries >= 0, got {self.D0!r}")
        if self.reference_model not in ("reduced", "full"):
            raise ValueError("controller.reference_model must be 'reduced' or 'full', got "
                             f"{self.reference_model!r}")
        if self.derivative_source not in ("estimated", "plant", "differentiator"):
            raise ValueError("controller.derivative_source must be 'estimated', 'plant' or 'differentiator', "
                             f"got {self.derivative_source!r}")
        positive("differentiator_bandwidth", self.differentiator_bandwidth)
        if self.reference_model == "full" and self.derivative_source == "estimated" and np.any(d0 <= 0):
            raise ValueError(f"controller.D0 must be > 0 for reference_model=full with estimated derivatives "
                             f"(q'' = D^-1 (tau - C^ q' - g^)), got {self.D0!r}")
        if self.elbow not in (1, -1):
            raise ValueError(f"controller.elbow must be +1 or -1, got {self.elbow!r}")
        m = self.model
        mm = matching_matrices(np.diag(m.J), np.diag(m.B), np.diag(m.K), np.eye(2),
                               2.0 * zt * w * np.eye(2), w * w * np.eye(2))
        object.__setattr__(self, "_mm", mm)
        P = solve_continuous_lyapunov(mm["A_m"].T, -qm * np.eye(4))
        object.__setattr__(self, "_P", 0.5 * (P + P.T))
        object.__setattr__(self, "_basis", FourierBasis(int(self.n_terms), float(self.period)))
        C_m = self.C_m
        L = np.zeros((8, 12))
        L[:2, :4], L[:2, 8:10], L[:2, 10:] = mm["Theta"], mm["Psi"], np.eye(2)
        L[2:4, :4], L[2:4, 4:8] = C_m, -C_m
        L[4:, 4:8], L[4:, 8:10] = mm["A_m"], mm["B_m"]
        rows = np.repeat([self._gam[nm] for nm in _NAMES], [4, 4, 2, 2])
        object.__setattr__(self, "_gamma_rows", tuple(rows[:10].tolist()))
        object.__setattr__(self, "_scalar", _ScalarGains(
            lam=(float(self._lam[0, 0]), float(self._lam[1, 1])), kd=(float(self._kd[0, 0]), float(self._kd[1, 1])),
            K=(float(m.K[0]), float(m.K[1])), L=L, neg_gamma=-rows[:, None], sigma=float(self.sigma),
            c_rate=2.0 * zt / w, omega_r2=w**2, w_f=float(self.differentiator_bandwidth),
            n_terms=int(self.n_terms), n_z=self.n_z, full=self.reference_model == "full",
            differentiator=self._uses_differentiator))

    # --- state layout --------------------------------------------------------------------------
    @property
    def _uses_differentiator(self) -> bool:
        return self.reference_model == "full" and self.derivative_source == "differentiator"

    @property
    def n_z(self) -> int:
        return 4 + 12 * int(self.n_terms) + (6 if self._uses_differentiator else 0)

    @property
    def C_m(self) -> np.ndarray:
        """Output matrix of (19), C_m = B_p^T P (KYP: C_m (sI - A_m)^-1 B_p is SPR)."""
        return self._mm["B_p"].T @ self._P

    def unpack(self, z: np.ndarray) -> dict[str, np.ndarray]:
        """Views of z: tau_r, tau_r', W_D (2,2,b), W_C (2,2,b), W_g (2,b), W_h (2,b) and, with the
        differentiator, its scaled state eta (3, 2): rows estimate tau_d, tau_d'/w_f, tau_d''/w_f^2."""
        b = int(self.n_terms)
        z = np.asarray(z, dtype=float)
        o = 4
        WD = z[o:o + 4 * b].reshape(2, 2, b)
        WC = z[o + 4 * b:o + 8 * b].reshape(2, 2, b)
        Wg = z[o + 8 * b:o + 10 * b].reshape(2, b)
        Wh = z[o + 10 * b:o + 12 * b].reshape(2, b)
        out = {"x_m": z[:4], "D": WD, "C": WC, "g": Wg, "h": Wh}
        if self._uses_differentiator:
            out["eta"] = z[o + 12 * b:o + 12 * b + 6].reshape(3, 2)
        return out

    def basis(self, t: float) -> np.ndarray:
        """z(t) of (20) (``repro.analysis.fourier``)."""
        return self._basis(t)

    def estimates(self, t: float, z: np.ndarray) -> dict[str, np.ndarray]:
        """D^, C^, g^, h^ at time t (eq. 20 without eps)."""
        W = self.unpack(z)
        zz = self.basis(t)
        return {nm: W[nm] @ zz for nm in _NAMES}

    # --- pieces ------------------------------------------------------------------------------
    def errors(self, t: float, q: np.ndarray, qd: np.ndarray) -> dict[str, np.ndarray]:
        q_d, qd_d, qdd_d = joint_reference(self.model, self.trajectory, t, self.elbow)
        e = q[:2] - q_d
        ed = qd[:2] - qd_d
        return {"q_d": q_d, "qd_d": qd_d, "qdd_d": qdd_d, "e": e, "ed": ed, "s": ed + self._lam @ e,
                "v": qd_d - self._lam @ e, "vd": qdd_d - self._lam @ ed}

    def transmission(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        K = np.asarray(self.model.K)
        return K * (q[2:4] - q[:2]), K * (qd[2:4] - qd[:2])

    def _solve(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, Any]:
        q, qd, z = np.asarray(q, float), np.asarray(qd, float), np.asarray(z, float)
        W = self.unpack(z)
        zz = self.basis(t)
        est = {nm: W[nm] @ zz for nm in _NAMES}
        er = self.errors(t, q, qd)
        s, v, vd = er["s"], er["v"], er["vd"]
        tau_d = est["g"] + est["D"] @ vd + est["C"] @ v - self._kd @ s  # (14)
        tau, taud = self.transmission(q, qd)
        x_p = np.concatenate([tau, taud])
        mm = self._mm
        tau_dd = tau_d
        dy = np.zeros(6 if self._uses_differentiator else 0)
        if self._uses_differentiator:
            wf = float(self.differentiator_bandwidth)
            td1, td2 = wf * W["eta"][1], wf * wf * W["eta"][2]
            dy = self._differentiator_rate(W["eta"], tau_d).ravel()
        elif self.reference_model == "full":
            td1, td2 = self._tau_d_rates(t, q, qd, W, zz, er, tau, taud)
        if self.reference_model == "full":  # tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d''), J_r = I
            w = float(self.omega_r)
            tau_dd = tau_d + (2.0 * float(self.zeta_r) / w) * td1 + td2 / w**2
        u = mm["Theta"] @ x_p + mm["Psi"] @ tau_dd + est["h"]  # (16)
        x_m = W["x_m"]
        e_m = x_p - x_m
        bvec = self.C_m @ e_m
        sg = float(self.sigma)
        gm = self._gam
        dWD = -gm["D"] * (np.einsum("i,j,k->ijk", s, vd, zz) + sg * W["D"])
        dWC = -gm["C"] * (np.einsum("i,j,k->ijk", s, v, zz) + sg * W["C"])
        dWg = -gm["g"] * (np.outer(s, zz) + sg * W["g"])
        dWh = -gm["h"] * (np.outer(bvec, zz) + sg * W["h"])
        z_dot = np.concatenate([mm["A_m"] @ x_m + mm["B_m"] @ tau_dd, dWD.ravel(), dWC.ravel(),
                                dWg.ravel(), dWh.ravel(), dy])
        return {"u": u, "z_dot": z_dot, "tau_d": tau_d, "tau_dd": tau_dd, "tau": tau, "e_m": e_m, "est": est,
                "er": er}

    def _differentiator_rate(self, eta: np.ndarray, tau_d: np.ndarray) -> np.ndarray:
        """Third-order linear differentiator of tau_d (NOTES.md sec. 2b): with r = tau_d - y_0,

            y_0' = y_1 + 3 w_f r,   y_1' = y_2 + 3 w_f^2 r,   y_2' = w_f^3 r,

        error polynomial (p + w_f)^3; y_1 = w_f^2 (3 p + w_f)/(p + w_f)^3 tau_d' (no first-order lag),
        y_2 = w_f^3/(p + w_f)^3 tau_d'' (lag 3/w_f). Integrated in the scaled coordinates
        eta_i = y_i / w_f^i (all in N m; the peaking of y_2 after the start, ~1e6 N m/s^2, would otherwise
        trip the simulation's state bound): eta_0' = w_f (eta_1 + 3 r), eta_1' = w_f (eta_2 + 3 r),
        eta_2' = w_f r. tau_d is a function of the measured q, q' and the weights, so the source is
        realisable; it adds no algebraic loop (u reads eta, not eta')."""
        w = float(self.differentiator_bandwidth)
        r = tau_d - eta[0]
        return w * np.stack([eta[1] + 3.0 * r, eta[2] + 3.0 * r, r])

    def _link_accel_jerk(self, t: float, q: np.ndarray, qd: np.ndarray, tau: np.ndarray, taud: np.ndarray,
                         est: dict, est_rate: dict) -> tuple[np.ndarray, np.ndarray]:
        """q'' and q''' of the links from eq. (3) ``D q'' + C q' + g = tau`` and its time derivative
        ``D' q'' + D q''' + C' q' + C q'' + g' = tau'`` (tau, tau' measured: x_p).

        ``derivative_source = "estimated"`` uses D^, C^, g^ and their rates (the weights' update law and
        z'(t)): no acceleration is measured. ``"plant"`` uses the true D, C, g (a diagnostic oracle,
        not realisable with unknown link dynamics)."""
        q1 = qd[:2]
        m = self.model
        if self.derivative_source == "estimated":
            D, C, g = est["D"], est["C"], est["g"]
        else:
            D, C, g = m.link_mass_matrix(q[1]), m.link_coriolis(q[:2], q1), m.gravity(q[:2])
        Dinv = np.linalg.inv(D)
        qdd = Dinv @ (tau - C @ q1 - g)
        if self.derivative_source == "estimated":
            dD, dC, dg = est_rate["D"], est_rate["C"], est_rate["g"]
        else:
            dD, dC, dg = m.link_dynamics_rates(q[:2], q1, qdd)
        qddd = Dinv @ (taud - dD @ qdd - dC @ q1 - C @ qdd - dg)
        return qdd, qddd

    def _tau_d_rates(self, t: float, q: np.ndarray, qd: np.ndarray, W: dict, zz: np.ndarray,
                     er: dict, tau: np.ndarray, taud: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """tau_d' and tau_d'' of (14), the derivative terms of the full reference model (7).

        ``tau_d = g^ + D^ v' + C^ v - K_d s`` with ``D^ = W_D z(t)`` etc. is differentiated twice by the
        product rule; the weights' rates come from the update law (25) (their second derivative from
        its derivative), z', z'' are analytic, q_d''', q_d'''' central differences
        (``joint_reference_rates``), and q'', q''' come from ``_link_accel_jerk`` (papers/fat2010/NOTES.md,
        sec. 2a)."""
        lam, kd, sg, gm = self._lam, self._kd, float(self.sigma), self._gam
        b, T = int(self.n_terms), float(self.period)
        z1, z2 = fourier_basis_derivative(t, b, T, 1), fourier_basis_derivative(t, b, T, 2)
        qdd_d = er["qdd_d"]
        qddd_d, qdddd_d = joint_reference_rates(self.model, self.trajectory, t, self.elbow, acc=qdd_d)
        s0, v0, a0, e1 = er["s"], er["v"], er["vd"], er["ed"]
        dW = {"D": -gm["D"] * (np.einsum("i,j,k->ijk", s0, a0, zz) + sg * W["D"]),
              "C": -gm["C"] * (np.einsum("i,j,k->ijk", s0, v0, zz) + sg * W["C"]),
              "g": -gm["g"] * (np.outer(s0, zz) + sg * W["g"])}
        est = {nm: W[nm] @ zz for nm in ("D", "C", "g")}
        est1 = {nm: dW[nm] @ zz + W[nm] @ z1 for nm in ("D", "C", "g")}
        qdd, qddd = self._link_accel_jerk(t, q, qd, tau, taud, est, est1)
        e2, e3 = qdd - qdd_d, qddd - qddd_d
        s1, s2 = e2 + lam @ e1, e3 + lam @ e2
        a1, a2 = qddd_d - lam @ e2, qdddd_d - lam @ e3  # v'', v'''
        outer3 = np.multiply.outer
        ddW = {"D": -gm["D"] * (outer3(np.outer(s1, a0) + np.outer(s0, a1), zz) + outer3(np.outer(s0, a0), z1)
                                + sg * dW["D"]),
               "C": -gm["C"] * (outer3(np.outer(s1, v0) + np.outer(s0, a0), zz) + outer3(np.outer(s0, v0), z1)
                                + sg * dW["C"]),
               "g": -gm["g"] * (np.outer(s1, zz) + np.outer(s0, z1) + sg * dW["g"])}
        est2 = {nm: ddW[nm] @ zz + 2.0 * dW[nm] @ z1 + W[nm] @ z2 for nm in ("D", "C", "g")}
        D0, D1, D2 = est["D"], est1["D"], est2["D"]
        C0, C1, C2 = est["C"], est1["C"], est2["C"]
        td1 = est1["g"] + D1 @ a0 + D0 @ a1 + C1 @ v0 + C0 @ a0 - kd @ s1
        td2 = (est2["g"] + D2 @ a0 + 2.0 * D1 @ a1 + D0 @ a2 + C2 @ v0 + 2.0 * C1 @ a0 + C0 @ a1
               - kd @ s2)
        return td1, td2

    def lyapunov(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray,
                 W_true: dict[str, np.ndarray]) -> float:
        """V of (23) for given true weights ``W_true`` (keys D, C, g, h; shapes as ``unpack``)."""
        out = self._solve(t, q, qd, z)
        W = self.unpack(z)
        s = out["er"]["s"]
        V = 0.5 * s @ self.model.link_mass_matrix(q[1]) @ s + 0.5 * out["e_m"] @ self._P @ out["e_m"]
        for nm in _NAMES:
            d = W[nm] - W_true[nm]
            V += 0.5 * float(np.sum(d * d)) / self._gam[nm]
        return float(V)

    def lyapunov_rate_terms(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray,
                            W_true: dict[str, np.ndarray]) -> float:
        """Right-hand side of (26): -s^T K_d s - 1/2 e_m^T Q_m e_m + s^T (tau - tau_d) - sigma sum w~^T w^
        (valid when the true weights reproduce D, C, g, h exactly at t, eps = 0)."""
        out = self._solve(t, q, qd, z)
        W = self.unpack(z)
        s = out["er"]["s"]
        r = -s @ self._kd @ s - 0.5 * float(self.q_m) * out["e_m"] @ out["e_m"] + s @ (out["tau"] - out["tau_d"])
        for nm in _NAMES:
            r -= float(self.sigma) * float(np.sum((W[nm] - W_true[nm]) * W[nm]))
        return float(r)

    # --- the controller protocol ---------------------------------------------------------------
    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """Weights: constant D^ = diag(D0) (via the constant basis function), all others 0;
        tau_r(t0) = tau_d(t0), tau_r'(t0) = 0 (sec. 3)."""
        z = np.zeros(self.n_z)
        W = self.unpack(z)  # views into z
        c = 1.0 / self.basis(t0)[0]  # weight of the constant term giving 1
        W["D"][0, 0, 0] = c * float(self.D0[0])
        W["D"][1, 1, 0] = c * float(self.D0[1])
        out = self._solve(t0, np.asarray(q0, float), np.asarray(qd0, float), z)
        z[:2] = out["tau_d"]
        if self._uses_differentiator:  # y_0(t0) = tau_d(t0), rate estimates 0 (as tau_r'(t0) = 0)
            W["eta"][0] = out["tau_d"]
        return z

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """u of (16) and z' of (7), (25): the scalar route, except for the diagnostic oracle
        ``derivative_source="plant"`` (the general ``_solve``)."""
        if self.reference_model == "full" and self.derivative_source == "plant":
            out = self._solve(t, q, qd, z)
            return ControlOutput(out["u"], out["z_dot"])
        return self._evaluate_scalar(t, q, qd, z)

    def _evaluate_scalar(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """``_solve``'s u and z' in scalars for the two links (the reduced model, the differentiator or the
        estimated rates): the same equations (14), (16), (19), (25), (7), the differentiator of
        ``_differentiator_rate`` and the rates of ``_tau_d_rates``, equal to rounding
        (tests/controllers/test_fat.py)."""
        g = self._scalar
        b = g.n_terms
        z = np.asarray(z, dtype=float)
        q1, q2, th1, th2 = np.asarray(q, dtype=float).tolist()
        w1, w2, om1, om2 = np.asarray(qd, dtype=float).tolist()
        zz = self._basis(t)
        Wm = z[4:4 + 12 * b].reshape(12, b)  # rows D11, D12, D21, D22, C11, .., C22, g1, g2, h1, h2
        est = (Wm @ zz).tolist()  # (20)
        D11, D12, D21, D22, C11, C12, C21, C22, g1, g2, h1, h2 = est
        r1, r2, rv1, rv2, ra1, ra2 = joint_reference_scalars(self.model, self.trajectory, t, self.elbow)
        l1, l2 = g.lam
        e1, e2, f1, f2 = q1 - r1, q2 - r2, w1 - rv1, w2 - rv2  # e, e'
        s1, s2 = f1 + l1 * e1, f2 + l2 * e2
        v1, v2 = rv1 - l1 * e1, rv2 - l2 * e2
        a1, a2 = ra1 - l1 * f1, ra2 - l2 * f2  # v'
        k1, k2 = g.kd
        td1 = g1 + (D11 * a1 + D12 * a2) + (C11 * v1 + C12 * v2) - k1 * s1  # (14)
        td2 = g2 + (D21 * a1 + D22 * a2) + (C21 * v1 + C22 * v2) - k2 * s2
        K1, K2 = g.K
        x_p = [K1 * (th1 - q1), K2 * (th2 - q2), K1 * (om1 - w1), K2 * (om2 - w2)]
        coef = [s1 * a1, s1 * a2, s2 * a1, s2 * a2, s1 * v1, s1 * v2, s2 * v1, s2 * v2, s1, s2]
        tdd1, tdd2 = td1, td2
        n_w = 4 + 12 * b
        if g.differentiator:
            y01, y02, y11, y12, y21, y22 = z[n_w:n_w + 6].tolist()
            wf = g.w_f
            d1, d2 = td1 - y01, td2 - y02
            dy = [wf * (y11 + 3.0 * d1), wf * (y12 + 3.0 * d2), wf * (y21 + 3.0 * d1), wf * (y22 + 3.0 * d2),
                  wf * d1, wf * d2]
            rate1, rate2, acc1, acc2 = wf * y11, wf * y12, wf * wf * y21, wf * wf * y22  # tau_d', tau_d''
        elif g.full:
            rate1, rate2, acc1, acc2 = self._estimated_rates_scalar(
                t, Wm, zz, est, coef, (w1, w2), x_p, (f1, f2), (s1, s2, v1, v2, a1, a2), (ra1, ra2))
        if g.full:  # tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d''), J_r = I
            tdd1 = td1 + g.c_rate * rate1 + acc1 / g.omega_r2
            tdd2 = td2 + g.c_rate * rate2 + acc2 / g.omega_r2
        Y = g.L @ np.array(x_p + z[:4].tolist() + [tdd1, tdd2, h1, h2])  # u (16), b (19), x_m' (9)
        z_dot = np.empty(g.n_z)
        z_dot[:4] = Y[4:]
        dW = z_dot[4:n_w].reshape(12, b)  # (25): -gamma (coefficient z + sigma w), written into z_dot
        np.multiply(np.array(coef + Y[2:4].tolist())[:, None], zz, out=dW)
        dW += g.sigma * Wm
        dW *= g.neg_gamma
        if g.differentiator:
            z_dot[n_w:] = dy
        return ControlOutput(Y[:2], z_dot)

    def _estimated_rates_scalar(self, t: float, Wm: np.ndarray, zz: np.ndarray, est: list[float],
                                coef: list[float], w: tuple[float, float], x_p: list[float],
                                ed: tuple[float, float], sva: tuple[float, ...], acc_d: tuple[float, float]
                                ) -> tuple[float, float, float, float]:
        """(tau_d1', tau_d2', tau_d1'', tau_d2'') of ``_tau_d_rates`` for ``derivative_source="estimated"``
        in scalars. With ``c`` the coefficients of the update law (25) (``dW = -gamma (c z^T + sigma W)``)
        and ``c'`` their rates, the rates of the estimates need only ``W z``, ``W z'``, ``W z''`` and two
        dot products of the basis::

            (W z)'  = dW z + W z' = -gamma (c |z|^2 + sigma W z) + W z'
            (W z)'' = -gamma (c' |z|^2 + c z.z' + sigma dW z) + 2 dW z' + W z'',
            dW z'   = -gamma (c z.z' + sigma W z')

        q'' and q''' from eq. (3) with D^, C^, g^ (``_link_accel_jerk``) by Cramer's rule; ``ed`` = e',
        ``sva`` = (s, v, v'), ``acc_d`` = q_d''."""
        g = self._scalar
        sg = g.sigma
        z1, z2 = self._basis.derivatives(zz)
        W10 = Wm[:10]
        E1w, E2w = (W10 @ z1).tolist(), (W10 @ z2).tolist()
        n00, n01 = float(zz @ zz), float(zz @ z1)
        gam = self._gamma_rows
        dWzz = [-gm * (c * n00 + sg * e) for gm, c, e in zip(gam, coef, est)]
        dWz1 = [-gm * (c * n01 + sg * e) for gm, c, e in zip(gam, coef, E1w)]
        E1 = [p + r for p, r in zip(dWzz, E1w)]
        D11, D12, D21, D22, C11, C12, C21, C22, g1, g2 = est[:10]
        dD11, dD12, dD21, dD22, dC11, dC12, dC21, dC22, dg1, dg2 = E1
        w1, w2 = w
        tau1, tau2, taud1, taud2 = x_p
        det = D11 * D22 - D12 * D21
        p1 = tau1 - (C11 * w1 + C12 * w2) - g1  # q'' = D^-1 (tau - C q' - g)
        p2 = tau2 - (C21 * w1 + C22 * w2) - g2
        qdd1, qdd2 = (D22 * p1 - D12 * p2) / det, (D11 * p2 - D21 * p1) / det
        # q''' = D^-1 (tau' - D' q'' - C' q' - C q'' - g')
        p1 = taud1 - (dD11 * qdd1 + dD12 * qdd2) - (dC11 * w1 + dC12 * w2) - (C11 * qdd1 + C12 * qdd2) - dg1
        p2 = taud2 - (dD21 * qdd1 + dD22 * qdd2) - (dC21 * w1 + dC22 * w2) - (C21 * qdd1 + C22 * qdd2) - dg2
        qddd1, qddd2 = (D22 * p1 - D12 * p2) / det, (D11 * p2 - D21 * p1) / det
        j1, j2, k1, k2 = joint_reference_rates_scalars(self.model, self.trajectory, t, self.elbow,
                                                       acc=acc_d)  # q_d''', q_d''''
        l1, l2 = g.lam
        f1, f2 = ed
        s1, s2, v1, v2, a1, a2 = sva
        e21, e22 = qdd1 - acc_d[0], qdd2 - acc_d[1]  # e''
        e31, e32 = qddd1 - j1, qddd2 - j2  # e'''
        sd1, sd2 = e21 + l1 * f1, e22 + l2 * f2  # s'
        sdd1, sdd2 = e31 + l1 * e21, e32 + l2 * e22  # s''
        ad1, ad2 = j1 - l1 * e21, j2 - l2 * e22  # v''
        add1, add2 = k1 - l1 * e31, k2 - l2 * e32  # v'''
        dcoef = [sd1 * a1 + s1 * ad1, sd1 * a2 + s1 * ad2, sd2 * a1 + s2 * ad1, sd2 * a2 + s2 * ad2,
                 sd1 * v1 + s1 * a1, sd1 * v2 + s1 * a2, sd2 * v1 + s2 * a1, sd2 * v2 + s2 * a2, sd1, sd2]
        E2 = [-gm * (dc * n00 + c * n01 + sg * p) + 2.0 * r + e2
              for gm, dc, c, p, r, e2 in zip(gam, dcoef, coef, dWzz, dWz1, E2w)]
        ddD11, ddD12, ddD21, ddD22, ddC11, ddC12, ddC21, ddC22, ddg1, ddg2 = E2
        kd1, kd2 = g.kd
        rate1 = (dg1 + (dD11 * a1 + dD12 * a2) + (D11 * ad1 + D12 * ad2) + (dC11 * v1 + dC12 * v2)
                 + (C11 * a1 + C12 * a2) - kd1 * sd1)
        rate2 = (dg2 + (dD21 * a1 + dD22 * a2) + (D21 * ad1 + D22 * ad2) + (dC21 * v1 + dC22 * v2)
                 + (C21 * a1 + C22 * a2) - kd2 * sd2)
        acc1 = (ddg1 + (ddD11 * a1 + ddD12 * a2) + 2.0 * (dD11 * ad1 + dD12 * ad2) + (D11 * add1 + D12 * add2)
                + (ddC11 * v1 + ddC12 * v2) + 2.0 * (dC11 * a1 + dC12 * a2) + (C11 * ad1 + C12 * ad2)
                - kd1 * sdd1)
        acc2 = (ddg2 + (ddD21 * a1 + ddD22 * a2) + 2.0 * (dD21 * ad1 + dD22 * ad2) + (D21 * add1 + D22 * add2)
                + (ddC21 * v1 + ddC22 * v2) + 2.0 * (dC21 * a1 + dC22 * a2) + (C21 * ad1 + C22 * ad2)
                - kd2 * sdd2)
        return rate1, rate2, acc1, acc2

    def true_values(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> dict[str, np.ndarray]:
        """The true D, C, g and h = J q'' + B q' (q'' from the plant under u)."""
        m = self.model
        qdd = m.accelerations(q, qd, u)
        return {"D": m.link_mass_matrix(q[1]), "C": m.link_coriolis(q[:2], qd[:2]),
                "g": m.gravity(q[:2]), "h": np.asarray(m.J) * qdd[:2] + np.asarray(m.B) * qd[:2]}

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """Estimates and true values of every element of D, C, g, h; q_d; s; tau_d, tau_r."""
        q, qd = np.asarray(q, float), np.asarray(qd, float)
        out = self._solve(t, q, qd, z)
        true = self.true_values(q, qd, out["u"])
        sig: dict[str, float] = {}
        for nm in ("D", "C"):
            for i in range(2):
                for j in range(2):
                    sig[f"{nm}{i + 1}{j + 1}_hat"] = float(out["est"][nm][i, j])
                    sig[f"{nm}{i + 1}{j + 1}"] = float(true[nm][i, j])
        for nm in ("g", "h"):
            for i in range(2):
                sig[f"{nm}{i + 1}_hat"] = float(out["est"][nm][i])
                sig[f"{nm}{i + 1}"] = float(true[nm][i])
        for i in range(2):
            sig[f"q{i + 1}_d"] = float(out["er"]["q_d"][i])
            sig[f"s{i + 1}"] = float(out["er"]["s"][i])
            sig[f"tau_d{i + 1}"] = float(out["tau_d"][i])
            sig[f"tau_r{i + 1}"] = float(z[i])
        return sig

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Links on the desired motion, motors deflected by K^-1 g(q_d)."""
        return joint_desired_state(self.model, self.trajectory, t, self.elbow)
