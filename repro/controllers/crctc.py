"""Direct Computed Reference Computed Torque Control in end-effector coordinates (Veldpaus 1996, sec. 4).

Given the desired rigid coordinates th_d(t) (x_d, y_d) and the measured state:

    th_r'  = th_d' + Lambda (th_d - th)                    reference velocity (rigid part)
    e*     = [th_d - th, rho_r - rho],  e_r* = p_r*' - p*'   tracking and reference-velocity errors
    A      = M Psi,  G = M Psi' + C Psi                      (eq. 7)
    h      = G p_r*' + Psi^-T (K_D* e_r* + K_P* e*) + K q + w
    A p_r*'' + h = H u                                       (eqs. 6-7)

The unactuated row of the last line is the reference equation (9), a scalar second-order ODE for the
flexible reference rho_r, integrated on-line with the plant (``reference="online"``); the other rows give
u (10). With ``reference="periodic"`` rho_r(t) is instead the periodic solution of the perfect-tracking
equation computed off-line by the two-point boundary-value problem of sec. 8.2 (eqs. 15-17), and u is the
least-squares solution (23) of the three equations; the unactuated row is then not satisfied and its
value is the residual of the error equation (24), logged as ``residual``.

For the flexible coordinate the computed reference plays the part of the desired trajectory
(rho_d := rho_r), so Lambda acts on the rigid coordinates only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np

from repro.analysis.float_spline import FloatPPoly
from repro.analysis.periodic import periodic_linear, periodic_shooting
from repro.analysis.reference_equation import PerfectTrackingReference
from repro.controllers.base import ContinuousLaw, ControlOutput
from repro.models.base import EndEffectorFloats
from repro.models.float_solve import solve3
from repro.table_store import stored

if TYPE_CHECKING:
    from scipy.interpolate import CubicSpline

_REFERENCES = ("online", "periodic")


@lru_cache(maxsize=8)
def periodic_reference_table(model: Any, trajectory: Any, solver: str = "nonlinear",
                             samples: int = 801) -> CubicSpline:
    """The periodic flexible reference rho_d(t) of sec. 8.2, solving the perfect-tracking eq. (21).

    The two-point boundary-value problem (15)-(17) on the linearised equation (14) gives the start;
    Newton shooting on the non-linear eq. (21) (sec. 8.7: "rho_d is determined from equation (21)")
    makes it periodic for the model itself (``solver="nonlinear"``); ``solver="linear"`` keeps the
    periodic solution of the linearised equation, the paper's eqs. (15)-(17). The orbit is tabulated on
    ``samples`` points of one period and interpolated by a periodic cubic spline of [rho, rho', rho''],
    so that the controller does not integrate at every call. Cached per (model, trajectory), which are
    frozen dataclasses, in this process, and in the command's table store (:mod:`repro.table_store`)
    for the other processes and commands.
    """
    period = float(trajectory.period)

    def solve() -> np.ndarray:
        ref = PerfectTrackingReference(model, trajectory)
        linear = periodic_linear(ref.jacobian, ref.forcing, period, rtol=1e-7, atol=1e-9, method="RK45")
        if solver == "linear":
            orbit: Any = linear
        else:
            orbit = periodic_shooting(ref.rhs, period, linear.initial_state, rtol=1e-7, atol=1e-9,
                                      tol=1e-6, method="RK45", f_stacked=ref.rhs_stacked)
            if not orbit.converged:
                raise RuntimeError(f"no periodic solution of the reference equation (21): {orbit.message}")
        times = np.linspace(0.0, period, samples)
        g = orbit.evaluate(times)
        rows = np.column_stack([times, g[:, 0], g[:, 1], orbit.derivative(times)[:, 1]])
        rows[-1, 1:] = rows[0, 1:]  # exact periodicity for the spline (the shooting residual is ~1e-8)
        return rows

    rows = stored("periodic_reference_table", repr((model, trajectory, solver, samples)), solve)
    t, table = rows[:, 0], rows[:, 1:]
    from scipy.interpolate import CubicSpline  # on first use: it loads scipy.optimize (~0.2 s)

    return CubicSpline(t, table, bc_type="periodic")


def _dot(a: list[float], b: list[float]) -> float:
    """sum_i a_i b_i on floats (two or three entries)."""
    return a[0] * b[0] + a[1] * b[1] + (a[2] * b[2] if len(a) == 3 else 0.0)


def _matvec(A: list[list[float]], b: list[float]) -> list[float]:
    """A b on floats, 3x3."""
    return [A[0][0] * b[0] + A[0][1] * b[1] + A[0][2] * b[2], A[1][0] * b[0] + A[1][1] * b[1] + A[1][2] * b[2],
            A[2][0] * b[0] + A[2][1] * b[1] + A[2][2] * b[2]]


def _gain(name: str, values: Any, size: int) -> np.ndarray:
    """A gain given as a list of diagonal entries, or a full square matrix."""
    try:
        g = np.array(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"controller.{name} must be numbers, got {values!r}") from None
    if g.ndim == 1:
        if g.shape != (size,):
            raise ValueError(f"controller.{name} needs {size} diagonal entries or a {size}x{size} "
                             f"matrix, got {g.tolist()}")
        g = np.diag(g)
    if g.shape != (size, size):
        raise ValueError(f"controller.{name} must be {size}x{size}, got shape {g.shape}")
    sym = 0.5 * (g + g.T)
    if not np.all(np.isfinite(g)) or np.min(np.linalg.eigvalsh(sym)) <= 0:
        raise ValueError(f"controller.{name} must have a positive definite symmetric part, got "
                         f"{g.tolist()}")
    return g


@dataclass(frozen=True)
class DirectCRCTC(ContinuousLaw):
    """Direct CRCTC of a model with end-effector coordinates (Lammerts 1993; Veldpaus 1996 eqs. 5-10).

    Parameters
    ----------
    model
        The plant model (also used, exactly, by the controller).
    trajectory
        ``t -> (pos, vel, acc)`` of the rigid end-effector coordinates.
    Lambda
        [1/s] reference-velocity gain on the rigid coordinates (diagonal entries or a matrix).
    K_D, K_P
        Gains of the desired error equation (5) on all coordinates (diagonal or matrix).
    reference
        ``"online"`` (eq. 9 integrated with the plant) or ``"periodic"`` (sec. 8.2, off-line).
    periodic_solver
        For ``reference="periodic"``: ``"nonlinear"`` (the periodic solution of eq. 21, by shooting
        from the linear one) or ``"linear"`` (of the linearised eq. 14, by eqs. 15-17 alone).
    periodic_law
        For ``reference="periodic"``: ``"least_squares"`` (eq. 23: rho_d'' from the off-line table, u the
        least-squares solution of the three equations) or ``"projected"`` (sec. 8.7, eq. 25: the control
        law (8) with the off-line rho_d, rho_d' in the errors and the flexible reference acceleration
        from the unactuated row, so the three equations hold; the error equation then has the
        right-hand side (26), proportional to that acceleration minus rho_d'').
    """

    model: Any
    trajectory: Any
    Lambda: Any = (5.0, 5.0)
    K_D: Any = (20.0, 20.0, 1.0)
    K_P: Any = (100.0, 100.0, 1.0)
    reference: str = "online"
    periodic_solver: str = "nonlinear"
    periodic_law: str = "least_squares"
    _lam: np.ndarray = field(init=False, repr=False)
    _kd: np.ndarray = field(init=False, repr=False)
    _kp: np.ndarray = field(init=False, repr=False)
    _gains: tuple[list[list[float]], ...] = field(init=False, repr=False, compare=False)  # Lambda, K_D, K_P
    _h_pinv: list[list[float]] = field(init=False, repr=False, compare=False)  # H^+ (H constant)
    _rig: tuple[int, ...] = field(init=False, repr=False, compare=False)  # model.rigid
    _fl: int = field(init=False, repr=False, compare=False)  # model.flexible[0]
    _row: int = field(init=False, repr=False, compare=False)  # model.unactuated[0]
    _table: FloatPPoly | None = field(init=False, repr=False, compare=False, default=None)  # on first use

    def __post_init__(self) -> None:
        if not isinstance(self.model, EndEffectorFloats) or self.model.n != 3:
            raise ValueError(f"controller (DirectCRCTC) needs a model of three coordinates with end-effector "
                             f"coordinates and its terms on floats (EndEffectorFloats), got "
                             f"{type(self.model).__name__}")
        n_rigid = len(self.model.rigid)
        object.__setattr__(self, "_lam", _gain("Lambda", self.Lambda, n_rigid))
        object.__setattr__(self, "_kd", _gain("K_D", self.K_D, self.model.n))
        object.__setattr__(self, "_kp", _gain("K_P", self.K_P, self.model.n))
        if self.reference not in _REFERENCES:
            raise ValueError(f"controller.reference must be one of {list(_REFERENCES)}, "
                             f"got {self.reference!r}")
        if self.periodic_solver not in ("nonlinear", "linear"):
            raise ValueError("controller.periodic_solver must be 'nonlinear' or 'linear', got "
                             f"{self.periodic_solver!r}")
        if self.periodic_law not in ("least_squares", "projected"):
            raise ValueError("controller.periodic_law must be 'least_squares' or 'projected', got "
                             f"{self.periodic_law!r}")
        object.__setattr__(self, "_gains", (self._lam.tolist(), self._kd.tolist(), self._kp.tolist()))
        H = self.model.input_matrix(np.zeros(self.model.n))
        object.__setattr__(self, "_h_pinv", np.linalg.pinv(H).tolist())  # u = H^+ tau (eqs. 10, 23)
        object.__setattr__(self, "_rig", tuple(self.model.rigid))
        object.__setattr__(self, "_fl", int(self.model.flexible[0]))
        object.__setattr__(self, "_row", int(self.model.unactuated[0]))

    @property
    def n_z(self) -> int:
        """Two states (rho_r, rho_r') for the on-line reference equation, none for the periodic one."""
        return 2 if self.reference == "online" else 0

    def periodic_reference(self) -> CubicSpline:
        """The periodic flexible reference of sec. 8.2 (eqs. 15-17); see ``periodic_reference_table``
        (solved on first use, then cached)."""
        return periodic_reference_table(self.model, self.trajectory, self.periodic_solver)

    def flexible_reference(self, t: float, z: np.ndarray) -> tuple[float, float, float | None]:
        """(rho_r, rho_r', rho_r'') with rho_r'' None when the reference equation gives it; the periodic one
        from ``periodic_reference``'s spline, evaluated on floats (``FloatPPoly``, the same floats)."""
        if self.reference == "online":
            return float(z[0]), float(z[1]), None
        table = self._table
        if table is None:  # the spline's pieces on floats: its values to the bit, at a tenth of the cost
            table = FloatPPoly.of(self.periodic_reference())
            object.__setattr__(self, "_table", table)
        rho, rho_d, rho_dd = table(t % float(self.trajectory.period))
        return rho, rho_d, rho_dd

    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """The on-line reference starts at the actual flexible state (no flexible error at t0)."""
        if self.reference != "online":
            return np.zeros(0)
        p = self.model.to_end_effector(q0)
        pd = self.model.end_effector_velocity(q0, qd0)
        fl = self.model.flexible[0]
        return np.array([p[fl], pd[fl]])

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(q, q') on the desired motion; the flexible part from the periodic reference or at rest."""
        pos, vel, _ = self.trajectory(t)
        p = np.zeros(self.model.n)
        pd = np.zeros(self.model.n)
        p[list(self.model.rigid)] = pos
        pd[list(self.model.rigid)] = vel
        if self.reference == "periodic":
            rho, rho_d, _ = self.flexible_reference(t, np.zeros(0))
            p[self.model.flexible[0]] = rho
            pd[self.model.flexible[0]] = rho_d
        return self.model.from_end_effector(p), self.model.psi_jacobian(p) @ pd

    def _law(self, t: float, q: list[float], qd: list[float], z: list[float]) -> dict[str, Any]:
        """The law (5)-(10) at one instant on floats, from the model's terms on floats
        (``EndEffectorFloats``, three coordinates): u, z', tau = A p_r'' + h, the errors e, e_r and the
        residual."""
        rig, fl, row = self._rig, self._fl, self._row
        p, pd, Psi, Psi_rate = self.model.end_effector_floats(q, qd)
        pos, vel, acc = (v.tolist() for v in self.trajectory(t))
        lam, kd, kp = self._gains
        e_rig = [pos[i] - p[j] for i, j in enumerate(rig)]
        vel_err = [vel[i] - pd[j] for i, j in enumerate(rig)]
        rho_r, rho_rd, rho_rdd = self.flexible_reference(t, z)
        pr_d = [0.0, 0.0, 0.0]
        e = [0.0, 0.0, 0.0]
        pr_dd = [0.0, 0.0, 0.0]
        for i, j in enumerate(rig):
            pr_d[j] = vel[i] + _dot(lam[i], e_rig)
            e[j] = e_rig[i]
            pr_dd[j] = acc[i] + _dot(lam[i], vel_err)
        pr_d[fl] = rho_rd
        e[fl] = rho_r - p[fl]
        e_r = [pr_d[0] - pd[0], pr_d[1] - pd[1], pr_d[2] - pd[2]]
        # A = M Psi, G p_r' = M Psi' p_r' + C Psi p_r' (eq. 7), h = G p_r' + Psi^-T (K_D e_r + K_P e) + K q + w
        M, C_w, forces = self.model.dynamics_floats(q, qd, _matvec(Psi, pr_d))
        A = [[M[i][0] * Psi[0][j] + M[i][1] * Psi[1][j] + M[i][2] * Psi[2][j] for j in range(3)]
             for i in range(3)]
        G_prd = _matvec(M, _matvec(Psi_rate, pr_d))
        PsiT = [[Psi[0][0], Psi[1][0], Psi[2][0]], [Psi[0][1], Psi[1][1], Psi[2][1]],
                [Psi[0][2], Psi[1][2], Psi[2][2]]]
        fb = solve3(PsiT, [_dot(kd[i], e_r) + _dot(kp[i], e) for i in range(3)])
        h = [G_prd[i] + C_w[i] + fb[i] + forces[i] for i in range(3)]
        # eq. (9): the flexible reference acceleration for which the unactuated row vanishes
        row_rdd = -(sum([A[row][j] * pr_dd[j] for j in rig]) + h[row]) / A[row][fl]
        projected = rho_rdd is not None and self.periodic_law == "projected"  # eq. (25)
        table_rdd = rho_rdd
        if rho_rdd is None or projected:
            rho_rdd = row_rdd
        pr_dd[fl] = rho_rdd
        tau = [_dot(A[i], pr_dd) + h[i] for i in range(3)]
        u = [_dot(hp, tau) for hp in self._h_pinv]  # eq. (10); eq. (23) when tau[row] != 0
        # eq. (24)'s right-hand side tau[row] = A[row, fl] (rho_d'' - row_rdd); for eq. (25) tau[row] = 0 and
        # the same value is the size of (26)'s right-hand side, M* N (row_rdd - rho_d'') up to its factor
        residual = A[row][fl] * (table_rdd - row_rdd) if projected else tau[row]
        return {"u": u, "z_dot": [rho_rd, rho_rdd], "tau": tau, "e": e, "e_r": e_r,
                "rho_r": rho_r, "row": row, "residual": residual}

    def _solve(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, Any]:
        """``_law`` at array arguments, its vectors as arrays."""
        out = self._law(t, np.asarray(q, dtype=float).tolist(), np.asarray(qd, dtype=float).tolist(),
                        np.asarray(z, dtype=float).tolist())
        for key in ("u", "z_dot", "tau", "e", "e_r"):
            out[key] = np.array(out[key])
        return out

    def evaluate_floats(self, t: float, q: list[float], qd: list[float],
                        z: list[float]) -> tuple[list[float], list[float]]:
        """``evaluate`` on floats (the closed loop's float route; the law keeps no samples)."""
        out = self._law(t, q, qd, z)
        return out["u"], out["z_dot"] if self.reference == "online" else []

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """Input (10) and the reference-equation state derivative (9)."""
        u, z_dot = self.evaluate_floats(t, np.asarray(q, dtype=float).tolist(),
                                        np.asarray(qd, dtype=float).tolist(), np.asarray(z, dtype=float).tolist())
        return ControlOutput(np.array(u), np.array(z_dot))

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """Flexible reference, errors and the residual of the unactuated row (eq. 24) at one sample."""
        out = self._solve(t, q, qd, z)
        return {"rho_r": out["rho_r"], "rho_r_dot": float(out["z_dot"][0]),
                "e_rho": float(out["e"][self.model.flexible[0]]),
                "residual": out["residual"]}
