"""penafernandez_dcsv's stiff integrator setting (radau_hold), Polya experiment and fig. 6 metric."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.linalg import expm

from repro.models.ur5_flexible import UR5Flexible
from repro.integrators import AdaptiveRK
from repro.papers.penafernandez_dcsv.kinds import polya_example

RADAU_HOLD = {"method": "Radau", "hold": True}  # as conf/integrator/radau_hold.yaml


class _StiffHeld:
    """x' = A x + B u with u = -x[0] sampled and held; a mode at -1e6."""

    n_x, n_u = 2, 1
    A = np.array([[-1.0, 1.0], [0.0, -1.0e6]])
    B = np.array([[0.0], [1.0e6]])

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        return np.array([-x[0]])

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        return self.A @ x + self.B @ u

    def stiff_jacobian(self) -> None:
        return None


def test_radau_hold_matches_the_exact_sampled_solution() -> None:
    sys_, dt = _StiffHeld(), 0.01
    sol = AdaptiveRK(dt=dt, rtol=1e-8, atol=1e-10, **RADAU_HOLD).integrate(sys_, np.array([1.0, 0.0]), 0.0, 0.2)
    assert sol.status == "ok"
    big = np.zeros((3, 3))
    big[:2, :2], big[:2, 2] = sys_.A, sys_.B[:, 0]
    F = expm(big * dt)
    x = np.array([1.0, 0.0])
    for k in range(len(sol.t)):
        assert_allclose(sol.x[k], x, rtol=1e-5, atol=1e-8)
        x = F[:2, :2] @ x + F[:2, 2] * (-x[0])


def test_radau_hold_bad_input() -> None:
    with pytest.raises(ValueError, match="integrator.dt"):
        AdaptiveRK(dt=0.0, **RADAU_HOLD)


def test_polya_example_known_answers() -> None:
    res = polya_example(None, "polya")
    assert res.scalars["polya_degree_a"] == 3
    assert res.scalars["reznick_bound_a"] >= res.scalars["polya_degree_a"]
    assert res.scalars["certificate_b"] == 0
    assert res.data["min_coefficient_a"].iloc[3] > 0 >= res.data["min_coefficient_a"].iloc[2]


def test_constraint_violation_is_zero_for_rigid_motion() -> None:
    model = UR5Flexible()
    rng = np.random.default_rng(0)
    q = rng.normal(size=7)
    S = np.vstack([np.eye(6), np.eye(6)[:1]])
    A = model.constraint_matrix(q)
    assert_allclose(A.T @ S, 0.0, atol=1e-15)
    assert_allclose(A.T @ A, [[1.0]], rtol=1e-15)
    qd_rigid = S @ rng.normal(size=6)
    assert model.constraint_violation(q, qd_rigid) == 0.0
    qd = qd_rigid.copy()
    qd[6] += 0.3
    assert_allclose(model.constraint_violation(q, qd), 0.3 / np.sqrt(2.0), rtol=1e-14)
