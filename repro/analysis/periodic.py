"""Periodic solutions of periodically forced ODEs (periodic boundary-value problems).

Two solvers are provided.

* :func:`periodic_linear` for the linear system ``g' = R(t) g + s(t)`` with
  ``R`` and ``s`` of period ``T``.  Every solution is
  ``g(t) = Phi(t) g(t0) + g_p(t)`` with the principal fundamental matrix
  ``Phi`` (``Phi(t0) = I``) and the particular solution ``g_p``
  (``g_p(t0) = 0``).  Periodicity ``g(t0 + T) = g(t0)`` gives the linear
  system ``[I - Phi(t0 + T)] g(t0) = g_p(t0 + T)``, uniquely solvable iff no
  Floquet multiplier equals 1.
* :func:`periodic_shooting` for a non-linear ``x' = f(t, x)``: Newton's
  method on ``F(x0) = x(t0 + T; x0) - x0`` with the Jacobian
  ``Phi(t0 + T) - I`` from the variational equation ``Phi' = (df/dx) Phi``
  integrated alongside the state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

from repro.analysis.floquet import (
    _check_period,
    _check_time,
    _flow_at,
    _flow_end,
    _square_matrix,
    multipliers,
)

__all__ = [
    "DEFAULT_FD_STEP",
    "DEFAULT_MAX_COND",
    "PeriodicSolution",
    "ShootingSolution",
    "periodic_linear",
    "periodic_shooting",
]

MatrixFunction = Callable[[float], np.ndarray]
VectorFunction = Callable[[float], np.ndarray]
VectorField = Callable[[float, np.ndarray], np.ndarray]
JacobianFunction = Callable[[float, np.ndarray], np.ndarray]
StackedField = Callable[[float, np.ndarray], np.ndarray]  # (t, X (m, n)) -> f(t, X[i]) row by row, (m, n)
PeriodMap = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray] | None]

#: Largest accepted condition number of ``I - Phi(t0 + T)`` (see :func:`periodic_linear`).
DEFAULT_MAX_COND: float = 1e8

#: Default relative step of the central finite-difference Jacobian, ``eps ** (1/3)``:
#: it balances the ``O(h**2)`` truncation error against the ``O(eps / h)`` rounding error.
DEFAULT_FD_STEP: float = float(np.finfo(float).eps ** (1.0 / 3.0))


# ---------------------------------------------------------------------------
# small helpers
# ---------------------------------------------------------------------------


def _map_into_period(t: ArrayLike, t0: float, T: float) -> np.ndarray:
    """Map times into ``[t0, t0 + T)`` by periodicity; returns a 1-D float array."""
    times = np.atleast_1d(np.asarray(t, dtype=float))
    if times.ndim != 1:
        raise ValueError(f"t must be a scalar or a 1-D array of times, got shape {times.shape}")
    if not np.all(np.isfinite(times)):
        raise ValueError("t must contain only finite times")
    tau = t0 + np.mod(times - t0, T)
    # rounding can land exactly on t0 + T, which is the same phase as t0
    return np.where(tau >= t0 + T, t0, tau)


def _readonly(x: ArrayLike) -> np.ndarray:
    """Read-only copy of ``x`` as a numpy array."""
    arr = np.array(x, copy=True)
    arr.setflags(write=False)
    return arr


def _forcing_vector(s: VectorFunction, t: float, n: int) -> np.ndarray:
    """Evaluate ``s(t)`` and check that it is a finite vector of length ``n``."""
    v = np.asarray(s(t))
    if v.shape != (n,):
        raise ValueError(f"s({t:g}) must be a vector of shape ({n},), got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"s({t:g}) contains non-finite entries")
    return v


def _relative_condition(Phi_T: np.ndarray) -> float:
    """Condition number of ``I - Phi_T`` relative to the scale of the monodromy.

    Returns ``max(1, ||Phi_T||_2) / sigma_min(I - Phi_T)``.  Unlike the plain
    ``cond(I - Phi_T)`` this is not fooled when ``Phi_T = I + noise`` (the
    plain condition number of pure integration noise can be small).
    """
    n = Phi_T.shape[0]
    sigma = np.linalg.svd(np.eye(n) - Phi_T, compute_uv=False)
    sigma_min = float(sigma[-1])
    if sigma_min <= 0.0:
        return math.inf
    return max(1.0, float(np.linalg.norm(Phi_T, 2))) / sigma_min


def _linear_rhs(R: MatrixFunction, s: VectorFunction) -> VectorField:
    """Right-hand side ``g' = R(t) g + s(t)``."""

    def rhs(t: float, g: np.ndarray) -> np.ndarray:
        return np.asarray(R(t)) @ g + np.asarray(s(t))

    return rhs


def _augmented_linear_rhs(R: MatrixFunction, s: VectorFunction, n: int) -> VectorField:
    """Right-hand side of ``(Phi, g_p)' = (R Phi, R g_p + s)``, ``Phi`` flattened first."""
    nn = n * n

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        Rt = np.asarray(R(t))
        dPhi = Rt @ y[:nn].reshape(n, n)
        dg = Rt @ y[nn:] + np.asarray(s(t))
        return np.concatenate((dPhi.reshape(-1), dg))

    return rhs


def _fd_abscissae(x: np.ndarray, rel_step: float) -> np.ndarray:
    """The ``2n`` abscissae of the central differences at ``x``: rows ``x + h_j e_j``, ``x - h_j e_j``
    for ``j = 0, ..., n-1`` in turn, with the step ``h_j = rel_step * max(1, |x_j|)``."""
    n = x.size
    X = np.tile(x, (2 * n, 1))
    for j in range(n):
        h = rel_step * max(1.0, abs(float(x[j])))
        X[2 * j, j] += h
        X[2 * j + 1, j] -= h
    return X


def _fd_columns(F: np.ndarray, X: np.ndarray) -> np.ndarray:
    """The central-difference Jacobian from ``F[i] = f(t, X[i])`` at the abscissae of
    :func:`_fd_abscissae`: column ``j`` is ``(F[2j] - F[2j+1]) / (X[2j, j] - X[2j+1, j])``, the actual
    (floating-point) difference of the two abscissae as denominator."""
    n = X.shape[1]
    steps = X[0::2][np.arange(n), np.arange(n)] - X[1::2][np.arange(n), np.arange(n)]
    return (F[0::2] - F[1::2]).T / steps


def _fd_jacobian(f: VectorField, t: float, x: np.ndarray, rel_step: float) -> np.ndarray:
    """Central finite-difference Jacobian ``df/dx`` at ``(t, x)`` (:func:`_fd_abscissae`,
    :func:`_fd_columns`), ``f`` called at each abscissa."""
    X = _fd_abscissae(x, rel_step)
    return _fd_columns(np.array([np.asarray(f(t, xi)) for xi in X]), X)


def _variational_rhs(f: VectorField, jac: JacobianFunction, n: int) -> VectorField:
    """Right-hand side of ``(x, Phi)' = (f(t, x), J(t, x) Phi)``, ``x`` first."""

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        x = y[:n]
        dPhi = np.asarray(jac(t, x)) @ y[n:].reshape(n, n)
        return np.concatenate((np.asarray(f(t, x)), dPhi.reshape(-1)))

    return rhs


def _stacked_variational_rhs(f_stacked: StackedField, n: int, rel_step: float) -> VectorField:
    """:func:`_variational_rhs` with the finite-difference Jacobian of :func:`_fd_jacobian`, the state
    and the ``2n`` abscissae given to ``f_stacked`` in one call."""

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        x = y[:n]
        X = _fd_abscissae(x, rel_step)
        F = np.asarray(f_stacked(t, np.vstack((x, X))))
        dPhi = _fd_columns(F[1:], X) @ y[n:].reshape(n, n)
        return np.concatenate((F[0], dPhi.reshape(-1)))

    return rhs


# ---------------------------------------------------------------------------
# linear periodic problem
# ---------------------------------------------------------------------------


class _PeriodicOrbit:
    """What a periodic solution offers once its initial state is known (shared by both solvers)."""

    t0: float
    period: float
    initial_state: np.ndarray
    monodromy: np.ndarray
    rtol: float
    atol: float
    method: str

    def _field(self) -> VectorField:  # pragma: no cover - interface
        raise NotImplementedError

    def __post_init__(self) -> None:
        object.__setattr__(self, "initial_state", _readonly(self.initial_state))
        object.__setattr__(self, "monodromy", _readonly(self.monodromy))

    @property
    def multipliers(self) -> np.ndarray:
        """Floquet multipliers of the orbit's linearisation (decreasing modulus)."""
        return multipliers(self.monodromy)

    def evaluate(self, t: ArrayLike) -> np.ndarray:
        """The periodic solution at the times ``t``.

        Parameters
        ----------
        t : array_like
            Scalar or 1-D array of times, mapped into ``[t0, t0 + T)`` by periodicity before
            integrating from ``initial_state``.

        Returns
        -------
        numpy.ndarray
            Array of shape ``(len(t), n)`` (``(1, n)`` for a scalar).
        """
        tau = _map_into_period(t, self.t0, self.period)
        return _flow_at(self._field(), self.t0, np.asarray(self.initial_state, dtype=float), tau,
                        rtol=self.rtol, atol=self.atol, method=self.method)

    def derivative(self, t: ArrayLike) -> np.ndarray:
        """Time derivative of the solution, the vector field along it, at the times ``t``.

        Returns
        -------
        numpy.ndarray
            Array of shape ``(len(t), n)``.
        """
        tau = _map_into_period(t, self.t0, self.period)
        x = self.evaluate(tau)
        f = self._field()
        return np.array([np.asarray(f(float(ti), xi)) for ti, xi in zip(tau, x)]).reshape(x.shape)


@dataclass(frozen=True, eq=False)
class PeriodicSolution(_PeriodicOrbit):
    """The unique ``T``-periodic solution of ``g' = R(t) g + s(t)``.

    Attributes
    ----------
    t0 : float
        Base time of the period.
    period : float
        Period ``T``.
    initial_state : numpy.ndarray
        ``g(t0)``, shape ``(n,)``.
    monodromy : numpy.ndarray
        ``Phi(t0 + T)`` of the homogeneous system, shape ``(n, n)``.
    periodicity_residual : float
        ``max |g(t0 + T) - g(t0)|`` from an independent integration of the
        full system over one period starting at ``initial_state``.
    R, s : callable
        The coefficient matrix and forcing (kept to evaluate the solution).
    rtol, atol : float
        Tolerances used by :meth:`evaluate`.
    method : str
        Integration method used by :meth:`evaluate`.
    """

    t0: float
    period: float
    initial_state: np.ndarray
    monodromy: np.ndarray
    periodicity_residual: float
    R: MatrixFunction = field(repr=False)
    s: VectorFunction = field(repr=False)
    rtol: float = 1e-10
    atol: float = 1e-12
    method: str = "DOP853"

    def _field(self) -> VectorField:
        return _linear_rhs(self.R, self.s)


def periodic_linear(
    R: MatrixFunction,
    s: VectorFunction,
    T: float,
    t0: float = 0.0,
    *,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    method: str = "DOP853",
    max_cond: float = DEFAULT_MAX_COND,
) -> PeriodicSolution:
    """Periodic solution of the linear system ``g' = R(t) g + s(t)``.

    ``Phi`` and ``g_p`` are integrated together over one period in a single
    :func:`scipy.integrate.solve_ivp` call; then
    ``[I - Phi(t0 + T)] g(t0) = g_p(t0 + T)`` is solved.

    Parameters
    ----------
    R : callable
        ``R(t)`` returning the ``n x n`` matrix, period ``T``.
    s : callable
        ``s(t)`` returning the length-``n`` forcing, period ``T``.
    T : float
        Period, finite and strictly positive.
    t0 : float, optional
        Base time of the period.
    rtol, atol : float, optional
        Tolerances for :func:`scipy.integrate.solve_ivp`.
    method : str, optional
        Integration method, default ``"DOP853"``.
    max_cond : float, optional
        Largest accepted condition number
        ``max(1, ||Phi(t0+T)||_2) / sigma_min(I - Phi(t0+T))``.  The relative
        error of ``g(t0)`` is roughly this number times the integration
        error (``~rtol``), so the default ``1e8`` keeps it near ``1e-2`` at
        worst for ``rtol = 1e-10``.

    Returns
    -------
    PeriodicSolution
        The periodic solution.

    Raises
    ------
    ValueError
        For bad arguments, or if ``I - Phi(t0 + T)`` is singular or nearly so
        (condition number above ``max_cond``): then a Floquet multiplier is
        numerically 1 and no unique periodic solution exists.
    RuntimeError
        If the integration fails.
    """
    T = _check_period(T)
    t0 = _check_time(t0)
    if not max_cond > 1.0:
        raise ValueError(f"max_cond must be > 1, got {max_cond!r}")
    R0 = _square_matrix(R, t0, name="R")
    n = R0.shape[0]
    _forcing_vector(s, t0, n)

    y0 = np.concatenate((np.eye(n).reshape(-1), np.zeros(n)))
    y_end = _flow_end(
        _augmented_linear_rhs(R, s, n), t0, t0 + T, y0, rtol=rtol, atol=atol, method=method
    )
    Phi_T = y_end[: n * n].reshape(n, n)
    gp_T = y_end[n * n :]

    cond = _relative_condition(Phi_T)
    if not cond <= max_cond:
        raise ValueError(
            f"I - Phi(t0+T) is singular or nearly so (condition number {cond:.3e} > "
            f"max_cond = {max_cond:.1e}): a Floquet multiplier equals 1 and no unique "
            f"periodic solution exists"
        )
    g0 = np.linalg.solve(np.eye(n) - Phi_T, gp_T)

    g_end = _flow_end(_linear_rhs(R, s), t0, t0 + T, g0, rtol=rtol, atol=atol, method=method)
    residual = float(np.max(np.abs(g_end - g0)))
    return PeriodicSolution(
        t0=t0,
        period=T,
        initial_state=g0,
        monodromy=Phi_T,
        periodicity_residual=residual,
        R=R,
        s=s,
        rtol=rtol,
        atol=atol,
        method=method,
    )


# ---------------------------------------------------------------------------
# non-linear shooting
# ---------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ShootingSolution(_PeriodicOrbit):
    """Result of :func:`periodic_shooting` for ``x' = f(t, x)``.

    Attributes
    ----------
    t0 : float
        Base time of the period.
    period : float
        Period ``T``.
    initial_state : numpy.ndarray
        Last Newton iterate ``x(t0)``, shape ``(n,)``.
    monodromy : numpy.ndarray
        ``d x(t0 + T) / d x0`` at ``initial_state`` (from the variational
        equation); its eigenvalues are the Floquet multipliers of the orbit.
        All ``NaN`` if the integration failed there.
    periodicity_residual : float
        ``max |x(t0 + T) - x(t0)|`` from a plain integration of ``f`` (the
        same integration :meth:`evaluate` uses), ``inf`` on failure.
    iterations : int
        Number of Newton steps taken.
    converged : bool
        Whether the Newton residual dropped to ``tol``.
    message : str
        Human-readable reason for stopping.
    f : callable
        The vector field (kept to evaluate the orbit).
    rtol, atol : float
        Tolerances used by :meth:`evaluate`.
    method : str
        Integration method used by :meth:`evaluate`.
    """

    t0: float
    period: float
    initial_state: np.ndarray
    monodromy: np.ndarray
    periodicity_residual: float
    iterations: int
    converged: bool
    message: str
    f: VectorField = field(repr=False)
    rtol: float = 1e-10
    atol: float = 1e-12
    method: str = "DOP853"

    def _field(self) -> VectorField:
        return self.f

def _is_int_at_least(value: object, minimum: int) -> bool:
    """Whether ``value`` is an integer (not a bool) ``>= minimum``."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        return False
    return int(value) >= minimum


def _check_shooting_args(
    f: VectorField,
    T: float,
    x0_guess: ArrayLike,
    t0: float,
    tol: float,
    max_iter: int,
    max_halvings: int,
    fd_step: float,
) -> tuple[float, float, np.ndarray]:
    """Validate the arguments of :func:`periodic_shooting`; return ``(T, t0, x0)``."""
    T = _check_period(T)
    t0 = _check_time(t0)
    x0 = np.array(x0_guess, dtype=float)
    if x0.ndim != 1 or x0.size == 0:
        raise ValueError(f"x0_guess must be a non-empty 1-D vector, got shape {x0.shape}")
    if not np.all(np.isfinite(x0)):
        raise ValueError("x0_guess contains non-finite entries")
    if not (math.isfinite(tol) and tol > 0.0):
        raise ValueError(f"tol must be a positive finite number, got {tol!r}")
    if not _is_int_at_least(max_iter, 1):
        raise ValueError(f"max_iter must be a positive integer, got {max_iter!r}")
    if not _is_int_at_least(max_halvings, 0):
        raise ValueError(f"max_halvings must be a non-negative integer, got {max_halvings!r}")
    if not (math.isfinite(fd_step) and fd_step > 0.0):
        raise ValueError(f"fd_step must be a positive finite number, got {fd_step!r}")
    f0 = np.asarray(f(t0, x0))
    if f0.shape != x0.shape:
        raise ValueError(
            f"f(t0, x0) must return shape {x0.shape} like x0_guess, got {f0.shape}"
        )
    return T, t0, x0


def _period_map(
    rhs: VectorField,
    t0: float,
    T: float,
    x0: np.ndarray,
    *,
    rtol: float,
    atol: float,
    method: str,
) -> tuple[np.ndarray, np.ndarray] | None:
    """``(F, M)``: residual ``x(t0+T) - x0`` and monodromy at ``x0``; ``None`` on failure."""
    n = x0.size
    y0 = np.concatenate((x0, np.eye(n).reshape(-1)))
    from scipy.integrate import solve_ivp  # on first use: not loaded by every command

    sol = solve_ivp(rhs, (t0, t0 + T), y0, method=method, rtol=rtol, atol=atol)
    if not sol.success or not np.all(np.isfinite(sol.y[:, -1])):
        return None
    y_end = sol.y[:, -1]
    return y_end[:n] - x0, y_end[n:].reshape(n, n)


def _newton_step(M: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Solve ``(M - I) dx = -F``; least squares (minimum norm) if singular."""
    J = M - np.eye(M.shape[0])
    try:
        return np.linalg.solve(J, -F)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(J, -F, rcond=None)[0]


@dataclass(frozen=True, eq=False)
class _NewtonOutcome:
    """Final state of :func:`_damped_newton`."""

    x: np.ndarray
    monodromy: np.ndarray
    residual: float
    iterations: int
    converged: bool
    message: str


def _line_search(
    period_map: PeriodMap,
    x: np.ndarray,
    step: np.ndarray,
    residual: float,
    max_halvings: int,
) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray]] | None:
    """First ``x + 2**-k step`` (``k <= max_halvings``) lowering ``max |F|``, or ``None``."""
    lam = 1.0
    for _ in range(max_halvings + 1):
        trial = x + lam * step
        evaluation = period_map(trial)
        if evaluation is not None and float(np.max(np.abs(evaluation[0]))) < residual:
            return trial, evaluation
        lam *= 0.5
    return None


def _damped_newton(
    period_map: PeriodMap,
    x0: np.ndarray,
    tol: float,
    max_iter: int,
    max_halvings: int,
) -> _NewtonOutcome:
    """Backtracking Newton iteration on ``F(x) = 0`` with ``F, M = period_map(x)``."""
    n = x0.size
    evaluation = period_map(x0)
    if evaluation is None:
        message = "integration failed at the initial guess"
        return _NewtonOutcome(x0, np.full((n, n), np.nan), math.inf, 0, False, message)
    x, (F, M) = x0, evaluation
    residual = float(np.max(np.abs(F)))
    iterations = 0
    while residual > tol:
        if iterations >= max_iter:
            message = f"no convergence in {max_iter} iterations (residual {residual:.3e})"
            return _NewtonOutcome(x, M, residual, iterations, False, message)
        accepted = _line_search(period_map, x, _newton_step(M, F), residual, max_halvings)
        iterations += 1
        if accepted is None:
            message = f"Newton stagnated after {iterations} iterations (residual {residual:.3e})"
            return _NewtonOutcome(x, M, residual, iterations, False, message)
        x, (F, M) = accepted
        residual = float(np.max(np.abs(F)))
    message = f"converged in {iterations} iterations (residual {residual:.3e})"
    return _NewtonOutcome(x, M, residual, iterations, True, message)


def periodic_shooting(
    f: VectorField,
    T: float,
    x0_guess: ArrayLike,
    t0: float = 0.0,
    *,
    tol: float = 1e-10,
    max_iter: int = 50,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    method: str = "DOP853",
    jac: JacobianFunction | None = None,
    fd_step: float = DEFAULT_FD_STEP,
    max_halvings: int = 10,
    f_stacked: StackedField | None = None,
) -> ShootingSolution:
    """``T``-periodic orbit of ``x' = f(t, x)`` by Newton shooting.

    Newton's method is applied to ``F(x0) = x(t0 + T; x0) - x0`` with the
    Jacobian ``Phi(t0 + T) - I``, where ``Phi`` solves the variational
    equation ``Phi' = (df/dx)(t, x(t)) Phi``, ``Phi(t0) = I``, integrated
    together with the state.  Each step is backtracked (halved up to
    ``max_halvings`` times) until the residual ``max |F|`` decreases.

    Parameters
    ----------
    f : callable
        Vector field ``f(t, x)``, of period ``T`` in ``t``.
    T : float
        Period, finite and strictly positive.
    x0_guess : array_like
        Initial guess for ``x(t0)``, shape ``(n,)``.
    t0 : float, optional
        Base time of the period.
    tol : float, optional
        Convergence threshold on the Newton residual ``max |F(x0)|``.
    max_iter : int, optional
        Largest number of Newton steps.
    rtol, atol : float, optional
        Tolerances for :func:`scipy.integrate.solve_ivp`.
    method : str, optional
        Integration method, default ``"DOP853"``.
    jac : callable, optional
        Analytic Jacobian ``jac(t, x) = df/dx``.  If omitted, central finite
        differences with step ``fd_step * max(1, |x_j|)`` are used.
    fd_step : float, optional
        Relative finite-difference step, default ``eps ** (1/3) ~ 6e-6``
        (truncation error ``O(h**2)`` balanced against rounding
        ``O(eps / h)``).  Jacobian errors only slow Newton down; they do not
        change the converged orbit.
    max_halvings : int, optional
        Largest number of step halvings in the backtracking line search.
    f_stacked : callable, optional
        ``f_stacked(t, X)``: ``f`` at the states ``X`` (m, n) at one time, row by row the values of
        ``f``. Without ``jac``, the variational equation then takes the state and the ``2n`` abscissae
        of the finite differences in one call (the same differences, fewer calls).

    Returns
    -------
    ShootingSolution
        The last iterate; ``converged`` tells whether ``tol`` was reached and
        ``message`` why the iteration stopped.

    Raises
    ------
    ValueError
        Only for bad arguments (non-convergence is reported through
        ``converged = False``).
    """
    T, t0, x0 = _check_shooting_args(f, T, x0_guess, t0, tol, max_iter, max_halvings, fd_step)
    n = x0.size

    def jacobian(t: float, x: np.ndarray) -> np.ndarray:
        return _fd_jacobian(f, t, x, fd_step)

    if jac is None and f_stacked is not None:
        rhs = _stacked_variational_rhs(f_stacked, n, fd_step)
    else:
        rhs = _variational_rhs(f, jac if jac is not None else jacobian, n)

    def period_map(x: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        return _period_map(rhs, t0, T, x, rtol=rtol, atol=atol, method=method)

    outcome = _damped_newton(period_map, x0, tol, max_iter, max_halvings)
    x = outcome.x

    try:
        x_end = _flow_end(f, t0, t0 + T, x, rtol=rtol, atol=atol, method=method)
        residual = float(np.max(np.abs(x_end - x)))
    except RuntimeError:
        residual = math.inf
    if not math.isfinite(residual):
        residual = math.inf
    return ShootingSolution(
        t0=t0,
        period=T,
        initial_state=x,
        monodromy=outcome.monodromy,
        periodicity_residual=residual,
        iterations=outcome.iterations,
        converged=outcome.converged,
        message=outcome.message,
        f=f,
        rtol=rtol,
        atol=atol,
        method=method,
    )
