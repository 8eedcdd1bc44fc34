"""Controller of a flexible-joint robot whose link dynamics are known (fat2010, sec. 2.A, eqs. 6-13).

Plant in the transmission torque ``tau = K (theta - q)`` (eqs. 3-4)::

    D q'' + C q' + g = tau,       J_t tau'' + B_t tau' + tau = u - h,
    J_t = J K^-1, B_t = B K^-1,   h = J q'' + B q'.

With ``e = q - q_d``, ``s = e' + Lambda e`` and ``v = q_d' - Lambda e`` the desired transmission torque is

    tau_d = g + D v' + C v - K_d s,      v' = q_d'' - Lambda e'      (6)

which gives ``D s' + C s + K_d s = tau - tau_d``. The reference model (7) is realised as

    J_r tau_r'' + B_r tau_r' + K_r tau_r = K_r tau_d                (7, reduced form)

(the chapter's (7) has the input K_r tau_dd, tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d''), which needs
q'' and q'''; the FAT controller implements it, ``repro.controllers.fat``, papers/fat2010/NOTES.md sec. 2a;
this baseline keeps the reduced form). In state space,
``x_p = [tau, tau']``, ``x_m = [tau_r, tau_r']``::

    x_p' = A_p x_p + B_p (u - h),     x_m' = A_m x_m + B_m tau_d            (8)-(9)
    A_p = [[0, I], [-J_t^-1, -J_t^-1 B_t]],  B_p = [0; J_t^-1]
    A_m = [[0, I], [-J_r^-1 K_r, -J_r^-1 B_r]], B_m = [0; J_r^-1 K_r]

and the control (10) ``u = Theta x_p + Psi tau_d + h`` with the model-matching conditions
``A_m = A_p + B_p Theta``, ``B_m = B_p Psi`` gives ``e_m' = A_m e_m`` (12), ``e_m = x_p - x_m``.
Here h is computed from the known model with q'' = D^-1 (tau - C q' - g) (no acceleration measured).

The joint-space desired motion comes from the end-point trajectory by inverse kinematics (elbow-up
branch ``q2 > 0``, the branch of the initial configuration of sec. 3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from repro.controllers.base import ContinuousLaw, ControlOutput


def diag_gain(name: str, values: Any, size: int) -> np.ndarray:
    """A positive diagonal gain from ``size`` entries (or one scalar); ValueError names ``controller.<name>``."""
    try:
        g = np.array(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"controller.{name} must be numbers, got {values!r}") from None
    if g.ndim == 0:
        g = np.full(size, float(g))
    if g.shape != (size,) or not np.all(np.isfinite(g)) or np.any(g <= 0):
        raise ValueError(f"controller.{name} needs {size} finite positive diagonal entries, got "
                         f"{np.atleast_1d(g).tolist()}")
    return np.diag(g)


def positive(name: str, value: Any, allow_zero: bool = False) -> float:
    """A finite positive scalar gain; ValueError names ``controller.<name>``."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"controller.{name} must be a number, got {value!r}") from None
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        raise ValueError(f"controller.{name} must be {'>= 0' if allow_zero else '> 0'}, got {value!r}")
    return v


def joint_reference(model: Any, trajectory: Any, t: float, elbow: int = 1
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q_d, q_d', q_d'') of the links from the end-point trajectory (pos, vel, acc) at t
    (``joint_reference_scalars`` as arrays)."""
    q1, q2, w1, w2, a1, a2 = joint_reference_scalars(model, trajectory, t, elbow)
    return np.array([q1, q2]), np.array([w1, w2]), np.array([a1, a2])


def joint_reference_scalars(model: Any, trajectory: Any, t: float, elbow: int = 1
                            ) -> tuple[float, float, float, float, float, float]:
    """(q_d1, q_d2, q_d1', q_d2', q_d1'', q_d2'') of the links from the end-point trajectory at t.

    In scalars for the 2-link arm (a per-evaluation route of the controllers): ``q_d`` by the closed-form
    inverse kinematics of ``model.inverse_kinematics`` (the same branch, wrap and reach check),
    ``q_d' = J^-1 x_d'`` and ``q_d'' = J^-1 (x_d'' - J' q_d')`` by Cramer's rule with the end-point Jacobian
    ``J = [[-l1 s1 - l2 s12, -l2 s12], [l1 c1 + l2 c12, l2 c12]]`` (``model.jacobian``)."""
    pos, vel, acc = trajectory(t)
    x, y = np.asarray(pos, dtype=float).tolist()
    vx, vy = np.asarray(vel, dtype=float).tolist()
    ax, ay = np.asarray(acc, dtype=float).tolist()
    if elbow not in (1, -1):
        raise ValueError(f"elbow must be +1 or -1, got {elbow!r}")
    l1, l2 = float(model.l1), float(model.l2)
    r2 = x * x + y * y
    c2 = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    if not math.isfinite(c2) or abs(c2) > 1.0 + 1e-12:
        raise ValueError(f"end point ({x}, {y}) is out of reach (|r| = {math.sqrt(r2):.6g} m, "
                         f"reach [{abs(l1 - l2):.6g}, {l1 + l2:.6g}] m)")
    q2 = elbow * math.acos(min(1.0, max(-1.0, c2)))
    q1 = math.atan2(y, x) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
    q1 = (q1 + math.pi) % (2.0 * math.pi) - math.pi
    b = q1 + q2
    s1, c1, s12, c12 = math.sin(q1), math.cos(q1), math.sin(b), math.cos(b)
    j11, j12, j21, j22 = -l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12
    det = j11 * j22 - j12 * j21
    w1, w2 = (j22 * vx - j12 * vy) / det, (j11 * vy - j21 * vx) / det
    wa, wb = w1, w1 + w2
    # J' q_d' (the velocity-product term of the end-point acceleration)
    rx = ax + l1 * c1 * wa * wa + l2 * c12 * wb * wb
    ry = ay + l1 * s1 * wa * wa + l2 * s12 * wb * wb
    return q1, q2, w1, w2, (j22 * rx - j12 * ry) / det, (j11 * ry - j21 * rx) / det


def joint_reference_rates(model: Any, trajectory: Any, t: float, elbow: int = 1, dt: float = 1.0e-3,
                          acc: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(q_d''', q_d'''') of the links: central differences of q_d'' from ``joint_reference`` with step
    ``dt`` [s] (truncation error O(dt^2), about 1e-7 relative for the 10 s circle of fat2010). ``acc``:
    q_d''(t) if the caller has it already.

    Used only by the tau_d derivative terms of the full reference model (7) of fat2010
    (``joint_reference_rates_scalars`` as arrays).
    """
    a0 = None if acc is None else tuple(np.asarray(acc, dtype=float).tolist())
    j1, j2, k1, k2 = joint_reference_rates_scalars(model, trajectory, t, elbow, dt, a0)
    return np.array([j1, j2]), np.array([k1, k2])


def joint_reference_rates_scalars(model: Any, trajectory: Any, t: float, elbow: int = 1, dt: float = 1.0e-3,
                                  acc: tuple[float, float] | None = None) -> tuple[float, float, float, float]:
    """(q_d1''', q_d2''', q_d1'''', q_d2'''') of ``joint_reference_rates`` in scalars."""
    am1, am2 = joint_reference_scalars(model, trajectory, t - dt, elbow)[4:]
    a01, a02 = joint_reference_scalars(model, trajectory, t, elbow)[4:] if acc is None else acc
    ap1, ap2 = joint_reference_scalars(model, trajectory, t + dt, elbow)[4:]
    h2 = dt**2
    return ((ap1 - am1) / (2.0 * dt), (ap2 - am2) / (2.0 * dt),
            (ap1 - 2.0 * a01 + am1) / h2, (ap2 - 2.0 * a02 + am2) / h2)


def matching_matrices(J: np.ndarray, B: np.ndarray, K: np.ndarray, J_r: np.ndarray, B_r: np.ndarray,
                      K_r: np.ndarray) -> dict[str, np.ndarray]:
    """A_p, B_p, A_m, B_m, Theta, Psi of eqs. (8)-(10) (model matching A_m = A_p + B_p Theta,
    B_m = B_p Psi)."""
    n = J.shape[0]
    I, O = np.eye(n), np.zeros((n, n))
    Kinv = np.linalg.inv(K)
    J_t, B_t = J @ Kinv, B @ Kinv
    J_ti = np.linalg.inv(J_t)
    J_ri = np.linalg.inv(J_r)
    A_p = np.block([[O, I], [-J_ti, -J_ti @ B_t]])
    B_p = np.vstack([O, J_ti])
    A_m = np.block([[O, I], [-J_ri @ K_r, -J_ri @ B_r]])
    B_m = np.vstack([O, J_ri @ K_r])
    Theta = J_t @ (A_m - A_p)[n:, :]
    Psi = J_t @ B_m[n:, :]
    return {"A_p": A_p, "B_p": B_p, "A_m": A_m, "B_m": B_m, "Theta": Theta, "Psi": Psi,
            "J_t": J_t, "B_t": B_t}


@dataclass(frozen=True)
class KnownRobot(ContinuousLaw):
    """Sec. 2.A controller (eqs. 6-13) for the flexible-joint arm with known D, C, g.

    Parameters
    ----------
    model
        ``Planar2FlexibleJoint`` (q = [q1, q2, theta1, theta2]); its D, C, g, J, B, K are used exactly.
    trajectory
        End-point ``t -> (pos, vel, acc)``.
    Lambda
        [1/s] diagonal of Lambda in ``s = e' + Lambda e``.
    K_d
        [N m s/rad] diagonal of K_d in (6).
    omega_r, zeta_r
        Reference model (7): ``J_r = I``, ``B_r = 2 zeta_r omega_r I``, ``K_r = omega_r^2 I``.
    elbow
        Inverse-kinematics branch (+1: q2 > 0).
    """

    model: Any
    trajectory: Any
    Lambda: Any = (5.0, 5.0)
    K_d: Any = (5.0, 5.0)
    omega_r: float = 150.0
    zeta_r: float = 1.0
    elbow: int = 1
    _lam: np.ndarray = field(init=False, repr=False)
    _kd: np.ndarray = field(init=False, repr=False)
    _mm: dict = field(init=False, repr=False)
    _L: np.ndarray = field(init=False, repr=False)  # (6, 12), see evaluate
    _scalar_gains: tuple = field(init=False, repr=False)  # diagonals of Lambda, K_d and the model's K, J, B

    n_z = 4  # tau_r, tau_r'

    def __post_init__(self) -> None:
        object.__setattr__(self, "_lam", diag_gain("Lambda", self.Lambda, 2))
        object.__setattr__(self, "_kd", diag_gain("K_d", self.K_d, 2))
        w = positive("omega_r", self.omega_r)
        zt = positive("zeta_r", self.zeta_r)
        if self.elbow not in (1, -1):
            raise ValueError(f"controller.elbow must be +1 or -1, got {self.elbow!r}")
        m = self.model
        object.__setattr__(self, "_mm", matching_matrices(
            np.diag(m.J), np.diag(m.B), np.diag(m.K), np.eye(2), 2.0 * zt * w * np.eye(2), w * w * np.eye(2)))
        mm = self._mm
        L = np.zeros((6, 12))
        L[:2, :4], L[:2, 8:10], L[:2, 10:] = mm["Theta"], mm["Psi"], np.eye(2)
        L[2:, 4:8], L[2:, 8:10] = mm["A_m"], mm["B_m"]
        object.__setattr__(self, "_L", L)
        object.__setattr__(self, "_scalar_gains", (
            tuple(np.diag(self._lam).tolist()), tuple(np.diag(self._kd).tolist()),
            *(tuple(float(v) for v in getattr(m, nm)) for nm in ("K", "J", "B"))))

    # --- shared pieces -------------------------------------------------------------------------
    def errors(self, t: float, q: np.ndarray, qd: np.ndarray) -> dict[str, np.ndarray]:
        """Desired link motion, e, e', s, v, v' at t (links only)."""
        q_d, qd_d, qdd_d = joint_reference(self.model, self.trajectory, t, self.elbow)
        e = q[:2] - q_d
        ed = qd[:2] - qd_d
        s = ed + self._lam @ e
        v = qd_d - self._lam @ e
        vd = qdd_d - self._lam @ ed
        return {"q_d": q_d, "qd_d": qd_d, "e": e, "ed": ed, "s": s, "v": v, "vd": vd}

    def transmission(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """tau = K (theta - q), tau' = K (theta' - q')."""
        K = np.asarray(self.model.K)
        return K * (q[2:4] - q[:2]), K * (qd[2:4] - qd[:2])

    def tau_desired(self, t: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Eq. (6) with the true D, C, g."""
        m = self.model
        er = self.errors(t, q, qd)
        D = m.link_mass_matrix(q[1])
        C = m.link_coriolis(q[:2], qd[:2])
        return m.gravity(q[:2]) + D @ er["vd"] + C @ er["v"] - self._kd @ er["s"]

    def true_h(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """h = J q'' + B q' with q'' = D^-1 (tau - C q' - g) from the model and the measured tau."""
        m = self.model
        tau, _ = self.transmission(q, qd)
        qdd = np.linalg.solve(m.link_mass_matrix(q[1]),
                              tau - m.link_coriolis(q[:2], qd[:2]) @ qd[:2] - m.gravity(q[:2]))
        return np.asarray(m.J) * qdd + np.asarray(m.B) * qd[:2]

    # --- the controller protocol ---------------------------------------------------------------
    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """tau_r(t0) = tau_d(t0), tau_r'(t0) = 0 (as sec. 3)."""
        return np.concatenate([self.tau_desired(t0, np.asarray(q0, float), np.asarray(qd0, float)),
                               np.zeros(2)])

    def _solve(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, Any]:
        tau_d = self.tau_desired(t, q, qd)
        tau, taud = self.transmission(q, qd)
        x_p = np.concatenate([tau, taud])
        mm = self._mm
        u = mm["Theta"] @ x_p + mm["Psi"] @ tau_d + self.true_h(q, qd)
        z_dot = mm["A_m"] @ z[:4] + mm["B_m"] @ tau_d
        return {"u": u, "z_dot": z_dot, "tau_d": tau_d, "tau": tau}

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """Control (10) and the reference-model derivative (9), in scalars for the two links: the same
        equations as ``_solve`` (the general route, used by ``signals``), equal to rounding
        (tests/controllers/test_known_robot.py). ``[u, x_m'] = L [x_p, x_m, tau_d, h]`` with
        ``L = [[Theta, 0, Psi, I], [0, A_m, B_m, 0]]``."""
        q1, q2, th1, th2 = np.asarray(q, dtype=float).tolist()
        w1, w2, om1, om2 = np.asarray(qd, dtype=float).tolist()
        m = self.model
        (D11, D12), (D21, D22) = m.link_mass_matrix(q2).tolist()
        (C11, C12), (C21, C22) = m.link_coriolis((q1, q2), (w1, w2)).tolist()
        g1, g2 = m.gravity((q1, q2)).tolist()
        r1, r2, rv1, rv2, ra1, ra2 = joint_reference_scalars(m, self.trajectory, t, self.elbow)
        (l1, l2), (k1, k2), (K1, K2), (J1, J2), (B1, B2) = self._scalar_gains
        e1, e2, f1, f2 = q1 - r1, q2 - r2, w1 - rv1, w2 - rv2  # e, e'
        s1, s2 = f1 + l1 * e1, f2 + l2 * e2
        v1, v2 = rv1 - l1 * e1, rv2 - l2 * e2
        a1, a2 = ra1 - l1 * f1, ra2 - l2 * f2  # v'
        td1 = g1 + (D11 * a1 + D12 * a2) + (C11 * v1 + C12 * v2) - k1 * s1  # (6)
        td2 = g2 + (D21 * a1 + D22 * a2) + (C21 * v1 + C22 * v2) - k2 * s2
        tau1, tau2 = K1 * (th1 - q1), K2 * (th2 - q2)
        p1 = tau1 - (C11 * w1 + C12 * w2) - g1  # q'' = D^-1 (tau - C q' - g), h = J q'' + B q'
        p2 = tau2 - (C21 * w1 + C22 * w2) - g2
        det = D11 * D22 - D12 * D21
        h1 = J1 * ((D22 * p1 - D12 * p2) / det) + B1 * w1
        h2 = J2 * ((D11 * p2 - D21 * p1) / det) + B2 * w2
        x_m = np.asarray(z, dtype=float)[:4].tolist()
        Y = self._L @ np.array([tau1, tau2, K1 * (om1 - w1), K2 * (om2 - w2)] + x_m + [td1, td2, h1, h2])
        return ControlOutput(Y[:2], Y[2:])

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """Desired link angles, s, tau_d, tau_r, and every element of D, C, g, h: the values the controller
        uses (``<name>_hat``, here the model's own) next to the true ones (``<name>``), the columns the
        adaptive controller logs, so the paper's figures 5-8 draw for this baseline too."""
        q, qd = np.asarray(q, float), np.asarray(qd, float)
        er = self.errors(t, q, qd)
        out = self._solve(t, q, qd, np.asarray(z, float))
        m = self.model
        used = {"D": m.link_mass_matrix(q[1]), "C": m.link_coriolis(q[:2], qd[:2]), "g": m.gravity(q[:2]),
                "h": self.true_h(q, qd)}
        qdd = m.accelerations(q, qd, out["u"])
        true = dict(used, h=np.asarray(m.J) * qdd[:2] + np.asarray(m.B) * qd[:2])
        sig: dict[str, float] = {}
        for nm in ("D", "C"):
            for i in range(2):
                for j in range(2):
                    sig[f"{nm}{i + 1}{j + 1}_hat"] = float(used[nm][i, j])
                    sig[f"{nm}{i + 1}{j + 1}"] = float(true[nm][i, j])
        for nm in ("g", "h"):
            for i in range(2):
                sig[f"{nm}{i + 1}_hat"] = float(used[nm][i])
                sig[f"{nm}{i + 1}"] = float(true[nm][i])
        for i in range(2):
            sig[f"q{i + 1}_d"] = float(er["q_d"][i])
            sig[f"s{i + 1}"] = float(er["s"][i])
            sig[f"tau_d{i + 1}"] = float(out["tau_d"][i])
            sig[f"tau_r{i + 1}"] = float(z[i])
        return sig

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Links on the desired motion, motors deflected by K^-1 g(q_d) (the static deflection)."""
        return joint_desired_state(self.model, self.trajectory, t, self.elbow)


def joint_desired_state(model: Any, trajectory: Any, t: float, elbow: int) -> tuple[np.ndarray, np.ndarray]:
    """(q, q') of the flexible-joint arm on the desired motion: links on the inverse kinematics of the
    end-point path, motors ahead by the static deflection K^-1 g(q_d)."""
    q_d, qd_d, _ = joint_reference(model, trajectory, t, elbow)
    th = q_d + model.gravity(q_d) / np.asarray(model.K)
    return np.concatenate([q_d, th]), np.concatenate([qd_d, qd_d])
