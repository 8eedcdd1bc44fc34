"""The output-redefinition laws of raouf2013 (26)-(27), (35)-(36): exact linearisation checks."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.controllers.output_redefinition import OutputRedefinition
from repro.models.two_flexible_link import TwoFlexibleLink
from repro.simulation import ClosedLoop
from repro.trajectories.triangle import Triangle


@pytest.fixture(scope="module")
def controller() -> OutputRedefinition:
    return OutputRedefinition(TwoFlexibleLink(), Triangle(), dt_reference=0.05)


def random_state(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    q = np.concatenate([rng.uniform(-0.5, 0.0, 1), rng.uniform(1.9, 2.4, 1), rng.uniform(-0.02, 0.02, 2)])
    qd = rng.uniform(-1.0, 1.0, 4)
    return q, qd


def test_exact_coupling_gives_y_ddot_equal_u(controller: OutputRedefinition) -> None:
    """With the exact MIMO law the model's own forward dynamics give y'' = u (exact linearisation)."""
    ctrl = dataclasses.replace(controller, coupling="exact")
    model, a = ctrl.model, ctrl.weights
    rng = np.random.default_rng(3)
    for _ in range(10):
        q, qd = random_state(rng)
        u = rng.uniform(-5.0, 5.0, 2)
        tau = ctrl.linearising_torque(q, qd, u, np.zeros(2))
        qdd = model.accelerations(q, qd, tau)
        assert_allclose(qdd[:2] + a * qdd[2:], u, rtol=1e-9, atol=1e-9)


def test_hierarchical_torque_is_eqs_26_35_on_numpy_scalars_to_the_bit(controller: OutputRedefinition) -> None:
    """The law on Python floats gives the floats of (26), (35) written on the entries of numpy's arrays
    (the former route: a simulation's Result does not change)."""
    model = controller.model
    a = controller.weights
    Kf, Df = np.diag(model.stiffness_matrix())[2:], np.diag(model.damping_matrix())[2:]
    rng = np.random.default_rng(5)
    for _ in range(50):
        q, qd = random_state(rng)
        u, other = rng.uniform(-5.0, 5.0, 2), rng.uniform(-3.0, 3.0, 2)
        M = model.mass_matrix(q)
        c = model.coriolis_matrix(q, qd) @ qd
        elastic = Kf * q[2:] + Df * qd[2:]
        g1 = (M[0, 2] - a[0] * M[0, 0]) / (M[2, 2] - a[0] * M[2, 0])
        g2 = (M[1, 3] - a[1] * M[1, 1]) / (M[3, 3] - a[1] * M[3, 1])
        tau1 = ((M[0, 0] - g1 * M[2, 0]) * u[0] + (M[0, 1] - g1 * M[2, 1]) * other[1] + c[0]
                - g1 * c[2] - g1 * elastic[0])
        tau2 = ((M[1, 0] - g2 * M[3, 0]) * other[0] + (M[1, 1] - g2 * M[3, 1]) * u[1] + c[1]
                - g2 * c[3] - g2 * elastic[1])
        np.testing.assert_array_equal(controller.linearising_torque(q, qd, u, other), [tau1, tau2])


@pytest.mark.parametrize("link", [1, 2])
def test_hierarchical_law_linearises_its_link_when_the_other_is_on_its_desired_motion(
        controller: OutputRedefinition, link: int) -> None:
    """(26) in rows (13), (15) with q_r1'' = q_rd1'', q_f1'' = 0 gives y_2'' = u_2; (35) in (12), (14) with
    q_r2'' = q_rd2'', q_f2'' = 0 gives y_1'' = u_1."""
    model, a = controller.model, controller.weights
    rng = np.random.default_rng(10 + link)
    i, o = link - 1, 2 - link  # this link, the other link (0-based rigid indices)
    for _ in range(10):
        q, qd = random_state(rng)
        u, other = rng.uniform(-5.0, 5.0, 2), rng.uniform(-3.0, 3.0, 2)
        tau = controller.linearising_torque(q, qd, u, other)
        M = model.mass_matrix(q)
        c = model.coriolis_matrix(q, qd) @ qd
        elastic = model.stiffness_matrix() @ q + model.damping_matrix() @ qd
        rows, cols = [i, 2 + i], [i, 2 + i]
        rhs = np.array([tau[i], 0.0]) - M[np.ix_(rows, [o])].ravel() * other[o] - c[rows] - elastic[rows]
        x_r, x_f = np.linalg.solve(M[np.ix_(rows, cols)], rhs)
        assert_allclose(x_r + a[i] * x_f, u[i], rtol=1e-9, atol=1e-9)


def test_internal_dynamics_of_link_2_is_eq_25(controller: OutputRedefinition) -> None:
    """With y_2'' = u_2 held, q_f2'' = -(M41 q_rd1'' + M42 u_2 + C4 + K q_f2 + D q_f2') / (M44 - a2 M42)."""
    model, a = controller.model, controller.weights
    rng = np.random.default_rng(7)
    q, qd = random_state(rng)
    u, other = np.array([0.3, -1.2]), np.array([0.8, 0.0])
    tau = controller.linearising_torque(q, qd, u, other)
    M = model.mass_matrix(q)
    c = model.coriolis_matrix(q, qd) @ qd
    k, d = model.stiffness_matrix()[3, 3], model.damping_matrix()[3, 3]
    rows = [1, 3]
    rhs = np.array([tau[1], 0.0]) - M[rows, 0] * other[0] - c[rows] - np.array([0.0, k * q[3] + d * qd[3]])
    _, x_f = np.linalg.solve(M[np.ix_(rows, rows)], rhs)
    expected = -(M[3, 0] * other[0] + M[3, 1] * u[1] + c[3] + k * q[3] + d * qd[3]) / (M[3, 3] - a[1] * M[3, 1])
    assert_allclose(x_f, expected, rtol=1e-10)


def test_on_the_desired_motion_the_new_inputs_are_the_feedforward(controller: OutputRedefinition) -> None:
    for t in (0.0, 0.9, 2.5):
        q, qd = controller.desired_state(t)
        d = controller.desired(t)
        y, yd = controller.outputs(q, qd)
        assert_allclose(y, d.y, atol=1e-14)
        assert_allclose(yd, d.yd, atol=1e-14)
        sig = controller.signals(t, q, qd, np.zeros(0))
        assert_allclose([sig["v1"], sig["v2"]], d.ydd, atol=1e-12)
        assert_allclose([sig["e_r1"], sig["e_r2"], sig["e_f1"], sig["e_f2"]], 0.0, atol=1e-14)


def test_consistent_rates_differentiate_the_reference(controller: OutputRedefinition) -> None:
    ctrl = dataclasses.replace(controller, rates="consistent")
    h = 1e-5
    for t in (0.7, 2.2):
        d = ctrl.desired(t)
        assert_allclose((ctrl.desired(t + h).q - ctrl.desired(t - h).q) / (2 * h), d.qd, rtol=1e-4, atol=1e-7)


@pytest.mark.parametrize("kwargs, key", [({"alpha1": -0.1}, "controller.alpha1"), ({"K_p": [1.0, 0.0]}, "controller.K_p"),
                                         ({"K_d": "x"}, "controller.K_d"), ({"coupling": "both"}, "controller.coupling"),
                                         ({"rates": "fast"}, "controller.rates"), ({"elbow": 0}, "controller.elbow")])
def test_bad_parameters_name_the_key(kwargs: dict, key: str) -> None:
    with pytest.raises(ValueError, match=key):
        OutputRedefinition(TwoFlexibleLink(), Triangle(), dt_reference=0.05, **kwargs)


@pytest.mark.parametrize("coupling", ["hierarchical", "exact"])
def test_batched_torques_equal_the_single_state_law(controller: OutputRedefinition, coupling: str) -> None:
    """batched_torques on a stack of states is evaluate() at each state (rounding of the stacked terms)."""
    law = dataclasses.replace(controller, coupling=coupling)
    rng = np.random.default_rng(8)
    t = 1.3
    q0, qd0 = law.desired_state(t)
    q = q0 + rng.normal(scale=[0.05, 0.05, 1e-3, 1e-3], size=(6, 4))
    qd = qd0 + rng.normal(scale=[0.2, 0.2, 1e-2, 1e-2], size=(6, 4))
    tau = law.batched_torques(t, q, qd)
    for k in range(6):
        assert_allclose(tau[k], law.evaluate(t, q[k], qd[k], np.zeros(0)).u, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("EI", [10.0, 1.0e4])
def test_loop_jacobian_is_the_derivative_of_the_closed_loop(controller: OutputRedefinition, EI: float) -> None:
    """ClosedLoop.loop_jacobian (forward differences on the stacked loop) against central differences of
    the single-state closed loop x' = f(t, x, control(t, x)); EI = 1e4 is the rigid_arm control's arm."""
    model = TwoFlexibleLink(EI=EI)
    law = dataclasses.replace(controller, model=model)
    loop = ClosedLoop(model, law)
    t = 0.7
    q0, qd0 = law.desired_state(t)
    x = np.concatenate([q0, qd0]) + np.random.default_rng(9).normal(scale=1e-4, size=8)
    J = loop.loop_jacobian()(t, x)

    def f(xx: np.ndarray) -> np.ndarray:
        return loop.dynamics(t, xx, loop.control(t, xx))

    h = 1e-6 * np.maximum(np.abs(x), 1.0)
    fd = np.stack([(f(x + hk * e) - f(x - hk * e)) / (2 * hk) for hk, e in zip(h, np.eye(8))], axis=1)
    assert_allclose(J, fd, rtol=1e-5, atol=1e-6 * np.max(np.abs(fd)))


@pytest.mark.parametrize("coupling", ["hierarchical", "exact"])
@pytest.mark.parametrize("EI", [10.0, 1.0e4])
def test_float_law_equals_the_array_law_to_rounding(controller: OutputRedefinition, coupling: str,
                                                    EI: float) -> None:
    """evaluate (``evaluate_floats``: M, C q' of ``inertia_floats``, Cramer's rule for the exact law) is
    ``_law``'s torque (``linearising_torque`` on the array terms, numpy's solve) at random states."""
    model = TwoFlexibleLink(EI=EI)
    law = dataclasses.replace(controller, model=model, coupling=coupling)
    rng = np.random.default_rng(31)
    for k in range(40):
        t = 0.05 * k
        q0, qd0 = law.desired_state(t)
        q = q0 + rng.normal(scale=[0.05, 0.05, 1e-3, 1e-3])
        qd = qd0 + rng.normal(scale=[0.2, 0.2, 1e-2, 1e-2])
        tau_ref, _, _ = law._law(t, q, qd)
        tau = law.evaluate(t, q, qd, np.zeros(0)).u
        assert_allclose(tau, tau_ref, rtol=1e-12, atol=1e-13 * np.abs(tau_ref).max())
        assert tau.tolist() == law.evaluate_floats(t, q.tolist(), qd.tolist(), [])[0]


@pytest.mark.parametrize("rates", ["paper", "consistent"])
def test_desired_floats_are_the_desired_outputs_floats(controller: OutputRedefinition, rates: str) -> None:
    """The float route's (y_d'', y_d', y_d, q_rd'') are ``desired(t)``'s entries to the bit (with the paper's
    rates computed from the reference point without ``DesiredOutputs``)."""
    law = dataclasses.replace(controller, rates=rates)
    fresh = dataclasses.replace(controller, rates=rates)
    for t in np.linspace(0.0, 9.0, 61):
        ydd, yd, y, other = law._desired_floats(float(t))
        d = fresh.desired(float(t))
        assert (ydd, yd, y, other) == (d.ydd.tolist(), d.yd.tolist(), d.y.tolist(), d.qdd[:2].tolist())
