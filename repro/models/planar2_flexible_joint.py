"""Spong's flexible-joint model of a planar 2-link arm in a vertical plane (fat2010, eqs. (1)-(2), sec. 3).

The rigid links are driven through torsionally elastic joints (Spong 1987):

    D(q) q'' + C(q, q') q' + g(q) = K (theta - q)          (1)
    J theta'' + B theta' + K (theta - q) = u                (2)

with link angles ``q``, motor angles ``theta``, constant diagonal ``J`` (motor inertias), ``B`` (motor
damping) and ``K`` (joint stiffnesses). ``tau = K (theta - q)`` is the transmission torque of eqs. (3)-(4).

Coordinates
-----------
The generalised coordinates of the contract are ``q = [q1, q2, theta1, theta2]`` [rad]:

* ``q1``: angle of link 1 from the x axis (absolute), counter-clockwise positive;
* ``q2``: angle of link 2 relative to link 1 (the usual relative, "DH" convention), so that link 2
  points at ``q1 + q2`` from the x axis;
* ``theta1``, ``theta2``: motor angles, reflected to the link side (``theta = q`` for an undeflected
  joint).

The base is at the origin, ``x`` horizontal and ``y`` vertical up; gravity acts along ``-y``. The end point
is ``x = l1 cos q1 + l2 cos(q1 + q2)``, ``y = l1 sin q1 + l2 sin(q1 + q2)``.

As one mechanical system of ``n = 4``, ``m = 2``::

    M(q) = blockdiag(D(q1, q2), J),
    forces(q, q') = [g(q) + K (q - theta),  B theta' + K (theta - q)],
    H = [[0, 0], [0, 0], [1, 0], [0, 1]]   (the motor torques u act on theta only).

The Coriolis matrix built by the mixin from the Christoffel symbols of ``M`` has ``link_coriolis`` as its
upper-left block and zeros elsewhere (``J`` is constant). ``accelerations`` solves (1)-(2) in scalars (the
block structure of ``M``, a 2 x 2 link solve), the simulation's per-evaluation route; the mixin's general
``M^-1 (H u - C q' - forces)`` is the second route it is tested against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from repro.models.base import MechanicalModel, require_positive

_H = np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])


@dataclass(frozen=True)
class Planar2FlexibleJoint(MechanicalModel):
    """Planar 2-link rigid-link flexible-joint arm in a vertical plane (fat2010, sec. 3 parameters).

    ``M(q) q'' + C(q, q') q' + forces(q, q') = H u`` with ``q = [q1, q2, theta1, theta2]``; see the module
    docstring for the conventions.
    """

    m1: float = 0.5  # [kg] mass of link 1
    m2: float = 0.5  # [kg] mass of link 2
    l1: float = 0.75  # [m] length of link 1
    l2: float = 0.75  # [m] length of link 2
    lc1: float = 0.375  # [m] distance from joint 1 to the centre of mass of link 1
    lc2: float = 0.375  # [m] distance from joint 2 to the centre of mass of link 2
    I1: float = 0.09375  # [kg m^2] inertia of link 1 about its centre of mass
    I2: float = 0.046975  # [kg m^2] inertia of link 2 about its centre of mass
    J: tuple[float, float] = (0.02, 0.01)  # [kg m^2] motor inertias (diagonal of J)
    B: tuple[float, float] = (5.0, 4.0)  # [N m s/rad] motor viscous damping (diagonal of B)
    K: tuple[float, float] = (100.0, 100.0)  # [N m/rad] joint stiffnesses (diagonal of K)
    g: float = 9.81  # [m/s^2] gravitational acceleration, along -y (0 = horizontal plane)
    n: int = field(default=4, init=False)
    m: int = field(default=2, init=False)
    _consts: tuple[float, ...] = field(init=False, repr=False, compare=False)

    output_names = ("x", "y")  # names of the entries of output(q)

    def __post_init__(self) -> None:
        for name in ("m1", "m2", "l1", "l2", "I1", "I2"):
            require_positive(f"model.{name}", float(getattr(self, name)))
        for name in ("lc1", "lc2", "g"):
            require_positive(f"model.{name}", float(getattr(self, name)), allow_zero=True)
        for name, allow_zero in (("J", False), ("B", True), ("K", False)):
            values = tuple(getattr(self, name))
            if len(values) != 2:
                raise ValueError(f"model.{name} must have 2 entries (one per joint), got {list(values)}")
            for i, v in enumerate(values):
                require_positive(f"model.{name}[{i}]", float(v), allow_zero=allow_zero)
            object.__setattr__(self, name, tuple(float(v) for v in values))
        a1, a2, a3 = self._a
        object.__setattr__(self, "_consts", (a1, a2, a3, (self.m1 * self.lc1 + self.m2 * self.l1) * self.g,
                                             self.m2 * self.lc2 * self.g))

    # --- the link (rigid-arm) part ---------------------------------------------------------------
    @property
    def _a(self) -> tuple[float, float, float]:
        """(a1, a2, a3): D11 = a1 + 2 a3 cos q2, D12 = a2 + a3 cos q2, D22 = a2."""
        a2 = self.m2 * self.lc2**2 + self.I2
        a1 = self.m1 * self.lc1**2 + self.m2 * (self.l1**2 + self.lc2**2) + self.I1 + self.I2
        a3 = self.m2 * self.l1 * self.lc2
        return a1, a2, a3

    def link_mass_matrix(self, q2: float) -> np.ndarray:
        """Link inertia matrix D(q) of eq. (1) (it depends on the elbow angle q2 only) [kg m^2].

        ``D11 = m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2) + I1 + I2``,
        ``D12 = D21 = m2 (lc2^2 + l1 lc2 cos q2) + I2``, ``D22 = m2 lc2^2 + I2``.
        """
        a1, a2, a3 = self._a
        c2 = float(np.cos(q2))
        d12 = a2 + a3 * c2
        return np.array([[a1 + 2.0 * a3 * c2, d12], [d12, a2]])

    def link_coriolis(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Link Coriolis/centrifugal matrix C(q, q') of eq. (1), 2 x 2 (Christoffel form) [kg m^2/s].

        With ``h = -m2 l1 lc2 sin q2``: ``C = [[h q2', h (q1' + q2')], [-h q1', 0]]``. ``q`` and ``qd`` may be
        the link part (2 entries) or the full state (4 entries).
        """
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        h = -self._a[2] * np.sin(q[1])
        return np.array([[h * qd[1], h * (qd[0] + qd[1])], [-h * qd[0], 0.0]])

    def gravity_potential(self, q: np.ndarray) -> float:
        """Potential energy of the links in gravity,
        ``m1 g lc1 sin q1 + m2 g (l1 sin q1 + lc2 sin(q1 + q2))`` [J]."""
        q = np.asarray(q, dtype=float)
        return float(self.g * ((self.m1 * self.lc1 + self.m2 * self.l1) * np.sin(q[0])
                               + self.m2 * self.lc2 * np.sin(q[0] + q[1])))

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """Gravity vector g(q) of eq. (1), the gradient of ``gravity_potential`` [N m] (2 entries)."""
        q = np.asarray(q, dtype=float)
        g12 = self.m2 * self.lc2 * self.g * np.cos(q[0] + q[1])
        g1 = (self.m1 * self.lc1 + self.m2 * self.l1) * self.g * np.cos(q[0]) + g12
        return np.array([g1, g12])

    def link_dynamics_rates(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray
                            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Time derivatives (D', C', g') of D(q), C(q, q') and g(q) along a motion with link angles,
        rates and accelerations ``q, qd, qdd`` (2 or 4 entries each; the link part is used).

        ``D' = -a3 sin q2 q2' [[2, 1], [1, 0]]``; C' from ``h = -a3 sin q2``, ``h' = -a3 cos q2 q2'``;
        ``g' = (dg/dq) q'``. Used for the link jerk q''' of the full reference model (fat2010 eq. 7).
        """
        q, qd, qdd = (np.asarray(x, dtype=float) for x in (q, qd, qdd))
        a3 = self._a[2]
        s2, c2 = float(np.sin(q[1])), float(np.cos(q[1]))
        dD = -a3 * s2 * qd[1] * np.array([[2.0, 1.0], [1.0, 0.0]])
        h, dh = -a3 * s2, -a3 * c2 * qd[1]
        dC = np.array([[dh * qd[1] + h * qdd[1], dh * (qd[0] + qd[1]) + h * (qdd[0] + qdd[1])],
                       [-dh * qd[0] - h * qdd[0], 0.0]])
        dg12 = -self.m2 * self.lc2 * self.g * np.sin(q[0] + q[1]) * (qd[0] + qd[1])
        dg1 = -(self.m1 * self.lc1 + self.m2 * self.l1) * self.g * np.sin(q[0]) * qd[0] + dg12
        return dD, dC, np.array([dg1, dg12])

    # --- the model contract ----------------------------------------------------------------------
    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics of (1)-(2) in scalars: ``D q'' = tau - C q' - g`` (Cramer's rule, D is SPD with
        ``det D = D11 D22 - D12^2 > 0``) and ``J theta'' = u - B theta' - tau``, ``tau = K (theta - q)``.

        The same equations as ``MechanicalModel.accelerations`` (``M^-1 (H u - C q' - forces)`` with
        ``M = blockdiag(D, J)`` and the Christoffel C), to rounding; a few microseconds instead of the
        general route's 4 x 4 solve and Christoffel sums.
        """
        q1, q2, th1, th2 = np.asarray(q, dtype=float).tolist()
        w1, w2, om1, om2 = np.asarray(qd, dtype=float).tolist()
        u1, u2 = np.asarray(u, dtype=float).tolist()
        a1, a2, a3, gc1, gc2 = self._consts
        (J1, J2), (B1, B2), (K1, K2) = self.J, self.B, self.K
        c2, s2 = math.cos(q2), math.sin(q2)
        d11, d12 = a1 + 2.0 * a3 * c2, a2 + a3 * c2
        h = -a3 * s2
        tau1, tau2 = K1 * (th1 - q1), K2 * (th2 - q2)
        g2 = gc2 * math.cos(q1 + q2)
        g1 = gc1 * math.cos(q1) + g2
        r1 = tau1 - (h * w2 * w1 + h * (w1 + w2) * w2) - g1  # tau - C q' - g, C = [[h q2', h (q1' + q2')],
        r2 = tau2 + h * w1 * w1 - g2  # [-h q1', 0]]
        det = d11 * a2 - d12 * d12
        return np.array([(a2 * r1 - d12 * r2) / det, (d11 * r2 - d12 * r1) / det,
                         (u1 - B1 * om1 - tau1) / J1, (u2 - B2 * om2 - tau2) / J2])

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q) = blockdiag(D(q), J) (4 x 4)."""
        q = np.asarray(q, dtype=float)
        M = np.zeros((4, 4))
        M[:2, :2] = self.link_mass_matrix(q[1])
        M[2, 2], M[3, 3] = self.J
        return M

    def mass_matrix_derivatives(self, q: np.ndarray) -> np.ndarray:
        """dM/dq_k, shape (4, 4, 4); only dM/dq2 is non-zero:
        ``dD/dq2 = -m2 l1 lc2 sin q2 [[2, 1], [1, 0]]``."""
        q = np.asarray(q, dtype=float)
        dM = np.zeros((4, 4, 4))
        s = -self._a[2] * np.sin(q[1])
        dM[1, :2, :2] = s * np.array([[2.0, 1.0], [1.0, 0.0]])
        return dM

    def stiffness_matrix(self) -> np.ndarray:
        """Joint stiffness of the 4-coordinate system: ``[[K, -K], [-K, K]]`` [N m/rad]."""
        Kd = np.diag(self.K)
        return np.block([[Kd, -Kd], [-Kd, Kd]])

    def transmission_torque(self, q: np.ndarray) -> np.ndarray:
        """tau = K (theta - q) [N m] (the transmission torque of eqs. (3)-(4))."""
        q = np.asarray(q, dtype=float)
        return np.asarray(self.K) * (q[2:4] - q[0:2])

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Everything but the inputs: ``[g(q) - tau, B theta' + tau]`` with ``tau = K (theta - q)`` [N m]."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        tau = self.transmission_torque(q)
        return np.concatenate([self.gravity(q) - tau, np.asarray(self.B) * qd[2:4] + tau])

    def input_matrix(self, q: np.ndarray) -> np.ndarray:
        """H (4 x 2): the motor torques act on theta1 and theta2; the links are driven through K."""
        return _H.copy()

    def potential_energy(self, q: np.ndarray) -> float:
        """Gravity plus spring energy ``V_g(q) + 1/2 (theta - q)^T K (theta - q)`` [J]."""
        q = np.asarray(q, dtype=float)
        d = q[2:4] - q[0:2]
        return self.gravity_potential(q) + 0.5 * float(d @ (np.asarray(self.K) * d))

    def energy(self, q: np.ndarray, qd: np.ndarray) -> float:
        """Total mechanical energy T + V [J]; ``dE/dt = theta'^T u - theta'^T B theta'``."""
        return self.kinetic_energy(q, qd) + self.potential_energy(q)

    # --- end point -------------------------------------------------------------------------------
    def output(self, q: np.ndarray) -> np.ndarray:
        """End point [x, y] [m] (forward kinematics of the links; the motor angles do not enter)."""
        q = np.asarray(q, dtype=float)
        a, b = q[0], q[0] + q[1]
        return np.array([self.l1 * np.cos(a) + self.l2 * np.cos(b), self.l1 * np.sin(a) + self.l2 * np.sin(b)])

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """End-point Jacobian d[x, y]/d[q1, q2] (2 x 2) [m/rad]."""
        q = np.asarray(q, dtype=float)
        a, b = q[0], q[0] + q[1]
        s1, c1, s12, c12 = np.sin(a), np.cos(a), np.sin(b), np.cos(b)
        return np.array([[-self.l1 * s1 - self.l2 * s12, -self.l2 * s12],
                         [self.l1 * c1 + self.l2 * c12, self.l2 * c12]])

    def inverse_kinematics(self, x: float, y: float, elbow: int = 1) -> np.ndarray:
        """Link angles [q1, q2] [rad] putting the end point at (x, y).

        Parameters
        ----------
        x, y : float
            End point [m].
        elbow : {+1, -1}
            Sign of ``q2``: +1 gives ``q2`` in [0, pi] (the branch of the initial configuration of sec. 3,
            q2 = 1.94 rad), -1 gives ``q2`` in [-pi, 0].

        Returns
        -------
        ndarray, shape (2,)
            ``q2 = elbow arccos((x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2))``,
            ``q1 = atan2(y, x) - atan2(l2 sin q2, l1 + l2 cos q2)``.

        Raises
        ------
        ValueError
            If ``elbow`` is not +-1 or the point is out of reach.
        """
        if elbow not in (1, -1):
            raise ValueError(f"elbow must be +1 or -1, got {elbow!r}")
        r2 = float(x) ** 2 + float(y) ** 2
        c2 = (r2 - self.l1**2 - self.l2**2) / (2.0 * self.l1 * self.l2)
        tol = 1e-12
        if not np.isfinite(c2) or abs(c2) > 1.0 + tol:
            raise ValueError(f"end point ({x}, {y}) is out of reach (|r| = {np.sqrt(r2):.6g} m, "
                             f"reach [{abs(self.l1 - self.l2):.6g}, {self.l1 + self.l2:.6g}] m)")
        q2 = elbow * float(np.arccos(np.clip(c2, -1.0, 1.0)))
        q1 = float(np.arctan2(y, x) - np.arctan2(self.l2 * np.sin(q2), self.l1 + self.l2 * np.cos(q2)))
        q1 = (q1 + np.pi) % (2.0 * np.pi) - np.pi
        return np.array([q1, q2])

    def signals(self, q: np.ndarray, qd: np.ndarray) -> dict[str, float]:
        """Named quantities worth logging: transmission torques tau = K (theta - q) [N m] and the
        end-point velocity [m/s]."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        tau = self.transmission_torque(q)
        v = self.jacobian(q) @ qd[:2]
        return {"tau1": float(tau[0]), "tau2": float(tau[1]), "x_dot": float(v[0]), "y_dot": float(v[1])}
