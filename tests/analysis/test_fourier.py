"""Tests for repro.analysis.fourier: the orthonormal Fourier basis of FAT (fat2010, eq. (20))."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.analysis.fourier import (
    FourierBasis,
    fourier_approximation,
    fourier_basis,
    fourier_basis_derivative,
    fourier_basis_matrix,
    fourier_coefficients,
)

T = 2.5  # [s] a period that is not 2 pi, so the scaling is exercised


def test_shapes_and_explicit_entries() -> None:
    """Scalar t gives (n_terms,), an array (len(t), n_terms); entries are as documented."""
    z = fourier_basis(0.7, 5, T)
    assert z.shape == (5,)
    w = 2 * np.pi / T
    expected = [1 / np.sqrt(T), np.sqrt(2 / T) * np.cos(w * 0.7), np.sqrt(2 / T) * np.sin(w * 0.7),
                np.sqrt(2 / T) * np.cos(2 * w * 0.7), np.sqrt(2 / T) * np.sin(2 * w * 0.7)]
    assert_allclose(z, expected, rtol=1e-14)
    t = np.linspace(0.0, 3.0, 7)
    Z = fourier_basis(t, 41, T)
    assert Z.shape == (7, 41)
    assert_allclose(Z[3], fourier_basis(t[3], 41, T), rtol=0, atol=0)
    assert_allclose(fourier_basis_matrix(0.7, 5, T), z[None, :], rtol=0, atol=0)
    assert fourier_basis(0.3, 1, T).shape == (1,)


@pytest.mark.parametrize("n_terms", [1, 5, 41])
def test_orthonormal_on_one_period(n_terms: int) -> None:
    """Gram matrix int z z^T dt over one period is the identity (fine uniform grid)."""
    samples = 4000
    for t0 in (0.0, -1.3):
        t = t0 + T * np.arange(samples) / samples
        Z = fourier_basis(t, n_terms, T)
        gram = (T / samples) * Z.T @ Z
        assert_allclose(gram, np.eye(n_terms), rtol=0, atol=1e-10)


def test_trigonometric_polynomial_reproduced_exactly() -> None:
    """A trigonometric polynomial of degree <= N is reproduced to round-off."""
    w = 2 * np.pi / T

    def f(t: np.ndarray) -> np.ndarray:
        return 0.3 - 1.2 * np.cos(w * t) + 0.5 * np.sin(3 * w * t) + 2.0 * np.cos(5 * w * t + 0.4)

    n_terms = 11  # N = 5
    c = fourier_coefficients(f, n_terms, T, samples=256)
    t = np.linspace(-2.0, 7.0, 501)
    assert_allclose(fourier_approximation(c, t, T), f(t), rtol=0, atol=1e-12)
    assert fourier_approximation(c, 0.9, T) == pytest.approx(f(np.array(0.9)), abs=1e-12)
    # the coefficients themselves: the constant term is 0.3 sqrt(T)
    assert c[0] == pytest.approx(0.3 * np.sqrt(T), abs=1e-13)
    assert c[1] == pytest.approx(-1.2 * np.sqrt(T / 2), abs=1e-13)


def test_smooth_function_converges_spectrally() -> None:
    """For exp(sin(w t)) the max error falls monotonically and faster than any power of n_terms."""
    w = 2 * np.pi / T

    def f(t: np.ndarray) -> np.ndarray:
        return np.exp(np.sin(w * t))

    t = np.linspace(0.0, T, 2001)
    errors = []
    for n_terms in (5, 11, 21, 41):
        c = fourier_coefficients(f, n_terms, T)
        errors.append(np.max(np.abs(fourier_approximation(c, t, T) - f(t))))
    errors_arr = np.array(errors)
    assert np.all(np.diff(errors_arr) < 0)
    # measured with the default 4096 samples: 5.0e-2, 4.8e-5, 2.6e-11, 6e-15 (round-off)
    assert errors_arr[0] < 0.06
    assert errors_arr[1] < 1e-4
    assert errors_arr[2] < 1e-10
    assert errors_arr[3] < 1e-13
    # spectral, not algebraic: doubling the number of terms gains orders of magnitude, more each time
    assert errors_arr[0] / errors_arr[1] > 300
    assert errors_arr[1] / errors_arr[2] > 1e5


def test_function_with_a_jump_still_converges_in_l2() -> None:
    """For a square wave (Gibbs phenomenon: no uniform convergence) the L2 error still decreases."""
    def square(t: np.ndarray) -> np.ndarray:
        return np.where(np.mod(t, T) < T / 2, 1.0, -1.0)

    t = np.linspace(0.0, T, 20001)[:-1] + 0.5 * T / 20000
    l2 = []
    for n_terms in (5, 11, 21, 41, 81):
        c = fourier_coefficients(square, n_terms, T, samples=20000)
        err = fourier_approximation(c, t, T) - square(t)
        l2.append(np.sqrt(np.mean(err**2) * T))
    l2_arr = np.array(l2)
    assert np.all(np.diff(l2_arr) < 0)
    # L2 error ~ N^-1/2 for a jump: halving with four times the terms
    assert l2_arr[-1] < 0.6 * l2_arr[1]


def test_vector_valued_and_scalar_only_functions() -> None:
    """Matrix-valued f (entries projected independently) and scalar-only callables are accepted."""
    w = 2 * np.pi / T

    def fm(t: np.ndarray) -> np.ndarray:
        return np.stack([np.cos(w * t), 1.0 + 0 * t, np.sin(2 * w * t)], axis=-1).reshape(-1, 3)

    c = fourier_coefficients(fm, 5, T, samples=64)
    assert c.shape == (5, 3)
    t = np.linspace(0.0, T, 9)
    assert_allclose(fourier_approximation(c, t, T), fm(t), atol=1e-13)
    c_scalar = fourier_coefficients(lambda s: float(np.cos(w * s)), 5, T, samples=64)
    assert_allclose(c_scalar, c[:, 0], atol=1e-14)


@pytest.mark.parametrize("n_terms", [0, -3, 4, 2.0, True, "5"])
def test_bad_n_terms_named(n_terms: object) -> None:
    """An even, non-positive or non-integer n_terms is refused naming controller.n_terms."""
    with pytest.raises(ValueError, match=r"controller\.n_terms"):
        fourier_basis(0.1, n_terms, T)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"controller\.n_terms"):
        fourier_coefficients(np.sin, n_terms, T)  # type: ignore[arg-type]


@pytest.mark.parametrize("period", [0.0, -1.0, float("inf"), float("nan"), "x"])
def test_bad_period_named(period: object) -> None:
    """A non-positive or non-finite period is refused naming controller.period."""
    with pytest.raises(ValueError, match=r"controller\.period"):
        fourier_basis(0.1, 5, period)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"controller\.period"):
        fourier_approximation(np.zeros(5), 0.1, period)  # type: ignore[arg-type]


def test_bad_samples_and_coefficients() -> None:
    """Too few quadrature points and an even number of coefficients are refused."""
    with pytest.raises(ValueError, match="samples"):
        fourier_coefficients(np.sin, 41, T, samples=20)
    with pytest.raises(ValueError, match=r"controller\.n_terms"):
        fourier_approximation(np.zeros(4), 0.1, T)


@pytest.mark.parametrize("order", [1, 2])
def test_basis_derivative_matches_central_differences(order: int) -> None:
    """z'(t) and z''(t) (used by fat2010's full reference model) against central differences of z."""
    t, h = 0.7, 1e-4
    if order == 1:
        fd = (fourier_basis(t + h, 9, T) - fourier_basis(t - h, 9, T)) / (2 * h)
    else:
        fd = (fourier_basis(t + h, 9, T) - 2 * fourier_basis(t, 9, T) + fourier_basis(t - h, 9, T)) / h**2
    assert_allclose(fourier_basis_derivative(t, 9, T, order), fd, rtol=1e-5, atol=1e-6)
    assert_allclose(fourier_basis_derivative(t, 9, T, 0), fourier_basis(t, 9, T))
    with pytest.raises(ValueError, match="order"):
        fourier_basis_derivative(t, 9, T, -1)


@pytest.mark.parametrize("n_terms, period", [(1, 3.0), (5, T), (41, 100.0)])
def test_fourier_basis_object_is_fourier_basis_bit_for_bit(n_terms: int, period: float) -> None:
    """FourierBasis (constants computed once, the controller's route) gives exactly fourier_basis's values."""
    basis = FourierBasis(n_terms, period)
    for t in np.random.default_rng(4).uniform(-50.0, 250.0, 200):
        np.testing.assert_array_equal(basis(t), fourier_basis(t, n_terms, period))


@pytest.mark.parametrize("n_terms, period, key", [(4, 1.0, "controller.n_terms"), (5, 0.0, "controller.period")])
def test_fourier_basis_object_names_the_key(n_terms: int, period: float, key: str) -> None:
    with pytest.raises(ValueError, match=key):
        FourierBasis(n_terms, period)


def test_fourier_basis_derivatives_from_z_equal_the_phase_shift_route() -> None:
    """FourierBasis.derivatives (w_k (-sin, cos) and -w_k^2 z from z itself) equals fourier_basis_derivative
    (the phase advanced by pi/2 per order) to rounding."""
    basis = FourierBasis(41, 100.0)
    for t in np.random.default_rng(6).uniform(-20.0, 200.0, 100):
        z1, z2 = basis.derivatives(basis(t))
        for order, got in ((1, z1), (2, z2)):
            want = fourier_basis_derivative(t, 41, 100.0, order)
            assert_allclose(got, want, rtol=0, atol=1e-12 * np.max(np.abs(want)))
