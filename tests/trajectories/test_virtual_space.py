"""Workspace -> virtual -> joint space of raouf2013 (eqs. 16-20)."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.models.two_flexible_link import TwoFlexibleLink
from repro.trajectories.triangle import Triangle
from repro.trajectories.virtual_space import (QuasiStaticReference, forward_kinematics, inverse_kinematics,
                                              jacobian, jacobian_dot_times, quasi_static_residual,
                                              solve_quasi_static, virtual_motion)

L1 = L2 = 0.5


@pytest.fixture(scope="module")
def model() -> TwoFlexibleLink:
    return TwoFlexibleLink()


@pytest.fixture(scope="module")
def reference(model: TwoFlexibleLink) -> QuasiStaticReference:
    return QuasiStaticReference(model, Triangle(), dt=0.02)


def test_inverse_kinematics_round_trip_and_branch() -> None:
    for p in ([0.3, 0.3], [0.4, 0.3], [0.35, 0.35], [0.6, -0.2]):
        for elbow in (1, -1):
            Q = inverse_kinematics(np.array(p), L1, L2, elbow)
            assert_allclose(forward_kinematics(Q, L1, L2), p, atol=1e-13)
            assert np.sign(Q[1]) == elbow
    with pytest.raises(ValueError, match="out of reach"):
        inverse_kinematics(np.array([1.2, 0.0]), L1, L2)


def test_jacobian_and_accelerations_by_finite_differences() -> None:
    tr, h = Triangle(), 1e-5
    for t in (0.5, 1.9, 3.2):
        Q, Qd, Qdd = virtual_motion(*tr(t), L1, L2)
        Qp, Qm = (virtual_motion(*tr(t + s), L1, L2) for s in (h, -h))
        assert_allclose((Qp[0] - Qm[0]) / (2 * h), Qd, rtol=1e-6, atol=1e-9)
        assert_allclose((Qp[1] - Qm[1]) / (2 * h), Qdd, rtol=1e-5, atol=1e-7)
        J_fd = np.column_stack([(forward_kinematics(Q + h * e, L1, L2) - forward_kinematics(Q - h * e, L1, L2))
                                / (2 * h) for e in np.eye(2)])
        assert_allclose(jacobian(Q, L1, L2), J_fd, atol=1e-9)


def test_quasi_static_solution_makes_19_20_vanish(model: TwoFlexibleLink, reference: QuasiStaticReference) -> None:
    for t in (0.4, 1.0, 2.0, 2.3, 3.4):
        r = reference(t)
        q_f, _ = solve_quasi_static(model, r.Q, r.Qd, r.Qdd)
        assert_allclose(quasi_static_residual(model, r.Q, r.Qd, r.Qdd, q_f), 0.0, atol=1e-12)
        assert np.abs(q_f).max() > 1e-4  # not the trivial solution: the arm is accelerating
        # the interpolated reference agrees with the direct solve between grid points
        assert_allclose(r.q_f, q_f, rtol=1e-3, atol=1e-7)
        assert_allclose(r.q_r, r.Q - model.beta * r.q_f)


def test_grid_points_solve_the_equations_exactly(model: TwoFlexibleLink, reference: QuasiStaticReference) -> None:
    for k in (3, 57, 151):
        t = reference.t_grid[k]
        Q, Qd, Qdd = reference.virtual(t)
        assert_allclose(quasi_static_residual(model, Q, Qd, Qdd, reference.q_f_grid[k]), 0.0, atol=1e-12)


def test_at_rest_the_arm_is_undeformed(model: TwoFlexibleLink, reference: QuasiStaticReference) -> None:
    r = reference(0.0)
    assert_allclose(r.q_f, 0.0, atol=1e-14)
    assert_allclose(r.Qd, 0.0, atol=1e-14)


def test_deflection_scales_with_compliance() -> None:
    """q_fd is an elastic response to inertial loads: ~ 1/EI, and it vanishes in the rigid limit."""
    tr = Triangle()
    soft, stiff = TwoFlexibleLink(EI=10.0), TwoFlexibleLink(EI=1e4)
    Q, Qd, Qdd = virtual_motion(*tr(1.0), L1, L2)
    qs, _ = solve_quasi_static(soft, Q, Qd, Qdd)
    qh, _ = solve_quasi_static(stiff, Q, Qd, Qdd)
    assert_allclose(qh * 1e3, qs, rtol=2e-2)


def test_without_rates_the_same_point_less_the_spline_rates(reference: QuasiStaticReference) -> None:
    """``rates=False`` leaves out q_fd', q_fd'' and changes nothing else, to the bit."""
    for t in np.random.default_rng(3).uniform(0.0, 9.0, 50):
        full, lean = reference(t), reference(t, rates=False)
        assert lean.q_fd is None and lean.q_fdd is None
        for name in ("Q", "Qd", "Qdd", "q_f", "q_r"):
            np.testing.assert_array_equal(getattr(lean, name), getattr(full, name))


def test_needs_a_periodic_trajectory(model: TwoFlexibleLink) -> None:
    class NoPeriod:
        def __call__(self, t: float):  # pragma: no cover - not reached
            raise AssertionError

    with pytest.raises(ValueError, match="period"):
        QuasiStaticReference(model, NoPeriod())
    with pytest.raises(ValueError, match="dt_reference"):
        QuasiStaticReference(model, Triangle(), dt=0.0)


def test_virtual_motion_is_the_solve_of_eq_17_to_rounding() -> None:
    """Cramer's rule on floats against numpy's solve of ``J Q' = p'``, ``J Q'' = p'' - J' Q'`` around the
    triangle, both elbows."""
    tr = Triangle()
    for elbow in (1, -1):
        for t in np.linspace(0.0, tr.period, 97):
            pos, vel, acc = tr(t)
            Q, Qd, Qdd = virtual_motion(pos, vel, acc, L1, L2, elbow)
            J = jacobian(Q, L1, L2)
            Qd_ref = np.linalg.solve(J, vel)
            Qdd_ref = np.linalg.solve(J, acc - jacobian_dot_times(Q, Qd_ref, L1, L2))
            assert_allclose(Qd, Qd_ref, rtol=1e-12, atol=1e-13 * max(np.abs(Qd_ref).max(), 1.0))
            assert_allclose(Qdd, Qdd_ref, rtol=1e-12, atol=1e-13 * max(np.abs(Qdd_ref).max(), 1.0))


def test_spline_on_floats_is_scipys_to_the_bit(reference: QuasiStaticReference) -> None:
    """The reference's q_f (``FloatPPoly``) is the CubicSpline's floats at random times, at the breakpoints
    and next to both ends of the period."""
    rng = np.random.default_rng(5)
    period = reference.period
    times = np.concatenate([rng.uniform(0.0, period, 2000), reference.t_grid[:-1], [np.nextafter(period, 0.0)]])
    for tm in times.tolist():
        assert reference(tm, rates=False).q_f.tolist() == reference._spline(tm).tolist(), tm


def test_quasi_static_grid_from_the_table_store_is_the_solved_one(model: TwoFlexibleLink, tmp_path,  # noqa: ANN001
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """The grid kept in a table store (as a command keeps it beside its cache) is the solved grid, bit for
    bit, and is read without solving again; another model is another table."""
    from repro.table_store import TABLES, TableStore
    from repro.trajectories import virtual_space

    solved = QuasiStaticReference(model, Triangle(), dt=0.02)
    token = TABLES.set(TableStore.beside(tmp_path))
    try:
        written = QuasiStaticReference(model, Triangle(), dt=0.02)
        (path,) = (tmp_path / "tables").rglob("*.npy")

        def refuse(*args, **kwargs):  # noqa: ANN002, ANN003, ANN202
            raise AssertionError("solved again")
        monkeypatch.setattr(virtual_space, "solve_quasi_static", refuse)
        read = QuasiStaticReference(model, Triangle(), dt=0.02)
        with pytest.raises(AssertionError, match="solved again"):
            QuasiStaticReference(TwoFlexibleLink(m_p=0.2), Triangle(), dt=0.02)
    finally:
        TABLES.reset(token)
    for ref in (written, read):
        assert ref.q_f_grid.tobytes() == solved.q_f_grid.tobytes()
        assert ref.t_grid.tobytes() == solved.t_grid.tobytes()
    assert path.stat().st_size > solved.q_f_grid.nbytes
