"""The flexible rotation-translation (RT-) robot of Tenbult (1993), Chapter 3 (eq. 3.1) and Appendix A.

A rotation module turns about a vertical axis; on it a translation module carries the payload along a
horizontal arm. The translation is driven through a stiff transmission (force F on q_s); the rotation module
is driven by a motor through a linear massless torsional spring k (motor torque M on the rotor q_u).

Coordinates
-----------
q = [q_s, q_e, q_u]: q_s [m] horizontal position of the payload on the translation module, measured from the
rotation axis; q_e [rad] rotation angle of the rotation module; q_u [rad] rotation angle of the motor rotor.

Equations of motion (A.11)
--------------------------
``M(q) q'' + C(q, q') q' + B q' + K q = H u``, u = [F, M], with

    M(q) = diag(p1, p1 q_s^2 - 2 p2 q_s + p3, p4),   mu = p1 q_s - p2,
    C(q, q') = [[0, -mu q_e', 0], [mu q_e', mu q_s', 0], [0, 0, 0]]   (Christoffel symbols of M),
    B = diag(b_s, b_e, b_u),   K q = k [0, q_e - q_u, q_u - q_e],   H = [[1, 0], [0, 0], [0, 1]],

and p1 = m_m + m_t + m_l, p2 = m_l l/2 + m_m l, p3 = J_rot + J_m + J_t + J_l + m_l l^2/4 + m_m l^2,
p4 = J_trm (figure 2 and (A.5)).

Geometry of the output (assumption)
-----------------------------------
The inertia entry M_ee = p1 q_s^2 - 2 p2 q_s + p3 = m_t q_s^2 + m_l (q_s - l/2)^2 + m_m (q_s - l)^2 + J's
places the payload / translation module (m_t) at distance q_s from the rotation axis, the centre of the arm
(m_l, length l) at q_s - l/2 and the translation motor (m_m) at q_s - l, all on the line through the axis at
angle q_e (the text: "q_s [m] is the horizontal position of the payload"). The output is therefore the payload
position in the horizontal plane, with the origin on the rotation axis and q_e measured from the x-axis:
``[x, y] = [q_s cos q_e, q_s sin q_e]``. The length l enters only p2, p3 (which are given directly); it is kept
as a field for reference (e.g. the arm's far end at q_s - l).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from repro.models.base import MechanicalModel, require_positive

_H = np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])


@dataclass(frozen=True)
class RTRobot(MechanicalModel):
    """Lagrangian model of the flexible RT-robot of Tenbult (1993), parameter values (3.2).

    ``parameters`` = [p1, p2, p3, p4] enter linearly: ``regressor(q, qd, qr_d, qr_dd) @ parameters
    = M(q) qr_dd + C(q, qd) qr_d`` (the Slotine-Li form; B, k and H are known).
    """

    p1: float = 3.0  # [kg] m_m + m_t + m_l: total translating mass
    p2: float = 3.0  # [kg m] m_l l/2 + m_m l: first moment of the arm and translation motor
    p3: float = 15.0  # [kg m^2] J_rot + J_m + J_t + J_l + m_l l^2/4 + m_m l^2: rotational inertia at q_s = 0
    p4: float = 5.0  # [kg m^2] J_trm: inertia of the motor rotor with its transmission (on q_u)
    b_s: float = 1.0  # [N s/m] viscous damping on q_s
    b_e: float = 1.0  # [N m s/rad] viscous damping on q_e
    b_u: float = 1.0  # [N m s/rad] viscous damping on q_u
    l: float = 2.0  # [m] length of the translation arm (enters p2, p3; kept for the geometry)
    k: float = 10.0  # [N m/rad] torsional stiffness of the motor transmission
    n: int = field(default=3, init=False)
    m: int = field(default=2, init=False)

    output_names = ("x", "y")  # names of the entries of output(q)

    def __post_init__(self) -> None:
        require_positive("model.p1", self.p1)
        require_positive("model.p2", self.p2, allow_zero=True)
        require_positive("model.p3", self.p3)
        require_positive("model.p4", self.p4)
        for name in ("b_s", "b_e", "b_u", "k"):
            require_positive(f"model.{name}", getattr(self, name), allow_zero=True)
        require_positive("model.l", self.l)
        # M_ee = p1 q_s^2 - 2 p2 q_s + p3 > 0 for every q_s  <=>  p1 > 0 and p1 p3 - p2^2 > 0.
        if not float(self.p1) * float(self.p3) - float(self.p2) ** 2 > 0:
            raise ValueError(
                f"model.p3 must satisfy p1 * p3 > p2**2 (so that the rotational inertia "
                f"p1 q_s^2 - 2 p2 q_s + p3 is positive for every q_s), got p1={self.p1!r}, "
                f"p2={self.p2!r}, p3={self.p3!r}")
        for name in ("p1", "p2", "p3", "p4", "b_s", "b_e", "b_u", "l", "k"):
            object.__setattr__(self, name, float(getattr(self, name)))

    # --- parameters -----------------------------------------------------------------------------
    @property
    def parameters(self) -> np.ndarray:
        """The linearly entering inertia parameters p = [p1, p2, p3, p4]."""
        return np.array([self.p1, self.p2, self.p3, self.p4])

    def with_parameters(self, p: np.ndarray) -> RTRobot:
        """A copy with p = [p1, p2, p3, p4] replaced (validated like the constructor)."""
        p = np.asarray(p, dtype=float).reshape(-1)
        if p.shape != (4,):
            raise ValueError(f"model parameters p must have 4 entries [p1, p2, p3, p4], got {p.shape[0]}")
        return dataclasses.replace(self, p1=float(p[0]), p2=float(p[1]), p3=float(p[2]), p4=float(p[3]))

    def _mu(self, q: np.ndarray) -> float:
        """mu = p1 q_s - p2 = 1/2 dM_ee/dq_s [kg m]."""
        return self.p1 * float(q[0]) - self.p2

    # --- the model contract ---------------------------------------------------------------------
    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q) = diag(p1, p1 q_s^2 - 2 p2 q_s + p3, p4) (A.5)."""
        qs = float(np.asarray(q, dtype=float)[0])
        return np.diag([self.p1, self.p1 * qs**2 - 2.0 * self.p2 * qs + self.p3, self.p4])

    def mass_matrix_derivatives(self, q: np.ndarray) -> np.ndarray:
        """dM/dq_k, shape (3, 3, 3): only dM_ee/dq_s = 2 mu is non-zero."""
        dM = np.zeros((3, 3, 3))
        dM[0, 1, 1] = 2.0 * self._mu(np.asarray(q, dtype=float))
        return dM

    def coriolis_closed_form(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """C = [[0, -mu q_e', 0], [mu q_e', mu q_s', 0], [0, 0, 0]] (App. A); equals coriolis_matrix."""
        qd = np.asarray(qd, dtype=float)
        mu = self._mu(np.asarray(q, dtype=float))
        return np.array([[0.0, -mu * qd[1], 0.0], [mu * qd[1], mu * qd[0], 0.0], [0.0, 0.0, 0.0]])

    def damping_matrix(self) -> np.ndarray:
        """B = diag(b_s, b_e, b_u) (A.10)."""
        return np.diag([self.b_s, self.b_e, self.b_u])

    def stiffness_matrix(self) -> np.ndarray:
        """K = k [[0,0,0],[0,1,-1],[0,-1,1]] [N m/rad] (A.8): V = 1/2 q^T K q."""
        return self.k * np.array([[0.0, 0.0, 0.0], [0.0, 1.0, -1.0], [0.0, -1.0, 1.0]])

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Everything but the inputs: B q' + K q = [b_s q_s', b_e q_e' + k (q_e - q_u),
        b_u q_u' - k (q_e - q_u)]."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        return self.damping_matrix() @ qd + self.stiffness_matrix() @ q

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics (A.11) in closed form (M is diagonal; equals the generic
        M^-1 (H u - C q' - B q' - K q), tested):
        q_s'' = (F + mu q_e'^2 - b_s q_s') / p1,
        q_e'' = -(2 mu q_s' q_e' + b_e q_e' + k (q_e - q_u)) / M_ee,
        q_u'' = (M - b_u q_u' + k (q_e - q_u)) / p4."""
        return np.array(self.accelerations_floats(np.asarray(q, dtype=float)[:3].tolist(),
                                                  np.asarray(qd, dtype=float)[:3].tolist(),
                                                  np.asarray(u, dtype=float)[:2].tolist()))

    def accelerations_floats(self, q: list[float], qd: list[float], u: list[float]) -> list[float]:
        """``accelerations`` on Python floats (the closed loop's float route)."""
        qs, qe, qu = q[:3]
        vs, ve, vu = qd[:3]
        f, m = u[:2]
        mu = self.p1 * qs - self.p2
        m_ee = self.p1 * qs * qs - 2.0 * self.p2 * qs + self.p3
        spring = self.k * (qe - qu)
        return [(f + mu * ve * ve - self.b_s * vs) / self.p1,
                -(2.0 * mu * vs * ve + self.b_e * ve + spring) / m_ee,
                (m - self.b_u * vu + spring) / self.p4]

    def input_matrix(self, q: np.ndarray) -> np.ndarray:
        """H (3 x 2): F on q_s, motor torque M on q_u; q_e is not actuated."""
        return _H.copy()

    def potential_energy(self, q: np.ndarray) -> float:
        """Spring energy 1/2 k (q_e - q_u)^2 [J] (A.7); the motion is horizontal, no gravity."""
        q = np.asarray(q, dtype=float)
        return 0.5 * self.k * float((q[1] - q[2]) ** 2)

    def dissipation(self, qd: np.ndarray) -> float:
        """Power dissipated by the viscous damping q'^T B q' [W]."""
        qd = np.asarray(qd, dtype=float)
        return float(qd @ self.damping_matrix() @ qd)

    def output(self, q: np.ndarray) -> np.ndarray:
        """Payload position [x, y] = [q_s cos q_e, q_s sin q_e] [m] (origin on the rotation axis)."""
        q = np.asarray(q, dtype=float)
        return np.array([q[0] * np.cos(q[1]), q[0] * np.sin(q[1])])

    def output_velocity(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """d/dt output(q) [m/s]."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        c, s = np.cos(q[1]), np.sin(q[1])
        return np.array([qd[0] * c - q[0] * s * qd[1], qd[0] * s + q[0] * c * qd[1]])

    def signals(self, q: np.ndarray, qd: np.ndarray) -> dict[str, float]:
        """Named quantities worth logging: spring torsion q_e - q_u [rad], its rate, the spring torque
        [N m] and the payload velocity [m/s]."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        v = self.output_velocity(q, qd)
        return {"torsion": float(q[1] - q[2]), "torsion_dot": float(qd[1] - qd[2]),
                "spring_torque": float(self.k * (q[1] - q[2])), "x_dot": float(v[0]),
                "y_dot": float(v[1])}

    # --- linear parametrisation -----------------------------------------------------------------
    def regressor(self, q: np.ndarray, qd: np.ndarray, qr_d: np.ndarray, qr_dd: np.ndarray) -> np.ndarray:
        """W(q, q', q_r', q_r'') (3 x 4) with W p = M(q) q_r'' + C(q, q') q_r' for p = [p1, p2, p3, p4].

        Independent of the parameters, so it serves any estimate p^. Rows:
        s: [a_s - q_s q_e' v_e, q_e' v_e, 0, 0],
        e: [q_s^2 a_e + q_s g, -2 q_s a_e - g, a_e, 0] with g = q_e' v_s + q_s' v_e,
        u: [0, 0, 0, a_u], where v = q_r', a = q_r''.
        """
        qs = float(np.asarray(q, dtype=float)[0])
        qd = np.asarray(qd, dtype=float)
        v = np.asarray(qr_d, dtype=float)
        a = np.asarray(qr_dd, dtype=float)
        g = qd[1] * v[0] + qd[0] * v[1]
        return np.array([
            [a[0] - qs * qd[1] * v[1], qd[1] * v[1], 0.0, 0.0],
            [qs**2 * a[1] + qs * g, -2.0 * qs * a[1] - g, a[1], 0.0],
            [0.0, 0.0, 0.0, a[2]],
        ])
