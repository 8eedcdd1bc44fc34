"""FAT controller of fat2010 with the full reference model (7):
tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d'')."""

import numpy as np
import pytest

from repro.controllers.fat import FATAdaptive
from repro.models.planar2_flexible_joint import Planar2FlexibleJoint
from repro.trajectories.circle import Circle

MODEL = Planar2FlexibleJoint()
CIRCLE = Circle(radius=0.2, omega=2 * np.pi / 10, center=(0.8, 1.0))


def _state(rng, ctrl):
    t = rng.uniform(0, 10)
    q = np.concatenate([[0.3, 1.2] + 0.3 * rng.standard_normal(2), [0.3, 1.2] + 0.3 * rng.standard_normal(2)])
    qd = rng.standard_normal(4)
    z = 0.3 * rng.standard_normal(ctrl.n_z)
    W = ctrl.unpack(z)  # views: keep D^ well away from singular
    c = 1.0 / ctrl.basis(t)[0]
    W["D"][0, 0, 0] += c * 0.5
    W["D"][1, 1, 0] += c * 0.2
    return t, q, qd, z


def _flow(ctrl, t, q, qd, z, h):
    """(t, q, q', z) moved by h along the exact closed-loop state derivative."""
    out = ctrl.evaluate(t, q, qd, z)
    qdd = MODEL.accelerations(q, qd, out.u)
    return t + h, q + h * qd, qd + h * qdd, z + h * out.z_dot


def _true_weights(ctrl, t, q, qd, u, W_hat, rng):
    """True weights with eps = 0 at time t (as tests/controllers/test_fat.py)."""
    zz = ctrl.basis(t)
    true = ctrl.true_values(q, qd, u)
    W = {}
    for nm in ("D", "C", "g", "h"):
        w = W_hat[nm] + 0.1 * rng.standard_normal(W_hat[nm].shape)
        W[nm] = w + (true[nm] - w @ zz)[..., None] * zz / (zz @ zz)
    return W


def _vdot(ctrl, t, q, qd, z, W_true):
    """dV/dt along the closed loop: central difference of V (23) along the exact state derivative."""
    h = 1e-7
    return (ctrl.lyapunov(*_flow(ctrl, t, q, qd, z, h), W_true)
            - ctrl.lyapunov(*_flow(ctrl, t, q, qd, z, -h), W_true)) / (2 * h)


def _rates(ctrl, t, q, qd, z):
    out = ctrl._solve(t, q, qd, z)
    return ctrl._tau_d_rates(t, q, qd, ctrl.unpack(z), ctrl.basis(t), out["er"], out["tau"],
                             MODEL.transmission_torque(qd))


def test_plant_derivatives_are_the_rates_of_tau_d_along_the_closed_loop():
    """derivative_source = plant: tau_d' and tau_d'' equal central differences of tau_d (and of tau_d')
    along the exact flow of plant + controller (the weights move by the update law)."""
    rng = np.random.default_rng(3)
    ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=7, K_d=(0.1, 0.1), reference_model="full",
                       derivative_source="plant")
    for _ in range(3):
        t, q, qd, z = _state(rng, ctrl)
        td1, td2 = _rates(ctrl, t, q, qd, z)
        h = 1e-6
        fd1 = (ctrl._solve(*_flow(ctrl, t, q, qd, z, h))["tau_d"]
               - ctrl._solve(*_flow(ctrl, t, q, qd, z, -h))["tau_d"]) / (2 * h)
        np.testing.assert_allclose(td1, fd1, rtol=1e-5, atol=1e-5)
        h = 1e-5
        fd2 = (_rates(ctrl, *_flow(ctrl, t, q, qd, z, h))[0]
               - _rates(ctrl, *_flow(ctrl, t, q, qd, z, -h))[0]) / (2 * h)
        np.testing.assert_allclose(td2, fd2, rtol=1e-4, atol=1e-3 * np.max(np.abs(td2)))


def test_estimated_acceleration_is_exact_when_the_estimates_are():
    """derivative_source = estimated: q'' = D^-1 (tau - C^ q' - g^) is the plant's q'' when D^, C^, g^
    equal D, C, g at that instant (eps = 0), so tau_d' is then the oracle's up to the weights' rates."""
    rng = np.random.default_rng(4)
    est_ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=5, reference_model="full")
    t, q, qd, z = _state(rng, est_ctrl)
    zz = est_ctrl.basis(t)
    W = est_ctrl.unpack(z)
    true = est_ctrl.true_values(q, qd, np.zeros(2))
    for nm in ("D", "C", "g"):
        W[nm] += (true[nm] - W[nm] @ zz)[..., None] * zz / (zz @ zz)
    tau, taud = MODEL.transmission_torque(q), MODEL.transmission_torque(qd)
    est = est_ctrl.estimates(t, z)
    qdd, _ = est_ctrl._link_accel_jerk(t, q, qd, tau, taud, est, est)
    np.testing.assert_allclose(qdd, MODEL.accelerations(q, qd, np.zeros(2))[:2], rtol=1e-10, atol=1e-10)


def test_reference_tracks_tau_d_by_the_homogeneous_model():
    """With tau_dd, (7) holds for tau_r - tau_d without input: (tau_r - tau_d)'' + B_r (tau_r - tau_d)'
    + K_r (tau_r - tau_d) = 0 along the closed loop (the lag of the reduced model is gone)."""
    rng = np.random.default_rng(5)
    ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=7, K_d=(0.1, 0.1), reference_model="full",
                       derivative_source="plant")
    w = ctrl.omega_r
    for _ in range(3):
        t, q, qd, z = _state(rng, ctrl)
        out = ctrl._solve(t, q, qd, z)
        td1, td2 = _rates(ctrl, t, q, qd, z)
        delta, ddelta, dddelta = z[:2] - out["tau_d"], z[2:4] - td1, out["z_dot"][2:4] - td2
        resid = dddelta + 2.0 * ctrl.zeta_r * w * ddelta + w * w * delta
        np.testing.assert_allclose(resid, 0.0, atol=1e-8 * w * w * np.max(np.abs(delta)))


@pytest.mark.parametrize("source", ["plant", "estimated"])
def test_lyapunov_rate_negative_with_the_printed_kd(source):
    """sigma = 0, eps = 0, tau_r = tau_d and tau_r' = tau_d' (the full model's reference on tau_d):
    tau - tau_d = [I 0] e_m, so dV/dt = -s^T K_d s - 1/2 q_m |e_m|^2 + s^T [I 0] e_m <= 0 for the printed
    K_d = 0.1 once q_m > 1/(2 K_d) = 5; dV/dt from V along the flow equals (26)."""
    rng = np.random.default_rng(6)
    ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=5, sigma=0.0, K_d=(0.1, 0.1), q_m=6.0, reference_model="full",
                       derivative_source=source)
    for _ in range(8):
        t, q, qd, z = _state(rng, ctrl)
        out = ctrl._solve(t, q, qd, z)
        z[:2], z[2:4] = out["tau_d"], _rates(ctrl, t, q, qd, z)[0]
        W_true = _true_weights(ctrl, t, q, qd, ctrl.evaluate(t, q, qd, z).u, ctrl.unpack(z), rng)
        rhs = ctrl.lyapunov_rate_terms(t, q, qd, z, W_true)
        assert rhs <= 0.0
        assert _vdot(ctrl, t, q, qd, z, W_true) == pytest.approx(rhs, rel=1e-4, abs=1e-6)


@pytest.mark.parametrize("key,value", [("reference_model", "exact"), ("derivative_source", "true")])
def test_bad_options_name_the_key(key, value):
    with pytest.raises(ValueError, match=f"controller.{key}"):
        FATAdaptive(MODEL, CIRCLE, **{key: value})


def test_estimated_derivatives_need_an_invertible_initial_D():
    with pytest.raises(ValueError, match="controller.D0"):
        FATAdaptive(MODEL, CIRCLE, D0=(0.0, 0.0), reference_model="full")


def _max_error(ctrl, t_end, t_from):
    from scipy.integrate import solve_ivp

    from repro.simulation import ClosedLoop
    loop = ClosedLoop(MODEL, ctrl)
    x0 = loop.initial_state(0.0, np.array([-0.184, 1.94, -0.184, 1.94]), np.zeros(4))
    sol = solve_ivp(lambda t, x: loop.dynamics(t, x, loop.control(t, x)), (0.0, t_end), x0, rtol=1e-6,
                    atol=1e-9, t_eval=np.linspace(t_from, t_end, 41))
    assert sol.success
    return max(np.linalg.norm(MODEL.output(x[:2]) - CIRCLE(t)[0]) for t, x in zip(sol.t, sol.y.T))


def test_printed_kd_runs_with_the_full_model_and_not_with_the_reduced_one():
    """Sec. 3 start and gains, printed K_d = 0.1, 41 terms, 1-2 s: the full reference model (tau_d',
    tau_d'' from the estimated dynamics) stays near 0.1 m, the reduced one swings to about 0.36 m
    (papers/fat2010/NOTES.md sec. 6)."""
    full = _max_error(FATAdaptive(MODEL, CIRCLE, K_d=(0.1, 0.1), reference_model="full"), 2.0, 1.0)
    reduced = _max_error(FATAdaptive(MODEL, CIRCLE, K_d=(0.1, 0.1), reference_model="reduced"), 2.0, 1.0)
    assert full < 0.15
    assert reduced > 0.25


def _differentiate(ctrl, f, t_end):
    """Integrate the differentiator's own equations on a given signal f(t); returns y = [y_0, y_1, y_2]
    = [eta_0, w_f eta_1, w_f^2 eta_2] at t_end."""
    from scipy.integrate import solve_ivp
    sol = solve_ivp(lambda t, y: ctrl._differentiator_rate(y.reshape(3, 2), f(t)[0]).ravel(), (0.0, t_end),
                    np.zeros(6), method="LSODA", rtol=1e-10, atol=1e-12)
    assert sol.success
    w = ctrl.differentiator_bandwidth
    return sol.y[:, -1].reshape(3, 2) * np.array([[1.0], [w], [w * w]])


def test_differentiator_is_exact_on_a_quadratic_in_steady_state():
    """A third-order differentiator reproduces [f, f', f''] of a polynomial of degree 2 once its error
    (p + w_f)^3 has decayed (NOTES.md sec. 2b)."""
    ctrl = FATAdaptive(MODEL, CIRCLE, derivative_source="differentiator", differentiator_bandwidth=200.0)
    c = np.array([[0.3, -1.0], [2.0, 0.5], [-1.5, 4.0]])  # f = c0 + c1 t + c2 t^2, per link

    def f(t):
        return (c[0] + c[1] * t + c[2] * t * t, c[1] + 2 * c[2] * t, 2 * c[2])
    y = _differentiate(ctrl, f, 0.5)
    np.testing.assert_allclose(y, np.stack(f(0.5)), rtol=1e-7, atol=1e-7)


def test_differentiator_on_a_sinusoid_has_the_stated_transfer_functions():
    """Second route: y_1/f = p w^2 (3p + w)/(p + w)^3 and y_2/f = p^2 w^3/(p + w)^3 at p = j omega,
    against a simulation of the state equations on sin(omega t)."""
    w_f, om = 100.0, 30.0
    ctrl = FATAdaptive(MODEL, CIRCLE, derivative_source="differentiator", differentiator_bandwidth=w_f)
    t_end = 1.0

    def f(t):
        return (np.array([np.sin(om * t), 0.0]),)
    y = _differentiate(ctrl, f, t_end)
    p = 1j * om
    for row, H in ((1, p * w_f**2 * (3 * p + w_f) / (p + w_f) ** 3), (2, p * p * w_f**3 / (p + w_f) ** 3)):
        expected = np.imag(H * np.exp(1j * om * t_end))  # steady response to Im(exp(j om t))
        np.testing.assert_allclose(y[row, 0], expected, rtol=1e-5, atol=1e-8)
        np.testing.assert_allclose(y[row, 1], 0.0, atol=1e-12)


def test_differentiator_state_is_appended_and_starts_at_tau_d():
    ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=5, K_d=(0.1, 0.1), D0=(0.0, 0.0), derivative_source="differentiator")
    assert ctrl.n_z == 10 + 12 * 5
    z = ctrl.initial_state(0.0, np.array([-0.184, 1.94, -0.184, 1.94]), np.zeros(4))
    y = ctrl.unpack(z)["eta"]
    np.testing.assert_allclose(y[0], z[:2], rtol=0, atol=0)  # y_0(0) = tau_d(0) = tau_r(0)
    np.testing.assert_allclose(y[1:], 0.0, atol=0)
    out = ctrl.evaluate(0.0, np.array([-0.184, 1.94, -0.184, 1.94]), np.zeros(4), z)
    assert out.z_dot.shape == (ctrl.n_z,)
    np.testing.assert_allclose(out.z_dot[-6:-4], 0.0, atol=1e-12)  # y_0' = y_1 + 3 w r = 0 at the start


def test_differentiator_bandwidth_must_be_positive():
    with pytest.raises(ValueError, match="differentiator_bandwidth"):
        FATAdaptive(MODEL, CIRCLE, derivative_source="differentiator", differentiator_bandwidth=0.0)
