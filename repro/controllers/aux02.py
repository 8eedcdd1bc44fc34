"""Inner loop (1) with the auxiliary task-space law (2) on the SE(3) error (penafernandez_dcsv, "aux02").

Twists are ordered ``V = [v; omega]`` (linear, angular), in the body frame of the end effector (DH frame
6). With the current pose ``X = (R, p)``, the target ``X_d = (R_d, p_d)`` and its body twist ``u``, the
error pose is ``X_e = X^-1 X_d`` and ``[xi] = log(X_e)``. The auxiliary law (2) is::

    eta = Ad(X_e) u' + d/dt(Ad(X_e)) u + K_p xi + K_i int xi dt + K_d (Ad(X_e) u - V_b),
    d/dt(Ad(X_e)) u = -ad(V_b) Ad(X_e) u        (from X_e' = -[V_b] X_e + X_e [u], ad(u) u = 0)

which gives the body acceleration error ``V_err' = -K_d V_err - K_p xi`` (``V_err = Ad u - V_b``). The
inner loop (1) is computed torque on the *rigid* arm (joint 1 taken as rigid, the rotor inertia J_m added
on it: the controller does not know the elastic joint)::

    q''_c = S_b(q) (eta - J_b'(q, q') q'),   tau = M_r(q) q''_c + C_r(q, q') q' + g(q),

with ``S_b = J_b^T (J_b J_b^T + lambda^2 I)^-1``, the damped least-squares inverse of the body Jacobian
(``lambda`` = ``damping``; the paper's start configuration q = 0 is an elbow and wrist singularity, where
``J_b^-1`` does not exist). The model supplies the terms: ``M_r`` from its mass matrix (composite-rigid-body
algorithm), ``C_r q' + g`` and ``J_b' q'`` from its recursive Newton-Euler pass (Featherstone 2008, sec.
5.3: the bias torques at ``q'' = 0``, and the end-effector acceleration of the forward recursion at
``q'' = 0``), exact where a central difference of ``J_b`` carried an O(h^2) truncation and round-off error.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from repro.controllers.base import ContinuousLaw, ControlOutput


class RigidArmTerms(Protocol):
    """What the inner loop (1) needs of the arm model (``repro.models.ur5_flexible.UR5Flexible``)."""

    J_m: float  # [kg m^2] rotor inertia of motor 1, added to joint 1 of the rigid arm

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q); its first six rows and columns are the links'."""

    def link_bias_torques(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """C_L(q, q') q_L' + g(q) of the links (6,)."""

    def body_jacobian_rate(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """J_b'(q, q') q' (6,)."""


def hat(w: np.ndarray) -> np.ndarray:
    """Skew matrix of a 3-vector."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def log_se3(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Coordinates [v; omega] of log(X) for X = (R, p) in SE(3) (rotation angle < pi)."""
    c = np.clip(0.5 * (np.trace(R) - 1.0), -1.0, 1.0)
    th = float(np.arccos(c))
    if th < 1e-8:
        w = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
        return np.concatenate([p - 0.5 * np.cross(w, p), w])
    w = th / (2.0 * np.sin(th)) * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    W = hat(w)
    Vinv = np.eye(3) - 0.5 * W + (1.0 - th * np.sin(th) / (2.0 * (1.0 - np.cos(th)))) / th**2 * W @ W
    return np.concatenate([Vinv @ p, w])


def adjoint(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Ad(X) (6 x 6) for twists [v; omega]: [[R, [p] R], [0, R]]."""
    A = np.zeros((6, 6))
    A[:3, :3] = R
    A[:3, 3:] = hat(p) @ R
    A[3:, 3:] = R
    return A


def ad(V: np.ndarray) -> np.ndarray:
    """ad(V) (6 x 6) for V = [v; omega]: [[[omega], [v]], [0, [omega]]]."""
    A = np.zeros((6, 6))
    A[:3, :3] = hat(V[3:])
    A[:3, 3:] = hat(V[:3])
    A[3:, 3:] = hat(V[3:])
    return A


def pose(model: Any, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(R, p) of the end effector (DH frame 6) in the base frame."""
    T = model.forward_kinematics(q)[5]
    return T[:3, :3], T[:3, 3]


def body_jacobian(model: Any, q: np.ndarray) -> np.ndarray:
    """J_b (6 x 6): V_b = J_b [q1' .. q6'] in the end-effector frame."""
    R, _ = pose(model, q)
    J = model.jacobian(q)
    return np.vstack([R.T @ J[:3], R.T @ J[3:]])


def dls_inverse(J: np.ndarray, damping: float) -> np.ndarray:
    """Damped least-squares inverse J^T (J J^T + damping^2 I)^-1."""
    return J.T @ np.linalg.inv(J @ J.T + damping**2 * np.eye(J.shape[0]))


@dataclass(frozen=True)
class TaskState:
    """What the laws need at one instant: pose, body twist, target, error (all in the body frame)."""

    R: np.ndarray
    p: np.ndarray
    J_b: np.ndarray
    V_b: np.ndarray  # [m/s, rad/s] body twist
    xi: np.ndarray  # log(X^-1 X_d) [m, rad]
    Ad_u: np.ndarray  # Ad(X_e) u, the target twist seen from the end effector
    Ad_du: np.ndarray  # Ad(X_e) u' + d/dt(Ad(X_e)) u


def task_state(model: Any, trajectory: Any, R_d: np.ndarray, t: float, q: np.ndarray,
               qd: np.ndarray) -> TaskState:
    """Evaluate pose, twist and the SE(3) error of law (2) at (t, q, q')."""
    R, p = pose(model, q)
    J_b = body_jacobian(model, q)
    V_b = J_b @ np.asarray(qd, float)[:6]
    pos_d, vel_d, acc_d = trajectory(t)
    u = np.concatenate([R_d.T @ vel_d, np.zeros(3)])
    du = np.concatenate([R_d.T @ acc_d, np.zeros(3)])
    Re, pe = R.T @ R_d, R.T @ (pos_d - p)
    Ad = adjoint(Re, pe)
    Ad_u = Ad @ u
    return TaskState(R, p, J_b, V_b, log_se3(Re, pe), Ad_u, Ad @ du - ad(V_b) @ Ad_u)


def auxiliary_law(s: TaskState, K_p: float, K_d: float, K_i: float = 0.0,
                  xi_integral: np.ndarray | None = None) -> np.ndarray:
    """eta of law (2) (6,) [m/s^2, rad/s^2]."""
    eta = s.Ad_du + K_p * s.xi + K_d * (s.Ad_u - s.V_b)
    if K_i and xi_integral is not None:
        eta = eta + K_i * xi_integral
    return eta


def inner_loop(model: RigidArmTerms, q: np.ndarray, qd: np.ndarray, J_b: np.ndarray, eta: np.ndarray,
               damping: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Torques of law (1) on the rigid arm, tau = M_r S_b (eta - J_b' q') + C_r q' + g.

    ``C_r q' = C_L(q, q_L') q_L'``: on the rigid arm theta1' = q1', and the rotor, of constant inertia, adds
    no velocity term. Returns ``(tau (6,), M_r (6, 6), S_b (6, 6), q''_c (6,))``; ``tau[0]`` is the
    motor-1 torque.
    """
    q = np.asarray(q, float)
    qd = np.asarray(qd, float)
    S_b = dls_inverse(J_b, damping)
    a = S_b @ (eta - model.body_jacobian_rate(q, qd))
    M_r = model.mass_matrix(q)[:6, :6].copy()
    M_r[0, 0] += model.J_m
    return M_r @ a + model.link_bias_torques(q, qd), M_r, S_b, a


def check_gains(K_p: float, K_d: float, K_i: float, damping: float) -> None:
    """ValueError naming the key when a gain is not a finite non-negative number."""
    for name, v in (("K_p", K_p), ("K_d", K_d), ("K_i", K_i), ("damping", damping)):
        if not (np.isfinite(float(v)) and float(v) >= 0):
            raise ValueError(f"controller.{name} must be finite and >= 0, got {v!r}")
    if float(K_p) <= 0 or float(K_d) <= 0:
        raise ValueError(f"controller.K_p and controller.K_d must be > 0, got {K_p!r}, {K_d!r}")


@dataclass(frozen=True)
class Aux02(ContinuousLaw):
    """Law (1) + (2) with the printed gains K_p = 10, K_i = 0, K_d = 18 (sec. V)."""

    model: Any
    trajectory: Any
    K_p: float = 10.0  # [1/s^2]
    K_i: float = 0.0  # [1/s^3]
    K_d: float = 18.0  # [1/s]
    damping: float = 0.05  # [-] damped least-squares factor of S_b (chosen)
    q_start: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)  # [rad] its pose gives R_d
    n_z: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        check_gains(self.K_p, self.K_d, self.K_i, self.damping)
        if len(self.q_start) != 6:
            raise ValueError(f"controller.q_start needs 6 link angles, got {list(self.q_start)}")
        object.__setattr__(self, "n_z", 6 if self.K_i > 0 else 0)
        object.__setattr__(self, "_R_d", pose(self.model, np.asarray(self.q_start, float))[0])

    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """The integral of xi starts at zero."""
        return np.zeros(self.n_z)

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """At rest at the start configuration (q = [q_start, q_start[0]])."""
        q0 = np.concatenate([self.q_start, [self.q_start[0]]])
        return q0, np.zeros(7)

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """Torques of (1) for eta of (2)."""
        s = task_state(self.model, self.trajectory, self._R_d, t, q, qd)
        eta = auxiliary_law(s, self.K_p, self.K_d, self.K_i, z if self.n_z else None)
        tau = inner_loop(self.model, q, qd, s.J_b, eta, self.damping)[0]
        return ControlOutput(tau, s.xi.copy() if self.n_z else np.zeros(0))

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """Position and orientation error norms of xi."""
        s = task_state(self.model, self.trajectory, self._R_d, t, q, qd)
        return {"xi_pos": float(np.linalg.norm(s.xi[:3])), "xi_rot": float(np.linalg.norm(s.xi[3:]))}


__all__ = ["Aux02", "RigidArmTerms", "TaskState", "ad", "adjoint", "auxiliary_law", "body_jacobian",
           "dls_inverse", "hat", "inner_loop", "log_se3", "pose", "task_state"]
