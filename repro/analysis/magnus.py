"""Transition matrices of a linear time-varying system ``x' = A(t) x`` by a fourth-order Magnus integrator.

On a step ``[t, t + h]`` the transition matrix is ``exp(Omega)`` with the fourth-order Magnus expansion at
the two Gauss-Legendre points ``t + c_{1,2} h``, ``c_{1,2} = 1/2 -+ sqrt(3)/6`` (Blanes, Casas, Ros 2000,
eq. (19); Iserles, Munthe-Kaas, Norsett, Zanna 2000, sec. 5):

    Omega = h/2 (A_1 + A_2) + sqrt(3)/12 h^2 [A_2, A_1],      A_j = A(t + c_j h).

The method is exact for a constant ``A`` whatever its stiffness (an exponential integrator), and
``det exp(Omega) = exp(tr Omega)`` holds to rounding (the commutator is traceless), so Liouville's formula
is kept step by step. All steps are formed at once from one batched evaluation of ``A``; the 2 x 2
exponentials are in closed form (``expm_2x2``), larger ones by :func:`scipy.linalg.expm` on the stack.
The product of the step matrices is formed pairwise with each partial product divided by its largest
entry and the logarithm of the scale kept (``ScaledMatrix``), so that a flow decaying like exp(-40) or
growing like exp(+900) over the span neither under- nor overflows.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.linalg import expm

#: Gauss-Legendre nodes of the two-point rule on [0, 1]
_GAUSS = (0.5 - np.sqrt(3.0) / 6.0, 0.5 + np.sqrt(3.0) / 6.0)

BatchedMatrixFunction = Callable[[np.ndarray], np.ndarray]  # times (m,) -> A at those times (m, n, n)


@dataclass(frozen=True, eq=False)
class ScaledMatrix:
    """A matrix kept as ``matrix * exp(log_scale)`` (``matrix`` of largest entry 1)."""

    matrix: np.ndarray
    log_scale: float


def expm_2x2(M: np.ndarray) -> np.ndarray:
    """exp of a stack of real 2 x 2 matrices (..., 2, 2), closed form.

    With ``s = tr M / 2``, ``N = M - s I`` (traceless, ``N^2 = Delta I``, ``Delta = ((a - d)/2)^2 + b c``):
    ``exp M = e^s (cosh(sqrt Delta) I + sinh(sqrt Delta)/sqrt Delta N)`` (Putzer's formula for 2 x 2),
    cos/sin for ``Delta < 0``. For ``Delta > 0`` it is written with ``e^(s + sqrt Delta)`` and
    ``expm1(-2 sqrt Delta)`` so that a stiff step (``sqrt Delta`` of several hundred) neither overflows
    in the cosh nor loses the sinh to cancellation."""
    M = np.asarray(M, dtype=float)
    a, b, c, d = M[..., 0, 0], M[..., 0, 1], M[..., 1, 0], M[..., 1, 1]
    s = 0.5 * (a + d)
    delta = (0.5 * (a - d)) ** 2 + b * c
    real = delta > 0.0
    r = np.sqrt(np.abs(delta))
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        grow = np.exp(s + r)  # real case: e^(s + r)
        em = -np.expm1(-2.0 * r)  # 1 - e^(-2r)
        ch_real = 0.5 * grow * (2.0 - em)
        sh_real = np.where(r > 0.0, 0.5 * grow * em / np.where(r > 0.0, r, 1.0), np.exp(s))
        es = np.exp(s)
        ch_cplx = es * np.cos(r)
        sh_cplx = es * np.sinc(r / np.pi)
        ch = np.where(real, ch_real, ch_cplx)
        sh = np.where(real, sh_real, sh_cplx)
        # a step that overflows (far above a singular weight) gives inf - inf = nan here, silently:
        # scaled_product refuses a factor that is not finite, with its own error
        out = np.empty_like(M)
        out[..., 0, 0] = ch + sh * (0.5 * (a - d))
        out[..., 1, 1] = ch - sh * (0.5 * (a - d))
        out[..., 0, 1] = sh * b
        out[..., 1, 0] = sh * c
    return out


def magnus_steps(A: BatchedMatrixFunction, knots: np.ndarray, substeps: int) -> np.ndarray:
    """Transition matrices (m, n, n) of the ``m = substeps * (len(knots) - 1)`` fourth-order Magnus steps
    that split each interval of ``knots`` (ascending) into ``substeps`` equal parts, in time order."""
    knots = np.asarray(knots, dtype=float)
    if knots.ndim != 1 or knots.size < 2 or not np.all(np.diff(knots) > 0.0):
        raise ValueError("knots must be a strictly ascending 1-D array of at least 2 times")
    if int(substeps) != substeps or substeps < 1:
        raise ValueError(f"substeps must be a positive integer, got {substeps!r}")
    frac = np.arange(int(substeps)) / int(substeps)
    h = np.repeat(np.diff(knots), int(substeps)) / int(substeps)
    starts = (knots[:-1, None] + np.diff(knots)[:, None] * frac[None, :]).reshape(-1)
    A1 = np.asarray(A(starts + _GAUSS[0] * h), dtype=float)
    A2 = np.asarray(A(starts + _GAUSS[1] * h), dtype=float)
    if A1.ndim != 3 or A1.shape[1] != A1.shape[2] or A1.shape[0] != h.size:
        raise ValueError(f"A(times) must return a stack ({h.size}, n, n), got shape {A1.shape}")
    hh = h[:, None, None]
    omega = 0.5 * hh * (A1 + A2) + (np.sqrt(3.0) / 12.0) * hh**2 * (A2 @ A1 - A1 @ A2)
    return expm_2x2(omega) if omega.shape[1] == 2 else expm(omega)


def scaled_product(factors: np.ndarray) -> ScaledMatrix:
    """``factors[m-1] @ ... @ factors[0]`` (later factors on the left), formed pairwise with each partial
    product divided by its largest entry (the logarithms of the divisors summed into ``log_scale``)."""
    P = np.array(factors, dtype=float)
    if P.ndim != 3 or P.shape[0] == 0 or P.shape[1] != P.shape[2]:
        raise ValueError(f"factors must be a non-empty stack of square matrices, got shape {P.shape}")
    log_scale = 0.0
    while True:
        peak = np.max(np.abs(P), axis=(1, 2))
        if not np.all(np.isfinite(peak)) or np.any(peak == 0.0):
            raise ValueError("a transition matrix is singular or not finite (over- or underflow in a step)")
        P = P / peak[:, None, None]
        log_scale += float(np.sum(np.log(peak)))
        if P.shape[0] == 1:
            return ScaledMatrix(matrix=P[0], log_scale=log_scale)
        even = P.shape[0] - P.shape[0] % 2
        P = np.concatenate([P[1:even:2] @ P[0:even:2], P[even:]])


def magnus_monodromy(A: BatchedMatrixFunction, knots: np.ndarray, substeps: int = 1) -> ScaledMatrix:
    """Transition matrix ``Phi(knots[-1], knots[0])`` of ``x' = A(t) x`` (over one period when ``A`` has
    period ``knots[-1] - knots[0]``: the monodromy matrix), fourth-order Magnus, ``substeps`` steps per
    interval of ``knots`` (put the knots where ``A`` is not smooth, e.g. those of a spline)."""
    return scaled_product(magnus_steps(A, knots, substeps))


__all__ = ["BatchedMatrixFunction", "ScaledMatrix", "expm_2x2", "magnus_monodromy", "magnus_steps",
           "scaled_product"]
