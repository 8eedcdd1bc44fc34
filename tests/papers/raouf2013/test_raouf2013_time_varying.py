"""The time-varying internal dynamics A_f(t) of raouf2013, their Floquet exponents, and the non-linearity psi
of prop. 4 with its sector bounds (issue 17)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.analysis.internal_dynamics import internal_matrix
from repro.models.two_flexible_link import TwoFlexibleLink
from repro.papers.raouf2013.sector import (harmonic_coefficients, inverse_hinf_second_order, psi, row_terms,
                                           sector_along)
from repro.papers.raouf2013.time_varying import (DesiredJointMotion, PeriodicInternalDynamics,
                                                  desired_joint_motion, floquet_along, floquet_along_segments,
                                                  internal_matrix_along,
                                                  paper_matrix, periodic_internal_dynamics)
from repro.trajectories.triangle import Triangle
from repro.trajectories.virtual_space import QuasiStaticReference


@lru_cache(maxsize=2)
def _motion(zeta: float) -> tuple[TwoFlexibleLink, DesiredJointMotion]:
    model = TwoFlexibleLink(zeta=(zeta, zeta))
    tri = Triangle(vertices=((0.3, 0.3), (0.4, 0.3), (0.3, 0.4)), period=4.0)
    return model, desired_joint_motion(QuasiStaticReference(model, tri, 0.005, 1), 400)


@pytest.mark.parametrize("link, alpha", [(1, 0.8), (2, 0.9), (2, 0.95)])
def test_at_rest_A_f_is_the_papers_A_f0(link: int, alpha: float) -> None:
    """At rest and undeflected (every rate zero, q_f = 0), the Jacobian of the internal dynamics is the
    constant matrix of (53)/(60) (and the existing analysis' matrix) at any joint angles. (With q_f != 0
    it is not: dM/dq_f times K q_f enters.)"""
    model = TwoFlexibleLink()
    q = np.array([-0.3, 2.1, 0.0, 0.0])
    A = internal_matrix_along(model, link, alpha, q, np.zeros(4), np.zeros(4))
    assert_allclose(A, paper_matrix(model, q, link, alpha), rtol=1e-6, atol=1e-9)
    assert_allclose(A, internal_matrix(model, q, link, alpha), rtol=1e-6, atol=1e-9)


def _constant(A: np.ndarray, T: float = 2.0, n: int = 20) -> PeriodicInternalDynamics:
    t = np.linspace(0.0, T, n + 1)
    return PeriodicInternalDynamics(t=t, A=np.repeat(A[None], n + 1, axis=0), period=T)


def test_floquet_of_a_constant_matrix_is_its_eigenvalues() -> None:
    A = np.array([[0.0, 1.0], [-3.4e4, -21.0]])
    expected = np.sort(np.linalg.eigvals(A).real)[::-1]
    assert_allclose(floquet_along(_constant(A)).exponents, expected, rtol=1e-7)


def test_floquet_of_a_triangular_periodic_matrix_closed_form() -> None:
    """A(t) = [[a(t), c(t)], [0, b(t)]]: the multipliers are exp(int a) and exp(int b) exactly; here the
    exponents are -40 and +5 1/s, so that the renormalised product must keep both scales apart."""
    T = 2.0
    t = np.linspace(0.0, T, 401)
    w = 2 * np.pi / T
    A = np.zeros((t.size, 2, 2))
    A[:, 0, 0] = -40.0 + 30.0 * np.cos(w * t)
    A[:, 1, 1] = 5.0 + 3.0 * np.sin(2 * w * t)
    A[:, 0, 1] = 100.0 * np.sin(w * t)
    A[-1] = A[0]  # the same instant (rounding of sin, cos at T)
    res = floquet_along(PeriodicInternalDynamics(t=t, A=A, period=T))
    assert_allclose(res.exponents, [5.0, -40.0], rtol=1e-6)


@pytest.mark.parametrize("link, alpha", [(2, 0.9), (1, 0.8), (2, 0.5)])
def test_magnus_floquet_agrees_with_the_adaptive_route(link: int, alpha: float) -> None:
    """The Magnus product on the spline's knots and the adaptive DOP853 segments give the same exponents
    (the adaptive route's own error is ~1e-9 relative, rtol 1e-9 per segment)."""
    model, motion = _motion(0.01)
    dyn = periodic_internal_dynamics(model, motion, link, alpha)
    assert_allclose(floquet_along(dyn).exponents, floquet_along_segments(dyn).exponents, rtol=2e-8)


def test_magnus_floquet_near_the_singular_weight_keeps_liouville() -> None:
    """alpha2 = 0.928 (m~2 small, -D/m~ ~ -700 1/s): the exponents' sum is the mean trace to 1e-10 and the
    exponent the frozen-time mean (the adaptive segments drift there by ~2e-5 relative)."""
    model, motion = _motion(0.01)
    dyn = periodic_internal_dynamics(model, motion, 2, 0.928)
    res = floquet_along(dyn)
    assert_allclose(np.sum(res.exponents), dyn.mean_trace(), rtol=1e-10)
    assert_allclose(res.largest, np.mean(dyn.frozen_max_re()[:-1]), rtol=1e-8)


def test_liouville_and_frozen_time_agreement_link2() -> None:
    """Along the triangle at alpha2 = 0.9: the exponents' sum is the mean trace (Liouville), and the
    exponent equals the time mean of the frozen-time real part (slow, small variation of A_f(t))."""
    model, motion = _motion(0.01)
    dyn = periodic_internal_dynamics(model, motion, 2, 0.9)
    res = floquet_along(dyn)
    assert_allclose(np.sum(res.exponents), dyn.mean_trace(), rtol=1e-7)
    assert_allclose(res.largest, np.mean(dyn.frozen_max_re()[:-1]), rtol=1e-5)
    assert_allclose(res.largest, -10.52937, rtol=1e-5)  # regression
    # A_f(t) is periodic and does not tend to A_f0: its stiffness entry varies by ~0.15 %
    rel = max(np.linalg.norm(Ak - dyn.A[0]) for Ak in dyn.A) / np.linalg.norm(dyn.A[0])
    assert 1e-4 < rel < 1e-2


def test_undamped_internal_dynamics_are_floquet_unstable() -> None:
    """Without structural damping the frozen A_f0 is marginal, and the time-varying Coriolis terms give a
    small positive exponent along the triangle (the control of internal_dynamics_floquet_stable)."""
    model, motion = _motion(0.0)
    res = floquet_along(periodic_internal_dynamics(model, motion, 2, 0.9))
    assert_allclose(res.largest, 3.2076e-4, rtol=1e-2)
    np.testing.assert_array_less(0.0, res.largest)


def test_row_terms_are_a_first_harmonic_of_q_r2() -> None:
    """g(t, theta) = a sin + b cos + e exactly (the structure of (47)-(48)), at instants of the motion."""
    model, motion = _motion(0.01)
    for k in (0, 57, 133, 290):
        q, qd, qdd = motion.q[k], motion.qd[k], motion.qdd[k]
        a, b, e = harmonic_coefficients(model, q, qd, qdd)
        for th in (-2.9, -0.4, 0.8, 2.2):
            assert_allclose(row_terms(model, q, qd, qdd, th), a * np.sin(th) + b * np.cos(th) + e, atol=1e-12)


def test_psi_identity_and_sector() -> None:
    """(51) is g(theta_d) - g(theta_d - y), and |psi| <= (|a| + |b|) |y| (52)."""
    model, motion = _motion(0.01)
    q, qd, qdd = motion.q[133], motion.qd[133], motion.qdd[133]
    a, b, _ = harmonic_coefficients(model, q, qd, qdd)
    th = float(q[3])
    y = np.linspace(-0.8, 0.8, 33)
    direct = np.array([row_terms(model, q, qd, qdd, th) - row_terms(model, q, qd, qdd, th - yk) for yk in y])
    assert_allclose(psi(a, b, th, y), direct, atol=1e-12)
    assert np.all(np.abs(direct) <= (abs(a) + abs(b)) * np.abs(y) + 1e-15)


def test_inverse_hinf_closed_form_against_a_frequency_sweep() -> None:
    gain, m, d, k = 2.7, 0.0156, 0.33, 536.0
    w = np.linspace(0.0, 400.0, 400001)
    sweep = np.max(np.abs(gain / (k - m * w**2 + 1j * d * w)))
    assert_allclose(inverse_hinf_second_order(gain, m, d, k), 1.0 / sweep, rtol=1e-6)
    assert inverse_hinf_second_order(gain, m, 0.0, k) == 0.0  # undamped resonance: sup |G| unbounded
    assert_allclose(inverse_hinf_second_order(gain, m, 10.0, k), k / gain)  # overdamped: the static gain


def test_sector_regression_along_the_triangle() -> None:
    model, motion = _motion(0.01)
    sec = sector_along(model, motion.t, motion.q, motion.qd, motion.qdd)
    assert_allclose([sec.k_paper, sec.k_tight], [0.35953, 0.33832], rtol=1e-3)
