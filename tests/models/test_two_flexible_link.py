"""Tests for repro.models.two_flexible_link: properties of the two-flexible-link arm that hold by physics."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from repro.models.base import MechanicalModel
from repro.models.beam_modes import gauss_rule
from repro.models.two_flexible_link import TwoFlexibleLink

N_SAMPLES = 30


@pytest.fixture(scope="module")
def model() -> TwoFlexibleLink:
    """Table 1 of raouf2013."""
    return TwoFlexibleLink()


def random_state(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """q with joint angles in [-pi, pi] and modal coordinates of a few cm tip deflection; velocities O(1)."""
    q = np.concatenate([rng.uniform(-np.pi, np.pi, 2), rng.uniform(-0.1, 0.1, 2)])
    qd = np.concatenate([rng.uniform(-2.0, 2.0, 2), rng.uniform(-1.0, 1.0, 2)])
    return q, qd


def rigid_inertia(md: TwoFlexibleLink, q2: float) -> np.ndarray:
    """Inertia matrix of the rigid two-link arm with the same mass distribution (uniform links, motor-2 mass
    at the elbow, payload mass and inertia at the tip, hub inertias)."""
    (L1, L2), (r1, r2) = md.L, md.rho
    a2 = md.J_h[1] + md.J_p + r2 * L2**3 / 3 + md.m_p * L2**2
    a1 = md.J_h[0] + r1 * L1**3 / 3 + (md.m_h2 + r2 * L2 + md.m_p) * L1**2 + a2
    a3 = L1 * (r2 * L2**2 / 2 + md.m_p * L2)
    c = np.cos(q2)
    return np.array([[a1 + 2 * a3 * c, a2 + a3 * c], [a2 + a3 * c, a2]])


def test_mass_matrix_symmetric_positive_definite(model: TwoFlexibleLink) -> None:
    rng = np.random.default_rng(0)
    for _ in range(N_SAMPLES):
        q, _ = random_state(rng)
        M = model.mass_matrix(q)
        assert_allclose(M, M.T, rtol=0, atol=1e-15)
        assert np.linalg.eigvalsh(M).min() > 0


@pytest.mark.parametrize("EI", [10.0, 1.0e4])
def test_frames_of_one_configuration_are_those_of_a_stack_to_the_bit(EI: float) -> None:
    """``_frame_parts_one`` gives ``_frame_parts``'s floats (the signs of zeros too) at random states, zero
    and negative deflections among them: M, dM/dq and C of a simulation are unchanged."""
    model = TwoFlexibleLink(EI=EI)
    rng = np.random.default_rng(11)
    states = [rng.uniform(-2.0, 2.0, 4) * [1.0, 1.0, 0.05, 0.05] for _ in range(200)]
    states += [np.zeros(4), np.array([0.3, -1.2, 0.0, -0.0]), np.array([-0.1, 0.4, -0.02, 0.0])]
    for q in states:
        for one, stack in zip(model._frame_parts_one(q), model._frame_parts(q)):
            assert one.shape == stack.shape
            np.testing.assert_array_equal(one, stack)
            np.testing.assert_array_equal(np.signbit(one), np.signbit(stack))


def test_kinetic_energy_matches_direct_quadrature(model: TwoFlexibleLink) -> None:
    """T = 1/2 q'^T M q' equals the kinetic energy summed body by body from the kinematics ``point``
    (velocities by central differences, link integrals by Gauss quadrature): an independent
    check of the closed form."""
    rng = np.random.default_rng(1)
    md1, md2 = model.modes
    h = 1e-6
    for _ in range(5):
        q, qd = random_state(rng)

        def vel(link: int, x: float) -> np.ndarray:
            return (model.point(q + h * qd, link, x) - model.point(q - h * qd, link, x)) / (2 * h)

        T = 0.0
        for link, (L, rho) in enumerate(zip(model.L, model.rho), start=1):
            xs, ws = gauss_rule(L)
            T += 0.5 * rho * sum(w * vel(link, x) @ vel(link, x) for x, w in zip(xs, ws))
        v_elbow, v_tip = vel(2, 0.0), vel(2, model.L[1])
        T += 0.5 * model.m_h2 * v_elbow @ v_elbow + 0.5 * model.m_p * v_tip @ v_tip
        th2d = qd[0] + qd[1] + md1.dphi_L * qd[2]
        T += 0.5 * (model.J_h[0] * qd[0] ** 2 + model.J_h[1] * th2d**2
                    + model.J_p * (th2d + md2.dphi_L * qd[3]) ** 2)
        assert_allclose(model.kinetic_energy(q, qd), T, rtol=1e-8)


def test_kinetic_energy_with_motor_mass() -> None:
    """The motor-2 mass enters as a point mass at the elbow: M grows by m_h2 J_e^T J_e."""
    a, b = TwoFlexibleLink(), TwoFlexibleLink(m_h2=0.3)
    q = np.array([0.2, -0.7, 0.05, 0.02])
    # modes differ (tip mass of link 1), so compare only the rigid block at q_f = 0
    q[2:] = 0.0
    assert_allclose(b.mass_matrix(q)[:2, :2] - a.mass_matrix(q)[:2, :2],
                    0.3 * 0.5**2 * np.array([[1.0, 0.0], [0.0, 0.0]]), atol=1e-14)
    assert b.natural_frequencies[0] < a.natural_frequencies[0]


def test_mass_matrix_derivatives_vs_finite_differences(model: TwoFlexibleLink) -> None:
    rng = np.random.default_rng(2)
    h = 1e-6
    for _ in range(N_SAMPLES):
        q, _ = random_state(rng)
        dM = model.mass_matrix_derivatives(q)
        for k in range(4):
            e = np.zeros(4)
            e[k] = h
            fd = (model.mass_matrix(q + e) - model.mass_matrix(q - e)) / (2 * h)
            assert_allclose(dM[k], fd, rtol=0, atol=1e-8)
    # M does not depend on q_r1
    assert np.all(model.mass_matrix_derivatives(q)[0] == 0.0)


def test_mdot_minus_2c_skew(model: TwoFlexibleLink) -> None:
    rng = np.random.default_rng(3)
    for _ in range(N_SAMPLES):
        q, qd = random_state(rng)
        Mdot = np.einsum("kij,k->ij", model.mass_matrix_derivatives(q), qd)
        N = Mdot - 2 * model.coriolis_matrix(q, qd)
        assert_allclose(N + N.T, 0.0, atol=1e-13)


def test_power_balance(model: TwoFlexibleLink) -> None:
    """dT/dt along the motion = q'^T (H u - forces) (forces = K q + D q'; dV/dt = q'^T K q)."""
    rng = np.random.default_rng(4)
    h = 1e-5
    for _ in range(10):
        q, qd = random_state(rng)
        u = rng.uniform(-1.0, 1.0, 2)
        qdd = model.accelerations(q, qd, u)

        def T(t: float) -> float:
            return model.kinetic_energy(q + t * qd + 0.5 * t**2 * qdd, qd + t * qdd)

        dTdt = (T(h) - T(-h)) / (2 * h)
        power = qd @ (model.input_matrix(q) @ u - model.forces(q, qd))
        assert_allclose(dTdt, power, rtol=1e-6, atol=1e-9)


def test_integrated_energy_balance() -> None:
    """Damping off: E(t) - E(0) = int q'^T H u dt along a solve_ivp run with a torque input."""
    md = TwoFlexibleLink(zeta=(0.0, 0.0))

    def u(t: float) -> np.ndarray:
        return np.array([0.5 * np.sin(3 * t), -0.2 * np.cos(2 * t)])

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        q, qd = x[:4], x[4:8]
        uu = u(t)
        return np.concatenate([qd, md.accelerations(q, qd, uu), [qd @ md.input_matrix(q) @ uu]])

    x0 = np.concatenate([[0.1, 1.0, 0.02, -0.01], [0.5, -0.3, 0.0, 0.2], [0.0]])
    sol = solve_ivp(rhs, (0.0, 1.0), x0, method="DOP853", rtol=1e-10, atol=1e-12)
    assert sol.success

    def energy(x: np.ndarray) -> float:
        return md.kinetic_energy(x[:4], x[4:8]) + md.potential_energy(x[:4])

    E = np.array([energy(x) for x in sol.y.T])
    assert_allclose(E - E[0] - sol.y[8], 0.0, atol=1e-8 * max(1.0, np.abs(E).max()))


def test_rigid_limit() -> None:
    """EI -> infinity: the mode shapes (hence M) do not change, the frequencies grow like sqrt(EI), and M_rr
    at q_f = 0 is the rigid two-link arm's inertia matrix with the same mass distribution."""
    base = TwoFlexibleLink()
    stiff = TwoFlexibleLink(EI=(1e4 * 10.0, 1e4 * 10.0))
    assert_allclose(stiff.natural_frequencies, 100.0 * base.natural_frequencies, rtol=1e-10)
    assert_allclose(stiff.beta, base.beta, rtol=1e-12)
    rng = np.random.default_rng(5)
    for md in (base, stiff, TwoFlexibleLink(m_h2=0.4, m_p=0.3, J_p=0.01, L=(0.7, 0.4), m_link=(0.7, 0.4))):
        for q2 in rng.uniform(-np.pi, np.pi, 5):
            q = np.array([rng.uniform(-1, 1), q2, 0.0, 0.0])
            assert_allclose(md.mass_matrix(q)[:2, :2], rigid_inertia(md, q2), rtol=1e-10)


def test_stiff_arm_follows_rigid_arm() -> None:
    """With very stiff links (and some damping) the joint motion under a torque is the rigid arm's."""
    stiff = TwoFlexibleLink(EI=(1e4, 1e4), zeta=(0.3, 0.3))

    def u(t: float) -> np.ndarray:
        return np.array([0.2 * np.sin(2 * t), 0.05 * np.cos(3 * t)])

    def rhs_flex(t: float, x: np.ndarray) -> np.ndarray:
        return np.concatenate([x[4:], stiff.accelerations(x[:4], x[4:], u(t))])

    def rhs_rigid(t: float, x: np.ndarray) -> np.ndarray:
        q2, qd = x[1], x[2:]
        M = rigid_inertia(stiff, q2)
        h = -(stiff.L[0] * (stiff.rho[1] * stiff.L[1] ** 2 / 2 + stiff.m_p * stiff.L[1])) * np.sin(q2)
        C = np.array([[h * qd[1], h * (qd[0] + qd[1])], [-h * qd[0], 0.0]])
        return np.concatenate([qd, np.linalg.solve(M, u(t) - C @ qd)])

    T = 0.5
    sf = solve_ivp(rhs_flex, (0, T), np.zeros(8), method="LSODA", rtol=1e-9, atol=1e-12)
    sr = solve_ivp(rhs_rigid, (0, T), np.zeros(4), method="DOP853", rtol=1e-10, atol=1e-12)
    assert sf.success and sr.success
    assert_allclose(sf.y[:2, -1], sr.y[:2, -1], rtol=0, atol=2e-3 * np.abs(sr.y[:2, -1]).max())


def test_output_and_virtual_angles(model: TwoFlexibleLink) -> None:
    """Undeflected: the tip is the rigid arm's; deflected: virtual angles are q_r + beta q_f; for a
    small deflection of link 2 only, the tip moves by phi_2(L_2) q_f2 normal to link 2."""
    q = np.array([0.4, 0.9, 0.0, 0.0])
    assert_allclose(model.output(q), model.rigid_output(q), atol=1e-15)
    qf = np.array([0.4, 0.9, 0.03, -0.02])
    assert_allclose(model.virtual_angles(qf), qf[:2] + model.beta * qf[2:], rtol=1e-15)
    assert_allclose(model.beta, [md.phi_L / md.L for md in model.modes])
    e = 1e-7
    dq = np.array([0.4, 0.9, 0.0, e])
    n2 = np.array([-np.sin(1.3), np.cos(1.3)])
    assert_allclose((model.output(dq) - model.output(q)) / e, model.modes[1].phi_L * n2, atol=1e-7)
    assert model.output_names == ("x", "y")
    assert set(model.signals(qf, np.ones(4))) >= {"Q1", "Q2"}


def test_table1_values(model: TwoFlexibleLink) -> None:
    """Regression: clamped-mass frequencies and beta at the Table 1 values (m_h2 = 0)."""
    assert_allclose(model.natural_frequencies, [9.657114185, 32.74422979], rtol=1e-8)
    assert_allclose(model.beta, [0.8151034532, 2.978938734], rtol=1e-8)
    assert_allclose(np.diag(model.stiffness_matrix())[2:], model.natural_frequencies**2 * 0.5, rtol=1e-10)
    assert_allclose(np.diag(model.damping_matrix())[2:], 2 * 0.01 * model.natural_frequencies * 0.5)


@pytest.mark.parametrize("kwargs, key", [
    ({"EI": (-1.0, 10.0)}, "model.EI[0]"), ({"L": (0.5,)}, "model.L"), ({"rho": (1.0, 0.0)}, "model.rho[1]"),
    ({"m_link": (0.5, 0.7)}, "model.m_link[1]"), ({"m_p": -0.1}, "model.m_p"), ({"J_p": np.inf}, "model.J_p"),
    ({"zeta": (0.01, -0.1)}, "model.zeta[1]"), ({"J_h": (0.0, 0.1)}, "model.J_h[0]"),
    ({"m_h2": -1.0}, "model.m_h2")])
def test_bad_parameters_raise(kwargs: dict, key: str) -> None:
    with pytest.raises(ValueError, match=key.replace("[", r"\[").replace("]", r"\]")):
        TwoFlexibleLink(**kwargs)


def test_frozen_and_config(model: TwoFlexibleLink) -> None:
    """Frozen dataclass; the yaml's values are the defaults."""
    import pathlib

    import yaml

    with pytest.raises(dataclasses.FrozenInstanceError):
        model.m_p = 1.0  # type: ignore[misc]
    conf = yaml.safe_load((pathlib.Path(__file__).resolve().parents[2] / "conf/model/two_flexible_link.yaml")
                          .read_text())
    conf.pop("defaults")
    assert conf.pop("_target_") == "repro.models.two_flexible_link.TwoFlexibleLink"
    built = TwoFlexibleLink(**{k: tuple(v) if isinstance(v, list) else v for k, v in conf.items()})
    assert built == model


def appb_mass_matrix(md: TwoFlexibleLink, q: np.ndarray) -> np.ndarray:
    """raouf2013 App. B's M(q) (the b_ijk, t_ij as read from the scrambled text; c2 = cos q_r2, first order in
    q_f). Readings where the print lost a sign: t_21 = v_2 + m_p phi_2e, b_234 = -(m_2 d_2 + m_p l_2) phi_1e,
    b_353 = -(v_2 + m_p phi_2e) phi_1e, b_114 = -2 l_1, b_124 = -l_1, b_133 = -(phi_1e + l_1 phi_1e')."""
    m1, m2_ = md.modes
    (L1, L2), (r1, r2) = md.L, md.rho
    f1, d1, f2, d2 = m1.phi_L, m1.dphi_L, m2_.phi_L, m2_.dphi_L
    P = r2 * L2**2 / 2 + md.m_p * L2
    Ja2 = md.J_h[1] + r2 * L2**3 / 3 + md.J_p + md.m_p * L2**2
    mt2 = md.m_h2 + r2 * L2 + md.m_p
    V2 = m2_.int_rho_phi + md.m_p * f2
    W2 = m2_.int_rho_x_phi + md.J_p * d2 + md.m_p * L2 * f2
    c, s = np.cos(q[1]), np.sin(q[1])
    t1, t2, t3 = (f1 - L1 * d1) * q[2], V2 * q[3], d1 * q[2]
    M = np.zeros((4, 4))
    M[0, 0] = md.J_h[0] + r1 * L1**3 / 3 + Ja2 + mt2 * L1**2 + 2 * P * L1 * c + (2 * P * t1 - 2 * L1 * t2) * s
    M[0, 1] = Ja2 + P * L1 * c + (P * t1 - L1 * t2) * s
    M[0, 2] = m1.int_rho_x_phi + Ja2 * d1 + mt2 * L1 * f1 + P * (f1 + L1 * d1) * c - (f1 + L1 * d1) * t2 * s
    M[0, 3] = W2 + V2 * L1 * c + V2 * t1 * s
    M[1, 1] = Ja2
    M[1, 2] = Ja2 * d1 + P * f1 * c + (-f1 * t2 - P * f1 * t3) * s
    M[1, 3] = W2
    M[2, 2] = m1.modal_mass + 2 * P * f1 * d1 * c - 2 * f1 * d1 * t2 * s
    M[2, 3] = W2 * d1 + V2 * f1 * c - V2 * f1 * t3 * s
    M[3, 3] = m2_.modal_mass
    return np.triu(M) + np.triu(M, 1).T


def test_appendix_b_cross_check() -> None:
    """At q_f = 0 M equals App. B's exactly (all 10 entries, with a motor-2 mass); dM/dq_f2 at q_f = 0 equals
    App. B's; dM/dq_f1 agrees except for the slope-rotation terms App. B omits in M13 and M33:
    -P l_1 phi_1'^2 sin q_r2 and -2 P phi_1 phi_1'^2 sin q_r2 (P = m_2 d_2 + m_p l_2)."""
    md = TwoFlexibleLink(m_h2=0.2)
    m1 = md.modes[0]
    P = md.rho[1] * md.L[1] ** 2 / 2 + md.m_p * md.L[1]
    rng = np.random.default_rng(6)
    h = 1e-6
    for _ in range(5):
        q = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), 0.0, 0.0])
        assert_allclose(md.mass_matrix(q), appb_mass_matrix(md, q), rtol=1e-13, atol=1e-14)
        dM = md.mass_matrix_derivatives(q)
        dB = []
        for k in (2, 3):
            e = np.zeros(4)
            e[k] = h
            dB.append((appb_mass_matrix(md, q + e) - appb_mass_matrix(md, q - e)) / (2 * h))
        assert_allclose(dM[3], dB[1], atol=1e-8)
        missing = np.zeros((4, 4))
        s = np.sin(q[1])
        missing[0, 2] = missing[2, 0] = -P * md.L[0] * m1.dphi_L**2 * s
        missing[2, 2] = -2 * P * m1.phi_L * m1.dphi_L**2 * s
        assert_allclose(dM[2] - dB[0], missing, atol=1e-8)


def test_one_rigidity_for_both_links() -> None:
    """``model.EI=5`` (a sweep value) sets both links; a meaningless one still names the key."""
    assert TwoFlexibleLink(EI=5.0).EI == (5.0, 5.0)
    assert_allclose(TwoFlexibleLink(EI=40.0).natural_frequencies, 2.0 * TwoFlexibleLink(EI=10.0).natural_frequencies)
    with pytest.raises(ValueError, match=r"model\.EI\[0\]"):
        TwoFlexibleLink(EI=-1.0)


def test_batched_terms_equal_the_single_state_ones(model: TwoFlexibleLink) -> None:
    """mass_matrices and coriolis_forces on a stack are M(q) and C(q, q') q' of each state (rounding)."""
    rng = np.random.default_rng(11)
    states = [random_state(rng) for _ in range(N_SAMPLES)]
    q = np.array([s[0] for s in states])
    qd = np.array([s[1] for s in states])
    M = model.mass_matrices(q)
    c = model.coriolis_forces(q, qd)
    for k in range(N_SAMPLES):
        assert_allclose(M[k], model.mass_matrix(q[k]), rtol=1e-13, atol=1e-15)
        assert_allclose(c[k], model.coriolis_matrix(q[k], qd[k]) @ qd[k], rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("EI", [10.0, 1.0e4])
def test_float_route_terms_equal_the_array_ones_to_rounding(EI: float) -> None:
    """``inertia_floats`` (M and C q' from the rank-one terms of Z^T G Z and their derivatives) against
    ``mass_matrix`` and the Christoffel ``coriolis_matrix(q, q') @ q'`` (the product rule on Z), and the
    Cholesky forward dynamics against ``MechanicalModel.accelerations`` (numpy's solve), at random states
    with a motor-2 mass (every entry of W2 in play)."""
    model = TwoFlexibleLink(EI=EI, m_h2=0.3)
    rng = np.random.default_rng(21)
    for _ in range(100):
        q, qd = random_state(rng)
        u = rng.uniform(-2.0, 2.0, 2)
        M, cq = model.inertia_floats(q.tolist(), qd.tolist())
        M_ref = model.mass_matrix(q)
        assert_allclose(np.array(M), M_ref, rtol=1e-12, atol=1e-14 * np.abs(M_ref).max())
        c_ref = model.coriolis_matrix(q, qd) @ qd
        assert_allclose(np.array(cq), c_ref, rtol=1e-12, atol=1e-13 * np.abs(c_ref).max())
        qdd_ref = MechanicalModel.accelerations(model, q, qd, u)
        assert_allclose(model.accelerations(q, qd, u), qdd_ref, rtol=1e-12, atol=1e-13 * np.abs(qdd_ref).max())
        assert model.accelerations(q, qd, u).tolist() == model.accelerations_floats(q.tolist(), qd.tolist(),
                                                                                    u.tolist())


def test_float_route_terms_are_kept_for_the_last_state_only(model: TwoFlexibleLink) -> None:
    """A second state gives its own terms (the kept value is for the last (q, q') only)."""
    q, qd = [0.1, 0.4, 0.01, -0.02], [0.3, -0.2, 0.1, 0.05]
    first = model.inertia_floats(q, qd)
    assert model.inertia_floats(q, qd) is first
    other = model.inertia_floats(q, [0.3, -0.2, 0.1, 0.06])
    assert other[1] != first[1]
    assert_allclose(np.array(other[1]), model.coriolis_matrix(np.array(q), np.array([0.3, -0.2, 0.1, 0.06]))
                    @ np.array([0.3, -0.2, 0.1, 0.06]), rtol=1e-12)


@pytest.mark.parametrize("EI", [10.0, 1.0e4])
def test_stacked_monomial_terms_equal_the_frame_products_to_rounding(EI: float) -> None:
    """``inertia_stack`` (M and dM/dq as constant matrices times monomials of cos, sin(delta), q_f1, q_f2)
    against ``mass_matrices`` and ``coriolis_forces`` (products of the frame rows) on a random stack, and
    the stacked forward dynamics against the single-state one; M is exactly symmetric."""
    model = TwoFlexibleLink(EI=EI, m_h2=0.3)
    rng = np.random.default_rng(23)
    states = [random_state(rng) for _ in range(60)]
    q, qd = np.array([s[0] for s in states]), np.array([s[1] for s in states])
    M, cq = model.inertia_stack(q, qd)
    M_ref, c_ref = model.mass_matrices(q), model.coriolis_forces(q, qd)
    assert_allclose(M, M_ref, rtol=1e-12, atol=1e-14 * np.abs(M_ref).max())
    assert_allclose(cq, c_ref, rtol=1e-12, atol=1e-13 * np.abs(c_ref).max())
    assert np.array_equal(M, np.swapaxes(M, 1, 2))
    u = rng.uniform(-2.0, 2.0, (60, 2))
    qdd = model.batched_accelerations(q, qd, u)
    for k in range(60):
        ref = model.accelerations(q[k], qd[k], u[k])
        assert_allclose(qdd[k], ref, rtol=1e-12, atol=1e-13 * np.abs(ref).max())
