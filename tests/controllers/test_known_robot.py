"""Known-robot controller of fat2010 sec. 2.A (eqs. 6-13)."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from repro.controllers.known_robot import KnownRobot, joint_reference, matching_matrices
from repro.models.planar2_flexible_joint import Planar2FlexibleJoint
from repro.simulation import ClosedLoop
from repro.trajectories.circle import Circle

MODEL = Planar2FlexibleJoint()
CIRCLE = Circle(radius=0.2, omega=2 * np.pi / 10, center=(0.8, 1.0))


def test_joint_reference_matches_end_point():
    for t in (0.0, 1.3, 7.1):
        q, qd, qdd = joint_reference(MODEL, CIRCLE, t)
        pos, vel, acc = CIRCLE(t)
        np.testing.assert_allclose(MODEL.output(q), pos, atol=1e-12)
        np.testing.assert_allclose(MODEL.jacobian(q) @ qd, vel, atol=1e-12)
        h = 1e-5
        qdp = joint_reference(MODEL, CIRCLE, t + h)[1]
        qdm = joint_reference(MODEL, CIRCLE, t - h)[1]
        np.testing.assert_allclose(qdd, (qdp - qdm) / (2 * h), atol=1e-6)


def test_scalar_joint_reference_equals_the_model_route():
    """The scalar q_d, q_d', q_d'' equal the route through model.inverse_kinematics, model.jacobian and
    np.linalg.solve (J q_d' = x_d', J q_d'' = x_d'' - J' q_d') to rounding, on both elbow branches."""
    rng = np.random.default_rng(5)
    circle = Circle(radius=0.3, omega=1.7, center=(0.4, 0.7), phase=0.3)
    for t in rng.uniform(-5.0, 20.0, 100):
        for elbow in (1, -1):
            q, qd, qdd = joint_reference(MODEL, circle, t, elbow)
            pos, vel, acc = circle(t)
            q_ref = MODEL.inverse_kinematics(pos[0], pos[1], elbow=elbow)
            Jac = MODEL.jacobian(q_ref)
            qd_ref = np.linalg.solve(Jac, vel)
            a, b = q_ref[0], q_ref[0] + q_ref[1]
            wa, wb = qd_ref[0], qd_ref[0] + qd_ref[1]
            jdot_qd = np.array([-MODEL.l1 * np.cos(a) * wa**2 - MODEL.l2 * np.cos(b) * wb**2,
                                -MODEL.l1 * np.sin(a) * wa**2 - MODEL.l2 * np.sin(b) * wb**2])
            qdd_ref = np.linalg.solve(Jac, acc - jdot_qd)
            np.testing.assert_allclose(q, q_ref, rtol=1e-13, atol=1e-13)
            np.testing.assert_allclose(qd, qd_ref, rtol=1e-11, atol=1e-12)
            np.testing.assert_allclose(qdd, qdd_ref, rtol=1e-11, atol=1e-12)


def test_joint_reference_out_of_reach_and_bad_elbow():
    far = Circle(radius=0.1, omega=1.0, center=(3.0, 0.0))
    with pytest.raises(ValueError, match="out of reach"):
        joint_reference(MODEL, far, 0.0)
    with pytest.raises(ValueError, match="elbow"):
        joint_reference(MODEL, CIRCLE, 0.0, elbow=0)


def test_scalar_evaluate_equals_the_general_route():
    """evaluate (scalars, the simulation's call) gives _solve's u (10) and z' (9) to rounding."""
    rng = np.random.default_rng(8)
    for ctrl in (KnownRobot(MODEL, CIRCLE), KnownRobot(MODEL, CIRCLE, Lambda=(5.0, 2.0), K_d=(0.1, 3.0), omega_r=90.0)):
        for _ in range(100):
            t = rng.uniform(0.0, 10.0)
            links = np.array([0.3, 1.2]) + 0.3 * rng.standard_normal(2)
            q = np.concatenate([links, links + 0.05 * rng.standard_normal(2)])
            qd, z = rng.standard_normal(4), rng.standard_normal(4)
            out, general = ctrl.evaluate(t, q, qd, z), ctrl._solve(t, q, qd, z)
            for got, want in ((out.u, general["u"]), (out.z_dot, general["z_dot"])):
                np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-12 * np.max(np.abs(want)))


def test_model_matching():
    mm = matching_matrices(np.diag([0.02, 0.01]), np.diag([5.0, 4.0]), np.diag([100.0, 100.0]),
                           np.eye(2), 3.0 * np.eye(2), 4.0 * np.eye(2))
    np.testing.assert_allclose(mm["A_p"] + mm["B_p"] @ mm["Theta"], mm["A_m"], atol=1e-9)
    np.testing.assert_allclose(mm["B_p"] @ mm["Psi"], mm["B_m"], atol=1e-9)


def test_tracking_error_goes_to_zero():
    ctrl = KnownRobot(MODEL, CIRCLE, K_d=(5.0, 5.0), omega_r=150.0)
    loop = ClosedLoop(MODEL, ctrl)
    q0 = np.array([0.2, 1.0, 0.2, 1.0])
    x0 = loop.initial_state(0.0, q0, np.zeros(4))
    sol = solve_ivp(lambda t, x: loop.dynamics(t, x, loop.control(t, x)), (0.0, 6.0), x0,
                    rtol=1e-6, atol=1e-9, t_eval=[0.0, 6.0])
    err = [np.linalg.norm(MODEL.output(x[:2]) - CIRCLE(t)[0]) for t, x in zip(sol.t, sol.y.T)]
    assert err[0] > 0.05
    assert err[-1] < 2e-3


@pytest.mark.parametrize("key,value", [("Lambda", [5.0, -1.0]), ("K_d", [0.0, 0.1]), ("omega_r", -3.0),
                                       ("zeta_r", 0.0), ("K_d", [1.0, 2.0, 3.0])])
def test_bad_gains_name_the_key(key, value):
    with pytest.raises(ValueError, match=f"controller.{key}"):
        KnownRobot(MODEL, CIRCLE, **{key: value})


def test_signals_log_the_model_terms_it_uses_and_h_is_exact():
    """The known robot uses the true D, C, g and h (q'' from the measured tau, no acceleration sensor):
    the logged h it uses equals J q'' + B q' of the plant under its own input."""
    ctrl = KnownRobot(MODEL, CIRCLE)
    rng = np.random.default_rng(3)
    q = np.array([0.3, 1.2, 0.35, 1.1]) + 0.1 * rng.standard_normal(4)
    qd = rng.standard_normal(4)
    sig = ctrl.signals(1.0, q, qd, np.zeros(4))
    np.testing.assert_allclose([sig["h1_hat"], sig["h2_hat"]], [sig["h1"], sig["h2"]], rtol=1e-10, atol=1e-10)
    D = MODEL.link_mass_matrix(q[1])
    np.testing.assert_allclose([[sig["D11_hat"], sig["D12_hat"]], [sig["D21_hat"], sig["D22_hat"]]], D)
    np.testing.assert_allclose([sig["g1_hat"], sig["g2_hat"]], MODEL.gravity(q[:2]))


def test_joint_reference_rates_integrate_to_the_acceleration():
    """q_d''' and q_d'''' (central differences) integrate (Simpson, 0.1 s) to the change of q_d'' and q_d'''."""
    from repro.controllers.known_robot import joint_reference, joint_reference_rates
    from repro.models.planar2_flexible_joint import Planar2FlexibleJoint
    from repro.trajectories.circle import Circle

    model = Planar2FlexibleJoint()
    circle = Circle(radius=0.2, omega=2 * np.pi / 10, center=(0.8, 1.0))
    t, H = 3.0, 0.05
    r = [joint_reference_rates(model, circle, t + k * H) for k in (-1, 0, 1)]
    acc = [joint_reference(model, circle, t + k * H)[2] for k in (-1, 1)]
    np.testing.assert_allclose(acc[1] - acc[0], H / 3 * (r[0][0] + 4 * r[1][0] + r[2][0]), rtol=1e-5, atol=1e-8)
    np.testing.assert_allclose(r[2][0] - r[0][0], H / 3 * (r[0][1] + 4 * r[1][1] + r[2][1]), rtol=1e-4, atol=1e-7)
