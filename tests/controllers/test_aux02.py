"""Law (2) on SE(3) and the inner loop (1): exponential/log, adjoint identities, the error dynamics."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.linalg import expm

from repro.controllers.aux02 import (Aux02, ad, adjoint, auxiliary_law, body_jacobian, hat, inner_loop, log_se3,
                                     task_state)
from repro.models.ur5_flexible import UR5Flexible
from repro.trajectories.line_se3 import LineSE3


def _twist_matrix(V: np.ndarray) -> np.ndarray:
    T = np.zeros((4, 4))
    T[:3, :3], T[:3, 3] = hat(V[3:]), V[:3]
    return T


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_log_inverts_exp(seed: int) -> None:
    V = np.random.default_rng(seed).normal(size=6)
    V[3:] *= 2.5 / max(1.0, np.linalg.norm(V[3:]))  # rotation angle below pi
    X = expm(_twist_matrix(V))
    assert_allclose(log_se3(X[:3, :3], X[:3, 3]), V, rtol=1e-9, atol=1e-12)
    assert_allclose(log_se3(np.eye(3), np.array([0.1, 0.2, 0.3])), [0.1, 0.2, 0.3, 0, 0, 0], atol=1e-15)


def test_adjoint_and_ad() -> None:
    rng = np.random.default_rng(5)
    X = expm(_twist_matrix(rng.normal(size=6)))
    V, W = rng.normal(size=6), rng.normal(size=6)
    R, p = X[:3, :3], X[:3, 3]
    # Ad(X) V is X [V] X^-1
    assert_allclose(_twist_matrix(adjoint(R, p) @ V), X @ _twist_matrix(V) @ np.linalg.inv(X), atol=1e-12)
    # ad(V) W is the Lie bracket [V][W] - [W][V]
    bracket = _twist_matrix(V) @ _twist_matrix(W) - _twist_matrix(W) @ _twist_matrix(V)
    assert_allclose(_twist_matrix(ad(V) @ W), bracket, atol=1e-12)


def _body_jacobian_rate_fd(model: UR5Flexible, q: np.ndarray, qd: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """J_b' q' by a central difference of body_jacobian along q' (the route the inner loop used before)."""
    return (body_jacobian(model, q + h * qd) - body_jacobian(model, q - h * qd)) / (2 * h) @ qd[:6]


def test_body_jacobian_rate_matches_finite_differences() -> None:
    """The model's J_b' q' (forward Newton-Euler recursion) equals a central difference of aux02's J_b."""
    model = UR5Flexible()
    rng = np.random.default_rng(11)
    for _ in range(10):
        q, qd = rng.uniform(-np.pi, np.pi, 7), rng.uniform(-2.0, 2.0, 7)
        assert_allclose(model.body_jacobian_rate(q, qd), _body_jacobian_rate_fd(model, q, qd), rtol=1e-6,
                        atol=1e-8)


def test_inner_loop_gives_the_commanded_body_acceleration_on_the_rigid_arm() -> None:
    """Away from singularities and without damping, the rigid arm under (1) has V_b' = eta; the arm's
    response is computed by a second route (complex-step Coriolis matrix, J_b' by finite differences)."""
    model = UR5Flexible()
    q = np.array([0.2, -0.4, -1.0, 0.5, 0.7, 0.1, 0.2])
    qd = np.array([0.3, -0.2, 0.5, 0.1, -0.4, 0.2, 0.3])
    eta = np.array([0.5, -0.3, 0.2, 0.1, 0.4, -0.2])
    J_b = body_jacobian(model, q)
    tau, M_r, _, _ = inner_loop(model, q, qd, J_b, eta, 0.0)
    rigid_qd = np.concatenate([qd[:6], [qd[0]]])
    h = model.coriolis_matrix(q, rigid_qd)[:6, :6] @ qd[:6] + model.gravity(q)
    qdd = np.linalg.solve(M_r, tau - h)
    assert_allclose(J_b @ qdd + _body_jacobian_rate_fd(model, q, qd), eta, rtol=1e-7, atol=1e-8)


def test_law_vanishes_on_the_target_at_rest() -> None:
    model, tr = UR5Flexible(), LineSE3()
    ctrl = Aux02(model, tr)
    q0, qd0 = ctrl.desired_state(0.0)
    s = task_state(model, tr, ctrl._R_d, 0.0, q0, qd0)
    assert_allclose(s.xi, 0.0, atol=1e-9)
    assert_allclose(auxiliary_law(s, 10.0, 18.0), 0.0, atol=1e-8)
    out = ctrl.evaluate(0.0, q0, qd0, np.zeros(0))
    assert_allclose(out.u[1:], model.gravity(q0)[1:], rtol=1e-9, atol=1e-9)  # only gravity is held


def test_bad_gains_name_the_key() -> None:
    with pytest.raises(ValueError, match="controller.K_p"):
        Aux02(UR5Flexible(), LineSE3(), K_p=-1.0)
    with pytest.raises(ValueError, match="controller.q_start"):
        Aux02(UR5Flexible(), LineSE3(), q_start=(0.0, 0.0))
