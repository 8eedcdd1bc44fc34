"""Tests for repro.analysis.magnus: the closed-form 2 x 2 exponential, the renormalised product and the
Magnus monodromy against scipy's expm, the adaptive route of repro.analysis.floquet and closed forms."""

from __future__ import annotations

from typing import Callable

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.linalg import expm

from repro.analysis.floquet import monodromy
from repro.analysis.magnus import expm_2x2, magnus_monodromy, magnus_steps, scaled_product


def batched(A: Callable[[float], np.ndarray]) -> Callable[[np.ndarray], np.ndarray]:
    return lambda t: np.array([A(float(tk)) for tk in t])


def mathieu(a: float, q: float) -> Callable[[float], np.ndarray]:
    """x'' + (a - 2 q cos 2t) x = 0 (period pi)."""
    return lambda t: np.array([[0.0, 1.0], [-(a - 2.0 * q * np.cos(2.0 * t)), 0.0]])


def damped_hill(c: float, eps: float = 0.2) -> Callable[[float], np.ndarray]:
    """x'' + c x' + (1 + eps cos t) x = 0 (period 2 pi)."""
    return lambda t: np.array([[0.0, 1.0], [-(1.0 + eps * np.cos(t)), -c]])


def full(s: object) -> np.ndarray:
    return s.matrix * np.exp(s.log_scale)  # type: ignore[attr-defined]


@pytest.mark.parametrize("scale, rtol", [(1e-9, 1e-13), (1e-3, 1e-13), (1.0, 1e-12), (10.0, 1e-10)])
def test_expm_2x2_is_scipys_expm(scale: float, rtol: float) -> None:
    """Real and complex eigenvalue pairs, near-zero discriminants included (at norms ~30 the entries reach
    1e7 and scipy's scaling and squaring is itself good to ~1e-11)."""
    M = np.random.default_rng(5).standard_normal((500, 2, 2)) * scale
    assert_allclose(expm_2x2(M), expm(M), rtol=rtol, atol=1e-14)


def test_expm_2x2_stiff_and_repeated_eigenvalues() -> None:
    """A stiff step (eigenvalues -0.85 and -1e5 per step) and a Jordan block (discriminant exactly 0)."""
    stiff = np.array([[0.0, 1.0], [-3.4e4, -2e7]]) * 0.005
    jordan = np.array([[-2.0, 1.0], [0.0, -2.0]])
    assert_allclose(expm_2x2(stiff), expm(stiff), rtol=1e-9, atol=1e-15)
    assert_allclose(expm_2x2(jordan), np.exp(-2.0) * np.array([[1.0, 1.0], [0.0, 1.0]]), rtol=1e-15)


def test_scaled_product_is_the_ordered_product() -> None:
    F = np.random.default_rng(6).standard_normal((37, 2, 2))
    P = np.eye(2)
    for f in F:
        P = f @ P
    assert_allclose(full(scaled_product(F)), P, rtol=1e-11)


def test_scaled_product_keeps_huge_and_tiny_scales() -> None:
    """1000 factors of e^(+-1): the product exp(+-1000) would overflow and underflow."""
    F = np.repeat(np.diag([np.e, 1.0 / np.e])[None], 1000, axis=0)
    s = scaled_product(F)
    assert_allclose(s.log_scale + np.log(s.matrix[0, 0]), 1000.0, rtol=1e-12)


def test_constant_matrix_is_exact_whatever_the_stiffness() -> None:
    A = np.array([[0.0, 1.0], [-3.4e4, -2.1e4]])
    s = magnus_monodromy(lambda t: np.repeat(A[None], t.size, axis=0), np.linspace(0.0, 0.1, 11))
    assert_allclose(full(s), expm(0.1 * A), rtol=1e-10, atol=1e-300)


def test_fourth_order_convergence() -> None:
    """Halving the step divides the error by about 16 (damped Hill equation over one period)."""
    A = damped_hill(0.1)
    ref = full(magnus_monodromy(batched(A), np.linspace(0.0, 2 * np.pi, 2049)))
    err = [np.max(np.abs(full(magnus_monodromy(batched(A), np.linspace(0.0, 2 * np.pi, n + 1))) - ref))
           for n in (16, 32)]
    assert 12.0 < err[0] / err[1] < 20.0


@pytest.mark.parametrize("a, q, c", [(1.0, 0.2, 0.0), (4.0, 1.0, 0.0), (1.0, 0.0, 0.0)])
def test_mathieu_monodromy_agrees_with_adaptive_route(a: float, q: float, c: float) -> None:
    """Mathieu: the Magnus product (400 steps) and DOP853 at rtol 1e-10 give the same monodromy."""
    A = mathieu(a, q)
    s = magnus_monodromy(batched(A), np.linspace(0.0, np.pi, 401))
    assert_allclose(full(s), monodromy(A, np.pi), rtol=1e-8, atol=1e-9)
    assert_allclose(np.linalg.det(full(s)), 1.0, rtol=1e-12)  # Liouville, trace 0


def test_damped_hill_monodromy_agrees_with_adaptive_route() -> None:
    A = damped_hill(0.3)
    s = magnus_monodromy(batched(A), np.linspace(0.0, 2 * np.pi, 201), substeps=2)
    assert_allclose(full(s), monodromy(A, 2 * np.pi), rtol=1e-8, atol=1e-9)
    assert_allclose(np.linalg.det(full(s)), np.exp(-0.3 * 2 * np.pi), rtol=1e-12)


def test_bad_input_raises() -> None:
    A = batched(mathieu(1.0, 0.1))
    with pytest.raises(ValueError, match="knots"):
        magnus_steps(A, np.array([0.0, 0.0, 1.0]), 1)
    with pytest.raises(ValueError, match="substeps"):
        magnus_steps(A, np.linspace(0.0, 1.0, 3), 0)
    with pytest.raises(ValueError, match="stack"):
        magnus_steps(lambda t: np.zeros((2, 2)), np.linspace(0.0, 1.0, 3), 1)
