"""Polya's theorem: finite certificates of positivity on the unit simplex.

Polynomials in ``n`` variables ``theta = (theta_1, ..., theta_n)`` are plain
mappings ``{alpha: coefficient}`` from exponent tuples ``alpha = (alpha_1, ...,
alpha_n)`` to floats, meaning ``p(theta) = sum_alpha c_alpha theta^alpha``.
The unit simplex is ``Delta = {theta >= 0, sum_j theta_j = 1}``.

Polya's theorem (Theorem 1 of penafernandez_dcsv; Hardy, Littlewood and Polya,
*Inequalities*, sec. 2.24): if a homogeneous ``p`` of degree ``d`` is strictly
positive on ``Delta``, then for ``N`` large enough every coefficient of
``(theta_1 + ... + theta_n)^N p(theta)`` is strictly positive.  Conversely,
non-negative coefficients of that product prove ``p >= 0`` on ``Delta``
(because ``theta >= 0`` and ``sum theta = 1`` there): this is the finite,
*linear* certificate used by the paper's Algorithm 1 (steps P1-P5) to replace
a constraint required "for every theta in the simplex" by finitely many
inequalities on the coefficients.

Algorithm 1 maps onto this module as follows:

* P1 (write the constraint as a polynomial in theta): the caller;
* P2 (homogenise with ``sum theta = 1``): :func:`homogenize`;
* P3 (degree bound): :func:`powers_reznick_bound`; the smallest working degree
  itself: :func:`polya_degree`;
* P4 (replace the constraint by "all coefficients >= 0"):
  :func:`polya_coefficients` for numbers, :func:`polya_linear_constraints`
  and :func:`polya_cvxpy_constraints` for constraints affine in decision
  variables (the MPC case).

Reading of step P3
------------------
The paper writes ``N_p > d(d-1)/2 * L_max / L_min - d`` with "the maximum of
scaled coefficients of (20) by L_max and the minimum by L_min", citing [69]
(Powers and Reznick, "A new bound for Polya's theorem with applications to
polynomials positive on polyhedra", J. Pure Appl. Algebra 164 (2001)).
Powers and Reznick write ``p = sum_alpha (d!/alpha!) b_alpha theta^alpha``
(the *scaled* coefficients ``b_alpha = c_alpha alpha!/d!``), set
``L = max_alpha |b_alpha|`` and ``lambda = min_Delta p > 0``, and prove that
``(sum theta)^N p`` has strictly positive coefficients for every
``N > d(d-1)/2 * L/lambda - d``.  Taken literally, "L_min = minimum of the
scaled coefficients" cannot be meant: whenever a certificate is needed at all
that minimum is ``<= 0`` (if it is positive, ``N = 0`` already works), and the
formula would give nothing.  We therefore read ``L_max`` as Powers-Reznick's
``L`` (largest *absolute* scaled coefficient; the signed maximum can be
smaller and would not give a valid bound) and ``L_min`` as their ``lambda``
(the minimum of ``p`` on the simplex), i.e. P3 *is* the Powers-Reznick bound,
with ``d`` the degree of the homogenised polynomial.  The bound returned is
the smallest integer satisfying the strict inequality.
"""

from __future__ import annotations

import math
from fractions import Fraction
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "Polynomial",
    "compositions",
    "degree",
    "evaluate",
    "homogenize",
    "implied_rows",
    "is_homogeneous",
    "multinomial",
    "multiply",
    "num_variables",
    "polya_coefficients",
    "polya_cvxpy_constraints",
    "polya_degree",
    "polya_linear_constraints",
    "polya_transform",
    "power_of_sum",
    "powers_reznick_bound",
    "scaled_coefficients",
    "simplex_minimize",
    "simplex_minimum",
]

Exponent = tuple[int, ...]
Polynomial = dict[Exponent, float]


# ----------------------------------------------------------------------------
# basic algebra
# ----------------------------------------------------------------------------
def num_variables(poly: Mapping[Sequence[int], Any]) -> int:
    """Number of variables ``n`` of a polynomial (length of its exponent tuples).

    Raises
    ------
    ValueError
        If ``poly`` is empty or its exponent tuples have different lengths.
    """
    lengths = {len(tuple(alpha)) for alpha in poly}
    if not lengths:
        raise ValueError("empty polynomial: the number of variables is unknown")
    if len(lengths) != 1:
        raise ValueError(f"exponent tuples of different lengths: {sorted(lengths)}")
    return lengths.pop()


def _coefficient(c: Any) -> Any:
    """An exact coefficient (int or Fraction) as it is, anything else as a float."""
    return c if isinstance(c, (int, Fraction)) and not isinstance(c, bool) else float(c)


def _nonzero(poly: Mapping[Sequence[int], float]) -> Polynomial:
    """Copy of ``poly`` with tuple keys and the exactly-zero terms dropped (int and Fraction
    coefficients stay exact, so that the whole Polya computation is exact for them)."""
    return {tuple(int(a) for a in alpha): _coefficient(c) for alpha, c in poly.items() if c != 0}


def degree(poly: Mapping[Sequence[int], float]) -> int:
    """Total degree: the largest ``|alpha| = sum_j alpha_j`` over non-zero terms.

    Terms with an exactly-zero coefficient are ignored; the zero polynomial has
    degree 0.
    """
    terms = _nonzero(poly)
    return max((sum(alpha) for alpha in terms), default=0)


def is_homogeneous(poly: Mapping[Sequence[int], float]) -> bool:
    """True when all non-zero terms have the same total degree."""
    return len({sum(alpha) for alpha in _nonzero(poly)}) <= 1


def multinomial(alpha: Sequence[int]) -> int:
    """The multinomial coefficient ``|alpha|! / (alpha_1! ... alpha_n!)`` (exact)."""
    out = math.factorial(sum(alpha))
    for a in alpha:
        out //= math.factorial(a)
    return out


def compositions(total: int, n: int) -> Iterator[Exponent]:
    """All exponent tuples of length ``n`` with entries summing to ``total``.

    Generated in lexicographically decreasing order (``(total, 0, ..., 0)``
    first); there are ``binom(total + n - 1, n - 1)`` of them.
    """
    if n < 1 or total < 0:
        raise ValueError("need n >= 1 and total >= 0")
    if n == 1:
        yield (total,)
        return
    for first in range(total, -1, -1):
        for rest in compositions(total - first, n - 1):
            yield (first, *rest)


def power_of_sum(n: int, N: int) -> Polynomial:
    """Coefficients of ``(theta_1 + ... + theta_n)^N``.

    Parameters
    ----------
    n : int
        Number of variables (``>= 1``).
    N : int
        Exponent (``>= 0``).

    Returns
    -------
    dict
        ``{alpha: N!/alpha!}`` over all ``alpha`` with ``|alpha| = N`` (the
        multinomial theorem); the coefficients sum to ``n**N``.
    """
    return {alpha: multinomial(alpha) for alpha in compositions(N, n)}


def multiply(p: Mapping[Sequence[int], float], q: Mapping[Sequence[int], float]) -> Polynomial:
    """Product of two polynomials in the same variables (exact zeros dropped)."""
    pp, qq = _nonzero(p), _nonzero(q)
    if pp and qq and num_variables(pp) != num_variables(qq):
        raise ValueError("the polynomials have different numbers of variables")
    out: Polynomial = {}
    for a, ca in pp.items():
        for b, cb in qq.items():
            key = tuple(x + y for x, y in zip(a, b))
            out[key] = out.get(key, 0) + ca * cb
    return {k: v for k, v in out.items() if v != 0}


def homogenize(poly: Mapping[Sequence[int], float], degree: int | None = None) -> Polynomial:
    """The homogeneous polynomial equal to ``poly`` on the simplex (step P2).

    Each monomial of degree ``k < d`` is multiplied by ``(sum_j theta_j)^(d-k)``,
    which is 1 on the simplex.

    Parameters
    ----------
    poly : mapping
        Polynomial ``{alpha: c_alpha}``.
    degree : int, optional
        Target degree ``d``; default the degree of ``poly``.  Must be at least
        that degree.

    Returns
    -------
    dict
        Homogeneous polynomial of degree ``d`` (exact zeros dropped).
    """
    n = num_variables(poly)
    terms = _nonzero(poly)
    d_poly = max((sum(alpha) for alpha in terms), default=0)
    d = d_poly if degree is None else int(degree)
    if d < d_poly:
        raise ValueError(f"target degree {d} below the polynomial's degree {d_poly}")
    out: Polynomial = {}
    for alpha, c in terms.items():
        for gamma, m in power_of_sum(n, d - sum(alpha)).items():
            key = tuple(a + g for a, g in zip(alpha, gamma))
            out[key] = out.get(key, 0) + c * m
    return {k: v for k, v in out.items() if v != 0}


def _as_arrays(poly: Mapping[Sequence[int], float]) -> tuple[np.ndarray, np.ndarray]:
    """Exponents ``(k, n)`` int array and coefficients ``(k,)`` of ``poly``."""
    n = num_variables(poly)
    items = list(_nonzero(poly).items())
    if not items:
        return np.zeros((0, n), dtype=int), np.zeros(0)
    E = np.array([alpha for alpha, _ in items], dtype=int)
    c = np.array([coef for _, coef in items], dtype=float)
    return E, c


def evaluate(poly: Mapping[Sequence[int], float], theta: ArrayLike) -> float | np.ndarray:
    """Value of the polynomial at one point (shape ``(n,)``) or many (``(m, n)``).

    Returns a float for one point and an array of shape ``(m,)`` for ``m``
    points.  ``0**0`` is taken as 1.
    """
    E, c = _as_arrays(poly)
    t = np.asarray(theta, dtype=float)
    single = t.ndim == 1
    T = np.atleast_2d(t)
    if T.shape[1] != E.shape[1]:
        raise ValueError(f"theta has {T.shape[1]} coordinates, the polynomial {E.shape[1]} variables")
    vals = np.prod(T[:, None, :] ** E[None, :, :], axis=2) @ c
    return float(vals[0]) if single else vals


def _gradient(E: np.ndarray, c: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Gradient at one point ``t`` of the polynomial with arrays ``(E, c)``."""
    n = E.shape[1]
    g = np.zeros(n)
    for i in range(n):
        Ei = E.copy()
        Ei[:, i] -= 1
        ok = E[:, i] > 0
        if np.any(ok):
            g[i] = np.sum(c[ok] * E[ok, i] * np.prod(t[None, :] ** Ei[ok], axis=1))
    return g


# ----------------------------------------------------------------------------
# Polya coefficients and degree
# ----------------------------------------------------------------------------
def polya_coefficients(poly: Mapping[Sequence[int], float], N: int) -> Polynomial:
    """Coefficients of ``(sum_j theta_j)^N * homogenize(poly)``.

    Returns every monomial of degree ``N + d`` (``d = degree(poly)``),
    including those whose coefficient is zero, because a missing monomial is
    a zero coefficient and defeats a strict certificate.
    """
    n = num_variables(poly)
    h = homogenize(poly)
    d = degree(h) if h else degree(poly)
    prod = multiply(power_of_sum(n, N), h) if h else {}
    return {beta: prod.get(beta, 0) for beta in compositions(N + d, n)}


def _all_positive(coeffs: Mapping[Exponent, float], strict: bool, tol: float) -> bool:
    """Every coefficient > tol (strict) or >= -tol, compared in the coefficients' own arithmetic (exact
    for int and Fraction)."""
    if strict:
        return all(v > tol for v in coeffs.values())
    return all(v >= -tol for v in coeffs.values())


def polya_degree(
    poly: Mapping[Sequence[int], float],
    strict: bool = True,
    max_degree: int = 50,
    tol: float = 0.0,
) -> int | None:
    """Smallest Polya degree ``N`` that certifies positivity on the simplex.

    Parameters
    ----------
    poly : mapping
        Polynomial (homogenised internally, step P2).
    strict : bool
        If True, all coefficients of ``(sum theta)^N homogenize(poly)`` must be
        ``> tol`` (certifies ``p > 0`` on the simplex); if False ``>= -tol``
        (certifies ``p >= 0``).
    max_degree : int
        Largest ``N`` tried.
    tol : float
        Threshold for rounding errors (default 0). With int or Fraction coefficients the computation
        and the comparison are exact, so the boundary case (a coefficient exactly zero at the least
        degree) is decided exactly; with float coefficients it is decided in floating point, where
        such a zero may come out as +-1e-16: give ``tol`` (say 1e-12 times the largest coefficient) or
        Fractions.

    Returns
    -------
    int or None
        The smallest such ``N`` in ``0..max_degree``, or None.  Since
        multiplying by ``sum theta`` keeps positive coefficients positive, every
        ``N`` above the returned one works as well.
    """
    n = num_variables(poly)
    q = polya_coefficients(poly, 0)
    linear = {tuple(int(i == j) for i in range(n)): 1 for j in range(n)}
    for N in range(max_degree + 1):
        if _all_positive(q, strict, tol):
            return N
        if N < max_degree:
            d_next = sum(next(iter(q))) + 1
            prod = multiply(q, linear)
            q = {beta: prod.get(beta, 0) for beta in compositions(d_next, n)}
    return None


# ----------------------------------------------------------------------------
# minimum on the simplex and the degree bound (step P3)
# ----------------------------------------------------------------------------
def _simplex_samples(n: int, n_samples: int, rng: np.random.Generator) -> np.ndarray:
    """Vertices, a regular grid and uniform random points of the simplex."""
    pts = [np.eye(n), np.full((1, n), 1.0 / n)]
    # the largest grid {k/K} with at most n_samples points
    K = 1
    while math.comb(K + 1 + n - 1, n - 1) <= n_samples:
        K += 1
    if n > 1:
        pts.append(np.array(list(compositions(K, n)), dtype=float) / K)
    pts.append(rng.dirichlet(np.ones(n), size=n_samples))
    return np.vstack(pts)


def simplex_minimize(
    poly: Mapping[Sequence[int], float],
    n_samples: int = 5000,
    n_starts: int = 10,
    seed: int = 0,
) -> tuple[float, np.ndarray]:
    """Minimum of a polynomial on the unit simplex and a minimiser.

    Method: evaluate ``poly`` at the vertices, the centroid, the regular grid
    ``{theta : K theta integer}`` with the largest ``K`` giving at most
    ``n_samples`` points, and ``n_samples`` uniform random points
    (Dirichlet(1, ..., 1)); then run SLSQP (:func:`scipy.optimize.minimize`
    with bounds ``[0, 1]``, the constraint ``sum theta = 1`` and the analytic
    gradient, ``ftol = 1e-15``) from the ``n_starts`` best samples.  The
    final points are projected back onto the simplex (clip at 0, renormalise)
    before evaluation, so the returned value is attained at a feasible point.

    Accuracy: the result is always an *upper* bound of the true minimum.  It is
    the global minimum to about ``1e-10`` (absolute, for coefficients of order
    one) whenever one of the best samples lies in the basin of the global
    minimiser, which the grid makes very likely for the low degrees and
    dimensions (``n <= 6``, ``d <= 6``) used here; there is no global
    guarantee.  Minima at the boundary (vertices, faces) are found exactly
    when attained at a grid point, else by the bounded SLSQP.

    Returns
    -------
    value : float
        Smallest value found.
    theta : ndarray, shape (n,)
        Point of the simplex where it is attained.
    """
    from scipy.optimize import minimize  # on first use: scipy.optimize is ~0.2 s of every command

    E, c = _as_arrays(poly)
    n = E.shape[1]
    rng = np.random.default_rng(seed)
    S = _simplex_samples(n, n_samples, rng)
    vals = evaluate(poly, S)
    order = np.argsort(vals)
    best_val, best_pt = float(vals[order[0]]), S[order[0]].copy()
    if n == 1 or E.shape[0] == 0:
        return best_val, best_pt

    def fun(t: np.ndarray) -> float:
        return float(np.prod(t[None, :] ** E, axis=1) @ c)

    def jac(t: np.ndarray) -> np.ndarray:
        return _gradient(E, c, t)

    cons = [{"type": "eq", "fun": lambda t: np.sum(t) - 1.0, "jac": lambda t: np.ones_like(t)}]
    for idx in order[:n_starts]:
        res = minimize(fun, S[idx], jac=jac, method="SLSQP", bounds=[(0.0, 1.0)] * n,
                       constraints=cons, options={"ftol": 1e-15, "maxiter": 500})
        t = np.clip(res.x, 0.0, None)
        if t.sum() <= 0:
            continue
        t = t / t.sum()
        v = fun(t)
        if v < best_val:
            best_val, best_pt = v, t
    return best_val, best_pt


def simplex_minimum(
    poly: Mapping[Sequence[int], float],
    n_samples: int = 5000,
    n_starts: int = 10,
    seed: int = 0,
) -> float:
    """Minimum of the polynomial on the unit simplex (see :func:`simplex_minimize`)."""
    return simplex_minimize(poly, n_samples=n_samples, n_starts=n_starts, seed=seed)[0]


def scaled_coefficients(poly: Mapping[Sequence[int], float]) -> Polynomial:
    """Coefficients of ``homogenize(poly)`` in the scaled basis.

    ``p = sum_alpha (d!/alpha!) b_alpha theta^alpha``, so
    ``b_alpha = c_alpha / multinomial(alpha)``: the ``b_alpha`` used by Powers
    and Reznick (and by the paper's P3).
    """
    return {alpha: c / multinomial(alpha) for alpha, c in homogenize(poly).items()}


def powers_reznick_bound(
    poly: Mapping[Sequence[int], float],
    minimum: float | None = None,
    rel_margin: float = 1e-8,
) -> int:
    """Degree bound of Algorithm 1, step P3 (the Powers-Reznick bound).

    Returns the smallest integer ``N`` with
    ``N > d(d-1)/2 * L_max/L_min - d``, where ``d`` is the degree of the
    homogenised polynomial, ``L_max = max_alpha |b_alpha|`` the largest
    absolute scaled coefficient (:func:`scaled_coefficients`) and
    ``L_min = min_Delta p`` the minimum on the simplex (see the module
    docstring for this reading of the paper's text).  For every ``N`` at least
    this value all coefficients of ``(sum theta)^N homogenize(poly)`` are
    strictly positive (Powers and Reznick 2001, Theorem 1), so the result is
    never below :func:`polya_degree`.  The bound is clipped at 0.

    Parameters
    ----------
    poly : mapping
        Polynomial (homogenised internally).
    minimum : float, optional
        ``min_Delta p`` if known (exactly or as a lower bound); default
        :func:`simplex_minimum`, which approximates it from above.
    rel_margin : float
        ``L_min`` is decreased by this relative amount before use, to make the
        bound conservative against the error of the numerical minimum
        (it can only raise the result, by at most one at integer ties).

    Raises
    ------
    ValueError
        If ``min_Delta p <= 0``: then no Polya certificate of strict positivity
        exists.
    """
    lam = simplex_minimum(poly) if minimum is None else float(minimum)
    if not lam > 0.0:
        raise ValueError(f"minimum on the simplex is {lam:g} <= 0: p is not positive there, "
                         "no Polya certificate exists")
    b = scaled_coefficients(poly)
    d = degree(b)
    L = max(abs(v) for v in b.values())
    value = d * (d - 1) / 2.0 * L / (lam * (1.0 - rel_margin)) - d
    return max(0, math.floor(value) + 1)


# ----------------------------------------------------------------------------
# matrix / affine form (step P4 for constraints affine in decision variables)
# ----------------------------------------------------------------------------
def polya_transform(
    n: int, exponents: Sequence[Sequence[int]], N: int
) -> tuple[list[Exponent], np.ndarray]:
    """The linear map from coefficients to Polya coefficients.

    For ``p = sum_alpha c_alpha theta^alpha`` with ``alpha`` in ``exponents``,
    the coefficients of ``(sum theta)^N * homogenize(p)`` are ``C @ c``.

    Parameters
    ----------
    n : int
        Number of variables.
    exponents : sequence of exponent tuples
        The ``alpha`` (columns of ``C``, in this order).
    N : int
        Polya degree.

    Returns
    -------
    betas : list of tuple
        All exponents of degree ``N + d`` (rows of ``C``), ``d`` the largest
        ``|alpha|``.
    C : ndarray, shape (len(betas), len(exponents))
        ``C[beta, alpha] = (N + d - |alpha|)! / (beta - alpha)!`` when
        ``beta >= alpha`` componentwise, else 0 (all entries are >= 0).
    """
    alphas = [tuple(int(a) for a in alpha) for alpha in exponents]
    if any(len(a) != n for a in alphas):
        raise ValueError(f"all exponents must have length {n}")
    d = max((sum(a) for a in alphas), default=0)
    betas = list(compositions(N + d, n))
    row = {beta: i for i, beta in enumerate(betas)}
    C = np.zeros((len(betas), len(alphas)))
    for j, alpha in enumerate(alphas):
        for gamma, m in power_of_sum(n, N + d - sum(alpha)).items():
            C[row[tuple(a + g for a, g in zip(alpha, gamma))], j] += m
    return betas, C


def polya_linear_constraints(
    coeff_matrices: Mapping[Sequence[int], tuple[ArrayLike, ArrayLike]],
    N: int,
    normalize: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Finite linear inner approximation of a parameter-dependent constraint.

    The constraint is ``sum_alpha theta^alpha (A_alpha x - b_alpha) >= 0``
    (componentwise, ``m`` rows) for all ``theta`` in the simplex, affine in the
    decision variable ``x`` (length ``k``).  Each row is a polynomial in
    ``theta`` whose coefficients are affine in ``x``; requiring all
    coefficients of ``(sum theta)^N`` times its homogenisation to be
    non-negative gives ``A x >= b``.  Any such ``x`` satisfies the constraint
    on the whole simplex (sufficient condition, exact in the limit
    ``N -> infinity`` for strictly feasible ``x`` by Polya's theorem).

    Parameters
    ----------
    coeff_matrices : mapping
        ``alpha -> (A_alpha, b_alpha)`` with ``A_alpha`` of shape ``(m, k)``
        (or ``(k,)`` for ``m = 1``) and ``b_alpha`` of shape ``(m,)`` (or a
        scalar).
    N : int
        Polya degree.
    normalize : bool
        Divide each block by the multinomial ``(N+d)!/beta!`` (scaled basis):
        a positive row scaling, same feasible set, better conditioned for LP
        solvers.

    Returns
    -------
    A : ndarray, shape (m * n_beta, k)
    b : ndarray, shape (m * n_beta,)
        Blocks of ``m`` rows, one block per exponent ``beta`` of degree
        ``N + d`` in the order of :func:`compositions`.
    """
    alphas = [tuple(int(a) for a in alpha) for alpha in coeff_matrices]
    n = num_variables(dict.fromkeys(alphas, 1.0))
    As = [np.atleast_2d(np.asarray(v[0], dtype=float)) for v in coeff_matrices.values()]
    bs = [np.atleast_1d(np.asarray(v[1], dtype=float)) for v in coeff_matrices.values()]
    m, k = As[0].shape
    if any(A.shape != (m, k) for A in As) or any(b.shape != (m,) for b in bs):
        raise ValueError(f"all A_alpha must be ({m}, {k}) and all b_alpha ({m},)")
    betas, C = polya_transform(n, alphas, N)
    A_stack = np.einsum("ba,amk->bmk", C, np.stack(As))
    b_stack = C @ np.stack(bs)
    if normalize:
        scale = np.array([1.0 / multinomial(beta) for beta in betas])
        A_stack = A_stack * scale[:, None, None]
        b_stack = b_stack * scale[:, None]
    return A_stack.reshape(-1, k), b_stack.reshape(-1)


def implied_rows(W: ArrayLike, rtol: float = 1e-10) -> list[int]:
    """Rows of ``W`` that the others imply in ``{e : W e >= 0}``.

    Row ``k`` is implied when ``W_k`` is a non-negative combination of the rows kept so far: then
    ``W_k e = sum_l mu_l W_l e >= 0`` for every ``e`` in the set, whatever ``e`` is, so dropping it
    leaves the set unchanged (duplicate rows, the identical rows of a constant polynomial, the interior
    coefficients of an affine one: degree elevation averages neighbouring coefficients). Rows are
    tested in order against all rows not yet dropped (non-negative least squares), so each drop is
    justified by the rows that remain.

    Parameters
    ----------
    W : array_like, shape (m, k)
        Row weights (here: the Polya coefficient map, :func:`polya_transform`).
    rtol : float
        A row counts as implied when the least-squares residual is at most ``rtol * ||W_k||``
        (the weights are exact small rationals: implied rows have residuals ~1e-16, the others O(1)).

    Returns
    -------
    list of int
        Indices of the implied rows, ascending.
    """
    from scipy.optimize import nnls  # on first use (as simplex_minimize)

    W = np.atleast_2d(np.asarray(W, dtype=float))
    kept = list(range(W.shape[0]))
    dropped = []
    for k in range(W.shape[0]):
        others = [i for i in kept if i != k]
        norm = float(np.linalg.norm(W[k]))
        if norm == 0.0:
            implied = True
        elif not others:
            implied = False
        else:
            implied = nnls(W[others].T, W[k])[1] <= rtol * norm
        if implied:
            kept.remove(k)
            dropped.append(k)
    return dropped


def polya_cvxpy_constraints(expr_by_exponent: Mapping[Sequence[int], Any], N: int,
                            normalize: bool = False, prune: bool = False) -> list[Any]:
    """cvxpy form of :func:`polya_linear_constraints`.

    Parameters
    ----------
    expr_by_exponent : mapping
        ``alpha -> e_alpha``, cvxpy affine expressions (scalars or vectors of one
        common shape, e.g. ``A_alpha @ x - b_alpha`` with cvxpy Parameters)
        meaning ``sum_alpha theta^alpha e_alpha >= 0`` on the simplex.
    N : int
        Polya degree.
    normalize : bool
        As in :func:`polya_linear_constraints`.
    prune : bool
        Leave out the coefficient rows that the others imply (:func:`implied_rows`): the feasible set
        is the same, the programme smaller (e.g. a constant polynomial gives one row, not ``N + 1``).

    Returns
    -------
    list of cvxpy constraints
        ``sum_alpha C[beta, alpha] e_alpha >= 0`` for each ``beta`` of degree
        ``N + d`` (:func:`polya_transform`; without the implied ones if ``prune``);
        DPP-compliant when the ``e_alpha`` are, since only constant non-negative
        weights are introduced.
    """
    alphas = [tuple(int(a) for a in alpha) for alpha in expr_by_exponent]
    exprs = list(expr_by_exponent.values())
    n = num_variables(dict.fromkeys(alphas, 1.0))
    betas, C = polya_transform(n, alphas, N)
    if normalize:
        C = C / np.array([float(multinomial(beta)) for beta in betas])[:, None]
    skip = set(implied_rows(C)) if prune else set()
    constraints = []
    for i in range(len(betas)):
        terms = [float(wj) * e for wj, e in zip(C[i], exprs) if wj != 0.0]
        if terms and i not in skip:
            constraints.append(sum(terms[1:], terms[0]) >= 0)
    return constraints
