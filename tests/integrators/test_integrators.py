"""Tests for repro.integrators: each checks a result with a known (closed-form) answer."""

from __future__ import annotations

from typing import Callable

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.controllers.base import ContinuousLaw, ControlOutput
from repro.integrators import RK4, AdaptiveRK, Euler, Solution
from repro.integrators.base import state_fault
from repro.simulation import ClosedLoop

LOG10 = float(np.log(10.0))


# --------------------------------------------------------------------------------------------------
# Small closed-loop systems
# --------------------------------------------------------------------------------------------------


class _Unfused:
    """``loop_dynamics`` of a small system: its two calls, as a ``System`` without a fused route has it."""

    def loop_dynamics(self, t: float, x: np.ndarray) -> np.ndarray:
        """dynamics(t, x, control(t, x))."""
        return self.dynamics(t, x, self.control(t, x))  # type: ignore[attr-defined]


class Oscillator(_Unfused):
    """Harmonic oscillator x'' = -x as x = (q, q'); no input. Exact: q = cos t for x0 = (1, 0)."""

    n_x = 2
    n_u = 0

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """No input."""
        return np.zeros(0)

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """(q', q'') = (q', -q)."""
        return np.array([x[1], -x[0]])

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None

    @staticmethod
    def exact(t: float) -> np.ndarray:
        """Solution from x0 = (1, 0)."""
        return np.array([np.cos(t), -np.sin(t)])


class CosScalar(_Unfused):
    """Linear time-varying scalar x' = cos(t) x; no input. Exact: x = x0 exp(sin t) (from t0 = 0)."""

    n_x = 1
    n_u = 0

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """No input."""
        return np.zeros(0)

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """cos(t) x."""
        return np.cos(t) * x

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None

    @staticmethod
    def exact(t: float) -> np.ndarray:
        """Solution from x0 = 1 at t0 = 0."""
        return np.array([np.exp(np.sin(t))])


class ScalarFeedback(_Unfused):
    """Plant x' = a x + b u with state feedback u = -K x (sampled by the integrator)."""

    n_x = 1
    n_u = 1

    def __init__(self, a: float = 0.5, b: float = 1.0, K: float = 2.0) -> None:
        self.a, self.b, self.K = a, b, K

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """u = -K x."""
        return np.array([-self.K * x[0]])

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """a x + b u."""
        return np.array([self.a * x[0] + self.b * u[0]])

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None

    def zoh_factor(self, dt: float) -> float:
        """Exact sampled-data map x_{k+1} = phi x_k with u held over [t_k, t_k + dt)."""
        e = np.exp(self.a * dt)
        return float(e - (e - 1.0) / self.a * self.b * self.K)


class Growth(_Unfused):
    """x' = x: grows as e^t, used to reach a divergence bound."""

    n_x = 1
    n_u = 0

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """No input."""
        return np.zeros(0)

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """x."""
        return np.array(x, dtype=float)

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None


class NaNAfter(_Unfused):
    """x' = -x until t_bad, then the dynamics return NaN."""

    n_x = 1
    n_u = 0

    def __init__(self, t_bad: float) -> None:
        self.t_bad = t_bad

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """No input."""
        return np.zeros(0)

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """-x, or NaN once t > t_bad."""
        return np.array([np.nan]) if t > self.t_bad else -np.asarray(x, dtype=float)

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None


class Counting(_Unfused):
    """Time-varying input u = sin t + x with x' = -x + u; records every call."""

    n_x = 1
    n_u = 1

    def __init__(self) -> None:
        self.n_dynamics = 0
        self.n_control = 0

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """u = sin t + x."""
        self.n_control += 1
        return np.array([np.sin(t) + x[0]])

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """-x + u."""
        self.n_dynamics += 1
        return np.array([-x[0] + u[0]])

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None


ALL_KINDS: list[Callable[..., object]] = [Euler, RK4, AdaptiveRK]


def error_at_one(integrator: object, system: Oscillator | CosScalar, x0: np.ndarray) -> float:
    """max-norm error of the state at t = 1 against the exact solution."""
    sol = integrator.integrate(system, x0, 0.0, 1.0)  # type: ignore[attr-defined]
    assert sol.status == "ok"
    assert_allclose(sol.t[-1], 1.0, rtol=0, atol=1e-12)
    return float(np.max(np.abs(sol.x[-1] - system.exact(1.0))))


PROBLEMS = [
    pytest.param(Oscillator(), np.array([1.0, 0.0]), id="oscillator"),
    pytest.param(CosScalar(), np.array([1.0]), id="cos-scalar"),
]


# --------------------------------------------------------------------------------------------------
# Convergence order and accuracy
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("system, x0", PROBLEMS)
def test_euler_is_first_order(system: Oscillator | CosScalar, x0: np.ndarray) -> None:
    """Halving dt halves Euler's error at t = 1: observed order 1 +- 0.1 for dt = 2^-4 ... 2^-9."""
    dts = [2.0 ** -k for k in range(4, 10)]
    errors = np.array([error_at_one(Euler(dt), system, x0) for dt in dts])
    orders = np.log2(errors[:-1] / errors[1:])
    assert_allclose(orders, 1.0, atol=0.1)


@pytest.mark.parametrize("system, x0", PROBLEMS)
def test_rk4_is_fourth_order(system: Oscillator | CosScalar, x0: np.ndarray) -> None:
    """Halving dt divides RK4's error at t = 1 by 16: observed order 4 +- 0.2 for dt = 2^-2 ... 2^-6."""
    dts = [2.0 ** -k for k in range(2, 7)]
    errors = np.array([error_at_one(RK4(dt), system, x0) for dt in dts])
    assert np.all(errors > 1e-13), "errors must stay above round-off for the order to mean anything"
    orders = np.log2(errors[:-1] / errors[1:])
    assert_allclose(orders, 4.0, atol=0.2)


@pytest.mark.parametrize("hold", [True, False])
@pytest.mark.parametrize("system, x0", PROBLEMS)
def test_rk4_hold_irrelevant_without_input(system: Oscillator | CosScalar, x0: np.ndarray,
                                           hold: bool) -> None:
    """With n_u = 0 the hold flag changes nothing: both are the same RK4 recursion."""
    a = RK4(0.05, hold=hold).integrate(system, x0, 0.0, 1.0)
    b = RK4(0.05, hold=not hold).integrate(system, x0, 0.0, 1.0)
    assert_allclose(a.x, b.x, rtol=0, atol=1e-15)
    assert a.u.shape == (len(a.t), 0)


@pytest.mark.parametrize("method", ["RK45", "RK23", "DOP853"])
@pytest.mark.parametrize("system, x0", PROBLEMS)
@pytest.mark.parametrize("rtol", [1e-6, 1e-9])
def test_adaptive_meets_tolerance(system: Oscillator | CosScalar, x0: np.ndarray, method: str,
                                  rtol: float) -> None:
    """AdaptiveRK's error at t = 1 is below 100 * rtol * max(1, |x(1)|) (atol = rtol / 1000)."""
    integ = AdaptiveRK(dt=0.1, method=method, rtol=rtol, atol=rtol * 1e-3)
    err = error_at_one(integ, system, x0)
    scale = max(1.0, float(np.max(np.abs(system.exact(1.0)))))
    assert err < 100.0 * rtol * scale


def test_adaptive_matches_exact_at_every_sample() -> None:
    """With tight tolerances every reported sample is on the exact solution."""
    system = CosScalar()
    sol = AdaptiveRK(dt=0.05, rtol=1e-11, atol=1e-13).integrate(system, np.array([1.0]), 0.0, 3.0)
    assert sol.status == "ok"
    assert_allclose(sol.x[:, 0], np.exp(np.sin(sol.t)), rtol=1e-8, atol=0)


# --------------------------------------------------------------------------------------------------
# Zero-order hold (sampled controller) versus continuous controller
# --------------------------------------------------------------------------------------------------


ZOH_DT = 0.1
ZOH_T1 = 2.0


def test_euler_sampled_data_recursion_is_exact() -> None:
    """Euler with u = -K x_k: x_{k+1} = (1 + dt (a - b K)) x_k exactly."""
    s = ScalarFeedback()
    sol = Euler(ZOH_DT).integrate(s, np.array([1.0]), 0.0, ZOH_T1)
    k = np.arange(len(sol.t))
    assert_allclose(sol.x[:, 0], (1.0 + ZOH_DT * (s.a - s.b * s.K)) ** k, rtol=1e-12, atol=0)


def test_adaptive_hold_matches_exact_sampled_data_solution() -> None:
    """AdaptiveRK(hold=True) with tight tolerances follows x_{k+1} = phi x_k, phi the exact ZOH map."""
    s = ScalarFeedback()
    sol = AdaptiveRK(dt=ZOH_DT, hold=True, rtol=1e-12, atol=1e-14).integrate(
        s, np.array([1.0]), 0.0, ZOH_T1)
    k = np.arange(len(sol.t))
    assert_allclose(sol.x[:, 0], s.zoh_factor(ZOH_DT) ** k, rtol=1e-9, atol=0)
    # the held input really is the sampled one
    assert_allclose(sol.u[:, 0], -s.K * sol.x[:, 0], rtol=1e-14, atol=0)


def test_rk4_hold_step_is_truncated_exponential() -> None:
    """RK4 with a held input is the 4th-order Taylor polynomial of the exact ZOH map.

    For x' = a x + c (c = -b K x_k held): x_{k+1} = x_k + (a x_k + c)(h + a h^2/2 + a^2 h^3/6 + a^3 h^4/24).
    """
    s = ScalarFeedback()
    h = ZOH_DT
    series = h + s.a * h**2 / 2 + s.a**2 * h**3 / 6 + s.a**3 * h**4 / 24
    factor = 1.0 + (s.a - s.b * s.K) * series
    sol = RK4(h, hold=True).integrate(s, np.array([1.0]), 0.0, ZOH_T1)
    k = np.arange(len(sol.t))
    assert_allclose(sol.x[:, 0], factor**k, rtol=1e-12, atol=0)


def test_rk4_hold_one_step_error_is_fifth_order() -> None:
    """One held RK4 step deviates from the exact ZOH map by O(dt^5): below the leading term's bound
    1.1 |a - bK| |a|^4 dt^5 / 120 (x0 = 1), and halving dt divides it by 32 (order 5 +- 0.2)."""
    s = ScalarFeedback()
    dts = np.array([0.4, 0.2, 0.1, 0.05])
    errors = []
    for h in dts:
        sol = RK4(float(h), hold=True).integrate(s, np.array([1.0]), 0.0, float(h))
        assert len(sol.t) == 2
        errors.append(abs(sol.x[1, 0] - s.zoh_factor(float(h))))
    errors_arr = np.array(errors)
    bound = 1.1 * abs(s.a - s.b * s.K) * abs(s.a) ** 4 * dts**5 / 120.0
    assert np.all(errors_arr <= bound)
    assert_allclose(np.log2(errors_arr[:-1] / errors_arr[1:]), 5.0, atol=0.2)


def test_rk4_hold_whole_run_close_to_sampled_data() -> None:
    """Over the run, RK4(hold=True) stays within the accumulated O(dt^5) step errors of x_k = phi^k."""
    s = ScalarFeedback()
    sol = RK4(ZOH_DT, hold=True).integrate(s, np.array([1.0]), 0.0, ZOH_T1)
    k = np.arange(len(sol.t))
    n_steps = len(sol.t) - 1
    step_bound = 1.1 * abs(s.a - s.b * s.K) * abs(s.a) ** 4 * ZOH_DT**5 / 120.0
    assert_allclose(sol.x[:, 0], s.zoh_factor(ZOH_DT) ** k, rtol=0, atol=n_steps * step_bound)


@pytest.mark.parametrize("integrator", [
    pytest.param(RK4(0.01, hold=False), id="rk4"),
    pytest.param(AdaptiveRK(0.1, hold=False, rtol=1e-11, atol=1e-13), id="adaptive"),
])
def test_continuous_controller_follows_closed_loop_exponential(integrator: object) -> None:
    """hold=False recomputes u = -K x at every evaluation: x(t) = e^{(a - bK) t} x0."""
    s = ScalarFeedback()
    sol = integrator.integrate(s, np.array([1.0]), 0.0, ZOH_T1)  # type: ignore[attr-defined]
    assert sol.status == "ok"
    assert_allclose(sol.x[:, 0], np.exp((s.a - s.b * s.K) * sol.t), rtol=1e-8, atol=0)


def test_hold_and_continuous_differ_by_sampling_effect() -> None:
    """The held and the continuous controller give visibly different runs (the ZOH map is not e^{(a-bK)dt})."""
    s = ScalarFeedback()
    held = AdaptiveRK(ZOH_DT, hold=True, rtol=1e-11, atol=1e-13).integrate(s, np.array([1.0]), 0.0, 1.0)
    cont = AdaptiveRK(ZOH_DT, hold=False, rtol=1e-11, atol=1e-13).integrate(s, np.array([1.0]), 0.0, 1.0)
    expected_gap = abs(s.zoh_factor(ZOH_DT) ** 10 - np.exp((s.a - s.b * s.K) * 1.0))
    assert expected_gap > 1e-2
    assert_allclose(abs(held.x[-1, 0] - cont.x[-1, 0]), expected_gap, rtol=1e-6)


# --------------------------------------------------------------------------------------------------
# Sample times, inputs, evaluation counts
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("kind", ALL_KINDS)
def test_sample_times_from_t0_to_t1_inclusive(kind: Callable[..., object]) -> None:
    """t = t0 + k dt, k = 0..n, ending at t1 when t1 - t0 is a multiple of dt (here 0.7 / 0.1)."""
    sol: Solution = kind(0.1).integrate(CosScalar(), np.array([1.0]), 0.3, 1.0)  # type: ignore[attr-defined]
    assert sol.status == "ok"
    assert len(sol.t) == 8
    assert_allclose(sol.t, 0.3 + 0.1 * np.arange(8), rtol=0, atol=1e-12)
    assert_allclose(sol.t_end, 1.0, rtol=0, atol=1e-12)
    assert sol.x.shape == (8, 1) and sol.u.shape == (8, 0)


@pytest.mark.parametrize("kind", ALL_KINDS)
def test_sample_times_stop_before_t1_when_not_a_multiple(kind: Callable[..., object]) -> None:
    """With t1 = 1.05 and dt = 0.1 the last sample is t = 1.0 (the last multiple not after t1)."""
    sol: Solution = kind(0.1).integrate(CosScalar(), np.array([1.0]), 0.0, 1.05)  # type: ignore[attr-defined]
    assert len(sol.t) == 11
    assert_allclose(sol.t, 0.1 * np.arange(11), rtol=0, atol=1e-12)
    assert sol.t[-1] <= 1.05 and 1.05 - sol.t[-1] < 0.1


@pytest.mark.parametrize("integrator", [
    pytest.param(Euler(0.1), id="euler"),
    pytest.param(RK4(0.1, hold=True), id="rk4-hold"),
    pytest.param(RK4(0.1, hold=False), id="rk4-continuous"),
    pytest.param(AdaptiveRK(0.1, hold=True), id="adaptive-hold"),
    pytest.param(AdaptiveRK(0.1, hold=False), id="adaptive-continuous"),
])
def test_u_k_is_control_at_sample(integrator: object) -> None:
    """Solution.u[k] is control(t_k, x_k): the input applied from t_k on."""
    system = Counting()
    sol = integrator.integrate(system, np.array([0.5]), 0.0, 1.0)  # type: ignore[attr-defined]
    expected = np.array([system.control(t, x) for t, x in zip(sol.t, sol.x)])
    assert_allclose(sol.u, expected, rtol=0, atol=1e-15)


def test_euler_step_uses_input_from_t_k() -> None:
    """Euler: x_{k+1} = x_k + dt f(t_k, x_k, u_k) with the recorded u_k."""
    system = Counting()
    dt = 0.1
    sol = Euler(dt).integrate(system, np.array([0.5]), 0.0, 1.0)
    pred = np.array([x + dt * system.dynamics(t, x, u) for t, x, u in zip(sol.t[:-1], sol.x[:-1], sol.u[:-1])])
    assert_allclose(sol.x[1:], pred, rtol=0, atol=1e-15)


@pytest.mark.parametrize("integrator, per_step", [
    pytest.param(Euler(0.1), 1, id="euler"),
    pytest.param(RK4(0.1), 4, id="rk4"),
    pytest.param(AdaptiveRK(0.1), None, id="adaptive"),
])
def test_n_evaluations_counts_dynamics_calls(integrator: object, per_step: int | None) -> None:
    """n_evaluations equals the number of calls of dynamics (1 or 4 per step for Euler / RK4)."""
    system = Counting()
    sol = integrator.integrate(system, np.array([0.5]), 0.0, 1.0)  # type: ignore[attr-defined]
    assert sol.n_evaluations == system.n_dynamics
    if per_step is not None:
        assert sol.n_evaluations == per_step * (len(sol.t) - 1)


@pytest.mark.parametrize("integrator", [
    pytest.param(RK4(0.1, hold=True), id="rk4"),
    pytest.param(AdaptiveRK(0.1, hold=True), id="adaptive"),
])
def test_hold_samples_control_once_per_interval(integrator: object) -> None:
    """With hold=True the controller is evaluated only at the sample instants."""
    system = Counting()
    sol = integrator.integrate(system, np.array([0.5]), 0.0, 1.0)  # type: ignore[attr-defined]
    assert system.n_control == len(sol.t)


# --------------------------------------------------------------------------------------------------
# Divergence
# --------------------------------------------------------------------------------------------------


def _check_truncated(sol: Solution, bound: float) -> None:
    """Arrays hold the same number of good samples, all finite and within the bound."""
    n = len(sol.t)
    assert sol.x.shape[0] == n and sol.u.shape[0] == n
    assert np.all(np.isfinite(sol.x))
    assert np.all(np.abs(sol.x) <= bound)
    if n:
        assert sol.t_end == sol.t[-1]


@pytest.mark.parametrize("dt", [0.01, 0.05])
def test_euler_divergence_at_discrete_crossing(dt: float) -> None:
    """x' = x, bound 10: Euler's x_k = (1 + dt)^k, so the last good sample is k = floor(ln 10 / ln(1 + dt))."""
    sol = Euler(dt, bound=10.0).integrate(Growth(), np.array([1.0]), 0.0, 5.0)
    assert sol.status == "diverged"
    k_last = int(np.floor(LOG10 / np.log1p(dt)))
    assert len(sol.t) == k_last + 1
    assert_allclose(sol.t_end, k_last * dt, rtol=0, atol=1e-12)
    assert "bound" in sol.message and "10" in sol.message
    _check_truncated(sol, 10.0)


@pytest.mark.parametrize("integrator", [
    pytest.param(RK4(0.01, bound=10.0), id="rk4"),
    pytest.param(AdaptiveRK(0.01, bound=10.0), id="adaptive"),
    pytest.param(RK4(0.05, bound=10.0), id="rk4-coarse"),
    pytest.param(AdaptiveRK(0.05, bound=10.0), id="adaptive-coarse"),
])
def test_divergence_near_log10(integrator: object) -> None:
    """x' = x from 1 with bound 10 stops as diverged with ln 10 - dt < t_end <= ln 10."""
    dt = integrator.dt  # type: ignore[attr-defined]
    sol = integrator.integrate(Growth(), np.array([1.0]), 0.0, 5.0)  # type: ignore[attr-defined]
    assert sol.status == "diverged"
    assert LOG10 - dt < sol.t_end <= LOG10 + 1e-9
    assert "bound" in sol.message and "10" in sol.message
    _check_truncated(sol, 10.0)


@pytest.mark.parametrize("kind", ALL_KINDS)
def test_initial_state_outside_bound(kind: Callable[..., object]) -> None:
    """A state beyond the bound at t0 gives a diverged run with no samples and t_end = t0."""
    sol: Solution = kind(0.1, bound=10.0).integrate(Growth(), np.array([20.0]), 0.5, 1.0)  # type: ignore
    assert sol.status == "diverged"
    assert len(sol.t) == 0 and sol.x.shape == (0, 1) and sol.u.shape == (0, 0)
    assert sol.t_end == 0.5


@pytest.mark.parametrize("kind", ALL_KINDS)
def test_nan_from_dynamics_is_divergence(kind: Callable[..., object]) -> None:
    """Dynamics returning NaN after t = 0.5 stop the run as diverged; only finite samples are kept."""
    sol: Solution = kind(0.1).integrate(NaNAfter(0.5), np.array([1.0]), 0.0, 2.0)  # type: ignore
    assert sol.status == "diverged"
    assert sol.message
    assert 0.5 - 1e-12 <= sol.t_end < 0.8
    _check_truncated(sol, np.inf)
    # the good samples are the right ones (x' = -x up to t = 0.5)
    good = sol.t <= 0.5 + 1e-12
    assert_allclose(sol.x[good, 0], np.exp(-sol.t[good]), rtol=0.06)


@pytest.mark.parametrize("x, fault", [
    ([1.0, -2.0], ""), ([], ""), ([10.0, -10.0], ""),  # the bound itself is inside
    ([1.0, np.nan], "not finite"), ([np.nan, 20.0], "not finite"), ([20.0, np.nan], "not finite"),
    ([np.inf, 1.0], "not finite"), ([1.0, -np.inf], "not finite"), ([np.nan, np.inf], "not finite"),
    ([1.0, 10.5], "left the bound"), ([-11.0, 1.0], "left the bound"),
])
def test_state_fault_names_a_non_finite_state_before_the_bound(x: list[float], fault: str) -> None:
    """A NaN or infinite entry is "not finite" wherever it sits (also beside an entry beyond the bound);
    otherwise |x| > bound leaves it; an empty state is acceptable."""
    message = state_fault(np.array(x, dtype=float), 10.0)
    assert (fault in message) if fault else message == ""


@pytest.mark.parametrize("kind", ALL_KINDS)
def test_ok_run_has_full_samples(kind: Callable[..., object]) -> None:
    """A bounded run is 'ok' with an empty message and all samples."""
    sol: Solution = kind(0.1).integrate(CosScalar(), np.array([1.0]), 0.0, 1.0)  # type: ignore
    assert sol.status == "ok" and sol.message == ""
    assert len(sol.t) == 11


# --------------------------------------------------------------------------------------------------
# Bad input
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("kind", ALL_KINDS)
@pytest.mark.parametrize("dt", [0.0, -0.1, np.nan, np.inf])
def test_bad_dt_raises(kind: Callable[..., object], dt: float) -> None:
    """dt <= 0 or non-finite is rejected, naming integrator.dt."""
    with pytest.raises(ValueError, match=r"integrator\.dt"):
        kind(dt)


@pytest.mark.parametrize("kind", ALL_KINDS)
@pytest.mark.parametrize("bound", [0.0, -1.0])
def test_bad_bound_raises(kind: Callable[..., object], bound: float) -> None:
    """bound <= 0 is rejected, naming integrator.bound."""
    with pytest.raises(ValueError, match=r"integrator\.bound"):
        kind(0.1, bound=bound)


def test_unknown_method_raises() -> None:
    """AdaptiveRK(method='foo') names integrator.method and the valid choices."""
    with pytest.raises(ValueError, match=r"integrator\.method.*RK45"):
        AdaptiveRK(0.1, method="foo")


@pytest.mark.parametrize("name", ["rtol", "atol"])
def test_bad_tolerance_raises(name: str) -> None:
    """Non-positive rtol / atol are rejected, naming the key."""
    with pytest.raises(ValueError, match=rf"integrator\.{name}"):
        AdaptiveRK(0.1, **{name: 0.0})


def test_rtol_none_is_refused() -> None:
    """atol = None means atol = rtol (one threshold); rtol = None is refused."""
    with pytest.raises((ValueError, TypeError)):
        AdaptiveRK(0.1, rtol=None)  # type: ignore[arg-type]


@pytest.mark.parametrize("hold", [True, False])
@pytest.mark.parametrize("system, x0", PROBLEMS)
def test_atol_none_is_atol_equal_to_rtol(system: Oscillator | CosScalar, x0: np.ndarray, hold: bool) -> None:
    """AdaptiveRK(atol=None) integrates exactly as with atol = rtol (the same floats), and differently
    from a looser atol (so the setting reaches the solver)."""
    one = AdaptiveRK(0.1, rtol=1e-4, atol=None, hold=hold).integrate(system, x0, 0.0, 2.0)
    same = AdaptiveRK(0.1, rtol=1e-4, atol=1e-4, hold=hold).integrate(system, x0, 0.0, 2.0)
    loose = AdaptiveRK(0.1, rtol=1e-4, atol=1.0, hold=hold).integrate(system, x0, 0.0, 2.0)
    np.testing.assert_array_equal(one.x, same.x)
    assert one.n_evaluations == same.n_evaluations > loose.n_evaluations


@pytest.mark.parametrize("kind", ALL_KINDS)
@pytest.mark.parametrize("t1", [1.0, 0.5])
def test_end_not_after_start_raises(kind: Callable[..., object], t1: float) -> None:
    """t1 <= t0 is rejected."""
    with pytest.raises(ValueError, match="end time"):
        kind(0.1).integrate(CosScalar(), np.array([1.0]), 1.0, t1)  # type: ignore[attr-defined]


# --------------------------------------------------------------------------------------------------
# Progress
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("kind", ALL_KINDS)
def test_progress_increasing_and_ends_at_t1(kind: Callable[..., object]) -> None:
    """progress(t) is called once per step with increasing times t_1 ... t1."""
    seen: list[float] = []
    sol: Solution = kind(0.1).integrate(CosScalar(), np.array([1.0]), 0.0, 1.0,  # type: ignore
                                        progress=seen.append)
    assert len(seen) == len(sol.t) - 1
    assert np.all(np.diff(seen) > 0)
    assert seen[0] > 0.0
    assert_allclose(seen, sol.t[1:], rtol=0, atol=1e-12)
    assert_allclose(seen[-1], 1.0, rtol=0, atol=1e-12)


# --------------------------------------------------------------------------------------------------
# Stiff systems: the implicit methods of AdaptiveRK
# --------------------------------------------------------------------------------------------------


class StiffLinear(_Unfused):
    """x' = A x with eigenvalues -1 and -1e5 (no input): stiff, with a known solution."""

    n_x, n_u = 2, 1
    A = np.array([[-1.0, 0.0], [1e5 - 1.0, -1e5]])

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """No input (a zero of size 1)."""
        return np.zeros(1)

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """x' = A x."""
        return self.A @ x

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None


@pytest.mark.parametrize("hold", [False, True])
@pytest.mark.parametrize("method", ["LSODA", "Radau", "BDF"])
def test_implicit_methods_solve_a_stiff_linear_system(method: str, hold: bool) -> None:
    """x1 = x2 = e^-t from x0 = [1, 1] (the fast mode is not excited); an explicit pair would need ~1e5
    steps, the implicit methods a few hundred evaluations."""
    sol = AdaptiveRK(dt=0.1, method=method, rtol=1e-8, atol=1e-11, hold=hold).integrate(
        StiffLinear(), np.array([1.0, 1.0]), 0.0, 2.0)
    assert sol.status == "ok"
    assert_allclose(sol.x[:, 0], np.exp(-sol.t), rtol=1e-6)
    assert_allclose(sol.x[:, 1], np.exp(-sol.t), rtol=1e-5)
    assert sol.n_evaluations < 5000


class StiffSampled:
    """x' = -a x + u with u = -g x(t_k) held over each sample: exactly
    x_{k+1} = (e^{-a dt} - g (1 - e^{-a dt}) / a) x_k."""

    n_x, n_u = 1, 1
    a, g = 1e4, 2e3

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """The sampled feedback."""
        return -self.g * x

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """x' = -a x + u."""
        return -self.a * x + u

    def stiff_jacobian(self) -> None:
        """No analytic stiff part: scipy differentiates."""
        return None

    def loop_jacobian(self) -> None:
        """None either: scipy differentiates."""
        return None


def test_radau_with_hold_matches_the_exact_sampled_solution() -> None:
    dt = 0.01
    sol = AdaptiveRK(dt=dt, method="Radau", rtol=1e-9, atol=1e-12, hold=True).integrate(
        StiffSampled(), np.array([1.0]), 0.0, 0.1)
    s = StiffSampled()
    r = np.exp(-s.a * dt) - s.g * (1.0 - np.exp(-s.a * dt)) / s.a
    assert_allclose(sol.x[:, 0], r ** np.arange(len(sol.t)), rtol=1e-6, atol=1e-12)


class SpringMass:
    """M q'' + C_s q' + K_s q = u with constant M: a linear model exposing ``spring_matrices``."""

    n, m = 2, 1
    M = np.array([[2.0, 0.3], [0.3, 1.0]])
    K_s = np.array([[1e6, -1e6], [-1e6, 1e6]])
    C_s = np.array([[10.0, -10.0], [-10.0, 10.0]])

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        return self.M

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        return np.linalg.solve(self.M, np.array([u[0], 0.0]) - self.K_s @ q - self.C_s @ qd)

    def spring_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        return self.K_s, self.C_s


class NoInput(ContinuousLaw):
    """A law with no state that applies no input."""

    n_z = 0

    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        return np.zeros(0)

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        return ControlOutput(np.zeros(1), np.zeros(0))


def test_spring_jacobian_is_exact_for_a_linear_spring_mass() -> None:
    """For a linear plant the spring part is the whole Jacobian: ClosedLoop.stiff_jacobian equals
    central differences of its dynamics; a loop without spring matrices has none."""
    loop = ClosedLoop(SpringMass(), NoInput())
    jac = loop.stiff_jacobian()
    assert jac is not None and StiffLinear().stiff_jacobian() is None
    x = np.array([0.1, -0.2, 0.3, 0.4])
    h = 1e-6
    fd = np.column_stack([(loop.dynamics(0.0, x + h * e, np.zeros(1)) - loop.dynamics(0.0, x - h * e, np.zeros(1)))
                          / (2 * h) for e in np.eye(4)])
    assert_allclose(jac(0.0, x), fd, rtol=1e-6, atol=1e-3)


def test_adaptive_method_names_are_checked() -> None:
    with pytest.raises(ValueError, match="integrator.method"):
        AdaptiveRK(method="Euler")
