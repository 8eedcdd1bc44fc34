"""Adaptive CTCRC of the flexible RT-robot (Tenbult 1993): the law, its derivatives, its Lyapunov function."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from repro.controllers.ctcrc import AdaptiveCTCRC, Jet
from repro.models.rt_robot import RTRobot
from repro.simulation import ClosedLoop
from repro.trajectories.sinusoid import Sinusoid as _Sinusoid


def Sinusoid():
    """A gentle desired motion keeps the tests fast."""
    return _Sinusoid(w_s=1.0, w_e=0.5)


def _run(ctrl, t1=2.0, x0=None, n=201):
    loop = ClosedLoop(ctrl.model, ctrl)
    if x0 is None:
        q0, qd0 = ctrl.desired_state(0.0)
        x0 = loop.initial_state(0.0, q0, qd0)
    sol = solve_ivp(lambda t, x: loop.dynamics(t, x, loop.control(t, x)), (0.0, t1), x0,
                    rtol=1e-8, atol=1e-10, dense_output=True)
    ts = np.linspace(0.0, t1, n)
    X = sol.sol(ts)
    return ts, X, [ctrl.signals(t, X[:3, i], X[3:6, i], X[6:, i]) for i, t in enumerate(ts)]


def test_jet_arithmetic_is_exact_for_polynomials():
    a = Jet.from_derivatives([1.0, 2.0, 0.0])  # 1 + 2t
    b = Jet.from_derivatives([3.0, 1.0])  # 3 + t
    assert np.allclose((a * b).derivatives()[:3], [3.0, 7.0, 4.0])
    assert np.allclose(((a * b) / b).c, a.c)
    assert np.allclose(a.d().c[:2], [2.0, 0.0])


def test_w_based_control_equals_model_based_computed_torque():
    """With p^ = p the law through W equals M q_r'' + C q_r' + B q' + K q_ref + K_r e_r of the model."""
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(), adaptation="none", p0=tuple(m.parameters))
    rng = np.random.default_rng(1)
    for _ in range(3):
        q, qd, t = rng.normal(size=3), rng.normal(size=3), float(rng.uniform(0, 5))
        z = np.concatenate([[rng.normal()], m.parameters])
        out = c._solve(t, q, qd, z)
        j = c.trajectory.joint(t, 2)
        lam = np.array(c.Lambda)
        vr = np.array([*(j[1] + lam * (j[0] - q[:2])), out["q_ur_dot"]])
        ar = np.array([*(j[2] + lam * (j[1] - qd[:2])), out["q_ur_ddot"]])
        q_ref = np.array([0.0, out["q_er"], out["q_ur"]])
        tau = (m.mass_matrix(q) @ ar + m.coriolis_matrix(q, qd) @ vr + m.damping_matrix() @ qd
               + m.stiffness_matrix() @ q_ref + np.array(c.K_r) * (vr - qd))
        assert abs(tau[1]) < 1e-9  # the unactuated row defines q_ur
        assert np.allclose(out["u"], [tau[0], tau[2]], rtol=1e-10, atol=1e-9)


def test_analytical_derivatives_of_the_motor_reference():
    """q_ur', q_ur'' from the jets agree with finite differences along a closed-loop run (before t_max:
    Lambda(t) of (3.5) is only C^2 at t_max, so q_ur'' jumps there)."""
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(), lambda_schedule="time_varying", t_max=3.0, adaptation="composite",
                      Gamma=(1.0, 1.0, 1.0, 1.0))
    ts, _, sig = _run(c, t1=1.0, n=1001)
    qur = np.array([s["q_ur"] for s in sig])
    qurd = np.array([s["q_ur_dot"] for s in sig])
    qurdd = np.array([s["q_ur_ddot"] for s in sig])
    inner = slice(5, -5)
    assert np.max(np.abs(np.gradient(qur, ts) - qurd)[inner]) < 1e-4 * (1 + np.max(np.abs(qurd)))
    assert np.max(np.abs(np.gradient(qurd, ts) - qurdd)[inner]) < 1e-3 * (1 + np.max(np.abs(qurdd)))


def test_exact_parameters_no_initial_error_tracks_exactly():
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(), p0=tuple(m.parameters))  # direct adaptation on, p~ = 0
    _, X, sig = _run(c, t1=2.0)
    assert max(abs(s["e_s"]) for s in sig) < 1e-7
    assert max(abs(s["e_e"]) for s in sig) < 1e-7
    assert np.allclose(X[7:, -1], m.parameters, atol=1e-6)  # nothing to adapt


@pytest.mark.parametrize("adaptation", ["none", "direct"])
def test_lyapunov_function_does_not_increase(adaptation):
    """V (2.12) with exact parameters (no adaptation error at t = 0), started off the trajectory."""
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(), p0=tuple(m.parameters), adaptation=adaptation,
                      Gamma=(1.0, 1.0, 1.0, 1.0))
    q0, qd0 = c.desired_state(0.0)
    q0[:2] += [0.02, -0.02]  # link errors; the motor starts on its reference q_ur, q_ur'
    z0 = c.initial_state(0.0, q0, qd0)
    s0 = c.signals(0.0, q0, qd0, z0)
    q0[2], qd0[2] = s0["q_ur"], s0["q_ur_dot"]
    x0 = np.concatenate([q0, qd0, z0])
    _, _, sig = _run(c, t1=0.4, x0=x0, n=81)
    V = np.array([s["V"] for s in sig])
    assert V[0] > 1e-3
    assert np.all(np.diff(V) <= 1e-7 * V[0])
    assert V[-1] < 0.9 * V[0]


def test_bad_gains_name_the_key():
    m, tr = RTRobot(), Sinusoid()
    for key, value in [("Lambda", (-1.0, 1.0)), ("K_r", (1.0, 0.0, 1.0)), ("Gamma", (1.0, 1.0)),
                       ("Lambda_max", (float("nan"), 1.0)), ("t_max", 0.0), ("p0", (1.0,)),
                       ("adaptation", "fast"), ("derivatives", "magic"), ("lambda_schedule", "x"),
                       ("numerical_method", "spline"), ("a_weak", 0.0), ("a_filter", float("inf")),
                       ("passes", 2)]:
        with pytest.raises(ValueError, match=f"controller.{key}"):
            AdaptiveCTCRC(m, tr, **{key: value})


def test_time_varying_lambda_schedule():
    c = AdaptiveCTCRC(RTRobot(), Sinusoid(), lambda_schedule="time_varying", t_max=10.0,
                      Lambda_max=(20.0, 20.0))
    assert c.lambda_jets(0.0)[0].c[0] == 0.0
    assert np.isclose(c.lambda_jets(5.0)[0].c[0], 10.0)
    assert c.lambda_jets(12.0)[1].c[0] == 20.0
    h = 1e-6
    d = (c.lambda_jets(3.0 + h)[0].c[0] - c.lambda_jets(3.0 - h)[0].c[0]) / (2 * h)
    assert np.isclose(c.lambda_jets(3.0)[0].derivatives()[1], d)
    assert dataclasses.replace(c, lambda_schedule="constant").lambda_jets(1.0)[0].c[0] == 40.0


def test_time_varying_lambda_is_c1_at_t_max():
    """Lambda(t) of (3.5) and its derivative are continuous at t_max (value Lambda_max, slope 0)."""
    c = AdaptiveCTCRC(RTRobot(), Sinusoid(), lambda_schedule="time_varying", t_max=10.0,
                      Lambda_max=(20.0, 20.0))
    h = 1e-7
    before, after = c.lambda_jets(10.0 - h)[0].derivatives(), c.lambda_jets(10.0 + h)[0].derivatives()
    np.testing.assert_allclose(before[:2], after[:2], atol=1e-5)
    np.testing.assert_allclose(after[:2], [20.0, 0.0], atol=1e-12)
    assert abs(before[2]) < 1e-4  # Lambda'' -> 0 as well (C^2); Lambda''' jumps (2 pi)^2 Lmax / t_max^3
    assert abs(before[3] - (2 * np.pi) ** 2 * 20.0 / 1000.0) < 1e-6


@pytest.mark.parametrize("more", [4, 6])
def test_three_passes_give_the_exact_jets(more: int):
    """passes = 3 (written out on floats) and the general jet route with more fixed-point passes give
    the same derivatives to rounding: the three passes are exact already."""
    m = RTRobot()
    rng = np.random.default_rng(4)
    for adaptation in ("direct", "composite"):
        c3 = AdaptiveCTCRC(m, Sinusoid(), adaptation=adaptation, passes=3)
        c6 = dataclasses.replace(c3, passes=more)
        q, qd = rng.normal(size=3), rng.normal(size=3)
        z = np.concatenate([[0.1], rng.uniform(1.0, 5.0, size=4)])
        a, b = c3._solve(0.4, q, qd, z), c6._solve(0.4, q, qd, z)
        np.testing.assert_allclose([a["q_ur_dot"], a["q_ur_ddot"]], [b["q_ur_dot"], b["q_ur_ddot"]],
                                   rtol=1e-12, atol=1e-12)


def test_weak_differentiation_state_and_output():
    """Weak differentiation adds two filter states that start at rest for the initial q_ur; their
    outputs follow the analytical q_ur' (the filter of (3.7)-(3.9) with a = 100) along a run."""
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(), derivatives="weak", a_weak=100.0, p0=tuple(m.parameters),
                      adaptation="none")
    assert c.n_z == 7
    q0, qd0 = c.desired_state(0.0)
    z0 = c.initial_state(0.0, q0, qd0)
    s0 = c.signals(0.0, q0, qd0, z0)
    assert s0["q_ur_dot"] == pytest.approx(0.0, abs=1e-12)
    _, X, sig = _run(c, t1=1.0, n=101, x0=np.concatenate([q0, qd0, z0]))
    exact = AdaptiveCTCRC(m, Sinusoid(), p0=tuple(m.parameters), adaptation="none")
    late = [(s["q_ur_dot"], exact.signals(0.01 * i, X[:3, i], X[3:6, i], X[6:11, i])["q_ur_dot"])
            for i, s in enumerate(sig) if i >= 50]
    weak, true = np.array(late).T
    assert np.max(np.abs(weak - true)) < 0.05 * (1.0 + np.max(np.abs(true)))


def _reference_product(a, b):
    """Truncated product of Taylor coefficient vectors (numpy's polynomial product)."""
    return np.convolve(a, b)[: a.size]


def _reference_quotient(a, b):
    """Truncated series quotient a / b: solve b * h = a order by order with numpy's polynomial product."""
    h = np.zeros_like(a)
    for n in range(a.size):
        h[n] = (a[n] - _reference_product(h, b)[n]) / b[0]
    return h


def test_fast_jet_equals_numpy_polynomial_arithmetic():
    """The unrolled Jet (orders 0..3, plain floats) against numpy's polynomial product, a series quotient
    checked by multiplying back, the derivative and the integrals, at random coefficients."""
    rng = np.random.default_rng(11)
    for _ in range(20):
        a, b = rng.normal(size=4), rng.normal(size=4)
        b[0] = 1.0 + abs(b[0])
        A, B = Jet(*a), Jet(*b)
        s = float(rng.normal())
        np.testing.assert_allclose((A * B).c, _reference_product(a, b), rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose((A / B).c, _reference_quotient(a, b), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(_reference_product((A / B).c, b), a, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose((A + B).c, a + b, rtol=0, atol=1e-15)
        np.testing.assert_allclose((s - A).c, np.r_[s - a[0], -a[1:]], rtol=0, atol=1e-15)
        np.testing.assert_allclose((A * s / 2.0).c, a * s / 2.0, rtol=1e-15, atol=1e-15)
        np.testing.assert_allclose(A.d().c, [a[1], 2 * a[2], 3 * a[3], 0.0], rtol=1e-15)
        np.testing.assert_allclose(A.integral(s).c, [s, a[0], a[1] / 2, a[2] / 3], rtol=1e-15)
        np.testing.assert_allclose(A.integral2(s, 2.0).c, [s, 2.0, a[0] / 2, a[1] / 6], rtol=1e-15)
        np.testing.assert_allclose(Jet.from_derivatives(A.derivatives()).c, a, rtol=1e-15)


# (k, controller options, t, q, q', z, [u, z', q_ur, q_ur', q_ur'', V]) computed by the previous
# implementation (numpy jets of orders 0..4, three full passes) before the controller was rewritten for
# speed: the fast path must reproduce it at random (far from the trajectory) states.
_PREVIOUS_IMPLEMENTATION = [
    (10.0, {'adaptation': 'direct'}, 5.340915670591759,
     [0.0012301533574825742, 0.2987455375084699, -0.2741378553622176], [-0.8905918387572742, -0.45467078517172255, -0.9916465549964624],
     [0.060143602597438485, 4.284913673531065, 4.188277715008185, 2.871739811374883, 2.212129707277254],
     [633.4531423046283, 159089103.28596398, -50.61446689025898, 5388.123937575269, 22854.69171568398, 1353.3665937988442, -56255909060423.06, -116.01122424610692, -77469.64702651922, 72617639.72086777, 15003567678.063976]),
    (10000.0, {'adaptation': 'composite', 'Gamma': (1.0, 1.0, 1.0, 1.0)}, 11.006013278314228,
     [-0.02925182246327349, 0.6953031944582878, -1.344214547285082], [-0.45761576104021817, -1.901222739800844, -1.289537739784976],
     [-1.8417350377917323, 1.6408481354313782, 3.450158417092123, 1.1757680318455335, 1.1427211150943846],
     [972.0585536566832, 1262800629.993128, -30.646750495333613, 160534.2425435993, 1490956.8071744416, 24896955.58794007, 2.4605026661095e+17, -1.8784144614326432, -411.5213771995593, 1105089584.8803737, 449582.4061600133]),
    (10.0, {'adaptation': 'none', 'p0': (3.0, 3.0, 15.0, 5.0)}, 6.117489718421078,
     [-0.048500945401071985, 0.11330898600330756, -1.5301357655053935], [-0.47775327603393064, -0.9785190780566395, -0.8088372394255993],
     [1.0608986233860787, 2.478145242408827, 1.0149369682083038, 4.320190919206983, 1.6178443242457594],
     [896.7383544334757, -40629.26292839828, -15.655531275941641, 0.0, 0.0, 0.0, 0.0, 26.16416726729843, 813.9302369671448, -35339.78356563082, 1666761.6144687745]),
    (10000.0, {'adaptation': 'direct', 'lambda_schedule': 'time_varying', 't_max': 10.0, 'Lambda_max': (20.0, 20.0)}, 9.796057245828909,
     [-1.2250558264176934, 0.0761402303770081, 1.3588234217415376], [-1.5471446781284823, 0.8593826880215982, 0.11935402569658124],
     [-0.6414703941072214, 2.4450562360566304, 3.3927362688288523, 1.2370065693820145, 2.550527204442915],
     [1251.7720826156162, -943535.6459503816, 13.473510533882065, 29480.608030631236, 6155.419037920425, 1209.2454443240754, 230567471.7232036, -0.6187127729073258, -62.27416917377019, -369537.5095041501, 24116.002374420765]),
    (10.0, {'adaptation': 'direct', 'derivatives': 'weak'}, 8.061181951335419,
     [-0.06651732014941557, 0.6672475608343279, 1.438522591656152], [-0.6756622510056528, 0.20313861038960904, -0.46330757653841514],
     [0.12726841122583082, 2.76125386875275, 1.9582558473180933, 2.6099931924159265, 1.3868163757269825, 1.145222007454132, -1.323527792484255],
     [643.0196608882652, -1911917.077692377, -44.62627282366954, -1964.2552569791849, 18225.546189704404, 35748.58836159151, 144985260554.6574, 1204120.7579589467, 120412208.14867392, -120.4235280159692, -12041.207579589467, -1204122.0814867392, 362539668.8709374]),
    (10000.0, {'adaptation': 'direct', 'elastic_reference': 'desired'}, 10.60868273035764,
     [0.6469034225734218, -1.9924197841744944, -0.46316986495236695], [-0.09728692567008902, 1.2570149772868198, 0.6894039005707556],
     [-0.32721342022219785, 3.278876591437109, 1.5818398150437076, 1.7698539798733295, 4.711622738978098],
     [391.91966311851763, 13322210.016876858, 0.0, -63007.12965415434, 161195.80138203342, -115771.90735583879, 94904005578.20413, 0.898114982649796, 3374.7238096374426, 2812775.276293532, 28538420.382068872]),]


@pytest.mark.parametrize("case", _PREVIOUS_IMPLEMENTATION)
def test_fast_law_equals_the_previous_implementation(case):
    k, options, t, q, qd, z, expected = case
    c = AdaptiveCTCRC(RTRobot(k=k), _Sinusoid(), **options)
    out = c._solve(t, np.array(q), np.array(qd), np.array(z), lyapunov=True)
    actual = np.concatenate([out["u"], out["z_dot"], [out["q_ur"], out["q_ur_dot"], out["q_ur_ddot"],
                                                       out["V"]]])
    np.testing.assert_allclose(actual, expected, rtol=1e-11, atol=1e-12)


@pytest.mark.parametrize("options", [{}, {"adaptation": "composite"}, {"adaptation": "none"},
                                     {"derivatives": "weak"}, {"lambda_schedule": "time_varying"}])
def test_signals_are_the_solved_quantities_to_the_bit(options):
    """``signals`` (``_law`` on the floats of the arrays, the estimates read from z) logs exactly the
    floats of ``_solve(..., lyapunov=True)``, V included, at random states; V equals the matrix form."""
    c = AdaptiveCTCRC(RTRobot(), Sinusoid(), **options)
    rng = np.random.default_rng(3)
    q0, qd0 = c.desired_state(0.2)
    z0 = c.initial_state(0.2, q0, qd0)
    for k in range(20):
        t = 0.2 + 0.37 * k
        q, qd = q0 + 0.1 * rng.standard_normal(3), qd0 + 0.1 * rng.standard_normal(3)
        z = z0 + 0.5 * rng.standard_normal(z0.size)
        sig, out = c.signals(t, q, qd, z), c._solve(t, q, qd, z, lyapunov=True)
        for key in ("e_s", "e_e", "ed_s", "ed_e", "e_rs", "e_re", "e_ru", "q_ur", "q_ur_dot", "q_ur_ddot",
                    "q_er", "V", "lambda_s"):
            assert sig[key] == float(out[key]) and type(sig[key]) is float, key
        ph = out["p_hat"]
        assert [sig[f"p{i + 1}_hat"] for i in range(4)] == [float(v) for v in ph]
        assert sig["p34_hat"] == float(ph[2] + ph[3])
        # V (2.12) by a second route, the matrices of the model (the law writes the quadratic forms
        # out, with M and K in closed form, so the sums differ at rounding)
        e_r = np.array([out["e_rs"], out["e_re"], out["e_ru"]])
        eps = np.array([0.0, out["q_er"] - q[1], out["q_ur"] - q[2]])
        V = 0.5 * e_r @ c.model.mass_matrix(q) @ e_r + 0.5 * eps @ c.model.stiffness_matrix() @ eps
        if c.adaptation != "none":
            V += 0.5 * float(np.sum((ph - c.model.parameters) ** 2 / np.asarray(c.Gamma, float)))
        np.testing.assert_allclose(sig["V"], V, rtol=1e-14, atol=0)


@pytest.mark.parametrize("adaptation", ["direct", "composite"])
def test_lyapunov_equality_with_a_parameter_error(adaptation):
    """V(t) - V(0) = -int_0^t (e_r' K_r e_r + [composite] e_p' e_p) dt along a 1.5 s run started with
    p~(0) != 0 and link errors ((2.12) with (2.19) or (2.27)). The dissipation is integrated with the state,
    and the prediction error e_p = Y p~ is formed by a second route: Y = W(q, q', q', q'') from the
    model's regressor with the plant's accelerations for the applied input, not from the controller's
    own estimation-model expressions."""
    m = RTRobot()
    p = m.parameters
    kr = np.array([20.0, 20.0, 20.0])
    c = AdaptiveCTCRC(m, Sinusoid(), p0=(3.6, 2.4, 16.0, 4.0), adaptation=adaptation,
                      Gamma=(1.0, 1.0, 1.0, 1.0), K_r=tuple(kr))
    loop = ClosedLoop(m, c)
    q0, qd0 = c.desired_state(0.0)
    q0[:2] += [0.02, -0.02]
    z0 = c.initial_state(0.0, q0, qd0)
    for _ in range(4):  # the motor on its reference q_ur, q_ur' (q_ur' depends on q_u)
        s0 = c.signals(0.0, q0, qd0, z0)
        q0[2], qd0[2] = s0["q_ur"], s0["q_ur_dot"]

    def rate(t, x):
        q, qd, z = x[:3], x[3:6], x[6:]
        s = c.signals(t, q, qd, z)
        e_r = np.array([s["e_rs"], s["e_re"], s["e_ru"]])
        r = float(e_r @ (kr * e_r))
        if adaptation == "composite":
            qdd = m.accelerations(q, qd, c.evaluate(t, q, qd, z).u)
            e_p = m.regressor(q, qd, qd, qdd) @ (z[1:5] - p)
            r += float(e_p @ e_p)
        return r

    def f(t, y):
        x = y[:-1]
        return np.concatenate([loop.dynamics(t, x, loop.control(t, x)), [rate(t, x)]])

    y0 = np.concatenate([q0, qd0, z0, [0.0]])
    ts = np.linspace(0.0, 1.5, 16)
    method = "LSODA" if adaptation == "composite" else "RK45"  # the composite motor row is stiff (NOTES)
    sol = solve_ivp(f, (0.0, 1.5), y0, t_eval=ts, rtol=1e-8, atol=1e-10, method=method)
    assert sol.success
    V = np.array([c.signals(t, sol.y[:3, i], sol.y[3:6, i], sol.y[6:-1, i])["V"] for i, t in enumerate(ts)])
    dissipated = sol.y[-1]
    p_term = 0.5 * np.sum((np.asarray(c.p0) - p) ** 2)
    assert p_term > 0.5 and p_term > 0.1 * V[0]  # the parameter error is a real part of V(0)
    assert V[0] - V[-1] > 0.1 * V[0]
    if adaptation == "composite":  # the e_p term is a real part of the dissipation
        assert abs(rate(0.0, y0[:-1]) - float(np.array([s0["e_rs"], s0["e_re"], s0["e_ru"]]) @ (
            kr * np.array([s0["e_rs"], s0["e_re"], s0["e_ru"]])))) > 1e-3
    np.testing.assert_allclose(V - V[0], -dissipated, rtol=0, atol=1e-5 * V[0])


@pytest.mark.parametrize("k", [10.0, 1.0e4])
def test_written_out_passes_equal_the_jet_passes(k):
    """The analytical q_ur', q_ur'' of the three passes written out on floats (the route every
    ``passes = 3`` run takes) against the same passes on ``Jet``s (the general route, ``passes > 3``):
    the same floats (rtol 0), at random states far from the trajectory, for every adaptation law,
    Lambda schedule (inside and after t_max) and elastic reference."""
    rng = np.random.default_rng(20)
    m = RTRobot(k=k)
    for adaptation in ("direct", "composite", "none"):
        for schedule in ("constant", "time_varying"):
            for elastic in ("integral", "desired"):
                c = AdaptiveCTCRC(m, Sinusoid(), adaptation=adaptation, lambda_schedule=schedule,
                                  elastic_reference=elastic)
                for t in (float(rng.uniform(0.0, 10.0)), 13.0):
                    q, qd = rng.normal(size=3), rng.normal(size=3)
                    z = np.concatenate([[rng.normal()], rng.uniform(-1.0, 5.0, size=4)])
                    out = c._solve(t, q, qd, z)
                    jd = c.trajectory.joint_rows(t, 4)
                    Ls, Le = c.lambda_coefficients(t)
                    p1, p2, p3 = m.p1, m.p2, m.p3
                    u_s = out["u"][0]
                    mu0 = p1 * q[0] - p2
                    rs0 = (u_s + mu0 * qd[1] ** 2 - m.b_s * qd[0]) / p1
                    re0 = -(2.0 * mu0 * qd[0] * qd[1] + m.b_e * qd[1] + k * (q[1] - q[2])) / (
                        p1 * q[0] ** 2 - 2.0 * p2 * q[0] + p3)
                    r0 = [float(v) for v in rng.normal(size=3)]
                    args = (jd, Ls, Le, tuple(q.tolist()), tuple(qd.tolist()), float(z[0]),
                            z[1:5].tolist(), float(rs0), float(re0), r0)
                    fast = c._motor_reference_derivatives(*args)
                    jets = c._motor_reference_derivatives_jets(*args)
                    np.testing.assert_allclose(fast, jets, rtol=0, atol=0)
                    assert all(np.isfinite(fast))


def test_numerical_samples_kept_in_time_order():
    """The sampled Lagrange differentiation keeps the instants of its samples in a sorted list beside
    them; a repeated instant is ignored and one before the newest is refused (a negative step)."""
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(), derivatives="numerical", adaptation="none", p0=tuple(m.parameters))
    q0, qd0 = c.desired_state(0.0)
    z0 = c.initial_state(0.0, q0, qd0)
    for t in (0.0, 0.01, 0.02, 0.02, 0.03):
        q, qd = c.desired_state(t)
        c.sample(t, q, qd, z0)
    assert c._times == [0.0, 0.01, 0.02, 0.03] == list(c._samples)
    with pytest.raises(ValueError, match="step h"):
        c.sample(0.015, q0, qd0, z0)
    assert c._times == [0.0, 0.01, 0.02, 0.03] == list(c._samples)
    c.initial_state(0.0, q0, qd0)
    assert c._times == [] and not c._samples


@pytest.mark.parametrize("options", [{}, {"adaptation": "composite"}, {"adaptation": "none"},
                                     {"derivatives": "weak"}, {"lambda_schedule": "time_varying"},
                                     {"elastic_reference": "desired"}, {"passes": 4},
                                     {"derivatives": "numerical", "numerical_method": "lagrange"},
                                     {"derivatives": "numerical", "numerical_method": "filtered"}])
def test_batched_signals_are_the_per_sample_signals_to_the_bit(options):
    """``signals_batch`` runs ``_law`` once on arrays of samples: every signal is the float that
    ``signals`` gives sample by sample (the same operations in the same order), at random states over
    times that cross t_max of the time-varying Lambda, with samples held for numerical differentiation."""
    c = AdaptiveCTCRC(RTRobot(), Sinusoid(), **options)
    rng = np.random.default_rng(5)
    q0, qd0 = c.desired_state(0.0)
    z0 = c.initial_state(0.0, q0, qd0)
    t = np.linspace(0.0, 1.5 * c.t_max, 61)
    q = q0 + 0.1 * rng.standard_normal((t.size, 3))
    qd = qd0 + 0.1 * rng.standard_normal((t.size, 3))
    z = z0 + 0.5 * rng.standard_normal((t.size, z0.size))
    if c.derivatives == "numerical":
        for row in zip(t, q, qd, z):
            c.sample(*row)
    batch = c.signals_batch(t, q, qd, z)
    rows = [c.signals(*row) for row in zip(t, q, qd, z)]
    assert list(batch) == list(rows[0])
    for key, column in batch.items():
        assert column.shape == t.shape and column.dtype == np.float64, key
        np.testing.assert_array_equal(column, [r[key] for r in rows], err_msg=key)
    assert np.ptp(batch["lambda_s"]) > 0 or c.lambda_schedule == "constant"
