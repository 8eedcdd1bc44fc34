"""Hierarchical output-redefinition control of the two-flexible-link arm (raouf2013 sec. 4).

Redefined outputs (8), (21), (33): ``y_i = q_ri + alpha_i beta_i q_fi``, ``beta_i = phi_i(L_i) / L_i``.
With ``a_i = alpha_i beta_i`` and the rows of ``M q'' + c + D q' + K q = [tau; 0]`` (12)-(15), indices
r1, r2, f1, f2 = 1..4 as in the paper (0..3 here):

Link 2 (sec. 4.3), link 1 assumed on its desired motion (q_r1'' = q_rd1'', q_f1'' = 0)::

    m~_2 = M44 - a_2 M42,   g_2 = (M24 - a_2 M22) / m~_2
    tau_2 = (M21 - g_2 M41) q_rd1'' + (M22 - g_2 M42) u_2 + C2 - g_2 C4 - g_2 (K_f2 q_f2 + D_f2 q_f2')   (26)

Link 1 (sec. 4.4), link 2 assumed on its desired motion (q_r2'' = q_rd2'', q_f2'' = 0)::

    m~_1 = M33 - a_1 M31,   g_1 = (M13 - a_1 M11) / m~_1
    tau_1 = (M11 - g_1 M31) u_1 + (M12 - g_1 M32) q_rd2'' + C1 - g_1 C3 - g_1 (K_f1 q_f1 + D_f1 q_f1')   (35)

with ``u_i = y_di'' + K_di (y_di' - y_i') + K_pi (y_di - y_i)`` (27), (36). ``C_i`` is the i-th entry of the
Coriolis/centrifugal vector ``C(q, q') q'`` at the measured state. Inserting (26) into rows (13), (15) with
the link-1 assumption gives ``y_2'' = u_2`` and the internal dynamics (25); likewise (35) in (12), (14).

``coupling: exact`` replaces the two laws by the exact MIMO linearisation of both outputs (the same
construction on the whole model, nothing assumed about the other link)::

    M~ = M_ff - M_fr A,  A = diag(a_1, a_2),   q_f'' = -M~^-1 (M_fr u + c_f + D_f q_f' + K_f q_f),
    tau = M_rr (u - A q_f'') + M_rf q_f'' + c_r,

for which ``y'' = u`` holds exactly (a check of the derivation, and a comparison).

Desired outputs: ``y_di = q_rdi + a_i q_fdi`` from the quasi-static reference (18)-(20). With
``rates: paper`` the rates follow eq. (18): ``q_rd' = Q_d'``, ``q_rd'' = Q_d''`` and the quasi-static
``q_fd' = q_fd'' = 0``; ``rates: consistent`` differentiates ``q_rd = Q_d - beta q_fd`` and ``q_fd``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from repro.controllers.base import ContinuousLaw, ControlOutput
from repro.controllers.known_robot import positive
from repro.trajectories.virtual_space import QuasiStaticReference, ReferencePoint, quasi_static_reference

_COUPLINGS = ("hierarchical", "exact")
_RATES = ("paper", "consistent")


def two_gains(name: str, values: Any) -> np.ndarray:
    """Two positive gains (one per link) from two entries or one scalar; ValueError names the key."""
    try:
        g = np.array(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"controller.{name} must be numbers, got {values!r}") from None
    if g.ndim == 0:
        g = np.full(2, float(g))
    if g.shape != (2,) or not np.all(np.isfinite(g)) or np.any(g <= 0):
        raise ValueError(f"controller.{name} needs 2 finite positive entries (link 1, link 2), got "
                         f"{np.atleast_1d(g).tolist()}")
    return g


def _hierarchical_torque(M: Sequence[Sequence[float]], c: Sequence[float], a: Sequence[float],
                         elastic: Sequence[float], u: Sequence[float], other: Sequence[float]) -> list[float]:
    """tau of (26) and (35) on Python floats from M, C q', the weights a_i, K_fi q_fi + D_fi q_fi', the new
    inputs u and the other link's desired rigid accelerations [q_rd1'', q_rd2'']."""
    (M00, M01, M02, _), (M10, M11, _, M13), (M20, M21, M22, _), (M30, M31, _, M33) = M
    a0, a1 = a
    c0, c1, c2, c3 = c
    el0, el1 = elastic
    u0, u1 = u
    o0, o1 = other
    m1, m2 = M22 - a0 * M20, M33 - a1 * M31
    if min(abs(m1), abs(m2)) < 1e-12:
        raise ZeroDivisionError(f"alpha makes M33 - a1 M31 = {m1:.3g} or M44 - a2 M42 = {m2:.3g} vanish "
                                "(the singular weights of eqs. 25, 34)")
    g1 = (M02 - a0 * M00) / m1
    g2 = (M13 - a1 * M11) / m2
    tau1 = (M00 - g1 * M20) * u0 + (M01 - g1 * M21) * o1 + c0 - g1 * c2 - g1 * el0
    tau2 = (M10 - g2 * M30) * o0 + (M11 - g2 * M31) * u1 + c1 - g2 * c3 - g2 * el1
    return [tau1, tau2]


@dataclass(frozen=True)
class DesiredOutputs:
    """Desired joint motion and redefined outputs at one instant."""

    q: np.ndarray  # [rad, -] [q_rd1, q_rd2, q_fd1, q_fd2]
    qd: np.ndarray  # rates used by the law (per ``rates``)
    qdd: np.ndarray
    y: np.ndarray  # [rad] y_d = q_rd + a q_fd
    yd: np.ndarray  # [rad/s]
    ydd: np.ndarray  # [rad/s^2]
    Q: np.ndarray  # [rad] virtual angles
    Qd: np.ndarray
    Qdd: np.ndarray


@dataclass(frozen=True)
class OutputRedefinition(ContinuousLaw):
    """Laws (26)-(27) and (35)-(36) of raouf2013 for ``TwoFlexibleLink``.

    Parameters
    ----------
    model
        ``TwoFlexibleLink``; its M, C, K, D are used exactly (the paper's known-model setting).
    trajectory
        Periodic workspace trajectory ``t -> (pos, vel, acc)`` (the triangle of fig. 5).
    alpha1, alpha2
        [-] output weights (8), (21), (33); the paper uses 0.8 and 0.9.
    K_p, K_d
        [1/s^2], [1/s] gains of (27), (36) for link 1 and link 2 (the brief's reading: 100 and 250).
    coupling
        ``hierarchical`` (the paper) or ``exact`` (MIMO linearisation, see the module docstring).
    rates
        ``paper`` (eq. 18) or ``consistent`` (differentiated quasi-static reference).
    dt_reference
        [s] time grid of the quasi-static solve.
    elbow
        Inverse-kinematics branch of (16) (+1: Q_2 > 0).
    """

    model: Any
    trajectory: Any
    alpha1: float = 0.8
    alpha2: float = 0.9
    K_p: Any = (100.0, 250.0)
    K_d: Any = (100.0, 250.0)
    coupling: str = "hierarchical"
    rates: str = "paper"
    dt_reference: float = 0.005
    elbow: int = 1
    _kp: np.ndarray = field(init=False, repr=False)
    _kd: np.ndarray = field(init=False, repr=False)
    _ref: QuasiStaticReference = field(init=False, repr=False)
    _terms: tuple = field(init=False, repr=False)  # (a, K_f, D_f): weights and modal stiffness, damping
    _float_terms: tuple = field(init=False, repr=False)  # (a, K_f, D_f, K_p, K_d) as tuples of floats

    n_z = 0

    def __post_init__(self) -> None:
        for name in ("alpha1", "alpha2"):
            object.__setattr__(self, name, positive(name, getattr(self, name), allow_zero=True))
        object.__setattr__(self, "_kp", two_gains("K_p", self.K_p))
        object.__setattr__(self, "_kd", two_gains("K_d", self.K_d))
        if self.coupling not in _COUPLINGS:
            raise ValueError(f"controller.coupling must be one of {_COUPLINGS}, got {self.coupling!r}")
        if self.rates not in _RATES:
            raise ValueError(f"controller.rates must be one of {_RATES}, got {self.rates!r}")
        if self.elbow not in (1, -1):
            raise ValueError(f"controller.elbow must be +1 or -1, got {self.elbow!r}")
        positive("dt_reference", self.dt_reference)
        object.__setattr__(self, "_terms", (np.array([self.alpha1, self.alpha2]) * self.model.beta,
                                            np.diag(self.model.stiffness_matrix())[2:],
                                            np.diag(self.model.damping_matrix())[2:]))
        object.__setattr__(self, "_float_terms", tuple(tuple(v.tolist()) for v in (*self._terms, self._kp,
                                                                                 self._kd)))
        object.__setattr__(self, "_ref", quasi_static_reference(self.model, self.trajectory,
                                                                float(self.dt_reference), self.elbow))

    @property
    def weights(self) -> np.ndarray:
        """a_i = alpha_i beta_i [1/m-ish: rad per unit q_f]."""
        return self._terms[0].copy()

    @property
    def reference(self) -> QuasiStaticReference:
        """The precomputed quasi-static reference."""
        return self._ref

    def desired(self, t: float) -> DesiredOutputs:
        """Desired joint motion and outputs at t (eq. 18 and the ``rates`` option), kept for the last t."""
        last = self.__dict__.get("_last_desired")
        if last is not None and last[0] == t:
            return last[1]
        d = self._desired(t)
        object.__setattr__(self, "_last_desired", (t, d))
        return d

    def _reference_point(self, t: float) -> ReferencePoint:
        """The quasi-static reference at t (its rates only for ``rates: consistent``), kept for the last t
        (``desired`` and ``_desired_floats`` read it)."""
        last = self.__dict__.get("_last_reference")
        if last is not None and last[0] == t:
            return last[1]
        r = self._ref(t, rates=self.rates != "paper")
        object.__setattr__(self, "_last_reference", (t, r))
        return r

    def _desired(self, t: float) -> DesiredOutputs:
        paper = self.rates == "paper"
        r = self._reference_point(t)
        beta, a = self.model.beta, self.weights
        if paper:
            q_fd, q_fdd = np.zeros(2), np.zeros(2)
            q_rd, q_rdd = r.Qd, r.Qdd
        else:
            q_fd, q_fdd = r.q_fd, r.q_fdd
            q_rd, q_rdd = r.Qd - beta * q_fd, r.Qdd - beta * q_fdd
        return DesiredOutputs(q=np.concatenate([r.q_r, r.q_f]), qd=np.concatenate([q_rd, q_fd]),
                              qdd=np.concatenate([q_rdd, q_fdd]), y=r.q_r + a * r.q_f, yd=q_rd + a * q_fd,
                              ydd=q_rdd + a * q_fdd, Q=r.Q, Qd=r.Qd, Qdd=r.Qdd)

    def outputs(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(y, y') of the redefined outputs at the measured state."""
        a = self.weights
        return q[:2] + a * q[2:], qd[:2] + a * qd[2:]

    def linearising_torque(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray,
                           qdd_other: np.ndarray) -> np.ndarray:
        """tau of (26) and (35) (``hierarchical``) or of the exact MIMO law, for the new inputs u.

        ``qdd_other`` = [q_rd1'', q_rd2''], the other link's desired rigid acceleration (hierarchical only).
        """
        M = self.model.mass_matrix(q)
        c = self.model.coriolis_matrix(q, qd) @ qd
        a, Kf, Df = self._terms
        elastic = Kf * q[2:] + Df * qd[2:]
        if self.coupling == "exact":
            Mt = M[2:, 2:] - M[2:, :2] * a[None, :]
            qf_dd = -np.linalg.solve(Mt, M[2:, :2] @ u + c[2:] + elastic)
            return M[:2, :2] @ (u - a * qf_dd) + M[:2, 2:] @ qf_dd + c[:2]
        # the scalar laws on Python floats (the same operations as on numpy's scalars, with less overhead)
        return np.array(_hierarchical_torque(M.tolist(), c.tolist(), a.tolist(), elastic.tolist(),
                                             np.asarray(u, dtype=float).tolist(),
                                             np.asarray(qdd_other, dtype=float).tolist()))

    def evaluate_floats(self, t: float, q: list[float], qd: list[float],
                        z: list[float]) -> tuple[list[float], list[float]]:
        """The torques of ``evaluate`` on Python floats (the closed loop's float route): the u of (27), (36)
        by the same operations as on arrays, M and C q' of ``TwoFlexibleLink.inertia_floats`` (the forward
        dynamics reuses them at the same state), (26), (35) or the exact law (a 2 x 2 solve by Cramer's
        rule) on floats."""
        ydd, yd_d, y_d, other = self._desired_floats(t)
        (a0, a1), kf, df, (kp0, kp1), (kd0, kd1) = self._float_terms
        u = [ydd[0] + kd0 * (yd_d[0] - (qd[0] + a0 * qd[2])) + kp0 * (y_d[0] - (q[0] + a0 * q[2])),
             ydd[1] + kd1 * (yd_d[1] - (qd[1] + a1 * qd[3])) + kp1 * (y_d[1] - (q[1] + a1 * q[3]))]
        M, c = self.model.inertia_floats(q, qd)
        elastic = [kf[0] * q[2] + df[0] * qd[2], kf[1] * q[3] + df[1] * qd[3]]
        if self.coupling == "hierarchical":
            return _hierarchical_torque(M, c, (a0, a1), elastic, u, other), []
        # exact: M~ qf'' = -(M_fr u + c_f + elastic), M~ = M_ff - M_fr A
        t00, t01 = M[2][2] - M[2][0] * a0, M[2][3] - M[2][1] * a1
        t10, t11 = M[3][2] - M[3][0] * a0, M[3][3] - M[3][1] * a1
        r0 = -(M[2][0] * u[0] + M[2][1] * u[1] + c[2] + elastic[0])
        r1 = -(M[3][0] * u[0] + M[3][1] * u[1] + c[3] + elastic[1])
        det = t00 * t11 - t01 * t10
        f0, f1 = (t11 * r0 - t01 * r1) / det, (t00 * r1 - t10 * r0) / det
        v0, v1 = u[0] - a0 * f0, u[1] - a1 * f1
        return [M[0][0] * v0 + M[0][1] * v1 + M[0][2] * f0 + M[0][3] * f1 + c[0],
                M[1][0] * v0 + M[1][1] * v1 + M[1][2] * f0 + M[1][3] * f1 + c[1]], []

    def _desired_floats(self, t: float) -> tuple[list[float], list[float], list[float], list[float]]:
        """(y_d'', y_d', y_d, [q_rd1'', q_rd2'']) of ``desired(t)`` as floats, kept for the last t: with
        ``rates: paper`` from the reference point by ``_desired``'s operations on its floats (q_fd' = q_fd''
        = 0; the same floats, tested) without building ``DesiredOutputs``, a closed loop's law and stacked
        law asking at every new t."""
        last = self.__dict__.get("_last_desired_floats")
        if last is not None and last[0] == t:
            return last[1]
        if self.rates == "paper":
            r = self._reference_point(t)
            (a0, a1), Qd, Qdd = self._float_terms[0], r.Qd.tolist(), r.Qdd.tolist()
            (qr0, qr1), (qf0, qf1) = r.q_r.tolist(), r.q_f.tolist()
            value = ([Qdd[0] + a0 * 0.0, Qdd[1] + a1 * 0.0], [Qd[0] + a0 * 0.0, Qd[1] + a1 * 0.0],
                     [qr0 + a0 * qf0, qr1 + a1 * qf1], Qdd)
        else:
            d = self.desired(t)
            value = (d.ydd.tolist(), d.yd.tolist(), d.y.tolist(), d.qdd[:2].tolist())
        object.__setattr__(self, "_last_desired_floats", (t, value))
        return value

    def batched_torques(self, t: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """tau of ``linearising_torque`` with the u of (27), (36) at a stack of states (m, 4) at one t,
        (m, 2) (``evaluate`` to rounding: the model terms are taken on stacks)."""
        q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        ydd_d, yd_d, y_d, other = self._desired_floats(t)
        a = self.weights
        y, yd = q[:, :2] + a * q[:, 2:], qd[:, :2] + a * qd[:, 2:]
        u = np.array(ydd_d) + self._kd * (np.array(yd_d) - yd) + self._kp * (np.array(y_d) - y)
        M, c = self.model.inertia_stack(q, qd)
        elastic = self._terms[1] * q[:, 2:] + self._terms[2] * qd[:, 2:]
        if self.coupling == "exact":
            Mt = M[:, 2:, 2:] - M[:, 2:, :2] * a[None, None, :]
            rhs = np.einsum("mij,mj->mi", M[:, 2:, :2], u) + c[:, 2:] + elastic
            qf_dd = -np.linalg.solve(Mt, rhs[..., None])[..., 0]
            return (np.einsum("mij,mj->mi", M[:, :2, :2], u - a * qf_dd)
                    + np.einsum("mij,mj->mi", M[:, :2, 2:], qf_dd) + c[:, :2])
        # (26), (35) state by state on Python floats (the operations of the stacked columns, fewer calls)
        a_f = a.tolist()
        return np.array([_hierarchical_torque(Mk, ck, a_f, ek, uk, other)
                         for Mk, ck, ek, uk in zip(M.tolist(), c.tolist(), elastic.tolist(), u.tolist())])

    def _law(self, t: float, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray, DesiredOutputs]:
        d = self.desired(t)
        y, yd = self.outputs(q, qd)
        u = d.ydd + self._kd * (d.yd - yd) + self._kp * (d.y - y)  # (27), (36)
        return self.linearising_torque(q, qd, u, d.qdd[:2]), u, d

    # --- the controller protocol -----------------------------------------------------------------
    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """No controller state."""
        return np.zeros(0)

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """Motor torques (26), (35) (``evaluate_floats``: the floats of the closed loop's float route)."""
        u, _ = self.evaluate_floats(t, np.asarray(q, float).tolist(), np.asarray(qd, float).tolist(), [])
        return ControlOutput(np.array(u), np.zeros(0))

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """Desired virtual/joint coordinates, joint errors, outputs, new inputs, m~_i, alpha_ci, and the
        workspace error of the desired joint motion itself (``e_x_qs``, ``e_y_qs``: the transformation's)."""
        q, qd = np.asarray(q, float), np.asarray(qd, float)
        _, u, d = self._law(t, q, qd)
        y, _ = self.outputs(q, qd)
        M = self.model.mass_matrix(q)
        beta, a = self.model.beta, self.weights
        sig: dict[str, float] = {}
        for i in range(2):
            k = i + 1
            sig[f"Q{k}_d"] = float(d.Q[i])
            sig[f"Q{k}_dot_d"] = float(d.Qd[i])
            sig[f"Q{k}_ddot_d"] = float(d.Qdd[i])
            sig[f"q_r{k}"] = float(q[i])
            sig[f"q_f{k}"] = float(q[2 + i])
            sig[f"q_r{k}_d"] = float(d.q[i])
            sig[f"q_f{k}_d"] = float(d.q[2 + i])
            sig[f"e_r{k}"] = float(d.q[i] - q[i])
            sig[f"e_f{k}"] = float(d.q[2 + i] - q[2 + i])
            sig[f"y{k}"] = float(y[i])
            sig[f"y{k}_d"] = float(d.y[i])
            sig[f"e_y{k}"] = float(d.y[i] - y[i])
            sig[f"v{k}"] = float(u[i])
            fi, ri = 2 + i, i
            sig[f"m_tilde{k}"] = float(M[fi, fi] - a[i] * M[fi, ri])
            sig[f"alpha_c{k}"] = float(M[fi, fi] / (beta[i] * M[fi, ri]))
        p_d = self.trajectory(t)[0]
        p_qs = self.model.output(d.q)
        sig["e_x_qs"], sig["e_y_qs"] = float(p_d[0] - p_qs[0]), float(p_d[1] - p_qs[1])
        return sig

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(q, q') on the desired motion: [q_rd, q_fd] and its rates (per ``rates``)."""
        d = self.desired(t)
        return d.q.copy(), d.qd.copy()


__all__ = ["DesiredOutputs", "OutputRedefinition", "two_gains"]
