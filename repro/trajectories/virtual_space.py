"""Workspace -> virtual space -> joint space for the two-flexible-link arm (raouf2013 secs. 3, 4.2).

1. Virtual space (16): the desired tip path is inverted as if the arm were rigid, giving the virtual
   angles ``Q_d = [Q_1, Q_2]`` (``Q_i = q_ri + beta_i q_fi``, eqs. 4-5); velocities and accelerations by the
   rigid Jacobian (17): ``Q' = J^-1 p'``, ``Q'' = J^-1 (p'' - J' Q')``.
2. Quasi-static flexible coordinates (19)-(20): the flexible rows of the model with ``q_f' = q_f'' = 0``,
   ``q_r = Q - beta q_f``, ``q_r' = Q'``, ``q_r'' = Q''``::

       M_fr(q) Q'' + c_f(q, [Q', 0]) + K_f q_f = 0,      q = [Q - beta q_f, q_f],

   a non-linear algebraic equation in ``q_f`` (M and the Coriolis vector depend on q_r2 and q_f), solved
   per instant by Newton's method, warm-started (solution and Jacobian) from the previous instant.
3. Rigid coordinates (18): ``q_rd = Q_d - beta q_fd``, ``q_rd' = Q_d'``, ``q_rd'' = Q_d''``.

``QuasiStaticReference`` solves step 2 once per run on a time grid over one period of the (periodic)
workspace trajectory and interpolates ``q_fd`` with a periodic cubic spline (which also gives ``q_fd'``,
``q_fd''`` for the optional consistent rates); ``Q_d`` and its rates are evaluated exactly at any t.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np

from repro.analysis.float_spline import FloatPPoly
from repro.table_store import stored


def inverse_kinematics(p: np.ndarray, L1: float, L2: float, elbow: int = 1) -> np.ndarray:
    """Virtual angles Q = [Q_1, Q_2] [rad] of the rigid two-link arm reaching p = [x, y] (eq. 16).

    ``c = (x^2 + y^2 - L1^2 - L2^2) / (2 L1 L2)``, ``s = elbow sqrt(1 - c^2)``, ``Q_2 = atan2(s, c)``,
    ``Q_1 = atan2(y, x) - atan2(L2 s, L1 + L2 c)``. ValueError outside the reachable annulus.
    """
    x, y = float(p[0]), float(p[1])
    c = (x * x + y * y - L1 * L1 - L2 * L2) / (2.0 * L1 * L2)
    if abs(c) > 1.0:
        raise ValueError(f"point ({x:g}, {y:g}) m is out of reach of links {L1:g} m and {L2:g} m")
    s = elbow * np.sqrt(1.0 - c * c)
    return np.array([np.arctan2(y, x) - np.arctan2(L2 * s, L1 + L2 * c), np.arctan2(s, c)])


def forward_kinematics(Q: np.ndarray, L1: float, L2: float) -> np.ndarray:
    """Tip position [m] of the rigid two-link arm at angles Q."""
    a, b = Q[0], Q[0] + Q[1]
    return np.array([L1 * np.cos(a) + L2 * np.cos(b), L1 * np.sin(a) + L2 * np.sin(b)])


def jacobian(Q: np.ndarray, L1: float, L2: float) -> np.ndarray:
    """Rigid Jacobian J(Q) of eq. (17): [[-l1 s1 - l2 s12, -l2 s12], [l1 c1 + l2 c12, l2 c12]]."""
    a, b = Q[0], Q[0] + Q[1]
    return np.array([[-L1 * np.sin(a) - L2 * np.sin(b), -L2 * np.sin(b)],
                     [L1 * np.cos(a) + L2 * np.cos(b), L2 * np.cos(b)]])


def jacobian_dot_times(Q: np.ndarray, Qd: np.ndarray, L1: float, L2: float) -> np.ndarray:
    """J'(Q, Q') Q' (the velocity-product part of the tip acceleration)."""
    a, b = Q[0], Q[0] + Q[1]
    wa, wb = Qd[0], Qd[0] + Qd[1]
    return np.array([-L1 * np.cos(a) * wa**2 - L2 * np.cos(b) * wb**2,
                     -L1 * np.sin(a) * wa**2 - L2 * np.sin(b) * wb**2])


def virtual_motion(pos: np.ndarray, vel: np.ndarray, acc: np.ndarray, L1: float, L2: float,
                   elbow: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Q, Q', Q'') of the workspace motion (pos, vel, acc), eqs. (16)-(17): ``J Q' = p'`` and
    ``J Q'' = p'' - J' Q'`` with the ``jacobian`` and ``jacobian_dot_times`` entries, solved by Cramer's
    rule on Python floats (``det J = L1 L2 sin Q_2``, away from zero on a reachable path off the
    boundary; numpy's 2 x 2 solve to rounding, tested: a closed loop asks for it at every new t)."""
    Q = inverse_kinematics(pos, L1, L2, elbow)
    a, b = float(Q[0]), float(Q[0] + Q[1])
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    j00, j01, j10, j11 = -L1 * sa - L2 * sb, -L2 * sb, L1 * ca + L2 * cb, L2 * cb
    det = j00 * j11 - j01 * j10
    vx, vy = float(vel[0]), float(vel[1])
    qd0, qd1 = (j11 * vx - j01 * vy) / det, (j00 * vy - j10 * vx) / det
    wa, wb = qd0, qd0 + qd1
    bx = float(acc[0]) - (-L1 * ca * wa**2 - L2 * cb * wb**2)
    by = float(acc[1]) - (-L1 * sa * wa**2 - L2 * sb * wb**2)
    return Q, np.array([qd0, qd1]), np.array([(j11 * bx - j01 * by) / det, (j00 * by - j10 * bx) / det])


def joint_coordinates(model: Any, Q: np.ndarray, q_f: np.ndarray) -> np.ndarray:
    """q = [Q - beta q_f, q_f] (eq. 18)."""
    return np.concatenate([Q - model.beta * q_f, q_f])


def quasi_static_residual(model: Any, Q: np.ndarray, Qd: np.ndarray, Qdd: np.ndarray,
                          q_f: np.ndarray) -> np.ndarray:
    """Left-hand sides of (19)-(20): M_fr Q'' + c_f + K_f q_f at q = [Q - beta q_f, q_f], q' = [Q', 0]."""
    q = joint_coordinates(model, Q, q_f)
    qd = np.concatenate([Qd, np.zeros(2)])
    M = model.mass_matrix(q)
    c = model.coriolis_matrix(q, qd) @ qd
    K = model.stiffness_matrix()[2:, 2:]
    return M[2:, :2] @ Qdd + c[2:] + K @ q_f


def residual_jacobian(model: Any, Q: np.ndarray, Qd: np.ndarray, Qdd: np.ndarray, q_f: np.ndarray,
                      h: float = 1e-7) -> np.ndarray:
    """d(residual of (19)-(20)) / d q_f by central differences (2 x 2)."""
    return np.column_stack([(quasi_static_residual(model, Q, Qd, Qdd, q_f + h * e)
                             - quasi_static_residual(model, Q, Qd, Qdd, q_f - h * e)) / (2 * h)
                            for e in np.eye(2)])


def solve_quasi_static(model: Any, Q: np.ndarray, Qd: np.ndarray, Qdd: np.ndarray,
                       guess: np.ndarray | None = None, jac: np.ndarray | None = None, tol: float = 1e-12,
                       max_iter: int = 40) -> tuple[np.ndarray, np.ndarray]:
    """(q_fd, Jacobian) solving (19)-(20) at one instant.

    Newton's method from ``guess``; the Jacobian ``jac`` (warm-started from the previous instant, like
    ``guess``) is recomputed only when an iteration fails to shrink the residual tenfold. Stops when the
    residual is below ``tol`` [N m].
    """
    x = np.zeros(2) if guess is None else np.array(guess, dtype=float)
    J = residual_jacobian(model, Q, Qd, Qdd, x) if jac is None else np.asarray(jac, dtype=float)
    F = quasi_static_residual(model, Q, Qd, Qdd, x)
    for _ in range(max_iter):
        if np.max(np.abs(F)) <= tol:
            return x, J
        x_new = x - np.linalg.solve(J, F)
        F_new = quasi_static_residual(model, Q, Qd, Qdd, x_new)
        if np.max(np.abs(F_new)) > 0.1 * np.max(np.abs(F)):
            J = residual_jacobian(model, Q, Qd, Qdd, x_new)
        x, F = x_new, F_new
    raise RuntimeError(f"quasi-static solve (19)-(20) did not converge at Q = {Q} (residual {F})")


@dataclass(frozen=True)
class ReferencePoint:
    """The desired motion at one instant (virtual, flexible, rigid coordinates with their rates)."""

    Q: np.ndarray  # [rad] virtual angles (16)
    Qd: np.ndarray  # [rad/s]
    Qdd: np.ndarray  # [rad/s^2]
    q_f: np.ndarray  # [-] quasi-static flexible coordinates (19)-(20)
    q_fd: np.ndarray | None  # [1/s] their rate (spline derivative; neglected by eq. 18); None if not asked
    q_fdd: np.ndarray | None  # [1/s^2]
    q_r: np.ndarray  # [rad] rigid coordinates Q - beta q_f (18)


@dataclass(frozen=True)
class QuasiStaticReference:
    """The desired joint-space motion of a periodic workspace trajectory, precomputed once.

    Parameters
    ----------
    model
        ``TwoFlexibleLink`` (needs ``L``, ``beta``, ``mass_matrix``, ``coriolis_matrix``,
        ``stiffness_matrix``).
    trajectory
        Workspace ``t -> (pos, vel, acc)`` with a ``period`` [s].
    dt
        [s] grid step of the quasi-static solve over one period.
    elbow
        Inverse-kinematics branch (+1: Q_2 > 0, the paper's fig. 9).
    """

    model: Any
    trajectory: Any
    dt: float = 0.005
    elbow: int = 1
    t_grid: np.ndarray = field(init=False, repr=False)
    q_f_grid: np.ndarray = field(init=False, repr=False)
    _spline: Any = field(init=False, repr=False)
    _float_spline: FloatPPoly = field(init=False, repr=False, compare=False)  # the spline's pieces on floats

    def __post_init__(self) -> None:
        period = float(getattr(self.trajectory, "period", np.nan))
        if not (np.isfinite(period) and period > 0):
            raise ValueError("the quasi-static reference needs a periodic trajectory (trajectory.period > 0)")
        if not (np.isfinite(self.dt) and 0 < self.dt <= period / 8):
            raise ValueError(f"controller.dt_reference must be in (0, period / 8], got {self.dt!r}")
        n = max(int(np.ceil(period / self.dt)), 8)
        t = np.linspace(0.0, period, n + 1)

        def solve() -> np.ndarray:
            q_f = np.zeros((n + 1, 2))
            guess, jac = np.zeros(2), None
            for k, tk in enumerate(t[:-1]):
                Q, Qd, Qdd = self.virtual(tk)
                guess, jac = solve_quasi_static(self.model, Q, Qd, Qdd, guess, jac)
                q_f[k] = guess
            q_f[-1] = q_f[0]
            return q_f

        # the same grid for the same (frozen dataclasses of floats, printed exactly) model and trajectory:
        # from the command's table store when a plan or another worker has solved it (repro.table_store)
        q_f = stored("quasi_static_reference", repr((self.model, self.trajectory, float(self.dt), self.elbow)),
                     solve)
        object.__setattr__(self, "t_grid", t)
        object.__setattr__(self, "q_f_grid", q_f)
        from scipy.interpolate import CubicSpline  # on first use: it loads scipy.optimize (~0.2 s)

        spline = CubicSpline(t, q_f, bc_type="periodic")
        object.__setattr__(self, "_spline", spline)
        object.__setattr__(self, "_float_spline", FloatPPoly.of(spline))

    @property
    def period(self) -> float:
        """Period of the reference [s]."""
        return float(self.trajectory.period)

    def virtual(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(Q, Q', Q'') at t, exact (eqs. 16-17)."""
        pos, vel, acc = self.trajectory(t)
        L1, L2 = self.model.L
        return virtual_motion(pos, vel, acc, L1, L2, self.elbow)

    def __call__(self, t: float, rates: bool = True) -> ReferencePoint:
        """The desired motion at t; without ``rates`` the spline rates q_fd', q_fd'' are not evaluated
        (None: a law on the rates of eq. (18) does not read them, and they are two of the three spline
        evaluations of a call)."""
        Q, Qd, Qdd = self.virtual(t)
        tm = float(t) % self.period
        s = self._spline
        q_f = np.array(self._float_spline(tm))  # the spline's floats without its per-call array handling
        return ReferencePoint(Q=Q, Qd=Qd, Qdd=Qdd, q_f=q_f, q_fd=s(tm, 1) if rates else None,
                              q_fdd=s(tm, 2) if rates else None, q_r=Q - self.model.beta * q_f)


@lru_cache(maxsize=8)
def quasi_static_reference(model: Any, trajectory: Any, dt: float = 0.005, elbow: int = 1) -> QuasiStaticReference:
    """A ``QuasiStaticReference``, memoised on its (frozen, hashable) inputs: the experiments of one run
    and controllers that differ only in their gains share one precomputation."""
    return QuasiStaticReference(model, trajectory, dt, elbow)


__all__ = ["forward_kinematics", "inverse_kinematics", "jacobian", "jacobian_dot_times",
           "joint_coordinates", "quasi_static_reference", "quasi_static_residual",
           "QuasiStaticReference", "ReferencePoint", "residual_jacobian", "solve_quasi_static",
           "virtual_motion"]
