"""FAT adaptive controller of fat2010 sec. 2.B: the Lyapunov step of the update law, errors."""

import numpy as np
import pytest

from repro.controllers.fat import FATAdaptive
from repro.models.planar2_flexible_joint import Planar2FlexibleJoint
from repro.trajectories.circle import Circle

MODEL = Planar2FlexibleJoint()
CIRCLE = Circle(radius=0.2, omega=2 * np.pi / 10, center=(0.8, 1.0))


def _true_weights(ctrl, t, q, qd, u, W_hat, rng):
    """True weights with eps = 0 at time t: random, then corrected along z(t) so w^T z = true value."""
    zz = ctrl.basis(t)
    true = ctrl.true_values(q, qd, u)
    W = {}
    for nm in ("D", "C", "g", "h"):
        w = W_hat[nm] + 0.1 * rng.standard_normal(W_hat[nm].shape)
        resid = true[nm] - w @ zz
        W[nm] = w + resid[..., None] * zz / (zz @ zz)
    return W


def _vdot(ctrl, t, q, qd, z, W_true):
    """dV/dt along the closed loop (central difference of V along the exact state derivative)."""
    out = ctrl.evaluate(t, q, qd, z)
    qdd = MODEL.accelerations(q, qd, out.u)
    h = 1e-7

    def V(sgn):
        return ctrl.lyapunov(t + sgn * h, q + sgn * h * qd, qd + sgn * h * qdd, z + sgn * h * out.z_dot,
                             W_true)
    return (V(1) - V(-1)) / (2 * h)


@pytest.mark.parametrize("sigma", [0.0, 0.3])
def test_lyapunov_rate_matches_eq26(sigma):
    rng = np.random.default_rng(1)
    ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=7, sigma=sigma, gamma_h=1e-2)
    for _ in range(5):
        t = rng.uniform(0, 10)
        q = np.concatenate([[0.3, 1.2] + 0.3 * rng.standard_normal(2), [0.3, 1.2] + 0.3 * rng.standard_normal(2)])
        qd = rng.standard_normal(4)
        z = 0.3 * rng.standard_normal(ctrl.n_z)
        W_hat = ctrl.unpack(z)
        # the true weights must not move with t in the difference: take them at t (eps = 0 only at t)
        W_true = _true_weights(ctrl, t, q, qd, ctrl.evaluate(t, q, qd, z).u, W_hat, rng)
        lhs = _vdot(ctrl, t, q, qd, z, W_true)
        rhs = ctrl.lyapunov_rate_terms(t, q, qd, z, W_true)
        assert lhs == pytest.approx(rhs, rel=1e-4, abs=1e-6)


def test_lyapunov_rate_negative_without_torque_error():
    """With sigma = 0, eps = 0 and tau = tau_d the rate is -s^T K_d s - 1/2 e_m^T Q_m e_m <= 0."""
    rng = np.random.default_rng(2)
    ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=5, sigma=0.0)
    for _ in range(20):
        t = rng.uniform(0, 10)
        q = np.concatenate([[0.3, 1.2] + 0.3 * rng.standard_normal(2), [0.0, 0.0]])
        qd = np.concatenate([rng.standard_normal(2), [0.0, 0.0]])
        z = 0.3 * rng.standard_normal(ctrl.n_z)
        tau_d = ctrl._solve(t, q, qd, z)["tau_d"]
        q[2:] = q[:2] + tau_d / np.asarray(MODEL.K)  # tau = tau_d
        qd[2:] = qd[:2] + rng.standard_normal(2)
        W_true = _true_weights(ctrl, t, q, qd, ctrl.evaluate(t, q, qd, z).u, ctrl.unpack(z), rng)
        assert ctrl.lyapunov_rate_terms(t, q, qd, z, W_true) <= 0.0
        assert _vdot(ctrl, t, q, qd, z, W_true) <= 1e-6


def test_state_layout_and_initial_state():
    ctrl = FATAdaptive(MODEL, CIRCLE, n_terms=41, D0=(0.5, 0.1))
    assert ctrl.n_z == 4 + 12 * 41
    q0 = np.array([-0.184, 1.94, -0.184, 1.94])
    z0 = ctrl.initial_state(0.0, q0, np.zeros(4))
    est = ctrl.estimates(3.0, z0)
    np.testing.assert_allclose(est["D"], np.diag([0.5, 0.1]), atol=1e-12)
    np.testing.assert_allclose(z0[:2], ctrl._solve(0.0, q0, np.zeros(4), z0)["tau_d"])


@pytest.mark.parametrize("key,value", [("n_terms", 40), ("period", 0.0), ("gamma_g", 0.0), ("sigma", -1.0),
                                       ("K_d", [0.1]), ("Lambda", [5.0, 0.0]), ("q_m", -1.0),
                                       ("D0", [1.0])])
def test_bad_gains_name_the_key(key, value):
    with pytest.raises(ValueError, match=f"controller.{key}"):
        FATAdaptive(MODEL, CIRCLE, **{key: value})


@pytest.mark.parametrize("n_terms", [11, 41])
def test_update_law_acts_as_a_gain_of_gamma_over_two_within_one_period(n_terms):
    """With s constant and sigma = 0, g^(t) = -gamma s z(t)^T int_0^t z = -gamma s / 2 inside (0, T)
    (the partial sums of the sawtooth series): within its first period FAT is a proportional action,
    not an integrator (papers/fat2010/NOTES.md sec. 5)."""
    from scipy.integrate import cumulative_trapezoid

    from repro.analysis.fourier import fourier_basis_matrix
    T, gamma, s = 10.0, 3.0, 0.7
    t = np.linspace(0.0, T, 20001)
    Z = fourier_basis_matrix(t, n_terms, T)
    W = -gamma * s * cumulative_trapezoid(Z, t, axis=0, initial=0.0)
    g_hat = np.sum(W * Z, axis=1)
    inside = (t > 0.2 * T) & (t < 0.8 * T)
    np.testing.assert_allclose(g_hat[inside], -gamma * s / 2, atol=0.05 * gamma * s)
    early = t < 0.5 * T / n_terms  # before the kernel's main lobe has passed: an integrator, slope gamma n/T
    np.testing.assert_allclose(g_hat[early][-1], -gamma * s * n_terms / T * t[early][-1], rtol=0.3)


def _end_point_errors(ctrl, t_end):
    from scipy.integrate import solve_ivp

    from repro.simulation import ClosedLoop
    loop = ClosedLoop(MODEL, ctrl)
    x0 = loop.initial_state(0.0, np.array([-0.184, 1.94, -0.184, 1.94]), np.zeros(4))
    sol = solve_ivp(lambda t, x: loop.dynamics(t, x, loop.control(t, x)), (0.0, t_end), x0, rtol=1e-6,
                    atol=1e-9, t_eval=np.linspace(0.0, t_end, 21))
    assert sol.success
    return np.array([np.linalg.norm(MODEL.output(x[:2]) - CIRCLE(t)[0]) for t, x in zip(sol.t, sol.y.T)])


def test_delivered_gains_track_from_the_far_start_of_sec3():
    """Sec. 3 start (end point at (0.6, 0.6) m, 0.57 m off the circle): the delivered gains (K_d = 5,
    T = 100 s, gamma_g = 500, D^(0) = diag(0.5, 0.1)) bring the end point within 3 cm in 2 s."""
    err = _end_point_errors(FATAdaptive(MODEL, CIRCLE, n_terms=11), 2.0)
    assert err[0] > 0.5
    assert np.max(err[-5:]) < 0.03


def test_printed_kd_does_not_track_with_the_reduced_reference_model():
    """K_d = diag(0.1, 0.1) as printed with the reduced reference model (a lag in the torque loop) leaves
    the s loop without damping (NOTES.md sec. 5): the same start and FAT gains stay tens of centimetres off."""
    err = _end_point_errors(FATAdaptive(MODEL, CIRCLE, n_terms=11, K_d=(0.1, 0.1), reference_model="reduced"),
                            2.0)
    assert np.max(err[-5:]) > 0.1


@pytest.mark.parametrize("overrides", [
    {"K_d": (0.1, 0.1), "gamma_g": 2000.0, "derivative_source": "differentiator"},  # the run of record
    {"reference_model": "reduced", "gamma_g": 500.0},
    {"derivative_source": "estimated", "gamma_g": 500.0},
    {"derivative_source": "estimated", "K_d": (0.1, 0.3), "Lambda": (5.0, 2.0), "sigma": 0.3, "gamma_D": 2.0,
     "gamma_h": 0.3, "n_terms": 7, "period": 10.0},
    {"derivative_source": "differentiator", "omega_r": 300.0, "zeta_r": 0.7, "q_m": 6.0, "sigma": 0.0},
])
def test_scalar_route_equals_the_general_route(overrides):
    """evaluate's scalar route (the simulation's call) gives _solve's u and z' (the general route of
    (14), (16), (25), (7)) to rounding on random states, weights and times."""
    ctrl = FATAdaptive(MODEL, CIRCLE, **overrides)
    rng = np.random.default_rng(7)
    for _ in range(100):
        t = rng.uniform(0.0, 10.0)
        links = np.array([0.3, 1.2]) + 0.3 * rng.standard_normal(2)
        q = np.concatenate([links, links + 0.05 * rng.standard_normal(2)])
        qd = rng.standard_normal(4)
        z = 0.3 * rng.standard_normal(ctrl.n_z)
        W = ctrl.unpack(z)  # views: D^ away from singular (the estimated rates invert it)
        c = 1.0 / ctrl.basis(t)[0]
        W["D"][0, 0, 0] += c * 0.5
        W["D"][1, 1, 0] += c * 0.2
        fast = ctrl._evaluate_scalar(t, q, qd, z)
        general = ctrl._solve(t, q, qd, z)
        for got, want in ((fast.u, general["u"]), (fast.z_dot, general["z_dot"])):
            np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-12 * np.max(np.abs(want)))


def test_plant_source_evaluates_by_the_general_route():
    """The oracle derivative source keeps _solve (the model's true D, C, g and their rates)."""
    ctrl = FATAdaptive(MODEL, CIRCLE, derivative_source="plant")
    t, q, qd = 1.1, np.array([0.3, 1.2, 0.31, 1.19]), np.array([0.1, -0.2, 0.3, 0.0])
    z = ctrl.initial_state(t, q, qd)
    out, general = ctrl.evaluate(t, q, qd, z), ctrl._solve(t, q, qd, z)
    np.testing.assert_array_equal(out.u, general["u"])
    np.testing.assert_array_equal(out.z_dot, general["z_dot"])
