"""Tests for repro.analysis.polya: Polya certificates on the simplex (penafernandez_dcsv, Alg. 1)."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.optimize import linprog

from repro.analysis.polya import (
    compositions,
    degree,
    evaluate,
    homogenize,
    implied_rows,
    is_homogeneous,
    multiply,
    polya_coefficients,
    polya_cvxpy_constraints,
    polya_degree,
    polya_linear_constraints,
    polya_transform,
    power_of_sum,
    powers_reznick_bound,
    scaled_coefficients,
    simplex_minimize,
    simplex_minimum,
)


def simplex_points(rng: np.random.Generator, m: int, n: int) -> np.ndarray:
    return rng.dirichlet(np.ones(n), size=m)


def family(a: float) -> dict:
    """p = x^2 - a x y + y^2."""
    return {(2, 0): 1.0, (1, 1): -a, (0, 2): 1.0}


def family_degree(a: float, strict: bool = True) -> int:
    """Closed-form Polya degree of x^2 - a x y + y^2, 0 < a < 2.

    (x+y)^N p has coefficients 1 at x^(N+2), y^(N+2) and, at x^(j+1) y^(N+1-j),
    j = 0..N: C(N, j-1) + C(N, j+1) - a C(N, j) = C(N, j) [f(j) - a] with
    f(j) = j/(N-j+1) + (N-j)/(j+1), convex and symmetric in j, so minimal at
    the centre: f = 2N/(N+2) (N even), (2N+2)/(N+3) (N odd).  With
    t = 2a/(2-a): N even works iff N > t, N odd iff N > t - 1 ('>=' when not
    strict).  Evaluated in exact rational arithmetic on the float a.
    """
    fa = Fraction(a)
    t = 2 * fa / (2 - fa)
    for N in range(0, 1000):
        bound = t if N % 2 == 0 else t - 1
        if (N > bound) if strict else (N >= bound):
            return N
    raise AssertionError


# ---------------------------------------------------------------------------- algebra
def test_power_of_sum_is_multinomial() -> None:
    for n, N in [(1, 4), (2, 5), (3, 4), (4, 3), (3, 0)]:
        c = power_of_sum(n, N)
        assert len(c) == math.comb(N + n - 1, n - 1)
        assert_allclose(sum(c.values()), float(n**N), rtol=1e-14)
        for alpha, v in c.items():
            assert sum(alpha) == N
            expected = math.factorial(N) / math.prod(math.factorial(a) for a in alpha)
            assert_allclose(v, expected, rtol=1e-14)
    assert power_of_sum(3, 2)[(1, 1, 0)] == 2.0
    assert power_of_sum(3, 3)[(1, 1, 1)] == 6.0


def test_degree_homogeneity_multiply_evaluate() -> None:
    p = {(2, 0): 1.0, (0, 1): 3.0, (5, 5): 0.0}
    assert degree(p) == 2 and not is_homogeneous(p)
    assert is_homogeneous(family(1.0)) and degree(family(1.0)) == 2
    q = multiply({(1, 0): 1.0, (0, 1): 1.0}, {(1, 0): 1.0, (0, 1): -1.0})
    assert q == {(2, 0): 1.0, (0, 2): -1.0}
    rng = np.random.default_rng(0)
    T = rng.normal(size=(50, 2))
    pq = multiply(p, family(0.7))
    assert_allclose(evaluate(pq, T), evaluate(p, T) * evaluate(family(0.7), T), rtol=1e-12)
    assert isinstance(evaluate(p, [2.0, 1.0]), float)
    assert_allclose(evaluate(p, [2.0, 1.0]), 7.0, rtol=1e-15)
    assert evaluate(p, T).shape == (50,)


def test_homogenize_keeps_values_on_simplex() -> None:
    rng = np.random.default_rng(1)
    p = {(0, 0, 0): 0.5, (1, 0, 0): -1.0, (0, 2, 0): 2.0, (1, 1, 1): 3.0, (0, 0, 1): 0.25}
    h = homogenize(p)
    assert is_homogeneous(h) and degree(h) == 3
    h5 = homogenize(p, degree=5)
    assert is_homogeneous(h5) and degree(h5) == 5
    T = simplex_points(rng, 200, 3)
    assert_allclose(evaluate(h, T), evaluate(p, T), rtol=1e-12, atol=1e-13)
    assert_allclose(evaluate(h5, T), evaluate(p, T), rtol=1e-12, atol=1e-13)
    # off the simplex they differ: h(2 theta) = 8 h(theta)
    assert_allclose(evaluate(h, 2 * T), 8 * evaluate(h, T), rtol=1e-12)
    with pytest.raises(ValueError):
        homogenize(p, degree=2)


# ---------------------------------------------------------------------------- the 2-variable family
def test_family_coefficients_by_hand() -> None:
    a = 1.3
    for N in [0, 1, 4, 7]:
        c = polya_coefficients(family(a), N)
        assert len(c) == N + 3
        assert c[(N + 2, 0)] == 1.0 and c[(0, N + 2)] == 1.0
        for j in range(N + 1):
            cm = math.comb(N, j - 1) if j >= 1 else 0
            expected = cm + math.comb(N, j + 1) - a * math.comb(N, j)
            assert_allclose(c[(j + 1, N + 1 - j)], expected, rtol=1e-13, atol=1e-12)


@pytest.mark.parametrize("a", [0.5, 1.0, 1.25, 1.5, 1.7, 1.875, 1.93])
def test_family_polya_degree_closed_form(a: float) -> None:
    N = polya_degree(family(a), max_degree=80)
    assert N == family_degree(a)
    assert polya_degree(family(a), strict=False, max_degree=80) == family_degree(a, strict=False)
    # monotone: the next degree works as well, the previous one does not
    assert min(polya_coefficients(family(a), N + 1).values()) > 0
    if N > 0:
        assert min(polya_coefficients(family(a), N - 1).values()) <= 0
    # P3 (Powers-Reznick) is valid: L = 1, lambda = (2 - a)/4, N > 2a/(2-a)
    lam = (2 - a) / 4
    assert_allclose(simplex_minimum(family(a)), lam, rtol=1e-9, atol=1e-12)
    bound = powers_reznick_bound(family(a))
    assert bound >= N
    assert bound == powers_reznick_bound(family(a), minimum=lam)
    assert bound == math.floor(2 * a / (2 - a)) + 1


def test_known_small_cases() -> None:
    # a = 1: (x+y) p = x^3 + y^3 (zero coefficients), (x+y)^2 p = x^4 + x^3 y + x y^3 + y^4,
    # (x+y)^3 p = x^5 + 2 x^4 y + x^3 y^2 + x^2 y^3 + 2 x y^4 + y^5 (all positive)
    assert polya_coefficients(family(1.0), 1) == {(3, 0): 1.0, (2, 1): 0.0, (1, 2): 0.0, (0, 3): 1.0}
    assert polya_coefficients(family(1.0), 3) == {(5, 0): 1.0, (4, 1): 2.0, (3, 2): 1.0, (2, 3): 1.0,
                                                  (1, 4): 2.0, (0, 5): 1.0}
    c2 = polya_coefficients(family(1.0), 2)
    assert c2 == {(4, 0): 1.0, (3, 1): 1.0, (2, 2): 0.0, (1, 3): 1.0, (0, 4): 1.0}
    assert polya_degree(family(1.0)) == 3
    assert polya_degree(family(1.0), strict=False) == 1
    assert polya_degree(family(1.5)) == 7 and polya_degree(family(1.5), strict=False) == 5


def test_negative_somewhere_gets_no_certificate() -> None:
    p = family(3.0)  # = -1/4 at (1/2, 1/2)
    assert polya_degree(p, max_degree=60) is None
    assert polya_degree(p, strict=False, max_degree=60) is None
    assert_allclose(simplex_minimum(p), -0.25, rtol=1e-9)
    with pytest.raises(ValueError):
        powers_reznick_bound(p)


def test_zero_on_boundary() -> None:
    p = {(1, 1): 1.0}  # x y: zero at both vertices
    assert polya_degree(p, strict=True, max_degree=30) is None
    assert polya_degree(p, strict=False) == 0
    assert_allclose(simplex_minimum(p), 0.0, atol=1e-14)
    with pytest.raises(ValueError):
        powers_reznick_bound(p)


# ---------------------------------------------------------------------------- 3 variables
def test_three_variables() -> None:
    # 1/2[(x-y)^2 + (y-z)^2 + (z-x)^2] + 0.1 (x+y+z)^2 >= 0.1 on the simplex, = 0.1 at the centroid
    p = {(2, 0, 0): 1.1, (0, 2, 0): 1.1, (0, 0, 2): 1.1,
         (1, 1, 0): -0.8, (0, 1, 1): -0.8, (1, 0, 1): -0.8}
    value, theta = simplex_minimize(p)
    assert_allclose(value, 0.1, rtol=1e-9)
    assert_allclose(theta, np.full(3, 1 / 3), atol=1e-5)
    N = polya_degree(p)
    assert N is not None and N > 0
    cert = polya_coefficients(p, N)
    assert len(cert) == math.comb(N + 2 + 2, 2)
    assert min(cert.values()) > 0
    assert min(polya_coefficients(p, N - 1).values()) <= 0
    rng = np.random.default_rng(2)
    T = simplex_points(rng, 200, 3)
    assert_allclose(evaluate(cert, T), evaluate(p, T), rtol=1e-11)
    # L_max = 1.1 (scaled x^2), lambda = 0.1: N > 1 * 11 - 2 = 9
    b = scaled_coefficients(p)
    assert_allclose(b[(1, 1, 0)], -0.4, rtol=1e-14)
    assert powers_reznick_bound(p) == 10 >= N


def test_simplex_minimum_known_minima() -> None:
    cases = [
        ({(1, 0, 0): 2.0, (0, 1, 0): 3.0, (0, 0, 1): 5.0}, 2.0),                 # linear: vertex
        ({(1, 1, 1): -1.0}, -1.0 / 27.0),                                          # -xyz: centroid
        ({(1, 1, 1): 1.0}, 0.0),                                                   # xyz: boundary
        # (x - .2)^2 + (y - .3)^2 + (z - .5)^2, minimum 0 inside the simplex
        ({(2, 0, 0): 1.0, (0, 2, 0): 1.0, (0, 0, 2): 1.0, (1, 0, 0): -0.4, (0, 1, 0): -0.6,
          (0, 0, 1): -1.0, (0, 0, 0): 0.04 + 0.09 + 0.25}, 0.0),
        # 4 variables: sum theta_i^2 has minimum 1/4 at the centroid
        ({(2, 0, 0, 0): 1.0, (0, 2, 0, 0): 1.0, (0, 0, 2, 0): 1.0, (0, 0, 0, 2): 1.0}, 0.25),
    ]
    for p, expected in cases:
        assert_allclose(simplex_minimum(p), expected, rtol=1e-8, atol=1e-10)
    _, theta = simplex_minimize(cases[3][0])
    assert_allclose(theta, [0.2, 0.3, 0.5], atol=1e-5)


# ---------------------------------------------------------------------------- matrix / affine form
def random_constraint(rng: np.random.Generator, n: int = 3, m: int = 2, k: int = 3):
    """sum_alpha theta^alpha (A_alpha x - b_alpha) >= 0, |alpha| <= 2, feasible at x0."""
    x0 = rng.normal(size=k)
    data = {}
    for deg in range(3):
        for alpha in compositions(deg, n):
            A = rng.normal(size=(m, k))
            data[alpha] = (A, A @ x0 - rng.uniform(0.5, 1.0, size=m) + (deg == 2) * rng.normal(size=m))
    return data, x0


def constraint_values(data: dict, x: np.ndarray, T: np.ndarray) -> np.ndarray:
    """(n_points, m) values of sum_alpha theta^alpha (A_alpha x - b_alpha)."""
    return sum(np.outer(evaluate({alpha: 1.0}, T), A @ x - b) for alpha, (A, b) in data.items())


def test_polya_transform_matches_polya_coefficients() -> None:
    p = {(0, 0, 0): 0.3, (1, 0, 0): -1.0, (0, 1, 1): 2.0, (0, 0, 2): 0.7}
    betas, C = polya_transform(3, list(p), 4)
    direct = polya_coefficients(p, 4)
    assert betas == list(direct)
    assert_allclose(C @ np.array(list(p.values())), list(direct.values()), rtol=1e-13, atol=1e-13)
    assert np.all(C >= 0)


def test_polya_linear_constraints_are_sufficient() -> None:
    rng = np.random.default_rng(4)
    data, x0 = random_constraint(rng)
    T = simplex_points(rng, 200, 3)
    for N in [0, 2, 5]:
        A, b = polya_linear_constraints(data, N)
        n_beta = math.comb(N + 2 + 2, 2)
        assert A.shape == (2 * n_beta, 3) and b.shape == (2 * n_beta,)
        assert np.all(A @ x0 >= b)
        An, bn = polya_linear_constraints(data, N, normalize=True)
        # extreme feasible points: LP vertices for random objectives in a box
        for _ in range(5):
            res = linprog(rng.normal(size=3), A_ub=-An, b_ub=-bn, bounds=[(-20, 20)] * 3, method="highs")
            assert res.status == 0
            x = res.x
            assert np.all(A @ x >= b - 1e-7 * np.abs(b).max())
            assert constraint_values(data, x, T).min() >= -1e-6
        # random feasible points near x0
        X = x0 + rng.normal(scale=0.3, size=(300, 3))
        ok = np.all(X @ A.T >= b, axis=1)
        assert ok.any()
        for x in X[ok]:
            assert constraint_values(data, x, T).min() >= -1e-12


def test_polya_cvxpy_lp() -> None:
    cp = pytest.importorskip("cvxpy")
    rng = np.random.default_rng(5)
    data, x0 = random_constraint(rng)
    N = 3
    x = cp.Variable(3)
    params = {}
    exprs = {}
    for alpha, (A, b) in data.items():
        PA, Pb = cp.Parameter((2, 3)), cp.Parameter(2)
        PA.value, Pb.value = A, b
        params[alpha] = (PA, Pb)
        exprs[alpha] = PA @ x - Pb
    cons = polya_cvxpy_constraints(exprs, N) + [cp.abs(x) <= 20]
    c = rng.normal(size=3)
    prob = cp.Problem(cp.Minimize(c @ x), cons)
    assert prob.is_dpp()
    prob.solve(solver=cp.CLARABEL)
    assert prob.status == cp.OPTIMAL
    T = simplex_points(rng, 200, 3)
    assert constraint_values(data, x.value, T).min() >= -1e-6
    # same optimum as the stacked (A, b) LP
    A, b = polya_linear_constraints(data, N)
    res = linprog(c, A_ub=-A, b_ub=-b, bounds=[(-20, 20)] * 3, method="highs")
    assert_allclose(prob.value, res.fun, rtol=1e-6, atol=1e-6)
    # re-solve with new parameter values (the MPC use): still feasible for the new data
    data2 = {alpha: (A_ + 0.05 * rng.normal(size=A_.shape), b_) for alpha, (A_, b_) in data.items()}
    for alpha, (A_, b_) in data2.items():
        params[alpha][0].value = A_
    prob.solve(solver=cp.CLARABEL)
    assert prob.status == cp.OPTIMAL
    assert constraint_values(data2, x.value, T).min() >= -1e-6


def test_implied_rows_of_low_degree_polynomials() -> None:
    """A constant gives N + 1 identical rows (keep one); an affine polynomial's interior coefficients
    average its two vertex values (keep the vertices); a true degree-2 polynomial keeps every row."""
    _, C = polya_transform(2, [(0, 0)], 3)
    assert implied_rows(C) == [0, 1, 2]
    _, C = polya_transform(2, [(0, 0), (1, 0), (0, 1)], 3)
    assert implied_rows(C) == [1, 2, 3]
    _, C = polya_transform(2, [(0, 0), (2, 0), (1, 1), (0, 2)], 2)
    assert implied_rows(C) == []
    assert implied_rows(np.array([[1.0, 0.0], [0.0, 0.0], [2.0, 0.0]])) == [0, 1]


def test_pruned_polya_constraints_keep_the_optimum() -> None:
    cp = pytest.importorskip("cvxpy")
    rng = np.random.default_rng(11)
    x = cp.Variable(2)
    # degree 1 in theta (2 variables) plus a constant: many implied rows at N = 4
    exprs = {(0, 0): 1.0 + x[0], (1, 0): rng.normal(size=2) @ x, (0, 1): x[1] - 0.5}
    c = rng.normal(size=2)
    values, sizes = [], []
    for prune in (False, True):
        cons = polya_cvxpy_constraints(exprs, 4, normalize=True, prune=prune)
        prob = cp.Problem(cp.Minimize(c @ x), cons + [cp.abs(x) <= 3])
        prob.solve(solver=cp.CLARABEL)
        values.append(prob.value)
        sizes.append(len(cons))
    assert sizes == [6, 2]
    assert_allclose(values[1], values[0], rtol=1e-7, atol=1e-8)


def test_polya_degree_is_exact_for_fractions() -> None:
    """x^2 - (9/5) x y + y^2: the least degree with non-negative coefficients is 17, where a coefficient
    is exactly zero (so at 18 too); the strict certificate (all > 0) needs 19. With Fractions this is
    decided exactly; in floating point the zero at 17 rounds below zero and only a tolerance finds 17."""
    from fractions import Fraction

    from repro.analysis.polya import polya_coefficients, polya_degree

    p = {(2, 0): Fraction(1), (1, 1): Fraction(-9, 5), (0, 2): Fraction(1)}
    assert polya_degree(p, strict=False, max_degree=40) == 17
    assert polya_degree(p, strict=True, max_degree=40) == 19
    coeffs = polya_coefficients(p, 17)
    assert min(coeffs.values()) == 0 and all(isinstance(v, (int, Fraction)) for v in coeffs.values())
    assert min(polya_coefficients(p, 16).values()) < 0
    floats = {k: float(v) for k, v in p.items()}
    assert polya_degree(floats, strict=False, max_degree=40) == 19  # the rounded zero
    assert polya_degree(floats, strict=False, max_degree=40, tol=1e-9) == 17
