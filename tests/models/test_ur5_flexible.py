"""Tests for repro.models.ur5_flexible: the UR5 with an elastic first joint (penafernandez_dcsv)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose
from omegaconf import OmegaConf
from scipy.integrate import solve_ivp

from repro.models.base import MechanicalModel
from repro.models.ur5_flexible import UR5Flexible

CONF = Path(__file__).resolve().parents[2] / "conf" / "model" / "ur5_flexible.yaml"
N_SAMPLES = 50
D = (0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823)
A = (0.0, -0.425, -0.39225, 0.0, 0.0, 0.0)


@pytest.fixture(scope="module")
def model() -> UR5Flexible:
    """The default (CASE 2) model."""
    return UR5Flexible()


def random_state(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Link angles anywhere in [-pi, pi], a joint-1 deflection up to 0.1 rad, velocities of a few rad/s."""
    links = rng.uniform(-np.pi, np.pi, size=6)
    q = np.concatenate([links, [links[0] + rng.uniform(-0.1, 0.1)]])
    return q, rng.uniform(-2.0, 2.0, size=7)


def skew_vee(S: np.ndarray) -> np.ndarray:
    """omega from a (numerically) skew matrix S = [omega]x."""
    return 0.5 * np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]])


def test_mass_matrix_symmetric_positive_definite(model: UR5Flexible) -> None:
    """M(q) is symmetric positive definite at 50 random configurations, and the motor is decoupled."""
    rng = np.random.default_rng(0)
    for _ in range(N_SAMPLES):
        q, _ = random_state(rng)
        M = model.mass_matrix(q)
        assert M.shape == (7, 7)
        assert_allclose(M, M.T, rtol=0, atol=1e-14)
        assert np.linalg.eigvalsh(M).min() > 1e-5
        assert M[6, 6] == model.J_m
        assert_allclose(M[6, :6], 0.0, atol=0)


def test_mass_matrix_positive_definite_at_singularities(model: UR5Flexible) -> None:
    """Wrist (q5 = 0), elbow (q3 = 0) and shoulder singularities do not make M singular."""
    for links in ([0, 0, 0, 0, 0, 0], [0.3, -1.0, 0.0, 0.5, 0.0, 1.0], [0, -np.pi / 2, 0, -np.pi / 2, 0, 0]):
        q = np.concatenate([links, [0.0]])
        assert np.linalg.eigvalsh(model.mass_matrix(q)).min() > 1e-5


def test_mass_matrix_is_the_kinetic_energy_of_the_links(model: UR5Flexible) -> None:
    """1/2 q'^T M q' equals sum 1/2 m v_c^2 + 1/2 w^T R I R^T w with v_c, w by finite differences."""
    rng = np.random.default_rng(1)
    m = np.array(model.masses)
    h = 1e-6
    for _ in range(5):
        q, qd = random_state(rng)
        qp, qm = q + h * qd, q - h * qd
        v = (model.com_positions(qp) - model.com_positions(qm)) / (2 * h)
        Tp, Tm, T0 = model.forward_kinematics(qp), model.forward_kinematics(qm), model.forward_kinematics(q)
        T_rot = 0.0
        r, L = np.array(model.radius), np.array(model.length)
        for i in range(6):
            R = T0[i][:3, :3]
            w = skew_vee((Tp[i][:3, :3] - Tm[i][:3, :3]) / (2 * h) @ R.T)
            perp = m[i] * (3 * r[i] ** 2 + L[i] ** 2) / 12
            I = np.full(3, perp)
            I[0 if i in (1, 2) else 2] = 0.5 * m[i] * r[i] ** 2
            T_rot += 0.5 * w @ R @ np.diag(I) @ R.T @ w
        T_ref = 0.5 * float(np.sum(m * np.sum(v**2, axis=1))) + T_rot + 0.5 * model.J_m * qd[6] ** 2
        assert model.kinetic_energy(q, qd) == pytest.approx(T_ref, rel=1e-7)


def test_mass_matrix_derivatives_match_finite_differences(model: UR5Flexible) -> None:
    """The complex-step dM/dq_k equals central finite differences (rtol 1e-6)."""
    rng = np.random.default_rng(2)
    h = 1e-5
    for _ in range(10):
        q, _ = random_state(rng)
        dM = model.mass_matrix_derivatives(q)
        assert dM.shape == (7, 7, 7)
        fd = np.array([(model.mass_matrix(q + h * e) - model.mass_matrix(q - h * e)) / (2 * h) for e in np.eye(7)])
        assert_allclose(dM, fd, rtol=1e-6, atol=1e-8)
        assert_allclose(dM[6], 0.0, atol=0)


def test_mdot_minus_two_c_is_skew(model: UR5Flexible) -> None:
    """d/dt M - 2 C(q, q') is skew-symmetric."""
    rng = np.random.default_rng(3)
    for _ in range(10):
        q, qd = random_state(rng)
        Mdot = np.einsum("kij,k->ij", model.mass_matrix_derivatives(q), qd)
        S = Mdot - 2.0 * model.coriolis_matrix(q, qd)
        assert_allclose(S, -S.T, atol=1e-12)


def test_crba_mass_matrix_equals_the_jacobian_formula(model: UR5Flexible) -> None:
    """M by the composite-rigid-body algorithm equals sum_i m_i Jv_i^T Jv_i + Jw_i^T R_i I_i R_i^T Jw_i, the
    reference that mass_matrix_derivatives differentiates (relative 1e-12)."""
    rng = np.random.default_rng(7)
    for _ in range(N_SAMPLES):
        q, _ = random_state(rng)
        ref = model._link_mass_matrix(q[None, :6])[0]
        M = model.mass_matrix(q)[:6, :6]
        assert_allclose(M, ref, rtol=0, atol=1e-12 * np.abs(ref).max())
        assert_allclose(M, M.T, rtol=0, atol=0)


def _gravity_from_com_jacobians(model: UR5Flexible, q: np.ndarray) -> np.ndarray:
    """g(q) = sum_i m_i g Jv_i^T e_z with Jv_i[:, j] = z_{j-1} x (p_ci - o_{j-1}) (j <= i), from the public
    kinematics (a route the RNEA does not share)."""
    T = model.forward_kinematics(q)
    z = [np.array([0.0, 0.0, 1.0])] + [t[:3, 2] for t in T[:5]]
    o = [np.zeros(3)] + [t[:3, 3] for t in T[:5]]
    p_c = model.com_positions(q)
    g = np.zeros(6)
    for i in range(6):
        for j in range(i + 1):
            g[j] += model.masses[i] * model.g * np.cross(z[j], p_c[i] - o[j])[2]
    return g


def test_rnea_bias_equals_complex_step_coriolis_and_gravity(model: UR5Flexible) -> None:
    """C_L q' + g by the RNEA equals the Christoffel (complex-step dM) C q' plus g from the centre-of-mass
    Jacobians, to 1e-10 relative, at random states (the motor velocity does not enter)."""
    rng = np.random.default_rng(8)
    for _ in range(N_SAMPLES):
        q, qd = random_state(rng)
        ref = model.coriolis_matrix(q, qd)[:6, :6] @ qd[:6] + _gravity_from_com_jacobians(model, q)
        bias = model.link_bias_torques(q, qd)
        assert_allclose(bias, ref, rtol=0, atol=1e-10 * np.abs(ref).max())
        assert_allclose(model.coriolis_matrix(q, qd)[6], 0.0, atol=0)
        assert_allclose(model.gravity(q), _gravity_from_com_jacobians(model, q), rtol=0, atol=1e-12)


def test_fast_accelerations_equal_the_generic_route(model: UR5Flexible) -> None:
    """accelerations (the float route) and accelerations_arrays (CRBA + RNEA on one kinematics pass) equal
    MechanicalModel's M^-1 (H u - C q' - forces) with the complex-step C (relative 1e-10)."""
    rng = np.random.default_rng(9)
    for mdl in (model, UR5Flexible(K=1e11, C=1e4)):
        for _ in range(20):
            q, qd = random_state(rng)
            u = rng.uniform(-5.0, 5.0, size=6)
            ref = MechanicalModel.accelerations(mdl, q, qd, u)
            assert_allclose(mdl.accelerations(q, qd, u), ref, rtol=0, atol=1e-10 * np.abs(ref).max())
            assert_allclose(mdl.accelerations_arrays(q, qd, u), ref, rtol=0, atol=1e-10 * np.abs(ref).max())


def _general_model(rng: np.random.Generator) -> UR5Flexible:
    """A UR5-like arm with random DH twists (not only 0 and +-pi/2), offsets, lengths, centres of mass and
    cylinders: every term of the float route's frames and inertias is exercised."""
    return UR5Flexible(d=tuple(rng.uniform(-0.2, 0.2, 6)), a=tuple(rng.uniform(-0.5, 0.5, 6)),
                       alpha=tuple(rng.uniform(-np.pi, np.pi, 6)), masses=tuple(rng.uniform(0.2, 9.0, 6)),
                       com=tuple(tuple(rng.uniform(-0.2, 0.2, 3)) for _ in range(6)),
                       radius=tuple(rng.uniform(0.02, 0.08, 6)), length=tuple(rng.uniform(0.03, 0.5, 6)),
                       K=1e11, C=1e4)


@pytest.mark.parametrize("which", ["default", "case1", "general"])
def test_float_terms_equal_the_array_route(model: UR5Flexible, which: str) -> None:
    """link_dynamics_floats's M_L and C_L q' + g equal the CRBA's and the RNEA's arrays (relative 1e-12 of
    the largest entry) at 50 random states, for the default arm, CASE 1's and an arm of random DH
    parameters; M_L is exactly symmetric."""
    rng = np.random.default_rng(11)
    mdl = {"default": model, "case1": UR5Flexible(K=1e11, C=1e4), "general": _general_model(rng)}[which]
    for _ in range(N_SAMPLES):
        q, qd = random_state(rng)
        M, bias = mdl.link_dynamics_floats(q.tolist(), qd.tolist())
        kin = mdl.link_kinematics(q)
        M_ref, bias_ref = mdl._crba(kin), mdl._rnea(kin, qd)
        assert_allclose(np.array(M), M_ref, rtol=0, atol=1e-12 * np.abs(M_ref).max())
        assert_allclose(np.array(M), np.array(M).T, rtol=0, atol=0)
        assert_allclose(np.array(bias), bias_ref, rtol=0, atol=1e-12 * np.abs(bias_ref).max())


@pytest.mark.parametrize("which", ["default", "case1", "general"])
def test_float_accelerations_equal_the_array_route(model: UR5Flexible, which: str) -> None:
    """accelerations (on floats, Cholesky) equals accelerations_arrays (CRBA, RNEA, LAPACK's LU) to 1e-12
    relative to the largest entry at 50 random states and inputs; accelerations is accelerations_floats as
    an array (the closed loop's float route gives the same floats)."""
    rng = np.random.default_rng(12)
    mdl = {"default": model, "case1": UR5Flexible(K=1e11, C=1e4), "general": _general_model(rng)}[which]
    for _ in range(N_SAMPLES):
        q, qd = random_state(rng)
        u = rng.uniform(-20.0, 20.0, size=6)
        ref = mdl.accelerations_arrays(q, qd, u)
        qdd = mdl.accelerations(q, qd, u)
        assert_allclose(qdd, ref, rtol=0, atol=1e-12 * np.abs(ref).max())
        assert qdd.tolist() == mdl.accelerations_floats(q.tolist(), qd.tolist(), u.tolist())


def test_accelerations_reject_wrong_shapes(model: UR5Flexible) -> None:
    """accelerations names the shapes it was given instead of reading past a short vector."""
    with pytest.raises(ValueError, match="7, 7, 6 entries"):
        model.accelerations(np.zeros(6), np.zeros(7), np.zeros(6))
    with pytest.raises(ValueError, match="7, 7, 6 entries"):
        model.accelerations(np.zeros(7), np.zeros(7), np.zeros(5))


def _complex_body_jacobian(model: UR5Flexible, links: np.ndarray) -> np.ndarray:
    """J_b = [R^T z_{j-1} x (p - o_{j-1}); R^T z_{j-1}] of frame 6 from the (complex-safe) DH frames."""
    T = model._frames(links[None, :])[0]
    z = np.vstack([[0.0, 0.0, 1.0], T[:5, :3, 2]])
    o = np.vstack([[0.0, 0.0, 0.0], T[:5, :3, 3]])
    Rt = T[5, :3, :3].T  # plain transpose: complex-step differentiation needs no conjugate
    return np.vstack([Rt @ np.cross(z, T[5, :3, 3] - o).T, Rt @ z.T])


def test_body_jacobian_rate_equals_the_complex_step_rate(model: UR5Flexible) -> None:
    """J_b' q' from the Newton-Euler forward recursion equals Im J_b(q + i h q') q' / h (relative 1e-10)."""
    rng = np.random.default_rng(10)
    step = 1e-30
    for _ in range(N_SAMPLES):
        q, qd = random_state(rng)
        Jb = _complex_body_jacobian(model, q[:6].astype(complex) + 1j * step * qd[:6])
        assert_allclose(Jb.real, np.vstack([model.forward_kinematics(q)[5][:3, :3].T @ model.jacobian(q)[:3],
                                            model.forward_kinematics(q)[5][:3, :3].T @ model.jacobian(q)[3:]]),
                        atol=1e-14)
        ref = Jb.imag / step @ qd[:6]
        assert_allclose(model.body_jacobian_rate(q, qd), ref, rtol=0, atol=1e-10 * np.abs(ref).max())
    assert_allclose(model.body_jacobian_rate(q, np.zeros(7)), 0.0, atol=0)


def test_gravity_is_the_gradient_of_the_potential(model: UR5Flexible) -> None:
    """g(q) = dV_g/dq (finite differences), and forces at rest are g(q) plus the spring."""
    rng = np.random.default_rng(4)
    h = 1e-6
    for _ in range(10):
        q, _ = random_state(rng)
        grad = np.array([(model.potential_energy(q + h * e) - model.potential_energy(q - h * e)) / (2 * h)
                         for e in np.eye(7)])
        f = model.forces(q, np.zeros(7))
        assert_allclose(f, grad, rtol=1e-7, atol=1e-7)
        assert_allclose(f[:6] - model.gravity(q), [model.K * (q[0] - q[6]), 0, 0, 0, 0, 0], atol=1e-12)
    # the vertical shoulder: q1 does not change the potential, raising the arm costs energy
    assert model.gravity(np.zeros(6))[0] == pytest.approx(0.0, abs=1e-12)
    up = model.gravity_potential(np.array([0, -np.pi / 2, 0, 0, 0, 0]))
    assert up > model.gravity_potential(np.zeros(6))


def test_forces_spring_damper_and_input_matrix(model: UR5Flexible) -> None:
    """The spring-damper acts equal and opposite on q1 and theta1; H puts u[0] on theta1, u[1:] on q2..q6."""
    q = np.zeros(7)
    q[6] = 0.2
    qd = np.zeros(7)
    qd[0] = 1.0
    tau = model.K * 0.2 + model.C * (-1.0)
    f = model.forces(q, qd)
    assert f[6] == pytest.approx(tau)
    assert f[0] == pytest.approx(model.gravity(q)[0] - tau)
    H = model.input_matrix(q)
    expected = np.zeros((7, 6))
    expected[6, 0] = 1.0
    expected[np.arange(1, 6), np.arange(1, 6)] = 1.0
    assert_allclose(H, expected, atol=0)


def test_power_balance(model: UR5Flexible) -> None:
    """dT/dt along the motion (finite differences in time) equals q'^T (H u - forces)."""
    rng = np.random.default_rng(5)
    h = 1e-5
    for _ in range(10):
        q, qd = random_state(rng)
        u = rng.uniform(-5.0, 5.0, size=6)
        qdd = model.accelerations(q, qd, u)
        Tp = model.kinetic_energy(q + h * qd + 0.5 * h**2 * qdd, qd + h * qdd)
        Tm = model.kinetic_energy(q - h * qd + 0.5 * h**2 * qdd, qd - h * qdd)
        power = float(qd @ (model.input_matrix(q) @ u - model.forces(q, qd)))
        assert (Tp - Tm) / (2 * h) == pytest.approx(power, rel=1e-5, abs=1e-6)


def _rhs(mdl: UR5Flexible, u: np.ndarray):
    H = mdl.input_matrix(np.zeros(7))

    def f(_t: float, x: np.ndarray) -> np.ndarray:
        q, qd = x[:7], x[7:14]
        return np.concatenate([qd, mdl.accelerations(q, qd, u), [qd @ H @ u]])

    return f


def test_integrated_energy_balance_without_damping() -> None:
    """With C = 0, E(t) - E(0) equals the work of the inputs over a short solve_ivp run."""
    mdl = UR5Flexible(C=0.0)
    q0 = np.array([0.1, -1.2, 1.0, -0.5, 0.8, 0.2, 0.15])
    qd0 = np.array([0.5, -0.3, 0.4, 0.2, -0.6, 1.0, 0.0])
    u = np.array([2.0, 30.0, 10.0, 1.0, -0.5, 0.1])
    sol = solve_ivp(_rhs(mdl, u), (0.0, 0.4), np.concatenate([q0, qd0, [0.0]]), method="DOP853",
                    rtol=1e-10, atol=1e-12, dense_output=False, t_eval=np.linspace(0.0, 0.4, 9))
    assert sol.success
    E0 = mdl.energy(q0, qd0)
    scale = max(abs(E0), 1.0)
    for x in sol.y.T:
        assert mdl.energy(x[:7], x[7:14]) - E0 - x[14] == pytest.approx(0.0, abs=1e-7 * scale)
    assert np.ptp(sol.y[14]) > 0.1  # the inputs did work


def test_damping_dissipates() -> None:
    """With u = 0 and C > 0, the energy does not increase."""
    mdl = UR5Flexible()
    x0 = np.concatenate([[0.0, -1.0, 0.5, 0.0, 0.3, 0.0, 0.3], np.zeros(7), [0.0]])
    sol = solve_ivp(_rhs(mdl, np.zeros(6)), (0.0, 0.3), x0, method="DOP853", rtol=1e-9, atol=1e-11,
                    t_eval=np.linspace(0.0, 0.3, 7))
    E = np.array([mdl.energy(x[:7], x[7:14]) for x in sol.y.T])
    assert np.all(np.diff(E) <= 1e-8)
    assert E[-1] < E[0] - 1e-3


def test_forward_kinematics_home_pose(model: UR5Flexible) -> None:
    """At q = 0 the DH frame origins are the DH values; the end point is (a2 + a3, -(d4 + d6), d1 - d5)."""
    T = model.forward_kinematics(np.zeros(7))
    assert len(T) == 6 and all(t.shape == (4, 4) for t in T)
    d1, _, _, d4, d5, d6 = D
    a2, a3 = A[1], A[2]
    origins = [(0, 0, d1), (a2, 0, d1), (a2 + a3, 0, d1), (a2 + a3, -d4, d1), (a2 + a3, -d4, d1 - d5),
               (a2 + a3, -(d4 + d6), d1 - d5)]
    for t, o in zip(T, origins):
        assert_allclose(t[:3, 3], o, atol=1e-15)
        assert_allclose(t[:3, :3] @ t[:3, :3].T, np.eye(3), atol=1e-14)
    assert_allclose(model.output(np.zeros(7)), [-0.81725, -0.19145, -0.005491], atol=1e-15)
    assert_allclose(T[0][:3, 2], [0, -1, 0], atol=1e-15)  # z1 = -y0
    assert_allclose(T[3][:3, 2], [0, 0, -1], atol=1e-15)  # z4 = -z0
    assert model.output_names == ("x", "y", "z")
    # the motor angle does not move the arm
    assert_allclose(model.output(np.array([0, 0, 0, 0, 0, 0, 1.0])), model.output(np.zeros(7)), atol=0)


def test_jacobian_matches_finite_differences(model: UR5Flexible) -> None:
    """The geometric Jacobian equals finite differences of the forward kinematics (position and rotation)."""
    rng = np.random.default_rng(6)
    h = 1e-6
    for _ in range(10):
        q, _ = random_state(rng)
        J = model.jacobian(q)
        assert J.shape == (6, 6)
        R = model.forward_kinematics(q)[5][:3, :3]
        for j in range(6):
            e = np.zeros(7)
            e[j] = h
            Tp, Tm = model.forward_kinematics(q + e)[5], model.forward_kinematics(q - e)[5]
            assert_allclose(J[:3, j], (Tp[:3, 3] - Tm[:3, 3]) / (2 * h), atol=1e-8)
            assert_allclose(J[3:, j], skew_vee((Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ R.T), atol=1e-8)


def test_rigid_limit() -> None:
    """With a very stiff joint, q1 and theta1 move together and the arm follows the rigid UR5."""
    stiff = UR5Flexible(K=1e5, C=1e3)
    q0 = np.array([0.0, -1.0, 0.8, -0.4, 0.6, 0.0, 0.0])
    u = np.array([8.0, 20.0, 5.0, 0.5, 0.2, 0.05])
    sol = solve_ivp(_rhs(stiff, u), (0.0, 0.3), np.concatenate([q0, np.zeros(8)]), method="LSODA",
                    rtol=1e-8, atol=1e-10, t_eval=np.linspace(0.0, 0.3, 31))
    assert sol.success
    deflection = sol.y[6] - sol.y[0]
    assert np.max(np.abs(deflection)) < 1e-3
    assert abs(sol.y[0, -1]) > 0.02  # joint 1 did move

    # the rigid UR5: the rotor inertia added to M11, the motor torque on q1
    def rigid(_t: float, x: np.ndarray) -> np.ndarray:
        q, qd = np.concatenate([x[:6], [x[0]]]), np.concatenate([x[6:], [x[6]]])
        M = stiff.mass_matrix(q)[:6, :6]
        M[0, 0] += stiff.J_m
        rhs = np.concatenate([[u[0]], u[1:]]) - stiff.coriolis_matrix(q, qd)[:6, :6] @ qd[:6] - stiff.gravity(q)
        return np.concatenate([x[6:], np.linalg.solve(M, rhs)])

    ref = solve_ivp(rigid, (0.0, 0.3), np.concatenate([q0[:6], np.zeros(6)]), method="DOP853", rtol=1e-10,
                    atol=1e-12, t_eval=sol.t)
    assert_allclose(sol.y[:6], ref.y[:6], atol=2e-4)

    case2 = UR5Flexible()
    sol2 = solve_ivp(_rhs(case2, u), (0.0, 0.3), np.concatenate([q0, np.zeros(8)]), method="DOP853",
                     rtol=1e-8, atol=1e-10, t_eval=sol.t)
    assert np.max(np.abs(sol2.y[6] - sol2.y[0])) > 10 * np.max(np.abs(deflection))  # CASE 2 is flexible


def test_case1_parameters_accepted() -> None:
    """CASE 1 (K, C) = (1e11, 1e4) builds and keeps M unchanged (K, C do not enter M)."""
    c1 = UR5Flexible(K=1e11, C=1e4)
    q = np.array([0.1, -0.5, 0.4, 0.3, -0.2, 0.1, 0.1])
    assert_allclose(c1.mass_matrix(q), UR5Flexible().mass_matrix(q), atol=0)
    assert c1.forces(q, np.zeros(7))[6] == pytest.approx(0.0, abs=1e-3)


def test_signals(model: UR5Flexible) -> None:
    """signals() reports the joint-1 deflection, torque and the end-effector velocity."""
    q = np.array([0.1, -0.5, 0.4, 0.3, -0.2, 0.1, 0.15])
    qd = np.arange(7, dtype=float) * 0.1
    s = model.signals(q, qd)
    assert s["deflection1"] == pytest.approx(0.05)
    assert s["tau1"] == pytest.approx(model.K * 0.05 + model.C * 0.6)
    assert_allclose([s["x_dot"], s["y_dot"], s["z_dot"]], model.jacobian(q)[:3] @ qd[:6])


@pytest.mark.parametrize("key, value", [
    ("d", (0.1, 0.0, 0.0)),
    ("a", (0.0,) * 5),
    ("alpha", (0.0,) * 7),
    ("masses", (3.7, -8.393, 2.275, 1.219, 1.219, 0.1879)),
    ("masses", (3.7, 8.393, 2.275, 1.219, 1.219, 0.0)),
    ("com", ((0.0, 0.0, 0.0),) * 5),
    ("radius", (0.06, 0.06, 0.0, 0.045, 0.045, 0.0375)),
    ("length", (0.15, 0.425, 0.39225, -0.12, 0.12, 0.0345)),
    ("J_m", 0.0),
    ("J_m", float("nan")),
    ("K", 0.0),
    ("K", float("inf")),
    ("C", -1.0),
    ("g", -9.81),
])
def test_bad_parameters_name_the_key(key: str, value: object) -> None:
    """A meaningless parameter is refused with its config key."""
    with pytest.raises(ValueError, match=rf"model\.{key}"):
        UR5Flexible(**{key: value})


def test_lists_normalised_and_zero_gravity() -> None:
    """Lists (from the config) become float tuples; g = 0 and C = 0 are allowed."""
    mdl = UR5Flexible(masses=[1, 1, 1, 1, 1, 1], com=[[0, 0, 0]] * 6, g=0.0, C=0.0)  # type: ignore[arg-type]
    assert mdl.masses == (1.0,) * 6 and mdl.com == ((0.0, 0.0, 0.0),) * 6
    assert_allclose(mdl.gravity(np.array([0.3, -1.0, 0.5, 0.2, 0.1, 0.0])), 0.0)


def test_config_matches_the_dataclass() -> None:
    """conf/model/ur5_flexible.yaml sets every init field to its default and builds the model."""
    cfg = OmegaConf.to_container(OmegaConf.load(CONF), resolve=True)
    assert isinstance(cfg, dict)
    assert cfg.pop("defaults") == ["/schema/model/ur5_flexible@_here_", "_self_"]
    assert cfg.pop("_target_") == "repro.models.ur5_flexible.UR5Flexible"
    init_fields = {f.name for f in dataclasses.fields(UR5Flexible) if f.init}
    assert set(cfg) == init_fields
    assert UR5Flexible(**cfg) == UR5Flexible()
