"""Floquet theory for linear systems with periodic coefficients.

The system is ``x'(t) = A(t) x(t)`` with ``A(t + T) = A(t)``.  Its principal
fundamental matrix ``Phi(t, t0)`` solves the matrix ODE
``Phi' = A(t) Phi`` with ``Phi(t0, t0) = I``; the *monodromy matrix* is
``Phi(t0 + T, t0)``.  Its eigenvalues, the Floquet (characteristic)
multipliers, decide the stability of the zero solution: all of modulus
``< 1`` means asymptotically stable, any of modulus ``> 1`` means unstable.

All integration is done with :func:`scipy.integrate.solve_ivp` on the
flattened (row-major) matrix ``Phi``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "DEFAULT_STABILITY_TOL",
    "FloquetResult",
    "characteristic_exponents",
    "floquet",
    "fundamental_matrix",
    "monodromy",
    "multipliers",
]

MatrixFunction = Callable[[float], np.ndarray]
OdeRhs = Callable[[float, np.ndarray], np.ndarray]

#: Default tolerance on ``|mu| - 1`` used by :meth:`FloquetResult.classify`.
DEFAULT_STABILITY_TOL: float = 1e-6


# ---------------------------------------------------------------------------
# validation helpers
# ---------------------------------------------------------------------------


def _check_period(T: float) -> float:
    """Return ``T`` as a float, raising ``ValueError`` unless it is finite and > 0."""
    value = float(T)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"period T must be a positive finite number, got {T!r}")
    return value


def _check_time(t: float, name: str = "t0") -> float:
    """Return ``t`` as a float, raising ``ValueError`` unless it is finite."""
    value = float(t)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {t!r}")
    return value


def _square_matrix(A: MatrixFunction, t: float, name: str = "A") -> np.ndarray:
    """Evaluate ``A(t)`` and check that it is a finite, non-empty square matrix."""
    M = np.asarray(A(t))
    if M.ndim != 2 or M.shape[0] != M.shape[1]:
        raise ValueError(
            f"{name}({t:g}) must be a square 2-D matrix, got an array of shape {M.shape}"
        )
    if M.shape[0] == 0:
        raise ValueError(f"{name}({t:g}) must not be empty")
    if not np.all(np.isfinite(M)):
        raise ValueError(f"{name}({t:g}) contains non-finite entries")
    return M


# ---------------------------------------------------------------------------
# integration helpers
# ---------------------------------------------------------------------------


def _matrix_rhs(A: MatrixFunction, n: int) -> OdeRhs:
    """Right-hand side of the flattened matrix ODE ``Phi' = A(t) Phi``."""

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return (np.asarray(A(t)) @ y.reshape(n, n)).reshape(-1)

    return rhs


def _flow_at(
    rhs: OdeRhs,
    t0: float,
    y0: np.ndarray,
    times: np.ndarray,
    *,
    rtol: float,
    atol: float,
    method: str,
) -> np.ndarray:
    """States of ``y' = rhs(t, y)``, ``y(t0) = y0`` at arbitrary ``times``.

    Times after ``t0`` are reached by one forward integration, times before
    ``t0`` by one backward integration; ``t == t0`` returns ``y0`` exactly.

    Parameters
    ----------
    rhs : callable
        ``rhs(t, y)`` returning an array shaped like ``y``.
    t0 : float
        Initial time.
    y0 : numpy.ndarray
        Initial state, shape ``(m,)``.
    times : numpy.ndarray
        1-D array of requested times, any order, duplicates allowed.
    rtol, atol : float
        Tolerances passed to :func:`scipy.integrate.solve_ivp`.
    method : str
        Integration method passed to :func:`scipy.integrate.solve_ivp`.

    Returns
    -------
    numpy.ndarray
        Array of shape ``(len(times), m)``.

    Raises
    ------
    RuntimeError
        If the integrator reports a failure.
    """
    out = np.empty((times.size, y0.size), dtype=y0.dtype)
    out[times == t0] = y0
    from scipy.integrate import solve_ivp  # on first use: not loaded by every command

    for mask in (times > t0, times < t0):
        if not np.any(mask):
            continue
        unique, inverse = np.unique(times[mask], return_inverse=True)
        forward = bool(unique[0] > t0)
        grid = unique if forward else unique[::-1]
        sol = solve_ivp(
            rhs,
            (t0, float(grid[-1])),
            y0,
            method=method,
            t_eval=grid,
            rtol=rtol,
            atol=atol,
        )
        if not sol.success:
            raise RuntimeError(f"integration from t={t0:g} failed: {sol.message}")
        values = sol.y.T if forward else sol.y.T[::-1]
        out[mask] = values[inverse.reshape(-1)]
    return out


def _flow_end(
    rhs: OdeRhs,
    t0: float,
    t1: float,
    y0: np.ndarray,
    *,
    rtol: float,
    atol: float,
    method: str,
) -> np.ndarray:
    """State at ``t1`` of ``y' = rhs(t, y)``, ``y(t0) = y0`` (raises ``RuntimeError`` on failure)."""
    from scipy.integrate import solve_ivp  # on first use: not loaded by every command

    sol = solve_ivp(rhs, (t0, t1), y0, method=method, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"integration from t={t0:g} to t={t1:g} failed: {sol.message}")
    return sol.y[:, -1]


def _identity_state(A0: np.ndarray) -> np.ndarray:
    """Flattened identity matrix with the dtype needed for ``A0`` (real or complex)."""
    n = A0.shape[0]
    dtype = np.result_type(A0.dtype, np.float64)
    return np.eye(n, dtype=dtype).reshape(-1)


# ---------------------------------------------------------------------------
# public API
# ---------------------------------------------------------------------------


def monodromy(
    A: MatrixFunction,
    T: float,
    t0: float = 0.0,
    *,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    method: str = "DOP853",
) -> np.ndarray:
    """Monodromy matrix ``Phi(t0 + T, t0)`` of ``x' = A(t) x``.

    Parameters
    ----------
    A : callable
        ``A(t)`` returning the ``n x n`` coefficient matrix; assumed
        ``T``-periodic (periodicity is not checked).
    T : float
        Period, finite and strictly positive.
    t0 : float, optional
        Base time of the period, default ``0``.
    rtol, atol : float, optional
        Tolerances for :func:`scipy.integrate.solve_ivp`.
    method : str, optional
        Integration method, default ``"DOP853"``.

    Returns
    -------
    numpy.ndarray
        The ``n x n`` monodromy matrix.

    Raises
    ------
    ValueError
        If ``T`` is not a positive finite number, ``t0`` is not finite or
        ``A(t0)`` is not a finite square matrix.
    RuntimeError
        If the integration fails.
    """
    T = _check_period(T)
    t0 = _check_time(t0)
    A0 = _square_matrix(A, t0)
    n = A0.shape[0]
    y_end = _flow_end(
        _matrix_rhs(A, n), t0, t0 + T, _identity_state(A0), rtol=rtol, atol=atol, method=method
    )
    return y_end.reshape(n, n)


def fundamental_matrix(
    A: MatrixFunction,
    t_eval: ArrayLike,
    t0: float = 0.0,
    *,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    method: str = "DOP853",
) -> np.ndarray:
    """Principal fundamental matrix ``Phi(t, t0)`` at the requested times.

    Parameters
    ----------
    A : callable
        ``A(t)`` returning the ``n x n`` coefficient matrix.
    t_eval : array_like
        1-D array of times (any order; times before ``t0`` are reached by
        backward integration).
    t0 : float, optional
        Time at which ``Phi(t0, t0) = I``.
    rtol, atol : float, optional
        Tolerances for :func:`scipy.integrate.solve_ivp`.
    method : str, optional
        Integration method, default ``"DOP853"``.

    Returns
    -------
    numpy.ndarray
        Array of shape ``(len(t_eval), n, n)``.

    Raises
    ------
    ValueError
        If ``t_eval`` is not a 1-D array of finite times or ``A(t0)`` is not
        a finite square matrix.
    RuntimeError
        If the integration fails.
    """
    t0 = _check_time(t0)
    times = np.asarray(t_eval, dtype=float)
    if times.ndim != 1:
        raise ValueError(f"t_eval must be a 1-D array of times, got shape {times.shape}")
    if not np.all(np.isfinite(times)):
        raise ValueError("t_eval must contain only finite times")
    A0 = _square_matrix(A, t0)
    n = A0.shape[0]
    states = _flow_at(
        _matrix_rhs(A, n), t0, _identity_state(A0), times, rtol=rtol, atol=atol, method=method
    )
    return states.reshape(times.size, n, n)


def multipliers(Phi: ArrayLike) -> np.ndarray:
    """Floquet multipliers: eigenvalues of a monodromy matrix.

    Parameters
    ----------
    Phi : array_like
        Square monodromy matrix.

    Returns
    -------
    numpy.ndarray
        Complex eigenvalues sorted by decreasing modulus (ties broken by
        decreasing imaginary part, so a conjugate pair lists ``+i`` first).

    Raises
    ------
    ValueError
        If ``Phi`` is not a non-empty square matrix.
    """
    M = np.asarray(Phi)
    if M.ndim != 2 or M.shape[0] != M.shape[1] or M.shape[0] == 0:
        raise ValueError(f"Phi must be a non-empty square matrix, got shape {M.shape}")
    mu = np.linalg.eigvals(M).astype(complex)
    order = np.lexsort((-mu.imag, -np.abs(mu)))
    return mu[order]


def characteristic_exponents(mu: ArrayLike, T: float) -> np.ndarray:
    """Floquet (characteristic) exponents ``log(mu) / T``.

    Parameters
    ----------
    mu : array_like
        Floquet multipliers (non-zero).
    T : float
        Period, finite and strictly positive.

    Returns
    -------
    numpy.ndarray
        Complex exponents (principal branch of the logarithm, so imaginary
        parts are only defined modulo ``2 pi / T``).  The real parts are the
        Lyapunov exponents ``log|mu| / T``.

    Raises
    ------
    ValueError
        If ``T`` is not a positive finite number.
    """
    T = _check_period(T)
    return np.log(np.asarray(mu, dtype=complex)) / T


@dataclass(frozen=True, eq=False)
class FloquetResult:
    """Monodromy matrix and multipliers of a periodic linear system.

    Arrays are stored as read-only copies.  Equality is identity (arrays
    make field-wise ``==`` ambiguous).

    Attributes
    ----------
    monodromy : numpy.ndarray
        Monodromy matrix ``Phi(t0 + T, t0)``.
    multipliers : numpy.ndarray
        Its eigenvalues, sorted by decreasing modulus.
    period : float
        The period ``T``.
    """

    monodromy: np.ndarray
    multipliers: np.ndarray
    period: float

    def __post_init__(self) -> None:
        for name in ("monodromy", "multipliers"):
            arr = np.array(getattr(self, name), copy=True)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        object.__setattr__(self, "period", _check_period(self.period))

    @property
    def spectral_radius(self) -> float:
        """Largest multiplier modulus, ``max |mu|``."""
        return float(np.max(np.abs(self.multipliers)))

    @property
    def exponents(self) -> np.ndarray:
        """Characteristic exponents ``log(mu) / T`` (see :func:`characteristic_exponents`)."""
        return characteristic_exponents(self.multipliers, self.period)

    def classify(self, tol: float = DEFAULT_STABILITY_TOL) -> str:
        """Spectral stability verdict for the zero solution.

        Parameters
        ----------
        tol : float, optional
            Non-negative tolerance on ``|mu| - 1``.

        Returns
        -------
        str
            ``"asymptotically stable"`` if every ``|mu| < 1 - tol``,
            ``"unstable"`` if some ``|mu| > 1 + tol``, otherwise
            ``"marginal"`` (multipliers on the unit circle within ``tol``;
            the linear test is inconclusive there, e.g. a non-trivial
            Jordan block at ``mu = 1`` gives linear growth).

        Raises
        ------
        ValueError
            If ``tol`` is negative or not finite.
        """
        if not math.isfinite(tol) or tol < 0.0:
            raise ValueError(f"tol must be a non-negative finite number, got {tol!r}")
        radii = np.abs(self.multipliers)
        if np.all(radii < 1.0 - tol):
            return "asymptotically stable"
        if np.any(radii > 1.0 + tol):
            return "unstable"
        return "marginal"

    @property
    def stability(self) -> str:
        """:meth:`classify` with the default tolerance :data:`DEFAULT_STABILITY_TOL`."""
        return self.classify()


def floquet(
    A: MatrixFunction,
    T: float,
    t0: float = 0.0,
    *,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    method: str = "DOP853",
) -> FloquetResult:
    """Floquet analysis of ``x' = A(t) x`` with ``A`` of period ``T``.

    Parameters
    ----------
    A : callable
        ``A(t)`` returning the ``n x n`` coefficient matrix.
    T : float
        Period, finite and strictly positive.
    t0 : float, optional
        Base time of the period.
    rtol, atol : float, optional
        Tolerances for :func:`scipy.integrate.solve_ivp`.
    method : str, optional
        Integration method, default ``"DOP853"``.

    Returns
    -------
    FloquetResult
        Monodromy matrix, sorted multipliers and period.

    Raises
    ------
    ValueError
        As for :func:`monodromy`.
    """
    Phi = monodromy(A, T, t0, rtol=rtol, atol=atol, method=method)
    return FloquetResult(monodromy=Phi, multipliers=multipliers(Phi), period=float(T))
