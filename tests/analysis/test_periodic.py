"""Tests for repro.analysis.periodic: closed-form periodic solutions and shooting."""

from __future__ import annotations

from typing import Callable

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from scipy.integrate import solve_ivp

from repro.analysis.periodic import (
    PeriodicSolution,
    ShootingSolution,
    _fd_jacobian,
    periodic_linear,
    periodic_shooting,
)

TWO_PI = 2.0 * np.pi


# --- problems with closed-form periodic solutions ---------------------------


def first_order_R(t: float) -> np.ndarray:
    return np.array([[-1.0]])


def first_order_s(t: float) -> np.ndarray:
    return np.array([np.cos(t)])


def first_order_exact(t: np.ndarray) -> np.ndarray:
    """Periodic solution of g' = -g + cos t."""
    return ((np.cos(t) + np.sin(t)) / 2.0)[:, None]


def oscillator_R(damping: float, stiffness: float) -> Callable[[float], np.ndarray]:
    """Companion matrix of x'' + damping x' + stiffness x = forcing."""
    M = np.array([[0.0, 1.0], [-stiffness, -damping]])
    return lambda t: M


def cosine_forcing(amplitude: float = 1.0) -> Callable[[float], np.ndarray]:
    return lambda t: np.array([0.0, amplitude * np.cos(t)])


def oscillator_exact(t: np.ndarray) -> np.ndarray:
    """Steady state of x'' + 0.5 x' + 4 x = cos t: Re[e^{it} / (3 + 0.5 i)]."""
    denom = 3.0**2 + 0.5**2
    x = (3.0 * np.cos(t) + 0.5 * np.sin(t)) / denom
    v = (-3.0 * np.sin(t) + 0.5 * np.cos(t)) / denom
    return np.column_stack((x, v))


def duffing(t: float, x: np.ndarray) -> np.ndarray:
    """x'' + 0.3 x' + x + 0.5 x^3 = 0.4 cos t."""
    return np.array([x[1], -0.3 * x[1] - x[0] - 0.5 * x[0] ** 3 + 0.4 * np.cos(t)])


def linear_duffing_solution() -> PeriodicSolution:
    """Periodic solution of the linearised Duffing equation (cubic term dropped)."""
    return periodic_linear(oscillator_R(0.3, 1.0), cosine_forcing(0.4), TWO_PI)


# --- periodic_linear -------------------------------------------------------


def test_first_order_closed_form() -> None:
    sol = periodic_linear(first_order_R, first_order_s, TWO_PI)
    assert_allclose(sol.initial_state, [0.5], rtol=0.0, atol=1e-10)
    assert_allclose(sol.monodromy, [[np.exp(-TWO_PI)]], rtol=1e-9, atol=0.0)
    t = np.linspace(-3.0, 15.0, 41)
    assert_allclose(sol.evaluate(t), first_order_exact(t), rtol=0.0, atol=1e-8)


def test_forced_damped_oscillator_closed_form() -> None:
    sol = periodic_linear(oscillator_R(0.5, 4.0), cosine_forcing(), TWO_PI)
    denom = 9.25
    assert_allclose(sol.initial_state, [3.0 / denom, 0.5 / denom], rtol=0.0, atol=1e-10)
    t = np.linspace(0.0, 2.0 * TWO_PI, 37)
    assert_allclose(sol.evaluate(t), oscillator_exact(t), rtol=0.0, atol=1e-8)
    # derivative: (x, v)' = (v, -0.5 v - 4 x + cos t), compare with d/dt of the closed form
    shifted = oscillator_exact(t + np.pi / 2.0)  # d/dt cos t = cos(t + pi/2), same for sin
    assert_allclose(sol.derivative(t), shifted, rtol=0.0, atol=1e-8)


def test_nonzero_base_time() -> None:
    t0 = 1.1
    sol = periodic_linear(oscillator_R(0.5, 4.0), cosine_forcing(), TWO_PI, t0)
    assert_allclose(sol.initial_state, oscillator_exact(np.array([t0]))[0], rtol=0.0, atol=1e-10)


def test_solution_is_periodic() -> None:
    t0 = 0.0
    sol = periodic_linear(oscillator_R(0.5, 4.0), cosine_forcing(), TWO_PI, t0)
    assert sol.periodicity_residual < 1e-9
    assert_allclose(sol.evaluate(t0), sol.evaluate(t0 + TWO_PI), rtol=0.0, atol=1e-12)
    # approaching the end of the period from inside closes the orbit
    assert_allclose(
        sol.evaluate(t0 + TWO_PI - 1e-9)[0], sol.initial_state, rtol=0.0, atol=1e-8
    )
    # an independent integration over one period returns to the start
    ref = solve_ivp(
        lambda t, g: sol.R(t) @ g + sol.s(t),
        (t0, t0 + TWO_PI),
        sol.initial_state,
        method="DOP853",
        rtol=1e-11,
        atol=1e-13,
    )
    assert_allclose(ref.y[:, -1], sol.initial_state, rtol=0.0, atol=1e-9)


def test_evaluate_shape_for_scalar_and_array() -> None:
    sol = periodic_linear(oscillator_R(0.5, 4.0), cosine_forcing(), TWO_PI)
    assert sol.evaluate(1.0).shape == (1, 2)
    assert sol.evaluate(np.linspace(0.0, 1.0, 5)).shape == (5, 2)


def test_multipliers_of_damped_oscillator() -> None:
    # eigenvalues of the companion matrix are -0.25 +- i sqrt(4 - 1/16)
    sol = periodic_linear(oscillator_R(0.5, 4.0), cosine_forcing(), TWO_PI)
    assert_allclose(np.abs(sol.multipliers), np.exp(-0.25 * TWO_PI), rtol=1e-9, atol=0.0)


@pytest.mark.parametrize("omega", [1.0, 2.0])
def test_resonant_undamped_oscillator_is_singular(omega: float) -> None:
    # natural frequency an integer multiple of 2 pi / T: both multipliers are 1
    with pytest.raises(ValueError, match="condition number"):
        periodic_linear(oscillator_R(0.0, omega**2), cosine_forcing(), TWO_PI)


def test_bad_arguments_raise() -> None:
    with pytest.raises(ValueError, match="period"):
        periodic_linear(first_order_R, first_order_s, 0.0)
    with pytest.raises(ValueError, match="square"):
        periodic_linear(lambda t: np.ones((1, 2)), first_order_s, TWO_PI)
    with pytest.raises(ValueError, match="shape"):
        periodic_linear(first_order_R, lambda t: np.ones(2), TWO_PI)


# --- periodic_shooting -----------------------------------------------------


def test_shooting_duffing_converges_to_periodic_orbit() -> None:
    guess = linear_duffing_solution().initial_state
    sol = periodic_shooting(duffing, TWO_PI, guess)
    assert isinstance(sol, ShootingSolution)
    assert sol.converged, sol.message
    assert sol.periodicity_residual < 1e-9
    assert_allclose(sol.evaluate(0.0), sol.evaluate(TWO_PI), rtol=0.0, atol=1e-12)
    assert_allclose(sol.evaluate(TWO_PI - 1e-9)[0], sol.initial_state, rtol=0.0, atol=1e-8)
    # the cubic term moves the orbit away from the linear one
    assert np.max(np.abs(sol.initial_state - guess)) > 1e-2


def test_shooting_duffing_orbit_satisfies_liouville_and_is_stable() -> None:
    sol = periodic_shooting(duffing, TWO_PI, linear_duffing_solution().initial_state)
    # the variational matrix has constant trace -0.3
    assert_allclose(np.linalg.det(sol.monodromy), np.exp(-0.3 * TWO_PI), rtol=1e-7, atol=0.0)
    assert np.max(np.abs(sol.multipliers)) < 1.0


def test_shooting_with_analytic_jacobian_agrees() -> None:
    def jac(t: float, x: np.ndarray) -> np.ndarray:
        return np.array([[0.0, 1.0], [-1.0 - 1.5 * x[0] ** 2, -0.3]])

    guess = linear_duffing_solution().initial_state
    fd = periodic_shooting(duffing, TWO_PI, guess)
    exact = periodic_shooting(duffing, TWO_PI, guess, jac=jac)
    assert exact.converged
    assert_allclose(exact.initial_state, fd.initial_state, rtol=0.0, atol=1e-9)


def test_fd_jacobian_is_the_central_difference() -> None:
    """Column j is (f(x + h_j e_j) - f(x - h_j e_j)) / ((x_j + h_j) - (x_j - h_j)) with
    h_j = rel_step max(1, |x_j|), to the bit (the loop it replaced, written out)."""

    def f(t: float, x: np.ndarray) -> np.ndarray:
        return np.array([np.sin(x[0] * x[1]) + t, x[2] ** 3 - x[0], np.exp(0.1 * x[1]) * x[2]])

    rel_step = 6e-6
    for x in (np.array([0.3, -2.5, 1e-3]), np.array([40.0, 0.0, -7.0])):
        expected = np.empty((3, 3))
        for j in range(3):
            h = rel_step * max(1.0, abs(x[j]))
            xp, xm = x.copy(), x.copy()
            xp[j] += h
            xm[j] -= h
            expected[:, j] = (f(0.7, xp) - f(0.7, xm)) / (xp[j] - xm[j])
        assert_array_equal(_fd_jacobian(f, 0.7, x, rel_step), expected)


def test_shooting_with_stacked_field_is_the_same() -> None:
    """With ``f_stacked`` the variational equation takes the state and its 2n abscissae in one call:
    the same orbit, monodromy and iterations to the bit, in fewer calls."""
    calls = {"f": 0, "stacked": 0}

    def counted(t: float, x: np.ndarray) -> np.ndarray:
        calls["f"] += 1
        return duffing(t, x)

    def stacked(t: float, X: np.ndarray) -> np.ndarray:
        calls["stacked"] += 1
        return np.array([duffing(t, x) for x in X])

    guess = linear_duffing_solution().initial_state
    plain = periodic_shooting(counted, TWO_PI, guess)
    plain_calls = calls["f"]
    calls["f"] = 0
    fused = periodic_shooting(counted, TWO_PI, guess, f_stacked=stacked)
    assert fused.converged and fused.iterations == plain.iterations
    assert_array_equal(fused.initial_state, plain.initial_state)
    assert_array_equal(fused.monodromy, plain.monodromy)
    assert fused.periodicity_residual == plain.periodicity_residual
    assert calls["f"] + calls["stacked"] < plain_calls / 3  # 5 evaluations of f in one call


def test_shooting_linear_case_matches_periodic_linear() -> None:
    R = oscillator_R(0.5, 4.0)
    s = cosine_forcing()
    linear = periodic_linear(R, s, TWO_PI)
    shot = periodic_shooting(lambda t, x: R(t) @ x + s(t), TWO_PI, np.zeros(2))
    assert shot.converged
    assert_allclose(shot.initial_state, linear.initial_state, rtol=0.0, atol=1e-8)
    assert_allclose(shot.monodromy, linear.monodromy, rtol=0.0, atol=1e-8)


def test_shooting_reports_non_convergence() -> None:
    sol = periodic_shooting(duffing, TWO_PI, np.zeros(2), max_iter=1)
    assert not sol.converged
    assert sol.iterations == 1
    assert "no convergence" in sol.message


def test_shooting_bad_arguments_raise() -> None:
    with pytest.raises(ValueError, match="period"):
        periodic_shooting(duffing, -1.0, np.zeros(2))
    with pytest.raises(ValueError, match="x0_guess"):
        periodic_shooting(duffing, TWO_PI, np.zeros((2, 2)))
    with pytest.raises(ValueError, match="max_iter"):
        periodic_shooting(duffing, TWO_PI, np.zeros(2), max_iter=0)
    with pytest.raises(ValueError, match="tol"):
        periodic_shooting(duffing, TWO_PI, np.zeros(2), tol=0.0)
    with pytest.raises(ValueError, match="shape"):
        periodic_shooting(lambda t, x: np.zeros(3), TWO_PI, np.zeros(2))
