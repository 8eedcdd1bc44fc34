"""The flexible XY-table (Heeren's TT-manipulator) of Veldpaus (1996), eqs. (1)-(4), App. A-B.

Two parallel slideways in X, a distance d apart, carry a transverse in Y. Motor 1 drives the right end of
the transverse through a belt wheel and, through a torsionally flexible spindle, the belt wheel of the
left end. Motor 2 drives the end-effector along the transverse. The Lagrangian below is the
reconstruction written out in ``papers/veldpaus1996/NOTES.md`` secs. 1-2 (the scan lost Appendix A).

Kinematics (``kinematics``)
---------------------------
``rigid`` (default): the transverse is a rigid bar pivoted on the left slide at (x_L, -d/2) and sliding
through the right slide's pivot at (x_R, d/2), so tan(theta) = rho = (x_R - x_L)/d; the end-effector is
at distance s = d/2 + r phi2 from the left pivot along the bar: x = x_L + s sin(theta),
y = -d/2 + s cos(theta).
``sheared``: the small-rotation reading of the first pass: y = r phi2 whatever the rotation, and the
transverse's points move in X linearly in their position along it (exact to first order in rho).

Coordinates
-----------
motor coordinates  q = [phi1, phi2, phi3] [rad]: belt wheel of motor 1 (right), belt wheel of motor 2,
                   belt wheel at the left end of the spindle;
end-effector       p = [x, y, rho]: end-effector position x, y [m] (origin at the centre of the desired
coordinates        circle, the middle of the transverse at rest) and rho = r (phi1 - phi3) / d [-], the
                   paper's p3* (App. B), proportional to the spindle torsion; rho = tan(theta) for the
                   rigid transverse (theta its rotation), rho = theta for the sheared one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from repro.models.base import MechanicalModel, require_positive
from repro.models.float_solve import solve3
from repro.models.last_call import last_call

_H = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
KINEMATICS = ("rigid", "sheared")


@dataclass(frozen=True)
class XYTable(MechanicalModel):
    """Lagrangian model of the flexible TT-manipulator (Table 1 of Veldpaus 1996).

    ``M(q) q'' + C(q, q') q' + K q + w(q') = H u`` (eq. 1) with ``K = k r^2 [[1,0,-1],[0,0,0],[-1,0,1]]``
    and ``H = [[1,0],[0,1],[0,0]]`` (motor torques on phi1 and phi2).
    """

    m_s: float = 2.3  # [kg] mass of each of the two slides (one per slideway)
    m_t: float = 8.5  # [kg] mass of the transverse (a uniform bar)
    m_e: float = 2.3  # [kg] mass of the end-effector
    l: float = 1.25  # [m] length of the transverse
    d: float = 1.00  # [m] distance between the slideways
    r: float = 0.01  # [m] radius of the belt wheels
    J1: float = 0.0022  # [kg m^2] inertia of motor 1 with its belt wheel (on phi1)
    J2: float = 0.000158  # [kg m^2] inertia of motor 2 with its belt wheel (on phi2)
    k: float = 0.46  # [N/m] spindle stiffness seen at the belt-wheel rims: torque k r^2 (phi1 - phi3)
    w: tuple[float, float, float] = (30.0, 9.0, 20.0)  # [N] Coulomb friction forces at the rims
    friction_smoothing: float = 0.05  # [m/s] tanh smoothing velocity of sign(); 0 = exact sign
    kinematics: str = "rigid"  # "rigid" (a rigid transverse) or "sheared" (y = r phi2, first order)
    com_ratio: float = 1.0  # [-] App. D's lambda: the transverse's centre of mass lambda d/2 from the left end
    n: int = field(default=3, init=False)
    m: int = field(default=2, init=False)
    _K: np.ndarray = field(init=False, repr=False, compare=False)  # stiffness_matrix()
    _rim_w: np.ndarray = field(init=False, repr=False, compare=False)  # r w, friction torque levels
    _D: np.ndarray = field(init=False, repr=False, compare=False)  # the rigid transverse's D (constant)

    def __post_init__(self) -> None:
        for name in ("m_s", "m_t", "m_e", "l", "d", "r", "J1", "J2", "com_ratio"):
            require_positive(f"model.{name}", float(getattr(self, name)))
        require_positive("model.k", float(self.k), allow_zero=True)
        require_positive("model.friction_smoothing", float(self.friction_smoothing), allow_zero=True)
        if len(self.w) != 3:
            raise ValueError(f"model.w must have 3 entries (one per coordinate), got {list(self.w)}")
        for i, wi in enumerate(self.w):
            require_positive(f"model.w[{i}]", float(wi), allow_zero=True)
        object.__setattr__(self, "w", tuple(float(wi) for wi in self.w))
        if self.kinematics not in KINEMATICS:
            raise ValueError(f"model.kinematics must be one of {list(KINEMATICS)}, got {self.kinematics!r}")
        object.__setattr__(self, "_K", self.k * self.r**2 * np.array([[1.0, 0.0, -1.0], [0.0, 0.0, 0.0],
                                                                      [-1.0, 0.0, 1.0]]))
        object.__setattr__(self, "_rim_w", self.r * np.asarray(self.w))
        r2 = self.r**2
        object.__setattr__(self, "_D", np.diag([self.J1 + r2 * self.m_s, self.J2, r2 * self.m_s]))

    @property
    def is_rigid(self) -> bool:
        """True for the rigid transverse, False for the sheared one."""
        return self.kinematics == "rigid"

    # --- geometry -------------------------------------------------------------------------------
    def _rho(self, q: np.ndarray) -> float:
        """rho = (x_R - x_L)/d = r (phi1 - phi3)/d (= tan theta for the rigid transverse)."""
        return self.r * (q[0] - q[2]) / self.d

    def _sheared_row(self, q: np.ndarray) -> np.ndarray:
        """Row J_e with x_e' = J_e q' of the sheared transverse: sigma = 1/2 + y/d, y = r phi2."""
        sigma = 0.5 + self.r * q[1] / self.d
        return self.r * np.array([sigma, self._rho(q), 1.0 - sigma])

    @last_call
    def _rigid_parts(self, q: np.ndarray) -> tuple[np.ndarray, ...]:
        """The rigid transverse's kinetic energy T = 1/2 q'^T D q' + 1/2 v^T N v, v = B q' = [x_L', s', theta'].

        Returns (D, B, N, B^T N, dB/dtheta, dN/dtheta, dN/ds) (NOTES sec. 1): theta = atan(rho),
        s = d/2 + r phi2, the transverse's centre of mass at a = lambda d/2 from the left pivot, its inertia m_t l^2/12 about it.
        Kept for the last q (M and dM/dq share them).
        """
        r, d = self.r, self.d
        th = np.arctan(self._rho(q))
        c, sn = np.cos(th), np.sin(th)
        s = 0.5 * d + r * q[1]
        a = 0.5 * d * self.com_ratio
        B = np.array([[0.0, 0.0, r], [0.0, r, 0.0], [c**2 * r / d, 0.0, -c**2 * r / d]])
        dB = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [-2.0 * c * sn * r / d, 0.0, 2.0 * c * sn * r / d]])
        # N = m_t [[1, 0, a c], [0, 0, 0], [a c, 0, a^2 + l^2/12]]
        #     + m_e [[1, sn, s c], [sn, 1, 0], [s c, 0, s^2]]
        # and its derivatives, entry by entry (the same products and sums as the matrix expressions)
        mt, me = self.m_t, self.m_e
        n02 = mt * (a * c) + me * (s * c)
        n12 = me * sn
        n22 = mt * (a**2 + self.l**2 / 12.0) + me * s**2
        N = np.array([[mt + me, n12, n02], [n12, me, 0.0], [n02, 0.0, n22]])
        t02 = mt * (-a * sn) + me * (-s * sn)
        dN_th = np.array([[0.0, me * c, t02], [me * c, 0.0, 0.0], [t02, 0.0, 0.0]])
        dN_s = np.array([[0.0, 0.0, me * c], [0.0, 0.0, 0.0], [me * c, 0.0, me * (2.0 * s)]])
        return self._D, B, N, B.T @ N, dB, dN_th, dN_s

    def _phi2_terms(self, y: float, rho: float) -> tuple[float, float, float]:
        """r phi2 = g(y, rho) and its partials (g_y, g_rho): g = (y + d/2) sqrt(1 + rho^2) - d/2 for the
        rigid transverse (s = (y + d/2) s*, s* = sqrt(1 + rho^2), App. D), g = y for the sheared one."""
        if not self.is_rigid:
            return y, 1.0, 0.0
        S = np.sqrt(1.0 + rho**2)
        return (y + 0.5 * self.d) * S - 0.5 * self.d, S, (y + 0.5 * self.d) * rho / S

    output_names = ("x", "y")  # names of the entries of output(q)

    def signals(self, q: np.ndarray, qd: np.ndarray) -> dict[str, float]:
        """Named quantities worth logging: the transverse's rotation theta [rad] (atan rho for the rigid
        transverse, rho for the sheared one), its rate, and the end-effector's velocity."""
        p = self.to_end_effector(q)
        pd = self.end_effector_velocity(q, qd)
        if self.is_rigid:
            theta, theta_dot = np.arctan(p[2]), pd[2] / (1.0 + p[2] ** 2)
        else:
            theta, theta_dot = p[2], pd[2]
        return {"theta": float(theta), "theta_dot": float(theta_dot), "x_dot": float(pd[0]),
                "y_dot": float(pd[1])}

    def output(self, q: np.ndarray) -> np.ndarray:
        """End-effector position [x, y] [m] (NOTES sec. 1)."""
        return self.to_end_effector(q)[:2]

    # --- the model contract ---------------------------------------------------------------------
    @last_call
    def coriolis_matrix(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """C(q, q') from the Christoffel symbols of M (``MechanicalModel``), kept for the last (q, q')."""
        return super().coriolis_matrix(q, qd)

    @last_call
    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q) (App. A, rebuilt: NOTES sec. 1), kept for the last q."""
        if self.is_rigid:
            D, B, _, BtN, _, _, _ = self._rigid_parts(q)
            return D + BtN @ B
        r2 = self.r**2
        beta = self.l**2 / (12.0 * self.d**2)
        right = 0.5 * self.com_ratio  # x_c = x_L + (lambda/2)(x_R - x_L): the right end's share
        left = 1.0 - right
        mt = self.m_t * r2 * np.array([[right**2 + beta, 0.0, right * left - beta], [0.0, 0.0, 0.0],
                                       [right * left - beta, 0.0, left**2 + beta]])
        je = self._sheared_row(q)
        M = np.diag([self.J1 + r2 * self.m_s, self.J2 + r2 * self.m_e, r2 * self.m_s]) + mt
        return M + self.m_e * np.outer(je, je)

    @last_call
    def mass_matrix_derivatives(self, q: np.ndarray) -> np.ndarray:
        """dM/dq_k, shape (3, 3, 3), in closed form, kept for the last q."""
        if self.is_rigid:
            _, B, N, BtN, dB, dN_th, dN_s = self._rigid_parts(q)
            dM_th = dB.T @ N @ B + BtN @ dB + B.T @ dN_th @ B
            dM_s = B.T @ dN_s @ B
            dth = self.r / (self.d * (1.0 + self._rho(q) ** 2))  # d theta / d phi1 = -d theta / d phi3
            return np.array([dth * dM_th, self.r * dM_s, -dth * dM_th])
        je = self._sheared_row(q)
        c = self.r**2 / self.d
        dje = np.array([[0.0, c, 0.0], [c, 0.0, -c], [0.0, -c, 0.0]])
        return self.m_e * (np.einsum("ki,j->kij", dje, je) + np.einsum("i,kj->kij", je, dje))

    def dynamics_floats(self, q: Sequence[float], qd: Sequence[float], w: Sequence[float]
                        ) -> tuple[list[list[float]], list[float], list[float]]:
        """(M(q), C(q, q') w, forces(q, q')) in closed form on floats (the float routes of the loop and of
        the CRCTC law), with the Christoffel C of ``coriolis_matrix``; equal to the array terms to
        rounding (tested).

        C w = 1/2 [M' w + (sum_j w_j dM/dq_j) q' - (w^T dM/dq_i q')_i] (``christoffel_coriolis``), and M
        depends on q only through two coordinates, which gives each of the three terms from two
        matrices. Rigid transverse (``_rigid_parts``): theta = atan(rho) and s = d/2 + r phi2, with
        dM/dphi1 = -dM/dphi3 = b P, dM/dphi2 = r Q, P = dM/dtheta, Q = dM/ds, b = r cos^2(theta)/d
        (= d theta/d phi1 and the weight of theta' in v = B q'); M = D + B^T N B entry by entry,
        M[0, 1] = 0. Sheared transverse: M = M_0 + m_e J_e^T J_e with J_e linear in q, dJ_e/dq = E
        symmetric, so that C w = m_e J_e^T (q'^T E w).
        """
        r, d = self.r, self.d
        q0, q1, q2 = q[0], q[1], q[2]
        v0, v1, v2 = qd[0], qd[1], qd[2]
        w0, w1, w2 = w[0], w[1], w[2]
        rho = r * (q0 - q2) / d
        r2 = r * r
        mt, me = self.m_t, self.m_e
        if self.is_rigid:
            S2 = 1.0 + rho * rho
            S = math.sqrt(S2)
            c, sn = 1.0 / S, rho / S
            s = 0.5 * d + r * q1
            a = 0.5 * d * self.com_ratio
            b = r / (d * S2)
            mass = mt * a + me * s
            n02 = mass * c
            n22 = mt * (a * a + self.l**2 / 12.0) + me * s * s
            t02 = -mass * sn  # d n02 / d theta
            bb = b * b
            m02 = r * b * n02 - bb * n22
            m12 = r2 * me * sn
            M = [[self.J1 + r2 * self.m_s + bb * n22, 0.0, m02],
                 [0.0, self.J2 + r2 * me, m12],
                 [m02, m12, r2 * self.m_s + r2 * (mt + me) - 2.0 * r * b * n02 + bb * n22]]
            # P = dM/dtheta (db/dtheta = -2 b rho, d sin/dtheta = cos) with P[0, 1] = P[1, 1] = 0, and
            # Q = dM/ds, whose row and column 1 vanish
            p_b = r * b * (t02 - 2.0 * rho * n02)
            p_n = 4.0 * bb * rho * n22
            P00, P02, P12, P22 = -p_n, p_b + p_n, r2 * me * c, -2.0 * p_b - p_n
            q_n = 2.0 * bb * me * s
            q_b = r * b * me * c
            Q00, Q02, Q22 = q_n, q_b - q_n, q_n - 2.0 * q_b
            th_d, s_d = b * (v0 - v2), r * v1  # theta', s' along q'
            om_th, om_s = b * (w0 - w2), r * w1  # the same weights on w
            Pw = [P00 * w0 + P02 * w2, P12 * w2, P02 * w0 + P12 * w1 + P22 * w2]
            Pv = [P00 * v0 + P02 * v2, P12 * v2, P02 * v0 + P12 * v1 + P22 * v2]
            Qw = [Q00 * w0 + Q02 * w2, 0.0, Q02 * w0 + Q22 * w2]
            Qv = [Q00 * v0 + Q02 * v2, 0.0, Q02 * v0 + Q22 * v2]
            alpha = w0 * Pv[0] + w1 * Pv[1] + w2 * Pv[2]  # w^T P q'
            beta = w0 * Qv[0] + w2 * Qv[2]  # w^T Q q'
            third = [b * alpha, r * beta, -b * alpha]
            Cw = [0.5 * (th_d * Pw[i] + s_d * Qw[i] + om_th * Pv[i] + om_s * Qv[i] - third[i])
                  for i in range(3)]
        else:
            beta_t = self.l**2 / (12.0 * d * d)
            right = 0.5 * self.com_ratio
            left = 1.0 - right
            sigma = 0.5 + r * q1 / d
            je = [r * sigma, r * rho, r * (1.0 - sigma)]
            mtr = mt * r2
            m_rl = mtr * (right * left - beta_t)
            diag = [self.J1 + r2 * self.m_s + mtr * (right * right + beta_t), self.J2 + r2 * me,
                    r2 * self.m_s + mtr * (left * left + beta_t)]
            m_e02 = me * je[0] * je[2] + m_rl
            m_e01, m_e12 = me * je[0] * je[1], me * je[1] * je[2]
            M = [[diag[0] + me * je[0] * je[0], m_e01, m_e02],
                 [m_e01, diag[1] + me * je[1] * je[1], m_e12],
                 [m_e02, m_e12, diag[2] + me * je[2] * je[2]]]
            e = r2 / d  # E = e [[0, 1, 0], [1, 0, -1], [0, -1, 0]]
            vEw = e * (v1 * w0 + (v0 - v2) * w1 - v1 * w2)
            Cw = [me * je[i] * vEw for i in range(3)]
        return M, Cw, self._forces_floats(q0, q2, qd)

    def _forces_floats(self, q0: float, q2: float, qd: Sequence[float]) -> list[float]:
        """``forces`` on floats: k r^2 (phi1 - phi3) on phi1 and phi3, r w_i sign(r phi_i')."""
        r, v_s = self.r, self.friction_smoothing
        spring = self.k * r * r * (q0 - q2)
        if v_s > 0:
            fr = [r * wi * math.tanh(r * vi / v_s) for wi, vi in zip(self.w, qd)]
        else:
            fr = [r * wi * float((vi > 0) - (vi < 0)) for wi, vi in zip(self.w, qd)]
        return [spring + fr[0], fr[1], fr[2] - spring]

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics q'' = M^-1 (H u - C q' - forces) (eq. 1), on floats (``accelerations_floats``;
        equal to the generic ``MechanicalModel.accelerations`` to rounding, tested)."""
        return np.array(self.accelerations_floats(np.asarray(q, dtype=float).tolist(),
                                                  np.asarray(qd, dtype=float).tolist(),
                                                  np.asarray(u, dtype=float).tolist()))

    def accelerations_floats(self, q: list[float], qd: list[float], u: list[float]) -> list[float]:
        """q'' from M(q), C(q, q') q' and the forces of ``dynamics_floats`` by a 3x3 solve, on floats
        (the closed loop's float route); H u = [u1, u2, 0]."""
        M, Cv, f = self.dynamics_floats(q, qd, qd)
        return solve3(M, [u[0] - Cv[0] - f[0], u[1] - Cv[1] - f[1], -Cv[2] - f[2]])

    def stiffness_matrix(self) -> np.ndarray:
        """K = k r^2 [[1,0,-1],[0,0,0],[-1,0,1]] [N m/rad] (eq. 27; k in N/m at the rims)."""
        return self._K.copy()

    def friction(self, qd: np.ndarray) -> np.ndarray:
        """Coulomb friction torques r w_i sign(r phi_i') [N m] (Table 1's w1, w2, w3 as rim forces)."""
        v = self.r * np.asarray(qd, dtype=float)
        s = np.tanh(v / self.friction_smoothing) if self.friction_smoothing > 0 else np.sign(v)
        return self._rim_w * s

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Everything but the inputs: K q + w(q') [N m]."""
        return self._K @ np.asarray(q, dtype=float) + self.friction(qd)

    def input_matrix(self, q: np.ndarray) -> np.ndarray:
        """H (3 x 2): motor 1 on phi1, motor 2 on phi2; phi3 is not actuated."""
        return _H.copy()

    def potential_energy(self, q: np.ndarray) -> float:
        """Spindle energy 1/2 k r^2 (phi1 - phi3)^2 [J]."""
        q = np.asarray(q, dtype=float)
        return 0.5 * self.k * self.r**2 * float((q[0] - q[2]) ** 2)

    # --- end-effector coordinates p = [x, y, rho] (eq. 3, App. B; NOTES sec. 2) --------------------
    rigid: tuple[int, ...] = field(default=(0, 1), init=False)  # indices of the rigid coordinates in p
    flexible: tuple[int, ...] = field(default=(2,), init=False)  # index of the flexible coordinate
    unactuated: tuple[int, ...] = field(default=(2,), init=False)  # rows of H that are zero

    def to_end_effector(self, q: np.ndarray) -> np.ndarray:
        """p = psi^-1(q) = [x, y, rho]: rho = r (phi1 - phi3)/d, y from r phi2 = g(y, rho),
        x = x_L + rho (y + d/2)."""
        q = np.asarray(q, dtype=float)
        rho = self._rho(q)
        if self.is_rigid:
            y = (0.5 * self.d + self.r * q[1]) / np.sqrt(1.0 + rho**2) - 0.5 * self.d
        else:
            y = self.r * q[1]
        return np.array([self.r * q[2] + rho * (y + 0.5 * self.d), y, rho])

    def from_end_effector(self, p: np.ndarray) -> np.ndarray:
        """q = psi(p) (eq. 3): x_R = x + rho (d/2 - y), r phi2 = g(y, rho), x_L = x - rho (y + d/2)."""
        x, y, rho = np.asarray(p, dtype=float)
        g, _, _ = self._phi2_terms(y, rho)
        return np.array([x + rho * (0.5 * self.d - y), g, x - rho * (y + 0.5 * self.d)]) / self.r

    def psi_jacobian(self, p: np.ndarray) -> np.ndarray:
        """Psi = d psi / d p (eq. 3), so that q' = Psi p'."""
        _, y, rho = np.asarray(p, dtype=float)
        _, g_y, g_rho = self._phi2_terms(y, rho)
        return np.array([[1.0, -rho, 0.5 * self.d - y], [0.0, g_y, g_rho],
                         [1.0, -rho, -0.5 * self.d - y]]) / self.r

    def psi_jacobian_rate(self, p: np.ndarray, pd: np.ndarray) -> np.ndarray:
        """Psi' = d/dt Psi along p' (enters C* of eq. 4)."""
        _, y, rho = np.asarray(p, dtype=float)
        _, yd, rhod = np.asarray(pd, dtype=float)
        row = np.zeros(3)
        if self.is_rigid:
            S = np.sqrt(1.0 + rho**2)
            row[1:] = [rho * rhod / S, yd * rho / S + (y + 0.5 * self.d) * rhod / S**3]
        return np.array([[0.0, -rhod, -yd], row, [0.0, -rhod, -yd]]) / self.r

    def unactuated_row(self, p: Sequence[float], pd: Sequence[float]) -> tuple[list[float], float]:
        """The phi3 row of M q'' + C q' + K q + w(q') at q = psi(p), q' = Psi p' as a . p'' + b (eq. 7's
        unactuated row of A p'' + G p' + K q + w), in closed form on floats.

        phi3 moves the left slide, x_L = x - rho (y + d/2), by r (and, for the rigid transverse, turns
        it by -r cos^2(theta)/d), so the row is d/dt dT/dphi3' - dT/dphi3 + K q + w with
        T = 1/2 q'^T D q' + 1/2 v^T N v, v = [x_L', s', theta'] (``_rigid_parts``):

            r m_s x_L'' + r (N v' + N' v)_0 - b [(N v' + N' v)_2 - 1/2 v^T dN/dtheta v],   b = r cos^2(theta)/d

        (the terms in b' and dv/dphi3 cancel). For the sheared transverse, with the end-effector's
        x_e' = J_e q' = x', the row is (M_0 q'')_3 + m_e r (1 - sigma) x'' (M_0 = M - m_e J_e^T J_e).
        Spring and friction: k r^2 (phi3 - phi1) = -k r d rho, r w3 sign(x_L') (tanh-smoothed).
        """
        _, y, rho = p
        xd, yd, rhod = pd
        r, d = self.r, self.d
        yl = y + 0.5 * d  # the end-effector's y from the left slideway
        xl_d = xd - rho * yd - yl * rhod  # x_L'
        if self.is_rigid:
            mt, me = self.m_t, self.m_e
            S2 = 1.0 + rho * rho
            S = math.sqrt(S2)
            c, sn = 1.0 / S, rho / S  # cos, sin of theta = atan(rho)
            s = yl * S  # the end-effector's distance from the left pivot
            b = r / (d * S2)
            a_c = 0.5 * d * self.com_ratio
            s_d = yd * S + yl * rho * rhod / S
            th_d = rhod / S2
            # v' = J p'' + v0': J = [[1, -rho, -yl], [0, S, yl rho/S], [0, 0, 1/S^2]]
            xl_dd0 = -2.0 * rhod * yd
            s_dd0 = 2.0 * yd * rho * rhod / S + yl * rhod * rhod / (S * S2)
            th_dd0 = -2.0 * rho * rhod * rhod / (S2 * S2)
            n02 = (mt * a_c + me * s) * c
            n22 = mt * (a_c * a_c + self.l**2 / 12.0) + me * s * s
            t02 = -(mt * a_c + me * s) * sn  # dN/dtheta [0, 2]
            col0 = r * self.m_s + r * (mt + me) - b * n02  # the row's weights on x_L'', s'', theta''
            col1 = r * me * sn
            col2 = r * n02 - b * n22
            mec = me * c
            ndv0 = th_d * (mec * s_d + t02 * th_d) + s_d * mec * th_d  # (N' v)_0
            ndv2 = th_d * t02 * xl_d + s_d * (mec * xl_d + 2.0 * me * s * th_d)  # (N' v)_2
            vdv = 2.0 * mec * xl_d * s_d + 2.0 * t02 * xl_d * th_d  # v^T dN/dtheta v
            a = [col0, -col0 * rho + col1 * S, -col0 * yl + col1 * yl * rho / S + col2 / S2]
            bias = (col0 * xl_dd0 + col1 * s_dd0 + col2 * th_dd0 + r * ndv0 - b * ndv2 + 0.5 * b * vdv)
        else:
            beta = self.l**2 / (12.0 * d * d)
            right = 0.5 * self.com_ratio
            left = 1.0 - right
            c_r = self.m_t * r * (right * left - beta)  # M_0[2, 0] / r, on x_R''
            c_l = r * self.m_s + self.m_t * r * (left * left + beta)  # M_0[2, 2] / r, on x_L''
            c_e = self.m_e * r * (0.5 - y / d)  # m_e r (1 - sigma), on x''
            c_rl = c_r + c_l
            a = [c_rl + c_e, -c_rl * rho, c_r * (0.5 * d - y) - c_l * yl]
            bias = -2.0 * c_rl * rhod * yd
        v_s = self.friction_smoothing
        slide = math.tanh(xl_d / v_s) if v_s > 0 else float((xl_d > 0) - (xl_d < 0))
        return a, bias - self.k * r * d * rho + r * self.w[2] * slide

    def end_effector_velocity(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """p' = Psi^-1 q' in closed form: rho' = r (phi1' - phi3')/d, y' = (r phi2' - g_rho rho')/g_y,
        x' = x_L' + rho' (y + d/2) + rho y'."""
        qd = np.asarray(qd, dtype=float)
        _, y, rho = self.to_end_effector(q)
        _, g_y, g_rho = self._phi2_terms(y, rho)
        rhod = self.r * (qd[0] - qd[2]) / self.d
        yd = (self.r * qd[1] - g_rho * rhod) / g_y
        return np.array([self.r * qd[2] + rhod * (y + 0.5 * self.d) + rho * yd, yd, rhod])

    def end_effector_floats(self, q: Sequence[float], qd: Sequence[float]
                            ) -> tuple[list[float], list[float], list[list[float]], list[list[float]]]:
        """(p, p', Psi(p), Psi'(p, p')) at (q, q') on floats (the CRCTC law's float route): the closed
        forms of ``to_end_effector``, ``end_effector_velocity``, ``psi_jacobian`` and
        ``psi_jacobian_rate``, equal to them to rounding (tested)."""
        r, d = self.r, self.d
        h = 0.5 * d
        rho = r * (q[0] - q[2]) / d
        rhod = r * (qd[0] - qd[2]) / d
        if self.is_rigid:
            S = math.sqrt(1.0 + rho * rho)
            yl = (h + r * q[1]) / S  # y + d/2
            g_y, g_rho = S, yl * rho / S
        else:
            yl = r * q[1] + h
            g_y, g_rho = 1.0, 0.0
        y = yl - h
        yd = (r * qd[1] - g_rho * rhod) / g_y
        p = [r * q[2] + rho * yl, y, rho]
        pd = [r * qd[2] + rhod * yl + rho * yd, yd, rhod]
        Psi = [[1.0 / r, -rho / r, (h - y) / r], [0.0, g_y / r, g_rho / r], [1.0 / r, -rho / r, -yl / r]]
        if self.is_rigid:
            row = [0.0, rho * rhod / S / r, (yd * rho / S + yl * rhod / (S * S * S)) / r]
        else:
            row = [0.0, 0.0, 0.0]
        Psi_rate = [[0.0, -rhod / r, -yd / r], row, [0.0, -rhod / r, -yd / r]]
        return p, pd, Psi, Psi_rate
