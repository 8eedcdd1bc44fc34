"""The Fourier basis of the function approximation technique (FAT) of fat2010, eq. (20).

FAT writes each time-varying unknown (an entry of D, C, g or h) as ``f(t) = w^T z(t) + eps(t)`` with a
weight vector ``w`` and a vector ``z(t)`` of the first ``n_terms`` orthonormal basis functions; the paper
(sec. 3) uses the first 41 terms of a Fourier series. Here, for an odd ``n_terms = 2 N + 1`` and period
``T``, the basis is ordered by frequency, cosine before sine::

    z(t) = [1/sqrt(T),
            sqrt(2/T) cos(2 pi t/T),   sqrt(2/T) sin(2 pi t/T),
            ...,
            sqrt(2/T) cos(2 pi N t/T), sqrt(2/T) sin(2 pi N t/T)]

(entry ``2k - 1`` is the cosine and entry ``2k`` the sine of harmonic ``k``), which is orthonormal in
``L2(t0, t0 + T)``: ``int z z^T dt = I`` over any period. The best ``L2`` approximation of ``f`` in the span
is then ``z(t)^T w`` with ``w = int z(t) f(t) dt`` (``fourier_coefficients``).
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

from repro.models.base import require_positive


def _check_n_terms(n_terms: int) -> int:
    """``n_terms`` as an int, or ``ValueError`` naming ``controller.n_terms``."""
    if isinstance(n_terms, bool) or not isinstance(n_terms, numbers.Integral) or n_terms <= 0 \
            or n_terms % 2 == 0:
        raise ValueError(f"controller.n_terms must be a positive odd integer (2 N + 1), got {n_terms!r}")
    return int(n_terms)


def _check_period(period: float) -> float:
    """``period`` as a float, or ``ValueError`` naming ``controller.period``."""
    try:
        value = float(period)
    except (TypeError, ValueError):
        raise ValueError(f"controller.period must be a finite number > 0, got {period!r}") from None
    require_positive("controller.period", value)
    return value


def fourier_basis_matrix(t: ArrayLike, n_terms: int, period: float) -> np.ndarray:
    """The orthonormal Fourier basis (eq. (20)) at every time of ``t``.

    Parameters
    ----------
    t : array_like, shape (k,) or scalar
        Times [s].
    n_terms : int
        Number of basis functions, odd: ``2 N + 1`` (``N`` harmonics).
    period : float
        Period ``T`` [s] of the basis.

    Returns
    -------
    ndarray, shape (k, n_terms)
        Row ``i`` is ``z(t[i])`` (a scalar ``t`` gives one row).

    Raises
    ------
    ValueError
        If ``n_terms`` is not a positive odd integer (``controller.n_terms``) or ``period`` is not
        finite and positive (``controller.period``).
    """
    n_terms = _check_n_terms(n_terms)
    period = _check_period(period)
    tt = np.atleast_1d(np.asarray(t, dtype=float)).ravel()
    n_harm = (n_terms - 1) // 2
    Z = np.empty((tt.size, n_terms))
    Z[:, 0] = 1.0 / np.sqrt(period)
    if n_harm:
        k = np.arange(1, n_harm + 1)
        phase = (2.0 * np.pi / period) * np.outer(tt, k)
        scale = np.sqrt(2.0 / period)
        Z[:, 1::2] = scale * np.cos(phase)
        Z[:, 2::2] = scale * np.sin(phase)
    return Z


def fourier_basis(t: ArrayLike, n_terms: int, period: float) -> np.ndarray:
    """The orthonormal Fourier basis vector z(t) of eq. (20).

    Parameters
    ----------
    t : float or array_like
        Time [s]; an array gives one row per time (as ``fourier_basis_matrix``).
    n_terms : int
        Number of basis functions, odd: ``2 N + 1``.
    period : float
        Period ``T`` [s].

    Returns
    -------
    ndarray
        Shape (n_terms,) for a scalar ``t``: ``[1/sqrt(T), sqrt(2/T) cos(2 pi k t/T),
        sqrt(2/T) sin(2 pi k t/T) for k = 1..N]``; shape (len(t), n_terms) for a 1-D ``t``.

    Raises
    ------
    ValueError
        For an even or non-positive ``n_terms`` or a non-positive ``period``.
    """
    Z = fourier_basis_matrix(t, n_terms, period)
    return Z[0] if np.ndim(t) == 0 else Z


@dataclass(frozen=True)
class FourierBasis:
    """z(t) of eq. (20) for one ``n_terms`` and ``period``, its constants computed once: the per-evaluation
    route of the FAT controller, the same arithmetic (hence the same values) as ``fourier_basis``."""

    n_terms: int
    period: float
    _k: np.ndarray = field(init=False, repr=False, compare=False)  # harmonics 1..N as floats
    _consts: tuple[float, float, float] = field(init=False, repr=False, compare=False)  # z_0, 2 pi/T, scale

    def __post_init__(self) -> None:
        object.__setattr__(self, "n_terms", _check_n_terms(self.n_terms))
        object.__setattr__(self, "period", _check_period(self.period))
        object.__setattr__(self, "_k", np.arange(1, (self.n_terms - 1) // 2 + 1, dtype=float))
        object.__setattr__(self, "_consts", (1.0 / np.sqrt(self.period), 2.0 * np.pi / self.period,
                                             np.sqrt(2.0 / self.period)))

    def __call__(self, t: float) -> np.ndarray:
        """z(t), shape (n_terms,): ``[1/sqrt(T), sqrt(2/T) cos(2 pi k t/T), sqrt(2/T) sin(2 pi k t/T)]``."""
        z0, w, scale = self._consts
        z = np.empty(self.n_terms)
        z[0] = z0
        phase = w * (float(t) * self._k)
        z[1::2] = scale * np.cos(phase)
        z[2::2] = scale * np.sin(phase)
        return z

    def derivatives(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(z', z'') from z = z(t) (``fourier_basis_derivative`` of orders 1, 2, to rounding): with
        ``w_k = 2 pi k/T``, ``(cos, sin)' = w_k (-sin, cos)`` and ``z'' = -w_k^2 z`` (harmonic k), 0 for the
        constant term."""
        w = self._consts[1] * self._k
        z1, z2 = np.zeros(self.n_terms), np.zeros(self.n_terms)
        z1[1::2] = -w * z[2::2]
        z1[2::2] = w * z[1::2]
        w2 = w * w
        z2[1::2] = -w2 * z[1::2]
        z2[2::2] = -w2 * z[2::2]
        return z1, z2


def fourier_coefficients(f: Callable[[np.ndarray], ArrayLike], n_terms: int, period: float,
                         samples: int = 4096, t0: float = 0.0) -> np.ndarray:
    """Weights ``w = int_{t0}^{t0+T} z(t) f(t) dt`` of the orthogonal projection of ``f`` on the basis.

    The integral is the rectangle (periodic trapezoidal) rule on ``samples`` equally spaced points of one
    period, which is exact for trigonometric polynomials of degree below ``samples - N`` and converges
    spectrally for smooth periodic ``f``.

    Parameters
    ----------
    f : callable
        ``f(t)`` for an array ``t`` of shape (samples,), returning shape (samples,) or (samples, ...) (a
        vector- or matrix-valued function: its entries are projected independently). A function that only
        takes scalars is evaluated point by point.
    n_terms : int
        Number of basis functions, odd.
    period : float
        Period ``T`` [s].
    samples : int
        Number of quadrature points, at least ``n_terms``.
    t0 : float
        Start of the period [s].

    Returns
    -------
    ndarray, shape (n_terms,) or (n_terms, ...)
        The weights.
    """
    n_terms = _check_n_terms(n_terms)
    period = _check_period(period)
    if isinstance(samples, bool) or not isinstance(samples, numbers.Integral) or samples < n_terms:
        raise ValueError(f"samples must be an integer >= n_terms = {n_terms}, got {samples!r}")
    t = float(t0) + period * np.arange(int(samples)) / int(samples)
    try:
        values = np.asarray(f(t), dtype=float)
        if values.ndim == 0 or values.shape[0] != t.size:
            raise ValueError
    except (TypeError, ValueError):
        values = np.array([np.asarray(f(float(ti)), dtype=float) for ti in t])
    Z = fourier_basis_matrix(t, n_terms, period)
    return (period / t.size) * np.tensordot(Z, values, axes=([0], [0]))


def fourier_approximation(coeffs: ArrayLike, t: ArrayLike, period: float) -> np.ndarray:
    """The FAT approximation ``w^T z(t)`` of eq. (20) (without the error ``eps``).

    Parameters
    ----------
    coeffs : array_like, shape (n_terms,) or (n_terms, ...)
        Weights, ``n_terms`` odd (e.g. from ``fourier_coefficients``).
    t : float or array_like, shape (k,)
        Times [s].
    period : float
        Period ``T`` [s].

    Returns
    -------
    ndarray
        Shape ``coeffs.shape[1:]`` for a scalar ``t``, ``(k,) + coeffs.shape[1:]`` for an array.
    """
    w = np.asarray(coeffs, dtype=float)
    if w.ndim == 0:
        raise ValueError("coeffs must have n_terms rows, got a scalar")
    Z = fourier_basis_matrix(t, w.shape[0], period)
    out = np.tensordot(Z, w, axes=([1], [0]))
    return out[0] if np.ndim(t) == 0 else out


def fourier_basis_derivative(t: float, n_terms: int, period: float, order: int) -> np.ndarray:
    """The ``order``-th time derivative of the basis vector z(t) of eq. (20), shape (n_terms,).

    ``d/dt [cos(w_k t), sin(w_k t)] = w_k [-sin(w_k t), cos(w_k t)]`` with ``w_k = 2 pi k / T``: each
    derivative multiplies by ``w_k`` and advances the phase by pi/2; the constant term has zero
    derivative. ``order = 0`` gives ``fourier_basis``.

    Raises
    ------
    ValueError
        For a negative ``order``, an even or non-positive ``n_terms`` or a non-positive ``period``.
    """
    if isinstance(order, bool) or not isinstance(order, numbers.Integral) or order < 0:
        raise ValueError(f"order must be an integer >= 0, got {order!r}")
    n_terms = _check_n_terms(n_terms)
    period = _check_period(period)
    n_harm = (n_terms - 1) // 2
    z = np.zeros(n_terms)
    z[0] = 1.0 / np.sqrt(period) if order == 0 else 0.0
    if n_harm:
        w = (2.0 * np.pi / period) * np.arange(1, n_harm + 1)
        phase = w * float(t) + 0.5 * np.pi * order
        scale = np.sqrt(2.0 / period) * w**order
        z[1::2] = scale * np.cos(phase)
        z[2::2] = scale * np.sin(phase)
    return z


__all__ = ["FourierBasis", "fourier_approximation", "fourier_basis", "fourier_basis_derivative", "fourier_basis_matrix",
           "fourier_coefficients"]
