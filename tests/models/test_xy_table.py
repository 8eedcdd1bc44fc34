"""Tests for repro.models.xy_table: properties of the flexible XY-table that must hold by physics."""

from __future__ import annotations

import dataclasses
from typing import Callable

import numpy as np
import pytest
import scipy.linalg
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from repro.models.base import MechanicalModel
from repro.models.xy_table import KINEMATICS, XYTable

N_SAMPLES = 50


def random_p(rng: np.random.Generator) -> np.ndarray:
    """End-effector coordinates p = [x, y, theta] with |x|, |y| <= 0.2 m and |theta| <= 0.5 rad."""
    return np.array([rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.5)])


def random_state(model: XYTable, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(p, q, qd): a random configuration and motor velocities of order 10 rad/s (0.1 m/s at the rims)."""
    p = random_p(rng)
    q = model.from_end_effector(p)
    qd = rng.uniform(-10.0, 10.0, size=3)
    return p, q, qd


def m_star(model: XYTable, p: np.ndarray) -> np.ndarray:
    """M*(p) = Psi^T M(psi(p)) Psi (eq. 4)."""
    Psi = model.psi_jacobian(p)
    return Psi.T @ model.mass_matrix(model.from_end_effector(p)) @ Psi


def c_star(model: XYTable, p: np.ndarray, pd: np.ndarray) -> np.ndarray:
    """C*(p, p') = Psi^T M Psi' + Psi^T C Psi (eq. 4)."""
    q = model.from_end_effector(p)
    Psi = model.psi_jacobian(p)
    qd = Psi @ pd
    M = model.mass_matrix(q)
    return Psi.T @ M @ model.psi_jacobian_rate(p, pd) + Psi.T @ model.coriolis_matrix(q, qd) @ Psi


@pytest.fixture(scope="module", params=[(k, lam) for k in KINEMATICS for lam in (1.0, 1.25)],
                ids=lambda p: f"{p[0]}-lambda{p[1]}")
def model(request: pytest.FixtureRequest) -> XYTable:
    """The table of Veldpaus (1996), Table 1, with each kinematics (rigid: the default; sheared) and
    App. D's lambda (the transverse's centre of mass) at 1 (centred) and 1.25."""
    kinematics, lam = request.param
    return XYTable(kinematics=kinematics, com_ratio=lam)


def test_mass_matrix_symmetric_positive_definite(model: XYTable) -> None:
    """M(q) is symmetric and positive definite over the working range."""
    rng = np.random.default_rng(1)
    for _ in range(N_SAMPLES):
        q = model.from_end_effector(random_p(rng))
        M = model.mass_matrix(q)
        assert_allclose(M, M.T, rtol=0, atol=1e-15)
        eig = np.linalg.eigvalsh(M)
        assert eig.min() > 1e-6 * eig.max()


def test_mass_matrix_derivatives_match_finite_differences(model: XYTable) -> None:
    """dM/dq_k from the model equals central differences of mass_matrix."""
    rng = np.random.default_rng(2)
    h = 1e-4
    for _ in range(10):
        q = model.from_end_effector(random_p(rng))
        dM = model.mass_matrix_derivatives(q)
        assert dM.shape == (3, 3, 3)
        for k in range(3):
            e = np.zeros(3)
            e[k] = h
            fd = (model.mass_matrix(q + e) - model.mass_matrix(q - e)) / (2 * h)
            assert_allclose(dM[k], fd, rtol=1e-7, atol=1e-12 * np.abs(model.mass_matrix(q)).max())


def test_mdot_minus_2c_skew_symmetric(model: XYTable) -> None:
    """d/dt M - 2 C is skew-symmetric, with d/dt M = sum_k dM/dq_k qd_k."""
    rng = np.random.default_rng(3)
    for _ in range(N_SAMPLES):
        _, q, qd = random_state(model, rng)
        Mdot = np.einsum("kij,k->ij", model.mass_matrix_derivatives(q), qd)
        N = Mdot - 2.0 * model.coriolis_matrix(q, qd)
        scale = np.abs(Mdot).max() + 1e-300
        assert_allclose(N + N.T, np.zeros((3, 3)), rtol=0, atol=1e-12 * scale)


def test_instantaneous_power_balance(model: XYTable) -> None:
    """dT/dt = qd^T M qdd + 1/2 qd^T Mdot qd equals qd^T (H u - forces) along the model's own qdd."""
    rng = np.random.default_rng(4)
    for _ in range(N_SAMPLES):
        _, q, qd = random_state(model, rng)
        u = rng.uniform(-0.5, 0.5, size=2)
        qdd = model.accelerations(q, qd, u)
        Mdot = np.einsum("kij,k->ij", model.mass_matrix_derivatives(q), qd)
        dT = qd @ model.mass_matrix(q) @ qdd + 0.5 * qd @ Mdot @ qd
        power = qd @ (model.input_matrix(q) @ u - model.forces(q, qd))
        scale = np.abs(qd) @ (np.abs(model.input_matrix(q) @ u) + np.abs(model.forces(q, qd)))
        assert_allclose(dT, power, rtol=0, atol=1e-11 * scale)


@pytest.mark.parametrize("kinematics", KINEMATICS)
@pytest.mark.parametrize("forced", [True, False], ids=["forced", "free"])
def test_integrated_energy_balance(kinematics: str, forced: bool) -> None:
    """Without friction, (T + V)(t1) - (T + V)(0) equals the work of the inputs, integral qd^T H u dt;
    along a free motion (u = 0, spring on) T + V is conserved."""
    model = XYTable(w=(0.0, 0.0, 0.0), k=46.0, kinematics=kinematics)
    gain = 1.0 if forced else 0.0

    def u_of(t: float) -> np.ndarray:
        return gain * np.array([0.02 * np.sin(2.0 * t) + 0.01, 0.004 * np.cos(3.0 * t)])

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        q, qd = x[:3], x[3:6]
        u = u_of(t)
        qdd = model.accelerations(q, qd, u)
        return np.concatenate([qd, qdd, [qd @ model.input_matrix(q) @ u]])

    q0 = model.from_end_effector(np.array([0.05, -0.03, 0.2]))
    qd0 = np.array([1.0, -20.0, -15.0])
    x0 = np.concatenate([q0, qd0, [0.0]])
    sol = solve_ivp(rhs, (0.0, 3.0), x0, method="DOP853", rtol=1e-11, atol=1e-12)
    assert sol.success
    x1 = sol.y[:, -1]

    def energy(x: np.ndarray) -> float:
        return model.kinetic_energy(x[:3], x[3:6]) + model.potential_energy(x[:3])

    e0, e1, work = energy(x0), energy(x1), x1[6]
    rho = np.array([model.to_end_effector(x[:3])[2] for x in sol.y.T])
    assert np.ptp(rho) > 0.1  # a large deformation: the rigid and sheared kinematics differ here
    if forced:
        assert abs(work) > 1e-4  # the inputs do a sizeable amount of work
    else:
        assert work == 0.0
    assert_allclose(e1 - e0, work, rtol=1e-7, atol=1e-9 * max(e0, e1))


def positions(model: XYTable, q: np.ndarray) -> dict[str, np.ndarray]:
    """The rigid transverse's points from its geometry alone (NOTES sec. 1), written independently of
    the model's code: slides on their slideways, the transverse pivoted on the left slide at
    (x_L, -d/2) and passing through (x_R, d/2), its centre of mass lambda d/2 from the pivot, the end-effector
    s = d/2 + r phi2 from the pivot. Works for complex q (complex-step differentiation)."""
    r, d = model.r, model.d
    x_r, x_l = r * q[0], r * q[2]
    th = np.arctan((x_r - x_l) / d)
    s = d / 2 + r * q[1]
    along = np.array([np.sin(th), np.cos(th)])
    pivot = np.array([x_l, -d / 2 + 0 * x_l])
    centre = pivot + model.com_ratio * d / 2 * along
    return {"right": np.array([x_r, d / 2 + 0 * x_r]), "left": pivot, "centre": centre,
            "effector": pivot + s * along, "theta": np.array([th])}


def complex_step_jacobian(f: Callable[[np.ndarray], np.ndarray], q: np.ndarray) -> np.ndarray:
    """d f / d q by the complex step, exact to rounding (no subtractive cancellation)."""
    h = 1e-30
    cols = []
    for j in range(len(q)):
        qc = q.astype(complex)
        qc[j] += 1j * h
        cols.append(np.imag(f(qc)) / h)
    return np.column_stack(cols)


@pytest.mark.parametrize("com_ratio", [1.0, 0.75, 1.25])
def test_rigid_mass_matrix_from_point_jacobians(com_ratio: float) -> None:
    """M(q) = J1 e1 e1^T + J2 e2 e2^T + sum_points m J^T J + (m_t l^2/12) J_theta^T J_theta, with the
    Jacobians of the exact positions by the complex step, agrees with the model to 1e-12 (relative)."""
    model = XYTable(com_ratio=com_ratio)
    rng = np.random.default_rng(21)
    masses = {"right": model.m_s, "left": model.m_s, "centre": model.m_t, "effector": model.m_e}
    for _ in range(N_SAMPLES):
        q = model.from_end_effector(random_p(rng))
        M = np.diag([model.J1, model.J2, 0.0])
        for name, mass in masses.items():
            J = complex_step_jacobian(lambda qc, n=name: positions(model, qc)[n], q)
            M = M + mass * J.T @ J
        Jt = complex_step_jacobian(lambda qc: positions(model, qc)["theta"], q)
        M = M + model.m_t * model.l**2 / 12.0 * Jt.T @ Jt
        assert_allclose(model.mass_matrix(q), M, rtol=0, atol=1e-12 * np.abs(M).max())
        # and the output is the effector's exact position
        assert_allclose(model.output(q), positions(model, q)["effector"], rtol=0, atol=1e-15)


def test_small_rotation_limit_is_the_sheared_model() -> None:
    """At rho = 0 the rigid and sheared models have the same M, psi and Psi; their difference is first
    order in rho for M (the m_e s y' theta' coupling) and second order for psi (phi2: (y + d/2) rho^2/2r)."""
    rigid, sheared = XYTable(), XYTable(kinematics="sheared")
    rng = np.random.default_rng(22)
    for _ in range(10):
        x, y = rng.uniform(-0.2, 0.2, size=2)
        p0 = np.array([x, y, 0.0])
        assert_allclose(rigid.from_end_effector(p0), sheared.from_end_effector(p0), rtol=1e-14, atol=0)
        assert_allclose(rigid.psi_jacobian(p0), sheared.psi_jacobian(p0), rtol=0, atol=1e-15)
        q0 = rigid.from_end_effector(p0)
        assert_allclose(rigid.mass_matrix(q0), sheared.mass_matrix(q0), rtol=0, atol=1e-17)
        dm, dpsi = [], []
        for eps in (1e-4, 2e-4):
            p = np.array([x, y, eps])
            dpsi.append(rigid.from_end_effector(p) - sheared.from_end_effector(p))
            q = sheared.from_end_effector(p)
            dm.append(rigid.mass_matrix(q) - sheared.mass_matrix(q))
        # first order in rho for M: doubling rho doubles the difference, up to O(rho^2)
        assert_allclose(dm[1], 2.0 * dm[0], rtol=0, atol=1e-2 * np.abs(dm[0]).max())
        assert np.abs(dm[0]).max() > 1e-2 * 1e-4 * np.abs(rigid.mass_matrix(q0)).max()  # not zero
        # second order for psi: only phi2 moves, by (y + d/2) rho^2 / (2 r)
        assert_allclose(dpsi[0][[0, 2]], 0.0, rtol=0, atol=1e-15)
        assert_allclose(dpsi[0][1], (y + 0.5) * 1e-8 / (2 * rigid.r), rtol=1e-6)


def test_appendix_d_s_star() -> None:
    """App. D's fragment s*: with rho = (x_R - x_L)/d, the end-effector's distance from the left pivot
    is s = (y + d/2) s*, s* = sqrt(1 + rho^2); so d(r phi2)/dy = Psi[1, 1] r = s*."""
    model = XYTable()
    rng = np.random.default_rng(23)
    for _ in range(N_SAMPLES):
        p = random_p(rng)
        s_star = np.sqrt(1.0 + p[2] ** 2)
        assert_allclose(model.r * model.psi_jacobian(p)[1, 1], s_star, rtol=1e-14)
        q = model.from_end_effector(p)
        assert_allclose(0.5 * model.d + model.r * q[1], (p[1] + 0.5 * model.d) * s_star, rtol=1e-14)


def test_psi_jacobian_is_derivative_of_psi(model: XYTable) -> None:
    """Psi(p) equals central finite differences of q = psi(p)."""
    rng = np.random.default_rng(5)
    h = 1e-6
    for _ in range(N_SAMPLES):
        p = random_p(rng)
        fd = np.empty((3, 3))
        for j in range(3):
            e = np.zeros(3)
            e[j] = h
            fd[:, j] = (model.from_end_effector(p + e) - model.from_end_effector(p - e)) / (2 * h)
        assert_allclose(model.psi_jacobian(p), fd, rtol=1e-7, atol=1e-7)


def test_psi_round_trip(model: XYTable) -> None:
    """psi(psi^-1(q)) = q for arbitrary motor angles, and psi^-1(psi(p)) = p."""
    rng = np.random.default_rng(6)
    for _ in range(N_SAMPLES):
        q = rng.uniform(-30.0, 30.0, size=3)
        assert_allclose(model.from_end_effector(model.to_end_effector(q)), q, rtol=0, atol=1e-12)
        p = random_p(rng)
        assert_allclose(model.to_end_effector(model.from_end_effector(p)), p, rtol=0, atol=1e-14)


def test_end_effector_velocity_inverts_psi(model: XYTable) -> None:
    """end_effector_velocity(q, qd) = Psi^-1 qd."""
    rng = np.random.default_rng(7)
    for _ in range(N_SAMPLES):
        p, q, qd = random_state(model, rng)
        expected = np.linalg.solve(model.psi_jacobian(p), qd)
        assert_allclose(model.end_effector_velocity(q, qd), expected, rtol=1e-12, atol=1e-15)


def test_psi_jacobian_rate_is_time_derivative(model: XYTable) -> None:
    """Psi' equals (Psi(p + h p') - Psi(p - h p')) / 2h, the derivative along the motion."""
    rng = np.random.default_rng(8)
    h = 1e-5
    for _ in range(N_SAMPLES):
        p = random_p(rng)
        pd = rng.uniform(-0.5, 0.5, size=3)
        fd = (model.psi_jacobian(p + h * pd) - model.psi_jacobian(p - h * pd)) / (2 * h)
        assert_allclose(model.psi_jacobian_rate(p, pd), fd, rtol=1e-8, atol=1e-8)


def test_m_star_symmetric_positive_definite(model: XYTable) -> None:
    """M* = Psi^T M Psi is symmetric positive definite."""
    rng = np.random.default_rng(9)
    for _ in range(N_SAMPLES):
        Ms = m_star(model, random_p(rng))
        assert_allclose(Ms, Ms.T, rtol=0, atol=1e-12 * np.abs(Ms).max())
        eig = np.linalg.eigvalsh(0.5 * (Ms + Ms.T))
        assert eig.min() > 1e-6 * eig.max()


def test_mstar_dot_minus_2cstar_skew_symmetric(model: XYTable) -> None:
    """d/dt M* - 2 C* is skew-symmetric, d/dt M* by central differences along p' (eq. 4)."""
    rng = np.random.default_rng(10)
    h = 1e-6
    for _ in range(N_SAMPLES):
        p = random_p(rng)
        pd = rng.uniform(-0.5, 0.5, size=3)
        Msdot = (m_star(model, p + h * pd) - m_star(model, p - h * pd)) / (2 * h)
        N = Msdot - 2.0 * c_star(model, p, pd)
        scale = np.abs(Msdot).max() + np.abs(c_star(model, p, pd)).max()
        assert_allclose(N + N.T, np.zeros((3, 3)), rtol=0, atol=1e-7 * scale)


def test_stiffness_acts_on_theta_only_and_third_row_unactuated(model: XYTable) -> None:
    """Psi^T K Psi = k d^2 e3 e3^T, K q = d V/dq, and the row of H for phi3 is zero."""
    rng = np.random.default_rng(11)
    e3 = np.array([0.0, 0.0, 1.0])
    K = model.stiffness_matrix()
    for _ in range(N_SAMPLES):
        p = random_p(rng)
        Psi = model.psi_jacobian(p)
        assert_allclose(Psi.T @ K @ Psi, model.k * model.d**2 * np.outer(e3, e3), rtol=1e-12,
                        atol=1e-14)
        q = model.from_end_effector(p)
        h = 1e-5
        grad = np.array([(model.potential_energy(q + h * e) - model.potential_energy(q - h * e))
                         / (2 * h) for e in np.eye(3)])
        assert_allclose(K @ q, grad, rtol=1e-7, atol=1e-12)
        H = model.input_matrix(q)
        assert H.shape == (3, 2)
        assert_allclose(H[list(model.unactuated)], np.zeros((1, 2)), rtol=0, atol=0)
        assert_allclose(H[:2], np.eye(2), rtol=0, atol=0)


def test_appendix_d_a11(model: XYTable) -> None:
    """(M Psi)[0, 0] = r [J1/r^2 + m_s + 1/2 m_t lambda + m_e sigma cos^2 theta], sigma = 1/2 + y/d
    (App. D's a11 "r[{J1/r^2 + m_s + 1/2 m_t lambda} + ...]"): lambda = lambda_c cos^3 theta with
    cos^3 theta = (1 + rho^2)^(-3/2) for the rigid transverse, 1 for the sheared one, and lambda_c the
    centre-of-mass ratio (model.com_ratio)."""
    rng = np.random.default_rng(12)
    mdl = model
    for _ in range(N_SAMPLES):
        p = random_p(rng)
        q = mdl.from_end_effector(p)
        A = mdl.mass_matrix(q) @ mdl.psi_jacobian(p)
        sigma = 0.5 + p[1] / mdl.d
        c3 = (1.0 + p[2] ** 2) ** -1.5 if mdl.is_rigid else 1.0
        lam = mdl.com_ratio * c3
        a11 = mdl.r * (mdl.J1 / mdl.r**2 + mdl.m_s + 0.5 * mdl.m_t * lam + mdl.m_e * sigma * c3 ** (2 / 3))
        assert_allclose(A[0, 0], a11, rtol=1e-12)
        # the left end's share, App. D's "m_s + m_t - 1/2 m_t lambda" (in g33): A[2, 0] = (m31 + m33)/r
        a31 = mdl.r * (mdl.m_s + mdl.m_t - 0.5 * mdl.m_t * lam + mdl.m_e * (1.0 - sigma * c3 ** (2 / 3)))
        assert_allclose(A[2, 0], a31, rtol=1e-12)


def linearised_rest(model: XYTable) -> tuple[np.ndarray, np.ndarray]:
    """(M*(0), K_lin): mass and stiffness of the model linearised at rest in p-coordinates.

    K_lin is the Jacobian of the generalised force p -> Psi(p)^T forces(psi(p), 0) at p = 0 (central
    differences; the force is quadratic in p, so they are exact up to rounding).
    """
    h = 1e-4

    def force(p: np.ndarray) -> np.ndarray:
        q = model.from_end_effector(p)
        return model.psi_jacobian(p).T @ model.forces(q, np.zeros(3))

    K_lin = np.column_stack([(force(h * e) - force(-h * e)) / (2 * h) for e in np.eye(3)])
    return m_star(model, np.zeros(3)), K_lin


def test_flexible_frequency_scales_with_sqrt_k() -> None:
    """At rest the linearised model has two rigid modes and one flexible mode with omega ~ sqrt(k)."""
    omegas = []
    for k in (0.46, 46.0):
        mdl = XYTable(k=k, w=(0.0, 0.0, 0.0))
        Ms, K_lin = linearised_rest(mdl)
        lam = scipy.linalg.eigh(0.5 * (K_lin + K_lin.T), Ms, eigvals_only=True)
        assert_allclose(lam[:2], [0.0, 0.0], rtol=0, atol=1e-9 * lam[2])
        assert lam[2] > 0
        omegas.append(np.sqrt(lam[2]))
    assert_allclose(omegas[1] / omegas[0], 10.0, rtol=1e-6)


def test_static_rotation_vanishes_like_one_over_k() -> None:
    """Under a constant torque tau on phi1 the transverse settles at the theta where theta'' = 0.

    phi3 is driven only by the spring, so in the uniformly accelerating motion the spring force
    k d theta accelerates the left side (m_s + m_t/2 + m_e/2 at y = 0) with the common acceleration
    a = tau / (r (J1/r^2 + 2 m_s + m_t + m_e)); hence k theta -> tau (m_s + m_t/2 + m_e/2) /
    (r d (J1/r^2 + 2 m_s + m_t + m_e)) and theta -> 0 like 1/k.
    """
    tau = 1e-3
    base = XYTable(w=(0.0, 0.0, 0.0))
    c0 = tau * (base.m_s + 0.5 * base.m_t + 0.5 * base.m_e) / (
        base.r * base.d * (base.J1 / base.r**2 + 2 * base.m_s + base.m_t + base.m_e))

    def theta_static(k: float) -> float:
        mdl = dataclasses.replace(base, k=k)

        def theta_acc(th: float) -> float:
            q = mdl.from_end_effector(np.array([0.0, 0.0, th]))
            qdd = mdl.accelerations(q, np.zeros(3), np.array([tau, 0.0]))
            return mdl.end_effector_velocity(q, qdd)[2]  # Psi' = 0 at rest, so p'' = Psi^-1 q''

        return brentq(theta_acc, -0.5, 0.5, xtol=1e-18, rtol=1e-14)

    ks = np.array([0.46, 46.0, 4600.0])
    thetas = np.array([theta_static(k) for k in ks])
    assert np.all(thetas > 0)
    errors = np.abs(ks * thetas - c0)
    assert np.all(np.diff(errors) < 0)  # k theta converges to the limit ...
    assert_allclose(ks[1:] * thetas[1:], c0, rtol=1e-4)  # ... which is the rigid-body value
    assert_allclose(thetas[2] / thetas[1], 0.01, rtol=1e-4)


def matrix_row(model: XYTable, p: np.ndarray, pd: np.ndarray) -> tuple[np.ndarray, float]:
    """The unactuated row of A p'' + G p' + K q + w (eq. 7) from the full matrices: A = M Psi,
    G = M Psi' + C Psi with the Christoffel C of ``coriolis_matrix``."""
    q = model.from_end_effector(p)
    Psi = model.psi_jacobian(p)
    qd = Psi @ pd
    M = model.mass_matrix(q)
    G = M @ model.psi_jacobian_rate(p, pd) + model.coriolis_matrix(q, qd) @ Psi
    row = model.unactuated[0]
    return (M @ Psi)[row], float(G[row] @ pd + model.forces(q, qd)[row])


@pytest.mark.parametrize("friction", ["smoothed", "exact", "none"])
def test_unactuated_row_matches_the_matrices(model: XYTable, friction: str) -> None:
    """XYTable.unactuated_row (closed form on floats, from the Lagrangian in v = [x_L', s', theta'])
    equals the row of A and of G p' + K q + w taken from M, Psi, Psi' and the Christoffel C, for both
    kinematics, both centres of mass, and smoothed, exact (sign) or no Coulomb friction; the spring
    (k = 460 N/m, the paper's reading) included. The row is also the one of M q'' + C q' + K q + w
    on the motion q = psi(p) (tested through the reference equation in tests/analysis)."""
    mdl = {"smoothed": dataclasses.replace(model, k=460.0),
           "exact": dataclasses.replace(model, k=460.0, friction_smoothing=0.0),
           "none": dataclasses.replace(model, k=460.0, w=(0.0, 0.0, 0.0))}[friction]
    rng = np.random.default_rng(41)
    for _ in range(N_SAMPLES):
        p = random_p(rng)
        pd = rng.uniform(-0.5, 0.5, size=3)
        a, b = mdl.unactuated_row(p.tolist(), pd.tolist())
        a_ref, b_ref = matrix_row(mdl, p, pd)
        assert_allclose(a, a_ref, rtol=1e-12, atol=0.0)
        assert_allclose(b, b_ref, rtol=1e-12, atol=0.0)


@pytest.mark.parametrize(("kwargs", "key"), [
    ({"k": -1.0}, r"model\.k"),
    ({"r": 0.0}, r"model\.r"),
    ({"w": (1.0, 2.0)}, r"model\.w"),
    ({"m_e": float("nan")}, r"model\.m_e"),
    ({"w": (1.0, -2.0, 3.0)}, r"model\.w\[1\]"),
])
def test_invalid_parameters_raise(kwargs: dict, key: str) -> None:
    """Meaningless parameters raise ValueError naming the configuration key."""
    with pytest.raises(ValueError, match=key):
        XYTable(**kwargs)


@pytest.mark.parametrize("friction", ["smoothed", "exact", "none"])
def test_dynamics_floats_match_the_array_terms(model: XYTable, friction: str) -> None:
    """XYTable.dynamics_floats (closed form on floats: M entry by entry, C(q, q') w from dM/dtheta and
    dM/ds or from J_e) gives M(q), the Christoffel C(q, q') w of ``coriolis_matrix`` (mass_matrix_derivatives
    and einsum) at a w other than q', and the forces, to 1e-12, for both kinematics and centres of mass
    and smoothed, exact or no friction; the forward dynamics on floats (``accelerations``, through
    ``accelerations_floats``) is the generic M^-1 (H u - C q' - forces) of ``MechanicalModel`` to 1e-12.
    Entries that are zero in closed form (M[0, 1] of the rigid transverse) are compared to 1e-14 of the
    largest entry."""
    mdl = {"smoothed": model, "exact": dataclasses.replace(model, friction_smoothing=0.0),
           "none": dataclasses.replace(model, w=(0.0, 0.0, 0.0))}[friction]
    rng = np.random.default_rng(53)
    for _ in range(N_SAMPLES):
        _, q, qd = random_state(mdl, rng)
        w = rng.uniform(-10.0, 10.0, size=3)
        u = rng.uniform(-2.0, 2.0, size=2)
        M, C_w, forces = mdl.dynamics_floats(q.tolist(), qd.tolist(), w.tolist())
        M_ref = mdl.mass_matrix(q)
        assert_allclose(M, M_ref, rtol=1e-12, atol=1e-14 * np.abs(M_ref).max())
        assert_allclose(C_w, mdl.coriolis_matrix(q, qd) @ w, rtol=1e-12, atol=0.0)
        assert_allclose(forces, mdl.forces(q, qd), rtol=1e-12, atol=0.0)
        qdd = mdl.accelerations(q, qd, u)
        assert_allclose(qdd, MechanicalModel.accelerations(mdl, q, qd, u), rtol=1e-12, atol=0.0)
        assert mdl.accelerations_floats(q.tolist(), qd.tolist(), u.tolist()) == qdd.tolist()


def test_end_effector_floats_match_the_array_terms(model: XYTable) -> None:
    """XYTable.end_effector_floats gives p, p', Psi(p) and Psi'(p, p') of to_end_effector,
    end_effector_velocity, psi_jacobian and psi_jacobian_rate to 1e-12 (exact zeros compared exactly)."""
    rng = np.random.default_rng(59)
    for _ in range(N_SAMPLES):
        _, q, qd = random_state(model, rng)
        p, pd, Psi, Psi_rate = model.end_effector_floats(q.tolist(), qd.tolist())
        p_ref, pd_ref = model.to_end_effector(q), model.end_effector_velocity(q, qd)
        assert_allclose(p, p_ref, rtol=1e-12, atol=0.0)
        assert_allclose(pd, pd_ref, rtol=1e-12, atol=0.0)
        assert_allclose(Psi, model.psi_jacobian(p_ref), rtol=1e-12, atol=0.0)
        assert_allclose(Psi_rate, model.psi_jacobian_rate(p_ref, pd_ref), rtol=1e-12, atol=0.0)
