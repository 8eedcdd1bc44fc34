"""Tests for repro.models.float_solve: the solves on floats against numpy.linalg.solve (LAPACK)."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.models.float_solve import solve3, solve_spd


@pytest.mark.parametrize("zeros", [0, 1, 3])
def test_solve3_is_lapack_to_rounding(zeros: int) -> None:
    """solve3 (Gaussian elimination with partial pivoting) solves random 3x3 systems as numpy's LAPACK
    solve does, to 1e-13 of |x| times the condition number, also with zero entries placed at random
    (a zero leading pivot needs the row exchange); the residual A x - b is at rounding."""
    rng = np.random.default_rng(61 + zeros)
    for _ in range(500):
        A = rng.standard_normal((3, 3))
        A.flat[rng.choice(9, size=zeros, replace=False)] = 0.0
        b = rng.standard_normal(3)
        cond = np.linalg.cond(A)
        if cond > 1e8:
            continue
        x = np.asarray(solve3(A.tolist(), b.tolist()))
        x_ref = np.linalg.solve(A, b)
        assert_allclose(x, x_ref, rtol=0.0, atol=1e-13 * cond * np.abs(x_ref).max())
        assert_allclose(A @ x, b, rtol=0.0, atol=1e-13 * (np.abs(A).max() * np.abs(x).max() + np.abs(b).max()))


def test_solve3_leading_zero_pivot() -> None:
    """A system whose (0, 0) entry is zero (no solve without a row exchange) is solved exactly here."""
    A = [[0.0, 1.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 4.0]]
    assert solve3(A, [3.0, 4.0, 8.0]) == [2.0, 3.0, 2.0]


@pytest.mark.parametrize("n", [1, 2, 4, 6])
def test_solve_spd_is_lapack_to_rounding(n: int) -> None:
    """solve_spd (Cholesky) solves random symmetric positive definite systems as numpy's LAPACK solve does,
    to 1e-13 of |x| times the condition number."""
    rng = np.random.default_rng(7 + n)
    for _ in range(200):
        G = rng.standard_normal((n, n))
        A = G @ G.T + 1e-3 * np.eye(n)
        b = rng.standard_normal(n)
        cond = np.linalg.cond(A)
        if cond > 1e8:
            continue
        x_ref = np.linalg.solve(A, b)
        assert_allclose(solve_spd(A.tolist(), b.tolist()), x_ref, rtol=0.0,
                        atol=1e-13 * cond * np.abs(x_ref).max())
