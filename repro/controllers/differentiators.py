"""Differentiators for the motor reference q_ur (Tenbult 1993, sec. 3.2.3 and Appendix C).

Three ways to obtain q_ur' and q_ur'' without the analytical (true-parameter) derivatives:

* **weak differentiation** (3.7)-(3.9), continuous: s is replaced by H(s) = a s / (s + a). With the filter
  state w, ``w' = -a w - a^2 u`` and ``y = w + a u`` (so y' = -a y + a u'); y -> u' as a -> inf with an
  error O(1/a) (the lag of the first-order filter).
* **filtered differentiator** (C.1)-(C.3), discrete: the same filter a s/(s + a) sampled with period T.
  The scan lost the constants; with u piecewise linear between samples (so u' is constant,
  (u_new - u_old)/T, over each interval) the filter's exact update is
  ``y_new = a1 y_old + a2 (u_new - u_old) / T`` with ``a1 = exp(-a T)``, ``a2 = 1 - exp(-a T)``
  (papers/tenbult1993/NOTES.md gives this reading).
* **Lagrange backward difference** (C.4)-(C.7): differentiate the interpolating polynomial through the
  last n + 1 equispaced samples. With n = k + 1 points for the k-th derivative the formula is O(h^2):
  ``f'(0) = (3 f_0 - 4 f_-1 + f_-2) / (2 h)`` and ``f''(0) = (2 f_0 - 5 f_-1 + 4 f_-2 - f_-3) / h^2``.
"""

from __future__ import annotations

from functools import lru_cache
from math import factorial
from typing import Sequence

import numpy as np


def weak_output(w: float, u: float, a: float) -> float:
    """Output y = w + a u of the weak differentiator a s/(s + a) (3.9)."""
    return w + a * u


def weak_rate(w: float, u: float, a: float) -> float:
    """State derivative w' = -a w - a^2 u of the weak differentiator (3.8)."""
    return -a * w - a * a * u


def weak_initial_state(u0: float, a: float, y0: float = 0.0) -> float:
    """The filter state w(0) that makes the output y(0) = y0 for the input u(0) = u0."""
    return y0 - a * u0


def filtered_coefficients(a: float, T: float) -> tuple[float, float]:
    """(a1, a2) of the sampled filtered differentiator (C.2)-(C.3): a1 = exp(-a T), a2 = 1 - exp(-a T)."""
    if not (np.isfinite(a) and a > 0):
        raise ValueError(f"the filter break frequency a must be finite and > 0, got {a!r}")
    if not (np.isfinite(T) and T > 0):
        raise ValueError(f"the sample period T must be finite and > 0, got {T!r}")
    e = float(np.exp(-a * T))
    return e, 1.0 - e


def filtered_update(y_old: float, u_new: float, u_old: float, a: float, T: float) -> float:
    """One step of the sampled filtered differentiator (C.2): y_new = a1 y_old + a2 (u_new - u_old)/T."""
    a1, a2 = filtered_coefficients(a, T)
    return a1 * y_old + a2 * (u_new - u_old) / T


def lagrange_weights(nodes: Sequence[float], z: float, k: int) -> np.ndarray:
    """Weights w_i with f^(k)(z) ~ sum_i w_i f(x_i): the k-th derivative at z of the Lagrange
    interpolating polynomial through the nodes x_i (C.4)-(C.6); exact for polynomials of degree <= n.

    Solved from the moment conditions sum_i w_i (x_i - z)^j = k! delta_jk, j = 0..n.
    """
    x = np.asarray(nodes, dtype=float) - float(z)
    n = x.size
    if not 0 <= k < n:
        raise ValueError(f"a derivative of order {k} needs more than {k} nodes, got {n}")
    V = np.vander(x, n, increasing=True).T  # V[j, i] = x_i^j
    rhs = np.zeros(n)
    rhs[k] = factorial(k)
    return np.linalg.solve(V, rhs)


def backward_difference(history: Sequence[float], h: float, k: int) -> float:
    """The O(h^2) backward difference (C.7) of order k (1 or 2) at the newest sample.

    ``history`` holds the equispaced samples oldest first, the newest last; the last k + 2 are used.
    """
    if k not in (1, 2):
        raise ValueError(f"backward_difference supports the first and second derivative, got k = {k}")
    if not (np.isfinite(h) and h > 0):
        raise ValueError(f"the step h must be finite and > 0, got {h!r}")
    m = k + 2
    f = np.asarray(history, dtype=float)[-m:]
    if f.size < m:
        raise ValueError(f"the O(h^2) difference of order {k} needs {m} samples, got {f.size}")
    return float(_backward_weights(float(h), k) @ f)


@lru_cache(maxsize=64)
def _backward_weights(h: float, k: int) -> np.ndarray:
    """The weights of (C.7) for the step h, kept per (h, k): a sampled controller asks for the same few
    steps at every sample (read-only: the cache shares them)."""
    w = lagrange_weights(h * np.arange(-(k + 1), 1), 0.0, k)
    w.setflags(write=False)
    return w


__all__ = ["backward_difference", "filtered_coefficients", "filtered_update", "lagrange_weights",
           "weak_initial_state", "weak_output", "weak_rate"]
